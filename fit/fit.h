/* fit/fit.h: identifying model parameters (the PFMD's c_D, d_D, c_S, ...) from measured traces with Ceres.
 *
 * A problem holds N traces, each a set of samples (x_i, F_i): force over time for an impact or drop test,
 * or force over displacement for a quasi-static compression test. The forward model is a C callback
 * (fit_model_fn): fit/ knows nothing of the physics behind it (design.md §2). Residuals are
 *     r_i = w_k (F_i - F_model(x_i - tau_k; theta))
 * with w_k the trace's weight and tau_k its time offset (time traces; 0 and fixed unless fitted).
 *
 * Life cycle (as SUNDIALS'): fit_create, fit_add_parameter for every model parameter (fitted or fixed),
 * fit_add_trace for every trace, fit_set_options (optional), fit_solve (as often as wanted), fit_free.
 *
 * Derivatives are forward (or central) differences computed by fit/ itself, one model call per side,
 * bound-aware (one-sided at a bound), in the scaled variables value / scale (the baseline's are exact).
 * At the solution the steps are chosen again, from the estimates instead of the start values: first
 * covariance_step relative to each estimate, which gives provisional standard errors; then each
 * parameter's standard error itself (within covariance_step and 10 % of the estimate), the scale at which
 * the traces resolve it, so that a model with small jumps in a parameter (contact events moving by a
 * time step) is differenced across them rather than into one. The standard errors come from that central
 * Jacobian; they are recomputed from one at steps check_step_ratio times smaller, and a parameter whose
 * standard error then changes by more than jacobian_tolerance is flagged step_sensitive. A simulated forward model
 * must be a smooth function of the parameters for this to work: use a fixed time step, not one chosen
 * from the parameters, and sample it at the measured x by interpolation, not by detected features.
 *
 * Standard errors come from ceres::Covariance of the weighted problem at the solution, scaled by the
 * reduced chi-square s^2 = sum (w r)^2 / (N - p) (1 when the weights are the true noise): they assume
 * independent residuals within a trace. The quality statistics (R^2, Durbin-Watson, the largest
 * systematic residual) say when that assumption, or the model, does not hold.
 *
 * Every function returns a status and never exits; Ceres is called only with validated input (its
 * CHECKs abort) and every C++ exception is caught at the boundary (fit/fit_ceres.cpp).
 */
#ifndef FIT_FIT_H
#define FIT_FIT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status of every fit call that can fail; 0 is success. */
typedef enum {
  FIT_OK = 0,
  FIT_ERR_INVALID = 1, /* an argument is out of range; the message names it */
  FIT_ERR_NOMEM = 2,   /* an allocation failed */
  FIT_ERR_MODEL = 3,   /* the forward model failed at the initial values (its message is passed on) */
  FIT_ERR_SOLVER = 4   /* Ceres failed or raised an error (caught at the adapter boundary) */
} fit_status;

/* What a trace's abscissa x is. */
typedef enum {
  FIT_TRACE_TIME = 0,        /* x = time [s] of an impact or drop test; may have a time offset     */
  FIT_TRACE_DISPLACEMENT = 1 /* x = displacement [m] of a quasi-static compression test            */
} fit_trace_kind;

/* Robust loss applied to each residual (in newtons after weighting): rho(r^2) of Ceres. */
typedef enum {
  FIT_LOSS_NONE = 0,   /* least squares */
  FIT_LOSS_HUBER = 1,  /* quadratic up to loss_scale, linear beyond */
  FIT_LOSS_CAUCHY = 2  /* log(1 + (r / loss_scale)^2) */
} fit_loss;

/* Finite-difference scheme of the Jacobian. */
typedef enum {
  FIT_DIFF_CENTRAL = 0, /* (f(x + h) - f(x - h)) / 2h: 2 model calls per parameter and trace */
  FIT_DIFF_FORWARD = 1  /* (f(x + h) - f(x)) / h: 1 model call per parameter and trace        */
} fit_difference;

/* The forward model. For trace number `trace` (in the order added) and the values of all model
 * parameters `params` (n_params of them, in the order added, fitted and fixed alike), writes the model
 * force [N] at each of the n abscissae `x` into `out`. Time traces get x already shifted by the trace's
 * offset (x_i - tau). Returns 0, or nonzero with one line in msg (msg_size > 0) when the model cannot be
 * evaluated there (the solver then treats the point as infeasible and steps back). */
