/* tests/test_store.c: the results store (explorer/store/store.h): schema, inserts and read-back, resume
 * semantics (done keys, no duplicates), transactions (rollback, kill -9 mid-transaction), reset (--fresh),
 * read-only and failing opens, the CSV exports parsed back, and the summary figures. Versions, foreign
 * files, integrity, the plan of a run and the lock: test_store_trust.c. */
#include <errno.h>
#include <ftw.h>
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

static store *open_store(const char *path) {
  char msg[512] = "";
  store *s = NULL;
  CHECK(store_open(path, &s, msg, sizeof msg));
  assert_non_null(s);
  return s;
}

static void close_store(store *s) {
  char msg[512] = "";
  CHECK(store_close(s, msg, sizeof msg));
}

/* A scenario row, its configuration and the keys they are stored under (readable texts here; the sweep
 * hashes its parameters, explorer/study/scenario.c, but any text works). */
typedef struct {
  char key[512], config_key[STORE_KEY_TEXT_SIZE];
  store_configuration config;
  store_scenario_row row;
} test_scenario;

/* A configuration with one parameter, keyed `key`. */
static void make_configuration(store_configuration *c, const char *key, const char *robot, double payload,
                               const char *device, int area, double free_mass) {
  memset(c, 0, sizeof *c);
  snprintf(c->key, sizeof c->key, "%s", key);
  snprintf(c->label, sizeof c->label, "%s", key);
  snprintf(c->robot, sizeof c->robot, "%s", robot);
  snprintf(c->device, sizeof c->device, "%s", device);
  c->payload_kg = payload, c->body_area = area, c->free_mass_kg = free_mass;
  c->parameter_count = 1;
  snprintf(c->parameters[0].name, sizeof c->parameters[0].name, "free_mass_kg");
  c->parameters[0].value = free_mass;
}

static void make_scenario(test_scenario *t, const char *robot, double payload, const char *device, int area,
                          double free_mass, double speed) {
  snprintf(t->config_key, sizeof t->config_key, "%s|%.6g kg|%s|area %d|free %.6g kg", robot, payload, device,
           area, free_mass);
  snprintf(t->key, sizeof t->key, "%s|%.6f mm/s", t->config_key, speed);
  make_configuration(&t->config, t->config_key, robot, payload, device, area, free_mass);
  t->row = (store_scenario_row){.key = t->key, .config_key = t->config_key, .speed_mm_s = speed};
}

/* A permissible speed of the configuration `config_key` (its search keyed the same), no flags. */
static store_speed_row make_speed(const char *config_key, store_method method, double mm_s, const char *note) {
  return (store_speed_row){.speeds_key = config_key, .config_key = config_key, .method = method,
                           .permissible_speed_mm_s = mm_s, .extrapolated = -1, .note = note, .force_limit_N = NAN,
                           .speed_from_mm_s = NAN, .speed_to_mm_s = NAN, .speed_step_mm_s = NAN};
}

/* What a run records, for the tests. */
static store_run_info make_run_info(void) {
  return (store_run_info){.study_name = "seed_test_plan", .study_path = "cases/studies/seed_test_plan.yaml",
                          .study_hash = "sha256:abc123", .cases_dir = "cases", .cases_hash = "sha256:def456",
                          .program_version = "0.1.0", .command_line = "pfmd-explorer sweep", .physics_version = 1,
                          .threads = 2};
}

/* An impact whose numbers derive from `seed`, so rows differ and can be checked. */
static store_impact_row make_impact(double seed, const char *warnings) {
  store_impact_row r = {.peak_force_N = 100 + seed, .peak_time_s = 0.01 * seed, .contact_start_s = 1e-4 * seed,
                        .momentum_Ns = 0.5 + seed / 7, .momentum_triangle_Ns = 0.6 + seed / 9,
                        .contact_duration_s = 0.02 + seed * 1e-3, .energy_error = 1e-6 * seed,
                        .sampled_peak_force_N = 99 + seed, .dt_s = 1e-5, .steps = 1000 + (int64_t)seed};
  snprintf(r.warnings, sizeof r.warnings, "%s", warnings);
  return r;
}

static void assert_same_double(double a, double b) {
  if (isnan(a) && isnan(b)) return;
  if (a != b) fail_msg("got %.17g, expected %.17g", a, b);
}

