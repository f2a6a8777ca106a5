/* explorer/report/mechanisms.c: the mechanism table in report.html and summary.json (mechanisms.h). */
#include "explorer/report/mechanisms.h"

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/study/mechanism_table.h"

/* What a report says about the table of this run's cases folder. */
typedef struct {
  int status;                 /* 1 read, 0 none for this study, -1 unreadable (why) */
  bool current;               /* computed from this run's study file and case files */
  char path[1100], why[768];
  char note[2600];            /* the sentence on where the table comes from and whether it is current */
  mechanism_table table;
} mech_view;

static void load(mech_view *v, const cases_study *study, store *db) {
  store_run_row *run = calloc(1, sizeof *run);
  bool found = false;
  memset(v, 0, sizeof *v);
  if (!run || store_last_run(db, run, &found, NULL, 0) != STORE_OK || !found || !run->cases_dir[0] ||
      mechanism_table_path(run->cases_dir, v->path, sizeof v->path) != 0) {
    free(run);
    return;
  }
  v->status = mechanism_table_read(v->path, &v->table, v->why, sizeof v->why);
  if (v->status == 1 && strcmp(v->table.study, study->name) != 0) v->status = 0;
  v->current = v->status == 1 &&
               mechanism_table_current(&v->table, run->study_hash, run->cases_hash, run->physics_version);
  if (v->status == 1 && v->current)
    snprintf(v->note, sizeof v->note, "current: computed by cases/calibration/calibrate.py ablation from this "
             "run's study file and case files (%s); the last row is this run's model", v->path);
  else if (v->status == 1)
    snprintf(v->note, sizeof v->note, "STALE: computed from other case values or another model than this run's "
             "(the table's study hash %s, cases hash %s, physics version %s; this run's %s, %s, %d); the numbers "
             "describe those, not this run; rerun `python3 cases/calibration/calibrate.py BIN ablation` to "
             "update %s", v->table.study_hash, v->table.cases_hash,
             v->table.physics_version[0] ? v->table.physics_version : "not recorded", run->study_hash,
             run->cases_hash, run->physics_version, v->path);
  free(run);
}

static void cell(FILE *f, const char *fmt, double v) {
  fputs("<td class=n>", f);
  fprintf(f, fmt, v);
  fputs("</td>", f);
}

void mechanisms_html(FILE *f, const cases_study *study, store *db, void (*text)(FILE *, const char *)) {
  mech_view *v = malloc(sizeof *v);
  if (!v) return;
  load(v, study, db);
  if (v->status != 0) fputs("<h2>What makes the conversion conservative: the model's mechanisms</h2>\n", f);
  if (v->status < 0) {
    fputs("<p class=note>Mechanism table not shown: ", f);
    text(f, v->why);
    fputs("</p>\n", f);
  }
  if (v->status == 1) {
    /* the stale style inline: a report without a stale table keeps its page as before */
    fputs(v->current ? "<p class=note>" : "<p class=stale style=\"color:#b00000\">", f);
    if (!v->current) fputs("<strong>", f);
    text(f, v->note);
    fputs(v->current ? "." : ".</strong>", f);
    fputs(" This study with each mechanism of the model alone and all together (cases/calibration/README.md, "
          "&ldquo;Mechanisms&rdquo;).</p>\n<table><tr><th>mechanism</th><th>p: mean &Delta;x<sub>rel</sub></th>"
          "<th>mean &Delta;x<sub>abs</sub></th><th>conservative</th><th>p<sub>app</sub>: mean "
          "&Delta;x<sub>rel</sub></th><th>mean &Delta;x<sub>abs</sub></th><th>conservative</th></tr>\n", f);
    for (size_t i = 0; i < v->table.count; i++) {
      const mechanism_row *r = &v->table.rows[i];
      fputs("<tr><th>", f);
      text(f, r->name);
      fputs("</th>", f);
      cell(f, "%+.1f %%", 100 * r->p_mean_dx_rel), cell(f, "%+.1f N", r->p_mean_dx_abs_N);
      cell(f, "%.0f %%", 100 * r->p_share_conservative), cell(f, "%+.1f %%", 100 * r->app_mean_dx_rel);
      cell(f, "%+.1f N", r->app_mean_dx_abs_N), cell(f, "%.0f %%", 100 * r->app_share_conservative);
      fputs("</tr>\n", f);
    }
    fputs("</table>\n", f);
  }
  free(v);
}

static cJSON *row_json(const mechanism_row *r) {
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "mechanism", r->name);
  cJSON_AddNumberToObject(o, "p_mean_dx_rel", r->p_mean_dx_rel);
  cJSON_AddNumberToObject(o, "p_mean_dx_abs_N", r->p_mean_dx_abs_N);
  cJSON_AddNumberToObject(o, "p_share_conservative", r->p_share_conservative);
  cJSON_AddNumberToObject(o, "p_app_mean_dx_rel", r->app_mean_dx_rel);
  cJSON_AddNumberToObject(o, "p_app_mean_dx_abs_N", r->app_mean_dx_abs_N);
  cJSON_AddNumberToObject(o, "p_app_share_conservative", r->app_share_conservative);
  return o;
}

int mechanisms_json(cJSON *root, const cases_study *study, store *db) {
  mech_view *v = malloc(sizeof *v);
  if (!v) return -1;
  load(v, study, db);
  if (v->status != 0) {
    cJSON *o = cJSON_AddObjectToObject(root, "mechanisms");
    cJSON_AddStringToObject(o, "source", v->path);
    if (v->status < 0) cJSON_AddStringToObject(o, "note", v->why);
    if (v->status == 1) {
      cJSON_AddStringToObject(o, "study_hash", v->table.study_hash);
      cJSON_AddStringToObject(o, "cases_hash", v->table.cases_hash);
      cJSON_AddBoolToObject(o, "current", v->current);
      cJSON_AddStringToObject(o, "note", v->note);
      cJSON *rows = cJSON_AddArrayToObject(o, "rows");
      for (size_t i = 0; i < v->table.count; i++) cJSON_AddItemToArray(rows, row_json(&v->table.rows[i]));
    }
  }
  free(v);
  return 0;
}
