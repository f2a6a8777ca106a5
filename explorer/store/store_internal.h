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
  SQL_CONFIG_INSERT,
  SQL_CONFIG_ID,
  SQL_PARAM_INSERT,
  SQL_SCENARIO_INSERT,
  SQL_SCENARIO_ID,
  SQL_PLAN_SCENARIO,
  SQL_IMPACT_INSERT,
  SQL_IMPACT_GET,
  SQL_IMPACT_HAS,
  SQL_CONVERSION_INSERT,
  SQL_CONVERSION_GET,
  SQL_SPEED_EXISTS,
  SQL_SPEED_UPSERT,
  SQL_SPEED_GET,
  SQL_PLAN_SPEED,
  SQL_RUN_START,
  SQL_RUN_FINISH,
  SQL_RUN_LAST,
  SQL_DONE_KEYS,
  SQL_COUNTS,
  SQL_SUMMARY,
  SQL_EXPORT_RESULTS,
  SQL_EXPORT_SPEEDS,
  SQL_PLAN_CONFIGS,
  SQL_CONFIG_PARAMS,
  SQL_SPEED_FLAGS,
  SQL_STATEMENT_COUNT
};

/* WAL frames after which a commit copies the WAL into the database (what SQLite's automatic checkpoint
 * does, but only once the room for it is reserved: store_checkpoint). */
#define STORE_CHECKPOINT_FRAMES 1000

struct store {
  sqlite3 *db;
  char *path;
  bool read_only;
  int64_t run_id;  /* the run rows are attributed to and whose plan inserts join; 0: none */
  int wal_frames;  /* frames in the WAL after the last commit (the WAL hook sets it) */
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

/* The SQL text of statement `id`. */
const char *store_statement_sql(int id);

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

/* Registers on the connection the SQL functions the statements use, all from method.c's table:
 * pfmd_method_rank(name), the method's store_method value (STORE_METHOD_COUNT for another text), by which
 * the exports sort; pfmd_method_converts(name), 1 for a conversion method; pfmd_free_method(), the name of
 * the free PFMD's method, which a conversion's speed is compared with. */
store_status store_register_functions(store *s, char *msg, size_t size);

/* Sets *id to the id of the row with text key `key` by the one-row query `sql_id` (SQL_CONFIG_ID,
 * SQL_SCENARIO_ID); STORE_ERR_NOT_FOUND ("PATH: what: no NOUN KEY") when there is none. */
store_status store_row_id(store *s, int sql_id, const char *key, const char *noun, const char *what, int64_t *id,
                          char *msg, size_t size);

/* ---- schema and safety (store_schema.c, store_open.c) ---- */

/* Creates the schema of STORE_SCHEMA_VERSION in a new database, unless another process did it first. */
store_status store_create_schema(store *s, char *msg, size_t size);

/* Checks that an existing database is a results store of this version with every table: STORE_OK, or
 * STORE_ERR_NOT_STORE / _VERSION / _CORRUPT with a message. `user_version` and `application_id` are its
 * header's. */
store_status store_check_header(store *s, int64_t user_version, int64_t application_id, char *msg, size_t size);

/* Copies the WAL into the database file once the room for the whole database is reserved in it (so that a
 * full disk cannot leave it half-copied); with `all`, every frame (waiting for readers up to the busy
 * timeout), else what readers allow. Returns true when the room was reserved and the copy ran. */
bool store_checkpoint(store *s, bool all);

#endif
