/* explorer/study/mechanism_table.h: the mechanism table of the default study (issue 16), as
 * cases/calibration/calibrate.py ablation writes it to cases/calibration/mechanisms.csv: the conversion's
 * mean errors (seed Eqs. 6.6, 6.7) and share conservative with p and with p_app, with each model mechanism
 * alone and all together, and the digests ("sha256:HEX", as the store records a run's) of the study file and
 * case files it was computed from. Too slow to compute inside a sweep (seven runs of the study), so a report
 * shows the file and says when it is stale: computed from other case values than the run's.
 *
 * File: '#' comment lines, among them "# study: NAME", "# study_hash: sha256:HEX", "# cases_hash: sha256:HEX";
 * then the header line and one row per variant: "NAME" (quoted, no quote inside), then six numbers
 * p_mean_dx_rel_percent, p_mean_dx_abs_N, p_share_conservative_percent and the same three for p_app.
 */
#ifndef EXPLORER_MECHANISM_TABLE_H
#define EXPLORER_MECHANISM_TABLE_H

#include <stdbool.h>
#include <stddef.h>

#define MECHANISM_ROWS_MAX 16
#define MECHANISM_TEXT_SIZE 160

/* One variant: its name and the six statistics, relative errors and shares as fractions, errors in N. */
typedef struct {
  char name[MECHANISM_TEXT_SIZE];
  double p_mean_dx_rel, p_mean_dx_abs_N, p_share_conservative;
  double app_mean_dx_rel, app_mean_dx_abs_N, app_share_conservative;
} mechanism_row;

typedef struct {
  char study[MECHANISM_TEXT_SIZE];       /* the study it was computed for */
  char study_hash[MECHANISM_TEXT_SIZE];  /* "sha256:HEX" of that study file */
  char cases_hash[MECHANISM_TEXT_SIZE];  /* "sha256:HEX" of the case files (explorer/sweep's cases hash) */
  char physics_version[MECHANISM_TEXT_SIZE]; /* the model's version it was computed with; "" when not given */
  mechanism_row rows[MECHANISM_ROWS_MAX];
  size_t count;
} mechanism_table;

/* CASES_DIR/calibration/mechanisms.csv into out (out_size bytes); 0, or -1 when it does not fit. */
int mechanism_table_path(const char *cases_dir, char *out, size_t out_size);

/* Reads the table at `path` into t. Returns 1 when read, 0 when there is no such file (t empty), -1 when it
 * is malformed or unreadable (one line "PATH:LINE: ..." in msg). */
int mechanism_table_read(const char *path, mechanism_table *t, char *msg, size_t msg_size);

/* true when t was computed from the same study file, case files and physics version (SCENARIO_PHYSICS_VERSION)
 * as a run with these hashes and version; a table without a physics version is never current. */
bool mechanism_table_current(const mechanism_table *t, const char *study_hash, const char *cases_hash,
                             int physics_version);

#endif
