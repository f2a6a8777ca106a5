/* explorer/study/study_published.c: a study's `published:` - the figures of a publication it reproduces
 * and the tolerances they are judged by (report/published.c compares them with the results). */
#include "explorer/study/study_published.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/store/method.h"
#include "explorer/study/case_file.h"
#include "explorer/study/study_expand.h"

static const ydoc_key PUBLISHED_KEYS[] = {{"source", 1}, {"tolerances", 0}, {"speeds", 0}, {"accuracy", 0}, {NULL, 0}};
static const ydoc_key TOLERANCE_KEYS[] = {{"speed_percent", 0},   {"gain_points", 0}, {"share_points", 0},
                                          {"mean_rel_points", 0}, {"mean_abs_N", 0},  {NULL, 0}};
static const ydoc_key PUBLISHED_SPEED_KEYS[] = {{"method", 1},       {"free_mass_kg", 0},
                                                {"speed_mm_s", 0},   {"gain_percent", 0},
                                                {"faster_than_free_mass_kg", 0}, {"note", 0},
                                                {NULL, 0}};
static const ydoc_key PUBLISHED_ACCURACY_KEYS[] = {{"method", 1},        {"mean_dx_rel_percent", 0},
                                                   {"mean_dx_abs_N", 0}, {"share_conservative_percent", 0},
                                                   {"note", 0},          {NULL, 0}};

/* Number of set-ups (robot, payload, device, body area) a study runs. */
static size_t setup_count(const cases_study *s) {
  size_t n = 0;
  for (size_t k = 0; k < s->campaign_count; k++)
    n += s->campaigns[k].payload_count * s->campaigns[k].device_count * s->campaigns[k].body_area_count;
  return n;
}

/* 1 when the study's campaigns run the free PFMD with `mass` [kg]. */
static int study_runs_free_mass(const cases_study *s, double mass) {
  for (size_t k = 0; k < s->campaign_count; k++)
    for (size_t d = 0; d < s->campaigns[k].device_count; d++) {
      size_t count = 0;
      const double *m = cases_campaign_free_masses(&s->campaigns[k], s->campaigns[k].devices[d], &count);
      for (size_t i = 0; i < count; i++)
        if (fabs(m[i] - mass) < 1e-9) return 1;
    }
  return 0;
}

/* Reads the tolerances (percent and points -> fractions); absent ones stay NAN, not judged. */
static cases_status parse_tolerances(ydoc *c, const yaml_node_t *n, cases_published *pub) {
  YDOC_TRY(ydoc_check_mapping(c, n, "the tolerances", TOLERANCE_KEYS));
  YDOC_TRY(ydoc_get_number(c, n, "speed_percent", &YDOC_NON_NEGATIVE, &pub->tol_speed));
  YDOC_TRY(ydoc_get_number(c, n, "gain_points", &YDOC_NON_NEGATIVE, &pub->tol_gain));
  YDOC_TRY(ydoc_get_number(c, n, "share_points", &YDOC_NON_NEGATIVE, &pub->tol_share));
  YDOC_TRY(ydoc_get_number(c, n, "mean_rel_points", &YDOC_NON_NEGATIVE, &pub->tol_mean_rel));
  YDOC_TRY(ydoc_get_number(c, n, "mean_abs_N", &YDOC_NON_NEGATIVE, &pub->tol_mean_abs));
  pub->tol_speed /= 100, pub->tol_gain /= 100, pub->tol_share /= 100, pub->tol_mean_rel /= 100;
  return CASES_OK;
}

/* Checks that a published speed names a free mass the study runs, and exactly one figure. */
static cases_status check_published_speed(ydoc *c, const yaml_node_t *n, const cases_study *s,
                                          const cases_published_speed *ps) {
  int fixed = strcmp(ps->method, "fixed") == 0;
  int kinds = !isnan(ps->speed) + !isnan(ps->gain) + (ps->faster_than > 0);
  if (kinds != 1) return ydoc_fail(c, n, "give exactly one of speed_mm_s, gain_percent, faster_than_free_mass_kg");
  if (fixed && ps->free_mass > 0) return ydoc_fail(c, n, "the fixed PFMD has no free mass; drop 'free_mass_kg'");
  if (fixed && isnan(ps->speed)) return ydoc_fail(c, n, "the fixed PFMD's figure is a speed_mm_s");
  if (!fixed && !(ps->free_mass > 0)) return ydoc_fail(c, n, "'free_mass_kg' is needed for method %s", ps->method);
  const double mass[2] = {ps->free_mass, ps->faster_than};
  for (int i = 0; i < 2; i++)
    if (mass[i] > 0 && !study_runs_free_mass(s, mass[i]))
      return ydoc_fail(c, n, "the study runs no free PFMD of %g kg (set free_masses_kg)", mass[i]);
  return CASES_OK;
}

/* Reads the required key `method`, one of `choices`, into a new string *out. */
static cases_status get_method(ydoc *c, const yaml_node_t *n, const char *const *choices, char **out) {
  int i = 0;
  YDOC_TRY(ydoc_get_choice(c, n, "method", choices, &i));
  *out = strdup(choices[i]);
  return *out ? CASES_OK : ydoc_no_memory(c);
}

