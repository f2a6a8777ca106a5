/* fit/fit_internal.h: the problem as fit.c builds it and fit_ceres.cpp solves it (not a public header). */
#ifndef FIT_FIT_INTERNAL_H
#define FIT_FIT_INTERNAL_H

#include "fit/fit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A model parameter as stored: fit_parameter with owned strings. */
typedef struct {
  char *name;
  char *unit;
  double value, lower, upper, scale, step;
  int fitted;
} fit_param_rec;

/* A trace as stored: fit_trace with owned arrays. */
typedef struct {
  fit_trace_kind kind;
  char *name;
  double *x, *force;
  size_t n;
  double weight;
  int fit_offset;
  double offset, offset_lower, offset_upper, offset_scale, offset_step;
  int fit_baseline_offset, fit_baseline_drift, clip_at_zero;
  double baseline_offset, baseline_drift; /* b [N] and s [N per unit of x] of b + s (x - x[0]) */
  double force_scale;                     /* scale of b: the largest |force| (1 N if all are 0) */
  double *shifted;   /* scratch: x - offset, n of them */
} fit_trace_rec;

struct fit_problem {
  fit_model_fn model;
  void *user;
  fit_param_rec *params;
  size_t param_count, param_capacity;
  fit_trace_rec *traces;
  size_t trace_count, trace_capacity;
  fit_options options;
  long model_calls;
};

/* Calls the forward model for trace k with all model parameters `values` and offset tau into out.
 * Returns 0 or nonzero with the model's message in msg. Counts the call. */
int fit_call_model(fit_problem *p, size_t k, const double *values, double tau, double *out, char *msg,
                   size_t msg_size);

/* Scale of a parameter or of trace k's offset: the solver's variable is value / scale. */
double fit_param_scale(const fit_param_rec *param);
double fit_offset_scale(const fit_trace_rec *trace);

/* The baseline b + s (x_i - x_0) of trace t at its sample i [N]. */
double fit_baseline_at(const fit_trace_rec *trace, double b, double s, size_t i);

/* The quality of trace t's fit by `model` (its n values, baseline included) into *out; its sum of squared
 * residuals, squares about its mean and squared residual differences into *ssr, *sst, *dw_num
 * (unweighted). fit_quality.c. */
void fit_trace_quality(const fit_trace_rec *trace, const double *model, fit_trace_stats *out, double *ssr,
                       double *sst, double *dw_num);

#ifdef __cplusplus
}
#endif

#endif
