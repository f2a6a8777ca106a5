/* explorer/commands/fit_report.c: the results of `pfmd-explorer fit` (fit_report.h). */
#include "explorer/commands/fit_report.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "explorer/io/json.h"

void fitcmd_param_units(int i, phys_pad_law law, const char **si, const char **bare) {
  int hc = law == PHYS_PAD_HUNT_CROSSLEY;
  *si = *bare = NULL;
  switch (i) {
    case FORWARD_PAD_STIFFNESS: if (!hc) *si = "N/m", *bare = "N/mm"; break;
    case FORWARD_PAD_DAMPING: if (!hc) *si = "N s/m", *bare = "N s/m"; break;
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

size_t fitcmd_warnings(const fit_result *r, const fit_options *o, char lines[][FITCMD_WARNING_SIZE], size_t max) {
  size_t count = 0;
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
  for (size_t v = 0; v < r->count && count < max; v++)
    if (r->estimates[v].at_bound)
      snprintf(lines[count++], FITCMD_WARNING_SIZE, "%s ended at its %s bound: its standard error does not account for the bound",
               r->estimates[v].name, r->estimates[v].at_bound < 0 ? "lower" : "upper");
  return count;
}

/* Name shown for estimate v: offsets name their trace. */
static void estimate_label(const fitcmd_args *a, const fit_estimate *e, char *buf, size_t size) {
  if (e->trace_index >= 0) snprintf(buf, size, "time_offset (%s)", a->items[e->trace_index].path);
  else snprintf(buf, size, "%s", e->name);
}

void fitcmd_print_table(const fitcmd_args *a, const fitcmd_run *run, char warn[][FITCMD_WARNING_SIZE],
                        size_t nwarn) {
  const fit_result *r = &run->result;
  printf("Fit of %zu trace%s:", a->count, a->count == 1 ? "" : "s");
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    printf("%s %s (%s", k ? "," : "", it->path, mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) printf(" of the %s", mopt_element_name(it->test.element));
    else printf(" at %.6g mm/s", it->test.speed * 1e3);
    printf(", %zu samples)", it->data.n);
  }
  printf("\n\n  %-30s %14s %14s  %s\n", "parameter", "estimate", "std. error", "unit");
  for (size_t v = 0; v < r->count; v++) {
    const fit_estimate *e = &r->estimates[v];
    const char *unit = "ms";
    double f = 1e3;
    if (e->model_index >= 0) f = fitcmd_shown_factor(e->model_index, a->model.pad_law, &unit);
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
  printf("\nCorrelation:\n  %-30s", "");
  for (size_t v = 0; v < r->count; v++) printf(" %9.9s", r->estimates[v].name);
  printf("\n");
  for (size_t u = 0; u < r->count; u++) {
    printf("  %-30s", r->estimates[u].name);
    for (size_t v = 0; v < r->count; v++) {
      double c = r->correlation[u * r->count + v];
      if (isfinite(c)) printf(" %9.4f", c);
      else printf(" %9s", "n/a");
    }
    printf("\n");
  }
  printf("\nRMS residual %.4g N, R^2 %.6f over %zu samples", r->rms, r->r_squared, r->samples);
  if (a->count > 1) {
    printf(" (");
    for (size_t k = 0; k < a->count; k++)
      printf("%s%s %.3g N / %.5f", k ? "; " : "", a->items[k].path, r->traces[k].rms, r->traces[k].r_squared);
    printf(")");
  }
  printf("\nCeres: %d iterations, stopped on %s: %s\n", r->iterations, fit_stop_name(r->stop), r->stop_message);
  printf("Forward model: %ld simulations (%ld evaluations), fixed step %.4g s%s; %.3g s\n",
         forward_simulations(run->forward), r->model_calls, run->dt,
         a->extrapolate ? ", Richardson-extrapolated from dt and dt/2" : "", r->seconds);
  for (size_t i = 0; i < nwarn; i++) printf("warning: %s\n", warn[i]);
  if (a->material_out) printf("Material written to %s\n", a->material_out);
}

int fitcmd_print_json(const fitcmd_args *a, const fitcmd_run *run, char warn[][FITCMD_WARNING_SIZE], size_t nwarn) {
  const fit_result *r = &run->result;
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cJSON_AddObjectToObject(root, "parameters");
  cJSON *offsets = cJSON_AddArrayToObject(root, "time_offsets");
  for (size_t v = 0; v < r->count; v++) {
    const fit_estimate *e = &r->estimates[v];
    cJSON *o = cJSON_CreateObject();
    json_number(o, "value", e->value);
    json_number(o, "std_error", e->std_error);
    json_number(o, "initial", e->initial);
    cJSON_AddStringToObject(o, "unit", e->unit);
    cJSON_AddBoolToObject(o, "identifiable", e->identifiable);
    if (e->model_index >= 0) {
      cJSON_AddItemToObject(params, e->name, o);
    } else {
      cJSON_AddStringToObject(o, "trace", a->items[e->trace_index].path);
      cJSON_AddItemToArray(offsets, o);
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
      json_number(fixed, forward_param_name(i), run->params[i]);
  json_number(fixed, "robot_mass", a->model.link_mass);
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
  cJSON *traces = cJSON_AddArrayToObject(root, "traces");
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", it->path);
    cJSON_AddStringToObject(o, "test", mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) cJSON_AddStringToObject(o, "element", mopt_element_name(it->test.element));
    else json_number(o, "speed_m_s", it->test.speed);
    if (!isnan(it->test.drop_height)) json_number(o, "drop_height_m", it->test.drop_height);
    cJSON_AddNumberToObject(o, "samples", (double)it->data.n);
    json_number(o, "rms_N", r->traces[k].rms);
    json_number(o, "r_squared", r->traces[k].r_squared);
    cJSON_AddItemToArray(traces, o);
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
