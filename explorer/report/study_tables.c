/* explorer/report/study_tables.c: an uncertainty study's tables, computed once (study_tables.h). */
#include "explorer/report/study_tables.h"

#include <string.h>

int stables_compute(const sweep_plan *plan, store *db, stables *t, char *msg, size_t size) {
  memset(t, 0, sizeof *t);
  if (uncrep_compute(plan, db, &t->uncertainty, msg, size) == 0 && sobrep_compute(plan, db, &t->sobol, msg, size) == 0 &&
      pcmap_compute(plan, &t->p_map, msg, size) == 0)
    return 0;
  stables_free(t);
  return -1;
}

void stables_free(stables *t) {
  if (!t) return;
  uncrep_free(&t->uncertainty);
  sobrep_free(&t->sobol);
  pcmap_free(&t->p_map);
}
