/* explorer/study/cases_body.h: the body areas of ISO/TS 15066 with their PFMD set-up (body_areas.yaml)
 * and the pad materials (materials.yaml). Loaders check the schema and report one line
 * "FILE:LINE:COLUMN: message" (cases_status.h); no function here exits the process. */
#ifndef EXPLORER_CASES_BODY_H
#define EXPLORER_CASES_BODY_H

#include <stddef.h>

#include "explorer/study/cases_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loads the regions and body areas of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_body_areas(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Loads the pad materials of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_materials(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Resolves references between files (body area pads -> materials). Returns a status; msg may be NULL. */
cases_status cases_link(cases_set *set, char *msg, size_t msg_size);

/* Frees the set's regions, body areas and their file's path, and zeroes them (cases_free() frees all). */
void cases_free_body_areas(cases_set *set);

/* Frees the set's materials and their file's path, zeroes them, and clears the body areas' links to them
 * (cases_link() must run again). */
void cases_free_materials(cases_set *set);

/* The body area with ISO/TS 15066 ID `id`, or NULL. */
const cases_body_area *cases_find_body_area(const cases_set *set, int id);

/* The body area named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_body_area *cases_find_body_area_by_name(const cases_set *set, const char *name);

/* The body region named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_region *cases_find_region(const cases_set *set, const char *name);

/* The pad material named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_material *cases_find_material(const cases_set *set, const char *name);

/* The transient force limit [N] of a body area: factor x quasi-static limit, or 0 when not permitted. */
double cases_transient_force_limit(const cases_body_area *area);

/* Sets the pad of *model (law and its parameters, physics/model.h) to material's; neither may be NULL. */
void cases_material_apply(const cases_material *material, phys_model *model);

#ifdef __cplusplus
}
#endif

#endif
