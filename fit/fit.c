/* fit/fit.c: building a fit problem and checking its input (the C side of fit/fit.h; fit_ceres.cpp
 * solves it). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "fit/fit_internal.h"

void fit_options_default(fit_options *o) {
  *o = (fit_options){
      .loss = FIT_LOSS_NONE,
      .loss_scale = 1.0,
      .difference = FIT_DIFF_FORWARD,
      .relative_step = 1e-6,
      .covariance_step = 1e-4,
      .max_iterations = 100,
      .function_tolerance = 1e-10,
      .gradient_tolerance = 1e-10,
      .parameter_tolerance = 1e-10,
      .rank_tolerance = 1e-6,
      .correlation_limit = 0.95,
      .check_step_ratio = 3,
      .jacobian_tolerance = 0.25,
  };
}

void fit_parameter_default(fit_parameter *p) {
  *p = (fit_parameter){.name = NULL, .unit = NULL, .value = 0, .lower = -INFINITY, .upper = INFINITY,
                       .scale = 0, .step = 0, .fitted = 1};
}

void fit_trace_default(fit_trace *t) {
  *t = (fit_trace){.kind = FIT_TRACE_TIME, .weight = 1.0, .offset_lower = -INFINITY, .offset_upper = INFINITY};
}

fit_problem *fit_create(fit_model_fn model, void *user, char *msg, size_t size) {
  if (!model) {
    err_set(msg, size, FIT_ERR_INVALID, "fit_create: no forward model");
    return NULL;
  }
  fit_problem *p = calloc(1, sizeof *p);
  if (!p) {
    err_set(msg, size, FIT_ERR_NOMEM, "out of memory creating the fit problem");
    return NULL;
  }
  p->model = model;
  p->user = user;
  fit_options_default(&p->options);
  return p;
}

void fit_free(fit_problem *p) {
  if (!p) return;
  for (size_t i = 0; i < p->param_count; i++) {
    free(p->params[i].name);
    free(p->params[i].unit);
  }
  for (size_t k = 0; k < p->trace_count; k++) {
    fit_trace_rec *t = &p->traces[k];
    free(t->name);
    free(t->x);
    free(t->force);
    free(t->shifted);
  }
  free(p->params);
  free(p->traces);
  free(p);
}

static char *copy_text(const char *s) {
  if (!s) return NULL;
  size_t n = strlen(s) + 1;
  char *c = malloc(n);
  if (c) memcpy(c, s, n);
  return c;
}

/* 1 when lower <= value <= upper with value finite and the bounds not NaN, lower < upper. */
static int bounded(double value, double lower, double upper) {
  return isfinite(value) && !isnan(lower) && !isnan(upper) && lower < upper && value >= lower && value <= upper;
}

fit_status fit_add_parameter(fit_problem *p, const fit_parameter *in, char *msg, size_t size) {
  if (!p || !in) return err_set(msg, size, FIT_ERR_INVALID, "fit_add_parameter: NULL argument");
  if (!in->name || !in->name[0] || strlen(in->name) >= sizeof(((fit_estimate *)0)->name) - 16)
    return err_set(msg, size, FIT_ERR_INVALID, "a parameter needs a name of 1 to 47 characters");
  for (size_t i = 0; i < p->param_count; i++)
    if (strcmp(p->params[i].name, in->name) == 0)
      return err_set(msg, size, FIT_ERR_INVALID, "parameter '%s' is given twice", in->name);
  if (!bounded(in->value, in->lower, in->upper))
    return err_set(msg, size, FIT_ERR_INVALID,
                    "parameter '%s': the value %g must be finite and lie within its bounds [%g, %g]", in->name,
                    in->value, in->lower, in->upper);
  if (!(isfinite(in->scale) && in->scale >= 0) || !(isfinite(in->step) && in->step >= 0))
    return err_set(msg, size, FIT_ERR_INVALID, "parameter '%s': scale and step must be finite and >= 0",
                    in->name);
  if (p->param_count == p->param_capacity) {
    size_t cap = p->param_capacity ? 2 * p->param_capacity : 8;
    fit_param_rec *grown = realloc(p->params, cap * sizeof *grown);
    if (!grown) return err_set(msg, size, FIT_ERR_NOMEM, "out of memory");
    p->params = grown;
    p->param_capacity = cap;
  }
  fit_param_rec r = {.name = copy_text(in->name), .unit = copy_text(in->unit ? in->unit : ""),
                     .value = in->value, .lower = in->lower, .upper = in->upper, .scale = in->scale,
                     .step = in->step, .fitted = in->fitted != 0};
  if (!r.name || !r.unit) {
    free(r.name);
    free(r.unit);
    return err_set(msg, size, FIT_ERR_NOMEM, "out of memory");
  }
  p->params[p->param_count++] = r;
  return FIT_OK;
}

