/* explorer/commands/fit_build.c: the fit problem of `pfmd-explorer fit` (fit_build.h). Traces the fit cannot
 * use (no contact, saturated, truncated, in a wrong unit) are errors here, before Ceres sees them. */
#include "explorer/commands/fit_build.h"

#include <math.h>
#include <stdlib.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/fit_precontact.h"
#include "physics/simulate.h"

/* ---- the traces and their checks against the model at the start values ---- */

/* The settings of trace it: its own, the defaults where it has none. */
static void fill_settings(const fitcmd_settings *d, fitcmd_item *it) {
  fitcmd_settings *s = &it->set;
  if (!s->kind_given && d->kind_given) s->test = d->test, s->kind_given = 1;
  if (isnan(s->mass)) s->mass = d->mass;
  if (isnan(s->offset)) s->offset = d->offset;
  if (isnan(s->noise)) s->noise = d->noise;
  it->test = s->test;
}

/* Reads every trace (compression tests as force over displacement), checks what it has and analyses what
 * precedes its contact (onset, baseline, noise). Returns 0, 1 or 2. */
static int read_traces(fitcmd_args *a, char *err) {
  for (size_t k = 0; k < a->count; k++) {
    fitcmd_item *it = &a->items[k];
    fill_settings(&a->defaults, it);
    if (!it->set.kind_given)
      return cli_fail(err, "%s: give its test after it: --speed, --drop-height, --drop-speed or --compression",
                      it->path);
    char why[CLI_ERR_SIZE - 64];
    int compression = it->test.kind == FORWARD_COMPRESSION;
    trace_read_options read = a->read; /* the column options are for time traces */
    if (compression) read = trace_read_options_default(), read.axis = TRACE_READ_DISPLACEMENT;
    trace_read_status st = trace_read_file(it->path, &read, &it->data, NULL, why, sizeof why);
    if (st != TRACE_READ_OK) return err_set(err, CLI_ERR_SIZE, st == TRACE_READ_ERR_NOMEM ? 1 : 2, "%s", why);
    if (compression && !isnan(it->set.offset))
      return cli_fail(err, "%s: --time-offset: a compression test has no time axis", it->path);
    if (!compression && it->data.n < 3) return cli_fail(err, "%s: a trace needs at least 3 samples", it->path);
    if (!compression && !(it->set.mass > 0))
      return cli_fail(err, "%s: give --robot-mass (the moving mass of its impact or drop test) after it, or once "
                      "before the first trace for every trace", it->path);
    int rc = compression ? fitcmd_noise_from_differences(it->data.force, it->data.n, &it->pre.noise)
                         : fitcmd_precontact_analyse(it->data.time, it->data.force, it->data.n,
                                                     it->test.kind == FORWARD_IMPACT, &it->pre);
    if (rc) return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
    it->noise = isnan(it->set.noise) ? it->pre.noise : it->set.noise;
    if (!(it->noise > 0)) it->noise = 1e-9; /* a compression test without noise */
    it->offset_fitted = !compression && isnan(it->set.offset);
  }
  return 0;
}

/* Peak, first rise through half the peak [s] and time above half the peak [s] of samples (t, f). */
static void pulse(const double *t, const double *f, size_t n, double *peak, size_t *peak_index, double *rise,
                  double *width) {
  *peak = -INFINITY;
  *peak_index = 0;
  for (size_t i = 0; i < n; i++)
    if (f[i] > *peak) *peak = f[i], *peak_index = i;
  *rise = *width = NAN;
  double half = 0.5 * *peak;
  size_t first = n, last = 0;
  for (size_t i = 0; i < n; i++)
    if (f[i] >= half) {
      if (first == n) first = i;
      last = i;
    }
  if (first == n) return;
  *rise = t[first];
  if (first > 0 && f[first] > f[first - 1])
    *rise = t[first - 1] + (half - f[first - 1]) / (f[first] - f[first - 1]) * (t[first] - t[first - 1]);
  *width = t[last] - t[first];
}

/* Where the model trace (t, f) of n samples with its peak `peak` rises through the fraction `fraction` of
 * its peak: the model's onset for a measured trace's threshold. */