static void assert_same_impact(const store_impact_row *a, const store_impact_row *b) {
  assert_same_double(a->peak_force_N, b->peak_force_N);
  assert_same_double(a->peak_time_s, b->peak_time_s);
  assert_same_double(a->contact_start_s, b->contact_start_s);
  assert_same_double(a->momentum_Ns, b->momentum_Ns);
  assert_same_double(a->momentum_triangle_Ns, b->momentum_triangle_Ns);
  assert_same_double(a->contact_duration_s, b->contact_duration_s);
  assert_same_double(a->energy_error, b->energy_error);
  assert_same_double(a->sampled_peak_force_N, b->sampled_peak_force_N);
  assert_string_equal(a->warnings, b->warnings);
  assert_same_double(a->dt_s, b->dt_s);
  assert_int_equal(a->steps, b->steps);
}

/* Stores one finished point (scenario + impact) in its own transaction, as the sweep does. */
static void store_point(store *s, const test_scenario *t, const store_impact_row *impact) {
  char msg[512] = "";
  bool existed = true;
  CHECK(store_begin(s, msg, sizeof msg));
  CHECK(store_put_configuration(s, &t->config, NULL, msg, sizeof msg));
  CHECK(store_insert_scenario(s, &t->row, &existed, msg, sizeof msg));
  assert_false(existed);
  CHECK(store_insert_impact(s, t->key, impact, &existed, msg, sizeof msg));
  assert_false(existed);
  CHECK(store_commit(s, msg, sizeof msg));
}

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

/* ---- a small CSV reader (RFC 4180 quoting, no line breaks inside cells) ----------------------- */

#define MAX_CELLS 40
#define MAX_ROWS 64

typedef struct {
  size_t rows;                       /* including the header */
  size_t cells[MAX_ROWS];
  char *cell[MAX_ROWS][MAX_CELLS];
} csv_table;

static void csv_read(const char *path, csv_table *t) {
  memset(t, 0, sizeof *t);
  FILE *fp = fopen(path, "r");
  if (!fp) fail_msg("cannot read %s: %s", path, strerror(errno));
  char line[4096];
  while (fgets(line, sizeof line, fp)) {
    assert_true(t->rows < MAX_ROWS);
    size_t n = strlen(line);
    assert_true(n > 0 && line[n - 1] == '\n');
    line[--n] = '\0';
    size_t row = t->rows++, c = 0;
    const char *p = line;
    for (;;) {
      char cell[1024];
      size_t k = 0;
      if (*p == '"') {
        for (p++;; p++) {
          if (*p == '\0') fail_msg("unterminated quote in %s", line);
          if (*p == '"' && p[1] == '"') cell[k++] = '"', p++;
          else if (*p == '"') {
            p++;
            break;
          } else
            cell[k++] = *p;
        }
      } else {
        while (*p && *p != ',') cell[k++] = *p++;
      }
      cell[k] = '\0';
      assert_true(c < MAX_CELLS);
      t->cell[row][c++] = strdup(cell);
      if (*p == ',') {
        p++;
        continue;
      }
      assert_true(*p == '\0');
      break;
    }
    t->cells[row] = c;
  }
  fclose(fp);
}

static void csv_free(csv_table *t) {
  for (size_t r = 0; r < t->rows; r++)
    for (size_t c = 0; c < t->cells[r]; c++) free(t->cell[r][c]);
}

/* Index of the header column `name`; fails when absent. */
static size_t csv_column(const csv_table *t, const char *name) {
  for (size_t c = 0; c < t->cells[0]; c++)
    if (strcmp(t->cell[0][c], name) == 0) return c;
  fail_msg("no column %s", name);
  return 0;
}

static const char *csv_cell(const csv_table *t, size_t row, const char *name) {
  return t->cell[row][csv_column(t, name)];
}

/* A cell read back as a number, exactly. */
static void assert_cell_double(const csv_table *t, size_t row, const char *name, double expected) {
  const char *cell = csv_cell(t, row, name);
  char *end = NULL;
  double v = strtod(cell, &end);
  if (end == cell || *end) fail_msg("row %zu %s: '%s' is not a number", row, name, cell);
  if (v != expected) fail_msg("row %zu %s: %s, expected %.17g", row, name, cell, expected);
}