static int compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Median of the sample intervals of x (n >= 2); 0 when out of memory. */
static double median_interval(const double *x, size_t n) {
  double *d = malloc((n - 1) * sizeof *d);
  if (!d) return 0;
  for (size_t i = 0; i + 1 < n; i++) d[i] = x[i + 1] - x[i];
  qsort(d, n - 1, sizeof *d, compare_doubles);
  double m = d[(n - 1) / 2];
  free(d);
  return m;
}

fit_status fit_add_trace(fit_problem *p, const fit_trace *in, char *msg, size_t size) {
  if (!p || !in) return err_set(msg, size, FIT_ERR_INVALID, "fit_add_trace: NULL argument");
  const char *name = in->name ? in->name : "trace";
  if (in->kind != FIT_TRACE_TIME && in->kind != FIT_TRACE_DISPLACEMENT)
    return err_set(msg, size, FIT_ERR_INVALID, "%s: unknown trace kind", name);
  if (in->n < 2 || !in->x || !in->force)
    return err_set(msg, size, FIT_ERR_INVALID, "%s: a trace needs at least 2 samples", name);
  for (size_t i = 0; i < in->n; i++) {
    if (!isfinite(in->x[i]) || !isfinite(in->force[i]))
      return err_set(msg, size, FIT_ERR_INVALID, "%s: sample %zu is not finite", name, i + 1);
    if (i > 0 && !(in->x[i] > in->x[i - 1]))
      return err_set(msg, size, FIT_ERR_INVALID, "%s: %s must increase strictly (sample %zu)", name,
                      in->kind == FIT_TRACE_TIME ? "time" : "displacement", i + 1);
  }
  if (!(isfinite(in->weight) && in->weight > 0))
    return err_set(msg, size, FIT_ERR_INVALID, "%s: the weight must be positive (got %g)", name, in->weight);
  if (in->kind == FIT_TRACE_DISPLACEMENT && (in->fit_offset || in->offset != 0))
    return err_set(msg, size, FIT_ERR_INVALID, "%s: a compression test has no time offset", name);
  if (!bounded(in->offset, in->offset_lower, in->offset_upper))
    return err_set(msg, size, FIT_ERR_INVALID, "%s: the time offset %g s must be finite and lie within [%g, %g] s",
                    name, in->offset, in->offset_lower, in->offset_upper);
  if (!(isfinite(in->offset_scale) && in->offset_scale >= 0) || !(isfinite(in->offset_step) && in->offset_step >= 0))
    return err_set(msg, size, FIT_ERR_INVALID, "%s: offset scale and step must be finite and >= 0", name);
  if (!isfinite(in->baseline_offset) || !isfinite(in->baseline_drift))
    return err_set(msg, size, FIT_ERR_INVALID, "%s: the baseline offset and drift must be finite", name);
  if (p->trace_count == p->trace_capacity) {
    size_t cap = p->trace_capacity ? 2 * p->trace_capacity : 4;
    fit_trace_rec *grown = realloc(p->traces, cap * sizeof *grown);
    if (!grown) return err_set(msg, size, FIT_ERR_NOMEM, "out of memory");
    p->traces = grown;
    p->trace_capacity = cap;
  }
  fit_trace_rec r = {.kind = in->kind, .name = copy_text(name), .n = in->n, .weight = in->weight,
                     .fit_offset = in->fit_offset != 0, .offset = in->offset, .offset_lower = in->offset_lower,
                     .offset_upper = in->offset_upper, .offset_scale = in->offset_scale,
                     .offset_step = in->offset_step, .fit_baseline_offset = in->fit_baseline_offset != 0,
                     .fit_baseline_drift = in->fit_baseline_drift != 0, .baseline_offset = in->baseline_offset,
                     .baseline_drift = in->baseline_drift, .clip_at_zero = in->clip_at_zero != 0};
  r.x = malloc(in->n * sizeof *r.x);
  r.force = malloc(in->n * sizeof *r.force);
  r.shifted = malloc(in->n * sizeof *r.shifted);
  if (!r.name || !r.x || !r.force || !r.shifted) {
    free(r.name);
    free(r.x);
    free(r.force);
    free(r.shifted);
    return err_set(msg, size, FIT_ERR_NOMEM, "out of memory");
  }
  memcpy(r.x, in->x, in->n * sizeof *r.x);
  memcpy(r.force, in->force, in->n * sizeof *r.force);
  if (r.offset_scale == 0) r.offset_scale = median_interval(r.x, r.n);
  if (!(r.offset_scale > 0)) r.offset_scale = 1e-4;
  r.force_scale = 0;
  for (size_t i = 0; i < r.n; i++) r.force_scale = fmax(r.force_scale, fabs(r.force[i]));
  if (!(r.force_scale > 0)) r.force_scale = 1;
  p->traces[p->trace_count++] = r;
  return FIT_OK;
}

