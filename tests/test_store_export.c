/* tests/test_store_export.c: the results store's CSV exports (results.csv, permissible_speeds.csv) parsed
 * back, their independence of insert order, locale and failure, and the summary figures. */
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "explorer/store/store.h"
#include "store_fixture.h"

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

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_export_results_csv, setup, teardown),
      cmocka_unit_test_setup_teardown(test_export_permissible_speeds_csv, setup, teardown),
      cmocka_unit_test_setup_teardown(test_exports_do_not_depend_on_insert_order, setup, teardown),
      cmocka_unit_test_setup_teardown(test_summary_figures, setup, teardown),
      cmocka_unit_test_setup_teardown(test_export_locale_and_failure, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
