/* tests/test_uncertainty.c: distributions, Latin hypercube samples, percentiles and Sobol' indices against
 * their definitions and closed forms (linear model, Ishigami function). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "explorer/study/uncertainty.h"

static void assert_near(double actual, double expected, double tolerance) {
  if (!(fabs(actual - expected) <= tolerance))
    fail_msg("expected %.12g, got %.12g (tolerance %g)", expected, actual, tolerance);
}

/* Each column holds one value in each of the n strata, inside (0, 1); the same seed and stream give the
 * same sample, another stream another one. */
static void latin_hypercube_strata(void **state) {
  (void)state;
  enum { N = 257, D = 5 };
  static double u[N * D], v[N * D], w[N * D];
  char msg[128];
  assert_int_equal(unc_latin_hypercube(N, D, 7, 0, u, msg, sizeof msg), 0);
  assert_int_equal(unc_latin_hypercube(N, D, 7, 0, v, msg, sizeof msg), 0);
  assert_int_equal(unc_latin_hypercube(N, D, 7, 1, w, msg, sizeof msg), 0);
  assert_memory_equal(u, v, sizeof u);
  assert_true(memcmp(u, w, sizeof u) != 0);
  for (int j = 0; j < D; j++) {
    int seen[N] = {0};
    for (int k = 0; k < N; k++) {
      double x = u[k * D + j];
      assert_true(x > 0 && x < 1);
      seen[(int)floor(x * N)]++;
    }
    for (int s = 0; s < N; s++) assert_int_equal(seen[s], 1);
  }
  assert_int_equal(unc_latin_hypercube(0, D, 7, 0, u, msg, sizeof msg), -1);
}

/* Quantiles against closed forms; a lognormal's sampled mean and coefficient of variation are the ones
 * asked for. */
static void distributions(void **state) {
  (void)state;
  unc_distribution uni = {UNC_UNIFORM, 2, 6}, nor = {UNC_NORMAL, 10, 2}, logn = {UNC_LOGNORMAL, 3, 0.2};
  assert_near(unc_quantile(&uni, 0.25), 3.0, 1e-12);
  assert_near(unc_quantile(&nor, 0.975), 10 + 2 * 1.959963984540054, 1e-9);
  assert_near(unc_quantile(&nor, 0.5), 10.0, 1e-12);
  enum { N = 20000 };
  static double u[N];
  char msg[128];
  assert_int_equal(unc_latin_hypercube(N, 1, 3, 0, u, msg, sizeof msg), 0);
  double sum = 0, sum2 = 0;
  for (int k = 0; k < N; k++) {
    double x = unc_quantile(&logn, u[k]);
    sum += x, sum2 += x * x;
  }
  double mean = sum / N, sd = sqrt(sum2 / N - mean * mean);
  assert_near(mean, 3.0, 3e-3);
  assert_near(sd / mean, 0.2, 2e-3);
  unc_distribution rel = unc_relative(UNC_UNIFORM, 25e3, 0.3);
  assert_near(rel.a, 17.5e3, 1e-9);
  assert_near(rel.b, 32.5e3, 1e-9);
  double lo, hi;
  unc_range(&nor, 0.025, &lo, &hi);
  assert_near(hi - lo, 4 * 1.959963984540054, 1e-9);
}

static void bad_distributions(void **state) {
  (void)state;
  char msg[128];
  unc_distribution bad[] = {{UNC_UNIFORM, 3, 1}, {UNC_NORMAL, 1, -1}, {UNC_LOGNORMAL, -2, 0.1}, {UNC_NORMAL, NAN, 1}};
  for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
    assert_int_equal(unc_check(&bad[k], "pad_stiffness", msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "pad_stiffness"));
  }
  unc_distribution ok = {UNC_UNIFORM, 1, 1};
  assert_int_equal(unc_check(&ok, "x", msg, sizeof msg), 0);
}

typedef double (*model_fn)(const double *x);

static double linear(const double *x) { return 1.0 * x[0] + 2.0 * x[1] + 3.0 * x[2]; }

static double ishigami(const double *x) { return sin(x[0]) + 7 * pow(sin(x[1]), 2) + 0.1 * pow(x[2], 4) * sin(x[0]); }