static char *read_file(const char *path) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  char *buf = NULL;
  size_t n = 0, cap = 0;
  int ch;
  while ((ch = fgetc(fp)) != EOF) {
    if (n + 2 > cap) {
      cap = cap ? 2 * cap : 4096;
      char *grown = realloc(buf, cap);
      assert_non_null(grown);
      buf = grown;
    }
    buf[n++] = (char)ch;
  }
  fclose(fp);
  if (!buf) buf = calloc(1, 1);
  else buf[n] = '\0';
  return buf;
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

/* The rows of the export and summary tests: 1 fixed and 4 free scenarios of one configuration. */
typedef struct {
  test_scenario fixed, free[4];
  store_conversion_row conv[4];
} export_data;

static void make_export_data(export_data *d) {
  make_scenario(&d->fixed, "UR10e", 3.6, "KOLROBOT", 10, 0, 250);
  static const double masses[4] = {6, 12, 17, 22};
  static const double dx_rel[4] = {0.1, -0.05, 0.2, 0.0}, dx_abs[4] = {10, -5, 20, 0};
  static const double dx_rel_tri[4] = {0.3, 0.1, -0.1, -0.2}, dx_abs_tri[4] = {30, 10, -10, -20};
  for (int i = 0; i < 4; i++) {
    make_scenario(&d->free[i], "UR10e", 3.6, "KOLROBOT", 10, masses[i], 250);
    d->conv[i] = (store_conversion_row){.apparent_mass_kg = 4.25 + i, .apparent_mass_triangle_kg = 4.5 + i,
                                        .factor = 0.1 * (i + 1), .factor_triangle = 0.1 * (i + 1) + 0.05,
                                        .converted_force_N = 100 + dx_abs[i],
                                        .converted_force_triangle_N = 100 + dx_abs_tri[i], .free_force_N = 100,
                                        .dx_rel = dx_rel[i], .dx_abs_N = dx_abs[i],
                                        .dx_rel_triangle = dx_rel_tri[i], .dx_abs_triangle_N = dx_abs_tri[i]};
  }
}

/* Stores the export data; `reverse` stores the points in the opposite order. */
static void store_export_data(store *s, const export_data *d, bool reverse) {
  char msg[512] = "";
  store_run_info info = make_run_info();
  CHECK(store_run_start(s, &info, NULL, msg, sizeof msg)); /* the exports show this run's plan */
  store_impact_row fixed = make_impact(0, "");
  fixed.peak_force_N = 1.0 / 3.0; /* needs 17 digits to read back */
  if (!reverse) store_point(s, &d->fixed, &fixed);
  for (int k = 0; k < 4; k++) {
    int i = reverse ? 3 - k : k;
    store_impact_row r = make_impact(i + 1, i == 1 ? "saturated,time_limit" : "");
    if (i == 2) r.sampled_peak_force_N = NAN;
    if (reverse && k == 0) store_point(s, &d->fixed, &fixed);
    store_point(s, &d->free[i], &r);
    CHECK(store_insert_conversion(s, d->free[i].key, d->fixed.key, &d->conv[i], NULL, msg, sizeof msg));
  }
  const store_method methods[] = {STORE_METHOD_ISO_ANNEX_A, STORE_METHOD_CONVERTED, STORE_METHOD_FIXED};
  for (int k = 0; k < 3; k++) {
    store_method m = methods[reverse ? 2 - k : k];
    store_speed_row row = make_speed(d->fixed.config_key, m, m == STORE_METHOD_CONVERTED ? NAN : 250.5, "a note");
    CHECK(store_put_speed(s, &row, NULL, msg, sizeof msg));
  }
  /* a robot whose quotes need care in CSV */
  static store_configuration odd;
  make_configuration(&odd, "robot \"X\", v2", "robot \"X\", v2", 0.5, "PRMS", 1, 4);
  CHECK(store_put_configuration(s, &odd, NULL, msg, sizeof msg));
  store_speed_row quoted = make_speed(odd.key, STORE_METHOD_FREE, NAN, "none");
  CHECK(store_put_speed(s, &quoted, NULL, msg, sizeof msg));
}

