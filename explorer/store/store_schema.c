/* explorer/store/store_schema.c: opening and closing a store, its schema and version checks,
 * transactions, row counts and reset (store.h describes the schema). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* UPSERT (ON CONFLICT ... DO NOTHING / DO UPDATE) needs 3.24. */
#define STORE_MIN_SQLITE 3024000

/* The schema of version 1 (store.h describes it). Created in one transaction with the version. Its
 * text is part of every store written (sqlite_master keeps it), so the method names of the CHECK are
 * written out, as method.c's table has them: a new method is a new schema version. */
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

/* ---- opening and closing ---------------------------------------------------------------------- */

void store_options_default(store_options *options) {
  *options = (store_options){.read_only = false, .busy_timeout_ms = 5000};
}

/* The header fields that say what a database holds. */
typedef struct {
  int64_t user_version, application_id, objects;
} db_header;

static store_status read_header(store *s, db_header *h, char *msg, size_t size) {
  store_status st = store_query_int(s, "PRAGMA user_version", &h->user_version, msg, size);
  if (st == STORE_OK) st = store_query_int(s, "PRAGMA application_id", &h->application_id, msg, size);
  if (st == STORE_OK) st = store_query_int(s, "SELECT count(*) FROM sqlite_master", &h->objects, msg, size);
  return st;
}

/* Checks that an existing database is a results store of our version. */
static store_status check_header(store *s, const db_header *h, char *msg, size_t size) {
  if (h->application_id != STORE_APPLICATION_ID) {
    return err_set(msg, size, STORE_ERR_NOT_STORE,
                   "%s: an SQLite database, but not a pfmd-explorer results store (application_id %lld)", s->path,
                   (long long)h->application_id);
  }
  if (h->user_version != STORE_SCHEMA_VERSION) {
    return err_set(msg, size, STORE_ERR_VERSION,
                   "%s: results store of schema version %lld, this program reads version %d%s; use the matching "
                   "pfmd-explorer, or another output folder",
                   s->path, (long long)h->user_version, STORE_SCHEMA_VERSION,
                   h->user_version > STORE_SCHEMA_VERSION ? " (written by a newer program)" : " (unknown version)");
  }
  for (size_t i = 0; i < sizeof TABLES / sizeof TABLES[0]; i++) {
    char sql[160];
    int64_t n = 0;
    snprintf(sql, sizeof sql, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = '%s'",
             TABLES[i]);
    store_status st = store_query_int(s, sql, &n, msg, size);
    if (st != STORE_OK) return st;
    if (n != 1) {
      return err_set(msg, size, STORE_ERR_CORRUPT, "%s: damaged results store: table %s is missing", s->path,
                     TABLES[i]);
    }
  }
  return STORE_OK;
}

/* Creates the schema in a new database, unless another process did it first. */
static store_status create_schema(store *s, char *msg, size_t size) {
  store_status st = store_exec(s, "BEGIN IMMEDIATE", "start creating the schema", msg, size);
  if (st != STORE_OK) return st;
  db_header h;
  st = read_header(s, &h, msg, size);
  if (st == STORE_OK && (h.objects != 0 || h.user_version != 0 || h.application_id != 0)) {
    st = check_header(s, &h, msg, size); /* created meanwhile by another process */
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

/* Sets the connection's pragmas for writing: WAL, synchronous=NORMAL. A file system that cannot hold a
 * WAL keeps its rollback journal: still correct, only less concurrent. */
static store_status set_write_pragmas(store *s, char *msg, size_t size) {
  store_status st = store_exec(s, "PRAGMA journal_mode = WAL", "set WAL journal mode", msg, size);
  if (st == STORE_OK) st = store_exec(s, "PRAGMA synchronous = NORMAL", "set synchronous mode", msg, size);
  return st;
}

store_status store_open_options(const char *path, const store_options *options, store **out, char *msg,
                                size_t size) {
  if (out) *out = NULL;
  if (!path || !*path || !out) return store_invalid(NULL, "store_open: no path or no result pointer", msg, size);
  store_options opt;
  if (options)
    opt = *options;
  else
    store_options_default(&opt);
  if (opt.busy_timeout_ms < 0) return store_invalid(NULL, "store_open: negative busy timeout", msg, size);
  if (sqlite3_libversion_number() < STORE_MIN_SQLITE) {
    return err_set(msg, size, STORE_ERR_SQL, "%s: SQLite %s is too old: the results store needs 3.24 or newer",
                   path, sqlite3_libversion());
  }
  store *s = calloc(1, sizeof *s);
  if (!s || !(s->path = strdup(path))) {
    free(s);
    return err_set(msg, size, STORE_ERR_NOMEM, "%s: out of memory", path);
  }
  s->read_only = opt.read_only;
  int flags = opt.read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  int rc = sqlite3_open_v2(path, &s->db, flags, NULL);
  store_status st = STORE_OK;
  if (rc != SQLITE_OK) {
    if (!s->db) {
      st = err_set(msg, size, STORE_ERR_NOMEM, "%s: out of memory", path);
    } else {
      int err = sqlite3_system_errno(s->db);
      st = store_sql_status(rc) == STORE_ERR_NOMEM ? STORE_ERR_NOMEM : STORE_ERR_OPEN;
      st = err_set(msg, size, st, "cannot open %s: %s%s%s", path, sqlite3_errmsg(s->db), err ? ": " : "",
                   err ? strerror(err) : "");
    }
  }
  if (st == STORE_OK && (rc = sqlite3_extended_result_codes(s->db, 1)) != SQLITE_OK)
    st = store_sql_fail(s, rc, "enable extended result codes", msg, size);
  if (st == STORE_OK && (rc = sqlite3_busy_timeout(s->db, opt.busy_timeout_ms)) != SQLITE_OK)
    st = store_sql_fail(s, rc, "set busy timeout", msg, size);
  if (st == STORE_OK) st = store_register_functions(s, msg, size);
  db_header h = {0};
  if (st == STORE_OK) st = read_header(s, &h, msg, size);
  if (st == STORE_ERR_NOT_STORE)
    st = err_set(msg, size, STORE_ERR_NOT_STORE, "%s: not an SQLite database (so not a results store)", path);
  bool fresh = st == STORE_OK && h.objects == 0 && h.user_version == 0 && h.application_id == 0;
  if (st == STORE_OK && fresh && opt.read_only) {
    st = err_set(msg, size, STORE_ERR_NOT_STORE, "%s: empty database: no results stored", path);
  }
  /* refuse a foreign or newer database before changing anything in it (even its journal mode) */
  if (st == STORE_OK && !fresh) st = check_header(s, &h, msg, size);
  if (st == STORE_OK) st = store_exec(s, "PRAGMA foreign_keys = ON", "enable foreign keys", msg, size);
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
  if (s->db && !sqlite3_get_autocommit(s->db)) st = store_exec(s, "ROLLBACK", "roll back on close", msg, size);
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
      if (st == STORE_OK) st = store_sql_fail(s, rc, "close", msg, size);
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
  return run_simple(s, SQL_COMMIT, "commit", msg, size);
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
    counts->scenarios = sqlite3_column_int64(st, 1);
    counts->impacts = sqlite3_column_int64(st, 2);
    counts->conversions = sqlite3_column_int64(st, 3);
    counts->permissible_speeds = sqlite3_column_int64(st, 4);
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
