/* explorer/store/store_schema.c: the schema of a store and its version checks, transactions, row counts
 * and reset (store.h describes the schema; store_open.c opens and closes). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The schema of version 2 (store.h describes it). Created in one transaction with the version. Its
 * text is part of every store written (sqlite_master keeps it), so the method names of the CHECK are
 * written out, as method.c's table has them: a new method is a new schema version. */
static const char SCHEMA_SQL[] =
    "CREATE TABLE runs (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  study_name TEXT NOT NULL,\n"
    "  study_path TEXT NOT NULL,\n"
    "  study_hash TEXT NOT NULL,\n"
    "  cases_dir TEXT NOT NULL,\n"
    "  cases_hash TEXT NOT NULL,\n"
    "  program_version TEXT NOT NULL,\n"
    "  command_line TEXT NOT NULL,\n"
    "  physics_version INTEGER NOT NULL CHECK (physics_version >= 1),\n"
    "  started_utc TEXT NOT NULL,\n"
    "  finished_utc TEXT,\n"
    "  threads INTEGER NOT NULL CHECK (threads >= 1),\n"
    "  status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'interrupted', 'failed'))\n"
    ");\n"
    "CREATE TABLE configurations (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  key TEXT NOT NULL UNIQUE,\n"
    "  label TEXT NOT NULL,\n"
    "  robot TEXT NOT NULL,\n"
    "  payload_kg REAL NOT NULL,\n"
    "  device TEXT NOT NULL,\n"
    "  body_area INTEGER NOT NULL,\n"
    "  free_mass_kg REAL NOT NULL\n"
    ");\n"
    "CREATE TABLE configuration_parameters (\n"
    "  configuration_id INTEGER NOT NULL REFERENCES configurations (id) ON DELETE CASCADE,\n"
    "  position INTEGER NOT NULL,\n"
    "  name TEXT NOT NULL,\n"
    "  value REAL,\n"
    "  text TEXT,\n"
    "  PRIMARY KEY (configuration_id, position),\n"
    "  UNIQUE (configuration_id, name)\n"
    ") WITHOUT ROWID;\n"
    "CREATE TABLE scenarios (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  key TEXT NOT NULL UNIQUE,\n"
    "  configuration_id INTEGER NOT NULL REFERENCES configurations (id) ON DELETE CASCADE,\n"
    "  speed_mm_s REAL NOT NULL\n"
    ");\n"
    "CREATE INDEX scenarios_by_configuration ON scenarios (configuration_id);\n"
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
    "  speeds_key TEXT NOT NULL,\n"
    "  configuration_id INTEGER NOT NULL REFERENCES configurations (id) ON DELETE CASCADE,\n"
    "  method TEXT NOT NULL CHECK (method IN ('fixed', 'free', 'converted', 'converted_triangle',\n"
    "                                         'iso_annex_a')),\n"
    "  permissible_speed_mm_s REAL,\n"
    "  extrapolated INTEGER CHECK (extrapolated IN (0, 1)),\n"
    "  note TEXT,\n"
    "  force_limit_N REAL,\n"
    "  speed_from_mm_s REAL,\n"
    "  speed_to_mm_s REAL,\n"
    "  speed_step_mm_s REAL,\n"
    "  run_id INTEGER REFERENCES runs (id) ON DELETE SET NULL,\n"
    "  UNIQUE (speeds_key, method)\n"
    ");\n"
    "CREATE INDEX permissible_speeds_by_configuration ON permissible_speeds (configuration_id);\n"
    "CREATE TABLE run_scenarios (\n"
    "  run_id INTEGER NOT NULL REFERENCES runs (id) ON DELETE CASCADE,\n"
    "  scenario_id INTEGER NOT NULL REFERENCES scenarios (id) ON DELETE CASCADE,\n"
    "  PRIMARY KEY (run_id, scenario_id)\n"
    ") WITHOUT ROWID;\n"
    "CREATE INDEX run_scenarios_by_scenario ON run_scenarios (scenario_id);\n"
    "CREATE TABLE run_speeds (\n"
    "  run_id INTEGER NOT NULL REFERENCES runs (id) ON DELETE CASCADE,\n"
    "  speeds_key TEXT NOT NULL,\n"
    "  method TEXT NOT NULL,\n"
    "  PRIMARY KEY (run_id, speeds_key, method)\n"
    ") WITHOUT ROWID;\n";

static const char *const TABLES[] = {"runs",        "configurations",     "configuration_parameters",
                                     "scenarios",   "impacts",            "conversions",
                                     "permissible_speeds", "run_scenarios", "run_speeds"};

/* ---- version checks and creation ---------------------------------------------------------------- */

/* The advice of a store this program cannot read: its version against ours. */
static const char *version_advice(int64_t version) {
  if (version > STORE_SCHEMA_VERSION) return " (written by a newer pfmd-explorer): use that program, or another output folder";
  if (version >= 1)
    return " (written by an older pfmd-explorer, without the parameters its results were computed from, so "
           "they cannot be reused): start over (sweep --fresh replaces it) or use another output folder";
  return " (unknown version): use another output folder";
}