static void test_export_results_csv(void **state) {
  fixture *f = *state;
  char msg[512] = "", path[160];
  export_data d;
  make_export_data(&d);
  store *s = open_store(f->db);
  store_export_data(s, &d, false);
  snprintf(path, sizeof path, "%s/exports/results.csv", f->dir); /* the folder is created */
  CHECK(store_export_results_csv(s, path, msg, sizeof msg));
  close_store(s);

  csv_table t;
  csv_read(path, &t);
  static const char *const header[] = {
      "robot", "payload_kg", "device", "body_area", "free_mass_kg", "speed_mm_s", "peak_force_N", "peak_time_s",
      "contact_start_s", "momentum_Ns", "momentum_triangle_Ns", "contact_duration_s", "energy_error",
      "sampled_peak_force_N", "warnings", "dt_s", "steps", "fixed_peak_force_N", "apparent_mass_kg",
      "apparent_mass_triangle_kg", "factor", "factor_triangle", "converted_force_N", "converted_force_triangle_N",
      "free_force_N", "dx_rel", "dx_abs_N", "dx_rel_triangle", "dx_abs_triangle_N"};
  size_t columns = sizeof header / sizeof header[0];
  assert_int_equal(t.cells[0], columns);
  for (size_t c = 0; c < columns; c++) assert_string_equal(t.cell[0][c], header[c]);
  assert_int_equal(t.rows, 6);
  for (size_t r = 1; r < t.rows; r++) assert_int_equal(t.cells[r], columns);
  /* row 1 is the fixed scenario (free mass 0 sorts first): no conversion */
  assert_string_equal(csv_cell(&t, 1, "robot"), "UR10e");
  assert_string_equal(csv_cell(&t, 1, "payload_kg"), "3.6");
  assert_string_equal(csv_cell(&t, 1, "free_mass_kg"), "0");
  assert_string_equal(csv_cell(&t, 1, "body_area"), "10");
  assert_cell_double(&t, 1, "peak_force_N", 1.0 / 3.0);
  assert_string_equal(csv_cell(&t, 1, "dx_rel"), "");
  assert_string_equal(csv_cell(&t, 1, "fixed_peak_force_N"), "");
  /* rows 2..5: the free masses in order, with their conversions */
  static const double masses[4] = {6, 12, 17, 22};
  for (int i = 0; i < 4; i++) {
    size_t r = (size_t)i + 2;
    store_impact_row imp = make_impact(i + 1, "");
    assert_cell_double(&t, r, "free_mass_kg", masses[i]);
    assert_cell_double(&t, r, "speed_mm_s", 250);
    assert_cell_double(&t, r, "peak_force_N", imp.peak_force_N);
    assert_cell_double(&t, r, "momentum_Ns", imp.momentum_Ns);
    assert_cell_double(&t, r, "momentum_triangle_Ns", imp.momentum_triangle_Ns);
    assert_cell_double(&t, r, "energy_error", imp.energy_error);
    assert_cell_double(&t, r, "steps", (double)imp.steps);
    assert_cell_double(&t, r, "fixed_peak_force_N", 1.0 / 3.0);
    assert_cell_double(&t, r, "apparent_mass_kg", d.conv[i].apparent_mass_kg);
    assert_cell_double(&t, r, "factor", d.conv[i].factor);
    assert_cell_double(&t, r, "factor_triangle", d.conv[i].factor_triangle);
    assert_cell_double(&t, r, "converted_force_triangle_N", d.conv[i].converted_force_triangle_N);
    assert_cell_double(&t, r, "dx_rel", d.conv[i].dx_rel);
    assert_cell_double(&t, r, "dx_abs_N", d.conv[i].dx_abs_N);
    assert_cell_double(&t, r, "dx_rel_triangle", d.conv[i].dx_rel_triangle);
    assert_cell_double(&t, r, "dx_abs_triangle_N", d.conv[i].dx_abs_triangle_N);
  }
  assert_string_equal(csv_cell(&t, 3, "warnings"), "saturated,time_limit"); /* quoted in the file */
  assert_string_equal(csv_cell(&t, 4, "sampled_peak_force_N"), "");          /* NULL: empty */
  assert_string_equal(csv_cell(&t, 2, "warnings"), "");
  csv_free(&t);
  char *text = read_file(path);
  assert_non_null(strstr(text, ",\"saturated,time_limit\","));
  assert_non_null(strstr(text, ",0.1,")); /* shortest form, not 0.10000000000000001 */
  free(text);
  /* no temporary file stays behind */
  char tmp[200];
  snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
  assert_int_equal(access(tmp, F_OK), -1);
}

