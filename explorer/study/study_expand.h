/* explorer/study/study_expand.h: what a study runs - the speeds of its campaigns, the free masses each
 * campaign runs on a device, and the scenario families (cases_combination) they expand into. */
#ifndef EXPLORER_STUDY_EXPAND_H
#define EXPLORER_STUDY_EXPAND_H

#include <stddef.h>

#include "explorer/study/study_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Number of speeds of a campaign: from, from + step, ... up to `to` (inclusive, up to rounding). */
size_t cases_campaign_speed_count(const cases_campaign *campaign);

/* The i-th speed [m/s] of a campaign (i < cases_campaign_speed_count()). */
double cases_campaign_speed(const cases_campaign *campaign, size_t i);

/* The free masses [kg] the campaign runs on `device` - its own list, else the device's - into *count
 * (0 and NULL when the campaign runs no free PFMD). The array belongs to the campaign or the device. */
const double *cases_campaign_free_masses(const cases_campaign *campaign, const cases_device *device, size_t *count);

/* Counts a study's fixed and free combinations (either pointer may be NULL); returns their sum. */
size_t cases_study_count(const cases_study *study, size_t *fixed, size_t *free_count);

/* Number of scenarios (combinations x speeds) of a study, its companions' included, counted without
 * expanding it; SIZE_MAX when the count does not fit. */
size_t cases_study_scenario_count(const cases_study *study);

/* Expands a study into *out (malloc'd, caller frees; NULL when empty) and *count, in file order:
 * campaign, payload, device, body area, then fixed before each free mass. Returns CASES_OK or
 * CASES_ERR_NOMEM. Neither pointer may be NULL. */
cases_status cases_study_expand(const cases_study *study, cases_combination **out, size_t *count);

#ifdef __cplusplus
}
#endif

#endif
