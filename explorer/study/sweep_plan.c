/* explorer/study/sweep_plan.c: combinations × speeds, and which fixed scenario each free one converts from. */
#include "explorer/study/sweep_plan.h"

#include "base/error.h"
#include "physics/conversion.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sweep_plan_estimate_study(const cases_study *study, sweep_plan_estimate *e) {
  double n = (double)cases_study_scenario_count(study);
  e->scenarios = cases_study_scenario_count(study);
  e->core_seconds = 2.1e-3 * n;
  e->memory_bytes = n * (double)(sizeof(sweep_point) + 2 * sizeof(size_t)); /* the points, the to-do and pending lists */
  e->disk_bytes = 600.0 * n;
}

/* 1 when a and b differ only in the free mass (same robot, payload, device, body area, `vary:` point). */
static int same_setup(const cases_combination *a, const cases_combination *b) {
  if (a->override_count != b->override_count) return 0;
  for (size_t i = 0; i < a->override_count; i++)
    if (a->overrides[i].parameter != b->overrides[i].parameter || a->overrides[i].value != b->overrides[i].value)
      return 0;
  return a->robot == b->robot && a->payload == b->payload && a->device == b->device &&
         a->body_area == b->body_area && a->campaign == b->campaign;
}

/* Finds each combination's fixed counterpart; cases_study_expand lists it before its free masses. */
static void link_fixed(sweep_plan *p) {
  size_t fixed = SWEEP_NONE;
  for (size_t c = 0; c < p->comb_count; c++) {
    if (p->combs[c].free_mass == 0) fixed = c;
    else if (fixed != SWEEP_NONE && !same_setup(&p->combs[fixed], &p->combs[c])) fixed = SWEEP_NONE;
    p->fixed_comb[c] = fixed;
  }
}

static void fill_points(sweep_plan *p) {
  size_t n = 0;
  for (size_t c = 0; c < p->comb_count; c++) {
    const cases_campaign *cp = p->combs[c].campaign;
    p->first_point[c] = n;
    p->point_count[c] = cases_campaign_speed_count(cp);
    for (size_t k = 0; k < p->point_count[c]; k++, n++) {
      sweep_point *pt = &p->points[n];
      memset(pt, 0, sizeof *pt);
      pt->comb = c;
      pt->speed = cases_campaign_speed(cp, k);
      size_t f = p->fixed_comb[c];
      pt->fixed_point = f == SWEEP_NONE ? SWEEP_NONE : p->first_point[f] + k;
      scenario_key(p->config_keys[c], pt->speed, pt->key);
    }
  }
  p->point_count_total = n;
}

/* Every combination's set-up under the study's options, with m_L and m_D from the kinematics where its
 * campaign asks for them, and its keys. */
static int setups(sweep_plan *p, const cases_study_options *options, char *msg, size_t size) {
  for (size_t c = 0; c < p->comb_count; c++) {
    p->link_mass[c] = p->drive_mass[c] = NAN;
    if (p->combs[c].campaign->kinematic_masses &&
        scenario_kinematic_masses(&p->combs[c], &p->link_mass[c], &p->drive_mass[c], msg, size) != 0)
      return -1;
    /* the kinematic masses take the payload table's place before the model is built, so that a `vary:`
     * point and a sample (relative to the model's values) apply to them once */
    cases_combination comb = p->combs[c];
    cases_payload kinematic;
    if (isfinite(p->link_mass[c])) {
      kinematic = *comb.payload;
      kinematic.link_mass = p->link_mass[c];
      kinematic.drive_mass = p->drive_mass[c];
      comb.payload = &kinematic;
    }
    scenario_setup_of(&comb, options, &p->setups[c]);
    scenario_config_key(&p->setups[c], p->config_keys[c]);
    scenario_speeds_key(&p->combs[c], p->config_keys[c], p->speeds_keys[c]);
  }
  return 0;
}

/* Keeps the combinations of shard `index` of `count`: set-ups (a fixed combination and the free ones that
 * convert from it, as link_fixed pairs them; a free one without a fixed one alone) dealt out in turn. */
