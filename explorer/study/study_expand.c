/* explorer/study/study_expand.c: a study's scenario families - its campaigns' speeds and free masses, and
 * the combinations in the order the sweep runs and the store keys them. */
#include "explorer/study/study_expand.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "explorer/study/study_uncertainty.h"
#include "explorer/study/study_vary.h"

size_t cases_campaign_speed_count(const cases_campaign *cp) {
  if (!(cp->speed_step > 0) || cp->speed_to < cp->speed_from) return 0;
  /* The tolerance keeps `to` when (to - from) / step is a whole number up to rounding. */
  return (size_t)floor((cp->speed_to - cp->speed_from) / cp->speed_step + 1e-9) + 1;
}

double cases_campaign_speed(const cases_campaign *cp, size_t i) {
  return cp->speed_from + (double)i * cp->speed_step;
}

const double *cases_campaign_free_masses(const cases_campaign *cp, const cases_device *device, size_t *count) {
  *count = 0;
  if (!cp->run_free) return NULL;
  if (cp->free_masses) {
    *count = cp->free_mass_count;
    return cp->free_masses;
  }
  *count = device->free_mass_count;
  return device->free_masses;
}

size_t cases_study_count(const cases_study *study, size_t *fixed, size_t *free_count) {
  size_t n_fixed = 0, n_free = 0;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    size_t per_device = cp->payload_count * cp->body_area_count * study_vary_points(cp) * study_uncertainty_rows(cp);
    for (size_t d = 0; d < cp->device_count; d++) {
      size_t masses = 0;
      cases_campaign_free_masses(cp, cp->devices[d], &masses);
      n_fixed += cp->run_fixed ? per_device : 0;
      n_free += per_device * masses;
    }
  }
  if (fixed) *fixed = n_fixed;
  if (free_count) *free_count = n_free;
  return n_fixed + n_free;
}

/* The scenarios of one study (not its companions), in double: a huge study's count may not fit a size_t. */
static double own_scenarios(const cases_study *study) {
  double n = 0;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    for (size_t d = 0; d < cp->device_count; d++) {
      size_t masses = 0;
      cases_campaign_free_masses(cp, cp->devices[d], &masses);
      n += (double)cp->payload_count * (double)cp->body_area_count * (double)study_vary_points(cp) *
           (double)study_uncertainty_rows(cp) *
           (double)((cp->run_fixed ? 1 : 0) + masses) *
           (double)cases_campaign_speed_count(cp);
    }
  }
  return n;
}

size_t cases_study_scenario_count(const cases_study *study) {
  double n = own_scenarios(study);
  for (size_t i = 0; i < study->companion_count; i++) n += own_scenarios(&study->companions[i]);
  return n < (double)SIZE_MAX ? (size_t)n : SIZE_MAX;
}

/* Appends the fixed and free combinations of one payload x device x body area at out[*n], at each point of
 * the campaign's `vary:` grid and each sample of the study's `uncertainty:`. */
static void expand_one(const cases_campaign *cp, const cases_payload *p, const cases_device *dev,
                       const cases_body_area *area, cases_combination *out, size_t *n) {
  size_t masses = 0, points = study_vary_points(cp) * study_uncertainty_rows(cp);
  const double *mass = cases_campaign_free_masses(cp, dev, &masses);
  for (size_t k = 0; k < points; k++) { /* the grid point, then the sample (each a set-up of its own) */
    cases_combination base = {cp, cp->robot, p, dev, area, 0.0, {{0}}, 0, 0};
    study_vary_point(cp, k / study_uncertainty_rows(cp), &base);
    base.sample = cp->uncertainty ? k % study_uncertainty_rows(cp) + 1 : 0;
    if (cp->run_fixed) out[(*n)++] = base;
    for (size_t m = 0; m < masses; m++) {
      out[*n] = base;
      out[(*n)++].free_mass = mass[m];
    }
  }
}

cases_status cases_study_expand(const cases_study *study, cases_combination **out, size_t *count) {
  size_t total = cases_study_count(study, NULL, NULL), n = 0;
  *out = NULL;
  *count = 0;
  if (total == 0) return CASES_OK;
  cases_combination *list = malloc(total * sizeof *list);
  if (!list) return CASES_ERR_NOMEM;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    for (size_t p = 0; p < cp->payload_count; p++)
      for (size_t d = 0; d < cp->device_count; d++)
        for (size_t a = 0; a < cp->body_area_count; a++)
          expand_one(cp, cp->payloads[p], cp->devices[d], cp->body_areas[a], list, &n);
  }
  *out = list;
  *count = n;
  return CASES_OK;
}
