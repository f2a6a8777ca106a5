/* explorer/commands/fit_precontact.c: onset, baseline and noise of a measured time trace (fit_precontact.h). */
#include "explorer/commands/fit_precontact.h"

#include <math.h>
#include <stdlib.h>

static int compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int fitcmd_noise_from_differences(const double *f, size_t n, double *noise) {
  *noise = 0;
  if (n < 3) return 0;
  double *d = malloc((n - 2) * sizeof *d);
  if (!d) return -1;
  for (size_t i = 0; i + 2 < n; i++) d[i] = fabs(f[i + 2] - 2 * f[i + 1] + f[i]);
  qsort(d, n - 2, sizeof *d, compare_doubles);
  *noise = 1.4826 * d[(n - 2) / 2] / sqrt(6.0);
  free(d);
  return 0;
}

double fitcmd_rise_time(const double *t, const double *f, size_t from, double b, double s, double threshold) {
  for (size_t i = from; i > 0; i--) {
    double above = f[i] - (b + s * (t[i] - t[0])) - threshold;
    double below = f[i - 1] - (b + s * (t[i - 1] - t[0])) - threshold;
    if (above >= 0 && below < 0) return t[i - 1] + below / (below - above) * (t[i] - t[i - 1]);
  }
  return t[0];
}

/* The median of the m values v (sorted in place); 0 when m is 0. */
static double median(double *v, size_t m) {
  if (m == 0) return 0;
  qsort(v, m, sizeof *v, compare_doubles);
  return m % 2 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
}

/* The first sample at or above `level` (n when none). */
static size_t first_at(const double *f, size_t n, double level) {
  for (size_t i = 0; i < n; i++)
    if (f[i] >= level) return i;
  return n;
}

/* The level [N] the fraction `fraction` of the way from the provisional baseline b0 to the peak. */
static double level_at(double b0, double peak, double fraction) { return b0 + fraction * (peak - b0); }

/* A provisional baseline [N]: the median of the samples before the first rise through half the peak (mostly
 * the baseline, the rise a few of them), 0 when there are fewer than FITCMD_PRECONTACT_MIN. The levels that
 * find the contact are fractions of the peak above it: a load cell's zero offset of a tenth of a small
 * peak would otherwise put "10 % of the peak" in the baseline's noise and the contact at the first sample. */
static int provisional_baseline(const double *f, size_t n, double peak, double *b0) {
  size_t m = first_at(f, n, 0.5 * peak);
  *b0 = 0;
  if (m < FITCMD_PRECONTACT_MIN || m >= n) return 0;
  double *w = malloc(m * sizeof *w);
  if (!w) return -1;
  for (size_t i = 0; i < m; i++) w[i] = f[i];
  *b0 = median(w, m);
  free(w);
  if (!(*b0 < 0.5 * peak)) *b0 = 0;
  return 0;
}

/* 1 when sample i is a baseline sample of *o: before the contact, or after it when that is used. */
static int baseline_sample(const fitcmd_precontact *o, const double *t, size_t i) {
  return t[i] < o->end || (o->samples_after > 0 && t[i] > o->start_after);
}

/* The median force and time of the samples i with t[i] in [lo, hi] into *force, *time; their count. */
static size_t window_median(const double *t, const double *f, size_t n, double lo, double hi, double *scratch,
                            double *force, double *time) {
  size_t m = 0, first = n, last = 0;
  for (size_t i = 0; i < n; i++)
    if (t[i] >= lo && t[i] <= hi) scratch[m++] = f[i], first = first < i ? first : i, last = i;
  *force = median(scratch, m);
  *time = m ? 0.5 * (t[first] + t[last]) : NAN;
  return m;
}

