/* explorer/store/store_sql.c: the statements a store prepares, binding their parameters, reading their
 * columns, and SQLite's failures as store statuses with a message (store_internal.h). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define UTC_NOW "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')"

static const char *const STATEMENT_SQL[SQL_STATEMENT_COUNT] = {
    [SQL_BEGIN] = "BEGIN IMMEDIATE",
    [SQL_COMMIT] = "COMMIT",
    [SQL_ROLLBACK] = "ROLLBACK",
    [SQL_SCENARIO_INSERT] =
        "INSERT INTO scenarios (key, config_key, robot, payload_kg, device, body_area, free_mass_kg, "
        "speed_mm_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) ON CONFLICT (key) DO NOTHING",
    [SQL_SCENARIO_ID] = "SELECT id FROM scenarios WHERE key = ?1",
    [SQL_IMPACT_INSERT] =
        "INSERT INTO impacts (scenario_id, run_id, peak_force_N, peak_time_s, contact_start_s, "
        "momentum_Ns, momentum_triangle_Ns, contact_duration_s, energy_error, sampled_peak_force_N, "
        "warnings, dt_s, steps) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13) "
        "ON CONFLICT (scenario_id) DO NOTHING",
    [SQL_IMPACT_GET] =
        "SELECT i.peak_force_N, i.peak_time_s, i.contact_start_s, i.momentum_Ns, i.momentum_triangle_Ns, "
        "i.contact_duration_s, i.energy_error, i.sampled_peak_force_N, i.warnings, i.dt_s, i.steps "
        "FROM impacts i JOIN scenarios s ON s.id = i.scenario_id WHERE s.key = ?1",
    [SQL_IMPACT_HAS] = "SELECT 1 FROM impacts i JOIN scenarios s ON s.id = i.scenario_id WHERE s.key = ?1",
    [SQL_CONVERSION_INSERT] =
        "INSERT INTO conversions (free_scenario_id, fixed_scenario_id, run_id, apparent_mass_kg, "
        "apparent_mass_triangle_kg, factor, factor_triangle, converted_force_N, converted_force_triangle_N, "
        "free_force_N, dx_rel, dx_abs_N, dx_rel_triangle, dx_abs_triangle_N) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14) "
        "ON CONFLICT (free_scenario_id) DO NOTHING",
    [SQL_CONVERSION_GET] =
        "SELECT c.apparent_mass_kg, c.apparent_mass_triangle_kg, c.factor, c.factor_triangle, "
        "c.converted_force_N, c.converted_force_triangle_N, c.free_force_N, c.dx_rel, c.dx_abs_N, "
        "c.dx_rel_triangle, c.dx_abs_triangle_N, x.key FROM conversions c "
        "JOIN scenarios f ON f.id = c.free_scenario_id JOIN scenarios x ON x.id = c.fixed_scenario_id "
        "WHERE f.key = ?1",
    [SQL_SPEED_EXISTS] = "SELECT 1 FROM permissible_speeds WHERE config_key = ?1 AND method = ?2",
    [SQL_SPEED_UPSERT] =
        "INSERT INTO permissible_speeds (config_key, robot, payload_kg, device, body_area, free_mass_kg, "
        "method, permissible_speed_mm_s, note, run_id) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) "
        "ON CONFLICT (config_key, method) DO UPDATE SET robot = excluded.robot, "
        "payload_kg = excluded.payload_kg, device = excluded.device, body_area = excluded.body_area, "
        "free_mass_kg = excluded.free_mass_kg, permissible_speed_mm_s = excluded.permissible_speed_mm_s, "
        "note = excluded.note, run_id = excluded.run_id",
    [SQL_SPEED_GET] =
        "SELECT permissible_speed_mm_s, note FROM permissible_speeds WHERE config_key = ?1 AND method = ?2",
    [SQL_RUN_START] =
        "INSERT INTO runs (study_name, study_path, study_hash, program_version, started_utc, finished_utc, "
        "threads, status) VALUES (?1, ?2, ?3, ?4, " UTC_NOW ", NULL, ?5, 'running')",
    [SQL_RUN_FINISH] = "UPDATE runs SET finished_utc = " UTC_NOW ", status = ?2 WHERE id = ?1",
    [SQL_RUN_LAST] =
        "SELECT id, study_name, study_path, study_hash, program_version, started_utc, finished_utc, "
        "threads, status FROM runs ORDER BY id DESC LIMIT 1",
    [SQL_DONE_KEYS] =
        "SELECT s.key FROM scenarios s JOIN impacts i ON i.scenario_id = s.id ORDER BY s.key",
    [SQL_COUNTS] =
        "SELECT (SELECT count(*) FROM runs), (SELECT count(*) FROM scenarios), "
        "(SELECT count(*) FROM impacts), (SELECT count(*) FROM conversions), "
        "(SELECT count(*) FROM permissible_speeds)",
    [SQL_SUMMARY] =
        "SELECT c.dx_rel, c.dx_abs_N, c.dx_rel_triangle, c.dx_abs_triangle_N FROM conversions c "
        "JOIN scenarios s ON s.id = c.free_scenario_id "
        "WHERE (?1 IS NULL OR s.robot = ?1) AND (?2 IS NULL OR s.device = ?2) "
        "AND (?3 = 0 OR s.body_area = ?3) ORDER BY s.key",
    [SQL_EXPORT_RESULTS] =
        "SELECT s.robot AS robot, s.payload_kg AS payload_kg, s.device AS device, "
        "s.body_area AS body_area, s.free_mass_kg AS free_mass_kg, s.speed_mm_s AS speed_mm_s, "
        "i.peak_force_N AS peak_force_N, i.peak_time_s AS peak_time_s, "
        "i.contact_start_s AS contact_start_s, i.momentum_Ns AS momentum_Ns, "
        "i.momentum_triangle_Ns AS momentum_triangle_Ns, i.contact_duration_s AS contact_duration_s, "
        "i.energy_error AS energy_error, i.sampled_peak_force_N AS sampled_peak_force_N, "
        "i.warnings AS warnings, i.dt_s AS dt_s, i.steps AS steps, "
        "x.peak_force_N AS fixed_peak_force_N, c.apparent_mass_kg AS apparent_mass_kg, "
        "c.apparent_mass_triangle_kg AS apparent_mass_triangle_kg, c.factor AS factor, "
        "c.factor_triangle AS factor_triangle, c.converted_force_N AS converted_force_N, "
        "c.converted_force_triangle_N AS converted_force_triangle_N, c.free_force_N AS free_force_N, "
        "c.dx_rel AS dx_rel, c.dx_abs_N AS dx_abs_N, c.dx_rel_triangle AS dx_rel_triangle, "
        "c.dx_abs_triangle_N AS dx_abs_triangle_N "
        "FROM scenarios s LEFT JOIN impacts i ON i.scenario_id = s.id "
        "LEFT JOIN conversions c ON c.free_scenario_id = s.id "
        "LEFT JOIN impacts x ON x.scenario_id = c.fixed_scenario_id "
        "ORDER BY s.robot, s.payload_kg, s.device, s.body_area, s.free_mass_kg, s.speed_mm_s, s.key",
    [SQL_EXPORT_SPEEDS] =
        "SELECT robot AS robot, payload_kg AS payload_kg, device AS device, body_area AS body_area, "
        "free_mass_kg AS free_mass_kg, method AS method, permissible_speed_mm_s AS permissible_speed_mm_s "
        "FROM permissible_speeds ORDER BY robot, payload_kg, device, body_area, free_mass_kg, "
        "pfmd_method_rank(method), config_key",
};

/* ---- messages and status ---------------------------------------------------------------------- */

