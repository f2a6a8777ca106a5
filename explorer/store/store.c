/* explorer/store/store.c: the results store in SQLite (see store.h for the schema and its rules). */
#include "explorer/store/store.h"

#include "base/error.h"

#include "explorer/io/outfile.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sqlite3.h>

/* UPSERT (ON CONFLICT ... DO NOTHING / DO UPDATE) needs 3.24. */
#define STORE_MIN_SQLITE 3024000

/* The schema of version 1 (store.h describes it). Created in one transaction with the version. */
static const char SCHEMA_SQL[] =
    "CREATE TABLE runs (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  study_name TEXT NOT NULL,\n"
    "  study_path TEXT NOT NULL,\n"
    "  study_hash TEXT NOT NULL,\n"
    "  program_version TEXT NOT NULL,\n"
    "  started_utc TEXT NOT NULL,\n"
    "  finished_utc TEXT,\n"
    "  threads INTEGER NOT NULL CHECK (threads >= 1),\n"
    "  status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'interrupted', 'failed'))\n"
    ");\n"
    "CREATE TABLE scenarios (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  key TEXT NOT NULL UNIQUE,\n"
    "  config_key TEXT NOT NULL,\n"
    "  robot TEXT NOT NULL,\n"
    "  payload_kg REAL NOT NULL,\n"
    "  device TEXT NOT NULL,\n"
    "  body_area INTEGER NOT NULL,\n"
    "  free_mass_kg REAL NOT NULL,\n"
    "  speed_mm_s REAL NOT NULL\n"
    ");\n"
    "CREATE INDEX scenarios_by_config ON scenarios (config_key);\n"
    "CREATE TABLE impacts (\n"
    "  scenario_id INTEGER PRIMARY KEY REFERENCES scenarios (id) ON DELETE CASCADE,\n"
    "  run_id INTEGER REFERENCES runs (id) ON DELETE SET NULL,\n"
    "  peak_force_N REAL,\n"
    "  peak_time_s REAL,\n"
    "  contact_start_s REAL,\n"
    "  momentum_Ns REAL,\n"
    "  momentum_triangle_Ns REAL,\n"
    "  contact_duration_s REAL,\n"
    "  energy_error REAL,\n"
    "  sampled_peak_force_N REAL,\n"
    "  warnings TEXT NOT NULL DEFAULT '',\n"
    "  dt_s REAL,\n"
    "  steps INTEGER\n"
    ");\n"
    "CREATE TABLE conversions (\n"
    "  free_scenario_id INTEGER PRIMARY KEY REFERENCES scenarios (id) ON DELETE CASCADE,\n"
    "  fixed_scenario_id INTEGER NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,\n"
    "  run_id INTEGER REFERENCES runs (id) ON DELETE SET NULL,\n"
    "  apparent_mass_kg REAL,\n"
    "  apparent_mass_triangle_kg REAL,\n"
    "  factor REAL,\n"
    "  factor_triangle REAL,\n"
    "  converted_force_N REAL,\n"
    "  converted_force_triangle_N REAL,\n"
    "  free_force_N REAL,\n"
    "  dx_rel REAL,\n"
    "  dx_abs_N REAL,\n"
    "  dx_rel_triangle REAL,\n"
    "  dx_abs_triangle_N REAL\n"
    ");\n"
    "CREATE INDEX conversions_by_fixed ON conversions (fixed_scenario_id);\n"
    "CREATE TABLE permissible_speeds (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  config_key TEXT NOT NULL,\n"
    "  robot TEXT NOT NULL,\n"
    "  payload_kg REAL NOT NULL,\n"
    "  device TEXT NOT NULL,\n"
    "  body_area INTEGER NOT NULL,\n"
    "  free_mass_kg REAL NOT NULL,\n"
    "  method TEXT NOT NULL CHECK (method IN ('fixed', 'free', 'converted', 'converted_triangle',\n"
    "                                         'iso_annex_a')),\n"
    "  permissible_speed_mm_s REAL,\n"
    "  note TEXT,\n"
    "  run_id INTEGER REFERENCES runs (id) ON DELETE SET NULL,\n"
    "  UNIQUE (config_key, method)\n"
    ");\n";

static const char *const TABLES[] = {"runs", "scenarios", "impacts", "conversions", "permissible_speeds"};

/* The statements a store prepares once (on first use) and reuses. */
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

/* Method order of the exports, as an SQL expression on permissible_speeds.method. */
#define METHOD_ORDER                                                                                      \
  "CASE method WHEN 'fixed' THEN 0 WHEN 'free' THEN 1 WHEN 'converted' THEN 2 "                          \
  "WHEN 'converted_triangle' THEN 3 WHEN 'iso_annex_a' THEN 4 ELSE 5 END"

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
        METHOD_ORDER ", config_key",
};

struct store {
  sqlite3 *db;
  char *path;
  bool read_only;
  int64_t run_id; /* the run rows are attributed to; 0: none */
  sqlite3_stmt *stmt[SQL_STATEMENT_COUNT];
};

static const char *const METHOD_NAMES[STORE_METHOD_COUNT] = {"fixed", "free", "converted",
                                                             "converted_triangle", "iso_annex_a"};
static const char *const RUN_STATUS_NAMES[] = {"running", "finished", "interrupted", "failed"};
#define RUN_STATUS_COUNT (sizeof RUN_STATUS_NAMES / sizeof RUN_STATUS_NAMES[0])

/* ---- messages and status ---------------------------------------------------------------------- */

