/* explorer/report/published.c: a study's results against the figures it reproduces (published.h). */
#include "explorer/report/published.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/store/method.h"
#include "explorer/study/layout.h"
#include "explorer/study/sweep_plan.h"

/* The stored permissible speed [m/s] of method m for the study's combination with `free_mass` (0: the
 * fixed PFMD); NAN when none is stored. Returns 0, or -1 with msg on a store failure. */
static int stored_speed(store *db, const sweep_plan *plan, double free_mass, store_method m, double *speed, char *msg,
                        size_t size) {
  *speed = NAN;
  if (!db) return 0;
  for (size_t i = 0; i < plan->comb_count; i++) {
    if (fabs(plan->combs[i].free_mass - free_mass) > 1e-9) continue;
    bool found = false;
    double mm_s = NAN;
    if (store_get_speed(db, plan->speeds_keys[i], m, &mm_s, NULL, 0, &found, msg, size) != STORE_OK) return -1;
    if (found) *speed = mm_s * 1e-3;
    return 0;
  }
  return 0;
}

/* Sets the deviation and verdict of a row whose published and reproduced values are filled. */
static void judge(published_row *r) {
  if (r->kind == PUBLISHED_FASTER) r->deviation = NAN;
  else if (r->kind == PUBLISHED_SPEED) r->deviation = r->reproduced / r->published - 1;
  else r->deviation = r->reproduced - r->published;
  int known = r->kind == PUBLISHED_FASTER ? !isnan(r->reproduced) : isfinite(r->deviation);
  if (!known || (r->kind != PUBLISHED_FASTER && isnan(r->tolerance))) r->verdict = PUBLISHED_NOT_JUDGED;
  else if (r->kind == PUBLISHED_FASTER) r->verdict = r->reproduced == 1 ? PUBLISHED_WITHIN : PUBLISHED_OUTSIDE;
  else r->verdict = fabs(r->deviation) <= r->tolerance * (1 + 1e-12) ? PUBLISHED_WITHIN : PUBLISHED_OUTSIDE;
}

/* The row of one published speed, gain or claim. */
static int speed_row(const cases_study *s, store *db, const sweep_plan *plan, const cases_published_speed *ps,
                     published_row *r, char *msg, size_t size) {
  const cases_published *pub = &s->published;
  *r = (published_row){.study = s, .method = ps->method, .note = ps->note, .free_mass = ps->free_mass,
                       .speed = NAN, .base_speed = NAN};
  double v = NAN;
  store_method m = STORE_METHOD_FIXED;
  if (db && !store_method_from_name(ps->method, &m)) return err_set(msg, size, -1, "unknown method '%s'", ps->method);
  if (stored_speed(db, plan, ps->free_mass, m, &v, msg, size) != 0) return -1;
  if (!isnan(ps->speed)) {
    r->kind = PUBLISHED_SPEED, r->published = ps->speed, r->reproduced = v, r->tolerance = pub->tol_speed;
  } else if (!isnan(ps->gain)) {
    if (stored_speed(db, plan, 0, STORE_METHOD_FIXED, &r->base_speed, msg, size) != 0) return -1;
    r->kind = PUBLISHED_GAIN, r->published = ps->gain, r->speed = v, r->tolerance = pub->tol_gain;
    r->reproduced = v / r->base_speed - 1;
  } else {
    if (stored_speed(db, plan, ps->faster_than, m, &r->base_speed, msg, size) != 0) return -1;
    r->kind = PUBLISHED_FASTER, r->other_mass = ps->faster_than, r->published = 1, r->speed = v;
    r->tolerance = NAN;
    r->reproduced = isnan(v) || isnan(r->base_speed) ? NAN : v > r->base_speed;
  }
  judge(r);
  return 0;
}

/* Appends the rows of one published accuracy (up to three) at rows[*n]. */
static void accuracy_rows(const cases_study *s, const cases_published_accuracy *pa, const store_summary *sum,
                          published_row *rows, size_t *n) {
  const cases_published *pub = &s->published;
  bool with_p = strcmp(pa->method, store_method_name(STORE_METHOD_CONVERTED)) == 0;
  const store_error_summary *e = with_p ? &sum->momentum : &sum->triangle;
  const struct {
    published_kind kind;
    double published, reproduced, tolerance;
  } figures[3] = {{PUBLISHED_MEAN_REL, pa->mean_dx_rel, e->mean_dx_rel, pub->tol_mean_rel},
                  {PUBLISHED_MEAN_ABS, pa->mean_dx_abs, e->mean_dx_abs_N, pub->tol_mean_abs},
                  {PUBLISHED_SHARE, pa->share_conservative, e->share_conservative, pub->tol_share}};
  for (int k = 0; k < 3; k++) {
    if (isnan(figures[k].published)) continue;
    published_row *r = &rows[(*n)++];
    *r = (published_row){.study = s, .kind = figures[k].kind, .method = pa->method, .note = pa->note,
                         .published = figures[k].published, .reproduced = figures[k].reproduced,
                         .tolerance = figures[k].tolerance, .speed = NAN, .base_speed = NAN};
    judge(r);
  }
}