typedef int (*fit_model_fn)(void *user, size_t trace, const double *params, size_t n_params, const double *x,
                            size_t n, double *out, char *msg, size_t msg_size);

/* One model parameter. Fill with fit_parameter_default(), then set name, unit, value and what differs. */
typedef struct {
  const char *name;  /* e.g. "pad_stiffness"; copied; not NULL, unique                                    */
  const char *unit;  /* SI unit for reports, e.g. "N/m"; copied; may be NULL                              */
  double value;      /* initial value, or the value when fixed (SI)                                       */
  double lower;      /* bounds (SI); -INFINITY / INFINITY for none; lower <= value <= upper                */
  double upper;
  double scale;      /* typical magnitude: the solver works on value / scale; 0: |value|, or 1 if 0        */
  double step;       /* finite-difference step (SI) of every Jacobian; 0: the options' relative steps x scale */
  int fitted;        /* 1: estimated; 0: fixed at value                                                   */
} fit_parameter;

/* One trace. Fill with fit_trace_default(), then set kind, name, x, force, n and what differs. */
typedef struct {
  fit_trace_kind kind;
  const char *name;       /* for reports and messages, e.g. the file name; copied; may be NULL          */
  const double *x;        /* n abscissae (time [s] or displacement [m]), strictly increasing; copied     */
  const double *force;    /* n measured forces [N]; copied                                                */
  size_t n;
  double weight;          /* residuals are multiplied by it (e.g. 1 / noise of this trace); > 0; default 1 */
  /* time traces only: the offset tau [s] of the measured time axis against the model's */
  int fit_offset;         /* 1: tau is estimated (parameter "time_offset[k]"), 0: fixed at offset        */
  double offset;          /* initial or fixed tau [s]; default 0                                         */
  double offset_lower;    /* bounds of tau [s]; default -INFINITY, INFINITY                              */
  double offset_upper;
  double offset_scale;    /* typical magnitude [s]; 0: the median sample interval                        */
  double offset_step;     /* finite-difference step [s]; 0: the options' relative steps x offset_scale   */
  /* the baseline b + s (x - x[0]) added to the model (any trace kind) */
  int fit_baseline_offset;  /* 1: b is estimated (parameter "baseline_offset[k]"), 0: fixed              */
  double baseline_offset;   /* initial or fixed b [N]; default 0                                        */
  int fit_baseline_drift;   /* 1: s is estimated (parameter "baseline_drift[k]"), 0: fixed              */
  double baseline_drift;    /* initial or fixed s [N/s for time traces, N/m for displacement]; default 0 */
  int clip_at_zero;         /* 1: the device reads negative forces as 0, so model + baseline is cut at 0 too
                               (a negative drift would otherwise bias the fit where it is cut); default 0 */
} fit_trace;

/* Solver options. Fill with fit_options_default(). */
typedef struct {
  fit_loss loss;
  double loss_scale;          /* [N] where the robust loss bends; > 0 with a loss                         */
  fit_difference difference; /* of the Jacobians while iterating                                          */
  double relative_step;       /* their step in scaled variables (h = relative_step x scale)                */
  double covariance_step;     /* the step of the central-difference Jacobian at the solution, from which
                                 the standard errors come (scaled, like relative_step)                     */
  int max_iterations;         /* of Levenberg-Marquardt                                                     */
  double function_tolerance;  /* Ceres: stop when the cost changes by less than this fraction             */
  double gradient_tolerance;  /* Ceres: max-norm of the projected gradient                                 */
  double parameter_tolerance; /* Ceres: relative step size                                                 */
  double rank_tolerance;      /* the Jacobian counts as rank deficient when sigma_min / sigma_max of the
                                 scaled Jacobian is below this                                             */
  double correlation_limit;   /* |correlation| above this is reported as not identifiable separately     */
  double check_step_ratio;    /* the check Jacobian at the solution uses steps this many times smaller (> 1) */
  double jacobian_tolerance;  /* a standard error changing by more than this fraction with the check
                                 Jacobian marks the parameter step_sensitive                             */
} fit_options;