/* z with Phi(z) = p for the standard normal distribution function Phi (bisection; |z| <= 8). */
static double normal_quantile(double p) {
  double lo = -8, hi = 8;
  for (int i = 0; i < 60; i++) {
    double mid = 0.5 * (lo + hi);
    if (0.5 * erfc(-mid / sqrt(2.0)) < p) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* The level b [N] at which `zeros` of m samples of noise sigma read 0 when cut at 0: Phi(-b / sigma) = zeros / m
 * (the fraction kept within half a sample of 0 and 1); 0 when m is 0. */
static double cut_fraction_level(size_t zeros, size_t m, double sigma) {
  if (m == 0) return 0;
  return -sigma * normal_quantile(fmin(fmax((double)zeros / (double)m, 0.5 / (double)m), 1 - 0.5 / (double)m));
}

/* The level [N] of a baseline read by a device that cuts at 0, from the fraction of the samples i with t[i]
 * in [lo, hi] that read 0: P(b + noise <= 0) = Phi(-b / sigma). Their median would be biased: with about
 * half of them cut it sits at the cut, a few tenths of the noise above a baseline at 0 — which a fit then
 * takes for force, and the damping comes out several percent high. */
static double cut_level(const double *t, const double *f, size_t n, double lo, double hi, double sigma) {
  size_t m = 0, zeros = 0;
  for (size_t i = 0; i < n; i++)
    if (t[i] >= lo && t[i] <= hi) m++, zeros += f[i] <= 0;
  return cut_fraction_level(zeros, m, sigma);
}

/* The level [N] of all baseline samples of *o, no drift: their median, or from the fraction that reads 0 when
 * they are cut (o->clipped, o->noise set). scratch holds n values. */
static double pooled_level(const double *t, const double *f, size_t n, const fitcmd_precontact *o, double *scratch) {
  size_t m = 0, zeros = 0;
  for (size_t i = 0; i < n; i++)
    if (baseline_sample(o, t, i)) zeros += f[i] <= 0, scratch[m++] = f[i];
  return o->clipped ? cut_fraction_level(zeros, m, o->noise) : median(scratch, m);
}

/* The baseline from the medians of the windows before and after the contact (or, when a fifth of their
 * samples read exactly 0, a device that cuts at 0, from the fraction that does), its drift from the two
 * windows when there are both; the noise from the baseline samples' spread about that line (1.4826 MAD),
 * unless they are cut and it comes from second differences. */
static int baseline_fit(const double *t, const double *f, size_t n, fitcmd_precontact *o) {
  double *w = malloc(n * sizeof *w);
  if (!w) return -1;
  double m1, t1, m2 = 0, t2 = NAN;
  const double end = o->end - 1e-300, after = o->start_after + 1e-300;
  size_t n1 = window_median(t, f, n, -INFINITY, end, w, &m1, &t1), n2 = 0;
  if (o->samples_after) n2 = window_median(t, f, n, after, INFINITY, w, &m2, &t2);
  size_t m = 0, zeros = 0;
  for (size_t i = 0; i < n; i++) m += baseline_sample(o, t, i), zeros += baseline_sample(o, t, i) && f[i] == 0;
  o->clipped = 5 * zeros >= m;
  o->noise_from_precontact = !o->clipped;
  if (o->clipped) {
    if (fitcmd_noise_from_differences(f, n, &o->noise)) return free(w), -1;
    if (n1) m1 = cut_level(t, f, n, -INFINITY, end, o->noise);
    if (n2) m2 = cut_level(t, f, n, after, INFINITY, o->noise);
  }
  if (n1 == 0) m1 = m2, t1 = t2; /* only the samples after the contact: their level, no drift */
  o->drift_estimate = n1 && n2 ? (m2 - m1) / (t2 - t1) : 0;
  if (!o->clipped) {
    m = 0;
    for (size_t i = 0; i < n; i++)
      if (baseline_sample(o, t, i)) w[m++] = fabs(f[i] - (m1 + o->drift_estimate * (t[i] - t1)));
    o->noise = 1.4826 * median(w, m);
  }
  o->baseline_estimated = 1;
  /* the levels' standard errors: 1.2533 sigma / sqrt(count) for a median (about that for the cut fraction) */
  o->drift_std_error = n1 && n2 ? 1.2533 * o->noise * sqrt(1.0 / (double)n1 + 1.0 / (double)n2) / (t2 - t1) : NAN;
  int significant = fabs(o->drift_estimate) > FITCMD_DRIFT_SIGNIFICANCE * o->drift_std_error;
  o->baseline_drift = significant ? o->drift_estimate : 0;
  o->baseline_offset = m1 - o->baseline_drift * (t1 - t[0]);
  if (!significant && n1 && n2) o->baseline_offset = pooled_level(t, f, n, o, w); /* all of them: more precise */
  free(w);
  return 0;
}

/* The samples after the contact of an impact test: from the last fall through 10 % of the peak on, later
 * by the fall from 50 % to 10 % again; their count into o->samples_after (0 when none). */
static void after_contact(const double *t, const double *f, size_t n, double b0, double peak, fitcmd_precontact *o) {
  size_t last10 = n, last50 = n;
  for (size_t i = n; i-- > 0;) {
    if (last10 == n && f[i] >= level_at(b0, peak, 0.1)) last10 = i;
    if (f[i] >= level_at(b0, peak, 0.5)) {
      last50 = i;
      break;
    }
  }
  o->samples_after = 0;
  if (last10 == n || last50 == n) return;
  o->start_after = t[last10] + fmax(t[last10] - t[last50], t[1] - t[0]);
  for (size_t i = n; i-- > 0 && t[i] > o->start_after;) o->samples_after++;
}

int fitcmd_precontact_analyse(const double *t, const double *f, size_t n, int after, fitcmd_precontact *o) {
  *o = (fitcmd_precontact){.drift_std_error = NAN};
  double peak = -INFINITY;
  for (size_t i = 0; i < n; i++) peak = fmax(peak, f[i]);
  double b0;
  if (provisional_baseline(f, n, peak, &b0)) return -1;
  size_t i10 = first_at(f, n, level_at(b0, peak, 0.1)), i50 = first_at(f, n, level_at(b0, peak, 0.5));
  if (i10 >= n) i10 = 0;
  if (i50 >= n || i50 < i10) i50 = i10;
  /* the samples well before the rise: ahead of 10 % of the peak by the rise from 10 % to 50 % again */
  o->end = t[i10] - fmax(t[i50] - t[i10], t[1] - t[0]);
  while (o->samples < n && t[o->samples] < o->end) o->samples++;
  if (after) after_contact(t, f, n, b0, peak, o);
  /* the baseline from the samples before the contact, or after it when those are too few (a short lead-in) */
  if (o->samples >= FITCMD_PRECONTACT_MIN || o->samples_after >= FITCMD_PRECONTACT_MIN) {
    if (baseline_fit(t, f, n, o)) return -1;
  } else {
    o->drift_estimate = 0;
    if (fitcmd_noise_from_differences(f, n, &o->noise)) return -1;
  }
  o->peak = peak - o->baseline_offset;
  /* a noise-free trace: its noise is taken as 0.01 % of the peak, below any load cell's resolution */
  if (!(o->noise > FITCMD_NOISE_FLOOR * fabs(o->peak))) o->noise = fmax(FITCMD_NOISE_FLOOR * fabs(o->peak), 1e-9);
  o->threshold = fmax(4 * o->noise, 0.02 * o->peak);
  o->onset = fitcmd_rise_time(t, f, i10, o->baseline_offset, o->baseline_drift, o->threshold);
  return 0;
}
