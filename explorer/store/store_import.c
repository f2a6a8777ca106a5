/* explorer/store/store_import.c: copying the rows of another results store into this one, by their keys
 * (store.h, store_import) — how `merge` combines the stores of a study's shards. */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <stdio.h>
#include <string.h>

/* The copies, in an order that finds every row a copied row refers to. Rows are matched by their keys
 * (configurations, scenarios) or (speeds_key, method), never by id: ids differ between stores. A row this
 * store has already is kept (the same key, the same result). Conversions are not copied: a sweep derives
 * them from the impacts. ?1 is the run the copied rows are attributed to (NULL: none). */
static const char IMPORT_SQL[] =
    "INSERT OR IGNORE INTO main.configurations (key, label, robot, payload_kg, device, body_area, free_mass_kg) "
    "SELECT key, label, robot, payload_kg, device, body_area, free_mass_kg FROM shard.configurations ORDER BY id;"
    "INSERT OR IGNORE INTO main.configuration_parameters (configuration_id, position, name, value, text) "
    "SELECT m.id, p.position, p.name, p.value, p.text FROM shard.configuration_parameters p "
    "JOIN shard.configurations c ON c.id = p.configuration_id JOIN main.configurations m ON m.key = c.key;"
    "INSERT OR IGNORE INTO main.scenarios (key, configuration_id, speed_mm_s) "
    "SELECT s.key, m.id, s.speed_mm_s FROM shard.scenarios s JOIN shard.configurations c ON c.id = "
    "s.configuration_id JOIN main.configurations m ON m.key = c.key ORDER BY s.id;"
    "INSERT OR IGNORE INTO main.impacts (scenario_id, run_id, peak_force_N, peak_time_s, contact_start_s, "
    "momentum_Ns, momentum_triangle_Ns, contact_duration_s, energy_error, sampled_peak_force_N, warnings, dt_s, "
    "steps) SELECT m.id, temp.pfmd_import_run.id, i.peak_force_N, i.peak_time_s, i.contact_start_s, "
    "i.momentum_Ns, i.momentum_triangle_Ns, i.contact_duration_s, i.energy_error, i.sampled_peak_force_N, "
    "i.warnings, i.dt_s, i.steps FROM shard.impacts i JOIN shard.scenarios s ON s.id = i.scenario_id "
    "JOIN main.scenarios m ON m.key = s.key, temp.pfmd_import_run;"
    "INSERT OR IGNORE INTO main.permissible_speeds (speeds_key, configuration_id, method, "
    "permissible_speed_mm_s, extrapolated, note, force_limit_N, speed_from_mm_s, speed_to_mm_s, "
    "speed_step_mm_s, run_id) SELECT p.speeds_key, m.id, p.method, p.permissible_speed_mm_s, p.extrapolated, "
    "p.note, p.force_limit_N, p.speed_from_mm_s, p.speed_to_mm_s, p.speed_step_mm_s, temp.pfmd_import_run.id "
    "FROM shard.permissible_speeds p JOIN shard.configurations c ON c.id = p.configuration_id "
    "JOIN main.configurations m ON m.key = c.key, temp.pfmd_import_run;";

/* Runs the copies in one transaction, the run id in a temporary table (a multi-statement text binds no
 * parameters). */
static store_status copy_rows(store *s, char *msg, size_t size) {
  char sql[96];
  if (s->run_id > 0) snprintf(sql, sizeof sql, "INSERT INTO temp.pfmd_import_run VALUES (%lld);", (long long)s->run_id);
  else snprintf(sql, sizeof sql, "INSERT INTO temp.pfmd_import_run VALUES (NULL);");
  store_status st = store_exec(s, "CREATE TEMP TABLE IF NOT EXISTS pfmd_import_run (id INTEGER);"
                               "DELETE FROM temp.pfmd_import_run;", "import: prepare", msg, size);
  if (st == STORE_OK) st = store_exec(s, sql, "import: prepare", msg, size);
  if (st == STORE_OK) st = store_begin(s, msg, size);
  if (st != STORE_OK) return st;
  st = store_exec(s, IMPORT_SQL, "import rows", msg, size);
  if (st == STORE_OK) st = store_commit(s, msg, size);
  if (st != STORE_OK) store_rollback(s, NULL, 0);
  return st;
}

store_status store_import(store *s, const char *path, char *msg, size_t size) {
  if (!s || !store_text_given(path)) return store_invalid(s, "import: no store or no path", msg, size);
  if (store_in_transaction(s)) return store_invalid(s, "import: not inside a transaction", msg, size);
  store *other = NULL; /* checked as a store of this version, whole, before its rows are read */
  store_status st = store_open_readonly(path, &other, msg, size);
  store_close(other, NULL, 0);
  if (st != STORE_OK) return st;
  sqlite3_stmt *attach;
  int rc = sqlite3_prepare_v2(s->db, "ATTACH DATABASE ?1 AS shard", -1, &attach, NULL);
  if (rc == SQLITE_OK) rc = sqlite3_bind_text(attach, 1, path, -1, SQLITE_TRANSIENT);
  if (rc == SQLITE_OK && (rc = sqlite3_step(attach)) == SQLITE_DONE) rc = SQLITE_OK;
  sqlite3_finalize(attach);
  if (rc != SQLITE_OK) {
    char what[64 + 1024];
    snprintf(what, sizeof what, "import: attach %s", path);
    return store_sql_fail(s, rc, what, msg, size);
  }
  st = copy_rows(s, msg, size);
  char ignored[8]; /* the first error is the one reported */
  (void)store_exec(s, "DETACH DATABASE shard", "import: detach", st == STORE_OK ? msg : ignored,
                   st == STORE_OK ? size : sizeof ignored);
  return st;
}