/* The store status for an SQLite result code. */
static store_status status_of(int rc) {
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
static store_status sql_fail(store *s, int rc, const char *what, char *msg, size_t size) {
  store_status st = status_of(rc);
  if (st == STORE_OK) st = STORE_ERR_SQL; /* a step that returned an unexpected ROW or DONE */
  const char *detail = (rc == SQLITE_ROW || rc == SQLITE_DONE) ? "unexpected result" : sqlite3_errmsg(s->db);
  err_set(msg, size, 0, "%s: %s: %s", s->path, what, detail);
  return st;
}

static store_status invalid(const store *s, const char *what, char *msg, size_t size) {
  err_set(msg, size, 0, "%s: %s", s ? s->path : "results store", what);
  return STORE_ERR_INVALID;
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

const char *store_method_name(store_method method) {
  return (unsigned)method < STORE_METHOD_COUNT ? METHOD_NAMES[method] : NULL;
}

bool store_method_from_name(const char *name, store_method *method) {
  for (unsigned i = 0; name && i < STORE_METHOD_COUNT; i++)
    if (strcmp(name, METHOD_NAMES[i]) == 0) {
      if (method) *method = (store_method)i;
      return true;
    }
  return false;
}

const char *store_run_status_name(store_run_status status) {
  return (unsigned)status < RUN_STATUS_COUNT ? RUN_STATUS_NAMES[status] : NULL;
}

/* ---- statements, binding and columns ---------------------------------------------------------- */

/* Sets *out to the prepared statement `id`, preparing it on first use. */
static store_status statement(store *s, int id, sqlite3_stmt **out, char *msg, size_t size) {
  if (!s->stmt[id]) {
    int rc = sqlite3_prepare_v3(s->db, STATEMENT_SQL[id], -1, SQLITE_PREPARE_PERSISTENT, &s->stmt[id], NULL);
    if (rc != SQLITE_OK) {
      s->stmt[id] = NULL;
      return sql_fail(s, rc, "prepare statement", msg, size);
    }
  }
  *out = s->stmt[id];
  return STORE_OK;
}

/* Makes a used statement ready for its next use. sqlite3_reset returns the code of the last step again,
 * which its caller has already handled; clearing bindings cannot fail. */
static void release_statement(sqlite3_stmt *st) {
  (void)sqlite3_reset(st);
  (void)sqlite3_clear_bindings(st);
}

/* Binds parameters in sequence, keeping the first failure. */
typedef struct {
  sqlite3_stmt *st;
  int rc;
} binder;

static void bind_text(binder *b, int i, const char *text) {
  if (b->rc != SQLITE_OK) return;
  b->rc = (text && *text) ? sqlite3_bind_text(b->st, i, text, -1, SQLITE_TRANSIENT) : sqlite3_bind_null(b->st, i);
}

/* A non-finite number is stored as NULL. */
static void bind_real(binder *b, int i, double x) {
  if (b->rc != SQLITE_OK) return;
  b->rc = isfinite(x) ? sqlite3_bind_double(b->st, i, x) : sqlite3_bind_null(b->st, i);
}

static void bind_int(binder *b, int i, int64_t x) {
  if (b->rc == SQLITE_OK) b->rc = sqlite3_bind_int64(b->st, i, (sqlite3_int64)x);
}

/* Binds a run id, NULL for none (0). */
static void bind_run(binder *b, int i, int64_t run_id) {
  if (b->rc != SQLITE_OK) return;
  b->rc = run_id > 0 ? sqlite3_bind_int64(b->st, i, (sqlite3_int64)run_id) : sqlite3_bind_null(b->st, i);
}

/* A REAL column, NAN for NULL. */
static double column_real(sqlite3_stmt *st, int i) {
  return sqlite3_column_type(st, i) == SQLITE_NULL ? NAN : sqlite3_column_double(st, i);
}

/* Copies a TEXT column into buf (truncated; "" for NULL). Returns false when SQLite ran out of memory
 * converting the value. */
static bool column_text(store *s, sqlite3_stmt *st, int i, char *buf, size_t size) {
  const unsigned char *text = sqlite3_column_text(st, i);
  if (!text && sqlite3_column_type(st, i) != SQLITE_NULL && sqlite3_errcode(s->db) == SQLITE_NOMEM) return false;
  if (buf && size) snprintf(buf, size, "%s", text ? (const char *)text : "");
  return true;
}

/* Runs a statement that returns no rows (bindings already made, rc of binding in b). */
static store_status run_write(store *s, binder *b, const char *what, char *msg, size_t size) {
  int rc = b->rc == SQLITE_OK ? sqlite3_step(b->st) : b->rc;
  store_status st = rc == SQLITE_DONE ? STORE_OK : sql_fail(s, rc, what, msg, size);
  release_statement(b->st);
  return st;
}

/* Runs a one-off SQL text (several statements allowed) with sqlite3_exec. */
static store_status exec_sql(store *s, const char *sql, const char *what, char *msg, size_t size) {
  char *error = NULL;
  int rc = sqlite3_exec(s->db, sql, NULL, NULL, &error);
  if (rc == SQLITE_OK) return STORE_OK;
  store_status st = status_of(rc);
  if (st == STORE_OK) st = STORE_ERR_SQL;
  err_set(msg, size, 0, "%s: %s: %s", s->path, what, error ? error : sqlite3_errstr(rc));
  sqlite3_free(error);
  return st;
}

/* Reads the single integer that `sql` (a one-off query) returns. */
static store_status query_int(store *s, const char *sql, int64_t *value, char *msg, size_t size) {
  sqlite3_stmt *st = NULL;
  int rc = sqlite3_prepare_v2(s->db, sql, -1, &st, NULL);
  if (rc != SQLITE_OK) return sql_fail(s, rc, "read the database header", msg, size);
  rc = sqlite3_step(st);
  store_status status = STORE_OK;
  if (rc == SQLITE_ROW)
    *value = sqlite3_column_int64(st, 0);
  else
    status = sql_fail(s, rc, "read the database header", msg, size);
  (void)sqlite3_finalize(st); /* repeats the step's code, handled above */
  return status;
}

/* Sets *id to the scenario id of `key` and *found. */
static store_status scenario_id(store *s, const char *key, int64_t *id, bool *found, char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_SCENARIO_ID, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, key);
  int rc = b.rc == SQLITE_OK ? sqlite3_step(st) : b.rc;
  *found = rc == SQLITE_ROW;
  if (rc == SQLITE_ROW)
    *id = sqlite3_column_int64(st, 0);
  else if (rc != SQLITE_DONE)
    status = sql_fail(s, rc, "look up scenario", msg, size);
  release_statement(st);
  return status;
}

/* ---- opening and closing ---------------------------------------------------------------------- */

void store_options_default(store_options *options) {
  *options = (store_options){.read_only = false, .busy_timeout_ms = 5000};
}

/* The header fields that say what a database holds. */
typedef struct {
  int64_t user_version, application_id, objects;
} db_header;

static store_status read_header(store *s, db_header *h, char *msg, size_t size) {
  store_status st = query_int(s, "PRAGMA user_version", &h->user_version, msg, size);
  if (st == STORE_OK) st = query_int(s, "PRAGMA application_id", &h->application_id, msg, size);
  if (st == STORE_OK) st = query_int(s, "SELECT count(*) FROM sqlite_master", &h->objects, msg, size);
  return st;
}

/* Checks that an existing database is a results store of our version. */
static store_status check_header(store *s, const db_header *h, char *msg, size_t size) {
  if (h->application_id != STORE_APPLICATION_ID) {
    err_set(msg, size, 0, "%s: an SQLite database, but not a pfmd-explorer results store (application_id %lld)",
            s->path, (long long)h->application_id);
    return STORE_ERR_NOT_STORE;
  }
  if (h->user_version != STORE_SCHEMA_VERSION) {
    err_set(msg, size, 0,
            "%s: results store of schema version %lld, this program reads version %d%s; use the matching "
            "pfmd-explorer, or another output folder",
            s->path, (long long)h->user_version, STORE_SCHEMA_VERSION,
            h->user_version > STORE_SCHEMA_VERSION ? " (written by a newer program)" : " (unknown version)");
    return STORE_ERR_VERSION;
  }
  for (size_t i = 0; i < sizeof TABLES / sizeof TABLES[0]; i++) {
    char sql[160];
    int64_t n = 0;
    snprintf(sql, sizeof sql, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = '%s'",
             TABLES[i]);
    store_status st = query_int(s, sql, &n, msg, size);
    if (st != STORE_OK) return st;
    if (n != 1) {
      err_set(msg, size, 0, "%s: damaged results store: table %s is missing", s->path, TABLES[i]);
      return STORE_ERR_CORRUPT;
    }
  }
  return STORE_OK;
}

/* Creates the schema in a new database, unless another process did it first. */
static store_status create_schema(store *s, char *msg, size_t size) {
  store_status st = exec_sql(s, "BEGIN IMMEDIATE", "start creating the schema", msg, size);
  if (st != STORE_OK) return st;
  db_header h;
  st = read_header(s, &h, msg, size);
  if (st == STORE_OK && (h.objects != 0 || h.user_version != 0 || h.application_id != 0)) {
    st = check_header(s, &h, msg, size); /* created meanwhile by another process */
    if (st == STORE_OK) return exec_sql(s, "COMMIT", "finish opening", msg, size);
  } else if (st == STORE_OK) {
    char pragmas[128];
    snprintf(pragmas, sizeof pragmas, "PRAGMA user_version = %d; PRAGMA application_id = %d;",
             STORE_SCHEMA_VERSION, STORE_APPLICATION_ID);
    st = exec_sql(s, SCHEMA_SQL, "create the schema", msg, size);
    if (st == STORE_OK) st = exec_sql(s, pragmas, "set the schema version", msg, size);
    if (st == STORE_OK) st = exec_sql(s, "COMMIT", "commit the schema", msg, size);
    if (st == STORE_OK) return STORE_OK;
  }
  if (!sqlite3_get_autocommit(s->db)) {
    char ignored[8]; /* the first error is the one reported */
    (void)exec_sql(s, "ROLLBACK", "roll back", ignored, sizeof ignored);
  }
  return st;
}

/* Sets the connection's pragmas for writing: WAL, synchronous=NORMAL. A file system that cannot hold a
 * WAL keeps its rollback journal: still correct, only less concurrent. */
static store_status set_write_pragmas(store *s, char *msg, size_t size) {
  store_status st = exec_sql(s, "PRAGMA journal_mode = WAL", "set WAL journal mode", msg, size);
  if (st == STORE_OK) st = exec_sql(s, "PRAGMA synchronous = NORMAL", "set synchronous mode", msg, size);
  return st;
}

store_status store_open_options(const char *path, const store_options *options, store **out, char *msg,
                                size_t size) {
  if (out) *out = NULL;
  if (!path || !*path || !out) return invalid(NULL, "store_open: no path or no result pointer", msg, size);
  store_options opt;
  if (options)
    opt = *options;
  else
    store_options_default(&opt);
  if (opt.busy_timeout_ms < 0) return invalid(NULL, "store_open: negative busy timeout", msg, size);
  if (sqlite3_libversion_number() < STORE_MIN_SQLITE) {
    err_set(msg, size, 0, "%s: SQLite %s is too old: the results store needs 3.24 or newer", path,
            sqlite3_libversion());
    return STORE_ERR_SQL;
  }
  store *s = calloc(1, sizeof *s);
  if (!s || !(s->path = strdup(path))) {
    free(s);
    err_set(msg, size, 0, "%s: out of memory", path);
    return STORE_ERR_NOMEM;
  }
  s->read_only = opt.read_only;
  int flags = opt.read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  int rc = sqlite3_open_v2(path, &s->db, flags, NULL);
  store_status st = STORE_OK;
  if (rc != SQLITE_OK) {
    if (!s->db) {
      err_set(msg, size, 0, "%s: out of memory", path);
      st = STORE_ERR_NOMEM;
    } else {
      int err = sqlite3_system_errno(s->db);
      err_set(msg, size, 0, "cannot open %s: %s%s%s", path, sqlite3_errmsg(s->db), err ? ": " : "",
              err ? strerror(err) : "");
      st = status_of(rc) == STORE_ERR_NOMEM ? STORE_ERR_NOMEM : STORE_ERR_OPEN;
    }
  }
  if (st == STORE_OK && (rc = sqlite3_extended_result_codes(s->db, 1)) != SQLITE_OK)
    st = sql_fail(s, rc, "enable extended result codes", msg, size);
  if (st == STORE_OK && (rc = sqlite3_busy_timeout(s->db, opt.busy_timeout_ms)) != SQLITE_OK)
    st = sql_fail(s, rc, "set busy timeout", msg, size);
  db_header h = {0};
  if (st == STORE_OK) st = read_header(s, &h, msg, size);
  if (st == STORE_ERR_NOT_STORE)
    err_set(msg, size, 0, "%s: not an SQLite database (so not a results store)", path);
  bool fresh = st == STORE_OK && h.objects == 0 && h.user_version == 0 && h.application_id == 0;
  if (st == STORE_OK && fresh && opt.read_only) {
    err_set(msg, size, 0, "%s: empty database: no results stored", path);
    st = STORE_ERR_NOT_STORE;
  }
  /* refuse a foreign or newer database before changing anything in it (even its journal mode) */
  if (st == STORE_OK && !fresh) st = check_header(s, &h, msg, size);
  if (st == STORE_OK) st = exec_sql(s, "PRAGMA foreign_keys = ON", "enable foreign keys", msg, size);
  if (st == STORE_OK && !opt.read_only) st = set_write_pragmas(s, msg, size);
  if (st == STORE_OK && fresh) st = create_schema(s, msg, size);
  if (st != STORE_OK) {
    char ignored[8]; /* the first error is the one reported */
    (void)store_close(s, ignored, sizeof ignored);
    return st;
  }
  *out = s;
  return STORE_OK;
}

store_status store_open(const char *path, store **out, char *msg, size_t size) {
  return store_open_options(path, NULL, out, msg, size);
}

store_status store_open_readonly(const char *path, store **out, char *msg, size_t size) {
  store_options opt;
  store_options_default(&opt);
  opt.read_only = true;
  return store_open_options(path, &opt, out, msg, size);
}

store_status store_close(store *s, char *msg, size_t size) {
  if (!s) return STORE_OK;
  store_status st = STORE_OK;
  if (s->db && !sqlite3_get_autocommit(s->db)) st = exec_sql(s, "ROLLBACK", "roll back on close", msg, size);
  for (int i = 0; i < SQL_STATEMENT_COUNT; i++)
    if (s->stmt[i]) (void)sqlite3_finalize(s->stmt[i]); /* returns the last step's code, handled then */
  /* Leave a self-contained file: back to a rollback journal, so that results.sqlite alone holds every
   * result and read-only openers (sqlite3, `chart`) leave no -wal/-shm beside it. Best effort: while
   * another connection reads, the file stays in WAL mode, which is just as correct. */
  if (s->db && !s->read_only && st == STORE_OK)
    (void)sqlite3_exec(s->db, "PRAGMA journal_mode = DELETE", NULL, NULL, NULL);
  if (s->db) {
    int rc = sqlite3_close(s->db);
    if (rc != SQLITE_OK) {
      if (st == STORE_OK) st = sql_fail(s, rc, "close", msg, size);
      (void)sqlite3_close_v2(s->db); /* frees the connection as soon as it can */
    }
  }
  free(s->path);
  free(s);
  return st;
}

/* ---- transactions ----------------------------------------------------------------------------- */

bool store_in_transaction(const store *s) { return s && s->db && !sqlite3_get_autocommit(s->db); }

/* Runs one of the cached transaction statements. */
static store_status run_simple(store *s, int id, const char *what, char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = statement(s, id, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  return run_write(s, &b, what, msg, size);
}

store_status store_begin(store *s, char *msg, size_t size) {
  if (!s) return invalid(NULL, "store_begin: no store", msg, size);
  if (store_in_transaction(s)) return invalid(s, "begin: a transaction is already open", msg, size);
  if (s->read_only) {
    err_set(msg, size, 0, "%s: begin a transaction: the store is open read-only", s->path);
    return STORE_ERR_READONLY;
  }
  return run_simple(s, SQL_BEGIN, "begin a transaction", msg, size);
}

store_status store_commit(store *s, char *msg, size_t size) {
  if (!s) return invalid(NULL, "store_commit: no store", msg, size);
  if (!store_in_transaction(s)) return invalid(s, "commit: no transaction is open", msg, size);
  return run_simple(s, SQL_COMMIT, "commit", msg, size);
}

store_status store_rollback(store *s, char *msg, size_t size) {
  if (!s) return invalid(NULL, "store_rollback: no store", msg, size);
  if (!store_in_transaction(s)) return STORE_OK;
  return run_simple(s, SQL_ROLLBACK, "roll back", msg, size);
}

/* ---- runs --------------------------------------------------------------------------------------- */

store_status store_run_start(store *s, const store_run_info *info, int64_t *run_id, char *msg, size_t size) {
  if (!s || !info || !info->study_name || !info->study_path || !info->study_hash || !info->program_version)
    return invalid(s, "run start: missing run information", msg, size);
  if (info->threads < 1) return invalid(s, "run start: threads must be >= 1", msg, size);
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_RUN_START, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  /* empty strings are stored as such (the columns are NOT NULL) */
  if (b.rc == SQLITE_OK) b.rc = sqlite3_bind_text(st, 1, info->study_name, -1, SQLITE_TRANSIENT);
  if (b.rc == SQLITE_OK) b.rc = sqlite3_bind_text(st, 2, info->study_path, -1, SQLITE_TRANSIENT);
  if (b.rc == SQLITE_OK) b.rc = sqlite3_bind_text(st, 3, info->study_hash, -1, SQLITE_TRANSIENT);
  if (b.rc == SQLITE_OK) b.rc = sqlite3_bind_text(st, 4, info->program_version, -1, SQLITE_TRANSIENT);
  bind_int(&b, 5, info->threads);
  status = run_write(s, &b, "record the run start", msg, size);
  if (status != STORE_OK) return status;
  s->run_id = (int64_t)sqlite3_last_insert_rowid(s->db);
  if (run_id) *run_id = s->run_id;
  return STORE_OK;
}

store_status store_run_finish(store *s, int64_t run_id, store_run_status status_value, char *msg,
                              size_t size) {
  const char *name = store_run_status_name(status_value);
  if (!s || !name) return invalid(s, "run finish: unknown run status", msg, size);
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_RUN_FINISH, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_int(&b, 1, run_id);
  bind_text(&b, 2, name);
  status = run_write(s, &b, "record the run end", msg, size);
  if (status != STORE_OK) return status;
  if (sqlite3_changes(s->db) == 0) {
    err_set(msg, size, 0, "%s: run finish: no run %lld", s->path, (long long)run_id);
    return STORE_ERR_NOT_FOUND;
  }
  if (s->run_id == run_id) s->run_id = 0;
  return STORE_OK;
}

store_status store_last_run(store *s, store_run_row *row, bool *found, char *msg, size_t size) {
  if (!s || !row || !found) return invalid(s, "last run: missing argument", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_RUN_LAST, &st, msg, size);
  if (status != STORE_OK) return status;
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    store_run_row r = {0};
    r.id = sqlite3_column_int64(st, 0);
    bool ok = column_text(s, st, 1, r.study_name, sizeof r.study_name) &&
              column_text(s, st, 2, r.study_path, sizeof r.study_path) &&
              column_text(s, st, 3, r.study_hash, sizeof r.study_hash) &&
              column_text(s, st, 4, r.program_version, sizeof r.program_version) &&
              column_text(s, st, 5, r.started_utc, sizeof r.started_utc) &&
              column_text(s, st, 6, r.finished_utc, sizeof r.finished_utc);
    r.threads = sqlite3_column_int(st, 7);
    char name[32] = "";
    ok = ok && column_text(s, st, 8, name, sizeof name);
    bool known = false;
    for (unsigned i = 0; i < RUN_STATUS_COUNT; i++)
      if (strcmp(name, RUN_STATUS_NAMES[i]) == 0) r.status = (store_run_status)i, known = true;
    if (!ok) {
      err_set(msg, size, 0, "%s: last run: out of memory", s->path);
      status = STORE_ERR_NOMEM;
    } else if (!known) {
      err_set(msg, size, 0, "%s: last run: unknown status '%s'", s->path, name);
      status = STORE_ERR_CORRUPT;
    } else {
      *row = r;
      *found = true;
    }
  } else if (rc != SQLITE_DONE) {
    status = sql_fail(s, rc, "read the last run", msg, size);
  }
  release_statement(st);
  return status;
}

/* ---- inserts ------------------------------------------------------------------------------------ */

static bool text_given(const char *t) { return t && *t; }

store_status store_insert_scenario(store *s, const store_scenario_row *row, bool *existed, char *msg,
                                   size_t size) {
  if (existed) *existed = false;
  if (!s || !row) return invalid(s, "insert scenario: no store or no row", msg, size);
  if (!text_given(row->key) || !text_given(row->config_key) || !text_given(row->robot) ||
      !text_given(row->device))
    return invalid(s, "insert scenario: key, config_key, robot and device must not be empty", msg, size);
  if (!isfinite(row->payload_kg) || !isfinite(row->free_mass_kg) || !isfinite(row->speed_mm_s)) {
    err_set(msg, size, 0, "%s: insert scenario %s: payload, free mass and speed must be finite", s->path, row->key);
    return STORE_ERR_INVALID;
  }
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_SCENARIO_INSERT, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, row->key);
  bind_text(&b, 2, row->config_key);
  bind_text(&b, 3, row->robot);
  bind_real(&b, 4, row->payload_kg);
  bind_text(&b, 5, row->device);
  bind_int(&b, 6, row->body_area);
  bind_real(&b, 7, row->free_mass_kg);
  bind_real(&b, 8, row->speed_mm_s);
  status = run_write(s, &b, "insert scenario", msg, size);
  if (status == STORE_OK && existed) *existed = sqlite3_changes(s->db) == 0;
  return status;
}