static double model_rise(const double *t, const double *f, size_t n, double peak, double fraction) {
  size_t i = 0;
  while (i + 1 < n && f[i] < 0.1 * peak) i++;
  return fitcmd_rise_time(t, f, i, 0, 0, fraction * peak);
}

/* The model trace of time trace k at the start values on a 1e-5 s grid over [0, duration]: its peak, its
 * onset (where it rises through `fraction` of the peak) and its width above half the peak. */
static int model_pulse(forward_model *fw, size_t k, const double *params, double duration, double fraction,
                       double *peak, double *onset, double *width, char *err) {
  size_t n = (size_t)(duration / 1e-5) + 2;
  double *t = malloc(n * sizeof *t), *f = malloc(n * sizeof *f);
  int rc = 0;
  if (!t || !f) rc = err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  for (size_t i = 0; !rc && i < n; i++) t[i] = (double)i * 1e-5;
  char why[256] = "";
  if (!rc && forward_evaluate(fw, k, params, FORWARD_PARAM_COUNT, t, n, f, why, sizeof why) != 0)
    rc = cli_fail(err, "the model fails at the start values: %s", why);
  size_t index;
  double rise;
  if (!rc) pulse(t, f, n, peak, &index, &rise, width);
  if (!rc) *onset = model_rise(t, f, n, *peak, fraction);
  free(t);
  free(f);
  return rc;
}

/* A trace the fit cannot use (no contact, saturated, truncated, wrong units) is an error: 2 with err. */
static int check_time_trace(const fitcmd_item *it, double model_peak, double model_width, char *err) {
  const phys_trace *d = &it->data;
  double peak, rise, width;
  size_t ip;
  pulse(d->time, d->force, d->n, &peak, &ip, &rise, &width);
  if (!(peak > 1.0))
    return cli_fail(err, "%s: no contact: the largest force is %.3g N", it->path, peak);
  size_t flat = 0, run = 0;
  for (size_t i = 0; i < d->n; i++) {
    run = fabs(d->force[i] - peak) <= 1e-9 * peak ? run + 1 : 0;
    if (run > flat) flat = run;
  }
  if (flat >= 3)
    return cli_fail(err, "%s: saturated: %zu samples in a row read the maximum %.6g N (the device's range?); a clipped "
                "peak cannot be fitted", it->path, flat, peak);
  if (ip + 1 >= d->n || d->force[d->n - 1] >= 0.9 * peak)
    return cli_fail(err, "%s: truncated before the peak: the last sample (%.6g s) still reads %.3g N, %.0f %% of the "
                "largest force", it->path, d->time[d->n - 1], d->force[d->n - 1], 100 * d->force[d->n - 1] / peak);
  if (it->test.kind == FORWARD_IMPACT && d->force[d->n - 1] > 0.3 * peak)
    return cli_fail(err, "%s: truncated before the contact ended: the last sample reads %.3g N, %.0f %% of the peak",
                it->path, d->force[d->n - 1], 100 * d->force[d->n - 1] / peak);
  if (model_peak > 0 && (peak > 20 * model_peak || peak < 0.05 * model_peak))
    return cli_fail(err, "%s: its peak %.4g N is %.3g times the %.4g N the model gives at the start values: a wrong "
                "force unit (N, kN) in the header, or a wrong --speed or --robot-mass?", it->path, peak,
                peak / model_peak, model_peak);
  if (model_width > 0 && isfinite(width) && (width > 10 * model_width || width < 0.1 * model_width))
    return cli_fail(err, "%s: its contact lasts %.4g ms above half the peak where the model gives %.4g ms at the start "
                "values: a wrong time unit (s, ms) in the header?", it->path, width * 1e3, model_width * 1e3);
  return 0;
}

static int check_compression_trace(const fitcmd_item *it, char *err) {
  double peak = -INFINITY;
  for (size_t i = 0; i < it->data.n; i++) peak = fmax(peak, it->data.force[i]);
  if (!(peak > 0)) return cli_fail(err, "%s: no force: the compression test never reads above 0 N", it->path);
  return 0;
}

/* Default bounds of parameter i around its start value v. */
static void default_bounds(int i, double v, double *lo, double *hi) {
  switch (i) {
    case FORWARD_PAD_DAMPING: *lo = 0, *hi = fmax(1e3 * v, 1e6); break;
    case FORWARD_PAD_EXPONENT: *lo = 1, *hi = 3; break;
    default: *lo = 1e-3 * v, *hi = 1e3 * v; break;
  }
}