/* Why the solver stopped. */
typedef enum {
  FIT_STOP_CONVERGED_FUNCTION = 0,  /* the cost changed by less than function_tolerance                   */
  FIT_STOP_CONVERGED_GRADIENT = 1,  /* the gradient fell below gradient_tolerance                         */
  FIT_STOP_CONVERGED_PARAMETER = 2, /* the step fell below parameter_tolerance                            */
  FIT_STOP_MAX_ITERATIONS = 3,      /* max_iterations reached: the estimates may not have converged        */
  FIT_STOP_FAILURE = 4,             /* the solver could not make progress (see the message)               */
  FIT_STOP_USER = 5                 /* stopped by the model or the caller                                  */
} fit_stop;

/* What an estimate is. */
typedef enum {
  FIT_EST_MODEL = 0,           /* a model parameter                                                       */
  FIT_EST_TIME_OFFSET = 1,     /* a trace's time offset tau [s]                                           */
  FIT_EST_BASELINE_OFFSET = 2, /* a trace's baseline offset b [N]                                         */
  FIT_EST_BASELINE_DRIFT = 3   /* a trace's baseline drift s [N/s or N/m]                                 */
} fit_estimate_kind;

/* One estimated parameter (a model parameter, or a trace's time offset or baseline). */
typedef struct {
  char name[64];        /* "pad_stiffness", or "time_offset[k]", "baseline_offset[k]", "baseline_drift[k]"
                           for trace k (0-based)                                                          */
  char unit[24];        /* SI unit as given ("s" for offsets, "N" and "N/s" or "N/m" for baselines)        */
  fit_estimate_kind kind;
  int model_index;      /* index among the model parameters, or -1                                         */
  int trace_index;      /* trace of a time offset or baseline, or -1                                       */
  double initial;       /* the starting value                                                              */
  double value;         /* the estimate                                                                    */
  double std_error;     /* standard error (NAN when not identifiable)                                      */
  int at_bound;         /* -1 at its lower bound, 1 at its upper bound, else 0                            */
  int identifiable;     /* 0 when in the near-null space of the Jacobian (rank deficiency)                  */
  double jacobian_disagreement; /* |se(h / check_step_ratio) / se(h) - 1|: how much its standard error
                                   depends on the difference step                                         */
  int step_sensitive;   /* 1 when that exceeds jacobian_tolerance: its standard error is uncertain         */
} fit_estimate;

/* Goodness of fit of one trace (residuals e_i = F_i - F_model(x_i), baseline included). */
typedef struct {
  double rms;           /* RMS of e [N] (unweighted)                                                       */
  double r_squared;     /* 1 - SSR / SST of this trace (SST about its mean)                                */
  double peak_measured; /* largest measured force [N]                                                      */
  double durbin_watson; /* sum (e_i - e_{i-1})^2 / sum e_i^2: about 2 for independent residuals, towards 0
                           when neighbours share their sign (a shape the model misses)                     */
  double systematic;    /* largest |moving average of e| over systematic_window samples [N]               */
  double systematic_at; /* the abscissa where it is (x of the trace: s or m, unshifted)                    */
  size_t systematic_window; /* samples averaged (odd)                                                      */
} fit_trace_stats;

/* What a solve returns. Zero-initialise; fit_result_free releases the arrays (reuse is fine). */
typedef struct {
  fit_estimate *estimates;   /* count of them: the fitted model parameters in the order added, then per
                                trace (in order) its fitted time offset, baseline offset, baseline drift */
  size_t count;
  double *correlation;       /* count x count, row-major; NAN where a parameter is not identifiable     */
  double *values;            /* final values of all model parameters (fitted and fixed), in order added */
  size_t value_count;
  fit_trace_stats *traces;   /* one per trace */
  size_t trace_count;
  size_t samples;            /* residuals in all */
  double rms;                /* RMS of all residuals F_i - F_model [N] (unweighted)                     */
  double r_squared;          /* 1 - SSR / SST, SST about each trace's own mean                           */
  double durbin_watson;      /* of the weighted residuals of all traces (each trace's differences)      */
  double residual_std;       /* s = sqrt(sum (w r)^2 / (N - p)) [N]: the noise the standard errors assume */
  double initial_cost;       /* Ceres cost 1/2 sum rho((w r)^2) at the start and the end                 */
  double final_cost;
  int iterations;            /* Levenberg-Marquardt iterations                                           */
  fit_stop stop;
  char stop_message[256];    /* Ceres' own words                                                        */
  long model_calls;          /* calls of the forward model during the solve and the covariance          */
  int rank_deficient;        /* 1 when the Jacobian at the solution is (numerically) rank deficient      */
  double reciprocal_condition; /* sigma_min / sigma_max of the scaled Jacobian at the solution           */
  int correlated;            /* 1 when some |correlation| exceeds correlation_limit                      */
  int step_sensitive;        /* 1 when some estimate is step_sensitive                                   */
  double seconds;            /* wall time of the solve                                                   */
} fit_result;

