/* explorer/store/store_export.c: the CSV exports of a store and its summary figures (store.h). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include "explorer/io/outfile.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- exports ------------------------------------------------------------------------------------ */

/* Writes x in the shortest %g form that reads back to the same double (C locale in effect). */
static void format_real(char *buf, size_t size, double x) {
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, size, "%.*g", digits, x);
    if (strtod(buf, NULL) == x) return;
  }
}

/* Writes a text cell, quoted (RFC 4180) when it holds a delimiter, quote, line break or edge space. */
static int write_text_cell(FILE *out, const char *text) {
  size_t n = strlen(text);
  bool quote = strpbrk(text, ",\"\r\n") != NULL || (n > 0 && (text[0] == ' ' || text[n - 1] == ' '));
  if (!quote) return fputs(text, out) < 0 ? -1 : 0;
  if (fputc('"', out) == EOF) return -1;
  for (const char *p = text; *p; p++) {
    if (*p == '"' && fputc('"', out) == EOF) return -1;
    if (fputc(*p, out) == EOF) return -1;
  }
  return fputc('"', out) == EOF ? -1 : 0;
}

/* Outcome of writing the rows of an export. */
typedef struct {
  int sql_rc;    /* SQLITE_DONE when every row was read */
  int write_err; /* errno of a failed write, 0 when none */
} export_result;

/* Writes the header (column names) and the rows of the query `st` as CSV. */
static export_result write_query_csv(FILE *out, sqlite3_stmt *st) {
  export_result r = {SQLITE_DONE, 0};
  int columns = sqlite3_column_count(st);
  for (int i = 0; i < columns && !r.write_err; i++) {
    const char *name = sqlite3_column_name(st, i);
    if (!name) {
      r.sql_rc = SQLITE_NOMEM;
      return r;
    }
    if ((i > 0 && fputc(',', out) == EOF) || write_text_cell(out, name) != 0) r.write_err = errno ? errno : EIO;
  }
  if (!r.write_err && fputc('\n', out) == EOF) r.write_err = errno ? errno : EIO;
  int rc = SQLITE_DONE;
  while (!r.write_err && (rc = sqlite3_step(st)) == SQLITE_ROW) {
    for (int i = 0; i < columns && !r.write_err; i++) {
      int fail = i > 0 && fputc(',', out) == EOF;
      char number[40];
      switch (sqlite3_column_type(st, i)) {
        case SQLITE_NULL: break; /* an empty cell */
        case SQLITE_INTEGER:
          fail = fail || fprintf(out, "%lld", (long long)sqlite3_column_int64(st, i)) < 0;
          break;
        case SQLITE_FLOAT:
          format_real(number, sizeof number, sqlite3_column_double(st, i));
          fail = fail || fputs(number, out) < 0;
          break;
        default: {
          const unsigned char *text = sqlite3_column_text(st, i);
          if (!text) {
            r.sql_rc = SQLITE_NOMEM;
            return r;
          }
          fail = fail || write_text_cell(out, (const char *)text) != 0;
        }
      }
      if (fail) r.write_err = errno ? errno : EIO;
    }
    if (!r.write_err && fputc('\n', out) == EOF) r.write_err = errno ? errno : EIO;
  }
  if (!r.write_err) r.sql_rc = rc;
  return r;
}

/* What the writer of an export needs, and what it found. */
typedef struct {
  store *s;
  sqlite3_stmt *st;
  locale_t c_locale;
  const char *what;    /* the export, for messages */
  store_status status; /* of a failed read of the rows; STORE_OK while none */
} export_job;

/* Writes the rows of the export in the C locale (an outfile_writer). A failed read of the rows is the
 * store's to report (status and message); a failed write is outfile_write's. */
static int write_export(FILE *out, void *data, char *msg, size_t size) {
  export_job *job = data;
  locale_t previous = uselocale(job->c_locale);
  export_result r = write_query_csv(out, job->st);
  uselocale(previous);
  if (r.sql_rc == SQLITE_NOMEM) job->status = store_no_memory(job->s, job->what, msg, size);
  else if (r.sql_rc != SQLITE_DONE) job->status = store_sql_fail(job->s, r.sql_rc, job->what, msg, size);
  if (job->status != STORE_OK) return 1;
  errno = r.write_err;
  return r.write_err ? -1 : 0;
}

