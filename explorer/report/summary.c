/* explorer/report/summary.c: exports, the summary figures (seed §6.1) and the comparison with the published ones. */
#include "explorer/report/summary.h"

#include "explorer/report/study_tables.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "base/error.h"
#include "explorer/io/outfile.h"
#include "explorer/report/mechanisms.h"
#include "explorer/report/published.h"
#include "explorer/io/json.h"
#include "explorer/store/method.h"
#include "explorer/study/layout.h"
#include "physics/model.h"


static cJSON *errors_json(const store_error_summary *e) {
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "count", (double)e->count);
  json_number(o, "mean_dx_rel", e->mean_dx_rel);
  json_number(o, "mean_dx_abs_N", e->mean_dx_abs_N);
  json_number(o, "share_conservative", e->share_conservative);
  return o;
}

/* One comparison with a published figure, in the units of permissible_speeds.csv and of the errors above
 * (speeds mm/s, gains, relative errors and shares as fractions, absolute errors N). */
static cJSON *comparison_json(const published_row *r) {
  static const char *const kinds[] = {"speed_mm_s", "gain", "faster_than", "mean_dx_rel", "mean_dx_abs_N",
                                      "share_conservative"};
  static const char *const verdicts[] = {"not judged", "outside", "within"};
  double scale = r->kind == PUBLISHED_SPEED ? 1e3 : 1;
  char label[200];
  published_row_label(r, label, sizeof label);
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "study", r->study->name);
  cJSON_AddStringToObject(o, "source", r->study->published.source);
  cJSON_AddStringToObject(o, "figure", label);
  cJSON_AddStringToObject(o, "quantity", kinds[r->kind]);
  cJSON_AddStringToObject(o, "method", r->method);
  if (r->free_mass > 0) cJSON_AddNumberToObject(o, "free_mass_kg", r->free_mass);
  json_number(o, "published", scale * r->published);
  json_number(o, "reproduced", scale * r->reproduced);
  json_number(o, "deviation", r->deviation);
  json_number(o, "tolerance", r->tolerance);
  cJSON_AddStringToObject(o, "result", verdicts[r->verdict + 1]);
  if (r->note) cJSON_AddStringToObject(o, "remark", r->note);
  return o;
}

/* The study's and its companions' published figures against this run's (published.h). */
static int comparisons_json(store *db, const cases_study *study, const char *dir, cJSON *root, char *msg,
                            size_t size) {
  published_row *rows = NULL;
  size_t n = 0;
  if (published_compare_all(study, db, dir, &rows, &n, msg, size) != 0) return -1;
  if (n == 0) return 0;
  cJSON *list = cJSON_AddArrayToObject(root, "seed_comparison");
  for (size_t i = 0; i < n; i++) cJSON_AddItemToArray(list, comparison_json(&rows[i]));
  cJSON_AddStringToObject(root, "seed_comparison_definitions",
                          "deviation: reproduced / published - 1 for speeds, reproduced - published otherwise; "
                          "result: within or outside the tolerance of the deviation, not judged without one");
  free(rows);
  return 0;
}

/* The run's record (store_run_row): where the numbers come from. NULL when none is stored. */
static cJSON *run_json(store *db, char *msg, size_t size) {
  store_run_row *r = calloc(1, sizeof *r);
  bool found = false;
  if (!r || store_last_run(db, r, &found, msg, size) != STORE_OK || !found) {
    if (!r) err_set(msg, size, -1, "out of memory writing summary.json");
    free(r);
    return NULL;
  }
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "study", r->study_name);
  cJSON_AddStringToObject(o, "study_path", r->study_path);
  cJSON_AddStringToObject(o, "study_hash", r->study_hash);
  cJSON_AddStringToObject(o, "cases_dir", r->cases_dir);
  cJSON_AddStringToObject(o, "cases_hash", r->cases_hash);
  cJSON_AddStringToObject(o, "program_version", r->program_version);
  cJSON_AddNumberToObject(o, "physics_version", r->physics_version);
  cJSON_AddStringToObject(o, "command_line", r->command_line);
  cJSON_AddStringToObject(o, "started_utc", r->started_utc);
  cJSON_AddStringToObject(o, "finished_utc", r->finished_utc);
  cJSON_AddStringToObject(o, "status", store_run_status_name(r->status));
  cJSON_AddNumberToObject(o, "threads", r->threads);
  free(r);
  return o;
}

