/* tests/test_store.c: the results store (explorer/store/store.h): schema, inserts and read-back, resume
 * semantics (done keys, no duplicates), transactions (rollback, kill -9 mid-transaction), reset (--fresh),
 * read-only and failing opens, run metadata. The CSV exports and the summary figures: test_store_export.c;
 * versions, foreign files, integrity, the plan of a run and the lock: test_store_trust.c. */
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>
#include <sqlite3.h>

#include "explorer/store/store.h"
#include "store_fixture.h"

/* ---- helpers ---------------------------------------------------------------------------------- */

static store_counts counts_of(store *s) {
  char msg[512] = "";
  store_counts c;
  CHECK(store_count(s, &c, msg, sizeof msg));
  return c;
}

/* Reads an integer pragma straight from the file with plain SQLite. */
static int64_t raw_pragma(const char *path, const char *sql) {
  sqlite3 *db = NULL;
  assert_int_equal(sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL), SQLITE_OK);
  sqlite3_stmt *st = NULL;
  assert_int_equal(sqlite3_prepare_v2(db, sql, -1, &st, NULL), SQLITE_OK);
  assert_int_equal(sqlite3_step(st), SQLITE_ROW);
  int64_t v = sqlite3_column_int64(st, 0);
  assert_int_equal(sqlite3_finalize(st), SQLITE_OK);
  assert_int_equal(sqlite3_close(db), SQLITE_OK);
  return v;
}

/* The file's journal mode as a fresh connection sees it ("wal", "delete"); a static buffer. */
static const char *journal_mode(const char *path) {
  static char mode[16];
  sqlite3 *db = NULL;
  sqlite3_stmt *st = NULL;
  assert_int_equal(sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE, NULL), SQLITE_OK);
  assert_int_equal(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, NULL), SQLITE_OK);
  assert_int_equal(sqlite3_step(st), SQLITE_ROW);
  snprintf(mode, sizeof mode, "%s", (const char *)sqlite3_column_text(st, 0));
  assert_int_equal(sqlite3_finalize(st), SQLITE_OK);
  assert_int_equal(sqlite3_close(db), SQLITE_OK);
  return mode;
}

/* ---- tests ------------------------------------------------------------------------------------ */

static void test_creates_schema_in_wal_and_reopens(void **state) {
  fixture *f = *state;
  store *s = open_store(f->db);
  /* WAL while a writer has it open (readers run beside it)... */
  assert_string_equal(journal_mode(f->db), "wal");
  close_store(s);
  assert_int_equal(raw_pragma(f->db, "PRAGMA user_version"), STORE_SCHEMA_VERSION);
  assert_int_equal(raw_pragma(f->db, "PRAGMA application_id"), STORE_APPLICATION_ID);
  assert_int_equal(raw_pragma(f->db, "SELECT count(*) FROM sqlite_master WHERE type = 'table'"), 9);
  /* ...and a self-contained file once closed: no -wal or -shm left, even after a read-only open */
  assert_string_equal(journal_mode(f->db), "delete");
  store *ro = NULL;
  char msg[512] = "";
  assert_int_equal(store_open_readonly(f->db, &ro, msg, sizeof msg), STORE_OK);
  assert_int_equal(store_close(ro, msg, sizeof msg), STORE_OK);
  char side[600];
  snprintf(side, sizeof side, "%s-wal", f->db);
  assert_int_equal(access(side, F_OK), -1);
  snprintf(side, sizeof side, "%s-shm", f->db);
  assert_int_equal(access(side, F_OK), -1);
  s = open_store(f->db); /* reopening an existing store */
  store_counts c = counts_of(s);
  assert_int_equal(c.scenarios + c.impacts + c.conversions + c.permissible_speeds + c.runs, 0);
  close_store(s);
}