/* Exports the rows of the prepared statement st to `path`, whole or not at all. */
static store_status export_statement(store *s, sqlite3_stmt *st, const char *path, const char *what, char *msg,
                                     size_t size) {
  locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
  if (c_locale == (locale_t)0)
    return err_set(msg, size, STORE_ERR_NOMEM, "cannot write %s: no C locale: %s", path, strerror(errno));
  export_job job = {s, st, c_locale, what, STORE_OK};
  int rc = outfile_write(path, write_export, &job, msg, size);
  freelocale(c_locale);
  if (rc == 0) return STORE_OK;
  return job.status != STORE_OK ? job.status : STORE_ERR_IO;
}

/* The grid dimensions (STORE_VARY_PREFIX parameters) and sample columns (STORE_SAMPLE_PREFIX) of the latest
 * run's plan, in their position's order, into names[] (whole parameter names); returns how many, or -1 with
 * msg on a failed query. */
static int plan_dimensions(store *s, char names[STORE_MAX_VARY][STORE_PARAMETER_NAME_SIZE], char *msg, size_t size) {
  static const char *sql =
      "SELECT name FROM configuration_parameters WHERE (substr(name, 1, length('" STORE_VARY_PREFIX "')) = '"
      STORE_VARY_PREFIX "' OR substr(name, 1, length('" STORE_SAMPLE_PREFIX "')) = '" STORE_SAMPLE_PREFIX "') AND "
      "configuration_id IN (SELECT s.configuration_id FROM run_scenarios r JOIN scenarios s ON s.id = r.scenario_id "
      "WHERE r.run_id = (SELECT max(id) FROM runs)) GROUP BY name ORDER BY min(position), name";
  sqlite3_stmt *st;
  int rc = sqlite3_prepare_v2(s->db, sql, -1, &st, NULL), n = 0;
  while (rc == SQLITE_OK || rc == SQLITE_ROW) {
    if ((rc = sqlite3_step(st)) != SQLITE_ROW) break;
    if (n == STORE_MAX_VARY) { /* never cut columns: rows would become indistinguishable */
      sqlite3_finalize(st);
      return err_set(msg, size, -1, "the plan has more than %d varied and sampled parameters: too many columns "
                     "for results.csv", STORE_MAX_VARY);
    }
    const unsigned char *name = sqlite3_column_text(st, 0);
    if (name && strspn((const char *)name, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_^():") ==
                    strlen((const char *)name)) /* our own names only: they enter SQL text */
      snprintf(names[n++], STORE_PARAMETER_NAME_SIZE, "%s", name);
  }
  sqlite3_finalize(st);
  if (rc == SQLITE_DONE || rc == SQLITE_ROW) return n;
  store_sql_fail(s, rc, "read the plan's dimensions", msg, size);
  return -1;
}

/* The column of parameter `name`: a dimension without its prefix, a sample's as "sample_" and the rest. */
static void column_of(const char *name, char *out, size_t size) {
  size_t vary = strlen(STORE_VARY_PREFIX), sample = strlen(STORE_SAMPLE_PREFIX);
  if (strncmp(name, STORE_VARY_PREFIX, vary) == 0) snprintf(out, size, "%s", name + vary);
  else snprintf(out, size, "sample_%s", name + sample);
}

/* Appends text to the SQL being built in buf (size bytes at *n); 0, or -1 when it does not fit. */
static int append(char *buf, size_t size, size_t *n, const char *text, size_t len) {
  if (*n + len + 1 > size) return -1;
  memcpy(buf + *n, text, len);
  *n += len;
  buf[*n] = '\0';
  return 0;
}

/* The SQL of statement `id` with a column per dimension after free_mass_kg and the same order after it
 * in ORDER BY, into buf; 0, or -1 when it does not fit. */
static int sql_with_dimensions(int id, char names[][STORE_PARAMETER_NAME_SIZE], int count, char *buf, size_t size) {
  static const char *column_at = "g.free_mass_kg AS free_mass_kg, ", *order_at = "ORDER BY g.robot, g.payload_kg, "
                                                                                   "g.device, g.body_area, g.free_mass_kg, ";
  const char *sql = store_statement_sql(id), *col = strstr(sql, column_at), *ord = strstr(sql, order_at);
  if (!col || !ord) return -1;
  char piece[320], column[STORE_PARAMETER_NAME_SIZE + 8];
  size_t n = 0;
  int bad = append(buf, size, &n, sql, (size_t)(col - sql) + strlen(column_at));
  for (int i = 0; i < count && !bad; i++) {
    column_of(names[i], column, sizeof column);
    int len = snprintf(piece, sizeof piece, "(SELECT q.value FROM configuration_parameters q WHERE q.configuration_id "
                       "= g.id AND q.name = '%s') AS \"%s\", ", names[i], column);
    bad = append(buf, size, &n, piece, (size_t)len);
  }
  const char *after = col + strlen(column_at);
  bad = bad || append(buf, size, &n, after, (size_t)(ord - after) + strlen(order_at));
  for (int i = 0; i < count && !bad; i++) {
    column_of(names[i], column, sizeof column);
    int len = snprintf(piece, sizeof piece, "\"%s\", ", column);
    bad = append(buf, size, &n, piece, (size_t)len);
  }
  const char *rest = ord + strlen(order_at);
  return bad || append(buf, size, &n, rest, strlen(rest)) ? -1 : 0;
}

/* Exports the rows of statement `id` to `path`, whole or not at all; with the plan's grid dimensions as
 * columns when it has any. */
static store_status export_csv(store *s, int id, const char *path, const char *what, char *msg, size_t size) {
  if (!s || !store_text_given(path)) return store_invalid(s, "export: no store or no path", msg, size);
  char names[STORE_MAX_VARY][STORE_PARAMETER_NAME_SIZE];
  int count = plan_dimensions(s, names, msg, size);
  if (count < 0) return STORE_ERR_SQL;
  sqlite3_stmt *st;
  store_status status;
  if (count == 0) {
    status = store_statement(s, id, &st, msg, size);
    if (status != STORE_OK) return status;
    status = export_statement(s, st, path, what, msg, size);
    store_release_statement(st);
    return status;
  }
  char sql[8192];
  if (sql_with_dimensions(id, names, count, sql, sizeof sql) != 0)
    return store_invalid(s, "export: the dimensions do not fit the query", msg, size);
  int rc = sqlite3_prepare_v2(s->db, sql, -1, &st, NULL);
  if (rc != SQLITE_OK) return store_sql_fail(s, rc, what, msg, size);
  status = export_statement(s, st, path, what, msg, size);
  sqlite3_finalize(st);
  return status;
}

store_status store_export_results_csv(store *s, const char *path, char *msg, size_t size) {
  return export_csv(s, SQL_EXPORT_RESULTS, path, "export results", msg, size);
}

store_status store_export_permissible_speeds_csv(store *s, const char *path, char *msg, size_t size) {
  return export_csv(s, SQL_EXPORT_SPEEDS, path, "export permissible speeds", msg, size);
}

/* ---- summary ------------------------------------------------------------------------------------ */

/* Running sums of one conversion's errors. */
typedef struct {
  size_t count, conservative;
  double sum_rel, sum_abs;
} error_sums;

int store_conversion_conservative(double dx_rel, double dx_abs_N) {
  if (!isfinite(dx_rel) || !isfinite(dx_abs_N)) return -1;
  return dx_abs_N >= 0;
}

static void add_errors(error_sums *e, sqlite3_stmt *st, int rel_column, int abs_column) {
  if (sqlite3_column_type(st, rel_column) == SQLITE_NULL || sqlite3_column_type(st, abs_column) == SQLITE_NULL)
    return;
  double rel = sqlite3_column_double(st, rel_column), abs = sqlite3_column_double(st, abs_column);
  e->count++;
  e->sum_rel += rel;
  e->sum_abs += abs;
  if (store_conversion_conservative(rel, abs) == 1) e->conservative++;
}

static store_error_summary finish_errors(const error_sums *e) {
  if (e->count == 0) return (store_error_summary){0, NAN, NAN, NAN};
  double n = (double)e->count;
  return (store_error_summary){e->count, e->sum_rel / n, e->sum_abs / n, (double)e->conservative / n};
}

store_status store_summary_compute(store *s, const store_summary_filter *filter, store_summary *summary,
                                   char *msg, size_t size) {
  if (!s || !summary) return store_invalid(s, "summary: missing argument", msg, size);
  store_summary_filter f = filter ? *filter : (store_summary_filter){0};
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_SUMMARY, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_text(&b, 1, f.robot);
  store_bind_text(&b, 2, f.device);
  store_bind_int(&b, 3, f.body_area);
  error_sums with_p = {0}, with_triangle = {0};
  size_t rows = 0;
  int rc = b.rc;
  while (rc == SQLITE_OK || rc == SQLITE_ROW) {
    rc = sqlite3_step(st);
    if (rc != SQLITE_ROW) break;
    rows++;
    add_errors(&with_p, st, 0, 1);
    add_errors(&with_triangle, st, 2, 3);
  }
  if (rc == SQLITE_DONE)
    *summary = (store_summary){rows, finish_errors(&with_p), finish_errors(&with_triangle)};
  else
    status = store_sql_fail(s, rc, "compute summary", msg, size);
  store_release_statement(st);
  return status;
}