/* The store status for an SQLite result code. */
store_status store_sql_status(int rc) {
  switch (rc & 0xff) {
    case SQLITE_OK:
    case SQLITE_ROW:
    case SQLITE_DONE: return STORE_OK;
    case SQLITE_NOMEM: return STORE_ERR_NOMEM;
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return STORE_ERR_BUSY;
    case SQLITE_READONLY:
    case SQLITE_PERM: return STORE_ERR_READONLY;
    case SQLITE_CANTOPEN: return STORE_ERR_OPEN;
    case SQLITE_NOTADB: return STORE_ERR_NOT_STORE;
    case SQLITE_CORRUPT: return STORE_ERR_CORRUPT;
    case SQLITE_IOERR:
    case SQLITE_FULL: return STORE_ERR_IO;
    case SQLITE_MISUSE:
    case SQLITE_RANGE: return STORE_ERR_INVALID;
    default: return STORE_ERR_SQL;
  }
}

/* Reports the connection's last error while doing `what`; returns the matching status. */
store_status store_sql_fail(store *s, int rc, const char *what, char *msg, size_t size) {
  store_status st = store_sql_status(rc);
  if (st == STORE_OK) st = STORE_ERR_SQL; /* a step that returned an unexpected ROW or DONE */
  const char *detail = (rc == SQLITE_ROW || rc == SQLITE_DONE) ? "unexpected result" : sqlite3_errmsg(s->db);
  return err_set(msg, size, st, "%s: %s: %s", s->path, what, detail);
}

