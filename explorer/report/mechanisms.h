/* explorer/report/mechanisms.h: the mechanism table (explorer/study/mechanism_table.h) in report.html and
 * summary.json: the conversion's errors with each model mechanism alone and all together, as
 * cases/calibration/calibrate.py ablation computed them for this study, and whether that table is current
 * (computed from this run's study file and case files) or stale, said in words in both. Nothing is shown
 * for a study the table was not computed for, or when the cases folder has no table. */
#ifndef EXPLORER_REPORT_MECHANISMS_H
#define EXPLORER_REPORT_MECHANISMS_H

#include <stdio.h>

#include <cjson/cJSON.h>

#include "explorer/store/store.h"
#include "explorer/study/study_types.h"

/* Writes the section "What makes the conversion conservative" for the run stored in db (its cases folder and
 * hashes) into f, texts through `escape` (the report's HTML escaping); a table that cannot be read is
 * reported in the section, never silently dropped. */
void mechanisms_html(FILE *f, const cases_study *study, store *db, void (*escape)(FILE *, const char *));

/* Adds "mechanisms" to root: {source, study_hash, cases_hash, current, note, rows: [...]} with units in
 * every key; nothing when there is no table for this study. Returns 0, or -1 when out of memory. */
int mechanisms_json(cJSON *root, const cases_study *study, store *db);

#endif
