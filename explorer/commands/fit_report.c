/* explorer/commands/fit_report.c: the results of `pfmd-explorer fit` (fit_report.h). */
#include "explorer/commands/fit_report.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "explorer/commands/fit_gate.h"
#include "explorer/io/json.h"

void fitcmd_param_units(int i, phys_pad_law law, const char **si, const char **bare) {
  int hc = law == PHYS_PAD_HUNT_CROSSLEY;
  *si = *bare = NULL;
  switch (i) {
    case FORWARD_PAD_STIFFNESS: *si = hc ? "N" : "N/m", *bare = hc ? "N" : "N/mm"; break;
    case FORWARD_PAD_DAMPING: *si = *bare = hc ? "s/m" : "N s/m"; break;
    case FORWARD_SPRING: *si = "N/m", *bare = "N/mm"; break;
    case FORWARD_BUMPER_MASS: *si = "kg", *bare = "kg"; break;
    default: break;
  }
}

double fitcmd_shown_factor(int i, phys_pad_law law, const char **unit) {
  const char *si, *bare;
  fitcmd_param_units(i, law, &si, &bare);
  if (!si) {
    *unit = forward_param_unit(i, law);
    if (strcmp(*unit, "1") == 0) *unit = "";
    return 1;
  }
  *unit = bare;
  return strcmp(bare, "N/mm") == 0 ? 1e-3 : 1;
}

size_t fitcmd_warnings(const fitcmd_args *a, const fitcmd_run *run, char lines[][FITCMD_WARNING_SIZE], size_t max) {
  const fit_result *r = &run->result;
  const fit_options *o = &a->options;
  size_t count = fitcmd_quality_warnings(a, run, lines, 0, max);
  for (size_t v = 0; v < r->count && count < max; v++)
    if (r->estimates[v].step_sensitive)
      snprintf(lines[count++], FITCMD_WARNING_SIZE, "the standard error of %s depends on the difference step of the "
               "Jacobian (it changes by %.0f %% with steps %g times smaller): the model is not smooth in it at the scale "
               "of its uncertainty, so its standard error and correlations are uncertain", r->estimates[v].name,
               100 * r->estimates[v].jacobian_disagreement, o->check_step_ratio);
  if (r->rank_deficient && count < max) {
    char names[400] = "";
    for (size_t v = 0; v < r->count; v++)
      if (!r->estimates[v].identifiable)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", names[0] ? ", " : "", r->estimates[v].name);
    snprintf(lines[count++], FITCMD_WARNING_SIZE, "not identifiable: %s (the Jacobian is rank deficient, sigma_min/sigma_max = %.2g): "
             "these traces do not determine them; fix some or add traces that separate them", names,
             r->reciprocal_condition);
  }
  for (size_t a = 0; a < r->count; a++)
    for (size_t b = a + 1; b < r->count; b++) {
      double rho = r->correlation[a * r->count + b];
      if (fabs(rho) > o->correlation_limit && count < max)
        snprintf(lines[count++], FITCMD_WARNING_SIZE, "%s and %s are correlated (%+.4f, |correlation| > %.2f): these traces pin down "
                 "a combination of them rather than each", r->estimates[a].name, r->estimates[b].name, rho,
                 o->correlation_limit);
    }
  if (r->stop == FIT_STOP_MAX_ITERATIONS && count < max)
    snprintf(lines[count++], FITCMD_WARNING_SIZE, "the iteration limit was reached: the estimates may not have converged");
  if (!(a->dt > 0) && !run->step_settled && count < max)
    snprintf(lines[count++], FITCMD_WARNING_SIZE, "the simulation step chosen at the solution still differed after %d "
             "solves (%g s last): the estimates may still depend on the step; fix it with --dt and compare", run->solves,
             run->dt);
  for (size_t v = 0; v < r->count && count < max; v++)
    if (r->estimates[v].at_bound)
      snprintf(lines[count++], FITCMD_WARNING_SIZE, "%s ended at its %s bound: its standard error does not account for the bound",
               r->estimates[v].name, r->estimates[v].at_bound < 0 ? "lower" : "upper");
  return count;
}

/* Name shown for estimate v: offsets and baselines name their trace. */
static void estimate_label(const fitcmd_args *a, const fit_estimate *e, char *buf, size_t size) {
  if (e->trace_index < 0) {
    snprintf(buf, size, "%s", e->name);
    return;
  }
  const char *what = e->kind == FIT_EST_TIME_OFFSET ? "time_offset" : e->kind == FIT_EST_BASELINE_OFFSET
                                                                          ? "baseline_offset" : "baseline_drift";
  snprintf(buf, size, "%s (%s)", what, a->items[e->trace_index].path);
}

