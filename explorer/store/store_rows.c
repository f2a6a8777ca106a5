/* explorer/store/store_rows.c: writing and reading the rows of a store: runs, scenarios, impacts,
 * conversions and permissible speeds (store.h). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const RUN_STATUS_NAMES[] = {"running", "finished", "interrupted", "failed"};
#define RUN_STATUS_COUNT (sizeof RUN_STATUS_NAMES / sizeof RUN_STATUS_NAMES[0])

const char *store_run_status_name(store_run_status status) {
  return (unsigned)status < RUN_STATUS_COUNT ? RUN_STATUS_NAMES[status] : NULL;
}

/* ---- runs --------------------------------------------------------------------------------------- */

/* Binds a text that may be empty but not NULL (the run's columns are NOT NULL). */
static void bind_run_text(store_binder *b, int i, const char *text) {
  if (b->rc == SQLITE_OK) b->rc = sqlite3_bind_text(b->st, i, text, -1, SQLITE_TRANSIENT);
}

store_status store_run_start(store *s, const store_run_info *info, int64_t *run_id, char *msg, size_t size) {
  if (!s || !info || !info->study_name || !info->study_path || !info->study_hash || !info->program_version ||
      !info->cases_dir || !info->cases_hash || !info->command_line)
    return store_invalid(s, "run start: missing run information", msg, size);
  if (info->threads < 1) return store_invalid(s, "run start: threads must be >= 1", msg, size);
  if (info->physics_version < 1) return store_invalid(s, "run start: physics version must be >= 1", msg, size);
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_RUN_START, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  bind_run_text(&b, 1, info->study_name);
  bind_run_text(&b, 2, info->study_path);
  bind_run_text(&b, 3, info->study_hash);
  bind_run_text(&b, 4, info->cases_dir);
  bind_run_text(&b, 5, info->cases_hash);
  bind_run_text(&b, 6, info->program_version);
  bind_run_text(&b, 7, info->command_line);
  store_bind_int(&b, 8, info->physics_version);
  store_bind_int(&b, 9, info->threads);
  status = store_run_write(s, &b, "record the run start", msg, size);
  if (status != STORE_OK) return status;
  s->run_id = (int64_t)sqlite3_last_insert_rowid(s->db);
  if (run_id) *run_id = s->run_id;
  return STORE_OK;
}

store_status store_run_finish(store *s, int64_t run_id, store_run_status status_value, char *msg,
                              size_t size) {
  const char *name = store_run_status_name(status_value);
  if (!s || !name) return store_invalid(s, "run finish: unknown run status", msg, size);
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_RUN_FINISH, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_int(&b, 1, run_id);
  store_bind_text(&b, 2, name);
  status = store_run_write(s, &b, "record the run end", msg, size);
  if (status != STORE_OK) return status;
  if (sqlite3_changes(s->db) == 0) {
    return err_set(msg, size, STORE_ERR_NOT_FOUND, "%s: run finish: no run %lld", s->path, (long long)run_id);
  }
  if (s->run_id == run_id) s->run_id = 0;
  return STORE_OK;
}