/* Sobol' indices of f on the box [lo, hi]^3 from a Saltelli design of n rows. */
static void sobol_of(model_fn f, double lo, double hi, size_t n, double first[3], double total[3]) {
  enum { D = 3 };
  double *u = malloc(n * 2 * D * sizeof *u), *fa = malloc(n * sizeof *fa), *fb = malloc(n * sizeof *fb),
         *fab = malloc(n * D * sizeof *fab);
  char msg[128];
  assert_int_equal(unc_latin_hypercube(n, 2 * D, 11, 0, u, msg, sizeof msg), 0);
  for (size_t j = 0; j < n; j++) {
    double a[D], b[D], ab[D];
    for (int k = 0; k < D; k++) a[k] = lo + (hi - lo) * u[j * 2 * D + k], b[k] = lo + (hi - lo) * u[j * 2 * D + D + k];
    fa[j] = f(a), fb[j] = f(b);
    for (int i = 0; i < D; i++) {
      unc_saltelli_row(a, b, D, (size_t)i, ab);
      fab[(size_t)i * n + j] = f(ab);
    }
  }
  unc_sobol_info info;
  assert_int_equal(unc_sobol(fa, fb, fab, n, D, first, total, &info, msg, sizeof msg), 0);
  assert_int_equal(info.used, n);
  free(u), free(fa), free(fb), free(fab);
}

/* A linear model of independent inputs: S_i = ST_i = c_i^2 / sum c^2 (1/14, 4/14, 9/14). */
static void sobol_linear(void **state) {
  (void)state;
  double first[3], total[3], c[3] = {1, 2, 3};
  sobol_of(linear, 0, 1, 20000, first, total);
  for (int i = 0; i < 3; i++) {
    assert_near(first[i], c[i] * c[i] / 14, 0.02);
    assert_near(total[i], c[i] * c[i] / 14, 0.02);
  }
}

/* The Ishigami function (a = 7, b = 0.1) on [-pi, pi]^3: S = (0.3139, 0.4424, 0), ST = (0.5576, 0.4424,
 * 0.2437) (Saltelli et al. 2010, closed form); x3 acts only through its interaction with x1. */
static void sobol_ishigami(void **state) {
  (void)state;
  double first[3], total[3];
  const double s[3] = {0.3139, 0.4424, 0.0}, st[3] = {0.5576, 0.4424, 0.2437};
  sobol_of(ishigami, -M_PI, M_PI, 40000, first, total);
  for (int i = 0; i < 3; i++) {
    assert_near(first[i], s[i], 0.03);
    assert_near(total[i], st[i], 0.03);
  }
}

/* A constant output has no variance to share: indices undefined (NAN), not 0, which would read "does not
 * matter"; rows with a failed (NaN) output are left out. */
static void sobol_degenerate(void **state) {
  (void)state;
  double fa[4] = {2, 2, NAN, 2}, fb[4] = {2, 2, 2, 2}, fab[8] = {2, 2, 2, 2, 2, 2, 2, 2}, first[2], total[2];
  unc_sobol_info info;
  char msg[128];
  assert_int_equal(unc_sobol(fa, fb, fab, 4, 2, first, total, &info, msg, sizeof msg), 0);
  assert_int_equal(info.used, 3);
  assert_true(info.variance == 0 && isnan(first[0]) && isnan(total[1]));
  double one[1] = {NAN};
  assert_int_equal(unc_sobol(one, one, one, 1, 1, first, total, &info, msg, sizeof msg), -1);
}

/* Percentiles of the finite values, ordered; none gives NAN. */
static void percentiles(void **state) {
  (void)state;
  double x[] = {5, NAN, 1, 4, 2, 3, INFINITY}, p[] = {0.05, 0.5, 0.95}, q[3];
  assert_int_equal(unc_percentiles(x, 7, p, 3, q), 5);
  assert_near(q[1], 3.0, 1e-12);
  assert_true(q[0] <= q[1] && q[1] <= q[2]);
  assert_near(q[0], 1.2, 1e-12);
  double none[] = {NAN};
  assert_int_equal(unc_percentiles(none, 1, p, 3, q), 0);
  assert_true(isnan(q[0]) && isnan(q[2]));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(latin_hypercube_strata), cmocka_unit_test(distributions), cmocka_unit_test(bad_distributions),
      cmocka_unit_test(sobol_linear),           cmocka_unit_test(sobol_ishigami), cmocka_unit_test(sobol_degenerate),
      cmocka_unit_test(percentiles),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
