/* explorer/store/store_plan.c: configurations with their resolved parameters, and what the latest run's
 * plan holds of them and of its permissible speeds (store.h). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- storing a configuration -------------------------------------------------------------------- */

/* Checks a configuration before it is stored: STORE_OK or STORE_ERR_INVALID with the reason. */
static store_status check_configuration(store *s, const store_configuration *c, char *msg, size_t size) {
  if (!store_text_given(c->key) || !store_text_given(c->label) || !store_text_given(c->robot) ||
      !store_text_given(c->device))
    return store_invalid(s, "put configuration: key, label, robot and device must not be empty", msg, size);
  if (!isfinite(c->payload_kg) || !isfinite(c->free_mass_kg))
    return store_invalid(s, "put configuration: payload and free mass must be finite", msg, size);
  if (c->parameter_count > STORE_MAX_PARAMETERS)
    return store_invalid(s, "put configuration: too many parameters", msg, size);
  for (size_t i = 0; i < c->parameter_count; i++) {
    if (!c->parameters[i].name[0]) return store_invalid(s, "put configuration: a parameter has no name", msg, size);
    for (size_t j = 0; j < i; j++)
      if (strcmp(c->parameters[i].name, c->parameters[j].name) == 0)
        return err_set(msg, size, STORE_ERR_INVALID, "%s: put configuration: parameter %s is given twice", s->path,
                       c->parameters[i].name);
  }
  return STORE_OK;
}

/* Stores the parameters of configuration `id`. */
static store_status put_parameters(store *s, int64_t id, const store_configuration *c, char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_PARAM_INSERT, &st, msg, size);
  for (size_t i = 0; status == STORE_OK && i < c->parameter_count; i++) {
    const store_parameter *p = &c->parameters[i];
    store_binder b = {st, SQLITE_OK};
    store_bind_int(&b, 1, id);
    store_bind_int(&b, 2, (int64_t)i);
    store_bind_text(&b, 3, p->name);
    store_bind_real(&b, 4, p->text[0] ? NAN : p->value);
    store_bind_text(&b, 5, p->text); /* "" -> NULL: a number */
    status = store_run_write(s, &b, "store a configuration parameter", msg, size);
  }
  return status;
}

store_status store_put_configuration(store *s, const store_configuration *c, bool *existed, char *msg,
                                     size_t size) {
  if (existed) *existed = false;
  if (!s || !c) return store_invalid(s, "put configuration: no store or no configuration", msg, size);
  store_status status = check_configuration(s, c, msg, size);
  sqlite3_stmt *st;
  if (status == STORE_OK) status = store_statement(s, SQL_CONFIG_INSERT, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_text(&b, 1, c->key);
  store_bind_text(&b, 2, c->label);
  store_bind_text(&b, 3, c->robot);
  store_bind_real(&b, 4, c->payload_kg);
  store_bind_text(&b, 5, c->device);
  store_bind_int(&b, 6, c->body_area);
  store_bind_real(&b, 7, c->free_mass_kg);
  status = store_run_write(s, &b, "store a configuration", msg, size);
  if (status != STORE_OK) return status;
  if (sqlite3_changes(s->db) == 0) { /* the same key: the same parameters, stored already */
    if (existed) *existed = true;
    return STORE_OK;
  }
  return put_parameters(s, (int64_t)sqlite3_last_insert_rowid(s->db), c, msg, size);
}

/* ---- the plan's configurations ------------------------------------------------------------------ */

/* Reads the parameters of configuration `id` into *c. */
static store_status read_parameters(store *s, int64_t id, store_configuration *c, char *msg, size_t size) {
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_CONFIG_PARAMS, &st, msg, size);
  if (status != STORE_OK) return status;
  store_binder b = {st, SQLITE_OK};
  store_bind_int(&b, 1, id);
  int rc = b.rc;
  c->parameter_count = 0;
  while (rc == SQLITE_OK || rc == SQLITE_ROW) {
    rc = sqlite3_step(st);
    if (rc != SQLITE_ROW || c->parameter_count == STORE_MAX_PARAMETERS) break;
    store_parameter *p = &c->parameters[c->parameter_count++];
    p->value = store_column_real(st, 1);
    if (!store_column_text(s, st, 0, p->name, sizeof p->name) || !store_column_text(s, st, 2, p->text, sizeof p->text))
      rc = SQLITE_NOMEM;
  }
  if (rc != SQLITE_DONE && rc != SQLITE_ROW) status = store_sql_fail(s, rc, "read configuration parameters", msg, size);
  store_release_statement(st);
  return status;
}

