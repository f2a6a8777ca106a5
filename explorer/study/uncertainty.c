/* explorer/study/uncertainty.c: distributions, Latin hypercube samples, percentiles and Sobol' indices
 * (uncertainty.h states the estimators and their sources). */
#include "explorer/study/uncertainty.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

#include "base/error.h"

unc_distribution unc_relative(unc_kind kind, double nominal, double f) {
  switch (kind) {
    case UNC_UNIFORM: {
      double lo = nominal * (1 - f), hi = nominal * (1 + f);
      return (unc_distribution){UNC_UNIFORM, fmin(lo, hi), fmax(lo, hi)};
    }
    case UNC_NORMAL: return (unc_distribution){UNC_NORMAL, nominal, fabs(nominal) * f};
    default: return (unc_distribution){UNC_LOGNORMAL, nominal, f};
  }
}

int unc_check(const unc_distribution *d, const char *name, char *msg, size_t size) {
  if (!isfinite(d->a) || !isfinite(d->b)) return err_set(msg, size, -1, "%s: the distribution's numbers must be finite", name);
  if (d->kind == UNC_UNIFORM && d->a > d->b)
    return err_set(msg, size, -1, "%s: uniform needs lo <= hi, got [%g, %g]", name, d->a, d->b);
  if (d->kind != UNC_UNIFORM && d->b < 0) return err_set(msg, size, -1, "%s: a spread must be >= 0, got %g", name, d->b);
  if (d->kind == UNC_LOGNORMAL && !(d->a > 0))
    return err_set(msg, size, -1, "%s: a lognormal distribution needs a positive mean, got %g", name, d->a);
  if (d->kind > UNC_LOGNORMAL) return err_set(msg, size, -1, "%s: unknown distribution", name);
  return 0;
}

/* sigma and mu of ln x for a lognormal of mean m and coefficient of variation cv. */
static void lognormal_parameters(double m, double cv, double *mu, double *sigma) {
  *sigma = sqrt(log1p(cv * cv));
  *mu = log(m) - 0.5 * *sigma * *sigma;
}

double unc_quantile(const unc_distribution *d, double u) {
  switch (d->kind) {
    case UNC_UNIFORM: return d->a + u * (d->b - d->a);
    case UNC_NORMAL: return d->b > 0 ? d->a + gsl_cdf_gaussian_Pinv(u, d->b) : d->a;
    default: {
      double mu, sigma;
      lognormal_parameters(d->a, d->b, &mu, &sigma);
      return sigma > 0 ? gsl_cdf_lognormal_Pinv(u, mu, sigma) : d->a;
    }
  }
}

void unc_range(const unc_distribution *d, double tail, double *lo, double *hi) {
  *lo = unc_quantile(d, tail);
  *hi = unc_quantile(d, 1 - tail);
}

int unc_latin_hypercube(size_t n, size_t d, unsigned long seed, unsigned long stream, double *u, char *msg,
                        size_t size) {
  if (n == 0 || d == 0) return err_set(msg, size, -1, "a Latin hypercube needs at least one sample and one column");
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  size_t *strata = malloc(n * sizeof *strata);
  if (!r || !strata) {
    gsl_rng_free(r);
    free(strata);
    return err_set(msg, size, -1, "out of memory sampling %zu x %zu", n, d);
  }
  /* one generator state per (seed, stream): MT19937 seeded from a mix of both, so streams differ */
  gsl_rng_set(r, seed * 2654435761ul + stream * 40503ul + 1);
  for (size_t j = 0; j < d; j++) {
    for (size_t k = 0; k < n; k++) strata[k] = k;
    gsl_ran_shuffle(r, strata, n, sizeof *strata);
    for (size_t k = 0; k < n; k++) {
      double w = gsl_rng_uniform_pos(r); /* in (0, 1): never on a stratum's edge, so u stays in (0, 1) */
      u[k * d + j] = ((double)strata[k] + w) / (double)n;
    }
  }
  gsl_rng_free(r);
  free(strata);
  return 0;
}

void unc_saltelli_row(const double *a, const double *b, size_t d, size_t i, double *out) {
  for (size_t k = 0; k < d; k++) out[k] = k == i ? b[k] : a[k];
}

/* 1 when row j's outputs are all finite. */
static int row_usable(const double *fa, const double *fb, const double *fab, size_t n, size_t d, size_t j) {
  if (!isfinite(fa[j]) || !isfinite(fb[j])) return 0;
  for (size_t i = 0; i < d; i++)
    if (!isfinite(fab[i * n + j])) return 0;
  return 1;
}

int unc_sobol(const double *fa, const double *fb, const double *fab, size_t n, size_t d, double *first,
              double *total, unc_sobol_info *info, char *msg, size_t size) {
  size_t used = 0;
  double sum = 0, sum2 = 0;
  for (size_t j = 0; j < n; j++)
    if (row_usable(fa, fb, fab, n, d, j)) used++, sum += fa[j] + fb[j];
  if (used < 2) return err_set(msg, size, -1, "Sobol' indices need at least 2 complete rows, got %zu", used);
  double mean = sum / (2.0 * used);
  for (size_t j = 0; j < n; j++)
    if (row_usable(fa, fb, fab, n, d, j)) sum2 += (fa[j] - mean) * (fa[j] - mean) + (fb[j] - mean) * (fb[j] - mean);
  double var = sum2 / (2.0 * used - 1);
  for (size_t i = 0; i < d; i++) {
    double s = 0, t = 0;
    for (size_t j = 0; j < n; j++) {
      if (!row_usable(fa, fb, fab, n, d, j)) continue;
      double ab = fab[i * n + j];
      s += fb[j] * (ab - fa[j]);           /* Saltelli 2010 */
      t += (fa[j] - ab) * (fa[j] - ab);    /* Jansen 1999 */
    }
    first[i] = var > 0 ? s / used / var : NAN; /* no variance to share: undefined, not "does not matter" */
    total[i] = var > 0 ? t / (2.0 * used) / var : NAN;
  }
  if (info) *info = (unc_sobol_info){used, mean, var};
  return 0;
}

size_t unc_percentiles(const double *x, size_t n, const double *p, size_t count, double *q) {
  double *v = malloc((n + 1) * sizeof *v);
  size_t m = 0;
  for (size_t k = 0; v && k < n; k++)
    if (isfinite(x[k])) v[m++] = x[k];
  if (v) gsl_sort(v, 1, m);
  for (size_t k = 0; k < count; k++) q[k] = m ? gsl_stats_quantile_from_sorted_data(v, 1, m, p[k]) : NAN;
  free(v);
  return m;
}