/* Reads one published speed. */
static cases_status parse_published_speed(ydoc *c, const yaml_node_t *n, const cases_study *s,
                                          cases_published_speed *ps) {
  YDOC_TRY(ydoc_check_mapping(c, n, "a published speed", PUBLISHED_SPEED_KEYS));
  ps->loc = ydoc_loc(n);
  ps->speed = ps->gain = NAN;
  YDOC_TRY(get_method(c, n, store_method_names(), &ps->method));
  YDOC_TRY(ydoc_get_number(c, n, "free_mass_kg", &YDOC_POSITIVE, &ps->free_mass));
  YDOC_TRY(ydoc_get_number(c, n, "speed_mm_s", &YDOC_POSITIVE, &ps->speed));
  YDOC_TRY(ydoc_get_number(c, n, "gain_percent", &YDOC_ANY_FINITE, &ps->gain));
  YDOC_TRY(ydoc_get_number(c, n, "faster_than_free_mass_kg", &YDOC_POSITIVE, &ps->faster_than));
  YDOC_TRY(ydoc_get_text(c, n, "note", &ps->note));
  ps->speed *= MM;
  ps->gain /= 100;
  return check_published_speed(c, n, s, ps);
}

/* Reads one published accuracy (percent -> fractions); absent figures stay NAN. */
static cases_status parse_published_accuracy(ydoc *c, const yaml_node_t *n, cases_published_accuracy *pa) {
  static const ydoc_range PERCENT = {0.0, 100.0, 0};
  YDOC_TRY(ydoc_check_mapping(c, n, "a published accuracy", PUBLISHED_ACCURACY_KEYS));
  pa->mean_dx_rel = pa->mean_dx_abs = pa->share_conservative = NAN;
  YDOC_TRY(get_method(c, n, store_method_conversion_names(), &pa->method));
  YDOC_TRY(ydoc_get_number(c, n, "mean_dx_rel_percent", &YDOC_ANY_FINITE, &pa->mean_dx_rel));
  YDOC_TRY(ydoc_get_number(c, n, "mean_dx_abs_N", &YDOC_ANY_FINITE, &pa->mean_dx_abs));
  YDOC_TRY(ydoc_get_number(c, n, "share_conservative_percent", &PERCENT, &pa->share_conservative));
  YDOC_TRY(ydoc_get_text(c, n, "note", &pa->note));
  pa->mean_dx_rel /= 100;
  pa->share_conservative /= 100;
  return CASES_OK;
}

/* Its speeds need a study of one set-up, whose fixed PFMD gives the gains' base. */
cases_status study_published_parse(ydoc *c, const yaml_node_t *n, cases_study *s) {
  cases_published *pub = &s->published;
  void *mem;
  pub->tol_speed = pub->tol_gain = pub->tol_share = pub->tol_mean_rel = pub->tol_mean_abs = NAN;
  YDOC_TRY(ydoc_check_mapping(c, n, "published", PUBLISHED_KEYS));
  YDOC_TRY(ydoc_get_text(c, n, "source", &pub->source));
  const yaml_node_t *tol = ydoc_find(c, n, "tolerances"), *seq = ydoc_find(c, n, "speeds");
  if (tol) YDOC_TRY(parse_tolerances(c, tol, pub));
  if (seq) {
    YDOC_TRY(ydoc_need_list(c, seq, "speeds"));
    if (setup_count(s) != 1 || !s->campaigns[0].run_fixed)
      return ydoc_fail(c, seq, "published speeds need a study of one set-up (one robot, payload, device, "
                       "body area) with the fixed PFMD; this one has %zu set-ups", setup_count(s));
    YDOC_TRY(ydoc_alloc_list(c, seq, "speeds", sizeof *pub->speeds, &mem, &pub->speed_count));
    pub->speeds = mem;
    for (size_t i = 0; i < pub->speed_count; i++)
      YDOC_TRY(parse_published_speed(c, ydoc_list_item(c, seq, i), s, &pub->speeds[i]));
  }
  seq = ydoc_find(c, n, "accuracy");
  if (!seq) return CASES_OK;
  YDOC_TRY(ydoc_alloc_list(c, seq, "accuracy", sizeof *pub->accuracy, &mem, &pub->accuracy_count));
  pub->accuracy = mem;
  for (size_t i = 0; i < pub->accuracy_count; i++)
    YDOC_TRY(parse_published_accuracy(c, ydoc_list_item(c, seq, i), &pub->accuracy[i]));
  return CASES_OK;
}

void study_published_free(cases_published *pub) {
  free(pub->source);
  for (size_t i = 0; pub->speeds && i < pub->speed_count; i++) free(pub->speeds[i].method), free(pub->speeds[i].note);
  free(pub->speeds);
  for (size_t i = 0; pub->accuracy && i < pub->accuracy_count; i++)
    free(pub->accuracy[i].method), free(pub->accuracy[i].note);
  free(pub->accuracy);
  memset(pub, 0, sizeof *pub);
}
