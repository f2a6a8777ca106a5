/* tests/test_trace_read.c: reading force traces (explorer/io/trace_read.h) from fixture files written to a
 * temporary directory: every accepted layout gives the right times [s] and forces [N], every bad file its
 * status and a one-line "FILE:LINE: problem" message, and nothing partial is left in the trace. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "explorer/io/trace_read.h"

static char tmp_dir[512];

static int make_tmp_dir(void **state) {
  (void)state;
  const char *base = getenv("TMPDIR");
  snprintf(tmp_dir, sizeof tmp_dir, "%s/test_trace_read.XXXXXX", base && *base ? base : "/tmp");
  return mkdtemp(tmp_dir) ? 0 : -1;
}

static int remove_tmp_dir(void **state) {
  (void)state;
  DIR *dir = opendir(tmp_dir);
  if (!dir) return -1;
  struct dirent *e;
  char path[1024];
  while ((e = readdir(dir))) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    snprintf(path, sizeof path, "%s/%s", tmp_dir, e->d_name);
    if (remove(path) != 0) rmdir(path);
  }
  closedir(dir);
  return rmdir(tmp_dir);
}

/* Writes `size` bytes of content to tmp_dir/name; returns the path (static storage, 4 in rotation). */
static const char *fixture_n(const char *name, const char *content, size_t size) {
  static char paths[4][1024];
  static int next;
  char *path = paths[next++ % 4];
  snprintf(path, sizeof paths[0], "%s/%s", tmp_dir, name);
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(content, 1, size, f), size);
  assert_int_equal(fclose(f), 0);
  return path;
}

static const char *fixture(const char *name, const char *content) {
  return fixture_n(name, content, strlen(content));
}

/* A trace that already holds samples, to check that a read replaces (or, on error, empties) it. */
static phys_trace used_trace(void) {
  phys_trace tr = {0};
  for (int i = 0; i < 5; i++) assert_int_equal(phys_trace_push(&tr, i, 100 + i), PHYS_OK);
  return tr;
}

static void assert_near(double got, double want) {
  double tol = 1e-12 * fmax(1.0, fabs(want));
  if (!(fabs(got - want) <= tol)) fail_msg("got %.17g, want %.17g", got, want);
}

/* Reads content (as file `name`) with options and checks the n samples (times [s], forces [N]). */
static void expect_trace_opt(const char *name, const char *content, const trace_read_options *opt, size_t n,
                             const double *t, const double *f, trace_read_info *info) {
  const char *path = fixture(name, content);
  phys_trace tr = used_trace();
  char msg[512];
  trace_read_status st = trace_read_file(path, opt, &tr, info, msg, sizeof msg);
  if (st != TRACE_READ_OK) fail_msg("%s: status %d: %s", name, (int)st, msg);
  assert_int_equal(tr.n, n);
  for (size_t i = 0; i < n; i++) {
    assert_near(tr.time[i], t[i]);
    assert_near(tr.force[i], f[i]);
  }
  if (info) assert_int_equal(info->samples, n);
  phys_trace_free(&tr);
}

static void expect_trace(const char *name, const char *content, size_t n, const double *t, const double *f) {
  expect_trace_opt(name, content, NULL, n, t, f, NULL);
}

/* Reads content (as file `name`) and checks the error: status, the prefix "PATH:LINE: ", the fragment, a
 * single line, and an empty trace. */
static void expect_error_opt(const char *name, const char *content, size_t size, const trace_read_options *opt,
                             trace_read_status status, size_t line, const char *fragment) {
  const char *path = fixture_n(name, content, size);
  phys_trace tr = used_trace();
  char msg[512], prefix[1100];
  trace_read_status st = trace_read_file(path, opt, &tr, NULL, msg, sizeof msg);
  if (st != status) fail_msg("%s: status %d, want %d: %s", name, (int)st, (int)status, msg);
  assert_int_equal(tr.n, 0);
  snprintf(prefix, sizeof prefix, "%s:%zu: ", path, line);
  if (strncmp(msg, prefix, strlen(prefix)) != 0) fail_msg("%s: message '%s' does not start '%s'", name, msg, prefix);
  if (!strstr(msg, fragment)) fail_msg("%s: message '%s' lacks '%s'", name, msg, fragment);
  assert_null(strchr(msg, '\n'));
  assert_null(strchr(msg, '\r'));
  phys_trace_free(&tr);
}

static void expect_error_with(const char *name, const char *content, const trace_read_options *opt,
                              trace_read_status status, size_t line, const char *fragment) {
  expect_error_opt(name, content, strlen(content), opt, status, line, fragment);
}

static void expect_error(const char *name, const char *content, trace_read_status status, size_t line,
                         const char *fragment) {
  expect_error_with(name, content, NULL, status, line, fragment);
}

/* ------------------------------------------------------------ accepted ---- */

static void test_comma_decimal_point(void **state) {
  (void)state;
  trace_read_info info;
  const double t[] = {0, 0.0005, 0.001}, f[] = {0, 12.5, 25.25};
  expect_trace_opt("comma.csv", "time_s,force_N\n0,0\n0.0005,12.5\n0.001,25.25\n", NULL, 3, t, f, &info);
  assert_int_equal(info.delimiter, ',');
  assert_int_equal(info.decimal_comma, 0);
  assert_int_equal(info.header_line, 1);
  assert_int_equal(info.time_column, 1);
  assert_int_equal(info.force_column, 2);
  assert_string_equal(info.time_label, "time_s");
  assert_string_equal(info.force_label, "force_N");
  assert_string_equal(info.time_unit, "s");
  assert_string_equal(info.force_unit, "N");
  assert_int_equal(info.time_unit_assumed, 0);
  assert_int_equal(info.force_unit_assumed, 0);
}

static void test_semicolon_decimal_comma(void **state) {
  (void)state;
  trace_read_info info;
  const double t[] = {0, 1e-4, 2e-4}, f[] = {0, 12.5, -0.75};
  expect_trace_opt("kolrobot.csv", "Time [ms];Force [N]\n0,0;0,0\n0,1;12,5\n0,2;-0,75\n", NULL, 3, t, f, &info);
  assert_int_equal(info.delimiter, ';');
  assert_int_equal(info.decimal_comma, 1);
  assert_string_equal(info.time_unit, "ms");
  assert_string_equal(info.time_label, "Time [ms]");
}