/* The configurations of the run with every resolved parameter (names with their units). */
static int configurations_json(store *db, cJSON *root, char *msg, size_t size) {
  store_configuration *list = NULL;
  size_t n = 0;
  if (store_plan_configurations(db, &list, &n, msg, size) != STORE_OK) return -1;
  cJSON *array = cJSON_AddArrayToObject(root, "configurations");
  for (size_t i = 0; i < n; i++) {
    const store_configuration *c = &list[i];
    cJSON *o = cJSON_CreateObject(), *params = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "label", c->label);
    cJSON_AddStringToObject(o, "key", c->key);
    cJSON_AddStringToObject(o, "robot", c->robot);
    cJSON_AddNumberToObject(o, "payload_kg", c->payload_kg);
    cJSON_AddStringToObject(o, "device", c->device);
    cJSON_AddNumberToObject(o, "body_area", c->body_area);
    cJSON_AddNumberToObject(o, "free_mass_kg", c->free_mass_kg);
    for (size_t k = 0; k < c->parameter_count; k++) {
      if (c->parameters[k].text[0]) cJSON_AddStringToObject(params, c->parameters[k].name, c->parameters[k].text);
      else json_number(params, c->parameters[k].name, c->parameters[k].value);
    }
    cJSON_AddItemToObject(o, "parameters", params);
    cJSON_AddItemToArray(array, o);
  }
  free(list);
  return 0;
}

/* Per method: the permissible speeds of the run, how many lie above the speeds studied and how many
 * conversions are not conservative. */
static int speed_flags_json(store *db, cJSON *root, char *msg, size_t size) {
  store_speed_flags flags[STORE_METHOD_COUNT];
  if (store_speed_flags_count(db, flags, msg, size) != STORE_OK) return -1;
  cJSON *o = cJSON_AddObjectToObject(root, "permissible_speeds");
  for (int m = 0; m < STORE_METHOD_COUNT; m++) {
    cJSON *e = cJSON_AddObjectToObject(o, store_method_name((store_method)m));
    cJSON_AddNumberToObject(e, "count", (double)flags[m].count);
    cJSON_AddNumberToObject(e, "with_speed", (double)flags[m].with_speed);
    cJSON_AddNumberToObject(e, "extrapolated", (double)flags[m].extrapolated);
    if (store_method_info_of((store_method)m)->conversion)
      cJSON_AddNumberToObject(e, "not_conservative", (double)flags[m].not_conservative);
  }
  cJSON_AddStringToObject(root, "permissible_speeds_definitions",
                          "extrapolated: found above the speeds studied, by simulating beyond them (in proportion where the "
                          "model is linear in the speed); not_conservative: "
                          "a converted speed above the free PFMD's speed of the same configuration");
  return 0;
}

/* Writes the text `data` and a line break. */
static int write_text_line(FILE *out, void *data, char *msg, size_t size) {
  (void)msg, (void)size;
  return fputs(data, out) >= 0 && fputc('\n', out) != EOF ? 0 : -1;
}

/* "computed_payloads": the study's payloads not pinned in robots.yaml, with the m_L, m_D, c_T computed for
 * them (explorer/study/robot_payload.h), whether they exceed the rated payload, and how; absent when the
 * study pins every payload. */
static void computed_payloads_json(const cases_study *study, cJSON *root) {
  cJSON *list = NULL;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    for (size_t i = 0; i < cp->payload_count; i++) {
      const cases_payload *p = cp->payloads[i];
      if (!p->from_kinematics) continue;
      if (!list) list = cJSON_AddArrayToObject(root, "computed_payloads");
      cJSON *o = cJSON_CreateObject();
      cJSON_AddStringToObject(o, "robot", cp->robot->name);
      cJSON_AddNumberToObject(o, "payload_kg", p->mass);
      cJSON_AddNumberToObject(o, "percent_of_rated_payload", p->percent_of_rated);
      cJSON_AddBoolToObject(o, "above_rated_payload", p->above_rated);
      if (!cp->kinematic_masses) { /* `masses: kinematics` replaces them: the configurations' parameters */
        cJSON_AddNumberToObject(o, "link_mass_kg", p->link_mass);
        cJSON_AddNumberToObject(o, "drive_mass_kg", p->drive_mass);
      }
      cJSON_AddNumberToObject(o, "joint_stiffness_N_per_mm", p->joint_stiffness / 1e3);
      cJSON_AddStringToObject(o, "masses_source", cp->kinematic_masses ? "masses: kinematics (rotor inertias as "
                                                                         "given; see configurations' parameters)"
                                                                       : "kinematics with the payload_model");
      cJSON_AddStringToObject(o, "basis", p->basis);
      cJSON_AddItemToArray(list, o);
    }
  }
}