static void test_insert_and_read_back_after_reopen(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  test_scenario fixed, free6;
  make_scenario(&fixed, "UR10e", 3.6, "KOLROBOT", 10, 0, 250);
  make_scenario(&free6, "UR10e", 3.6, "KOLROBOT", 10, 6, 250);
  store_impact_row a = make_impact(1, ""), b = make_impact(2, "saturated,time_limit");
  b.sampled_peak_force_N = NAN; /* no device: NULL */
  store_point(s, &fixed, &a);
  store_point(s, &free6, &b);
  store_conversion_row conv = {.apparent_mass_kg = 4.2, .apparent_mass_triangle_kg = 4.5, .factor = 0.77,
                               .factor_triangle = 0.75, .converted_force_N = 77.7,
                               .converted_force_triangle_N = 75.5, .free_force_N = 70, .dx_rel = 0.11,
                               .dx_abs_N = 7.7, .dx_rel_triangle = 0.0785714, .dx_abs_triangle_N = 5.5};
  bool existed = true;
  CHECK(store_insert_conversion(s, free6.key, fixed.key, &conv, &existed, msg, sizeof msg));
  assert_false(existed);
  store_speed_row speed = make_speed(fixed.config_key, STORE_METHOD_FIXED, 212.5, NULL);
  CHECK(store_put_speed(s, &speed, &existed, msg, sizeof msg));
  assert_false(existed);
  close_store(s);

  s = open_store(f->db);
  store_impact_row back;
  bool found = false;
  CHECK(store_get_impact(s, fixed.key, &back, &found, msg, sizeof msg));
  assert_true(found);
  assert_same_impact(&back, &a);
  CHECK(store_get_impact(s, free6.key, &back, &found, msg, sizeof msg));
  assert_true(found);
  assert_same_impact(&back, &b);
  assert_true(isnan(back.sampled_peak_force_N));
  CHECK(store_get_impact(s, "no such key", &back, &found, msg, sizeof msg));
  assert_false(found);

  store_conversion_row cback;
  char fixed_key[512] = "";
  CHECK(store_get_conversion(s, free6.key, &cback, fixed_key, sizeof fixed_key, &found, msg, sizeof msg));
  assert_true(found);
  assert_string_equal(fixed_key, fixed.key);
  assert_memory_equal(&cback, &conv, sizeof conv);

  double v = 0;
  char note[64] = "x";
  CHECK(store_get_speed(s, fixed.config_key, STORE_METHOD_FIXED, &v, note, sizeof note, &found, msg, sizeof msg));
  assert_true(found);
  assert_same_double(v, 212.5);
  assert_string_equal(note, "");
  CHECK(store_get_speed(s, fixed.config_key, STORE_METHOD_FREE, &v, NULL, 0, &found, msg, sizeof msg));
  assert_false(found);

  /* a permissible speed is replaced, reporting that one existed */
  speed.permissible_speed_mm_s = NAN;
  speed.note = "force stays below the limit up to 5000 mm/s";
  CHECK(store_put_speed(s, &speed, &existed, msg, sizeof msg));
  assert_true(existed);
  CHECK(store_get_speed(s, fixed.config_key, STORE_METHOD_FIXED, &v, note, sizeof note, &found, msg, sizeof msg));
  assert_true(found && isnan(v));
  assert_string_equal(note, "force stays below the limit up to 5000 mm/s");

  store_counts c = counts_of(s);
  assert_int_equal(c.scenarios, 2);
  assert_int_equal(c.impacts, 2);
  assert_int_equal(c.conversions, 1);
  assert_int_equal(c.permissible_speeds, 1);
  close_store(s);
}

