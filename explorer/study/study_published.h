/* explorer/study/study_published.h: reading a study's `published:` (internal to study/; the types are in
 * study_types.h). Messages as in yaml_doc.h. */
#ifndef EXPLORER_STUDY_PUBLISHED_H
#define EXPLORER_STUDY_PUBLISHED_H

#include "explorer/study/study_types.h"
#include "explorer/study/yaml_doc.h"

/* Reads `published:` (node n) into s->published. The campaigns of s must be read already: published
 * speeds need a study of one set-up with the fixed PFMD, and free masses the study runs. */
cases_status study_published_parse(ydoc *c, const yaml_node_t *n, cases_study *s);

/* Frees what pub holds and zeroes it. */
void study_published_free(cases_published *pub);

#endif
