/* explorer/report/report.h: report.html, one page a reviewer opens from disk and prints to PDF. */
#ifndef EXPLORER_REPORT_H
#define EXPLORER_REPORT_H

#include <stddef.h>

#include "explorer/report/study_tables.h"
#include "explorer/store/store.h"
#include "explorer/study/sweep_plan.h"

/* Writes dir/report.html for the sweep of `study`: run metadata, the table "seed vs pfmd-explorer" (the
 * study's and its companions' published figures, companions' results read from dir/NAME/), the accuracy
 * of the conversion, per PFMD set-up a table of permissible speeds by method and free mass next to its
 * charts, the companions' set-ups and the sensitivity maps; an uncertainty study's tables (may be NULL:
 * none) with its maps of P(conservative) and Sobol' charts. It refers to the PNG files of dir/charts/ and
 * dir/NAME/charts/ (explorer/report/charts.h). Returns 0, or -1 with one line in msg. */
int report_write(const sweep_plan *plan, store *db, const cases_study *study, const stables *tables, const char *dir,
                 char *msg, size_t msg_size);

#endif
