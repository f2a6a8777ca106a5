/* explorer/report/sobol_report.c: Sobol' indices of the conversion's error per set-up (sobol_report.h). */
#include "explorer/report/sobol_report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/io/json.h"
#include "explorer/report/uncertainty_report.h"
#include "explorer/study/layout.h"
#include "explorer/study/model_params.h"
#include "explorer/study/uncertainty.h"

/* y = v_conv / v_free - 1 of combination c by conversion m; NAN when either speed is unknown. */
static int speed_error(const sweep_plan *p, store *db, size_t c, store_method m, double *y, char *msg, size_t size) {
  *y = NAN;
  if (c == SWEEP_NONE) return 0;
  store_speed_result conv, free_pfmd;
  bool found_conv = false, found_free = false;
  if (store_get_speed_result(db, p->speeds_keys[c], m, &conv, &found_conv, msg, size) != STORE_OK ||
      store_get_speed_result(db, p->speeds_keys[c], STORE_METHOD_FREE, &free_pfmd, &found_free, msg, size) != STORE_OK)
    return -1;
  if (found_conv && found_free && free_pfmd.speed_mm_s > 0) *y = conv.speed_mm_s / free_pfmd.speed_mm_s - 1;
  return 0;
}

/* The row of group `first` and conversion m: y over the design, then the indices. */
static int group_row(const sweep_plan *p, store *db, const size_t *index, const cases_uncertainty *u, store_method m,
                     double *y, sobrep_row *row, char *msg, size_t size) {
  size_t n = u->samples, d = u->count;
  for (size_t k = 0; k < u->rows; k++)
    if (speed_error(p, db, index[k], m, &y[k], msg, size) != 0) return -1;
  row->method = m;
  unc_sobol_info info;
  char why[128];
  row->ok = unc_sobol(y, y + n, y + 2 * n, n, d, row->first, row->total, &info, why, sizeof why) == 0;
  row->used = row->ok ? info.used : 0;
  row->mean = row->ok ? info.mean : NAN;
  row->variance = row->ok ? info.variance : NAN;
  for (size_t i = 0; !row->ok && i < d; i++) row->first[i] = row->total[i] = NAN;
  return 0;
}

int sobrep_compute(const sweep_plan *p, store *db, sobrep_table *t, char *msg, size_t size) {
  memset(t, 0, sizeof *t);
  size_t groups = 0;
  for (size_t c = 0; c < p->comb_count; c++)
    if (p->combs[c].sample == 1 && p->combs[c].free_mass > 0 && p->combs[c].campaign->uncertainty->sobol) {
      groups++;
      t->design = p->combs[c].campaign->uncertainty;
    }
  if (groups == 0) return 0;
  const cases_uncertainty *u = t->design;
  t->rows = calloc(2 * groups, sizeof *t->rows);
  size_t *index = malloc(u->rows * sizeof *index);
  double *y = malloc(u->rows * sizeof *y);
  int rc = t->rows && index && y ? 0 : err_set(msg, size, -1, "out of memory computing Sobol' indices");
  static const store_method CONVERSIONS[2] = {STORE_METHOD_CONVERTED, STORE_METHOD_CONVERTED_TRIANGLE};
  for (size_t c = 0; rc == 0 && c < p->comb_count; c++) {
    if (p->combs[c].sample != 1 || !(p->combs[c].free_mass > 0)) continue;
    uncrep_group_index(p, c, u->rows, index);
    for (int k = 0; rc == 0 && k < 2; k++) {
      sobrep_row *row = &t->rows[t->count];
      row->comb = c;
      rc = group_row(p, db, index, u, CONVERSIONS[k], y, row, msg, size);
      t->count += rc == 0;
    }
  }
  free(index);
  free(y);
  if (rc != 0) sobrep_free(t);
  return rc;
}

void sobrep_free(sobrep_table *t) {
  if (!t) return;
  free(t->rows);
  memset(t, 0, sizeof *t);
}