static void test_tsv(void **state) {
  (void)state;
  trace_read_info info;
  const double t[] = {0, 5e-4, 1e-3}, f[] = {0, 12.5, 25};
  expect_trace_opt("trace.tsv", "t [ms]\tF [kN]\n0\t0\n0.5\t0.0125\n1.0\t0.025\n", NULL, 3, t, f, &info);
  assert_int_equal(info.delimiter, '\t');
  assert_string_equal(info.force_unit, "kN");
  const double t2[] = {5e-4, 1.5e-3}, f2[] = {1.5, 2.5};
  expect_trace("comma.tsv", "Zeit [ms]\tKraft [N]\n0,5\t1,5\n1,5\t2,5\n", 2, t2, f2);
}

static void test_ms_and_kn(void **state) {
  (void)state;
  const double t[] = {0, 2e-3, 4e-3}, f[] = {100, 200, 1.5};
  expect_trace("ms_kn.csv", "t_ms,force_kN\n0,0.1\n2,0.2\n4,0.0015\n", 3, t, f);
}

/* Every header spelling of the brief, with the scale it implies. */
static void test_header_spellings(void **state) {
  (void)state;
  static const struct {
    const char *header;
    double time_scale, force_scale;
  } cases[] = {
      {"time_s;force_N", 1, 1},
      {"t [ms];F [kN]", 1e-3, 1e3},
      {"Time (s);Force (N)", 1, 1},
      {"time/ms;F/kN", 1e-3, 1e3},
      {"t_ms;force_kN", 1e-3, 1e3},
      {"Zeit [ms];Kraft [N]", 1e-3, 1},
      {"Time [us];Force [daN]", 1e-6, 10},
      {"t [\xC2\xB5s];F [N]", 1e-6, 1},
      {"t [\xCE\xBCs];F [N]", 1e-6, 1},
      {"Zeit in ms;Kraft in N", 1e-3, 1},
      {"TIME [MS];FORCE [KN]", 1e-3, 1e3},
      {"Time [sec];Fz [N]", 1, 1},
      {"t (msec);F_I (N)", 1e-3, 1},
      {"time;force", 1, 1},
      {"\"Time [ms]\";\"Force [N]\"", 1e-3, 1},
      {"Time [ns];Load [N]", 1e-9, 1},
      {"Force (filtered);time_s", 1, 1}, /* columns swapped below: see the data */
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char content[256];
    int swapped = strncmp(cases[i].header, "Force", 5) == 0;
    snprintf(content, sizeof content, "%s\n%s\n%s\n", cases[i].header, swapped ? "2;1" : "1;2",
             swapped ? "4;3" : "3;4");
    const double t[] = {1 * cases[i].time_scale, 3 * cases[i].time_scale};
    const double f[] = {2 * cases[i].force_scale, 4 * cases[i].force_scale};
    expect_trace("spelling.csv", content, 2, t, f);
  }
}

static void test_bom_crlf(void **state) {
  (void)state;
  trace_read_info info;
  const double t[] = {0, 0.001}, f[] = {1.5, 2.5};
  expect_trace_opt("bom.csv", "\xEF\xBB\xBFTime (s);Force (N)\r\n0;1,5\r\n0,001;2,5\r\n\r\n", NULL, 2, t, f, &info);
  assert_string_equal(info.time_label, "Time (s)");
}

static void test_comments_and_blank_lines(void **state) {
  (void)state;
  const double t[] = {0, 0.001}, f[] = {1, 2};
  expect_trace("comments.csv",
               "# exported by a PFMD program\n// device: KOLROBOT\n\n   # indented comment\ntime_s,force_N\n"
               "0,1\n\n# pause\n  \n0.001,2\n,,\n",
               2, t, f);
}

static void test_extra_columns(void **state) {
  (void)state;
  trace_read_info info;
  const double t[] = {0, 1e-4}, f[] = {0, 3.5};
  expect_trace_opt("extra.csv",
                   "Index;Time [ms];Temperature [\302\260C];Force [N];Status\n1;0;22,5;0;ok\n2;0,1;22,5;3,5;ok\n",
                   NULL, 2, t, f, &info);
  assert_int_equal(info.time_column, 2);
  assert_int_equal(info.force_column, 4);
  /* a trailing delimiter makes an empty last column; spreadsheet rows of bare delimiters are blank */
  expect_trace("trailing.csv", "time_s;force_N;\n0;0;\n0,0001;3,5;\n;;\n", 2, t, f);
}

static void test_select_by_name(void **state) {
  (void)state;
  const char *content = "Time [ms];F1 [N];F2 [N]\n0;1;10\n1;2;20\n";
  const double t[] = {0, 1e-3}, f2[] = {10, 20}, f1[] = {1, 2};
  trace_read_options o = trace_read_options_default();
  o.force_column = "F2 [N]";
  expect_trace_opt("two_forces.csv", content, &o, 2, t, f2, NULL);
  o.force_column = "f1"; /* the name without its unit, any case */
  expect_trace_opt("two_forces.csv", content, &o, 2, t, f1, NULL);
  o.time_column = "Time [ms]";
  o.force_column = "F2";
  expect_trace_opt("two_forces.csv", content, &o, 2, t, f2, NULL);
}

static void test_select_by_index(void **state) {
  (void)state;
  trace_read_info info;
  /* names the reader does not recognise; the units still come from the header */
  const char *content = "Channel A [kN];Channel B [ms];Channel C [N]\n0,5;0;7\n1,5;2;8\n";
  trace_read_options o = trace_read_options_default();
  o.time_column = "2";
  o.force_column = "1";
  const double t[] = {0, 2e-3}, f[] = {500, 1500};
  expect_trace_opt("index.csv", content, &o, 2, t, f, &info);
  assert_int_equal(info.time_column, 2);
  assert_int_equal(info.force_column, 1);
  assert_string_equal(info.time_unit, "ms");
  assert_int_equal(info.time_unit_assumed, 0);
  /* an index next to a detected column */
  o.time_column = NULL;
  o.force_column = "3";
  const double t2[] = {0, 0.002}, f2[] = {7, 8};
  expect_trace_opt("index2.csv", "Time [ms];F [N];Fz [N]\n0;1;7\n2;2;8\n", &o, 2, t2, f2, NULL);
}