static void test_resume_keys_and_no_duplicates(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  test_scenario t[4];
  make_scenario(&t[0], "UR3e", 2.1, "KOLROBOT", 8, 0, 300);
  make_scenario(&t[1], "UR3e", 2.1, "KOLROBOT", 8, 0, 50);
  make_scenario(&t[2], "M0607", 0.6, "KOLROBOT", 25, 12, 100);
  make_scenario(&t[3], "UR3e", 2.1, "KOLROBOT", 8, 0, 450);
  for (int i = 0; i < 3; i++) {
    store_impact_row r = make_impact(i, "");
    store_point(s, &t[i], &r);
  }
  bool existed = true;
  /* a scenario stored without its impact is not done */
  CHECK(store_put_configuration(s, &t[3].config, NULL, msg, sizeof msg));
  CHECK(store_insert_scenario(s, &t[3].row, &existed, msg, sizeof msg));
  assert_false(existed);
  close_store(s);

  s = open_store(f->db); /* the rerun */
  store_key_set done;
  CHECK(store_load_done_keys(s, &done, msg, sizeof msg));
  assert_int_equal(done.count, 3);
  for (size_t i = 1; i < done.count; i++) assert_true(strcmp(done.keys[i - 1], done.keys[i]) < 0);
  for (int i = 0; i < 3; i++) assert_true(store_key_set_contains(&done, t[i].key));
  assert_false(store_key_set_contains(&done, t[3].key));
  assert_false(store_key_set_contains(&done, "UR3e"));
  store_key_set_free(&done);
  assert_int_equal(done.count, 0);
  assert_false(store_key_set_contains(&done, t[0].key));

  bool yes = false;
  CHECK(store_has_impact(s, t[0].key, &yes, msg, sizeof msg));
  assert_true(yes);
  CHECK(store_has_impact(s, t[3].key, &yes, msg, sizeof msg));
  assert_false(yes);

  /* storing the same points again changes nothing and says so */
  CHECK(store_begin(s, msg, sizeof msg));
  for (int i = 0; i < 3; i++) {
    store_impact_row other = make_impact(100 + i, "diverged");
    existed = false;
    CHECK(store_insert_scenario(s, &t[i].row, &existed, msg, sizeof msg));
    assert_true(existed);
    existed = false;
    CHECK(store_insert_impact(s, t[i].key, &other, &existed, msg, sizeof msg));
    assert_true(existed);
  }
  CHECK(store_commit(s, msg, sizeof msg));
  store_counts c = counts_of(s);
  assert_int_equal(c.scenarios, 4);
  assert_int_equal(c.impacts, 3);
  store_impact_row back, first = make_impact(0, "");
  bool found = false;
  CHECK(store_get_impact(s, t[0].key, &back, &found, msg, sizeof msg));
  assert_true(found);
  assert_same_impact(&back, &first); /* the first result stays */

  /* the scenario without an impact gets it now */
  store_impact_row r3 = make_impact(3, "");
  CHECK(store_insert_impact(s, t[3].key, &r3, &existed, msg, sizeof msg));
  assert_false(existed);
  CHECK(store_load_done_keys(s, &done, msg, sizeof msg));
  assert_int_equal(done.count, 4);
  store_key_set_free(&done);
  close_store(s);
}

static void test_rollback_and_unfinished_transaction_leave_nothing(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  test_scenario t;
  make_scenario(&t, "UR10e", 6.9, "PRMS", 25, 0, 400);
  store_impact_row r = make_impact(5, "");
  CHECK(store_begin(s, msg, sizeof msg));
  assert_true(store_in_transaction(s));
  assert_int_equal(store_begin(s, msg, sizeof msg), STORE_ERR_INVALID); /* no nesting */
  CHECK(store_put_configuration(s, &t.config, NULL, msg, sizeof msg));
  CHECK(store_insert_scenario(s, &t.row, NULL, msg, sizeof msg));
  CHECK(store_insert_impact(s, t.key, &r, NULL, msg, sizeof msg));
  assert_int_equal(counts_of(s).impacts, 1); /* visible inside the transaction */
  CHECK(store_rollback(s, msg, sizeof msg));
  assert_false(store_in_transaction(s));
  store_counts c = counts_of(s);
  assert_int_equal(c.scenarios, 0);
  assert_int_equal(c.impacts, 0);
  CHECK(store_rollback(s, msg, sizeof msg)); /* none open: nothing happens */
  assert_int_equal(store_commit(s, msg, sizeof msg), STORE_ERR_INVALID);

  /* closing with an open transaction rolls it back */
  CHECK(store_begin(s, msg, sizeof msg));
  CHECK(store_put_configuration(s, &t.config, NULL, msg, sizeof msg));
  CHECK(store_insert_scenario(s, &t.row, NULL, msg, sizeof msg));
  close_store(s);
  s = open_store(f->db);
  assert_int_equal(counts_of(s).scenarios, 0);
  close_store(s);
}

