/* explorer/store/store_internal.h: what the files of the store share (not a public header).
 *
 * store_sql.c holds the statements a store prepares and the helpers that bind, run and read them, and
 * turns SQLite's failures into a store_status with a message; store_schema.c, store_rows.c,
 * store_keys.c and store_export.c use them. Every helper that fails writes one line into msg (may be
 * NULL) naming the database file, and returns the status.
 */
#ifndef EXPLORER_STORE_INTERNAL_H
#define EXPLORER_STORE_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <sqlite3.h>

#include "explorer/store/store.h"

/* The statements a store prepares once (on first use) and reuses; their SQL is in store_sql.c. */
enum {
  SQL_BEGIN,
  SQL_COMMIT,
  SQL_ROLLBACK,
  SQL_SCENARIO_INSERT,
  SQL_SCENARIO_ID,
  SQL_IMPACT_INSERT,
  SQL_IMPACT_GET,
  SQL_IMPACT_HAS,
  SQL_CONVERSION_INSERT,
  SQL_CONVERSION_GET,
  SQL_SPEED_EXISTS,
  SQL_SPEED_UPSERT,
  SQL_SPEED_GET,
  SQL_RUN_START,
  SQL_RUN_FINISH,
  SQL_RUN_LAST,
  SQL_DONE_KEYS,
  SQL_COUNTS,
  SQL_SUMMARY,
  SQL_EXPORT_RESULTS,
  SQL_EXPORT_SPEEDS,
  SQL_STATEMENT_COUNT
};

struct store {
  sqlite3 *db;
  char *path;
  bool read_only;
  int64_t run_id; /* the run rows are attributed to; 0: none */
  sqlite3_stmt *stmt[SQL_STATEMENT_COUNT];
};

/* Binds parameters in sequence, keeping the first failure in rc. */
typedef struct {
  sqlite3_stmt *st;
  int rc;
} store_binder;

/* True for a non-empty text. */
static inline bool store_text_given(const char *t) { return t && *t; }

/* ---- statuses and messages ---- */

/* The store status for an SQLite result code (STORE_OK for OK, ROW and DONE). */
store_status store_sql_status(int rc);

/* Reports the connection's last error while doing `what`; returns the matching status (never STORE_OK). */
store_status store_sql_fail(store *s, int rc, const char *what, char *msg, size_t size);

/* Reports a bad argument ("PATH: what"; s may be NULL); returns STORE_ERR_INVALID. */
store_status store_invalid(const store *s, const char *what, char *msg, size_t size);

/* Reports that memory ran out while doing `what` ("PATH: what: out of memory"); returns STORE_ERR_NOMEM. */
store_status store_no_memory(const store *s, const char *what, char *msg, size_t size);

/* ---- statements ---- */

/* Sets *out to the prepared statement `id`, preparing it on first use. */
store_status store_statement(store *s, int id, sqlite3_stmt **out, char *msg, size_t size);

/* Makes a used statement ready for its next use (reset, bindings cleared). */
void store_release_statement(sqlite3_stmt *st);

/* Binds text (NULL or "" as NULL), a number (non-finite as NULL), an integer, a run id (0 as NULL). */
void store_bind_text(store_binder *b, int i, const char *text);
void store_bind_real(store_binder *b, int i, double x);
void store_bind_int(store_binder *b, int i, int64_t x);
void store_bind_run(store_binder *b, int i, int64_t run_id);

/* A REAL column, NAN for NULL. */
double store_column_real(sqlite3_stmt *st, int i);

/* Copies a TEXT column into buf (truncated; "" for NULL; buf may be NULL). Returns false when SQLite ran
 * out of memory converting the value. */
bool store_column_text(store *s, sqlite3_stmt *st, int i, char *buf, size_t size);

/* Runs the query `id` with the text parameters p1 and p2 (NULL: not bound) for one row. When there is
 * one, *row is the statement on it: read its columns, then store_release_statement(*row). Otherwise
 * *row is NULL (no row, or an error while doing `what`) and the statement is released. */
store_status store_query_row(store *s, int id, const char *p1, const char *p2, sqlite3_stmt **row,
                             const char *what, char *msg, size_t size);

/* Runs a bound statement that returns no rows and releases it. */
store_status store_run_write(store *s, store_binder *b, const char *what, char *msg, size_t size);

/* Runs a one-off SQL text (several statements allowed). */
store_status store_exec(store *s, const char *sql, const char *what, char *msg, size_t size);

/* Reads the single integer that `sql` (a one-off query) returns. */
store_status store_query_int(store *s, const char *sql, int64_t *value, char *msg, size_t size);

/* Registers on the connection the SQL functions the statements use: pfmd_method_rank(name), the
 * method's store_method value (STORE_METHOD_COUNT for another text), by which the exports sort. */
store_status store_register_functions(store *s, char *msg, size_t size);

#endif