/* Checks each trace against the model at the start values and starts (or fixes) the time offsets: a
 * measured onset minus the model's onset at the same fraction of the peak. Returns 0, 1 or 2. */
static int check_traces(fitcmd_args *a, fitcmd_run *run, char *err) {
  for (size_t k = 0; k < a->count; k++) {
    fitcmd_item *it = &a->items[k];
    if (it->test.kind == FORWARD_COMPRESSION) {
      if (check_compression_trace(it, err)) return 2;
      continue;
    }
    double mpeak, mwidth;
    int rc = model_pulse(run->forward, k, run->params, fmin(10.0, fmax(0.2, it->data.time[it->data.n - 1] + 0.05)),
                         it->pre.peak > 0 ? it->pre.threshold / it->pre.peak : 0.02, &mpeak, &it->model_onset,
                         &mwidth, err);
    if (rc) return rc;
    it->model_peak = mpeak;
    if ((rc = check_time_trace(it, mpeak, mwidth, err))) return rc;
    it->offset = it->offset_fitted ? it->pre.onset - it->model_onset : it->set.offset;
  }
  return 0;
}

/* ---- the forward model and the problem ---- */

/* [s] How long the model of time trace it runs: past its last sample by its span (the offsets' bounds). */
static double run_duration(const fitcmd_item *it) {
  double span = it->data.time[it->data.n - 1] - it->data.time[0];
  return fmin(3600, fmax(it->data.time[it->data.n - 1], 0) + fmax(span, 0.05) + 0.01);
}

/* Creates the forward model with one test per trace, whose duration covers its samples (and the offsets'
 * bounds). Returns 0, 1 or 2. */
static int create_forward(const fitcmd_args *a, fitcmd_run *run, char *err) {
  phys_options o;
  phys_options_default(&o);
  o.dt = a->dt > 0 ? a->dt : FORWARD_STEP_MAX;
  char why[CLI_ERR_SIZE - 64] = "";
  run->forward = forward_create(&a->model, &o, a->extrapolate, why, sizeof why);
  if (!run->forward) return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    forward_test t = {.kind = it->test.kind, .speed = it->test.speed, .element = it->test.element,
                      .mass = it->test.kind == FORWARD_COMPRESSION ? 0 : it->set.mass};
    if (it->test.kind != FORWARD_COMPRESSION) t.duration = run_duration(it);
    if (forward_add_test(run->forward, &t)) return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  }
  /* the fixed step: --dt, else the finest any trace's scenario asks for at the start values (chosen again
   * at the solution by fitcmd_solve) */
  if (!(a->dt > 0)) forward_set_step(run->forward, forward_choose_step(run->forward, run->params));
  o.dt = run->dt = forward_step(run->forward);
  for (size_t k = 0; k < a->count; k++) {
    if (a->items[k].test.kind == FORWARD_COMPRESSION) continue;
    phys_model m;
    forward_scenario(run->forward, k, run->params, &m);
    o.max_duration = run_duration(&a->items[k]);
    if (phys_model_check(&m, &o, why, sizeof why) != PHYS_OK) return cli_fail(err, "%s: %s", a->items[k].path, why);
  }
  return 0;
}

/* Adds the model parameters (fitted or fixed, with their bounds) and the traces to run->problem. Returns
 * 0 or 2. */