fit_status fit_set_options(fit_problem *p, const fit_options *o, char *msg, size_t size) {
  if (!p || !o) return err_set(msg, size, FIT_ERR_INVALID, "fit_set_options: NULL argument");
  if (o->loss != FIT_LOSS_NONE && o->loss != FIT_LOSS_HUBER && o->loss != FIT_LOSS_CAUCHY)
    return err_set(msg, size, FIT_ERR_INVALID, "unknown loss");
  if (o->loss != FIT_LOSS_NONE && !(isfinite(o->loss_scale) && o->loss_scale > 0))
    return err_set(msg, size, FIT_ERR_INVALID, "the loss scale must be a positive force (got %g N)", o->loss_scale);
  if (o->difference != FIT_DIFF_CENTRAL && o->difference != FIT_DIFF_FORWARD)
    return err_set(msg, size, FIT_ERR_INVALID, "unknown difference scheme");
  if (!(o->relative_step >= 1e-12 && o->relative_step <= 0.1))
    return err_set(msg, size, FIT_ERR_INVALID, "the relative step must lie in [1e-12, 0.1] (got %g)",
                    o->relative_step);
  if (!(o->covariance_step >= 1e-12 && o->covariance_step <= 0.1))
    return err_set(msg, size, FIT_ERR_INVALID, "the covariance step must lie in [1e-12, 0.1] (got %g)",
                    o->covariance_step);
  if (o->max_iterations < 1 || o->max_iterations > 100000)
    return err_set(msg, size, FIT_ERR_INVALID, "the iteration limit must lie in [1, 100000] (got %d)",
                    o->max_iterations);
  if (!(o->function_tolerance >= 0 && o->function_tolerance < 1) ||
      !(o->gradient_tolerance >= 0 && o->gradient_tolerance < 1) ||
      !(o->parameter_tolerance >= 0 && o->parameter_tolerance < 1))
    return err_set(msg, size, FIT_ERR_INVALID, "tolerances must lie in [0, 1)");
  if (!(o->rank_tolerance > 0 && o->rank_tolerance < 1))
    return err_set(msg, size, FIT_ERR_INVALID, "the rank tolerance must lie in (0, 1) (got %g)", o->rank_tolerance);
  if (!(o->correlation_limit > 0 && o->correlation_limit <= 1))
    return err_set(msg, size, FIT_ERR_INVALID, "the correlation limit must lie in (0, 1] (got %g)",
                    o->correlation_limit);
  if (!(o->check_step_ratio > 1 && o->check_step_ratio <= 1e4))
    return err_set(msg, size, FIT_ERR_INVALID, "the check step ratio must lie in (1, 1e4] (got %g)", o->check_step_ratio);
  if (!(o->jacobian_tolerance > 0 && o->jacobian_tolerance < 10))
    return err_set(msg, size, FIT_ERR_INVALID, "the Jacobian tolerance must lie in (0, 10) (got %g)",
                   o->jacobian_tolerance);
  p->options = *o;
  return FIT_OK;
}

