/* explorer/study/study_uncertainty.h: a study's `uncertainty:` block (internal to study.c, study_expand.c
 * and scenario.c) - uncertain model parameters, their distributions, and the seeded Latin hypercube design
 * whose rows are the study's Monte Carlo samples (each a combination, so a scenario of the store like any).
 *
 *   uncertainty:
 *     samples: 200
 *     seed: 1
 *     sobol: true                  # optional: the Saltelli design too (samples x (parameters + 2) in all)
 *     parameters:
 *       guide_friction: {uniform: [0 N, 5 N]}
 *       pad_stiffness: {normal_relative: 0.1}
 *       joint_stiffness: {uniform_relative: 0.3}
 *
 * Distributions: uniform: [lo, hi], normal: [mean, sd] (values with units as in `vary:`), and
 * uniform_relative (half-width), normal_relative (sd), lognormal_relative (coefficient of variation), each
 * a fraction of the scenario's own value (its `vary:` point's, else the case files'). */
#ifndef EXPLORER_STUDY_UNCERTAINTY_H
#define EXPLORER_STUDY_UNCERTAINTY_H

#include <stddef.h>

#include "explorer/study/study_types.h"
#include "explorer/study/yaml_doc.h"
#include "physics/model.h"

/* Reads the block at `map` into a new *out (malloc'd; study_uncertainty_free) with its design. Returns
 * CASES_OK or an error through c naming the key. */
cases_status study_uncertainty_parse(ydoc *c, const yaml_node_t *map, cases_uncertainty **out);

/* Checks that each uncertain parameter makes sense for campaign cp under `options` (as `vary:`). */
cases_status study_uncertainty_check(ydoc *c, const cases_uncertainty *u, const cases_study_options *options,
                                     const cases_campaign *cp);

/* Frees *u; NULL is allowed. */
void study_uncertainty_free(cases_uncertainty *u);

/* Number of sample combinations per point of a campaign's grid: the design's rows, or 1 (no sample)
 * without an uncertainty block. */
size_t study_uncertainty_rows(const cases_campaign *cp);

/* Draws sample comb->sample (> 0) of comb's campaign into *m: each uncertain parameter at its design
 * quantile of its distribution, a relative one around *m's value. Nothing without a sample. */
void study_uncertainty_apply(const cases_combination *comb, phys_model *m);

#endif
