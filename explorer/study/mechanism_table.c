/* explorer/study/mechanism_table.c: reads cases/calibration/mechanisms.csv (mechanism_table.h). */
#include "explorer/study/mechanism_table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"

int mechanism_table_path(const char *cases_dir, char *out, size_t out_size) {
  int n = snprintf(out, out_size, "%s/calibration/mechanisms.csv", cases_dir ? cases_dir : ".");
  return n >= 0 && (size_t)n < out_size ? 0 : -1;
}

/* Copies the text after "# KEY: " of a comment line into out when the line is that key's. */
static void comment_value(const char *line, const char *key, char *out, size_t size) {
  size_t k = strlen(key);
  if (strncmp(line, "# ", 2) != 0 || strncmp(line + 2, key, k) != 0 || strncmp(line + 2 + k, ": ", 2) != 0) return;
  snprintf(out, size, "%s", line + 4 + k);
  out[strcspn(out, "\r\n")] = '\0';
}

/* Parses one row '"NAME",x,x,x,x,x,x' into r; 0, or -1. */
static int parse_row(const char *line, mechanism_row *r) {
  if (line[0] != '"') return -1;
  const char *end = strchr(line + 1, '"');
  if (!end || (size_t)(end - line - 1) >= sizeof r->name || end[1] != ',') return -1;
  double v[6];
  const char *p = end + 2;
  for (int i = 0; i < 6; i++) {
    char *next;
    errno = 0;
    v[i] = strtod(p, &next);
    if (next == p || errno || !isfinite(v[i]) || (i < 5 && *next != ',')) return -1;
    p = next + (i < 5);
  }
  if (p[strspn(p, " \r\n")] != '\0') return -1;
  *r = (mechanism_row){.p_mean_dx_rel = v[0] / 100, .p_mean_dx_abs_N = v[1], .p_share_conservative = v[2] / 100,
                       .app_mean_dx_rel = v[3] / 100, .app_mean_dx_abs_N = v[4], .app_share_conservative = v[5] / 100};
  snprintf(r->name, sizeof r->name, "%.*s", (int)(end - line - 1), line + 1);
  return 0;
}

int mechanism_table_read(const char *path, mechanism_table *t, char *msg, size_t size) {
  memset(t, 0, sizeof *t);
  FILE *f = fopen(path, "r");
  if (!f) return errno == ENOENT ? 0 : err_set(msg, size, -1, "%s: cannot read: %s", path, strerror(errno));
  char line[1024];
  int rc = 1, header = 0;
  for (int no = 1; rc == 1 && fgets(line, sizeof line, f); no++) {
    if (!strchr(line, '\n') && !feof(f)) rc = err_set(msg, size, -1, "%s:%d: line too long", path, no);
    else if (line[0] == '#') {
      comment_value(line, "study", t->study, sizeof t->study);
      comment_value(line, "study_hash", t->study_hash, sizeof t->study_hash);
      comment_value(line, "cases_hash", t->cases_hash, sizeof t->cases_hash);
      comment_value(line, "physics_version", t->physics_version, sizeof t->physics_version);
    } else if (line[strspn(line, " \r\n")] == '\0') continue;
    else if (!header) header = strncmp(line, "mechanism,", 10) == 0 ? 1 : err_set(msg, size, -1,
                                                                              "%s:%d: expected the header line "
                                                                              "'mechanism,...'", path, no);
    else if (t->count == MECHANISM_ROWS_MAX)
      rc = err_set(msg, size, -1, "%s:%d: more than %d rows", path, no, MECHANISM_ROWS_MAX);
    else if (parse_row(line, &t->rows[t->count]) != 0)
      rc = err_set(msg, size, -1, "%s:%d: expected \"NAME\" and six numbers", path, no);
    else t->count++;
    if (header < 0) rc = -1;
  }
  if (rc == 1 && ferror(f)) rc = err_set(msg, size, -1, "%s: read error", path);
  if (rc == 1 && (!header || !t->count)) rc = err_set(msg, size, -1, "%s: no header or no rows", path);
  fclose(f);
  if (rc != 1) t->count = 0;
  return rc;
}

bool mechanism_table_current(const mechanism_table *t, const char *study_hash, const char *cases_hash,
                             int physics_version) {
  char version[24];
  snprintf(version, sizeof version, "%d", physics_version);
  return t->study_hash[0] && t->cases_hash[0] && study_hash && cases_hash && strcmp(t->study_hash, study_hash) == 0 &&
         strcmp(t->cases_hash, cases_hash) == 0 && strcmp(t->physics_version, version) == 0;
}
