/* tests/test_published.c: a study's stored permissible speeds against its published figures
 * (explorer/report/published.h): deviations, gains, the "faster than" claim, tolerance edges, no results. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "explorer/study/cases.h"
#include "explorer/report/published.h"
#include "explorer/study/sweep_plan.h"
#include "explorer/store/method.h"
#include "explorer/store/store.h"

static cases_set set;
static const cases_study *fig2; /* cases/studies/seed_fig2.yaml: fixed 261 mm/s, gains 76 / 74 %, 7 < 18 kg */
static char dir[64], db_path[128], msg[768];

static int setup(void **state) {
  (void)state;
  if (cases_load_all(PFMD_CASES_DIR, &set, msg, sizeof msg) != CASES_OK) return -1;
  fig2 = cases_find_study(&set, "seed_fig2");
  snprintf(dir, sizeof dir, "/tmp/test_published.XXXXXX");
  if (!fig2 || !mkdtemp(dir)) return -1;
  snprintf(db_path, sizeof db_path, "%s/results.sqlite", dir);
  return 0;
}

static int teardown(void **state) {
  (void)state;
  unlink(db_path);
  rmdir(dir);
  cases_free(&set);
  return 0;
}

/* Stores the permissible speed [mm/s] of `method` for the seed_fig2 combination with `free_mass` (and its
 * configuration, under the keys the sweep gives them). */
static void put_speed(store *db, double free_mass, store_method method, double mm_s) {
  sweep_plan plan;
  assert_int_equal(sweep_plan_build(fig2, &plan, msg, sizeof msg), 0);
  for (size_t i = 0; i < plan.comb_count; i++) {
    if (plan.combs[i].free_mass != free_mass) continue;
    static store_configuration config;
    sweep_plan_configuration(&plan, i, &config);
    assert_int_equal(store_put_configuration(db, &config, NULL, msg, sizeof msg), STORE_OK);
    store_speed_row row = {.speeds_key = plan.speeds_keys[i], .config_key = plan.config_keys[i], .method = method,
                           .permissible_speed_mm_s = mm_s, .extrapolated = 0, .force_limit_N = NAN,
                           .speed_from_mm_s = NAN, .speed_to_mm_s = NAN, .speed_step_mm_s = NAN};
    assert_int_equal(store_put_speed(db, &row, NULL, msg, sizeof msg), STORE_OK);
  }
  sweep_plan_free(&plan);
}

/* Compares seed_fig2 with what db holds; expects its four rows in file order. */
static published_row *compare(store *db) {
  published_row *rows = NULL;
  size_t n = 0;
  assert_int_equal(published_compare(fig2, db, &rows, &n, msg, sizeof msg), 0);
  assert_int_equal(n, 4);
  return rows;
}

static void test_no_results_are_not_judged(void **state) {
  (void)state;
  published_row *r = compare(NULL);
  for (int i = 0; i < 4; i++) {
    assert_true(isnan(r[i].reproduced));
    assert_int_equal(r[i].verdict, PUBLISHED_NOT_JUDGED);
  }
  assert_int_equal(r[0].kind, PUBLISHED_SPEED);
  assert_true(fabs(r[0].published - 0.261) < 1e-12);
  assert_int_equal(r[1].kind, PUBLISHED_GAIN);
  assert_int_equal(r[3].kind, PUBLISHED_FASTER);
  free(r);
}

