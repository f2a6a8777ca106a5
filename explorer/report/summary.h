/* explorer/report/summary.h: the exports and summary.json a sweep writes from its results store. */
#ifndef EXPLORER_SUMMARY_H
#define EXPLORER_SUMMARY_H

#include <stddef.h>

#include "explorer/study/cases.h"
#include "explorer/store/store.h"
#include "explorer/report/study_tables.h"
#include "explorer/study/sweep_plan.h"

/* Writes results.csv into `dir`, whole or not at all: the impacts and conversions of the latest run's
 * plan (a sweep writes it while its permissible speeds are searched). Returns 0, or -1 with one line in msg. */
int summary_write_results(store *db, const char *dir, char *msg, size_t msg_size);

/* Writes permissible_speeds.csv and summary.json into `dir`, each whole or not at all; for a study with
 * `uncertainty:` (its plan and tables given; either NULL: none) uncertainty.csv, sobol.csv and
 * p_conservative_map.csv too and summary.json's "uncertainty" and "sobol". Returns 0, or -1 with one line
 * in msg. */
int summary_write(store *db, const cases_study *study, const sweep_plan *plan, const stables *tables, const char *dir,
                  char *msg, size_t msg_size);

#endif
