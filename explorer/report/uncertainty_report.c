/* explorer/report/uncertainty_report.c: percentiles and P(conservative) of a study's Monte Carlo samples
 * (uncertainty_report.h). */
#include "explorer/report/uncertainty_report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/io/json.h"
#include "explorer/io/outfile.h"
#include "explorer/store/method.h"
#include "explorer/study/layout.h"
#include "explorer/study/model_params.h"
#include "explorer/study/uncertainty.h"

int uncrep_same_setup(const cases_combination *c, const cases_combination *d) {
  if (c->campaign != d->campaign || c->payload != d->payload || c->device != d->device ||
      c->body_area != d->body_area || c->override_count != d->override_count)
    return 0;
  for (size_t i = 0; i < c->override_count; i++)
    if (c->overrides[i].parameter != d->overrides[i].parameter || c->overrides[i].value != d->overrides[i].value)
      return 0;
  return 1;
}

int uncrep_same_group(const cases_combination *c, const cases_combination *d) {
  return c->free_mass == d->free_mass && uncrep_same_setup(c, d);
}

/* The methods of a group: the fixed PFMD's, or the free one's four. */
static size_t group_methods(const cases_combination *c, store_method out[4]) {
  if (c->free_mass == 0) {
    out[0] = STORE_METHOD_FIXED;
    return 1;
  }
  out[0] = STORE_METHOD_FREE, out[1] = STORE_METHOD_CONVERTED, out[2] = STORE_METHOD_CONVERTED_TRIANGLE;
  out[3] = STORE_METHOD_ISO_ANNEX_A;
  return 4;
}

/* The row of group `first` (sample 1) and method m from the samples' combinations index[0..n). */
static int group_row(const sweep_plan *p, store *db, const size_t *index, size_t n, store_method m, double *speeds,
                     uncrep_row *row, char *msg, size_t size) {
  static const double PROBABILITIES[3] = {0.05, 0.5, 0.95};
  memset(row, 0, sizeof *row);
  row->method = m;
  for (size_t j = 0; j < n; j++) {
    store_speed_result r;
    bool found = false;
    speeds[j] = NAN;
    if (index[j] == SWEEP_NONE) continue;
    if (store_get_speed_result(db, p->speeds_keys[index[j]], m, &r, &found, msg, size) != STORE_OK) return -1;
    if (!found || !isfinite(r.speed_mm_s)) {
      row->no_speed++;
      continue;
    }
    speeds[j] = r.speed_mm_s;
    row->extrapolated += r.extrapolated == 1;
    if (r.conservative >= 0) {
      row->compared++;
      row->conservative += r.conservative == 1;
    }
  }
  double q[3];
  row->samples = unc_percentiles(speeds, n, PROBABILITIES, 3, q);
  row->p05 = q[0], row->p50 = q[1], row->p95 = q[2];
  return 0;
}

void uncrep_group_index(const sweep_plan *p, size_t first, size_t rows, size_t *index) {
  for (size_t j = 0; j < rows; j++) index[j] = SWEEP_NONE;
  for (size_t c = first; c < p->comb_count; c++) /* the samples follow sample 1 in the plan */
    if (p->combs[c].sample >= 1 && p->combs[c].sample <= rows && uncrep_same_group(&p->combs[first], &p->combs[c]))
      index[p->combs[c].sample - 1] = c;
}

/* Appends the rows of the group whose sample-1 combination is `first`. */
static int add_group(const sweep_plan *p, store *db, size_t first, size_t n, size_t *index, double *speeds,
                     uncrep_table *t, char *msg, size_t size) {
  uncrep_group_index(p, first, n, index);
  store_method methods[4];
  size_t count = group_methods(&p->combs[first], methods);
  for (size_t k = 0; k < count; k++) {
    uncrep_row *row = &t->rows[t->count];
    if (group_row(p, db, index, n, methods[k], speeds, row, msg, size) != 0) return -1;
    row->comb = first;
    t->count++;
    int conversion = methods[k] == STORE_METHOD_CONVERTED ? 0 : methods[k] == STORE_METHOD_CONVERTED_TRIANGLE ? 1 : -1;
    if (conversion >= 0) t->compared[conversion] += row->compared, t->conservative[conversion] += row->conservative;
    t->no_speed += row->no_speed, t->extrapolated += row->extrapolated;
  }
  return 0;
}