int published_compare(const cases_study *study, store *db, published_row **rows, size_t *count, char *msg,
                      size_t size) {
  const cases_published *pub = &study->published;
  size_t max = pub->speed_count + 3 * pub->accuracy_count, n = 0;
  sweep_plan plan = {0};
  *rows = NULL;
  *count = 0;
  if (max == 0) return 0;
  published_row *out = calloc(max, sizeof *out);
  if (!out) return err_set(msg, size, -1, "out of memory comparing with the published figures");
  if (pub->speed_count && sweep_plan_build(study, &plan, msg, size) != 0) {
    free(out);
    return -1;
  }
  int rc = 0;
  for (size_t i = 0; rc == 0 && i < pub->speed_count; i++)
    rc = speed_row(study, db, &plan, &pub->speeds[i], &out[n++], msg, size);
  store_error_summary none = {0, NAN, NAN, NAN};
  store_summary sum = {0, none, none};
  if (rc == 0 && db && pub->accuracy_count) rc = store_summary_compute(db, NULL, &sum, msg, size) == STORE_OK ? 0 : -1;
  for (size_t i = 0; rc == 0 && i < pub->accuracy_count; i++) accuracy_rows(study, &pub->accuracy[i], &sum, out, &n);
  sweep_plan_free(&plan);
  if (rc != 0) {
    free(out);
    return -1;
  }
  *rows = out;
  *count = n;
  return 0;
}

store *published_companion_store(const char *dir, const cases_study *companion) {
  char sub[1100], path[1200];
  store *db = NULL;
  layout_companion_dir(dir, companion, sub, sizeof sub);
  layout_path(sub, LAYOUT_STORE, path, sizeof path);
  return store_open_readonly(path, &db, NULL, 0) == STORE_OK ? db : NULL;
}

/* Appends rows[0..n) to *all (of *count), freeing rows. Returns 0 or -1 (no memory). */
static int append_rows(published_row **all, size_t *count, published_row *rows, size_t n) {
  published_row *grown = n ? realloc(*all, (*count + n) * sizeof *grown) : *all;
  if (n && !grown) {
    free(rows);
    return -1;
  }
  if (n) memcpy(grown + *count, rows, n * sizeof *rows);
  *all = grown;
  *count += n;
  free(rows);
  return 0;
}

int published_compare_all(const cases_study *study, store *db, const char *dir, published_row **rows, size_t *count,
                          char *msg, size_t size) {
  published_row *part = NULL;
  size_t n = 0;
  *rows = NULL;
  *count = 0;
  if (published_compare(study, db, &part, &n, msg, size) != 0) return -1;
  int rc = append_rows(rows, count, part, n);
  for (size_t i = 0; rc == 0 && i < study->companion_count; i++) {
    const cases_study *c = &study->companions[i];
    store *cdb = published_companion_store(dir, c);
    rc = published_compare(c, cdb, &part, &n, msg, size);
    store_close(cdb, NULL, 0);
    if (rc == 0) rc = append_rows(rows, count, part, n);
  }
  if (rc != 0) {
    if (!msg[0]) err_set(msg, size, -1, "out of memory comparing with the published figures");
    free(*rows);
    *rows = NULL;
    *count = 0;
  }
  return rc;
}

/* "fixed PFMD", "free PFMD 18 kg", "converted (p) 18 kg", ...; an unknown method by its name. */
static void method_text(const char *method, double free_mass, char *out, size_t size) {
  store_method m;
  const char *name = store_method_from_name(method, &m) ? store_method_info_of(m)->text : method;
  if (free_mass > 0) snprintf(out, size, "%s %g kg", name, free_mass);
  else snprintf(out, size, "%s", name);
}

void published_row_label(const published_row *r, char *out, size_t size) {
  char m[96];
  method_text(r->method, r->free_mass, m, sizeof m);
  switch (r->kind) {
    case PUBLISHED_SPEED: snprintf(out, size, "%s: permissible speed", m); break;
    case PUBLISHED_GAIN: snprintf(out, size, "%s: speed gain over the fixed PFMD", m); break;
    case PUBLISHED_FASTER:
      snprintf(out, size, "%s: force curve below the %g kg one (higher permissible speed)", m, r->other_mass);
      break;
    case PUBLISHED_MEAN_REL: snprintf(out, size, "%s: mean relative error", m); break;
    case PUBLISHED_MEAN_ABS: snprintf(out, size, "%s: mean absolute error", m); break;
    case PUBLISHED_SHARE: snprintf(out, size, "%s: share conservative", m); break;
  }
}

const char *published_row_unit(const published_row *r) {
  switch (r->kind) {
    case PUBLISHED_SPEED: return "mm/s";
    case PUBLISHED_MEAN_ABS: return "N";
    case PUBLISHED_FASTER: return "";
    default: return "%";
  }
}

double published_row_display(const published_row *r, double v) {
  if (r->kind == PUBLISHED_SPEED) return v * 1e3;
  if (r->kind == PUBLISHED_MEAN_ABS || r->kind == PUBLISHED_FASTER) return v;
  return v * 100;
}