typedef struct fit_problem fit_problem;

/* Fills *options with the defaults: no loss; forward differences with relative step 1e-6 while
 * iterating and central ones with 1e-4 at the solution (the steps suit a model smooth to ~1e-13
 * relative, as a fixed-step simulation is: forward error ~h, central ~h^2, round-off ~1e-13 / h), the
 * final standard errors checked with steps 3 times smaller, tolerance 25 %; 100 iterations; tolerances 1e-10;
 * rank tolerance 1e-6; correlation limit 0.95. options must not be NULL. */
void fit_options_default(fit_options *options);

/* Fills *parameter: no name, value 0, unbounded, automatic scale and step, fitted. Not NULL. */
void fit_parameter_default(fit_parameter *parameter);

/* Fills *trace: a time trace with no data, weight 1, offset 0 fixed and unbounded, baseline 0 fixed.
 * Not NULL. */
void fit_trace_default(fit_trace *trace);

/* Creates an empty problem with forward model `model` (not NULL) and its `user` pointer (may be NULL).
 * Returns NULL when out of memory or model is NULL, with a message in msg (may be NULL). */
fit_problem *fit_create(fit_model_fn model, void *user, char *msg, size_t msg_size);

/* Frees a problem; NULL is allowed. */
void fit_free(fit_problem *problem);

/* Adds a model parameter (its values are copied). Returns FIT_OK, or FIT_ERR_INVALID with a message for
 * a missing or repeated name, a non-finite value or a value outside its bounds, or FIT_ERR_NOMEM. */
fit_status fit_add_parameter(fit_problem *problem, const fit_parameter *parameter, char *msg, size_t msg_size);

/* Adds a trace (its arrays are copied). Returns FIT_OK, or FIT_ERR_INVALID with a message for fewer
 * than 2 samples, non-finite or non-increasing x, non-finite forces, a bad weight or offset, or
 * FIT_ERR_NOMEM. */
fit_status fit_add_trace(fit_problem *problem, const fit_trace *trace, char *msg, size_t msg_size);

/* Sets the solver options (copied). Returns FIT_OK or FIT_ERR_INVALID with a message naming the option. */
fit_status fit_set_options(fit_problem *problem, const fit_options *options, char *msg, size_t msg_size);

/* Number of model parameters and traces added so far. */
size_t fit_parameter_count(const fit_problem *problem);
size_t fit_trace_count(const fit_problem *problem);

/* Evaluates the forward model at the current values (initial or last solution) for trace `trace` into
 * out (the trace's n values, at its own x shifted by its offset, its baseline added). Returns FIT_OK, FIT_ERR_INVALID or
 * FIT_ERR_MODEL with the model's message. */
fit_status fit_evaluate_trace(fit_problem *problem, size_t trace, double *out, char *msg, size_t msg_size);

/* Solves: estimates, standard errors, correlations, goodness of fit, diagnostics into *result (which
 * must be zeroed or hold an earlier result). Afterwards the problem's values are the estimates. Returns
 * FIT_OK (check result->stop, rank_deficient and correlated), FIT_ERR_INVALID (nothing to fit, fewer
 * residuals than parameters), FIT_ERR_MODEL (the model fails at the initial values), FIT_ERR_NOMEM or
 * FIT_ERR_SOLVER, with a message. */
fit_status fit_solve(fit_problem *problem, fit_result *result, char *msg, size_t msg_size);

/* Frees the arrays of *result (not the struct) and zeroes it; NULL is allowed. */
void fit_result_free(fit_result *result);

/* Short name of a stop reason ("function_tolerance", "gradient_tolerance", "parameter_tolerance",
 * "max_iterations", "failure", "user"); never NULL. */
const char *fit_stop_name(fit_stop stop);

#ifdef __cplusplus
}
#endif

#endif