static void test_deviations_and_verdicts(void **state) {
  (void)state;
  store *db = NULL;
  assert_int_equal(store_open(db_path, &db, msg, sizeof msg), STORE_OK);
  put_speed(db, 0, STORE_METHOD_FIXED, 250);                /* -4.2 % against 261: outside 3 % */
  put_speed(db, 18, STORE_METHOD_FREE, 250 * 1.79);         /* gain +79 %: +3 points, within 5 */
  put_speed(db, 18, STORE_METHOD_CONVERTED, 250 * 1.68);    /* gain +68 %: -6 points, outside */
  put_speed(db, 7, STORE_METHOD_FREE, 400);                 /* below the 18 kg speed: claim false */
  published_row *r = compare(db);
  assert_true(fabs(r[0].reproduced - 0.250) < 1e-12);
  assert_true(fabs(r[0].deviation - (250.0 / 261.0 - 1)) < 1e-12);
  assert_int_equal(r[0].verdict, PUBLISHED_OUTSIDE);
  assert_true(fabs(r[1].reproduced - 0.79) < 1e-12 && fabs(r[1].deviation - 0.03) < 1e-12);
  assert_true(fabs(r[1].speed - 0.4475) < 1e-12 && fabs(r[1].base_speed - 0.250) < 1e-12);
  assert_int_equal(r[1].verdict, PUBLISHED_WITHIN);
  assert_true(fabs(r[2].deviation + 0.06) < 1e-12);
  assert_int_equal(r[2].verdict, PUBLISHED_OUTSIDE);
  assert_true(r[3].reproduced == 0 && isnan(r[3].deviation));
  assert_int_equal(r[3].verdict, PUBLISHED_OUTSIDE);
  free(r);
  /* The edges: exactly 3 % and exactly 5 points are within; the claim holds once 7 kg is faster. */
  put_speed(db, 0, STORE_METHOD_FIXED, 261 * 1.03);
  put_speed(db, 18, STORE_METHOD_CONVERTED, 261 * 1.03 * 1.69);
  put_speed(db, 7, STORE_METHOD_FREE, 500);
  put_speed(db, 18, STORE_METHOD_FREE, 499);
  r = compare(db);
  assert_int_equal(r[0].verdict, PUBLISHED_WITHIN);
  assert_true(fabs(r[2].deviation + 0.05) < 1e-9);
  assert_int_equal(r[2].verdict, PUBLISHED_WITHIN);
  assert_int_equal(r[3].verdict, PUBLISHED_WITHIN);
  free(r);
  /* A configuration with no permissible speed (stored as none) is not judged, not a pass. */
  put_speed(db, 18, STORE_METHOD_FREE, NAN);
  r = compare(db);
  assert_int_equal(r[1].verdict, PUBLISHED_NOT_JUDGED);
  assert_int_equal(r[3].verdict, PUBLISHED_NOT_JUDGED);
  free(r);
  assert_int_equal(store_close(db, msg, sizeof msg), STORE_OK);
}

static void test_labels_and_units(void **state) {
  (void)state;
  published_row *r = compare(NULL);
  char label[200];
  published_row_label(&r[1], label, sizeof label);
  assert_string_equal(label, "free PFMD 18 kg: speed gain over the fixed PFMD");
  published_row_label(&r[3], label, sizeof label);
  assert_string_equal(label, "free PFMD 7 kg: force curve below the 18 kg one (higher permissible speed)");
  assert_string_equal(published_row_unit(&r[0]), "mm/s");
  assert_true(fabs(published_row_display(&r[0], 0.261) - 261) < 1e-9);
  assert_string_equal(published_row_unit(&r[1]), "%");
  assert_true(fabs(published_row_display(&r[1], 0.76) - 76) < 1e-9);
  free(r);
}

/* The method table (explorer/store/method.h) the labels above come from: a row per method, and the name
 * lists cases/ validates against. */
static void test_method_table(void **state) {
  (void)state;
  const char *const *names = store_method_names();
  for (int i = 0; i < STORE_METHOD_COUNT; i++) {
    const store_method_info *info = store_method_info_of((store_method)i);
    assert_non_null(info);
    assert_string_equal(names[i], store_method_name((store_method)i));
    assert_ptr_equal(info->name, names[i]);
    assert_true(info->text && info->html_title && info->chart_label);
  }
  assert_null(names[STORE_METHOD_COUNT]);
  assert_null(store_method_info_of((store_method)STORE_METHOD_COUNT));
  const char *const *conversions = store_method_conversion_names();
  assert_string_equal(conversions[0], "converted");
  assert_string_equal(conversions[1], "converted_triangle");
  assert_null(conversions[2]);
  assert_true(store_method_info_of(STORE_METHOD_CONVERTED_TRIANGLE)->conversion);
  assert_false(store_method_info_of(STORE_METHOD_ISO_ANNEX_A)->conversion);
  assert_string_equal(store_method_info_of(STORE_METHOD_FREE)->text, "free PFMD");
  assert_string_equal(store_method_info_of(STORE_METHOD_FREE)->html_title, "free PFMD (simulated)");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_no_results_are_not_judged),
      cmocka_unit_test(test_deviations_and_verdicts),
      cmocka_unit_test(test_labels_and_units),
      cmocka_unit_test(test_method_table),
  };
  return cmocka_run_group_tests_name("published", tests, setup, teardown);
}