static void test_export_permissible_speeds_csv(void **state) {
  fixture *f = *state;
  char msg[512] = "", path[160];
  export_data d;
  make_export_data(&d);
  store *s = open_store(f->db);
  store_export_data(s, &d, false);
  snprintf(path, sizeof path, "%s/permissible_speeds.csv", f->dir);
  CHECK(store_export_permissible_speeds_csv(s, path, msg, sizeof msg));
  close_store(s);

  char *text = read_file(path);
  assert_non_null(text);
  const char *expected =
      "robot,payload_kg,device,body_area,free_mass_kg,method,permissible_speed_mm_s,extrapolated,conservative\n"
      "UR10e,3.6,KOLROBOT,10,0,fixed,250.5,,\n"
      "UR10e,3.6,KOLROBOT,10,0,converted,,,\n"
      "UR10e,3.6,KOLROBOT,10,0,iso_annex_a,250.5,,\n"
      "\"robot \"\"X\"\", v2\",0.5,PRMS,1,4,free,,,\n";
  assert_string_equal(text, expected);
  free(text);
  csv_table t;
  csv_read(path, &t);
  assert_int_equal(t.rows, 5);
  assert_string_equal(t.cell[4][0], "robot \"X\", v2");
  assert_string_equal(t.cell[3][6], "250.5");
  assert_string_equal(t.cell[2][6], "");
  csv_free(&t);
}

/* The same rows stored in another order give byte-identical exports and the same summary. */
static void test_exports_do_not_depend_on_insert_order(void **state) {
  fixture *f = *state;
  char msg[512] = "", db2[160], a[160], b[160], sa[160], sb[160];
  export_data d;
  make_export_data(&d);
  snprintf(db2, sizeof db2, "%s/second.sqlite", f->dir);
  snprintf(a, sizeof a, "%s/a.csv", f->dir);
  snprintf(b, sizeof b, "%s/b.csv", f->dir);
  snprintf(sa, sizeof sa, "%s/sa.csv", f->dir);
  snprintf(sb, sizeof sb, "%s/sb.csv", f->dir);
  store *s1 = open_store(f->db), *s2 = open_store(db2);
  store_export_data(s1, &d, false);
  store_export_data(s2, &d, true);
  CHECK(store_export_results_csv(s1, a, msg, sizeof msg));
  CHECK(store_export_results_csv(s2, b, msg, sizeof msg));
  CHECK(store_export_permissible_speeds_csv(s1, sa, msg, sizeof msg));
  CHECK(store_export_permissible_speeds_csv(s2, sb, msg, sizeof msg));
  store_summary x, y;
  CHECK(store_summary_compute(s1, NULL, &x, msg, sizeof msg));
  CHECK(store_summary_compute(s2, NULL, &y, msg, sizeof msg));
  assert_memory_equal(&x, &y, sizeof x);
  close_store(s1);
  close_store(s2);
  char *ta = read_file(a), *tb = read_file(b), *tsa = read_file(sa), *tsb = read_file(sb);
  assert_string_equal(ta, tb);
  assert_string_equal(tsa, tsb);
  free(ta), free(tb), free(tsa), free(tsb);
}