/* A process killed (SIGKILL) in the middle of a transaction keeps exactly what it committed. */
static void test_kill_9_loses_only_the_point_in_flight(void **state) {
  fixture *f = *state;
  fflush(NULL);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    char msg[512] = "";
    store *s = NULL;
    if (store_open(f->db, &s, msg, sizeof msg) != STORE_OK) _exit(3);
    for (int i = 0; i < 3; i++) {
      test_scenario t;
      make_scenario(&t, "UR3e", 2.1, "KOLROBOT", 10, 0, 50.0 * (i + 1));
      store_impact_row r = make_impact(i, "");
      if (store_begin(s, msg, sizeof msg) || store_put_configuration(s, &t.config, NULL, msg, sizeof msg) ||
          store_insert_scenario(s, &t.row, NULL, msg, sizeof msg) ||
          store_insert_impact(s, t.key, &r, NULL, msg, sizeof msg))
        _exit(4);
      if (i == 2) raise(SIGKILL); /* the third point is in flight */
      if (store_commit(s, msg, sizeof msg)) _exit(5);
    }
    _exit(6);
  }
  int status = 0;
  assert_int_equal(waitpid(pid, &status, 0), pid);
  assert_true(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  store *s = open_store(f->db);
  store_counts c = counts_of(s);
  assert_int_equal(c.scenarios, 2);
  assert_int_equal(c.impacts, 2);
  close_store(s);
}

static void test_reset_deletes_rows_and_keeps_schema(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  store_run_info info = make_run_info();
  CHECK(store_run_start(s, &info, NULL, msg, sizeof msg));
  test_scenario t;
  make_scenario(&t, "UR10e", 10.2, "KOLROBOT", 8, 0, 600);
  store_impact_row r = make_impact(7, "");
  store_point(s, &t, &r);
  CHECK(store_begin(s, msg, sizeof msg));
  assert_int_equal(store_reset(s, msg, sizeof msg), STORE_ERR_INVALID); /* not inside a transaction */
  CHECK(store_rollback(s, msg, sizeof msg));
  CHECK(store_reset(s, msg, sizeof msg));
  store_counts c = counts_of(s);
  assert_int_equal(c.runs + c.configurations + c.scenarios + c.impacts + c.conversions + c.permissible_speeds, 0);
  store_point(s, &t, &r); /* the schema is still there */
  close_store(s);
  assert_int_equal(raw_pragma(f->db, "PRAGMA user_version"), STORE_SCHEMA_VERSION);
  assert_int_equal(raw_pragma(f->db, "SELECT count(*) FROM impacts"), 1);
  assert_int_equal(raw_pragma(f->db, "SELECT count(*) FROM impacts WHERE run_id IS NULL"), 1);
}