int uncrep_compute(const sweep_plan *p, store *db, uncrep_table *t, char *msg, size_t size) {
  memset(t, 0, sizeof *t);
  size_t groups = 0;
  for (size_t c = 0; c < p->comb_count; c++) {
    if (p->combs[c].sample != 1) continue;
    groups++;
    t->samples = p->combs[c].campaign->uncertainty->samples;
  }
  if (groups == 0) return 0;
  t->rows = calloc(groups * 4, sizeof *t->rows);
  size_t *index = malloc(t->samples * sizeof *index);
  double *speeds = malloc(t->samples * sizeof *speeds);
  int rc = t->rows && index && speeds ? 0 : err_set(msg, size, -1, "out of memory summing up the samples");
  for (size_t c = 0; rc == 0 && c < p->comb_count; c++)
    if (p->combs[c].sample == 1) rc = add_group(p, db, c, t->samples, index, speeds, t, msg, size);
  free(index);
  free(speeds);
  if (rc != 0) uncrep_free(t);
  return rc;
}

void uncrep_free(uncrep_table *t) {
  if (!t) return;
  free(t->rows);
  memset(t, 0, sizeof *t);
}

/* ---- uncertainty.csv ---------------------------------------------------------------------------- */

size_t uncrep_plan_varied(const sweep_plan *p, int *ids) {
  int seen[MOPT_COUNT] = {0};
  for (size_t c = 0; c < p->comb_count; c++)
    for (size_t i = 0; i < p->combs[c].override_count; i++) seen[p->combs[c].overrides[i].parameter] = 1;
  size_t n = 0;
  for (int id = 0; id < MOPT_COUNT; id++)
    if (seen[id]) ids[n++] = id;
  return n;
}

void uncrep_cell(FILE *f, double x) {
  char buf[40];
  if (!isfinite(x)) return;
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (strtod(buf, NULL) == x) break;
  }
  fputs(buf, f);
}

void uncrep_setup_header(FILE *f, const sweep_plan *p) {
  int ids[MOPT_COUNT];
  size_t varied = uncrep_plan_varied(p, ids);
  fputs("robot,payload_kg,device,body_area,free_mass_kg", f);
  for (size_t i = 0; i < varied; i++) {
    char column[48];
    mopt_column_name((mopt_id)ids[i], column, sizeof column);
    fprintf(f, ",%s", column);
  }
}

void uncrep_setup_cells(FILE *f, const sweep_plan *p, const cases_combination *c) {
  int ids[MOPT_COUNT];
  size_t varied = uncrep_plan_varied(p, ids);
  fprintf(f, "%s,", c->robot->name);
  uncrep_cell(f, c->payload->mass);
  fprintf(f, ",%s,%d,", c->device->name, c->body_area->id);
  uncrep_cell(f, c->free_mass);
  for (size_t i = 0; i < varied; i++) {
    fputc(',', f);
    for (size_t o = 0; o < c->override_count; o++)
      if (c->overrides[o].parameter == ids[i]) uncrep_cell(f, c->overrides[o].value);
  }
}

typedef struct {
  const sweep_plan *plan;
  const void *table;
  uncrep_csv_rows rows;
} csv_job;

static int write_job(FILE *f, void *data, char *msg, size_t size) {
  (void)msg, (void)size;
  const csv_job *job = data;
  return job->rows(f, job->plan, job->table) != 0 || ferror(f) ? -1 : 0;
}

int uncrep_write_table(const sweep_plan *p, const void *table, layout_file file, uncrep_csv_rows rows, const char *dir,
                       char *msg, size_t size) {
  char path[2048];
  layout_path(dir, file, path, sizeof path);
  csv_job job = {p, table, rows};
  return outfile_write(path, write_job, &job, msg, size);
}