static void keep_shard(sweep_plan *p, size_t index, size_t count) {
  size_t kept = 0, setup = 0;
  cases_combination fixed; /* a copy: the list is compacted in place */
  memset(&fixed, 0, sizeof fixed);
  int has_fixed = 0;
  for (size_t c = 0; c < p->comb_count; c++) {
    int joins = p->combs[c].free_mass != 0 && has_fixed && same_setup(&fixed, &p->combs[c]);
    if (!joins) {
      setup += c > 0;
      has_fixed = p->combs[c].free_mass == 0;
      fixed = p->combs[c];
    }
    if (setup % count == index) p->combs[kept++] = p->combs[c];
  }
  p->comb_count = kept;
}

int sweep_plan_build(const cases_study *study, sweep_plan *p, char *msg, size_t size) {
  return sweep_plan_build_shard(study, 0, 1, p, msg, size);
}

int sweep_plan_build_shard(const cases_study *study, size_t index, size_t count, sweep_plan *p, char *msg,
                           size_t size) {
  memset(p, 0, sizeof *p);
  if (cases_study_expand(study, &p->combs, &p->comb_count) != CASES_OK) {
    snprintf(msg, size, "out of memory expanding the study");
    return -1;
  }
  if (count > 1 && index < count) keep_shard(p, index, count);
  size_t total = 0;
  for (size_t c = 0; c < p->comb_count; c++) total += cases_campaign_speed_count(p->combs[c].campaign);
  size_t n = p->comb_count ? p->comb_count : 1;
  p->fixed_comb = malloc(n * sizeof *p->fixed_comb);
  p->first_point = malloc(n * sizeof *p->first_point);
  p->point_count = malloc(n * sizeof *p->point_count);
  p->points = malloc((total ? total : 1) * sizeof *p->points);
  p->link_mass = malloc(n * sizeof *p->link_mass);
  p->drive_mass = malloc(n * sizeof *p->drive_mass);
  p->setups = malloc(n * sizeof *p->setups);
  p->config_keys = malloc(n * sizeof *p->config_keys);
  p->speeds_keys = malloc(n * sizeof *p->speeds_keys);
  if (!p->fixed_comb || !p->first_point || !p->point_count || !p->points || !p->link_mass || !p->drive_mass ||
      !p->setups || !p->config_keys || !p->speeds_keys) {
    sweep_plan_free(p);
    snprintf(msg, size, "out of memory expanding the study");
    return -1;
  }
  link_fixed(p);
  if (setups(p, &study->options, msg, size) != 0) {
    sweep_plan_free(p);
    return -1;
  }
  fill_points(p);
  return 0;
}

void sweep_plan_model(const sweep_plan *p, size_t c, double speed, phys_model *model) {
  *model = p->setups[c].model;
  model->speed = speed;
}

void sweep_plan_free(sweep_plan *p) {
  if (!p) return;
  free(p->combs);
  free(p->fixed_comb);
  free(p->first_point);
  free(p->point_count);
  free(p->points);
  free(p->link_mass);
  free(p->drive_mass);
  free(p->setups);
  free(p->config_keys);
  free(p->speeds_keys);
  memset(p, 0, sizeof *p);
}

store_scenario_row sweep_plan_scenario_row(const sweep_plan *p, size_t i) {
  const sweep_point *pt = &p->points[i];
  return (store_scenario_row){.key = pt->key, .config_key = p->config_keys[pt->comb], .speed_mm_s = pt->speed * 1e3};
}

void sweep_plan_configuration(const sweep_plan *p, size_t c, store_configuration *out) {
  scenario_configuration(&p->combs[c], &p->setups[c], p->config_keys[c], out);
}

double sweep_plan_top_speed(const sweep_plan *p, size_t c) {
  size_t n = p->point_count[c];
  return n ? p->points[p->first_point[c] + n - 1].speed : NAN;
}