static int add_to_problem(const fitcmd_args *a, fitcmd_run *run, char *err) {
  char why[CLI_ERR_SIZE - 64] = "";
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    fit_parameter q;
    fit_parameter_default(&q);
    q.name = forward_param_label(i, a->model.pad_law);
    q.unit = forward_param_unit(i, a->model.pad_law);
    q.value = run->params[i];
    q.fitted = a->fitted[i];
    default_bounds(i, q.value, &q.lower, &q.upper);
    if (!isnan(a->lower[i])) q.lower = a->lower[i];
    if (!isnan(a->upper[i])) q.upper = a->upper[i];
    if (!(q.lower < q.upper) || q.value < q.lower || q.value > q.upper)
      return cli_fail(err, "--bound: %s starts at %g %s, outside its bounds [%g, %g]", q.name, q.value, q.unit,
                      q.lower, q.upper);
    if (fit_add_parameter(run->problem, &q, why, sizeof why) != FIT_OK) return cli_fail(err, "%s", why);
  }
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    fit_trace t;
    fit_trace_default(&t);
    t.kind = it->test.kind == FORWARD_COMPRESSION ? FIT_TRACE_DISPLACEMENT : FIT_TRACE_TIME;
    t.name = it->path;
    t.x = it->data.time;
    t.force = it->data.force;
    t.n = it->data.n;
    t.weight = 1 / it->noise;
    if (it->test.kind != FORWARD_COMPRESSION) {
      double span = it->data.time[it->data.n - 1] - it->data.time[0];
      t.offset = it->offset;
      t.fit_offset = it->offset_fitted;
      t.offset_lower = it->offset - fmax(0.02, 0.5 * span);
      t.offset_upper = it->offset + fmax(0.02, 0.5 * span);
      t.baseline_offset = it->pre.baseline_offset;
      t.baseline_drift = it->pre.baseline_drift;
      t.fit_baseline_offset = a->fit_baseline_offset;
      t.fit_baseline_drift = a->fit_baseline_drift;
      /* a trace without a negative reading comes from a device that reads negative forces as 0 */
      t.clip_at_zero = 1;
      for (size_t i = 0; i < it->data.n && t.clip_at_zero; i++) t.clip_at_zero = it->data.force[i] >= 0;
    }
    if (fit_add_trace(run->problem, &t, why, sizeof why) != FIT_OK) return cli_fail(err, "%s", why);
  }
  if (fit_set_options(run->problem, &a->options, why, sizeof why) != FIT_OK) return cli_fail(err, "%s", why);
  return 0;
}

int fitcmd_build(fitcmd_args *a, fitcmd_run *run, char *err) {
  int rc = read_traces(a, err);
  if (rc) return rc;
  /* the base scenario's robot: rigid, its mass the first time trace's (each test sets its own) */
  a->model.drive_mass = 0;
  a->model.link_mass = 1;
  for (size_t k = a->count; k-- > 0;)
    if (a->items[k].test.kind != FORWARD_COMPRESSION) a->model.link_mass = a->items[k].set.mass;
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) run->params[i] = forward_param_get(&a->model, i);
  if (a->fitted[FORWARD_PAD_EXPONENT] && a->model.pad_law != PHYS_PAD_HUNT_CROSSLEY)
    return cli_fail(err, "--fit: pad_exponent only applies with --pad-model hunt-crossley");
  if ((rc = create_forward(a, run, err)) || (rc = check_traces(a, run, err))) return rc;
  char why[CLI_ERR_SIZE - 64] = "";
  run->problem = fit_create(forward_evaluate, run->forward, why, sizeof why);
  if (!run->problem) return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  return add_to_problem(a, run, err);
}

/* Adds the counts of an earlier solve *before to *r and keeps its start values (r started where it ended). */
static void merge_passes(const fit_result *before, fit_result *r) {
  for (size_t v = 0; v < r->count && v < before->count; v++) r->estimates[v].initial = before->estimates[v].initial;
  r->initial_cost = before->initial_cost;
  r->iterations += before->iterations;
  r->model_calls += before->model_calls;
  r->seconds += before->seconds;
}

fit_status fitcmd_solve(forward_model *f, fit_problem *p, int restep, fit_result *r, int *solves, int *settled,
                        char *msg, size_t size) {
  fit_result first = {0};
  int n = 0, same = 1;
  fit_status st = FIT_OK;
  for (;;) {
    st = fit_solve(p, r, msg, size);
    n++;
    if (st != FIT_OK) break;
    if (n > 1) merge_passes(&first, r);
    double dt = forward_choose_step(f, r->values);
    same = !restep || dt == forward_step(f);
    if (same || n == FITCMD_MAX_SOLVES || r->stop == FIT_STOP_FAILURE) break;
    forward_set_step(f, dt);
    fit_result_free(&first);
    first = *r; /* moved: r is filled afresh by the next solve */
    *r = (fit_result){0};
  }
  fit_result_free(&first);
  if (solves) *solves = n;
  if (settled) *settled = same;
  return st;
}
