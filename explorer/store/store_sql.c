/* explorer/store/store_sql.c: the statements a store prepares, binding their parameters, reading their
 * columns, and SQLite's failures as store statuses with a message (store_internal.h). */
#include "explorer/store/store_internal.h"

#include "base/error.h"
#include "explorer/store/method.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define UTC_NOW "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')"
/* The run whose plan exports, summaries and reads of the plan show: the latest. */
#define LATEST_RUN "(SELECT max(id) FROM runs)"
/* The free PFMD's speed of the same search as permissible speed p, as f. */
#define FREE_SPEED_JOIN \
  " LEFT JOIN permissible_speeds f ON f.speeds_key = p.speeds_key AND f.method = pfmd_free_method() "
/* Whether a conversion's speed p is conservative: 1 when at most the free PFMD's, 0 when above it, NULL
 * for the other methods or when either speed is unknown. The one definition (store.h). */
#define CONSERVATIVE                                                                                    \
  "(CASE WHEN pfmd_method_converts(p.method) AND p.permissible_speed_mm_s IS NOT NULL AND "            \
  "f.permissible_speed_mm_s IS NOT NULL THEN p.permissible_speed_mm_s <= f.permissible_speed_mm_s END)"
/* The permissible speeds of the latest run's plan, as p (with FREE_SPEED_JOIN's f and the configuration g). */
#define PLAN_SPEEDS                                                                                     \
  " FROM run_speeds r JOIN permissible_speeds p ON p.speeds_key = r.speeds_key AND p.method = r.method " \
  "JOIN configurations g ON g.id = p.configuration_id" FREE_SPEED_JOIN "WHERE r.run_id = " LATEST_RUN