/* Factor from SI to the unit estimate e is shown in, and that unit. */
static double estimate_factor(const fitcmd_args *a, const fit_estimate *e, const char **unit) {
  if (e->model_index >= 0) return fitcmd_shown_factor(e->model_index, a->model.pad_law, unit);
  *unit = e->kind == FIT_EST_TIME_OFFSET ? "ms" : e->unit;
  return e->kind == FIT_EST_TIME_OFFSET ? 1e3 : 1;
}

/* The correlations of the model parameters (offsets and baselines are in --json). */
static void print_correlation(const fit_result *r) {
  size_t models = 0;
  for (size_t v = 0; v < r->count; v++) models += r->estimates[v].model_index >= 0;
  if (models == 0) return;
  printf("\nCorrelation:\n  %-30s", "");
  for (size_t v = 0; v < r->count; v++)
    if (r->estimates[v].model_index >= 0) printf(" %9.9s", r->estimates[v].name);
  printf("\n");
  for (size_t u = 0; u < r->count; u++) {
    if (r->estimates[u].model_index < 0) continue;
    printf("  %-30s", r->estimates[u].name);
    for (size_t v = 0; v < r->count; v++) {
      if (r->estimates[v].model_index < 0) continue;
      double c = r->correlation[u * r->count + v];
      if (isfinite(c)) printf(" %9.4f", c);
      else printf(" %9s", "n/a");
    }
    printf("\n");
  }
}

/* The estimate of trace k's quantity of `kind`, or NULL when it is not fitted. */
static const fit_estimate *trace_estimate(const fit_result *r, size_t k, fit_estimate_kind kind) {
  for (size_t v = 0; v < r->count; v++)
    if (r->estimates[v].kind == kind && r->estimates[v].trace_index == (int)k) return &r->estimates[v];
  return NULL;
}

/* Where trace k's noise comes from, in words. */
static void noise_source(const fitcmd_item *it, char *buf, size_t size) {
  if (!isnan(it->set.noise)) snprintf(buf, size, "given by --noise");
  else if (it->pre.noise_from_precontact && it->pre.samples_after)
    snprintf(buf, size, "from the %zu samples before and %zu after the contact", it->pre.samples, it->pre.samples_after);
  else if (it->pre.noise_from_precontact) snprintf(buf, size, "from the %zu samples before the contact", it->pre.samples);
  else snprintf(buf, size, "from the trace's second differences%s",
                it->test.kind == FORWARD_COMPRESSION ? "" : it->pre.clipped ? ": the samples outside the contact read 0 (clipped)"
                                                       : ": too few samples before the contact");
}

/* Trace k's baseline in words: fitted, from the samples before the contact, or none. */
static void baseline_words(const fitcmd_item *it, const fit_result *r, size_t k, char *buf, size_t size) {
  const fit_estimate *b = trace_estimate(r, k, FIT_EST_BASELINE_OFFSET), *s = trace_estimate(r, k, FIT_EST_BASELINE_DRIFT);
  double b0 = b ? b->value : it->pre.baseline_offset, b1 = s ? s->value : it->pre.baseline_drift;
  int n = snprintf(buf, size, "baseline %.4g N%s + drift %.4g N/s%s", b0, b ? " (fitted)" : "", b1, s ? " (fitted)" : "");
  if (n < 0 || (size_t)n >= size || (b && s)) return;
  if (!it->pre.baseline_estimated)
    snprintf(buf + n, size - (size_t)n, " (too few samples before the contact to estimate it)");
  else if (!it->pre.samples_after && !s)
    snprintf(buf + n, size - (size_t)n, " (the median before the contact; no samples after it to resolve a drift)");
  else if (!s && it->pre.baseline_drift == 0)
    snprintf(buf + n, size - (size_t)n, " (from the samples outside the contact; their drift %.3g +- %.2g N/s is not "
             "significant)", it->pre.drift_estimate, it->pre.drift_std_error);
  else snprintf(buf + n, size - (size_t)n, " (from the samples outside the contact)");
}

