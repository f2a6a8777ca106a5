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

/* The first sample at or above `level` (n when none). */
static size_t first_at(const double *f, size_t n, double level) {
  for (size_t i = 0; i < n; i++)
    if (f[i] >= level) return i;
  return n;
}

/* Least-squares line b + s (t - t0) through samples [0, m) with the standard deviation of its residuals
 * and the standard error of s. */
static void line_fit(const double *t, const double *f, size_t m, fitcmd_precontact *o) {
  double mt = 0, mf = 0, stt = 0, stf = 0, ss = 0;
  for (size_t i = 0; i < m; i++) mt += t[i] - t[0], mf += f[i];
  mt /= (double)m;
  mf /= (double)m;
  for (size_t i = 0; i < m; i++) {
    double dt = t[i] - t[0] - mt;
    stt += dt * dt;
    stf += dt * (f[i] - mf);
  }
  double s = stt > 0 ? stf / stt : 0, b = mf - s * mt;
  for (size_t i = 0; i < m; i++) {
    double e = f[i] - b - s * (t[i] - t[0]);
    ss += e * e;
  }
  o->noise = sqrt(ss / (double)(m - 2));
  o->drift_estimate = s;
  o->drift_std_error = stt > 0 ? o->noise / sqrt(stt) : NAN;
  int significant = fabs(s) > FITCMD_DRIFT_SIGNIFICANCE * o->drift_std_error;
  o->baseline_drift = significant ? s : 0;
  o->baseline_offset = significant ? b : mf;
}

int fitcmd_precontact_analyse(const double *t, const double *f, size_t n, fitcmd_precontact *o) {
  *o = (fitcmd_precontact){.drift_std_error = NAN};
  double peak = -INFINITY;
  for (size_t i = 0; i < n; i++) peak = fmax(peak, f[i]);
  size_t i10 = first_at(f, n, 0.1 * peak), i50 = first_at(f, n, 0.5 * peak);
  if (i10 >= n) i10 = 0;
  if (i50 >= n || i50 < i10) i50 = i10;
  /* the samples well before the rise: ahead of 10 % of the peak by the rise from 10 % to 50 % again */
  o->end = t[i10] - fmax(t[i50] - t[i10], t[1] - t[0]);
  while (o->samples < n && t[o->samples] < o->end) o->samples++;
  if (o->samples >= FITCMD_PRECONTACT_MIN) {
    line_fit(t, f, o->samples, o);
    o->noise_from_precontact = 1;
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