static int write_csv(FILE *f, const sweep_plan *p, const void *table) {
  const uncrep_table *t = table;
  uncrep_setup_header(f, p);
  fputs(",method,samples,samples_without_speed,samples_extrapolated,speed_p05_mm_s,speed_p50_mm_s,speed_p95_mm_s,"
        "p_conservative,p_conservative_samples\n", f);
  for (size_t k = 0; k < t->count; k++) {
    const uncrep_row *r = &t->rows[k];
    int conversion = store_method_info_of(r->method)->conversion;
    uncrep_setup_cells(f, p, &p->combs[r->comb]);
    fprintf(f, ",%s,%zu,%zu,%zu,", store_method_name(r->method), r->samples, r->no_speed, r->extrapolated);
    uncrep_cell(f, r->p05), fputc(',', f), uncrep_cell(f, r->p50), fputc(',', f), uncrep_cell(f, r->p95), fputc(',', f);
    if (conversion && r->compared) uncrep_cell(f, (double)r->conservative / (double)r->compared);
    if (conversion) fprintf(f, ",%zu", r->compared);
    else fputc(',', f);
    fputc('\n', f);
  }
  return 0;
}

int uncrep_write_csv(const sweep_plan *p, const uncrep_table *t, const char *dir, char *msg, size_t size) {
  return t->samples ? uncrep_write_table(p, t, LAYOUT_UNCERTAINTY_CSV, write_csv, dir, msg, size) : 0;
}

/* ---- summary.json and report.html --------------------------------------------------------------- */

void uncrep_describe(const cases_uncertain *p, char *out, size_t size) {
  static const char *const ABSOLUTE[] = {"uniform", "normal", "lognormal"};
  static const char *const RELATIVE[] = {"uniform_relative", "normal_relative", "lognormal_relative"};
  if (p->relative) snprintf(out, size, "%s %g", RELATIVE[p->kind], p->b);
  else snprintf(out, size, "%s [%g, %g] %s", ABSOLUTE[p->kind], p->a, p->b, mopt_options[p->parameter].si_unit);
}

cJSON *uncrep_json(const cases_study *study, const uncrep_table *t) {
  const cases_uncertainty *u = study->uncertainty;
  if (!u || t->samples == 0) return NULL;
  cJSON *o = cJSON_CreateObject(), *params = cJSON_AddObjectToObject(o, "parameters");
  cJSON_AddNumberToObject(o, "samples", (double)u->samples);
  cJSON_AddNumberToObject(o, "seed", (double)u->seed);
  cJSON_AddStringToObject(o, "sampling", "Latin hypercube (GSL MT19937)");
  for (size_t i = 0; i < u->count; i++) {
    char name[48], text[128];
    mopt_column_name((mopt_id)u->parameters[i].parameter, name, sizeof name);
    uncrep_describe(&u->parameters[i], text, sizeof text);
    cJSON_AddStringToObject(params, name, text);
  }
  cJSON *p = cJSON_AddObjectToObject(o, "p_conservative");
  static const char *const NAMES[2] = {"converted", "converted_triangle"};
  for (int k = 0; k < 2; k++)
    json_number(p, NAMES[k], t->compared[k] ? (double)t->conservative[k] / (double)t->compared[k] : NAN);
  cJSON_AddNumberToObject(o, "samples_without_speed", (double)t->no_speed);
  cJSON_AddNumberToObject(o, "samples_extrapolated", (double)t->extrapolated);
  char words[400];
  if (uncrep_caveat(t, words, sizeof words)) cJSON_AddStringToObject(o, "warning", words);
  cJSON_AddStringToObject(o, "definitions", "p_conservative: the share of samples (every set-up and free mass) whose "
                                            "converted permissible speed is at most the same sample's free one; "
                                            "uncertainty.csv has it per set-up with the speeds' 5th, 50th and 95th "
                                            "percentiles");
  return o;
}

