/* explorer/commands/convert_checks.c: units inferred from a trace's data and plausibility warnings
 * (convert_checks.h). */
#include "explorer/commands/convert_checks.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/cli/cli.h"

/* The units a column without one may be in, and their factors to SI. */
typedef struct {
  const char *unit;
  double to_si;
} unit_factor;

static const unit_factor time_units[] = {{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}};
static const unit_factor force_units[] = {{"N", 1}, {"daN", 10}, {"kN", 1e3}};

#define TIME_UNITS (sizeof time_units / sizeof time_units[0])
#define FORCE_UNITS (sizeof force_units / sizeof force_units[0])

/* A duration [s] in words: "0.1 ms", "106 ms", "2.5 s" (3 significant digits). Returns buf. */
static const char *show_time(double s, char *buf, size_t size) {
  double a = fabs(s);
  if (!isfinite(s)) snprintf(buf, size, "%g s", s);
  else if (a >= 1 || a == 0) snprintf(buf, size, "%.3g s", s);
  else if (a >= 1e-3) snprintf(buf, size, "%.3g ms", s * 1e3);
  else if (a >= 1e-6) snprintf(buf, size, "%.3g us", s * 1e6);
  else snprintf(buf, size, "%.3g ns", s * 1e9);
  return buf;
}

static int compare_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of the time steps of t (n >= 2); NAN when out of memory. */
static double median_interval(const phys_trace *t) {
  size_t n = t->n - 1;
  double *d = malloc(n * sizeof *d);
  if (!d) return NAN;
  for (size_t i = 0; i < n; i++) d[i] = t->time[i + 1] - t->time[i];
  qsort(d, n, sizeof *d, compare_double);
  double m = n % 2 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
  free(d);
  return m;
}

/* The contact duration of f, or, when the force never falls back, the time from t0 to the trace's end. */
static double contact_of(const phys_trace *t, const phys_trace_features *f) {
  return isfinite(f->contact_duration) ? f->contact_duration : t->time[t->n - 1] - f->contact_start;
}

static int within(double x, double lo, double hi) { return x >= lo && x <= hi; }

/* Lists the units marked in fits[] ("s and ms", "s, ms and us") into buf. */
static void list_units(const unit_factor *units, const int *fits, size_t n, char *buf, size_t size) {
  size_t count = 0, shown = 0, used = 0;
  for (size_t i = 0; i < n; i++) count += fits[i];
  buf[0] = '\0';
  for (size_t i = 0; i < n && used < size; i++) {
    if (!fits[i]) continue;
    const char *sep = shown == 0 ? "" : shown + 1 == count ? " and " : ", ";
    int w = snprintf(buf + used, size - used, "%s%s", sep, units[i].unit);
    if (w < 0) break;
    used += (size_t)w;
    shown++;
  }
}

int convck_infer_time(const phys_trace *raw, const phys_trace_features *f, const char *path, const char *label,
                      const char **unit, char *basis, size_t basis_size, char *err) {
  double dt = median_interval(raw), contact = contact_of(raw, f);
  if (isnan(dt)) return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  int fits[TIME_UNITS], count = 0;
  size_t which = 0;
  for (size_t i = 0; i < TIME_UNITS; i++) {
    double k = time_units[i].to_si;
    fits[i] = within(dt * k, CONVCK_INTERVAL_MIN, CONVCK_INTERVAL_MAX) &&
              within(contact * k, CONVCK_CONTACT_MIN, CONVCK_CONTACT_MAX);
    if (fits[i] && count++ == 0) which = i;
  }
  char a[32], b[32], detail[256];
  if (count == 1) {
    *unit = time_units[which].unit;
    snprintf(basis, basis_size, "inferred: only %s puts the samples (%s apart) and the contact (%s) in a PFMD's "
             "ranges", *unit, show_time(dt * time_units[which].to_si, a, sizeof a),
             show_time(contact * time_units[which].to_si, b, sizeof b));
    return 0;
  }
  if (count == 0) {
    snprintf(detail, sizeof detail, "no unit puts the samples 1 us to 10 ms apart and the contact at 1 ms to 5 s "
             "(the steps are %.3g and the contact %.3g in the file's unit)", dt, contact);
  } else {
    char list[64];
    list_units(time_units, fits, TIME_UNITS, list, sizeof list);
    snprintf(detail, sizeof detail, "%s %s put the samples 1 us to 10 ms apart and the contact at 1 ms to 5 s "
             "(the steps are %.3g and the contact %.3g in the file's unit)", list, count == 2 ? "both" : "all", dt,
             contact);
  }
  return cli_fail(err, "%s: the time column '%s' names no unit and the data leave it open: %s; give --time-unit "
                  "s, ms, us or ns", path, label, detail);
}