static void test_headerless_with_columns(void **state) {
  (void)state;
  trace_read_info info;
  trace_read_options o = trace_read_options_default();
  o.time_column = "1";
  o.force_column = "2";
  const double t[] = {0, 0.001, 0.002}, f[] = {0, 12.5, 25};
  expect_trace_opt("headerless.csv", "0;0\n0,001;12,5\n0,002;25\n", &o, 3, t, f, &info);
  assert_int_equal(info.header_line, 0);
  assert_string_equal(info.time_label, "column 1");
  assert_string_equal(info.force_label, "column 2");
  assert_int_equal(info.time_unit_assumed, 1);
  assert_int_equal(info.force_unit_assumed, 1);
  /* units given in the options; columns in any order, extra columns ignored */
  o.time_column = "3";
  o.force_column = "1";
  o.time_unit = "ms";
  o.force_unit = "kN";
  const double t2[] = {0.5e-3, 1.5e-3}, f2[] = {10, 20};
  expect_trace_opt("headerless2.csv", "0.01,99,0.5\n0.02,99,1.5\n", &o, 2, t2, f2, &info);
  assert_string_equal(info.time_unit, "ms");
  assert_string_equal(info.force_unit, "kN");
  /* a first row with NaN is still data, not a header */
  o = trace_read_options_default();
  o.time_column = "1";
  o.force_column = "2";
  expect_error_with("headerless_nan.csv", "0,nan\n1,2\n", &o, TRACE_READ_ERR_NOT_FINITE, 1, "nan");
}

static void test_default_unit_without_header_unit(void **state) {
  (void)state;
  trace_read_info info;
  trace_read_options o = trace_read_options_default();
  o.time_unit = "ms";
  const double t[] = {0, 5e-3}, f[] = {1, 2};
  expect_trace_opt("nounit.csv", "time;force\n0;1\n5;2\n", &o, 2, t, f, &info);
  assert_string_equal(info.time_unit, "ms");
  assert_int_equal(info.time_unit_assumed, 1);
  assert_int_equal(info.force_unit_assumed, 1);
  /* a unit in the header wins over the option */
  const double t2[] = {0, 5}, f2[] = {1, 2};
  expect_trace_opt("unit.csv", "time_s;force\n0;1\n5;2\n", &o, 2, t2, f2, &info);
  assert_int_equal(info.time_unit_assumed, 0);
}

static void test_quoted_cells(void **state) {
  (void)state;
  trace_read_info info;
  /* a comma in a quoted cell of a comma file is a decimal comma: it cannot be a delimiter */
  const double t[] = {0.5, 1}, f[] = {1.25, 2};
  expect_trace_opt("quoted.csv", "\"time_s\",\"force_N\"\n\"0,5\",\"1,25\"\n\"1\", \"2\" \n", NULL, 2, t, f,
                   &info);
  assert_int_equal(info.decimal_comma, 1);
}

static void test_number_forms(void **state) {
  (void)state;
  const double t[] = {-1e-3, 0, 1.5e-3, 2e-3}, f[] = {-0.25, 1e3, 0.5, 25};
  expect_trace("numbers.csv", "time_s,force_N\n-1e-3,-.25\n+0,1E3\n1.5e-3,0.5\n2.0E-03,25.\n", 4, t, f);
}

static void test_replaces_previous_content(void **state) {
  (void)state;
  const char *path = fixture("replace.csv", "time_s,force_N\n0,1\n1,2\n");
  phys_trace tr = used_trace();
  assert_int_equal(trace_read_file(path, NULL, &tr, NULL, NULL, 0), TRACE_READ_OK);
  assert_int_equal(tr.n, 2);
  assert_near(tr.force[1], 2);
  phys_trace_free(&tr);
}

static void test_many_rows(void **state) {
  (void)state;
  size_t n = 50000, size = 40 * n + 64, used = 0;
  char *content = malloc(size);
  assert_non_null(content);
  used += (size_t)snprintf(content, size, "Time [ms];Force [N]\r\n");
  for (size_t i = 0; i < n; i++) used += (size_t)snprintf(content + used, size - used, "%zu,%zu;%zu,5\r\n", i / 10, i % 10, i);
  const char *path = fixture("many.csv", content);
  free(content);
  phys_trace tr = {0};
  char msg[256];
  assert_int_equal(trace_read_file(path, NULL, &tr, NULL, msg, sizeof msg), TRACE_READ_OK);
  assert_int_equal(tr.n, n);
  assert_near(tr.time[n - 1], (double)(n - 1) * 1e-4);
  assert_near(tr.force[n - 1], (double)(n - 1) + 0.5);
  phys_trace_free(&tr);
}

/* The reader does not depend on the process's locale: try one with a decimal comma. */
static void test_locale_independent(void **state) {
  (void)state;
  static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", "fr_FR.utf8", NULL};
  const char *set = NULL;
  for (int i = 0; names[i] && !set; i++) set = setlocale(LC_NUMERIC, names[i]);
  if (!set) skip();
  const double t[] = {0, 0.0005}, f[] = {0, 12.5};
  expect_trace("locale_point.csv", "time_s,force_N\n0,0\n0.0005,12.5\n", 2, t, f);
  expect_trace("locale_comma.csv", "time_s;force_N\n0;0\n0,0005;12,5\n", 2, t, f);
  setlocale(LC_NUMERIC, "C");
}