size_t uncrep_caveat(const uncrep_table *t, char *out, size_t size) {
  size_t n = 0;
  out[0] = '\0';
  if (t->no_speed)
    n += (size_t)snprintf(out, size, "%zu sample speeds are missing from the percentiles (no permissible speed: above "
                          "the search's limit, a failed search or a refused model), so a percentile there describes "
                          "the remaining samples only. ", t->no_speed);
  if (t->extrapolated && n < size)
    n += (size_t)snprintf(out + n, size - n, "%zu sample speeds lie above the speeds studied (found by simulating "
                          "beyond them, or in proportion for a model linear in the speed: extrapolated). ", t->extrapolated);
  if (n && n < size)
    n += (size_t)snprintf(out + n, size - n, "uncertainty.csv counts both per row (samples_without_speed, "
                          "samples_extrapolated).");
  return n;
}

/* A speed cell of the table. */
static void speed(FILE *f, double x) {
  if (isfinite(x)) fprintf(f, "<td class=n>%.0f</td>", x);
  else fputs("<td>&mdash;</td>", f);
}

void uncrep_html(FILE *f, const sweep_plan *p, const uncrep_table *t, void (*esc)(FILE *, const char *)) {
  if (t->samples == 0) return;
  const cases_uncertainty *u = p->combs[t->rows[0].comb].campaign->uncertainty;
  fprintf(f, "<h2>Uncertainty: %zu samples</h2>\n<p class=note>Each sample draws every uncertain parameter from its "
          "distribution (Latin hypercube, seed %lu) and runs as a set-up of its own; the table gives the spread "
          "of each method's permissible speed over the samples and, for the conversions, P(conservative): the "
          "share of samples whose converted speed is at most the same sample's free one. Parameters: ",
          t->samples, u->seed);
  for (size_t i = 0; i < u->count; i++) {
    char name[48], text[128];
    mopt_study_name((mopt_id)u->parameters[i].parameter, name, sizeof name);
    uncrep_describe(&u->parameters[i], text, sizeof text);
    fprintf(f, "%s%s ", i ? "; " : "", name);
    esc(f, text);
  }
  fputs(".</p>\n", f);
  char words[400];
  if (uncrep_caveat(t, words, sizeof words)) {
    fputs("<p><strong>Warning:</strong> ", f);
    esc(f, words);
    fputs("</p>\n", f);
  }
  fputs("<table><tr><th>set-up</th><th>m<sub>H</sub> [kg]</th><th>method</th><th>samples</th>"
        "<th>p05 [mm/s]</th><th>p50 [mm/s]</th><th>p95 [mm/s]</th><th>P(conservative)</th></tr>\n", f);
  for (size_t k = 0; k < t->count; k++) {
    const uncrep_row *r = &t->rows[k];
    const cases_combination *c = &p->combs[r->comb];
    char setup[400], vary[256];
    scenario_vary_title(c, vary, sizeof vary);
    snprintf(setup, sizeof setup, "%s %g kg, %s, area %d%s%s", c->robot->name, c->payload->mass, c->device->name,
             c->body_area->id, vary[0] ? ", " : "", vary);
    fputs("<tr><td>", f);
    esc(f, setup);
    fprintf(f, "</td><td class=n>%g</td><td>%s</td><td class=n>%zu", c->free_mass,
            store_method_info_of(r->method)->html_title, r->samples);
    if (r->no_speed || r->extrapolated) fprintf(f, " (%zu without a speed, %zu extrapolated)", r->no_speed, r->extrapolated);
    fputs("</td>", f);
    speed(f, r->p05), speed(f, r->p50), speed(f, r->p95);
    if (store_method_info_of(r->method)->conversion && r->compared)
      fprintf(f, "<td class=n>%.0f %%</td></tr>\n", 100.0 * (double)r->conservative / (double)r->compared);
    else
      fputs("<td></td></tr>\n", f);
  }
  fputs("</table>\n", f);
}
