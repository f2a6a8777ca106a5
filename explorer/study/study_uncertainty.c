/* explorer/study/study_uncertainty.c: a study's `uncertainty:` block and its design (study_uncertainty.h). */
#include "explorer/study/study_uncertainty.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/cli/units.h"
#include "explorer/study/model_params.h"
#include "explorer/study/study_vary.h"
#include "explorer/study/uncertainty.h"

static const ydoc_key BLOCK_KEYS[] = {{"samples", 1}, {"seed", 0}, {"sobol", 0}, {"parameters", 1}, {NULL, 0}};
/* The distributions a parameter may have, in this order: [0, 2) two values, [2, 5) one fraction. */
static const char *const KINDS[] = {"uniform", "normal", "uniform_relative", "normal_relative", "lognormal_relative",
                                    NULL};
static const int KIND_OF[] = {UNC_UNIFORM, UNC_NORMAL, UNC_UNIFORM, UNC_NORMAL, UNC_LOGNORMAL};
/* Most samples of a study: each is a combination per set-up. */
#define MAX_SAMPLES 100000

/* Reads the two values [a, b] of an absolute distribution of parameter id. */
static cases_status read_pair(ydoc *c, const units_system *sys, const yaml_node_t *n, const char *name, int id,
                              cases_uncertain *p) {
  char why[256];
  if (n->type != YAML_SEQUENCE_NODE || ydoc_list_length(n) != 2)
    return ydoc_fail(c, n, "uncertainty: %s: give two values [%s]", name, p->kind == UNC_UNIFORM ? "lo, hi" : "mean, sd");
  double v[2];
  for (size_t i = 0; i < 2; i++) {
    const yaml_node_t *item = ydoc_list_item(c, n, i);
    if (item->type != YAML_SCALAR_NODE) return ydoc_fail(c, item, "uncertainty: %s: expected a value", name);
    if (mopt_study_read(sys, (mopt_id)id, ydoc_scalar(item), 0, &v[i], why, sizeof why) != 0)
      return ydoc_fail(c, item, "uncertainty: %s: %s", name, why);
  }
  p->a = v[0];
  p->b = v[1];
  unc_distribution d = {(unc_kind)p->kind, p->a, p->b};
  if (unc_check(&d, name, why, sizeof why) != 0) return ydoc_fail(c, n, "uncertainty: %s", why);
  if (p->kind == UNC_NORMAL && mopt_options[id].rule == MOPT_POSITIVE && !(p->a - 4 * p->b > 0))
    return ydoc_fail(c, n, "uncertainty: %s: a normal of mean %g and sd %g reaches zero; %s must stay positive", name,
                     p->a, p->b, name);
  return CASES_OK;
}

/* Reads {KIND: values} of parameter id. */
static cases_status read_distribution(ydoc *c, const units_system *sys, const yaml_node_t *n, const char *name,
                                      int id, cases_uncertain *p) {
  if (n->type != YAML_MAPPING_NODE || ydoc_count_keys(c, n, KINDS) != 1)
    return ydoc_fail(c, n, "uncertainty: %s: give one distribution, e.g. {uniform: [lo, hi]} or {normal_relative: 0.1}",
                     name);
  ydoc_key keys[6];
  for (int k = 0; k < 5; k++) keys[k] = (ydoc_key){KINDS[k], 0};
  keys[5] = (ydoc_key){NULL, 0};
  YDOC_TRY(ydoc_check_mapping(c, n, name, keys));
  int k = 0;
  while (!ydoc_find(c, n, KINDS[k])) k++;
  const yaml_node_t *v = ydoc_find(c, n, KINDS[k]);
  p->parameter = id;
  p->kind = KIND_OF[k];
  p->relative = k >= 2;
  p->loc = ydoc_loc(n);
  if (!p->relative) return read_pair(c, sys, v, name, id, p);
  /* a relative spread keeps a positive parameter positive: |f| < 1 uniform, zero 4 sd below the nominal normal
   * as for an absolute normal (a draw below zero has a probability of 3e-5; such a sample's model is refused
   * and the percentiles say a sample is missing) */
  static const ydoc_range UNIFORM_F = {0, 1, 0}, NORMAL_F = {0, 0.25, 0}, LOGNORMAL_F = {0, 10, 0};
  const ydoc_range *r = k == 2 ? &UNIFORM_F : k == 3 ? &NORMAL_F : &LOGNORMAL_F;
  p->a = 0;
  return ydoc_number(c, v, KINDS[k], r, &p->b);
}