/* An uncertainty study's uncertainty.csv, sobol.csv and p_conservative_map.csv from its tables, and their
 * figures in root. Returns 0, or -1 with msg. */
static int uncertainty_json(const sweep_plan *plan, const cases_study *study, const stables *t, const char *dir,
                            cJSON *root, char *msg, size_t size) {
  if (uncrep_write_csv(plan, &t->uncertainty, dir, msg, size) != 0 || sobrep_write_csv(plan, &t->sobol, dir, msg, size) != 0 ||
      pcmap_write_csv(plan, &t->p_map, dir, msg, size) != 0)
    return -1;
  cJSON *u = uncrep_json(study, &t->uncertainty), *j = sobrep_json(plan, &t->sobol);
  if (u) cJSON_AddItemToObject(root, "uncertainty", u);
  if (j) cJSON_AddItemToObject(root, "sobol", j);
  return 0;
}

static int write_summary(store *db, const cases_study *study, const sweep_plan *plan, const stables *tables,
                         const char *dir, const char *path, char *msg, size_t size) {
  store_summary s;
  if (store_summary_compute(db, NULL, &s, msg, size) != STORE_OK) return -1;
  cJSON *root = cJSON_CreateObject(), *run = run_json(db, msg, size);
  cJSON_AddStringToObject(root, "study", study->name);
  if (run) cJSON_AddItemToObject(root, "run", run);
  cJSON_AddNumberToObject(root, "conversions", (double)s.conversions);
  cJSON_AddItemToObject(root, "momentum", errors_json(&s.momentum));
  cJSON_AddItemToObject(root, "triangle", errors_json(&s.triangle));
  cJSON_AddStringToObject(root, "definitions",
                          "dx_rel = F_conv / F_free - 1, dx_abs = F_conv - F_free (seed Eqs. 6.6, 6.7), against "
                          "the free PFMD simulated; conservative: dx_abs >= 0");
  const char *caveat = phys_drive_caveat(study->options.drive);
  if (caveat) cJSON_AddStringToObject(root, "model_caveat", caveat);
  computed_payloads_json(study, root);
  int failed = speed_flags_json(db, root, msg, size) != 0;
  if (!failed && study->uncertainty) /* one configuration per sample: too many to list, results.sqlite has them */
    cJSON_AddStringToObject(root, "configurations_note", "an uncertainty study's configurations (one per sample) "
                            "are in results.sqlite (tables configurations, configuration_parameters)");
  else if (!failed)
    failed = configurations_json(db, root, msg, size) != 0;
  failed = failed || comparisons_json(db, study, dir, root, msg, size) != 0;
  failed = failed || (mechanisms_json(root, study, db) != 0 && err_set(msg, size, -1, "out of memory writing %s", path));
  if (!failed && plan && tables && study->uncertainty)
    failed = uncertainty_json(plan, study, tables, dir, root, msg, size) != 0;
  if (failed) {
    cJSON_Delete(root);
    return -1;
  }
  char *text = cJSON_Print(root);
  cJSON_Delete(root);
  if (!text) return err_set(msg, size, -1, "out of memory writing %s", path);
  int rc = outfile_write(path, write_text_line, text, msg, size);
  free(text);
  return rc;
}

int summary_write_results(store *db, const char *dir, char *msg, size_t size) {
  char path[2048];
  layout_path(dir, LAYOUT_RESULTS_CSV, path, sizeof path);
  return store_export_results_csv(db, path, msg, size) == STORE_OK ? 0 : -1;
}

int summary_write(store *db, const cases_study *study, const sweep_plan *plan, const stables *tables, const char *dir,
                  char *msg, size_t size) {
  char path[2048];
  layout_path(dir, LAYOUT_SPEEDS_CSV, path, sizeof path);
  if (store_export_permissible_speeds_csv(db, path, msg, size) != STORE_OK) return -1;
  layout_path(dir, LAYOUT_SUMMARY, path, sizeof path);
  return write_summary(db, study, plan, tables, dir, path, msg, size);
}
