/* tests/test_units.c: units_parse and units_convert (explorer/cli/units.h) against hand-computed SI values,
 * and the inputs they must reject. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "explorer/cli/units.h"

/* One accepted input: text, SI unit, bare-number unit, expected SI value. */
typedef struct {
  const char *text, *si_unit, *bare_unit;
  double expected;
} accepted_case;

/* One rejected input and a fragment its message must contain. */
typedef struct {
  const char *text, *si_unit, *bare_unit, *fragment;
} rejected_case;

static int setup(void **state) {
  char msg[256] = "";
  units_system *sys = units_create(msg, sizeof msg);
  if (!sys) fprintf(stderr, "units_create: %s\n", msg);
  *state = sys;
  return sys ? 0 : -1;
}

static int teardown(void **state) {
  units_free(*state);
  return 0;
}

/* Asserts |a - b| <= 1e-12 |b| (exact up to the database's decimal factors). */
static void assert_close(double a, double b, const char *text) {
  if (!(fabs(a - b) <= 1e-12 * fabs(b) + 1e-300)) fail_msg("'%s': got %.17g, expected %.17g", text, a, b);
}

static void test_accepts_units_and_bare_numbers(void **state) {
  static const accepted_case cases[] = {
      {"300mm/s", "m/s", "mm/s", 0.3},     {"0.3m/s", "m/s", "mm/s", 0.3},
      {"0.3 m/s", "m/s", "mm/s", 0.3},     {"  300 mm/s  ", "m/s", "mm/s", 0.3},
      {"10in/s", "m/s", "mm/s", 0.254},    {"300", "m/s", "mm/s", 0.3},
      {"-3", "m/s", "mm/s", -0.003},       {"+.5", "m/s", "mm/s", 0.0005},
      {"25N/mm", "N/m", "N/mm", 25000.0},  {"25", "N/m", "N/mm", 25000.0},
      {"25 kN/m", "N/m", "N/mm", 25000.0}, {"17kg", "kg", "kg", 17.0},
      {"500g", "kg", "kg", 0.5},           {"17", "kg", "kg", 17.0},
      {"2N", "N", "N", 2.0},               {"5lbf", "N", "N", 5 * 4.4482216152605},
      {"1e-4s", "s", "s", 1e-4},           {"10", "s", "ms", 0.01},
      {"2.5E+1ms", "s", "ms", 0.025},      {"50N s/m", "N s/m", "N s/m", 50.0},
      {"50 N.s/m", "N s/m", "N s/m", 50.0}, {"2m/s^2", "m/s^2", "m/s^2", 2.0},
      {"2 m s-2", "m/s^2", "m/s^2", 2.0},  {"1.5", "1", "1", 1.5},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const accepted_case *c = &cases[i];
    double value = NAN;
    char msg[256] = "";
    units_status st = units_parse(*state, c->text, c->si_unit, c->bare_unit, &value, msg, sizeof msg);
    if (st != UNITS_OK) fail_msg("'%s' rejected: %s", c->text, msg);
    assert_close(value, c->expected, c->text);
  }
}

static void test_rejects_bad_text(void **state) {
  static const rejected_case cases[] = {
      {"", "m/s", "mm/s", "empty"},
      {"   ", "m/s", "mm/s", "empty"},
      {"abc", "m/s", "mm/s", "not a finite decimal number"},
      {"mm/s", "m/s", "mm/s", "not a finite decimal number"},
      {"3kg", "m/s", "mm/s", "expected a speed such as 300mm/s"},
      {"5N", "kg", "kg", "expected a mass"},
      {"nan", "m/s", "mm/s", "not a finite"},
      {"NaN", "m/s", "mm/s", "not a finite"},
      {"inf", "m/s", "mm/s", "not a finite"},
      {"-infinity", "m/s", "mm/s", "not a finite"},
      {"0x10", "m/s", "mm/s", "unknown unit"},
      {"1e999", "m/s", "mm/s", "not a finite"},
      {"1.5.3mm/s", "m/s", "mm/s", "junk after the number"},
      {"5 mm/s x", "m/s", "mm/s", "unknown unit"},
      {"5 mm/s 2", "m/s", "mm/s", "a number inside the unit"},
      {"1N/m^1.5", "N/m", "N/mm", "a number inside the unit"},
      {"5 furlongz/s", "m/s", "mm/s", "unknown unit"},
      {"5,3mm/s", "m/s", "mm/s", "junk after the number"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const rejected_case *c = &cases[i];
    double value = 0;
    char msg[256] = "";
    units_status st = units_parse(*state, c->text, c->si_unit, c->bare_unit, &value, msg, sizeof msg);
    if (st != UNITS_ERR_INVALID) fail_msg("'%s' accepted as %g (status %d)", c->text, value, (int)st);
    if (!strstr(msg, c->fragment)) fail_msg("'%s': message '%s' lacks '%s'", c->text, msg, c->fragment);
  }
}

static void test_rejects_null_and_tolerates_null_msg(void **state) {
  double value = 0;
  assert_int_equal(units_parse(*state, NULL, "m/s", "mm/s", &value, NULL, 0), UNITS_ERR_INVALID);
  assert_int_equal(units_parse(*state, "3kg", "m/s", "mm/s", &value, NULL, 0), UNITS_ERR_INVALID);
}

static void test_program_unit_mismatch_is_a_system_error(void **state) {
  double value = 0;
  char msg[256] = "";
  /* a bare number whose documented unit is not of the target's kind is the program's fault */
  assert_int_equal(units_parse(*state, "3", "m/s", "kg", &value, msg, sizeof msg), UNITS_ERR_SYSTEM);
}

static void test_convert(void **state) {
  double out = 0;
  char msg[256] = "";
  assert_int_equal(units_convert(*state, 0.3, "m/s", "mm/s", &out, msg, sizeof msg), UNITS_OK);
  assert_close(out, 300.0, "0.3 m/s in mm/s");
  assert_int_equal(units_convert(*state, 25000, "N/m", "N/mm", &out, msg, sizeof msg), UNITS_OK);
  assert_close(out, 25.0, "25000 N/m in N/mm");
  assert_int_equal(units_convert(*state, 1, "kg", "m/s", &out, msg, sizeof msg), UNITS_ERR_SYSTEM);
  assert_non_null(strstr(msg, "cannot convert"));
  assert_int_equal(units_convert(*state, 1, "furlongz", "m", &out, msg, sizeof msg), UNITS_ERR_SYSTEM);
  assert_non_null(strstr(msg, "unknown unit"));
}

static void test_kind_phrase(void **state) {
  (void)state;
  assert_string_equal(units_kind_phrase("m/s"), "a speed such as 300mm/s");
  assert_string_equal(units_kind_phrase("N/m"), "a stiffness such as 25N/mm");
  assert_non_null(units_kind_phrase("furlong/fortnight"));
  assert_non_null(units_kind_phrase(NULL));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_accepts_units_and_bare_numbers),
      cmocka_unit_test(test_rejects_bad_text),
      cmocka_unit_test(test_rejects_null_and_tolerates_null_msg),
      cmocka_unit_test(test_program_unit_mismatch_is_a_system_error),
      cmocka_unit_test(test_convert),
      cmocka_unit_test(test_kind_phrase),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
