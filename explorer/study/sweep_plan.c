/* explorer/study/sweep_plan.c: combinations × speeds, and which fixed scenario each free one converts from. */
#include "explorer/study/sweep_plan.h"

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

/* 1 when a and b differ only in the free mass (same robot, payload, device, body area). */
static int same_setup(const cases_combination *a, const cases_combination *b) {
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
      scenario_key(&p->combs[c], pt->speed, pt->key);
    }
  }
  p->point_count_total = n;
}

/* m_L and m_D of every combination whose campaign takes them from the kinematics. */
static int kinematic_masses(sweep_plan *p, char *msg, size_t size) {
  for (size_t c = 0; c < p->comb_count; c++) {
    p->link_mass[c] = p->drive_mass[c] = NAN;
    if (p->combs[c].campaign->kinematic_masses &&
        scenario_kinematic_masses(&p->combs[c], &p->link_mass[c], &p->drive_mass[c], msg, size) != 0)
      return -1;
  }
  return 0;
}

int sweep_plan_build(const cases_study *study, sweep_plan *p, char *msg, size_t size) {
  memset(p, 0, sizeof *p);
  if (cases_study_expand(study, &p->combs, &p->comb_count) != CASES_OK) {
    snprintf(msg, size, "out of memory expanding the study");
    return -1;
  }
  size_t total = 0;
  for (size_t c = 0; c < p->comb_count; c++) total += cases_campaign_speed_count(p->combs[c].campaign);
  size_t n = p->comb_count ? p->comb_count : 1;
  p->fixed_comb = malloc(n * sizeof *p->fixed_comb);
  p->first_point = malloc(n * sizeof *p->first_point);
  p->point_count = malloc(n * sizeof *p->point_count);
  p->points = malloc((total ? total : 1) * sizeof *p->points);
  p->link_mass = malloc(n * sizeof *p->link_mass);
  p->drive_mass = malloc(n * sizeof *p->drive_mass);
  if (!p->fixed_comb || !p->first_point || !p->point_count || !p->points || !p->link_mass || !p->drive_mass) {
    sweep_plan_free(p);
    snprintf(msg, size, "out of memory expanding the study");
    return -1;
  }
  link_fixed(p);
  fill_points(p);
  if (kinematic_masses(p, msg, size) != 0) {
    sweep_plan_free(p);
    return -1;
  }
  return 0;
}

void sweep_plan_model(const sweep_plan *p, size_t c, double speed, phys_drive_mode drive, phys_model *model,
                      phys_device *device) {
  scenario_model(&p->combs[c], speed, drive, model, device);
  if (isfinite(p->link_mass[c])) {
    model->link_mass = p->link_mass[c];
    model->drive_mass = p->drive_mass[c];
  }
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
  memset(p, 0, sizeof *p);
}

store_scenario_row sweep_plan_scenario_row(const sweep_plan *p, size_t i, char config[SCENARIO_KEY_SIZE]) {
  const sweep_point *pt = &p->points[i];
  const cases_combination *c = &p->combs[pt->comb];
  scenario_config_key(c, config);
  return (store_scenario_row){.key = pt->key,
                              .config_key = config,
                              .robot = c->robot->name,
                              .payload_kg = c->payload->mass,
                              .device = c->device->name,
                              .body_area = c->body_area->id,
                              .free_mass_kg = c->free_mass,
                              .speed_mm_s = pt->speed * 1e3};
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

double sweep_plan_force(const sweep_plan *p, size_t i, store_method method) {
  const sweep_point *pt = &p->points[i];
  if (method == STORE_METHOD_FIXED || method == STORE_METHOD_FREE) return pt->done ? pt->impact.peak_force_N : NAN;
  store_conversion_row row;
  if (sweep_plan_conversion(p, i, &row) != 0) return NAN;
  return method == STORE_METHOD_CONVERTED ? row.converted_force_N : row.converted_force_triangle_N;
}