/* One trace: noise, baseline, onset and offset, quality. */
static void print_trace(const fitcmd_args *a, const fitcmd_run *run, size_t k) {
  const fitcmd_item *it = &a->items[k];
  const fit_result *r = &run->result;
  const fit_trace_stats *q = &r->traces[k];
  char noise[96], base[256];
  noise_source(it, noise, sizeof noise);
  printf("  %s: noise %.3g N (%s)", it->path, it->noise, noise);
  if (it->test.kind != FORWARD_COMPRESSION) {
    baseline_words(it, r, k, base, sizeof base);
    const fit_estimate *tau = trace_estimate(r, k, FIT_EST_TIME_OFFSET);
    printf(";\n    %s;\n    onset %.4g ms, time offset %.4g ms (%s)", base, it->pre.onset * 1e3,
           (tau ? tau->value : it->offset) * 1e3,
           tau ? "fitted, started at the onset less the model's" : "fixed by --time-offset");
  }
  printf(";\n    R^2 %.5f, Durbin-Watson %.2f, largest systematic residual %.3g N (%.2g %% of the peak) at %.4g %s%s\n",
         q->r_squared, q->durbin_watson, q->systematic, 100 * q->systematic / fabs(q->peak_measured),
         q->systematic_at * 1e3, it->test.kind == FORWARD_COMPRESSION ? "mm" : "ms",
         fitcmd_trace_poor(run, k) ? ": POOR" : "");
}

void fitcmd_print_table(const fitcmd_args *a, const fitcmd_run *run, char warn[][FITCMD_WARNING_SIZE],
                        size_t nwarn) {
  const fit_result *r = &run->result;
  printf("Fit of %zu trace%s:", a->count, a->count == 1 ? "" : "s");
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    printf("%s %s (%s", k ? "," : "", it->path, mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) printf(" of the %s", mopt_element_name(it->test.element));
    else printf(" at %.6g mm/s, %g kg", it->test.speed * 1e3, it->set.mass);
    printf(", %zu samples)", it->data.n);
  }
  printf("\n\n  %-30s %14s %14s  %s\n", "parameter", "estimate", "std. error", "unit");
  for (size_t v = 0; v < r->count; v++) {
    const fit_estimate *e = &r->estimates[v];
    const char *unit;
    double f = estimate_factor(a, e, &unit);
    char label[160];
    estimate_label(a, e, label, sizeof label);
    printf("  %-30s %14.6g", label, e->value * f);
    if (isfinite(e->std_error)) printf(" %14.4g", e->std_error * f);
    else printf(" %14s", "n/a");
    printf("  %s", unit);
    if (isfinite(e->std_error) && e->value != 0 && e->model_index >= 0)
      printf("  (%.3g %%)", 100 * e->std_error / fabs(e->value));
    printf("\n");
  }
  print_correlation(r);
  printf("\nTraces (each aligned by its own time offset, weighted by its noise):\n");
  for (size_t k = 0; k < a->count; k++) print_trace(a, run, k);
  printf("\nRMS residual %.4g N, R^2 %.6f, Durbin-Watson %.3f over %zu samples; residuals weighted by each trace's "
         "noise: reduced chi-square %.3g\n", r->rms, r->r_squared, r->durbin_watson, r->samples,
         r->residual_std * r->residual_std);
  if (fitcmd_fit_poor(a, run))
    printf("Quality: POOR: the model does not describe every trace (see the warnings); exit status 3\n");
  else
    printf("Quality: the model describes every trace (R^2 >= %.2f, no strongly autocorrelated residual above %.0f %% of "
           "the peak)\n", FITCMD_MIN_R_SQUARED, 100 * FITCMD_MAX_SYSTEMATIC);
  printf("Ceres: %d iterations, stopped on %s: %s\n", r->iterations, fit_stop_name(r->stop), r->stop_message);
  printf("Forward model: %ld simulations (%ld evaluations), fixed step %.4g s%s%s; %.3g s\n",
         forward_simulations(run->forward), r->model_calls, run->dt,
         a->extrapolate ? ", Richardson-extrapolated from dt and dt/2" : "",
         a->dt > 0 ? " (given)" : !run->step_settled ? " (chosen again at each solution; it had not settled: see the warnings)"
         : run->solves > 1 ? " (chosen again at the solution, which was solved again there)"
                                                 : " (chosen at the start and confirmed at the solution)",
         r->seconds);
  for (size_t i = 0; i < nwarn; i++) printf("warning: %s\n", warn[i]);
  if (a->material_out && !fitcmd_fit_poor(a, run)) printf("Material written to %s\n", a->material_out);
}

