/* explorer/study/study_vary.h: a study's `vary:` (internal to study.c and study_expand.c) - model
 * parameters as dimensions of its grid, each a list of values with units as on the command line
 * (`pad_stiffness: [300 N/mm, 900 N/mm]`; a bare number is in the option's unit), and the grid's points. */
#ifndef EXPLORER_STUDY_VARY_H
#define EXPLORER_STUDY_VARY_H

#include <stddef.h>

#include "explorer/study/study_types.h"
#include "explorer/study/yaml_doc.h"

/* Reads the mapping `map` of `vary:` into vary[] and *count (the table's order; at most CASES_MAX_VARY),
 * each value read in the unit of its parameter; an unknown name is an error suggesting the nearest.
 * The values arrays are malloc'd (study_vary_free). Returns CASES_OK or an error through c. */
cases_status study_vary_parse(ydoc *c, const yaml_node_t *map, cases_vary *vary, size_t *count);

/* The study's `vary:` (study[], study_count) under the campaign's own, into cp->vary: a parameter the
 * campaign varies replaces the study's. Checks that each makes sense for every combination of the
 * campaign under `options` (guide friction needs a free PFMD, pad_exponent a Hunt-Crossley pad, a
 * coupling a structured device, the stop's parameters the stop drive, ...); an error names the key at
 * `node` (the campaign, or the study's vary:). Returns CASES_OK or an error through c. */
cases_status study_vary_resolve(ydoc *c, const yaml_node_t *node, const cases_vary *study, size_t study_count,
                                const cases_study_options *options, cases_campaign *cp);

/* Why model parameter id (mopt_id) makes no sense for campaign cp's combinations under `options`, into
 * why (size bytes), returned; NULL when it does. */
const char *study_vary_misfit(int id, const cases_campaign *cp, const cases_study_options *options, char *why,
                              size_t size);

/* Frees the values of vary[0..count). */
void study_vary_free(cases_vary *vary, size_t count);

/* Number of points of the campaign's grid (1 without `vary:`). */
size_t study_vary_points(const cases_campaign *cp);

/* Writes point k (< study_vary_points) of the campaign's grid into comb's overrides (the last parameter
 * varies fastest). */
void study_vary_point(const cases_campaign *cp, size_t k, cases_combination *comb);

#endif