int sweep_plan_conversion(const sweep_plan *p, size_t i, store_conversion_row *row) {
  const sweep_point *pt = &p->points[i];
  if (pt->fixed_point == SWEEP_NONE || pt->fixed_point == i || !pt->done || !p->points[pt->fixed_point].done)
    return -1;
  const sweep_point *fixed = &p->points[pt->fixed_point];
  double m_h = p->combs[pt->comb].free_mass;
  phys_conversion c;
  if (phys_convert(fixed->impact.peak_force_N, fixed->impact.momentum_Ns, fixed->impact.momentum_triangle_Ns,
                   pt->speed, m_h, NULL, &c, NULL, 0) != PHYS_OK)
    return -1;
  double f = pt->impact.peak_force_N;
  *row = (store_conversion_row){
      .apparent_mass_kg = c.apparent_mass,
      .apparent_mass_triangle_kg = c.apparent_mass_triangle,
      .factor = c.factor,
      .factor_triangle = c.factor_triangle,
      .converted_force_N = c.free_peak_force,
      .converted_force_triangle_N = c.free_peak_force_triangle,
      .free_force_N = f,
      .dx_rel = c.free_peak_force / f - 1,
      .dx_abs_N = c.free_peak_force - f,
      .dx_rel_triangle = c.free_peak_force_triangle / f - 1,
      .dx_abs_triangle_N = c.free_peak_force_triangle - f,
  };
  return 0;
}

size_t sweep_plan_free_of(const sweep_plan *p, size_t f, size_t *out) {
  size_t n = 0;
  for (size_t c = 0; c < p->comb_count && n < SWEEP_PLAN_MAX_FREE; c++)
    if (c != f && p->fixed_comb[c] == f && p->combs[c].free_mass > 0) {
      size_t k = n++;
      while (k > 0 && p->combs[out[k - 1]].free_mass > p->combs[c].free_mass) out[k] = out[k - 1], k--;
      out[k] = c;
    }
  return n;
}

double sweep_plan_force(const sweep_plan *p, size_t i, store_method method) {
  const sweep_point *pt = &p->points[i];
  if (method == STORE_METHOD_FIXED || method == STORE_METHOD_FREE) return pt->done ? pt->impact.peak_force_N : NAN;
  store_conversion_row row;
  if (sweep_plan_conversion(p, i, &row) != 0) return NAN;
  return method == STORE_METHOD_CONVERTED ? row.converted_force_N : row.converted_force_triangle_N;
}

size_t sweep_plan_methods(const sweep_plan *p, size_t c, store_method out[STORE_METHOD_COUNT]) {
  size_t n = 0;
  if (p->combs[c].free_mass == 0) {
    out[n++] = STORE_METHOD_FIXED;
    return n;
  }
  out[n++] = STORE_METHOD_FREE;
  if (p->fixed_comb[c] != SWEEP_NONE) {
    out[n++] = STORE_METHOD_CONVERTED;
    out[n++] = STORE_METHOD_CONVERTED_TRIANGLE;
  }
  out[n++] = STORE_METHOD_ISO_ANNEX_A;
  return n;
}

/* Stores combination c's configuration, scenarios and permissible speeds into the run's plan. */
static store_status record_combination(const sweep_plan *p, size_t c, store *db, char *msg, size_t size) {
  store_configuration *config = malloc(sizeof *config);
  if (!config) return err_set(msg, size, STORE_ERR_NOMEM, "out of memory recording the plan");
  sweep_plan_configuration(p, c, config);
  store_status st = store_put_configuration(db, config, NULL, msg, size);
  free(config);
  for (size_t k = 0; st == STORE_OK && k < p->point_count[c]; k++) {
    store_scenario_row row = sweep_plan_scenario_row(p, p->first_point[c] + k);
    st = store_insert_scenario(db, &row, NULL, msg, size);
  }
  store_method methods[STORE_METHOD_COUNT];
  size_t n = sweep_plan_methods(p, c, methods);
  for (size_t m = 0; st == STORE_OK && m < n; m++) st = store_plan_speed(db, p->speeds_keys[c], methods[m], msg, size);
  return st;
}

int sweep_plan_record(const sweep_plan *p, store *db, char *msg, size_t size) {
  store_status st = store_begin(db, msg, size);
  for (size_t c = 0; st == STORE_OK && c < p->comb_count; c++) st = record_combination(p, c, db, msg, size);
  if (st == STORE_OK) st = store_commit(db, msg, size);
  if (st == STORE_OK) return 0;
  char ignored[8]; /* the first error is the one reported */
  (void)store_rollback(db, ignored, sizeof ignored);
  return -1;
}