/* The traces as JSON: test, mass, samples, noise and its source, baseline, onset, offset, RMS, R^2. */
static cJSON *traces_json(const fitcmd_args *a, const fitcmd_run *run) {
  const fit_result *r = &run->result;
  cJSON *traces = cJSON_CreateArray();
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", it->path);
    cJSON_AddStringToObject(o, "test", mopt_test_name(it->test.kind));
    cJSON_AddNumberToObject(o, "samples", (double)it->data.n);
    json_number(o, "noise_N", it->noise);
    cJSON_AddStringToObject(o, "noise_source", !isnan(it->set.noise) ? "given" : it->pre.noise_from_precontact
                                                  ? "outside-contact" : "second-differences");
    json_number(o, "rms_N", r->traces[k].rms);
    json_number(o, "r_squared", r->traces[k].r_squared);
    cJSON_AddItemToArray(traces, o);
    if (it->test.kind == FORWARD_COMPRESSION) {
      cJSON_AddStringToObject(o, "element", mopt_element_name(it->test.element));
      continue;
    }
    json_number(o, "speed_m_s", it->test.speed);
    if (!isnan(it->test.drop_height)) json_number(o, "drop_height_m", it->test.drop_height);
    json_number(o, "mass_kg", it->set.mass);
    const fit_estimate *b = trace_estimate(r, k, FIT_EST_BASELINE_OFFSET), *s = trace_estimate(r, k, FIT_EST_BASELINE_DRIFT);
    const fit_estimate *tau = trace_estimate(r, k, FIT_EST_TIME_OFFSET);
    json_number(o, "baseline_offset_N", b ? b->value : it->pre.baseline_offset);
    json_number(o, "baseline_drift_N_per_s", s ? s->value : it->pre.baseline_drift);
    cJSON_AddStringToObject(o, "baseline_source", b || s ? "fitted" : it->pre.baseline_estimated ? "outside-contact"
                                                                                                     : "none");
    cJSON_AddNumberToObject(o, "precontact_samples", (double)it->pre.samples);
    cJSON_AddNumberToObject(o, "postcontact_samples", (double)it->pre.samples_after);
    json_number(o, "onset_s", it->pre.onset);
    json_number(o, "time_offset_s", tau ? tau->value : it->offset);
    cJSON_AddBoolToObject(o, "time_offset_fitted", tau != NULL);
  }
  return traces;
}