/* Reports a scenario key that is not stored. */
static store_status not_found(store *s, const char *what, const char *key, char *msg, size_t size) {
  err_set(msg, size, 0, "%s: %s: no scenario %s", s->path, what, key);
  return STORE_ERR_NOT_FOUND;
}

store_status store_insert_impact(store *s, const char *key, const store_impact_row *row, bool *existed,
                                 char *msg, size_t size) {
  if (existed) *existed = false;
  if (!s || !text_given(key) || !row) return invalid(s, "insert impact: missing key or row", msg, size);
  if (!memchr(row->warnings, '\0', sizeof row->warnings))
    return invalid(s, "insert impact: warnings text is not terminated", msg, size);
  int64_t id = 0;
  bool found = false;
  store_status status = scenario_id(s, key, &id, &found, msg, size);
  if (status != STORE_OK) return status;
  if (!found) return not_found(s, "insert impact", key, msg, size);
  sqlite3_stmt *st;
  if ((status = statement(s, SQL_IMPACT_INSERT, &st, msg, size)) != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_int(&b, 1, id);
  bind_run(&b, 2, s->run_id);
  bind_real(&b, 3, row->peak_force_N);
  bind_real(&b, 4, row->peak_time_s);
  bind_real(&b, 5, row->contact_start_s);
  bind_real(&b, 6, row->momentum_Ns);
  bind_real(&b, 7, row->momentum_triangle_Ns);
  bind_real(&b, 8, row->contact_duration_s);
  bind_real(&b, 9, row->energy_error);
  bind_real(&b, 10, row->sampled_peak_force_N);
  if (b.rc == SQLITE_OK) b.rc = sqlite3_bind_text(st, 11, row->warnings, -1, SQLITE_TRANSIENT);
  bind_real(&b, 12, row->dt_s);
  bind_int(&b, 13, row->steps);
  status = run_write(s, &b, "insert impact", msg, size);
  if (status == STORE_OK && existed) *existed = sqlite3_changes(s->db) == 0;
  return status;
}

store_status store_insert_conversion(store *s, const char *free_key, const char *fixed_key,
                                     const store_conversion_row *row, bool *existed, char *msg, size_t size) {
  if (existed) *existed = false;
  if (!s || !text_given(free_key) || !text_given(fixed_key) || !row)
    return invalid(s, "insert conversion: missing key or row", msg, size);
  int64_t free_id = 0, fixed_id = 0;
  bool found = false;
  store_status status = scenario_id(s, free_key, &free_id, &found, msg, size);
  if (status != STORE_OK) return status;
  if (!found) return not_found(s, "insert conversion", free_key, msg, size);
  if ((status = scenario_id(s, fixed_key, &fixed_id, &found, msg, size)) != STORE_OK) return status;
  if (!found) return not_found(s, "insert conversion", fixed_key, msg, size);
  sqlite3_stmt *st;
  if ((status = statement(s, SQL_CONVERSION_INSERT, &st, msg, size)) != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_int(&b, 1, free_id);
  bind_int(&b, 2, fixed_id);
  bind_run(&b, 3, s->run_id);
  bind_real(&b, 4, row->apparent_mass_kg);
  bind_real(&b, 5, row->apparent_mass_triangle_kg);
  bind_real(&b, 6, row->factor);
  bind_real(&b, 7, row->factor_triangle);
  bind_real(&b, 8, row->converted_force_N);
  bind_real(&b, 9, row->converted_force_triangle_N);
  bind_real(&b, 10, row->free_force_N);
  bind_real(&b, 11, row->dx_rel);
  bind_real(&b, 12, row->dx_abs_N);
  bind_real(&b, 13, row->dx_rel_triangle);
  bind_real(&b, 14, row->dx_abs_triangle_N);
  status = run_write(s, &b, "insert conversion", msg, size);
  if (status == STORE_OK && existed) *existed = sqlite3_changes(s->db) == 0;
  return status;
}

/* Sets *yes to whether a one-row query with parameters (text ?1, optional text ?2) returns a row. */
static store_status exists_query(store *s, int id, const char *p1, const char *p2, bool *yes, const char *what,
                                 char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = statement(s, id, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, p1);
  if (p2) bind_text(&b, 2, p2);
  int rc = b.rc == SQLITE_OK ? sqlite3_step(st) : b.rc;
  *yes = rc == SQLITE_ROW;
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) status = sql_fail(s, rc, what, msg, size);
  release_statement(st);
  return status;
}

store_status store_put_speed(store *s, const store_speed_row *row, bool *existed, char *msg, size_t size) {
  if (existed) *existed = false;
  if (!s || !row) return invalid(s, "put permissible speed: no store or no row", msg, size);
  const char *method = store_method_name(row->method);
  if (!method) return invalid(s, "put permissible speed: unknown method", msg, size);
  if (!text_given(row->config_key) || !text_given(row->robot) || !text_given(row->device))
    return invalid(s, "put permissible speed: config_key, robot and device must not be empty", msg, size);
  if (!isfinite(row->payload_kg) || !isfinite(row->free_mass_kg))
    return invalid(s, "put permissible speed: payload and free mass must be finite", msg, size);
  bool was = false;
  store_status status =
      exists_query(s, SQL_SPEED_EXISTS, row->config_key, method, &was, "look up permissible speed", msg, size);
  if (status != STORE_OK) return status;
  sqlite3_stmt *st;
  if ((status = statement(s, SQL_SPEED_UPSERT, &st, msg, size)) != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, row->config_key);
  bind_text(&b, 2, row->robot);
  bind_real(&b, 3, row->payload_kg);
  bind_text(&b, 4, row->device);
  bind_int(&b, 5, row->body_area);
  bind_real(&b, 6, row->free_mass_kg);
  bind_text(&b, 7, method);
  bind_real(&b, 8, row->permissible_speed_mm_s);
  bind_text(&b, 9, row->note); /* NULL or "" -> NULL */
  bind_run(&b, 10, s->run_id);
  status = run_write(s, &b, "store permissible speed", msg, size);
  if (status == STORE_OK && existed) *existed = was;
  return status;
}

/* ---- reads -------------------------------------------------------------------------------------- */

store_status store_has_impact(store *s, const char *key, bool *yes, char *msg, size_t size) {
  if (!s || !text_given(key) || !yes) return invalid(s, "has impact: missing argument", msg, size);
  return exists_query(s, SQL_IMPACT_HAS, key, NULL, yes, "look up impact", msg, size);
}

store_status store_get_impact(store *s, const char *key, store_impact_row *row, bool *found, char *msg,
                              size_t size) {
  if (!s || !text_given(key) || !row || !found) return invalid(s, "get impact: missing argument", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_IMPACT_GET, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, key);
  int rc = b.rc == SQLITE_OK ? sqlite3_step(st) : b.rc;
  if (rc == SQLITE_ROW) {
    store_impact_row r = {0};
    r.peak_force_N = column_real(st, 0);
    r.peak_time_s = column_real(st, 1);
    r.contact_start_s = column_real(st, 2);
    r.momentum_Ns = column_real(st, 3);
    r.momentum_triangle_Ns = column_real(st, 4);
    r.contact_duration_s = column_real(st, 5);
    r.energy_error = column_real(st, 6);
    r.sampled_peak_force_N = column_real(st, 7);
    bool ok = column_text(s, st, 8, r.warnings, sizeof r.warnings);
    r.dt_s = column_real(st, 9);
    r.steps = sqlite3_column_int64(st, 10);
    if (ok) {
      *row = r;
      *found = true;
    } else {
      err_set(msg, size, 0, "%s: get impact: out of memory", s->path);
      status = STORE_ERR_NOMEM;
    }
  } else if (rc != SQLITE_DONE) {
    status = sql_fail(s, rc, "read impact", msg, size);
  }
  release_statement(st);
  return status;
}

store_status store_get_conversion(store *s, const char *free_key, store_conversion_row *row, char *fixed_key,
                                  size_t fixed_key_size, bool *found, char *msg, size_t size) {
  if (!s || !text_given(free_key) || !row || !found)
    return invalid(s, "get conversion: missing argument", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_CONVERSION_GET, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, free_key);
  int rc = b.rc == SQLITE_OK ? sqlite3_step(st) : b.rc;
  if (rc == SQLITE_ROW) {
    store_conversion_row r;
    r.apparent_mass_kg = column_real(st, 0);
    r.apparent_mass_triangle_kg = column_real(st, 1);
    r.factor = column_real(st, 2);
    r.factor_triangle = column_real(st, 3);
    r.converted_force_N = column_real(st, 4);
    r.converted_force_triangle_N = column_real(st, 5);
    r.free_force_N = column_real(st, 6);
    r.dx_rel = column_real(st, 7);
    r.dx_abs_N = column_real(st, 8);
    r.dx_rel_triangle = column_real(st, 9);
    r.dx_abs_triangle_N = column_real(st, 10);
    if (column_text(s, st, 11, fixed_key, fixed_key_size)) {
      *row = r;
      *found = true;
    } else {
      err_set(msg, size, 0, "%s: get conversion: out of memory", s->path);
      status = STORE_ERR_NOMEM;
    }
  } else if (rc != SQLITE_DONE) {
    status = sql_fail(s, rc, "read conversion", msg, size);
  }
  release_statement(st);
  return status;
}

store_status store_get_speed(store *s, const char *config_key, store_method method, double *speed_mm_s,
                             char *note, size_t note_size, bool *found, char *msg, size_t size) {
  const char *name = store_method_name(method);
  if (!s || !text_given(config_key) || !name || !speed_mm_s || !found)
    return invalid(s, "get permissible speed: missing argument or unknown method", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_SPEED_GET, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, config_key);
  bind_text(&b, 2, name);
  int rc = b.rc == SQLITE_OK ? sqlite3_step(st) : b.rc;
  if (rc == SQLITE_ROW) {
    if (column_text(s, st, 1, note, note_size)) {
      *speed_mm_s = column_real(st, 0);
      *found = true;
    } else {
      err_set(msg, size, 0, "%s: get permissible speed: out of memory", s->path);
      status = STORE_ERR_NOMEM;
    }
  } else if (rc != SQLITE_DONE) {
    status = sql_fail(s, rc, "read permissible speed", msg, size);
  }
  release_statement(st);
  return status;
}

/* ---- done keys ---------------------------------------------------------------------------------- */

static int compare_keys(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

store_status store_load_done_keys(store *s, store_key_set *set, char *msg, size_t size) {
  if (!s || !set) return invalid(s, "load done keys: missing argument", msg, size);
  *set = (store_key_set){0};
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_DONE_KEYS, &st, msg, size);
  if (status != STORE_OK) return status;
  /* keys are gathered into one block; offsets become pointers once the block stops moving */
  char *block = NULL;
  size_t used = 0, capacity = 0, count = 0, offsets_capacity = 0;
  size_t *offsets = NULL;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    const char *key = (const char *)sqlite3_column_text(st, 0);
    if (!key) {
      rc = SQLITE_NOMEM; /* key is NOT NULL: only a failed conversion gives NULL */
      break;
    }
    size_t n = (size_t)sqlite3_column_bytes(st, 0) + 1;
    if (used + n > capacity) {
      size_t c = capacity ? capacity : 4096;
      while (c < used + n) c *= 2;
      char *grown = realloc(block, c);
      if (!grown) {
        rc = SQLITE_NOMEM;
        break;
      }
      block = grown, capacity = c;
    }
    if (count == offsets_capacity) {
      size_t c = offsets_capacity ? 2 * offsets_capacity : 256;
      size_t *grown = realloc(offsets, c * sizeof *offsets);
      if (!grown) {
        rc = SQLITE_NOMEM;
        break;
      }
      offsets = grown, offsets_capacity = c;
    }
    memcpy(block + used, key, n);
    offsets[count++] = used;
    used += n;
  }
  char **keys = NULL;
  if (rc == SQLITE_DONE && count > 0) {
    keys = malloc(count * sizeof *keys);
    if (!keys) rc = SQLITE_NOMEM;
  }
  if (rc != SQLITE_DONE) {
    if (rc == SQLITE_NOMEM) {
      err_set(msg, size, 0, "%s: load done keys: out of memory", s->path);
      status = STORE_ERR_NOMEM;
    } else {
      status = sql_fail(s, rc, "load done keys", msg, size);
    }
    release_statement(st);
    free(block);
    free(offsets);
    return status;
  }
  release_statement(st);
  bool sorted = true;
  for (size_t i = 0; i < count; i++) {
    keys[i] = block + offsets[i];
    if (i > 0 && strcmp(keys[i - 1], keys[i]) > 0) sorted = false;
  }
  free(offsets);
  if (!sorted) qsort(keys, count, sizeof *keys, compare_keys); /* SQLite's BINARY order is strcmp's */
  *set = (store_key_set){.keys = keys, .count = count, .block = block};
  return STORE_OK;
}