/* Reads `parameters:` in the table's order. */
static cases_status read_parameters(ydoc *c, const yaml_node_t *map, cases_uncertainty *u) {
  ydoc_key keys[MOPT_COUNT + 1];
  char names[MOPT_COUNT][48];
  int ids[MOPT_COUNT], n = 0;
  for (int id = 0; id < MOPT_COUNT; id++) {
    mopt_study_name((mopt_id)id, names[n], sizeof names[n]);
    if (mopt_study_find(names[n]) != id) continue;
    ids[n] = id;
    keys[n] = (ydoc_key){names[n], 0};
    n++;
  }
  keys[n] = (ydoc_key){NULL, 0};
  YDOC_TRY(ydoc_check_mapping(c, map, "the uncertain parameters", keys));
  char why[256];
  units_system *sys = units_create(why, sizeof why);
  if (!sys) return ydoc_fail(c, map, "uncertainty: cannot read units: %s", why);
  cases_status st = CASES_OK;
  for (int i = 0; st == CASES_OK && i < n; i++) {
    const yaml_node_t *v = ydoc_find(c, map, names[i]);
    if (!v) continue;
    if (u->count == CASES_MAX_UNCERTAIN) st = ydoc_fail(c, v, "uncertainty: at most %d parameters", CASES_MAX_UNCERTAIN);
    else st = read_distribution(c, sys, v, names[i], ids[i], &u->parameters[u->count++]);
  }
  units_free(sys);
  if (st == CASES_OK && u->count == 0) st = ydoc_fail(c, map, "uncertainty: name at least one parameter");
  return st;
}

/* The design: A (stream 0), with sobol B (stream 1) and each AB_i. */
static cases_status design(ydoc *c, const yaml_node_t *n, cases_uncertainty *u) {
  size_t d = u->count, rows = u->sobol ? u->samples * (d + 2) : u->samples;
  char why[256];
  u->u = malloc(rows * d * sizeof *u->u);
  if (!u->u) return ydoc_no_memory(c);
  u->rows = rows;
  if (unc_latin_hypercube(u->samples, d, u->seed, 0, u->u, why, sizeof why) != 0 ||
      (u->sobol && unc_latin_hypercube(u->samples, d, u->seed, 1, u->u + u->samples * d, why, sizeof why) != 0))
    return ydoc_fail(c, n, "uncertainty: %s", why);
  for (size_t i = 0; u->sobol && i < d; i++)
    for (size_t j = 0; j < u->samples; j++)
      unc_saltelli_row(u->u + j * d, u->u + (u->samples + j) * d, d, i, u->u + ((2 + i) * u->samples + j) * d);
  return CASES_OK;
}

cases_status study_uncertainty_parse(ydoc *c, const yaml_node_t *map, cases_uncertainty **out) {
  YDOC_TRY(ydoc_check_mapping(c, map, "uncertainty", BLOCK_KEYS));
  cases_uncertainty *u = calloc(1, sizeof *u);
  if (!u) return ydoc_no_memory(c);
  *out = u;
  int samples = 0, seed = 1;
  YDOC_TRY(ydoc_get_int(c, map, "samples", 1, MAX_SAMPLES, &samples));
  YDOC_TRY(ydoc_get_int(c, map, "seed", 0, 2147483647, &seed));
  YDOC_TRY(ydoc_get_bool(c, map, "sobol", &u->sobol));
  u->samples = (size_t)samples;
  u->seed = (unsigned long)seed;
  if (u->sobol && samples < 2) return ydoc_fail(c, ydoc_find(c, map, "samples"), "uncertainty: sobol needs 2 samples or more");
  YDOC_TRY(read_parameters(c, ydoc_find(c, map, "parameters"), u));
  return design(c, map, u);
}

cases_status study_uncertainty_check(ydoc *c, const cases_uncertainty *u, const cases_study_options *options,
                                     const cases_campaign *cp) {
  for (size_t i = 0; u && i < u->count; i++) {
    char why[256], name[48];
    const char *bad = study_vary_misfit(u->parameters[i].parameter, cp, options, why, sizeof why);
    mopt_study_name((mopt_id)u->parameters[i].parameter, name, sizeof name);
    if (bad)
      return ydoc_fail_at(c->msg, c->msg_size, c->path, u->parameters[i].loc,
                          "uncertainty: %s makes no sense for the campaign at line %d: %s", name, cp->loc.line, bad);
  }
  return CASES_OK;
}

void study_uncertainty_free(cases_uncertainty *u) {
  if (!u) return;
  free(u->u);
  free(u);
}

size_t study_uncertainty_rows(const cases_campaign *cp) { return cp->uncertainty ? cp->uncertainty->rows : 1; }

void study_uncertainty_apply(const cases_combination *comb, phys_model *m) {
  const cases_uncertainty *u = comb->campaign ? comb->campaign->uncertainty : NULL;
  if (!u || comb->sample == 0) return;
  const double *row = u->u + (comb->sample - 1) * u->count;
  for (size_t i = 0; i < u->count; i++) {
    const cases_uncertain *p = &u->parameters[i];
    unc_distribution d = p->relative ? unc_relative((unc_kind)p->kind, mopt_get((mopt_id)p->parameter, m), p->b)
                                     : (unc_distribution){(unc_kind)p->kind, p->a, p->b};
    double x = unc_quantile(&d, row[i]);
    /* an absolute normal may reach below zero: a parameter keeps its sign rule */
    if (mopt_options[p->parameter].rule == MOPT_NONNEGATIVE && x < 0) x = 0;
    mopt_set((mopt_id)p->parameter, x, m);
  }
}