static void test_read_only_store_and_failing_opens(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  test_scenario t;
  make_scenario(&t, "UR10e", 3.6, "PRMS", 10, 4, 150);
  store_impact_row r = make_impact(3, "");
  store_point(s, &t, &r);
  close_store(s);

  CHECK(store_open_readonly(f->db, &s, msg, sizeof msg));
  store_impact_row back;
  bool found = false;
  CHECK(store_get_impact(s, t.key, &back, &found, msg, sizeof msg));
  assert_true(found);
  char csv[160];
  snprintf(csv, sizeof csv, "%s/out/results.csv", f->dir);
  CHECK(store_export_results_csv(s, csv, msg, sizeof msg)); /* exports work read-only */
  assert_int_equal(store_begin(s, msg, sizeof msg), STORE_ERR_READONLY);
  test_scenario u;
  make_scenario(&u, "UR10e", 3.6, "PRMS", 10, 4, 200);
  msg[0] = '\0';
  assert_int_equal(store_insert_scenario(s, &u.row, NULL, msg, sizeof msg), STORE_ERR_READONLY);
  assert_non_null(strstr(msg, "readonly"));
  assert_int_equal(store_reset(s, msg, sizeof msg), STORE_ERR_READONLY);
  close_store(s);
  assert_int_equal(raw_pragma(f->db, "SELECT count(*) FROM scenarios"), 1);

  /* a missing file is not created read-only */
  char missing[160];
  snprintf(missing, sizeof missing, "%s/missing.sqlite", f->dir);
  s = (store *)1;
  assert_int_equal(store_open_readonly(missing, &s, msg, sizeof msg), STORE_ERR_OPEN);
  assert_null(s);
  assert_non_null(strstr(msg, missing));
  assert_int_equal(access(missing, F_OK), -1);

  /* a folder that does not exist: a clear error, naming the file and the reason */
  char nowhere[160];
  snprintf(nowhere, sizeof nowhere, "%s/no/such/dir/results.sqlite", f->dir);
  assert_int_equal(store_open(nowhere, &s, msg, sizeof msg), STORE_ERR_OPEN);
  assert_null(s);
  assert_non_null(strstr(msg, nowhere));
  assert_non_null(strstr(msg, "No such file or directory"));

  assert_int_equal(store_open(NULL, &s, msg, sizeof msg), STORE_ERR_INVALID);
  assert_int_equal(store_open("", &s, NULL, 0), STORE_ERR_INVALID); /* msg may be NULL */
}

static void test_invalid_rows_and_unknown_keys(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  test_scenario t;
  make_scenario(&t, "UR3e", 2.1, "KOLROBOT", 25, 0, 100);
  assert_int_equal(store_insert_scenario(s, &t.row, NULL, msg, sizeof msg), STORE_ERR_NOT_FOUND); /* no configuration */
  assert_non_null(strstr(msg, "no configuration"));
  CHECK(store_put_configuration(s, &t.config, NULL, msg, sizeof msg));
  t.row.speed_mm_s = NAN;
  assert_int_equal(store_insert_scenario(s, &t.row, NULL, msg, sizeof msg), STORE_ERR_INVALID);
  t.row.speed_mm_s = 100;
  t.row.key = "";
  assert_int_equal(store_insert_scenario(s, &t.row, NULL, msg, sizeof msg), STORE_ERR_INVALID);
  t.row.key = t.key;
  store_impact_row r = make_impact(1, "");
  msg[0] = '\0';
  assert_int_equal(store_insert_impact(s, t.key, &r, NULL, msg, sizeof msg), STORE_ERR_NOT_FOUND);
  assert_non_null(strstr(msg, t.key));
  CHECK(store_insert_scenario(s, &t.row, NULL, msg, sizeof msg));
  store_conversion_row conv = {0};
  assert_int_equal(store_insert_conversion(s, t.key, "missing fixed", &conv, NULL, msg, sizeof msg),
                   STORE_ERR_NOT_FOUND);
  store_speed_row speed = make_speed(t.config_key, (store_method)17, 100, NULL);
  assert_int_equal(store_put_speed(s, &speed, NULL, msg, sizeof msg), STORE_ERR_INVALID);
  assert_int_equal(store_run_finish(s, 42, STORE_RUN_FINISHED, msg, sizeof msg), STORE_ERR_NOT_FOUND);
  assert_int_equal(counts_of(s).scenarios, 1);
  close_store(s);
  assert_int_equal(store_close(NULL, NULL, 0), STORE_OK);
}