size_t fit_parameter_count(const fit_problem *p) { return p ? p->param_count : 0; }
size_t fit_trace_count(const fit_problem *p) { return p ? p->trace_count : 0; }

double fit_param_scale(const fit_param_rec *r) {
  if (r->scale > 0) return r->scale;
  return r->value != 0 ? fabs(r->value) : 1.0;
}

double fit_offset_scale(const fit_trace_rec *t) { return t->offset_scale; }

double fit_baseline_at(const fit_trace_rec *t, double b, double s, size_t i) { return b + s * (t->x[i] - t->x[0]); }

int fit_call_model(fit_problem *p, size_t k, const double *values, double tau, double *out, char *msg,
                   size_t size) {
  fit_trace_rec *t = &p->traces[k];
  const double *x = t->x;
  if (t->kind == FIT_TRACE_TIME && tau != 0) {
    for (size_t i = 0; i < t->n; i++) t->shifted[i] = t->x[i] - tau;
    x = t->shifted;
  }
  p->model_calls++;
  if (msg && size) msg[0] = '\0';
  int rc = p->model(p->user, k, values, p->param_count, x, t->n, out, msg, size);
  if (rc == 0)
    for (size_t i = 0; i < t->n; i++)
      if (!isfinite(out[i])) {
        if (msg && size) snprintf(msg, size, "the model gave a non-finite force at sample %zu", i + 1);
        return 1;
      }
  return rc;
}

fit_status fit_evaluate_trace(fit_problem *p, size_t k, double *out, char *msg, size_t size) {
  if (!p || !out || k >= p->trace_count) return err_set(msg, size, FIT_ERR_INVALID, "fit_evaluate_trace: bad argument");
  double *values = malloc((p->param_count ? p->param_count : 1) * sizeof *values);
  if (!values) return err_set(msg, size, FIT_ERR_NOMEM, "out of memory");
  for (size_t j = 0; j < p->param_count; j++) values[j] = p->params[j].value;
  char why[256] = "";
  int rc = fit_call_model(p, k, values, p->traces[k].offset, out, why, sizeof why);
  free(values);
  const fit_trace_rec *t = &p->traces[k];
  if (!rc)
    for (size_t i = 0; i < t->n; i++) {
      out[i] += fit_baseline_at(t, t->baseline_offset, t->baseline_drift, i);
      if (t->clip_at_zero && out[i] < 0) out[i] = 0;
    }
  if (rc) return err_set(msg, size, FIT_ERR_MODEL, "%s: %s", p->traces[k].name, why[0] ? why : "the model failed");
  return FIT_OK;
}

void fit_result_free(fit_result *r) {
  if (!r) return;
  free(r->estimates);
  free(r->correlation);
  free(r->values);
  free(r->traces);
  memset(r, 0, sizeof *r);
}

const char *fit_stop_name(fit_stop s) {
  switch (s) {
    case FIT_STOP_CONVERGED_FUNCTION: return "function_tolerance";
    case FIT_STOP_CONVERGED_GRADIENT: return "gradient_tolerance";
    case FIT_STOP_CONVERGED_PARAMETER: return "parameter_tolerance";
    case FIT_STOP_MAX_ITERATIONS: return "max_iterations";
    case FIT_STOP_FAILURE: return "failure";
    case FIT_STOP_USER: return "user";
  }
  return "failure";
}