int fitcmd_print_json(const fitcmd_args *a, const fitcmd_run *run, char warn[][FITCMD_WARNING_SIZE], size_t nwarn) {
  const fit_result *r = &run->result;
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cJSON_AddObjectToObject(root, "parameters");
  cJSON *offsets = cJSON_AddArrayToObject(root, "time_offsets");
  cJSON *baselines = cJSON_AddArrayToObject(root, "baselines");
  for (size_t v = 0; v < r->count; v++) {
    const fit_estimate *e = &r->estimates[v];
    cJSON *o = cJSON_CreateObject();
    json_number(o, "value", e->value);
    json_number(o, "std_error", e->std_error);
    json_number(o, "initial", e->initial);
    cJSON_AddStringToObject(o, "unit", e->unit);
    cJSON_AddBoolToObject(o, "identifiable", e->identifiable);
    cJSON_AddBoolToObject(o, "step_sensitive", e->step_sensitive);
    json_number(o, "jacobian_disagreement", e->jacobian_disagreement);
    if (e->model_index >= 0) {
      cJSON_AddItemToObject(params, e->name, o);
    } else {
      cJSON_AddStringToObject(o, "trace", a->items[e->trace_index].path);
      if (e->kind != FIT_EST_TIME_OFFSET)
        cJSON_AddStringToObject(o, "quantity", e->kind == FIT_EST_BASELINE_OFFSET ? "offset" : "drift");
      cJSON_AddItemToArray(e->kind == FIT_EST_TIME_OFFSET ? offsets : baselines, o);
    }
  }
  cJSON *corr = cJSON_AddObjectToObject(root, "correlation");
  cJSON *names = cJSON_AddArrayToObject(corr, "names");
  cJSON *matrix = cJSON_AddArrayToObject(corr, "matrix");
  for (size_t u = 0; u < r->count; u++) {
    cJSON_AddItemToArray(names, cJSON_CreateString(r->estimates[u].name));
    cJSON *row = cJSON_CreateArray();
    for (size_t v = 0; v < r->count; v++) {
      double c = r->correlation[u * r->count + v];
      cJSON_AddItemToArray(row, isfinite(c) ? cJSON_CreateNumber(c) : cJSON_CreateNull());
    }
    cJSON_AddItemToArray(matrix, row);
  }
  cJSON *fixed = cJSON_AddObjectToObject(root, "fixed");
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++)
    if (!a->fitted[i] && (i != FORWARD_PAD_EXPONENT || a->model.pad_law == PHYS_PAD_HUNT_CROSSLEY))
      json_number(fixed, forward_param_label(i, a->model.pad_law), run->params[i]);
  if (!isnan(a->defaults.mass)) json_number(fixed, "robot_mass", a->defaults.mass);
  json_number(root, "rms_N", r->rms);
  json_number(root, "r_squared", r->r_squared);
  json_number(root, "residual_std_N", r->residual_std);
  cJSON_AddNumberToObject(root, "samples", (double)r->samples);
  cJSON_AddNumberToObject(root, "iterations", r->iterations);
  cJSON_AddStringToObject(root, "termination", fit_stop_name(r->stop));
  cJSON_AddStringToObject(root, "termination_message", r->stop_message);
  cJSON_AddNumberToObject(root, "simulations", (double)forward_simulations(run->forward));
  cJSON_AddNumberToObject(root, "model_evaluations", (double)r->model_calls);
  json_number(root, "seconds", r->seconds);
  json_number(root, "dt_s", run->dt);
  cJSON_AddNumberToObject(root, "solves", run->solves);
  cJSON_AddBoolToObject(root, "step_settled", run->step_settled);
  cJSON_AddBoolToObject(root, "extrapolated", a->extrapolate);
  cJSON_AddBoolToObject(root, "identifiable", !r->rank_deficient && !r->correlated);
  json_number(root, "reciprocal_condition", r->reciprocal_condition);
  cJSON *not_id = cJSON_AddArrayToObject(root, "not_identifiable");
  for (size_t v = 0; v < r->count; v++) {
    int flagged = !r->estimates[v].identifiable;
    for (size_t u = 0; u < r->count && !flagged; u++)
      if (u != v && fabs(r->correlation[u * r->count + v]) > a->options.correlation_limit) flagged = 1;
    if (flagged) cJSON_AddItemToArray(not_id, cJSON_CreateString(r->estimates[v].name));
  }
  cJSON *w = cJSON_AddArrayToObject(root, "warnings");
  for (size_t i = 0; i < nwarn; i++) cJSON_AddItemToArray(w, cJSON_CreateString(warn[i]));
  cJSON_AddItemToObject(root, "traces", traces_json(a, run));
  cJSON *quality = cJSON_AddObjectToObject(root, "quality");
  json_number(quality, "r_squared", r->r_squared);
  json_number(quality, "durbin_watson", r->durbin_watson);
  json_number(quality, "reduced_chi_square", r->residual_std * r->residual_std);
  cJSON_AddBoolToObject(quality, "poor", fitcmd_fit_poor(a, run));
  json_number(quality, "min_r_squared", FITCMD_MIN_R_SQUARED);
  cJSON *per = cJSON_AddArrayToObject(quality, "per_trace");
  for (size_t k = 0; k < a->count; k++) {
    const fit_trace_stats *q = &r->traces[k];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", a->items[k].path);
    json_number(o, "r_squared", q->r_squared);
    json_number(o, "durbin_watson", q->durbin_watson);
    json_number(o, "systematic_residual_N", q->systematic);
    json_number(o, a->items[k].test.kind == FORWARD_COMPRESSION ? "systematic_at_m" : "systematic_at_s", q->systematic_at);
    cJSON_AddNumberToObject(o, "systematic_window_samples", (double)q->systematic_window);
    cJSON_AddBoolToObject(o, "poor", fitcmd_trace_poor(run, k) != 0);
    cJSON_AddItemToArray(per, o);
  }
  if (a->material_out) cJSON_AddStringToObject(root, "material_file", a->material_out);
  char *text = cJSON_PrintUnformatted(root);
  cJSON_Delete(root);
  if (!text) return 1;
  printf("%s\n", text);
  cJSON_free(text);
  for (size_t i = 0; i < nwarn; i++) fprintf(stderr, FITCMD_PROG ": warning: %s\n", warn[i]);
  return 0;
}
