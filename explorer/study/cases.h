/* explorer/study/cases.h: the data in cases/ - body areas (ISO/TS 15066), pad materials, PFMD devices, robots
 * and studies - read from YAML files (libyaml) into C structs; the header callers include.
 *
 * Files say the unit in every key (`force_N`, `spring_N_per_mm`, ...); the structs hold SI (N, Pa, N/m,
 * kg, m, m/s, rad, Hz, s), converted on loading. Every loader checks the schema: unknown keys (with the
 * nearest valid key as a suggestion), missing keys, wrong types and out-of-range values are reported as
 * one line "FILE:LINE:COLUMN: message" (1-based). No function here exits the process.
 *
 * The types are in cases_types.h (case files, the set) and study_types.h (studies); the functions of each
 * file in cases_body.h, cases_device.h, cases_robot.h, study.h and study_expand.h, all included here. This
 * header adds the whole directory: loading it, freeing it, finding a study in it. */
#ifndef EXPLORER_CASES_H
#define EXPLORER_CASES_H

#include <stddef.h>

#include "explorer/study/cases_body.h"
#include "explorer/study/cases_device.h"
#include "explorer/study/cases_robot.h"
#include "explorer/study/cases_types.h"
#include "explorer/study/study.h"
#include "explorer/study/study_expand.h"
#include "explorer/study/study_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The cases/ directory to use: `explicit_dir` when not NULL or empty, else $PFMD_CASES when set and not
 * empty, else the compile-time PFMD_CASES_DIR (the source tree's cases/). Never NULL. */
const char *cases_dir(const char *explicit_dir);

/* Loads body_areas.yaml, materials.yaml, devices.yaml, robots.yaml and studies/ *.yaml from `dir` (NULL:
 * cases_dir(NULL)) into *set (zero-initialised or freed; emptied on failure) and links them. Returns
 * CASES_OK or an error with one line in msg (may be NULL). */
cases_status cases_load_all(const char *dir, cases_set *set, char *msg, size_t msg_size);

/* Frees everything a set holds and zeroes it; NULL is allowed. */
void cases_free(cases_set *set);

/* The study named `name` (case-insensitive) among the set's studies, or NULL (also when name is NULL). */
const cases_study *cases_find_study(const cases_set *set, const char *name);

#ifdef __cplusplus
}
#endif

#endif