static void test_summary_figures(void **state) {
  fixture *f = *state;
  char msg[512] = "";
  export_data d;
  make_export_data(&d);
  store *s = open_store(f->db);
  store_summary sum;
  CHECK(store_summary_compute(s, NULL, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 0);
  assert_int_equal(sum.momentum.count, 0);
  assert_true(isnan(sum.momentum.mean_dx_rel) && isnan(sum.triangle.share_conservative));
  store_export_data(s, &d, false);
  CHECK(store_summary_compute(s, NULL, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 4);
  assert_int_equal(sum.momentum.count, 4);
  /* dx_rel 0.1, -0.05, 0.2, 0 ; dx_abs 10, -5, 20, 0 ; conservative: 3 of 4 (0 counts) */
  assert_true(fabs(sum.momentum.mean_dx_rel - 0.0625) < 1e-15);
  assert_true(fabs(sum.momentum.mean_dx_abs_N - 6.25) < 1e-12);
  assert_same_double(sum.momentum.share_conservative, 0.75);
  /* triangle: 0.3, 0.1, -0.1, -0.2 ; 30, 10, -10, -20 ; conservative: 2 of 4 */
  assert_true(fabs(sum.triangle.mean_dx_rel - 0.025) < 1e-15);
  assert_true(fabs(sum.triangle.mean_dx_abs_N - 2.5) < 1e-12);
  assert_same_double(sum.triangle.share_conservative, 0.5);

  /* a conversion with an unknown error (NULL) is counted but not averaged */
  test_scenario extra, extra_fixed;
  make_scenario(&extra_fixed, "UR3e", 2.1, "PRMS", 25, 0, 100);
  make_scenario(&extra, "UR3e", 2.1, "PRMS", 25, 4, 100);
  store_impact_row r = make_impact(9, "diverged");
  store_point(s, &extra_fixed, &r);
  store_point(s, &extra, &r);
  store_conversion_row bad = {.dx_rel = NAN, .dx_abs_N = NAN, .dx_rel_triangle = 0.5, .dx_abs_triangle_N = 50};
  CHECK(store_insert_conversion(s, extra.key, extra_fixed.key, &bad, NULL, msg, sizeof msg));
  CHECK(store_summary_compute(s, NULL, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 5);
  assert_int_equal(sum.momentum.count, 4);
  assert_int_equal(sum.triangle.count, 5);
  assert_true(fabs(sum.triangle.share_conservative - 0.6) < 1e-15);

  /* filters */
  store_summary_filter only_prms = {.device = "PRMS"};
  CHECK(store_summary_compute(s, &only_prms, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 1);
  assert_int_equal(sum.momentum.count, 0);
  assert_int_equal(sum.triangle.count, 1);
  store_summary_filter area10 = {.robot = "UR10e", .body_area = 10};
  CHECK(store_summary_compute(s, &area10, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 4);
  store_summary_filter none = {.body_area = 8};
  CHECK(store_summary_compute(s, &none, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 0);
  close_store(s);
}

/* Numbers are written with a '.' whatever the user's locale, and a failed export leaves no file. */
static void test_export_locale_and_failure(void **state) {
  fixture *f = *state;
  char msg[512] = "", path[160];
  export_data d;
  make_export_data(&d);
  store *s = open_store(f->db);
  store_export_data(s, &d, false);
  static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", NULL};
  const char *set = NULL;
  for (int i = 0; names[i] && !set; i++) set = setlocale(LC_NUMERIC, names[i]);
  snprintf(path, sizeof path, "%s/locale.csv", f->dir);
  CHECK(store_export_permissible_speeds_csv(s, path, msg, sizeof msg));
  setlocale(LC_NUMERIC, "C");
  if (!set) print_message("(no decimal-comma locale installed: checked in the C locale only)\n");
  char *text = read_file(path);
  assert_non_null(strstr(text, ",250.5,,\n"));
  free(text);

  /* the parent "folder" is a regular file: the export fails with a message and writes nothing */
  char blocker[160], bad[200];
  snprintf(blocker, sizeof blocker, "%s/plainfile", f->dir);
  FILE *fp = fopen(blocker, "w");
  assert_non_null(fp);
  fclose(fp);
  snprintf(bad, sizeof bad, "%s/results.csv", blocker);
  msg[0] = '\0';
  assert_int_equal(store_export_results_csv(s, bad, msg, sizeof msg), STORE_ERR_IO);
  assert_non_null(strstr(msg, bad));
  assert_int_equal(access(bad, F_OK), -1);
  close_store(s);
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
      cmocka_unit_test_setup_teardown(test_export_results_csv, setup, teardown),
      cmocka_unit_test_setup_teardown(test_export_permissible_speeds_csv, setup, teardown),
      cmocka_unit_test_setup_teardown(test_exports_do_not_depend_on_insert_order, setup, teardown),
      cmocka_unit_test_setup_teardown(test_summary_figures, setup, teardown),
      cmocka_unit_test_setup_teardown(test_export_locale_and_failure, setup, teardown),
      cmocka_unit_test(test_names),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