static void test_run_metadata(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  store *s = open_store(f->db);
  store_run_row run;
  bool found = true;
  CHECK(store_last_run(s, &run, &found, msg, sizeof msg));
  assert_false(found);
  store_run_info info = make_run_info();
  info.study_hash = "sha256:9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08";
  int64_t id = 0;
  CHECK(store_run_start(s, &info, &id, msg, sizeof msg));
  assert_true(id > 0);
  test_scenario t;
  make_scenario(&t, "UR10e", 3.6, "KOLROBOT", 8, 0, 350);
  store_impact_row r = make_impact(4, "");
  store_point(s, &t, &r);
  CHECK(store_last_run(s, &run, &found, msg, sizeof msg));
  assert_true(found);
  assert_int_equal(run.id, id);
  assert_int_equal(run.status, STORE_RUN_RUNNING);
  assert_string_equal(run.finished_utc, "");
  assert_string_equal(run.study_hash, info.study_hash);
  assert_int_equal(strlen(run.started_utc), 24); /* YYYY-MM-DDTHH:MM:SS.SSSZ */
  assert_int_equal(run.started_utc[23], 'Z');
  CHECK(store_run_finish(s, id, STORE_RUN_INTERRUPTED, msg, sizeof msg));
  CHECK(store_last_run(s, &run, &found, msg, sizeof msg));
  assert_int_equal(run.status, STORE_RUN_INTERRUPTED);
  assert_int_equal(strlen(run.finished_utc), 24);
  assert_int_equal(run.threads, 2);
  assert_string_equal(run.study_path, info.study_path);
  assert_string_equal(run.program_version, "0.1.0");
  assert_string_equal(run.cases_dir, "cases");
  assert_string_equal(run.cases_hash, "sha256:def456");
  assert_string_equal(run.command_line, "pfmd-explorer sweep");
  assert_int_equal(run.physics_version, 1);
  close_store(s);
  char sql[96];
  snprintf(sql, sizeof sql, "SELECT count(*) FROM impacts WHERE run_id = %lld", (long long)id);
  assert_int_equal(raw_pragma(f->db, sql), 1);
}

static void test_names(void **state) {
  (void)state;
  store_method m = STORE_METHOD_FIXED;
  for (int i = 0; i < STORE_METHOD_COUNT; i++) {
    const char *name = store_method_name((store_method)i);
    assert_non_null(name);
    assert_true(store_method_from_name(name, &m));
    assert_int_equal(m, i);
  }
  assert_string_equal(store_method_name(STORE_METHOD_CONVERTED_TRIANGLE), "converted_triangle");
  assert_string_equal(store_method_name(STORE_METHOD_ISO_ANNEX_A), "iso_annex_a");
  assert_null(store_method_name((store_method)STORE_METHOD_COUNT));
  assert_false(store_method_from_name("annex", &m));
  assert_false(store_method_from_name(NULL, &m));
  assert_string_equal(store_run_status_name(STORE_RUN_FINISHED), "finished");
  assert_null(store_run_status_name((store_run_status)9));
  assert_string_equal(store_status_name(STORE_ERR_VERSION), "unknown schema version");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_creates_schema_in_wal_and_reopens, setup, teardown),
      cmocka_unit_test_setup_teardown(test_insert_and_read_back_after_reopen, setup, teardown),
      cmocka_unit_test_setup_teardown(test_resume_keys_and_no_duplicates, setup, teardown),
      cmocka_unit_test_setup_teardown(test_rollback_and_unfinished_transaction_leave_nothing, setup, teardown),
      cmocka_unit_test_setup_teardown(test_kill_9_loses_only_the_point_in_flight, setup, teardown),
      cmocka_unit_test_setup_teardown(test_reset_deletes_rows_and_keeps_schema, setup, teardown),
      cmocka_unit_test_setup_teardown(test_read_only_store_and_failing_opens, setup, teardown),
      cmocka_unit_test_setup_teardown(test_invalid_rows_and_unknown_keys, setup, teardown),
      cmocka_unit_test_setup_teardown(test_run_metadata, setup, teardown),
      cmocka_unit_test(test_names),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