store_status store_invalid(const store *s, const char *what, char *msg, size_t size) {
  return err_set(msg, size, STORE_ERR_INVALID, "%s: %s", s ? s->path : "results store", what);
}

store_status store_no_memory(const store *s, const char *what, char *msg, size_t size) {
  return err_set(msg, size, STORE_ERR_NOMEM, "%s: %s: out of memory", s->path, what);
}

const char *store_status_name(store_status status) {
  switch (status) {
    case STORE_OK: return "ok";
    case STORE_ERR_INVALID: return "invalid argument";
    case STORE_ERR_OPEN: return "cannot open";
    case STORE_ERR_NOT_STORE: return "not a results store";
    case STORE_ERR_VERSION: return "unknown schema version";
    case STORE_ERR_READONLY: return "read-only";
    case STORE_ERR_BUSY: return "busy";
    case STORE_ERR_NOT_FOUND: return "not found";
    case STORE_ERR_IO: return "input/output error";
    case STORE_ERR_CORRUPT: return "damaged database";
    case STORE_ERR_NOMEM: return "out of memory";
    case STORE_ERR_SQL: return "SQLite error";
  }
  return "unknown status";
}

/* ---- SQL functions ---------------------------------------------------------------------------- */

/* pfmd_method_rank(name): the method's store_method value, so that the exports list the methods in the
 * order of the enum (and of method.c's table); STORE_METHOD_COUNT for NULL or another text. */
static void method_rank(sqlite3_context *ctx, int argc, sqlite3_value **argv) {
  (void)argc;
  const char *name = (const char *)sqlite3_value_text(argv[0]);
  if (!name && sqlite3_value_type(argv[0]) != SQLITE_NULL) {
    sqlite3_result_error_nomem(ctx);
    return;
  }
  store_method m;
  sqlite3_result_int(ctx, store_method_from_name(name, &m) ? (int)m : STORE_METHOD_COUNT);
}

store_status store_register_functions(store *s, char *msg, size_t size) {
  int rc = sqlite3_create_function_v2(s->db, "pfmd_method_rank", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, NULL,
                                      method_rank, NULL, NULL, NULL);
  return rc == SQLITE_OK ? STORE_OK : store_sql_fail(s, rc, "register SQL functions", msg, size);
}

/* ---- statements, binding and columns ---------------------------------------------------------- */

/* Sets *out to the prepared statement `id`, preparing it on first use. */
store_status store_statement(store *s, int id, sqlite3_stmt **out, char *msg, size_t size) {
  if (!s->stmt[id]) {
    int rc = sqlite3_prepare_v3(s->db, STATEMENT_SQL[id], -1, SQLITE_PREPARE_PERSISTENT, &s->stmt[id], NULL);
    if (rc != SQLITE_OK) {
      s->stmt[id] = NULL;
      return store_sql_fail(s, rc, "prepare statement", msg, size);
    }
  }
  *out = s->stmt[id];
  return STORE_OK;
}

/* Makes a used statement ready for its next use. sqlite3_reset returns the code of the last step again,
 * which its caller has already handled; clearing bindings cannot fail. */
void store_release_statement(sqlite3_stmt *st) {
  (void)sqlite3_reset(st);
  (void)sqlite3_clear_bindings(st);
}