store_status store_check_header(store *s, int64_t user_version, int64_t application_id, char *msg, size_t size) {
  if (application_id != STORE_APPLICATION_ID) {
    return err_set(msg, size, STORE_ERR_NOT_STORE,
                   "%s: an SQLite database, but not a pfmd-explorer results store (application_id %lld)", s->path,
                   (long long)application_id);
  }
  if (user_version != STORE_SCHEMA_VERSION) {
    return err_set(msg, size, STORE_ERR_VERSION, "%s: results store of schema version %lld, this program reads version %d%s",
                   s->path, (long long)user_version, STORE_SCHEMA_VERSION, version_advice(user_version));
  }
  for (size_t i = 0; i < sizeof TABLES / sizeof TABLES[0]; i++) {
    char sql[160];
    int64_t n = 0;
    snprintf(sql, sizeof sql, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = '%s'",
             TABLES[i]);
    store_status st = store_query_int(s, sql, &n, msg, size);
    if (st != STORE_OK) return st;
    if (n != 1) {
      return err_set(msg, size, STORE_ERR_CORRUPT,
                     "%s: the results store is damaged (table %s is missing): start over (sweep --fresh replaces "
                     "it) or use another output folder", s->path, TABLES[i]);
    }
  }
  return STORE_OK;
}

store_status store_create_schema(store *s, char *msg, size_t size) {
  store_status st = store_exec(s, "BEGIN IMMEDIATE", "start creating the schema", msg, size);
  if (st != STORE_OK) return st;
  int64_t version = 0, id = 0, objects = 0;
  st = store_query_int(s, "PRAGMA user_version", &version, msg, size);
  if (st == STORE_OK) st = store_query_int(s, "PRAGMA application_id", &id, msg, size);
  if (st == STORE_OK) st = store_query_int(s, "SELECT count(*) FROM sqlite_master", &objects, msg, size);
  if (st == STORE_OK && (objects != 0 || version != 0 || id != 0)) {
    st = store_check_header(s, version, id, msg, size); /* created meanwhile by another process */
    if (st == STORE_OK) return store_exec(s, "COMMIT", "finish opening", msg, size);
  } else if (st == STORE_OK) {
    char pragmas[128];
    snprintf(pragmas, sizeof pragmas, "PRAGMA user_version = %d; PRAGMA application_id = %d;",
             STORE_SCHEMA_VERSION, STORE_APPLICATION_ID);
    st = store_exec(s, SCHEMA_SQL, "create the schema", msg, size);
    if (st == STORE_OK) st = store_exec(s, pragmas, "set the schema version", msg, size);
    if (st == STORE_OK) st = store_exec(s, "COMMIT", "commit the schema", msg, size);
    if (st == STORE_OK) return STORE_OK;
  }
  if (!sqlite3_get_autocommit(s->db)) {
    char ignored[8]; /* the first error is the one reported */
    (void)store_exec(s, "ROLLBACK", "roll back", ignored, sizeof ignored);
  }
  return st;
}

/* ---- transactions ----------------------------------------------------------------------------- */

bool store_in_transaction(const store *s) { return s && s->db && !sqlite3_get_autocommit(s->db); }

/* Runs one of the cached transaction statements. */
static store_status run_simple(store *s, int id, const char *what, char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = store_statement(s, id, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  return store_run_write(s, &b, what, msg, size);
}

store_status store_begin(store *s, char *msg, size_t size) {
  if (!s) return store_invalid(NULL, "store_begin: no store", msg, size);
  if (store_in_transaction(s)) return store_invalid(s, "begin: a transaction is already open", msg, size);
  if (s->read_only) {
    return err_set(msg, size, STORE_ERR_READONLY, "%s: begin a transaction: the store is open read-only", s->path);
  }
  return run_simple(s, SQL_BEGIN, "begin a transaction", msg, size);
}

store_status store_commit(store *s, char *msg, size_t size) {
  if (!s) return store_invalid(NULL, "store_commit: no store", msg, size);
  if (!store_in_transaction(s)) return store_invalid(s, "commit: no transaction is open", msg, size);
  store_status st = run_simple(s, SQL_COMMIT, "commit", msg, size);
  if (st == STORE_OK && s->wal_frames >= STORE_CHECKPOINT_FRAMES) (void)store_checkpoint(s, false);
  return st;
}

store_status store_rollback(store *s, char *msg, size_t size) {
  if (!s) return store_invalid(NULL, "store_rollback: no store", msg, size);
  if (!store_in_transaction(s)) return STORE_OK;
  return run_simple(s, SQL_ROLLBACK, "roll back", msg, size);
}

/* ---- counts and reset --------------------------------------------------------------------------- */

store_status store_count(store *s, store_counts *counts, char *msg, size_t size) {
  if (!s || !counts) return store_invalid(s, "count: missing argument", msg, size);
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_COUNTS, &st, msg, size);
  if (status != STORE_OK) return status;
  int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    counts->runs = sqlite3_column_int64(st, 0);
    counts->configurations = sqlite3_column_int64(st, 1);
    counts->scenarios = sqlite3_column_int64(st, 2);
    counts->impacts = sqlite3_column_int64(st, 3);
    counts->conversions = sqlite3_column_int64(st, 4);
    counts->permissible_speeds = sqlite3_column_int64(st, 5);
  } else {
    status = store_sql_fail(s, rc, "count rows", msg, size);
  }
  store_release_statement(st);
  return status;
}

store_status store_reset(store *s, char *msg, size_t size) {
  if (!s) return store_invalid(NULL, "store_reset: no store", msg, size);
  if (store_in_transaction(s)) return store_invalid(s, "reset: not allowed inside a transaction", msg, size);
  store_status status = store_begin(s, msg, size);
  if (status != STORE_OK) return status;
  status = store_exec(s,
                    "DELETE FROM run_scenarios; DELETE FROM run_speeds; DELETE FROM conversions; "
                    "DELETE FROM impacts; DELETE FROM permissible_speeds; DELETE FROM scenarios; "
                    "DELETE FROM configuration_parameters; DELETE FROM configurations; DELETE FROM runs;",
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
