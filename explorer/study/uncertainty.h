/* explorer/study/uncertainty.h: what a study's `uncertainty:` block needs from statistics — the
 * distributions of uncertain parameters, Latin hypercube samples of them, percentiles, and Sobol'
 * variance-based sensitivity indices from a Saltelli design (design.md §7).
 *
 * Everything is deterministic for a given seed (GSL's MT19937 generator, one stream per use), so a
 * study's samples are the same on every machine, with any number of threads or ranks, and after a resume.
 *
 * Sobol' indices of a model output y = f(x_1 ... x_d) with independent inputs:
 *   first order  S_i  = Var(E[y | x_i]) / Var(y)       (the share of the variance x_i explains alone)
 *   total        ST_i = E[Var(y | x_~i)] / Var(y)      (its share with all its interactions)
 * estimated from two independent sample matrices A and B (n rows each) and the d matrices AB_i (A with
 * column i taken from B): n (d + 2) model runs. Estimators: Saltelli et al. 2010 for S_i, Jansen 1999
 * for ST_i (Saltelli et al., "Variance based sensitivity analysis of model output", Comput. Phys.
 * Commun. 181, 2010, Table 2, (b) and (f)).
 */
#ifndef EXPLORER_UNCERTAINTY_H
#define EXPLORER_UNCERTAINTY_H

#include <stddef.h>

/* The shape of one uncertain parameter's distribution, in the parameter's SI unit. */
typedef enum {
  UNC_UNIFORM = 0,   /* uniform on [a, b], a < b (a == b: the parameter is fixed at a)                */
  UNC_NORMAL = 1,    /* normal with mean a and standard deviation b >= 0                             */
  UNC_LOGNORMAL = 2  /* lognormal with mean a > 0 and coefficient of variation b >= 0 (sd / mean):
                        ln x is normal with sigma^2 = ln(1 + b^2) and mu = ln a - sigma^2 / 2       */
} unc_kind;

/* One parameter's distribution. */
typedef struct {
  unc_kind kind;
  double a, b; /* see unc_kind */
} unc_distribution;

/* The absolute distribution of a relative one around `nominal`: `uniform_relative` f gives
 * [nominal (1 - f), nominal (1 + f)], `normal_relative` f mean nominal and sd |nominal| f,
 * `lognormal_relative` f mean nominal and coefficient of variation f. kind is the shape; f >= 0. */
unc_distribution unc_relative(unc_kind kind, double nominal, double f);

/* Checks a distribution: finite numbers, a <= b for uniform, b >= 0 otherwise, a > 0 for lognormal.
 * Returns 0, or -1 with one line in msg (may be NULL) naming `name`. */
int unc_check(const unc_distribution *d, const char *name, char *msg, size_t msg_size);

/* The quantile (inverse distribution function) of d at probability u in (0, 1). */
double unc_quantile(const unc_distribution *d, double u);

/* The values *lo and *hi with P(x < lo) = P(x > hi) = tail, 0 < tail < 0.5: where all but a share
 * 2 tail of d's values lie, for checks such as "the stiffness stays positive". */
void unc_range(const unc_distribution *d, double tail, double *lo, double *hi);

/* Fills u (n rows of d columns, row-major) with a Latin hypercube sample of the unit cube: in each
 * column, each of the n strata [k/n, (k+1)/n) holds exactly one value, placed at random within it, and
 * the strata are paired across columns at random. `seed` and `stream` choose the random numbers (two
 * streams of one seed are independent). Values lie strictly inside (0, 1). Returns 0, or -1 with msg
 * (n or d zero, or out of memory). */
int unc_latin_hypercube(size_t n, size_t d, unsigned long seed, unsigned long stream, double *u, char *msg,
                        size_t msg_size);

/* The row of AB_i: the row `a` of A with its column i taken from the row `b` of B (d columns each). */
void unc_saltelli_row(const double *a, const double *b, size_t d, size_t i, double *out);

/* Sobol' indices of one output. */
typedef struct {
  size_t used;     /* rows of the design whose outputs are all finite (the estimators use those only) */
  double mean;     /* of y over A and B */
  double variance; /* of y over A and B; 0: the output does not vary, and the indices are NAN         */
} unc_sobol_info;

/* First-order and total indices (first[i], total[i], i < d) from the outputs fa[j] = f(A_j),
 * fb[j] = f(B_j) and fab[i * n + j] = f(AB_i,j), j < n. A row j with any non-finite output is left out
 * of every estimate. Returns 0, or -1 with msg when fewer than 2 rows are usable. */
int unc_sobol(const double *fa, const double *fb, const double *fab, size_t n, size_t d, double *first,
              double *total, unc_sobol_info *info, char *msg, size_t msg_size);

/* The quantiles q[k] (probabilities p[k] in [0, 1], k < count) of the finite values of x[0..n), by
 * linear interpolation between order statistics (GSL's gsl_stats_quantile_from_sorted_data). Returns
 * the number of finite values used; with none (or out of memory), every q[k] is NAN. */
size_t unc_percentiles(const double *x, size_t n, const double *p, size_t count, double *q);

#endif