bool store_key_set_contains(const store_key_set *set, const char *key) {
  if (!set || !key || set->count == 0) return false;
  return bsearch(&key, set->keys, set->count, sizeof *set->keys, compare_keys) != NULL;
}

void store_key_set_free(store_key_set *set) {
  if (!set) return;
  free(set->keys);
  free(set->block);
  *set = (store_key_set){0};
}

/* ---- counts and reset --------------------------------------------------------------------------- */

store_status store_count(store *s, store_counts *counts, char *msg, size_t size) {
  if (!s || !counts) return invalid(s, "count: missing argument", msg, size);
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_COUNTS, &st, msg, size);
  if (status != STORE_OK) return status;
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    counts->runs = sqlite3_column_int64(st, 0);
    counts->scenarios = sqlite3_column_int64(st, 1);
    counts->impacts = sqlite3_column_int64(st, 2);
    counts->conversions = sqlite3_column_int64(st, 3);
    counts->permissible_speeds = sqlite3_column_int64(st, 4);
  } else {
    status = sql_fail(s, rc, "count rows", msg, size);
  }
  release_statement(st);
  return status;
}

store_status store_reset(store *s, char *msg, size_t size) {
  if (!s) return invalid(NULL, "store_reset: no store", msg, size);
  if (store_in_transaction(s)) return invalid(s, "reset: not allowed inside a transaction", msg, size);
  store_status status = store_begin(s, msg, size);
  if (status != STORE_OK) return status;
  status = exec_sql(s,
                    "DELETE FROM conversions; DELETE FROM impacts; DELETE FROM permissible_speeds; "
                    "DELETE FROM scenarios; DELETE FROM runs;",
                    "delete all rows", msg, size);
  if (status == STORE_OK) status = store_commit(s, msg, size);
  if (status != STORE_OK) {
    char ignored[8]; /* the first error is the one reported */
    (void)store_rollback(s, ignored, sizeof ignored);
    return status;
  }
  s->run_id = 0;
  return STORE_OK;
}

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