static const char *const STATEMENT_SQL[SQL_STATEMENT_COUNT] = {
    [SQL_BEGIN] = "BEGIN IMMEDIATE",
    [SQL_COMMIT] = "COMMIT",
    [SQL_ROLLBACK] = "ROLLBACK",
    [SQL_CONFIG_INSERT] =
        "INSERT INTO configurations (key, label, robot, payload_kg, device, body_area, free_mass_kg) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) ON CONFLICT (key) DO NOTHING",
    [SQL_CONFIG_ID] = "SELECT id FROM configurations WHERE key = ?1",
    [SQL_PARAM_INSERT] =
        "INSERT INTO configuration_parameters (configuration_id, position, name, value, text) "
        "VALUES (?1, ?2, ?3, ?4, ?5)",
    [SQL_SCENARIO_INSERT] =
        "INSERT INTO scenarios (key, configuration_id, speed_mm_s) VALUES (?1, ?2, ?3) ON CONFLICT (key) DO NOTHING",
    [SQL_SCENARIO_ID] = "SELECT id FROM scenarios WHERE key = ?1",
    [SQL_PLAN_SCENARIO] = "INSERT OR IGNORE INTO run_scenarios (run_id, scenario_id) VALUES (?1, ?2)",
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
    [SQL_SPEED_EXISTS] = "SELECT 1 FROM permissible_speeds WHERE speeds_key = ?1 AND method = ?2",
    [SQL_SPEED_UPSERT] =
        "INSERT INTO permissible_speeds (speeds_key, configuration_id, method, permissible_speed_mm_s, "
        "extrapolated, note, force_limit_N, speed_from_mm_s, speed_to_mm_s, speed_step_mm_s, run_id) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11) "
        "ON CONFLICT (speeds_key, method) DO UPDATE SET configuration_id = excluded.configuration_id, "
        "permissible_speed_mm_s = excluded.permissible_speed_mm_s, extrapolated = excluded.extrapolated, "
        "note = excluded.note, force_limit_N = excluded.force_limit_N, "
        "speed_from_mm_s = excluded.speed_from_mm_s, speed_to_mm_s = excluded.speed_to_mm_s, "
        "speed_step_mm_s = excluded.speed_step_mm_s, run_id = excluded.run_id",
    [SQL_SPEED_GET] =
        "SELECT p.permissible_speed_mm_s, p.note, p.extrapolated, " CONSERVATIVE " FROM permissible_speeds p"
        FREE_SPEED_JOIN "WHERE p.speeds_key = ?1 AND p.method = ?2",
    [SQL_PLAN_SPEED] = "INSERT OR IGNORE INTO run_speeds (run_id, speeds_key, method) VALUES (?1, ?2, ?3)",
    [SQL_RUN_START] =
        "INSERT INTO runs (study_name, study_path, study_hash, cases_dir, cases_hash, program_version, "
        "command_line, physics_version, started_utc, finished_utc, threads, status) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, " UTC_NOW ", NULL, ?9, 'running')",
    [SQL_RUN_FINISH] = "UPDATE runs SET finished_utc = " UTC_NOW ", status = ?2 WHERE id = ?1",
    [SQL_RUN_LAST] =
        "SELECT id, study_name, study_path, study_hash, cases_dir, cases_hash, program_version, command_line, "
        "physics_version, started_utc, finished_utc, threads, status FROM runs ORDER BY id DESC LIMIT 1",
    [SQL_DONE_KEYS] =
        "SELECT s.key FROM scenarios s JOIN impacts i ON i.scenario_id = s.id ORDER BY s.key",
    [SQL_COUNTS] =
        "SELECT (SELECT count(*) FROM runs), (SELECT count(*) FROM configurations), "
        "(SELECT count(*) FROM scenarios), (SELECT count(*) FROM impacts), (SELECT count(*) FROM conversions), "
        "(SELECT count(*) FROM permissible_speeds)",
    [SQL_SUMMARY] =
        "SELECT c.dx_rel, c.dx_abs_N, c.dx_rel_triangle, c.dx_abs_triangle_N FROM run_scenarios r "
        "JOIN conversions c ON c.free_scenario_id = r.scenario_id JOIN scenarios s ON s.id = r.scenario_id "
        "JOIN configurations g ON g.id = s.configuration_id WHERE r.run_id = " LATEST_RUN
        " AND (?1 IS NULL OR g.robot = ?1) AND (?2 IS NULL OR g.device = ?2) "
        "AND (?3 = 0 OR g.body_area = ?3) ORDER BY s.key",
    [SQL_EXPORT_RESULTS] =
        "SELECT g.robot AS robot, g.payload_kg AS payload_kg, g.device AS device, "
        "g.body_area AS body_area, g.free_mass_kg AS free_mass_kg, s.speed_mm_s AS speed_mm_s, "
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
        "FROM run_scenarios r JOIN scenarios s ON s.id = r.scenario_id "
        "JOIN configurations g ON g.id = s.configuration_id LEFT JOIN impacts i ON i.scenario_id = s.id "
        "LEFT JOIN conversions c ON c.free_scenario_id = s.id "
        "LEFT JOIN impacts x ON x.scenario_id = c.fixed_scenario_id WHERE r.run_id = " LATEST_RUN
        " ORDER BY g.robot, g.payload_kg, g.device, g.body_area, g.free_mass_kg, s.speed_mm_s, s.key",
    [SQL_EXPORT_SPEEDS] =
        "SELECT g.robot AS robot, g.payload_kg AS payload_kg, g.device AS device, g.body_area AS body_area, "
        "g.free_mass_kg AS free_mass_kg, p.method AS method, p.permissible_speed_mm_s AS permissible_speed_mm_s, "
        "CASE p.extrapolated WHEN 1 THEN 'yes' WHEN 0 THEN 'no' END AS extrapolated, "
        "CASE " CONSERVATIVE " WHEN 1 THEN 'yes' WHEN 0 THEN 'no' END AS conservative" PLAN_SPEEDS
        " ORDER BY g.robot, g.payload_kg, g.device, g.body_area, g.free_mass_kg, pfmd_method_rank(p.method), "
        "p.speeds_key",
    [SQL_PLAN_CONFIGS] =
        "SELECT g.id, g.key, g.label, g.robot, g.payload_kg, g.device, g.body_area, g.free_mass_kg "
        "FROM configurations g WHERE g.id IN (SELECT s.configuration_id FROM run_scenarios r "
        "JOIN scenarios s ON s.id = r.scenario_id WHERE r.run_id = " LATEST_RUN ") "
        "ORDER BY g.robot, g.payload_kg, g.device, g.body_area, g.free_mass_kg, g.key",
    [SQL_CONFIG_PARAMS] =
        "SELECT name, value, text FROM configuration_parameters WHERE configuration_id = ?1 ORDER BY position",
    [SQL_SPEED_FLAGS] =
        "SELECT p.method, count(*), count(p.permissible_speed_mm_s), total(p.extrapolated = 1), "
        "total(" CONSERVATIVE " = 0)" PLAN_SPEEDS " GROUP BY p.method",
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
  int err = st == STORE_ERR_IO ? sqlite3_system_errno(s->db) : 0; /* "disk I/O error" says too little */
  return err_set(msg, size, st, "%s: %s: %s%s%s", s->path, what, detail, err ? ": " : "", err ? strerror(err) : "");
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

/* The method named by argv[0]; false for NULL or another text (and on a failed conversion, reported). */
static bool method_arg(sqlite3_context *ctx, sqlite3_value **argv, store_method *m) {
  const char *name = (const char *)sqlite3_value_text(argv[0]);
  if (!name && sqlite3_value_type(argv[0]) != SQLITE_NULL) {
    sqlite3_result_error_nomem(ctx);
    return false;
  }
  return store_method_from_name(name, m);
}

/* pfmd_method_rank(name): the method's store_method value, so that the exports list the methods in the
 * order of the enum (and of method.c's table); STORE_METHOD_COUNT for NULL or another text. */
static void method_rank(sqlite3_context *ctx, int argc, sqlite3_value **argv) {
  (void)argc;
  store_method m;
  sqlite3_result_int(ctx, method_arg(ctx, argv, &m) ? (int)m : STORE_METHOD_COUNT);
}

/* pfmd_method_converts(name): 1 for a method that converts the fixed PFMD's peak, else 0. */
static void method_converts(sqlite3_context *ctx, int argc, sqlite3_value **argv) {
  (void)argc;
  store_method m;
  sqlite3_result_int(ctx, method_arg(ctx, argv, &m) && store_method_info_of(m)->conversion);
}

/* pfmd_free_method(): the free PFMD's method name. */
static void free_method(sqlite3_context *ctx, int argc, sqlite3_value **argv) {
  (void)argc, (void)argv;
  sqlite3_result_text(ctx, store_method_name(STORE_METHOD_FREE), -1, SQLITE_STATIC);
}

store_status store_register_functions(store *s, char *msg, size_t size) {
  static const struct {
    const char *name;
    int args;
    void (*fn)(sqlite3_context *, int, sqlite3_value **);
  } functions[] = {{"pfmd_method_rank", 1, method_rank},
                   {"pfmd_method_converts", 1, method_converts},
                   {"pfmd_free_method", 0, free_method}};
  for (size_t i = 0; i < sizeof functions / sizeof functions[0]; i++) {
    int rc = sqlite3_create_function_v2(s->db, functions[i].name, functions[i].args,
                                        SQLITE_UTF8 | SQLITE_DETERMINISTIC, NULL, functions[i].fn, NULL, NULL, NULL);
    if (rc != SQLITE_OK) return store_sql_fail(s, rc, "register SQL functions", msg, size);
  }
  return STORE_OK;
}

/* ---- statements, binding and columns ---------------------------------------------------------- */

/* Sets *out to the prepared statement `id`, preparing it on first use. */
const char *store_statement_sql(int id) { return STATEMENT_SQL[id]; }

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

store_status store_row_id(store *s, int sql_id, const char *key, const char *noun, const char *what, int64_t *id,
                          char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = store_query_row(s, sql_id, key, NULL, &st, what, msg, size);
  if (status != STORE_OK) return status;
  if (!st) return err_set(msg, size, STORE_ERR_NOT_FOUND, "%s: %s: no %s %s", s->path, what, noun, key);
  *id = sqlite3_column_int64(st, 0);
  store_release_statement(st);
  return STORE_OK;
}