store_status store_last_run(store *s, store_run_row *row, bool *found, char *msg, size_t size) {
  if (!s || !row || !found) return store_invalid(s, "last run: missing argument", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = store_query_row(s, SQL_RUN_LAST, NULL, NULL, &st, "read the last run", msg, size);
  if (!st) return status;
  store_run_row *r = calloc(1, sizeof *r); /* 17 kB: not on the stack */
  if (!r) {
    store_release_statement(st);
    return store_no_memory(s, "last run", msg, size);
  }
  r->id = sqlite3_column_int64(st, 0);
  bool ok = store_column_text(s, st, 1, r->study_name, sizeof r->study_name) &&
            store_column_text(s, st, 2, r->study_path, sizeof r->study_path) &&
            store_column_text(s, st, 3, r->study_hash, sizeof r->study_hash) &&
            store_column_text(s, st, 4, r->cases_dir, sizeof r->cases_dir) &&
            store_column_text(s, st, 5, r->cases_hash, sizeof r->cases_hash) &&
            store_column_text(s, st, 6, r->program_version, sizeof r->program_version) &&
            store_column_text(s, st, 7, r->command_line, sizeof r->command_line) &&
            store_column_text(s, st, 9, r->started_utc, sizeof r->started_utc) &&
            store_column_text(s, st, 10, r->finished_utc, sizeof r->finished_utc);
  r->physics_version = sqlite3_column_int(st, 8);
  r->threads = sqlite3_column_int(st, 11);
  char name[32] = "";
  ok = ok && store_column_text(s, st, 12, name, sizeof name);
  bool known = false;
  for (unsigned i = 0; i < RUN_STATUS_COUNT; i++)
    if (strcmp(name, RUN_STATUS_NAMES[i]) == 0) r->status = (store_run_status)i, known = true;
  if (!ok) {
    status = store_no_memory(s, "last run", msg, size);
  } else if (!known) {
    status = err_set(msg, size, STORE_ERR_CORRUPT, "%s: last run: unknown status '%s'", s->path, name);
  } else {
    *row = *r;
    *found = true;
  }
  free(r);
  store_release_statement(st);
  return status;
}

/* ---- inserts ------------------------------------------------------------------------------------ */

/* Sets *id to the id of the stored scenario `key`; STORE_ERR_NOT_FOUND when it is not stored. */
static store_status stored_scenario(store *s, const char *key, const char *what, int64_t *id, char *msg,
                                    size_t size) {
  return store_row_id(s, SQL_SCENARIO_ID, key, "scenario", what, id, msg, size);
}

/* Adds scenario `id` to the plan of the run in progress. */
static store_status plan_scenario(store *s, int64_t id, char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_PLAN_SCENARIO, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_int(&b, 1, s->run_id);
  store_bind_int(&b, 2, id);
  return store_run_write(s, &b, "add the scenario to the run's plan", msg, size);
}

store_status store_insert_scenario(store *s, const store_scenario_row *row, bool *existed, char *msg,
                                   size_t size) {
  if (existed) *existed = false;
  if (!s || !row) return store_invalid(s, "insert scenario: no store or no row", msg, size);
  if (!store_text_given(row->key) || !store_text_given(row->config_key))
    return store_invalid(s, "insert scenario: key and config_key must not be empty", msg, size);
  if (!isfinite(row->speed_mm_s))
    return err_set(msg, size, STORE_ERR_INVALID, "%s: insert scenario %s: the speed must be finite", s->path, row->key);
  int64_t config = 0, id = 0;
  store_status status = store_row_id(s, SQL_CONFIG_ID, row->config_key, "configuration", "insert scenario", &config,
                                     msg, size);
  sqlite3_stmt *st;
  if (status == STORE_OK) status = store_statement(s, SQL_SCENARIO_INSERT, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_text(&b, 1, row->key);
  store_bind_int(&b, 2, config);
  store_bind_real(&b, 3, row->speed_mm_s);
  status = store_run_write(s, &b, "insert scenario", msg, size);
  if (status == STORE_OK && existed) *existed = sqlite3_changes(s->db) == 0;
  if (status != STORE_OK || s->run_id == 0) return status;
  status = stored_scenario(s, row->key, "plan scenario", &id, msg, size);
  return status == STORE_OK ? plan_scenario(s, id, msg, size) : status;
}

store_status store_insert_impact(store *s, const char *key, const store_impact_row *row, bool *existed,
                                 char *msg, size_t size) {
  if (existed) *existed = false;
  if (!s || !store_text_given(key) || !row) return store_invalid(s, "insert impact: missing key or row", msg, size);
  if (!memchr(row->warnings, '\0', sizeof row->warnings))
    return store_invalid(s, "insert impact: warnings text is not terminated", msg, size);
  int64_t id = 0;
  store_status status = stored_scenario(s, key, "insert impact", &id, msg, size);
  if (status != STORE_OK) return status;
  sqlite3_stmt *st;
  if ((status = store_statement(s, SQL_IMPACT_INSERT, &st, msg, size)) != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_int(&b, 1, id);
  store_bind_run(&b, 2, s->run_id);
  store_bind_real(&b, 3, row->peak_force_N);
  store_bind_real(&b, 4, row->peak_time_s);
  store_bind_real(&b, 5, row->contact_start_s);
  store_bind_real(&b, 6, row->momentum_Ns);
  store_bind_real(&b, 7, row->momentum_triangle_Ns);
  store_bind_real(&b, 8, row->contact_duration_s);
  store_bind_real(&b, 9, row->energy_error);
  store_bind_real(&b, 10, row->sampled_peak_force_N);
  if (b.rc == SQLITE_OK) b.rc = sqlite3_bind_text(st, 11, row->warnings, -1, SQLITE_TRANSIENT);
  store_bind_real(&b, 12, row->dt_s);
  store_bind_int(&b, 13, row->steps);
  status = store_run_write(s, &b, "insert impact", msg, size);
  if (status == STORE_OK && existed) *existed = sqlite3_changes(s->db) == 0;
  return status;
}

store_status store_insert_conversion(store *s, const char *free_key, const char *fixed_key,
                                     const store_conversion_row *row, bool *existed, char *msg, size_t size) {
  if (existed) *existed = false;
  if (!s || !store_text_given(free_key) || !store_text_given(fixed_key) || !row)
    return store_invalid(s, "insert conversion: missing key or row", msg, size);
  int64_t free_id = 0, fixed_id = 0;
  store_status status = stored_scenario(s, free_key, "insert conversion", &free_id, msg, size);
  if (status == STORE_OK) status = stored_scenario(s, fixed_key, "insert conversion", &fixed_id, msg, size);
  if (status != STORE_OK) return status;
  sqlite3_stmt *st;
  if ((status = store_statement(s, SQL_CONVERSION_INSERT, &st, msg, size)) != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_int(&b, 1, free_id);
  store_bind_int(&b, 2, fixed_id);
  store_bind_run(&b, 3, s->run_id);
  store_bind_real(&b, 4, row->apparent_mass_kg);
  store_bind_real(&b, 5, row->apparent_mass_triangle_kg);
  store_bind_real(&b, 6, row->factor);
  store_bind_real(&b, 7, row->factor_triangle);
  store_bind_real(&b, 8, row->converted_force_N);
  store_bind_real(&b, 9, row->converted_force_triangle_N);
  store_bind_real(&b, 10, row->free_force_N);
  store_bind_real(&b, 11, row->dx_rel);
  store_bind_real(&b, 12, row->dx_abs_N);
  store_bind_real(&b, 13, row->dx_rel_triangle);
  store_bind_real(&b, 14, row->dx_abs_triangle_N);
  status = store_run_write(s, &b, "insert conversion", msg, size);
  if (status == STORE_OK && existed) *existed = sqlite3_changes(s->db) == 0;
  return status;
}

/* Sets *yes to whether a one-row query with parameters (text ?1, optional text ?2) returns a row. */
static store_status exists_query(store *s, int id, const char *p1, const char *p2, bool *yes, const char *what,
                                 char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = store_query_row(s, id, p1, p2, &st, what, msg, size);
  *yes = st != NULL;
  if (st) store_release_statement(st);
  return status;
}

store_status store_plan_speed(store *s, const char *speeds_key, store_method method, char *msg, size_t size) {
  const char *name = store_method_name(method);
  if (!s || !store_text_given(speeds_key) || !name) return store_invalid(s, "plan speed: missing argument", msg, size);
  if (s->run_id == 0) return store_invalid(s, "plan speed: no run in progress", msg, size);
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_PLAN_SPEED, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_int(&b, 1, s->run_id);
  store_bind_text(&b, 2, speeds_key);
  store_bind_text(&b, 3, name);
  return store_run_write(s, &b, "add the permissible speed to the run's plan", msg, size);
}

store_status store_put_speed(store *s, const store_speed_row *row, bool *existed, char *msg, size_t size) {
  if (existed) *existed = false;
  if (!s || !row) return store_invalid(s, "put permissible speed: no store or no row", msg, size);
  const char *method = store_method_name(row->method);
  if (!method) return store_invalid(s, "put permissible speed: unknown method", msg, size);
  if (!store_text_given(row->speeds_key) || !store_text_given(row->config_key))
    return store_invalid(s, "put permissible speed: speeds_key and config_key must not be empty", msg, size);
  bool was = false;
  int64_t config = 0;
  store_status status = store_row_id(s, SQL_CONFIG_ID, row->config_key, "configuration", "put permissible speed",
                                     &config, msg, size);
  if (status == STORE_OK)
    status = exists_query(s, SQL_SPEED_EXISTS, row->speeds_key, method, &was, "look up permissible speed", msg, size);
  sqlite3_stmt *st;
  if (status == STORE_OK) status = store_statement(s, SQL_SPEED_UPSERT, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_text(&b, 1, row->speeds_key);
  store_bind_int(&b, 2, config);
  store_bind_text(&b, 3, method);
  store_bind_real(&b, 4, row->permissible_speed_mm_s);
  if (row->extrapolated >= 0 && isfinite(row->permissible_speed_mm_s)) store_bind_int(&b, 5, row->extrapolated != 0);
  store_bind_text(&b, 6, row->note); /* NULL or "" -> NULL */
  store_bind_real(&b, 7, row->force_limit_N);
  store_bind_real(&b, 8, row->speed_from_mm_s);
  store_bind_real(&b, 9, row->speed_to_mm_s);
  store_bind_real(&b, 10, row->speed_step_mm_s);
  store_bind_run(&b, 11, s->run_id);
  status = store_run_write(s, &b, "store permissible speed", msg, size);
  if (status == STORE_OK && existed) *existed = was;
  if (status == STORE_OK && s->run_id) status = store_plan_speed(s, row->speeds_key, row->method, msg, size);
  return status;
}

/* ---- reads -------------------------------------------------------------------------------------- */

store_status store_has_impact(store *s, const char *key, bool *yes, char *msg, size_t size) {
  if (!s || !store_text_given(key) || !yes) return store_invalid(s, "has impact: missing argument", msg, size);
  return exists_query(s, SQL_IMPACT_HAS, key, NULL, yes, "look up impact", msg, size);
}

store_status store_get_impact(store *s, const char *key, store_impact_row *row, bool *found, char *msg,
                              size_t size) {
  if (!s || !store_text_given(key) || !row || !found)
    return store_invalid(s, "get impact: missing argument", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = store_query_row(s, SQL_IMPACT_GET, key, NULL, &st, "read impact", msg, size);
  if (!st) return status;
  store_impact_row r = {0};
  r.peak_force_N = store_column_real(st, 0);
  r.peak_time_s = store_column_real(st, 1);
  r.contact_start_s = store_column_real(st, 2);
  r.momentum_Ns = store_column_real(st, 3);
  r.momentum_triangle_Ns = store_column_real(st, 4);
  r.contact_duration_s = store_column_real(st, 5);
  r.energy_error = store_column_real(st, 6);
  r.sampled_peak_force_N = store_column_real(st, 7);
  bool ok = store_column_text(s, st, 8, r.warnings, sizeof r.warnings);
  r.dt_s = store_column_real(st, 9);
  r.steps = sqlite3_column_int64(st, 10);
  if (ok) {
    *row = r;
    *found = true;
  } else {
    status = store_no_memory(s, "get impact", msg, size);
  }
  store_release_statement(st);
  return status;
}

store_status store_get_conversion(store *s, const char *free_key, store_conversion_row *row, char *fixed_key,
                                  size_t fixed_key_size, bool *found, char *msg, size_t size) {
  if (!s || !store_text_given(free_key) || !row || !found)
    return store_invalid(s, "get conversion: missing argument", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = store_query_row(s, SQL_CONVERSION_GET, free_key, NULL, &st, "read conversion", msg, size);
  if (!st) return status;
  store_conversion_row r;
  r.apparent_mass_kg = store_column_real(st, 0);
  r.apparent_mass_triangle_kg = store_column_real(st, 1);
  r.factor = store_column_real(st, 2);
  r.factor_triangle = store_column_real(st, 3);
  r.converted_force_N = store_column_real(st, 4);
  r.converted_force_triangle_N = store_column_real(st, 5);
  r.free_force_N = store_column_real(st, 6);
  r.dx_rel = store_column_real(st, 7);
  r.dx_abs_N = store_column_real(st, 8);
  r.dx_rel_triangle = store_column_real(st, 9);
  r.dx_abs_triangle_N = store_column_real(st, 10);
  if (store_column_text(s, st, 11, fixed_key, fixed_key_size)) {
    *row = r;
    *found = true;
  } else {
    status = store_no_memory(s, "get conversion", msg, size);
  }
  store_release_statement(st);
  return status;
}

store_status store_get_speed_result(store *s, const char *speeds_key, store_method method,
                                    store_speed_result *result, bool *found, char *msg, size_t size) {
  const char *name = store_method_name(method);
  if (!s || !store_text_given(speeds_key) || !name || !result || !found)
    return store_invalid(s, "get permissible speed: missing argument or unknown method", msg, size);
  *found = false;
  sqlite3_stmt *st;
  store_status status = store_query_row(s, SQL_SPEED_GET, speeds_key, name, &st, "read permissible speed", msg, size);
  if (!st) return status;
  store_speed_result r;
  if (store_column_text(s, st, 1, r.note, sizeof r.note)) {
    r.speed_mm_s = store_column_real(st, 0);
    r.extrapolated = sqlite3_column_type(st, 2) == SQLITE_NULL ? -1 : sqlite3_column_int(st, 2);
    r.conservative = sqlite3_column_type(st, 3) == SQLITE_NULL ? -1 : sqlite3_column_int(st, 3);
    *result = r;
    *found = true;
  } else {
    status = store_no_memory(s, "get permissible speed", msg, size);
  }
  store_release_statement(st);
  return status;
}

store_status store_get_speed(store *s, const char *speeds_key, store_method method, double *speed_mm_s, char *note,
                             size_t note_size, bool *found, char *msg, size_t size) {
  if (!speed_mm_s) return store_invalid(s, "get permissible speed: missing argument", msg, size);
  store_speed_result r;
  store_status status = store_get_speed_result(s, speeds_key, method, &r, found, msg, size);
  if (status == STORE_OK && *found) {
    *speed_mm_s = r.speed_mm_s;
    if (note && note_size) snprintf(note, note_size, "%s", r.note);
  }
  return status;
}