/* Exports the rows of statement `id` to `path` through an outfile. */
static store_status export_csv(store *s, int id, const char *path, const char *what, char *msg, size_t size) {
  if (!s || !text_given(path)) return invalid(s, "export: no store or no path", msg, size);
  sqlite3_stmt *st;
  store_status status = statement(s, id, &st, msg, size);
  if (status != STORE_OK) return status;
  locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
  if (c_locale == (locale_t)0) {
    err_set(msg, size, 0, "cannot write %s: no C locale: %s", path, strerror(errno));
    return STORE_ERR_NOMEM;
  }
  outfile out;
  if (outfile_open(&out, path, msg, size) != 0) {
    freelocale(c_locale);
    return STORE_ERR_IO;
  }
  errno = 0;
  locale_t previous = uselocale(c_locale);
  export_result r = write_query_csv(out.fp, st);
  uselocale(previous);
  freelocale(c_locale);
  if (r.sql_rc != SQLITE_DONE) {
    if (r.sql_rc == SQLITE_NOMEM) {
      err_set(msg, size, 0, "%s: %s: out of memory", s->path, what);
      status = STORE_ERR_NOMEM;
    } else {
      status = sql_fail(s, r.sql_rc, what, msg, size);
    }
  } else if (r.write_err) {
    err_set(msg, size, 0, "cannot write %s: %s", path, strerror(r.write_err));
    status = STORE_ERR_IO;
  }
  release_statement(st);
  if (status != STORE_OK) {
    outfile_abort(&out);
    return status;
  }
  return outfile_commit(&out, msg, size) == 0 ? STORE_OK : STORE_ERR_IO;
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

static void add_errors(error_sums *e, sqlite3_stmt *st, int rel_column, int abs_column) {
  if (sqlite3_column_type(st, rel_column) == SQLITE_NULL || sqlite3_column_type(st, abs_column) == SQLITE_NULL)
    return;
  double rel = sqlite3_column_double(st, rel_column), abs = sqlite3_column_double(st, abs_column);
  e->count++;
  e->sum_rel += rel;
  e->sum_abs += abs;
  if (abs >= 0) e->conservative++;
}

static store_error_summary finish_errors(const error_sums *e) {
  if (e->count == 0) return (store_error_summary){0, NAN, NAN, NAN};
  double n = (double)e->count;
  return (store_error_summary){e->count, e->sum_rel / n, e->sum_abs / n, (double)e->conservative / n};
}

store_status store_summary_compute(store *s, const store_summary_filter *filter, store_summary *summary,
                                   char *msg, size_t size) {
  if (!s || !summary) return invalid(s, "summary: missing argument", msg, size);
  store_summary_filter f = filter ? *filter : (store_summary_filter){0};
  sqlite3_stmt *st;
  store_status status = statement(s, SQL_SUMMARY, &st, msg, size);
  if (status != STORE_OK) return status;
  binder b = {st, SQLITE_OK};
  bind_text(&b, 1, f.robot);
  bind_text(&b, 2, f.device);
  bind_int(&b, 3, f.body_area);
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
    status = sql_fail(s, rc, "compute summary", msg, size);
  release_statement(st);
  return status;
}
