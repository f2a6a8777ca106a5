/* explorer/study/study.h: loading and freeing a study (cases/studies/ *.yaml; the types are in
 * study_types.h). The loader checks the schema and resolves every robot, payload, device and body area
 * the study names in a cases_set; errors are one line "FILE:LINE:COLUMN: message" (cases_status.h). */
#ifndef EXPLORER_STUDY_H
#define EXPLORER_STUDY_H

#include <stddef.h>

#include "explorer/study/study_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loads the study `path` into *study, resolving robots, payloads, devices and body areas in `set` (which
 * must outlive the study). Returns a status, msg may be NULL; on failure *study is empty. */
cases_status cases_load_study(const char *path, const cases_set *set, cases_study *study, char *msg,
                              size_t msg_size);

/* Frees everything a study holds and zeroes it; NULL is allowed. */
void cases_study_free(cases_study *study);

#ifdef __cplusplus
}
#endif

#endif
