/* fit/fit_quality.c: how well a solution describes its traces (fit_internal.h): R^2, the Durbin-Watson
 * statistic and the largest systematic residual per trace, and the same over all traces. Computed from
 * the residuals alone, so that the adapter only hands over the model values. */
#include <math.h>
#include <stdlib.h>

#include "fit/fit_internal.h"

/* Samples averaged to find a systematic residual: about a fiftieth of the trace, odd, 5 to 51. Noise
 * averages down by the root of it, a shape the model misses does not. */
static size_t systematic_window(size_t n) {
  size_t w = n / 50;
  if (w < 5) w = 5;
  if (w > 51) w = 51;
  if (w % 2 == 0) w++;
  return w > n ? (n % 2 ? n : n - 1) : w;
}

/* The largest |moving average| of e[0..n) over w samples into *value, at the centre's abscissa *at. */
static void largest_systematic(const double *e, const double *x, size_t n, size_t w, double *value, double *at) {
  double sum = 0;
  *value = 0;
  *at = x[0];
  for (size_t i = 0; i < n; i++) {
    sum += e[i];
    if (i >= w) sum -= e[i - w];
    if (i + 1 < w) continue;
    double mean = fabs(sum / (double)w);
    if (mean > *value) *value = mean, *at = x[i - w / 2];
  }
}

void fit_trace_quality(const fit_trace_rec *t, const double *model, fit_trace_stats *out, double *ssr, double *sst,
                       double *dw_num) {
  double mean = 0, peak = -INFINITY, r2 = 0, s2 = 0, num = 0, previous = 0;
  double *e = malloc(t->n * sizeof *e);
  for (size_t i = 0; i < t->n; i++) mean += t->force[i], peak = fmax(peak, t->force[i]);
  mean /= (double)t->n;
  for (size_t i = 0; i < t->n; i++) {
    double r = t->force[i] - model[i], d = t->force[i] - mean;
    if (e) e[i] = r;
    r2 += r * r;
    s2 += d * d;
    if (i > 0) num += (r - previous) * (r - previous);
    previous = r;
  }
  out->rms = sqrt(r2 / (double)t->n);
  out->r_squared = s2 > 0 ? 1 - r2 / s2 : NAN;
  out->peak_measured = peak;
  out->durbin_watson = r2 > 0 ? num / r2 : NAN;
  out->systematic_window = systematic_window(t->n);
  out->systematic = NAN;
  out->systematic_at = NAN;
  if (e) largest_systematic(e, t->x, t->n, out->systematic_window, &out->systematic, &out->systematic_at);
  free(e);
  *ssr = r2;
  *sst = s2;
  *dw_num = num;
}