static int write_csv(FILE *f, const sweep_plan *p, const void *table) {
  const sobrep_table *t = table;
  const cases_uncertainty *u = t->design;
  uncrep_setup_header(f, p);
  fputs(",method,output,rows_used,variance,parameter,first_order,total\n", f);
  for (size_t k = 0; k < t->count; k++) {
    const sobrep_row *r = &t->rows[k];
    for (size_t i = 0; i < u->count; i++) {
      char column[48];
      mopt_column_name((mopt_id)u->parameters[i].parameter, column, sizeof column);
      uncrep_setup_cells(f, p, &p->combs[r->comb]);
      fprintf(f, ",%s,speed_error_rel,%zu,", store_method_name(r->method), r->used);
      uncrep_cell(f, r->variance);
      fprintf(f, ",%s,", column);
      uncrep_cell(f, r->first[i]);
      fputc(',', f);
      uncrep_cell(f, r->total[i]);
      fputc('\n', f);
    }
  }
  return 0;
}

int sobrep_write_csv(const sweep_plan *p, const sobrep_table *t, const char *dir, char *msg, size_t size) {
  return t->count ? uncrep_write_table(p, t, LAYOUT_SOBOL_CSV, write_csv, dir, msg, size) : 0;
}

cJSON *sobrep_json(const sweep_plan *p, const sobrep_table *t) {
  if (t->count == 0) return NULL;
  cJSON *o = cJSON_CreateObject(), *list = cJSON_AddArrayToObject(o, "indices");
  cJSON_AddStringToObject(o, "output", "speed_error_rel = v_conv / v_free - 1 per sample (> 0: not conservative)");
  cJSON_AddStringToObject(o, "design", "Saltelli: A and B Latin hypercubes and each AB_i; first order Saltelli "
                                       "2010, total Jansen 1999");
  cJSON_AddNumberToObject(o, "design_rows", (double)t->design->rows);
  /* the estimators' sampling error falls as 1/sqrt(samples): with tens of samples an index may be off by a
   * few tenths (a first order below 0, above 1 or above its total); say so rather than let it pass as exact */
  char note[320];
  snprintf(note, sizeof note, "estimates from %zu samples: their sampling error is of order 1/sqrt(samples) "
           "(%.2f here) of the variance; a first order below 0, above 1 or above its total is that error, not a "
           "property of the model; use several hundred samples for indices to two decimals",
           t->design->samples, 1.0 / sqrt((double)t->design->samples));
  cJSON_AddStringToObject(o, "precision", note);
  for (size_t k = 0; k < t->count; k++) {
    const sobrep_row *r = &t->rows[k];
    const cases_combination *c = &p->combs[r->comb];
    cJSON *e = cJSON_CreateObject(), *first = cJSON_CreateObject(), *total = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "robot", c->robot->name);
    cJSON_AddNumberToObject(e, "payload_kg", c->payload->mass);
    cJSON_AddStringToObject(e, "device", c->device->name);
    cJSON_AddNumberToObject(e, "body_area", c->body_area->id);
    cJSON_AddNumberToObject(e, "free_mass_kg", c->free_mass);
    for (size_t o2 = 0; o2 < c->override_count; o2++) {
      char column[48];
      mopt_column_name((mopt_id)c->overrides[o2].parameter, column, sizeof column);
      cJSON_AddNumberToObject(e, column, c->overrides[o2].value);
    }
    cJSON_AddStringToObject(e, "method", store_method_name(r->method));
    cJSON_AddNumberToObject(e, "rows_used", (double)r->used);
    json_number(e, "variance", r->variance);
    for (size_t i = 0; i < t->design->count; i++) {
      char column[48];
      mopt_column_name((mopt_id)t->design->parameters[i].parameter, column, sizeof column);
      json_number(first, column, r->first[i]);
      json_number(total, column, r->total[i]);
    }
    cJSON_AddItemToObject(e, "first_order", first);
    cJSON_AddItemToObject(e, "total", total);
    cJSON_AddItemToArray(list, e);
  }
  return o;
}