void store_bind_text(store_binder *b, int i, const char *text) {
  if (b->rc != SQLITE_OK) return;
  b->rc = (text && *text) ? sqlite3_bind_text(b->st, i, text, -1, SQLITE_TRANSIENT) : sqlite3_bind_null(b->st, i);
}

/* A non-finite number is stored as NULL. */
void store_bind_real(store_binder *b, int i, double x) {
  if (b->rc != SQLITE_OK) return;
  b->rc = isfinite(x) ? sqlite3_bind_double(b->st, i, x) : sqlite3_bind_null(b->st, i);
}

void store_bind_int(store_binder *b, int i, int64_t x) {
  if (b->rc == SQLITE_OK) b->rc = sqlite3_bind_int64(b->st, i, (sqlite3_int64)x);
}

/* Binds a run id, NULL for none (0). */
void store_bind_run(store_binder *b, int i, int64_t run_id) {
  if (b->rc != SQLITE_OK) return;
  b->rc = run_id > 0 ? sqlite3_bind_int64(b->st, i, (sqlite3_int64)run_id) : sqlite3_bind_null(b->st, i);
}

/* A REAL column, NAN for NULL. */
double store_column_real(sqlite3_stmt *st, int i) {
  return sqlite3_column_type(st, i) == SQLITE_NULL ? NAN : sqlite3_column_double(st, i);
}

/* Copies a TEXT column into buf (truncated; "" for NULL). Returns false when SQLite ran out of memory
 * converting the value. */
bool store_column_text(store *s, sqlite3_stmt *st, int i, char *buf, size_t size) {
  const unsigned char *text = sqlite3_column_text(st, i);
  if (!text && sqlite3_column_type(st, i) != SQLITE_NULL && sqlite3_errcode(s->db) == SQLITE_NOMEM) return false;
  if (buf && size) snprintf(buf, size, "%s", text ? (const char *)text : "");
  return true;
}

store_status store_query_row(store *s, int id, const char *p1, const char *p2, sqlite3_stmt **row,
                             const char *what, char *msg, size_t size) {
  *row = NULL;
  sqlite3_stmt *st;
  store_status status = store_statement(s, id, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  if (p1) store_bind_text(&b, 1, p1);
  if (p2) store_bind_text(&b, 2, p2);
  int rc = b.rc == SQLITE_OK ? sqlite3_step(st) : b.rc;
  if (rc == SQLITE_ROW) {
    *row = st;
    return STORE_OK;
  }
  if (rc != SQLITE_DONE) status = store_sql_fail(s, rc, what, msg, size);
  store_release_statement(st);
  return status;
}

/* Runs a statement that returns no rows (bindings already made, rc of binding in b). */
store_status store_run_write(store *s, store_binder *b, const char *what, char *msg, size_t size) {
  int rc = b->rc == SQLITE_OK ? sqlite3_step(b->st) : b->rc;
  store_status st = rc == SQLITE_DONE ? STORE_OK : store_sql_fail(s, rc, what, msg, size);
  store_release_statement(b->st);
  return st;
}

/* Runs a one-off SQL text (several statements allowed) with sqlite3_exec. */
store_status store_exec(store *s, const char *sql, const char *what, char *msg, size_t size) {
  char *error = NULL;
  int rc = sqlite3_exec(s->db, sql, NULL, NULL, &error);
  if (rc == SQLITE_OK) return STORE_OK;
  store_status st = store_sql_status(rc);
  if (st == STORE_OK) st = STORE_ERR_SQL;
  st = err_set(msg, size, st, "%s: %s: %s", s->path, what, error ? error : sqlite3_errstr(rc));
  sqlite3_free(error);
  return st;
}

/* Reads the single integer that `sql` (a one-off query) returns. */
store_status store_query_int(store *s, const char *sql, int64_t *value, char *msg, size_t size) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(s->db, sql, -1, &st, NULL);
  if (rc != SQLITE_OK) return store_sql_fail(s, rc, "read the database header", msg, size);
  rc = sqlite3_step(st);
  store_status status = STORE_OK;
  if (rc == SQLITE_ROW)
    *value = sqlite3_column_int64(st, 0);
  else
    status = store_sql_fail(s, rc, "read the database header", msg, size);
  (void)sqlite3_finalize(st); /* repeats the step's code, handled above */
  return status;
}