static void test_stream(void **state) {
  (void)state;
  FILE *in = tmpfile();
  assert_non_null(in);
  fputs("t [ms];F [N]\n0;1\n1;x\n", in);
  rewind(in);
  phys_trace tr = used_trace();
  char msg[256];
  assert_int_equal(trace_read_stream(in, "<stdin>", NULL, &tr, NULL, msg, sizeof msg), TRACE_READ_ERR_NOT_NUMBER);
  assert_string_equal(msg, "<stdin>:3: not a number in column 'F [N]' (force): 'x'");
  assert_int_equal(tr.n, 0);
  fclose(in);
  phys_trace_free(&tr);
}

/* The sample traces of cases/traces/ read back with the parameters their README states. */
static void test_sample_traces(void **state) {
  (void)state;
  char root[1024];
#ifdef PFMD_SOURCE_DIR
  snprintf(root, sizeof root, "%s", PFMD_SOURCE_DIR);
#else
  snprintf(root, sizeof root, "%s", __FILE__);
  char *cut = strstr(root, "tests/test_trace_read.c");
  if (cut) *cut = '\0';
  if (!root[0] || !cut) snprintf(root, sizeof root, ".");
#endif
  static const struct {
    const char *file;
    size_t n;
    double dt, v, k, m, t_c;
    const char *time_unit;
  } cases[] = {
      {"kolrobot_sternum_300mm_s.csv", 1001, 1e-4, 0.3, 25000, 10, 0.00503, "ms"},
      {"prms_abdomen_200mm_s.csv", 301, 5e-4, 0.2, 10000, 8, 0.0102, "s"},
      {"hand_150mm_s.tsv", 251, 2e-4, 0.15, 75000, 4, 0.0041, "ms"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char path[1200], msg[512];
    snprintf(path, sizeof path, "%s/cases/traces/%s", root, cases[i].file);
    if (access(path, R_OK) != 0) skip();
    phys_trace tr = {0};
    trace_read_info info;
    trace_read_status st = trace_read_file(path, NULL, &tr, &info, msg, sizeof msg);
    if (st != TRACE_READ_OK) fail_msg("%s", msg);
    assert_int_equal(tr.n, cases[i].n);
    assert_string_equal(info.time_unit, cases[i].time_unit);
    assert_true(fabs(tr.time[1] - tr.time[0] - cases[i].dt) < 1e-9);
    assert_true(fabs(tr.time[tr.n - 1] - (double)(tr.n - 1) * cases[i].dt) < 1e-9);
    double peak = 0, first = NAN;
    for (size_t j = 0; j < tr.n; j++) {
      if (tr.force[j] > peak) peak = tr.force[j];
      if (isnan(first) && tr.force[j] > 0) first = tr.time[j];
    }
    double want = cases[i].v * sqrt(cases[i].k * cases[i].m);
    if (!(fabs(peak - want) < 1e-3 * want)) fail_msg("%s: peak %g N, want %g N", cases[i].file, peak, want);
    assert_true(first > cases[i].t_c && first <= cases[i].t_c + cases[i].dt + 1e-12);
    phys_trace_free(&tr);
  }
}

/* ------------------------------------------------------- compression tests ---- */

static trace_read_options displacement_options(void) {
  trace_read_options o = trace_read_options_default();
  o.axis = TRACE_READ_DISPLACEMENT;
  return o;
}

/* A displacement column in m, mm or um (each spelling the compression reader of `fit` took), the force in
 * N, kN or daN; times in other columns are ignored. Values are the cell times the unit's factor, bit for
 * bit (x * 1e-3 for mm, as that reader computed them). */
static void test_displacement_units(void **state) {
  (void)state;
  trace_read_options o = displacement_options();
  trace_read_info info;
  double mm[] = {0.25 * 1e-3, 0.5 * 1e-3, 0.75 * 1e-3}, f[] = {6.25, 12.5, 18.75};
  expect_trace_opt("c_mm.csv", "displacement_mm,force_N\n0.25,6.25\n0.5,12.5\n0.75,18.75\n", &o, 3, mm, f, &info);
  assert_string_equal(info.time_label, "displacement_mm");
  assert_string_equal(info.time_unit, "mm");
  assert_int_equal(info.time_unit_assumed, 0);
  assert_string_equal(info.force_unit, "N");
  const char *path = fixture("c_exact.csv", "x [mm];F [kN]\n0.1;0.3\n0.7;0.9\n");
  phys_trace tr = {0};
  assert_int_equal(trace_read_file(path, &o, &tr, NULL, NULL, 0), TRACE_READ_OK);
  assert_true(tr.time[0] == 0.1 * 1e-3 && tr.time[1] == 0.7 * 1e-3); /* not 0.1 / 1e3 */
  assert_true(tr.force[0] == 0.3 * 1e3 && tr.force[1] == 0.9 * 1e3);
  phys_trace_free(&tr);
  static const struct {
    const char *header;
    double scale_x, scale_f;
  } spellings[] = {
      {"displacement_m,force_N", 1, 1},     {"x [um],F [kN]", 1e-6, 1e3},        {"Weg in mm,Kraft in daN", 1e-3, 10},
      {"compression (m),load (N)", 1, 1},   {"s_\xC2\xB5m,force", 1e-6, 1},       {"DEFLECTION_MM,FORCE_KN", 1e-3, 1e3},
      {"travel/mm,f [N]", 1e-3, 1},         {"time_s,stroke [mm],Fz [N]", 1e-3, 1}, {"position (mm),Force ()", 1e-3, 1},
      {"Weg [mm] Kanal 1,Kraft [kN] Kanal 2", 1e-3, 1e3}, /* the unit anywhere, as fit's reader took it */
  };
  for (size_t i = 0; i < sizeof spellings / sizeof spellings[0]; i++) {
    char content[256];
    int with_time = strncmp(spellings[i].header, "time_s", 6) == 0;
    snprintf(content, sizeof content, "%s\n%s1.5,2\n%s2.5,4\n", spellings[i].header, with_time ? "9," : "",
             with_time ? "8," : "");
    const double x[] = {1.5 * spellings[i].scale_x, 2.5 * spellings[i].scale_x};
    const double force[] = {2 * spellings[i].scale_f, 4 * spellings[i].scale_f};
    expect_trace_opt("c_spelling.csv", content, &o, 2, x, force, NULL);
  }
  /* the first displacement and force columns whose units fit are used, the rest ignored */
  const double x2[] = {1e-3, 2e-3}, f2[] = {10, 20};
  expect_trace_opt("c_first.csv", "d_cm,x_mm,compression_mm,force_N,load_N\n9,1,5,10,7\n8,2,6,20,8\n", &o, 2, x2, f2,
                   NULL);
}

static void test_displacement_missing_column(void **state) {
  (void)state;
  trace_read_options o = displacement_options();
  expect_error_with("c_no_disp.csv", "time_s,force_N\n0,1\n1,2\n", &o, TRACE_READ_ERR_AMBIGUOUS, 1,
                    "no displacement column in the header (columns: 'time_s', 'force_N')");
  expect_error_with("c_no_force.csv", "# machine export\ndisplacement_mm,pressure_bar\n0,1\n1,2\n", &o,
                    TRACE_READ_ERR_AMBIGUOUS, 2, "no force column in the header");
  expect_error_with("c_no_header.csv", "0,1\n1,2\n", &o, TRACE_READ_ERR_NO_COLUMNS, 1,
                    "a compression test needs one with a displacement and a force column");
  expect_error_with("c_no_unit.csv", "displacement,force_N\n0,1\n1,2\n", &o, TRACE_READ_ERR_UNIT, 1,
                    "the displacement column 'displacement' has no unit");
  expect_error_with("c_bad_unit.csv", "displacement_cm,force_N\n0,1\n1,2\n", &o, TRACE_READ_ERR_UNIT, 1,
                    "unknown displacement unit 'cm' in column 'displacement_cm' (use m, mm or um)");
  expect_error_with("c_time_unit.csv", "x [s],force_N\n0,1\n1,2\n", &o, TRACE_READ_ERR_UNIT, 1,
                    "unknown displacement unit 's'");
  expect_error_with("c_force_unit.csv", "x_mm,force_mm\n0,1\n1,2\n", &o, TRACE_READ_ERR_UNIT, 1,
                    "unknown force unit 'mm'");
  o.force_column = "2"; /* the columns of a compression test are found by their names */
  expect_error_with("c_option.csv", "x_mm,force_N\n0,1\n1,2\n", &o, TRACE_READ_ERR_OPTION, 0, "--force-column");
}

static void test_displacement_bad_value(void **state) {
  (void)state;
  trace_read_options o = displacement_options();
  expect_error_with("c_value.csv", "displacement_mm,force_N\n0.1,1\n0.2,2\n0.3,abc\n", &o, TRACE_READ_ERR_NOT_NUMBER, 4,
                    "not a number in column 'force_N' (force): 'abc'");
  expect_error_with("c_value2.csv", "x [mm];F [N]\n# zero\n0,1;1\n-;2\n", &o, TRACE_READ_ERR_NOT_NUMBER, 4,
                    "not a number in column 'x [mm]' (displacement): '-'");
  expect_error_with("c_inf.csv", "x_mm,force_N\n0,1\ninf,2\n", &o, TRACE_READ_ERR_NOT_FINITE, 3,
                    "'inf' in column 'x_mm' (displacement) is not a finite number");
  expect_error_with("c_back.csv", "x_mm,force_N\n0,1\n2,2\n1,3\n", &o, TRACE_READ_ERR_TIME_ORDER, 4,
                    "displacement not increasing in column 'x_mm': '1' after '2' on line 3");
  expect_error_with("c_same.csv", "x_mm,force_N\n0,1\n0,2\n", &o, TRACE_READ_ERR_DUPLICATE_TIME, 3,
                    "duplicate displacement '0' in column 'x_mm' (the same as on line 2)");
  expect_error_with("c_one.csv", "x_mm,force_N\n0,1\n", &o, TRACE_READ_ERR_ONE_SAMPLE, 2, "only one sample");
}

/* ---------------------------------------------------------------- errors ---- */

static void test_error_cannot_open(void **state) {
  (void)state;
  char path[1024], msg[512], prefix[1100];
  snprintf(path, sizeof path, "%s/no_such_file.csv", tmp_dir);
  phys_trace tr = used_trace();
  trace_read_info info;
  assert_int_equal(trace_read_file(path, NULL, &tr, &info, msg, sizeof msg), TRACE_READ_ERR_OPEN);
  assert_int_equal(tr.n, 0);
  snprintf(prefix, sizeof prefix, "%s:0: cannot open: ", path);
  assert_int_equal(strncmp(msg, prefix, strlen(prefix)), 0);
  assert_int_equal(info.samples, 0);
  /* a directory opens but cannot be read */
  assert_int_equal(trace_read_file(tmp_dir, NULL, &tr, NULL, msg, sizeof msg), TRACE_READ_ERR_OPEN);
  snprintf(prefix, sizeof prefix, "%s:0: cannot read: ", tmp_dir);
  assert_int_equal(strncmp(msg, prefix, strlen(prefix)), 0);
  assert_int_equal(tr.n, 0);
  phys_trace_free(&tr);
}

static void test_error_empty(void **state) {
  (void)state;
  expect_error("empty.csv", "", TRACE_READ_ERR_EMPTY, 0, "empty file");
  expect_error("comments_only.csv", "# a comment\n\n// another\n", TRACE_READ_ERR_EMPTY, 3, "empty file");
  expect_error("bom_only.csv", "\xEF\xBB\xBF", TRACE_READ_ERR_EMPTY, 1, "empty file");
}

static void test_error_no_data(void **state) {
  (void)state;
  expect_error("header_only.csv", "time_s,force_N\n", TRACE_READ_ERR_NO_DATA, 1, "no data rows");
  expect_error("header_comments.csv", "# x\ntime_s,force_N\r\n\r\n# end\r\n", TRACE_READ_ERR_NO_DATA, 2,
               "no data rows");
}

static void test_error_one_sample(void **state) {
  (void)state;
  expect_error("one.csv", "time_s,force_N\n0,1\n", TRACE_READ_ERR_ONE_SAMPLE, 2, "only one sample");
  expect_error("one_comments.csv", "time_s,force_N\n# c\n0,1\n\n", TRACE_READ_ERR_ONE_SAMPLE, 3, "only one sample");
}

static void test_error_not_number(void **state) {
  (void)state;
  expect_error("abc.csv", "time_s,force_N\n0,0\n0.001,abc\n", TRACE_READ_ERR_NOT_NUMBER, 3,
               "not a number in column 'force_N' (force): 'abc'");
  expect_error("bad_time.csv", "Time [ms];Force [N]\n0;0\n1,2,3;4\n", TRACE_READ_ERR_NOT_NUMBER, 3,
               "column 'Time [ms]' (time): '1,2,3'");
  expect_error("thousands.csv", "Time [ms];Force [N]\n0;0\n1;1.234,5\n", TRACE_READ_ERR_NOT_NUMBER, 3,
               "'1.234,5'");
  expect_error("with_unit.csv", "time_s,force_N\n0,0\n1,12 N\n", TRACE_READ_ERR_NOT_NUMBER, 3, "'12 N'");
  expect_error("hex.csv", "time_s,force_N\n0,0\n1,0x10\n", TRACE_READ_ERR_NOT_NUMBER, 3, "'0x10'");
  expect_error("empty_cell.csv", "time_s,force_N\n0,0\n0.001,\n", TRACE_READ_ERR_NOT_NUMBER, 3,
               "empty cell in column 'force_N'");
  /* a header repeated inside the data (two exports pasted together) */
  expect_error("repeat_header.csv", "time_s,force_N\n0,0\ntime_s,force_N\n1,1\n", TRACE_READ_ERR_NOT_NUMBER, 3,
               "'time_s'");
  trace_read_options o = trace_read_options_default();
  o.time_column = "1";
  o.force_column = "2";
  expect_error_with("headerless_bad.csv", "0;0\n1;x\n", &o, TRACE_READ_ERR_NOT_NUMBER, 2,
                   "not a number in column 2 (force): 'x'");
}

static void test_error_not_finite(void **state) {
  (void)state;
  expect_error("nan.csv", "time_s,force_N\n0,0\n0.001,NaN\n", TRACE_READ_ERR_NOT_FINITE, 3,
               "'NaN' in column 'force_N' (force) is not a finite number");
  expect_error("inf.csv", "time_s,force_N\n0,0\n0.001,-Infinity\n", TRACE_READ_ERR_NOT_FINITE, 3, "'-Infinity'");
  expect_error("inf_time.csv", "time_s,force_N\n0,0\ninf,1\n", TRACE_READ_ERR_NOT_FINITE, 3, "column 'time_s'");
  expect_error("overflow.csv", "time_s,force_N\n0,0\n0.001,1e999\n", TRACE_READ_ERR_NOT_FINITE, 3, "'1e999'");
  expect_error("windows_inf.csv", "Time [ms];Force [N]\n0;0\n1;1,#INF\n", TRACE_READ_ERR_NOT_FINITE, 3, "'1,#INF'");
  expect_error("kn_overflow.csv", "time_s,force_kN\n0,0\n1,1e306\n", TRACE_READ_ERR_NOT_FINITE, 3, "out of range");
}

static void test_error_time_order(void **state) {
  (void)state;
  expect_error("backwards.csv", "time_s,force_N\n0,0\n0.002,1\n0.001,2\n", TRACE_READ_ERR_TIME_ORDER, 4,
               "time not increasing in column 'time_s': '0.001' after '0.002' on line 3");
  expect_error("duplicate.csv", "Time [ms];Force [N]\n0;0\n0,1;1\n# c\n0,10;2\n", TRACE_READ_ERR_DUPLICATE_TIME, 5,
               "duplicate time '0,10' in column 'Time [ms]' (the same as on line 3)");
}

static void test_error_no_header_no_columns(void **state) {
  (void)state;
  expect_error("no_header.csv", "0,0\n0.001,1\n", TRACE_READ_ERR_NO_COLUMNS, 1,
               "no header naming the columns; give --time-column and --force-column");
  expect_error("no_header2.csv", "# comment\n0;0\n0,001;1\n", TRACE_READ_ERR_NO_COLUMNS, 2, "--time-column");
  trace_read_options o = trace_read_options_default();
  o.time_column = "1";
  expect_error_with("no_header3.csv", "0,0\n0.001,1\n", &o, TRACE_READ_ERR_NO_COLUMNS, 1, "--force-column");
  o.force_column = "force";
  expect_error_with("no_header4.csv", "0,0\n0.001,1\n", &o, TRACE_READ_ERR_COLUMN, 1,
                   "--force-column 'force': the file has no header");
  expect_error("one_column.csv", "time_s force_N\n0 1\n1 2\n", TRACE_READ_ERR_NO_COLUMNS, 1, "one column only");
}

static void test_error_unknown_unit(void **state) {
  (void)state;
  expect_error("unit_min.csv", "time [min],force [N]\n0,0\n1,1\n", TRACE_READ_ERR_UNIT, 1,
               "unknown time unit 'min' in column 'time [min]' (use s, ms, us or ns)");
  expect_error("unit_lbf.csv", "Time [ms];Force [lbf]\n0;0\n1;1\n", TRACE_READ_ERR_UNIT, 1,
               "unknown force unit 'lbf' in column 'Force [lbf]' (use N, kN or daN)");
  expect_error("unit_lbf2.csv", "time_s,force_lbf\n0,0\n1,1\n", TRACE_READ_ERR_UNIT, 1, "'lbf'");
  expect_error("unit_h.csv", "Time (h);Force (N)\n0;0\n1;1\n", TRACE_READ_ERR_UNIT, 1, "'h'");
  expect_error("unit_xyz.csv", "t [s];F [xyz]\n0;0\n1;1\n", TRACE_READ_ERR_UNIT, 1, "unknown force unit 'xyz'");
  expect_error("unit_kind.csv", "t [N];F [N]\n0;0\n1;1\n", TRACE_READ_ERR_UNIT, 1, "unknown time unit 'N'");
  expect_error("unit_kind2.csv", "t [s];F [ms]\n0;0\n1;1\n", TRACE_READ_ERR_UNIT, 1, "unknown force unit 'ms'");
  /* a chosen column is checked too */
  trace_read_options o = trace_read_options_default();
  o.force_column = "3";
  expect_error_with("unit_chosen.csv", "t [s];F [N];G [mV]\n0;0;0\n1;1;1\n", &o, TRACE_READ_ERR_UNIT, 1,
                   "'mV'");
}

static void test_error_ambiguous_header(void **state) {
  (void)state;
  expect_error("two_forces.csv", "Time [ms];F1 [N];F2 [N]\n0;1;10\n1;2;20\n", TRACE_READ_ERR_AMBIGUOUS, 1,
               "ambiguous header: 2 force columns ('F1 [N]', 'F2 [N]'); choose one with --force-column");
  expect_error("two_times.csv", "t [s];t [ms];F [N]\n0;0;1\n1;1;2\n", TRACE_READ_ERR_AMBIGUOUS, 1,
               "2 time columns");
  expect_error("no_force.csv", "time_s,pressure_bar\n0,1\n1,2\n", TRACE_READ_ERR_AMBIGUOUS, 1,
               "no force column recognised in the header (columns: 'time_s', 'pressure_bar'); give it with "
               "--force-column");
  expect_error("no_time.csv", "# c\nindex;force_N\n0;1\n1;2\n", TRACE_READ_ERR_AMBIGUOUS, 2, "--time-column");
}

static void test_error_bad_column_option(void **state) {
  (void)state;
  const char *content = "Time [ms];F1 [N];F2 [N]\n0;1;10\n1;2;20\n";
  trace_read_options o = trace_read_options_default();
  o.force_column = "F3";
  expect_error_with("col_name.csv", content, &o, TRACE_READ_ERR_COLUMN, 1,
                   "--force-column 'F3': no such column in the header (columns: 'Time [ms]', 'F1 [N]', 'F2 [N]')");
  o.force_column = "4";
  expect_error_with("col_range.csv", content, &o, TRACE_READ_ERR_COLUMN, 1,
                   "--force-column 4 is out of range: the header has 3 columns");
  o.time_column = "1";
  o.force_column = "Time";
  expect_error_with("col_same.csv", content, &o, TRACE_READ_ERR_COLUMN, 1, "the same column 1");
  o.time_column = NULL;
  o.force_column = "1"; /* the time column is then looked for among the others */
  expect_error_with("col_taken.csv", content, &o, TRACE_READ_ERR_AMBIGUOUS, 1, "no time column");
  o.force_column = "0";
  expect_error_with("col_zero.csv", content, &o, TRACE_READ_ERR_OPTION, 0, "--force-column 0");
  o.force_column = "";
  expect_error_with("col_empty.csv", content, &o, TRACE_READ_ERR_OPTION, 0, "--force-column is empty");
  o = trace_read_options_default();
  o.time_unit = "min";
  expect_error_with("opt_unit.csv", content, &o, TRACE_READ_ERR_OPTION, 0, "default time unit 'min'");
  o = trace_read_options_default();
  o.force_unit = "ms";
  expect_error_with("opt_unit2.csv", content, &o, TRACE_READ_ERR_OPTION, 0, "default force unit 'ms'");
}

static void test_error_missing_cell(void **state) {
  (void)state;
  expect_error("short_row.csv", "time_s;force_N\n0;1\n0,001\n", TRACE_READ_ERR_MISSING_CELL, 3,
               "missing cell: the row has 1 cell, so no column 'force_N' (force) (delimiter ';')");
  expect_error("wrong_delim.csv", "Time [ms]\tForce [N]\n0,0;1,0\n", TRACE_READ_ERR_MISSING_CELL, 2,
               "delimiter tab");
}

static void test_error_encoding(void **state) {
  (void)state;
  static const char utf16[] = "\xFF\xFEt\0,\0F\0\n\0";
  expect_error_opt("utf16.csv", utf16, sizeof utf16 - 1, NULL, TRACE_READ_ERR_ENCODING, 1, "UTF-16");
  static const char nul[] = "time_s,force_N\n0,0\n1\0,1\n";
  expect_error_opt("nul.csv", nul, sizeof nul - 1, NULL, TRACE_READ_ERR_ENCODING, 3, "NUL byte");
  expect_error("cr_only.csv", "time_s,force_N\r0,0\r1,1\r", TRACE_READ_ERR_ENCODING, 1, "carriage return");
}

/* A row with more cells than the header, or fewer (even when the columns read are there), is an error at its
 * line: a fourth cell used to be ignored and the second taken as the force. Headerless files compare with the
 * first data row. */
static void test_error_cell_count(void **state) {
  (void)state;
  expect_error("extra_cell.csv", "time_s,force_N\n0,0\n0.001,1,5\n", TRACE_READ_ERR_EXTRA_CELL, 3,
               "the row has 3 cells, the header 2 (delimiter ',')");
  /* a German export read with the wrong separator: "0,5;12,5;0" is three cells under a two-cell header */
  expect_error("de_extra.csv", "Zeit [ms];Kraft [N]\n0;0\n0,5;12,5;0\n", TRACE_READ_ERR_EXTRA_CELL, 3, "3 cells");
  expect_error("four_cells.csv", "t [ms],F [N],x [mm]\n0,0,0\n1,2,3,4\n", TRACE_READ_ERR_EXTRA_CELL, 3,
               "4 cells, the header 3");
  expect_error("short_unused.csv", "t [ms],F [N],x [mm]\n0,0,0\n1,2\n", TRACE_READ_ERR_MISSING_CELL, 3,
               "the row has 2 cells, the header 3");
  trace_read_options o = trace_read_options_default();
  o.time_column = "1";
  o.force_column = "2";
  expect_error_with("headerless_extra.csv", "0,0\n1,2\n2,3,4\n", &o, TRACE_READ_ERR_EXTRA_CELL, 3,
                    "3 cells, the first row 2");
}

/* Lines, files and sample counts are bounded: a line longer than TRACE_READ_MAX_LINE, /dev/zero (NUL bytes,
 * no line end), more bytes or rows than the options allow. */
static void test_error_limits(void **state) {
  (void)state;
  size_t n = TRACE_READ_MAX_LINE + 100;
  char *big = malloc(n + 32);
  assert_non_null(big);
  strcpy(big, "time_s,force_N\n0,");
  size_t used = strlen(big);
  memset(big + used, '1', n);
  strcpy(big + used + n, "\n");
  char want[64];
  snprintf(want, sizeof want, "line longer than %d bytes", TRACE_READ_MAX_LINE);
  expect_error("long_line.csv", big, TRACE_READ_ERR_LINE_TOO_LONG, 2, want);
  /* a comment of exactly TRACE_READ_MAX_LINE bytes (CR LF after it) is still a line */
  big[0] = '#';
  memset(big + 1, 'x', TRACE_READ_MAX_LINE - 1);
  strcpy(big + TRACE_READ_MAX_LINE, "\r\ntime_s,force_N\n0,0\n0.001,1\n");
  const double t2[] = {0, 0.001}, f2[] = {0, 1};
  expect_trace("max_line.csv", big, 2, t2, f2);
  free(big);
  phys_trace tr = used_trace();
  char msg[512];
  assert_int_equal(trace_read_file("/dev/zero", NULL, &tr, NULL, msg, sizeof msg), TRACE_READ_ERR_ENCODING);
  assert_non_null(strstr(msg, "/dev/zero:1: NUL byte"));
  assert_int_equal(tr.n, 0);
  phys_trace_free(&tr);
  trace_read_options o = trace_read_options_default();
  o.max_bytes = 40;
  const char *rows = "time_s,force_N\n0,0\n0.001,1\n0.002,2\n0.003,3\n0.004,4\n";
  expect_error_with("bytes.csv", rows, &o, TRACE_READ_ERR_TOO_LARGE, 5, "file larger than 40 bytes");
  o = trace_read_options_default();
  o.max_samples = 3;
  expect_error_with("samples.csv", rows, &o, TRACE_READ_ERR_TOO_LARGE, 5, "more than 3 samples");
  o.max_samples = 5;
  const double t[] = {0, 0.001, 0.002, 0.003, 0.004}, f[] = {0, 1, 2, 3, 4};
  expect_trace_opt("samples_ok.csv", rows, &o, 5, t, f, NULL);
}

/* A long cell is cut in the message, control characters shown as '?', a small buffer is not overrun,
 * and msg may be NULL. */
static void test_error_message_bounds(void **state) {
  (void)state;
  const char *path = fixture("long.csv",
                             "time_s,force_N\n0,0\n1,abcdefghijklmnopqrstuvwxyzabcdefghijklmnopqrstuvwxyz\x01\n");
  phys_trace tr = used_trace();
  char msg[512];
  assert_int_equal(trace_read_file(path, NULL, &tr, NULL, msg, sizeof msg), TRACE_READ_ERR_NOT_NUMBER);
  assert_non_null(strstr(msg, "'abcdefghijklmnopqrstuvwxyzabcdefghijklmn...'"));
  char small[16];
  memset(small, 'x', sizeof small);
  assert_int_equal(trace_read_file(path, NULL, &tr, NULL, small, sizeof small), TRACE_READ_ERR_NOT_NUMBER);
  assert_int_equal(strlen(small), sizeof small - 1);
  assert_int_equal(trace_read_file(path, NULL, &tr, NULL, NULL, 0), TRACE_READ_ERR_NOT_NUMBER);
  assert_int_equal(tr.n, 0);
  path = fixture("ctrl.csv", "time_s,force_N\n0,0\n1,a\x01\x1b\n");
  assert_int_equal(trace_read_file(path, NULL, &tr, NULL, msg, sizeof msg), TRACE_READ_ERR_NOT_NUMBER);
  assert_non_null(strstr(msg, "'a\?\?'"));
  phys_trace_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_comma_decimal_point),
      cmocka_unit_test(test_semicolon_decimal_comma),
      cmocka_unit_test(test_tsv),
      cmocka_unit_test(test_ms_and_kn),
      cmocka_unit_test(test_header_spellings),
      cmocka_unit_test(test_bom_crlf),
      cmocka_unit_test(test_comments_and_blank_lines),
      cmocka_unit_test(test_extra_columns),
      cmocka_unit_test(test_select_by_name),
      cmocka_unit_test(test_select_by_index),
      cmocka_unit_test(test_headerless_with_columns),
      cmocka_unit_test(test_default_unit_without_header_unit),
      cmocka_unit_test(test_quoted_cells),
      cmocka_unit_test(test_number_forms),
      cmocka_unit_test(test_replaces_previous_content),
      cmocka_unit_test(test_many_rows),
      cmocka_unit_test(test_locale_independent),
      cmocka_unit_test(test_stream),
      cmocka_unit_test(test_sample_traces),
      cmocka_unit_test(test_displacement_units),
      cmocka_unit_test(test_displacement_missing_column),
      cmocka_unit_test(test_displacement_bad_value),
      cmocka_unit_test(test_error_cannot_open),
      cmocka_unit_test(test_error_empty),
      cmocka_unit_test(test_error_no_data),
      cmocka_unit_test(test_error_one_sample),
      cmocka_unit_test(test_error_not_number),
      cmocka_unit_test(test_error_not_finite),
      cmocka_unit_test(test_error_time_order),
      cmocka_unit_test(test_error_no_header_no_columns),
      cmocka_unit_test(test_error_unknown_unit),
      cmocka_unit_test(test_error_ambiguous_header),
      cmocka_unit_test(test_error_bad_column_option),
      cmocka_unit_test(test_error_missing_cell),
      cmocka_unit_test(test_error_encoding),
      cmocka_unit_test(test_error_message_bounds),
      cmocka_unit_test(test_error_cell_count),
      cmocka_unit_test(test_error_limits),
  };
  return cmocka_run_group_tests(tests, make_tmp_dir, remove_tmp_dir);
}