int convck_infer_force(const phys_trace_features *f, const convck_range *range, const char *path, const char *label,
                       const char **unit, char *basis, size_t basis_size, char *err) {
  double peak = f->peak_force, lo = CONVCK_PEAK_FLOOR * range->max;
  int fits[FORCE_UNITS], count = 0;
  size_t which = 0;
  for (size_t i = 0; i < FORCE_UNITS; i++) {
    fits[i] = range->max > 0 && within(peak * force_units[i].to_si, lo, range->max);
    if (fits[i] && count++ == 0) which = i;
  }
  if (count == 1) {
    *unit = force_units[which].unit;
    snprintf(basis, basis_size, "inferred: only %s puts the peak (%.4g N) within 1 %% to 100 %% of the %g N range "
             "of %s", *unit, peak * force_units[which].to_si, range->max, range->name);
    return 0;
  }
  char detail[256], list[64];
  list_units(force_units, fits, FORCE_UNITS, list, sizeof list);
  if (count == 0)
    snprintf(detail, sizeof detail, "no unit puts its peak %.4g within 1 %% to 100 %% of the %g N range of %s", peak,
             range->max, range->name);
  else
    snprintf(detail, sizeof detail, "%s %s put its peak %.4g within 1 %% to 100 %% of the %g N range of %s", list,
             count == 2 ? "both" : "all", peak, range->max, range->name);
  return cli_fail(err, "%s: the force column '%s' names no unit and the data leave it open: %s; give --force-unit "
                  "N, daN or kN", path, label, detail);
}

/* The first single-sample spike (above twice both neighbours and at least a tenth of the peak) and how many
 * there are; *count 0: none. */
static size_t find_spikes(const phys_trace *t, double peak, size_t *count) {
  size_t first = 0;
  *count = 0;
  for (size_t i = 1; i + 1 < t->n; i++) {
    double f = t->force[i], around = fmax(fmax(t->force[i - 1], t->force[i + 1]), 0.0);
    if (f >= 0.1 * peak && f > 2 * around && (*count)++ == 0) first = i;
  }
  return first;
}

/* Appends one warning to out[*n] when there is room. */
static void add(char out[][CONVCK_WARNING_SIZE], size_t max, size_t *n, const char *fmt, ...)
    ERR_PRINTF_LIKE(4, 5);
static void add(char out[][CONVCK_WARNING_SIZE], size_t max, size_t *n, const char *fmt, ...) {
  if (*n >= max) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(out[*n], CONVCK_WARNING_SIZE, fmt, ap);
  va_end(ap);
  (*n)++;
}

size_t convck_warnings(const phys_trace *trace, const phys_trace_features *f, const phys_conversion *c,
                       const convck_range *range, char out[][CONVCK_WARNING_SIZE], size_t max) {
  size_t n = 0;
  double m = c->apparent_mass, contact = contact_of(trace, f);
  char a[32];
  if (!within(m, CONVCK_MASS_MIN, CONVCK_MASS_MAX))
    add(out, max, &n, "the apparent robot mass m_R* = %.4g kg is outside 0.5 to 500 kg, which no PFMD measurement "
        "shows: check --speed and the time and force units", m);
  if (contact < CONVCK_CONTACT_MIN)
    add(out, max, &n, "the contact lasts %s, shorter than the 1 ms of any PFMD measurement: check the time unit",
        show_time(contact, a, sizeof a));
  else if (contact > CONVCK_CONTACT_MAX)
    add(out, max, &n, "the contact lasts %s%s, longer than the 5 s of any PFMD impact: check the time unit",
        isfinite(f->contact_duration) ? "" : "at least ", show_time(contact, a, sizeof a));
  size_t spikes;
  size_t i = find_spikes(trace, f->peak_force, &spikes);
  if (spikes)
    add(out, max, &n, "a single-sample spike of %.4g N at %s, above twice both its neighbours (%zu such sample%s): "
        "an electrical glitch rather than a contact force?", trace->force[i], show_time(trace->time[i], a, sizeof a),
        spikes, spikes == 1 ? "" : "s");
  if (range->max > 0 && f->peak_force >= range->max)
    add(out, max, &n, "the peak %.4g N is at or above the %g N range of %s: the device clips there, so the peak "
        "and p may be too low", f->peak_force, range->max, range->name);
  else if (f->peak_force < range->min)
    add(out, max, &n, "the peak %.4g N is below the %g N lower end of the range of %s", f->peak_force, range->min,
        range->name);
  return n;
}