/* Reads the configuration on the current row of SQL_PLAN_CONFIGS into *c (not its parameters); returns
 * its id, or -1 when SQLite ran out of memory. */
static int64_t read_configuration(store *s, sqlite3_stmt *st, store_configuration *c) {
  memset(c, 0, sizeof *c);
  c->payload_kg = sqlite3_column_double(st, 4);
  c->body_area = sqlite3_column_int(st, 6);
  c->free_mass_kg = sqlite3_column_double(st, 7);
  bool ok = store_column_text(s, st, 1, c->key, sizeof c->key) && store_column_text(s, st, 2, c->label, sizeof c->label) &&
            store_column_text(s, st, 3, c->robot, sizeof c->robot) &&
            store_column_text(s, st, 5, c->device, sizeof c->device);
  return ok ? sqlite3_column_int64(st, 0) : -1;
}

/* Reads the rows of SQL_PLAN_CONFIGS into *list (grown as needed) and *count; then their parameters. */
static store_status read_plan(store *s, sqlite3_stmt *st, store_configuration **list, size_t *count, char *msg,
                              size_t size) {
  int64_t *ids = NULL;
  size_t cap = 0;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    if (*count == cap) {
      size_t grown = cap ? 2 * cap : 16;
      store_configuration *l = realloc(*list, grown * sizeof *l);
      if (l) *list = l;
      int64_t *i = l ? realloc(ids, grown * sizeof *i) : NULL;
      if (!i) {
        rc = SQLITE_NOMEM;
        break;
      }
      ids = i, cap = grown;
    }
    ids[*count] = read_configuration(s, st, &(*list)[*count]);
    if (ids[(*count)++] < 0) {
      rc = SQLITE_NOMEM;
      break;
    }
  }
  store_release_statement(st);
  store_status status = rc == SQLITE_DONE   ? STORE_OK
                        : rc == SQLITE_NOMEM ? store_no_memory(s, "read the plan's configurations", msg, size)
                                             : store_sql_fail(s, rc, "read the plan's configurations", msg, size);
  for (size_t i = 0; status == STORE_OK && i < *count; i++) status = read_parameters(s, ids[i], &(*list)[i], msg, size);
  free(ids);
  return status;
}

store_status store_plan_configurations(store *s, store_configuration **list, size_t *count, char *msg,
                                       size_t size) {
  if (!s || !list || !count) return store_invalid(s, "plan configurations: missing argument", msg, size);
  *list = NULL;
  *count = 0;
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_PLAN_CONFIGS, &st, msg, size);
  if (status == STORE_OK) status = read_plan(s, st, list, count, msg, size);
  if (status != STORE_OK) {
    free(*list);
    *list = NULL;
    *count = 0;
  }
  return status;
}

/* ---- the plan's permissible speeds -------------------------------------------------------------- */

store_status store_speed_flags_count(store *s, store_speed_flags flags[STORE_METHOD_COUNT], char *msg,
                                     size_t size) {
  if (!s || !flags) return store_invalid(s, "speed flags: missing argument", msg, size);
  memset(flags, 0, STORE_METHOD_COUNT * sizeof *flags);
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_SPEED_FLAGS, &st, msg, size);
  if (status != STORE_OK) return status;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    store_method m;
    const char *name = (const char *)sqlite3_column_text(st, 0);
    if (!store_method_from_name(name, &m)) continue; /* the schema's CHECK allows no other */
    flags[m] = (store_speed_flags){.count = (size_t)sqlite3_column_int64(st, 1),
                                   .with_speed = (size_t)sqlite3_column_int64(st, 2),
                                   .extrapolated = (size_t)sqlite3_column_double(st, 3),
                                   .not_conservative = (size_t)sqlite3_column_double(st, 4)};
  }
  if (rc != SQLITE_DONE) status = store_sql_fail(s, rc, "count the permissible speeds", msg, size);
  store_release_statement(st);
  return status;
}
