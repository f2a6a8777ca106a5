/* explorer/report/study_tables.h: what an uncertainty study's samples say, computed once per sweep and
 * handed to summary.json and the exports (summary.h), the charts (charts.h) and report.html (report.h), so
 * that each table is summed up from the store once: the percentiles and P(conservative) per set-up
 * (uncertainty_report.h), the Sobol' indices (sobol_report.h) and the P(conservative) maps (pcons_map.h).
 * For another study every table is empty (no rows). */
#ifndef EXPLORER_STUDY_TABLES_H
#define EXPLORER_STUDY_TABLES_H

#include <stddef.h>

#include "explorer/report/pcons_map.h"
#include "explorer/report/sobol_report.h"
#include "explorer/report/uncertainty_report.h"

typedef struct {
  uncrep_table uncertainty;
  sobrep_table sobol;
  pcmap_table p_map;
} stables;

/* Computes *t from the plan and its permissible speeds in db, after the sweep stored them. Returns 0, or -1
 * with msg (out of memory, a store error), *t then empty. */
int stables_compute(const sweep_plan *plan, store *db, stables *t, char *msg, size_t msg_size);

/* Frees what t holds; NULL is allowed. */
void stables_free(stables *t);

#endif
