/* tests/test_stop_phase.c: the worst phase's trip of a cycled force check (physics/stop_phase.h) against
 * closed forms: a steady crossing trips one cycle later whatever the cycle's origin; a transient shorter
 * than a cycle trips nothing alone and shortens a later trip by the phases it covered, no more; the step
 * split into above / below the threshold; the gaps kept within capacity on the safe side. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "physics/stop_phase.h"

static const double T = 2e-3; /* the UR e-Series' 500 Hz */

static void assert_close(double a, double b, double tolerance) {
  if (!(fabs(a - b) <= tolerance)) fail_msg("%.17g is not %.17g", a, b);
}

/* Feeds [from, to] in steps of dt as "at or above"; returns the trip or NAN. */
static double feed(stop_phase *s, double from, double to, double dt) {
  for (double a = from; a < to; a += dt) {
    double trip = stop_phase_cover(s, a, fmin(a + dt, to));
    if (!isnan(trip)) return trip;
  }
  return NAN;
}

/* A force above the threshold from t_c on: the trip at t_c + T, for any origin and any step. */
static void test_steady_crossing(void **state) {
  (void)state;
  const double origins[] = {0, 0.37e-3, 1.9e-3, -5.3e-3}, steps[] = {1e-6, 64e-6, 0.7e-3, 2e-3};
  for (size_t i = 0; i < sizeof origins / sizeof *origins; i++)
    for (size_t j = 0; j < sizeof steps / sizeof *steps; j++)
      for (double tc = 3e-3; tc < 7e-3; tc += 0.23e-3) {
        stop_phase s;
        stop_phase_init(&s, T, origins[i]);
        assert_close(feed(&s, tc, tc + 5 * T, steps[j]), tc + T, 1e-12);
      }
}

/* A transient above the threshold for d < T covers d of the cycle: alone it trips nothing; a steady crossing
 * later trips at t_c + T less the part of [t_c, t_c + T) (mod T) the transient had covered already. */
static void test_transient(void **state) {
  (void)state;
  stop_phase s;
  stop_phase_init(&s, T, 0);
  assert_true(isnan(feed(&s, 1.5e-3, 2.0e-3, 10e-6)));    /* phases [1.5, 2) ms */
  assert_true(isnan(feed(&s, 2.2e-3, 2.9e-3, 10e-6)));    /* phases [0.2, 0.9) ms */
  assert_int_equal(s.gaps, 2);                            /* [0, 0.2) and [0.9, 1.5) ms */
  /* steady from 4.0 ms (phase 0): [0, 0.2) by 4.2, [0.9, 1.5) by 5.5 ms, the rest was covered */
  assert_close(feed(&s, 4.0e-3, 9e-3, 1e-6), 5.5e-3, 1e-12);
  stop_phase_init(&s, T, 0);
  assert_true(isnan(feed(&s, 0.1e-3, 0.6e-3, 10e-6)));    /* phases [0.1, 0.6) ms: passed first */
  assert_close(feed(&s, 4.0e-3, 9e-3, 1e-6), 6.0e-3, 1e-12); /* the last gap, [0.6, 2) ms, closes at 6.0 */
}

/* The part of a step at or above the threshold, the force linear in the step. */
static void test_above(void **state) {
  (void)state;
  double a, b;
  assert_int_equal(stop_phase_above(0, 10, 1, 20, 50, &a, &b), 0);
  assert_int_equal(stop_phase_above(0, 60, 1, 70, 50, &a, &b), 1);
  assert_close(a, 0, 0), assert_close(b, 1, 0);
  assert_int_equal(stop_phase_above(0, 40, 2, 60, 50, &a, &b), 1); /* rising through at t = 1 */
  assert_close(a, 1, 1e-15), assert_close(b, 2, 0);
  assert_int_equal(stop_phase_above(0, 60, 2, 40, 50, &a, &b), 1); /* falling through at t = 1 */
  assert_close(a, 0, 0), assert_close(b, 1, 1e-15);
}

/* Many short transients at distinct phases: at most STOP_PHASE_GAPS gaps are kept, by uncovering (a later
 * trip, never an earlier one), and a steady crossing still trips within a cycle. */
static void test_capacity(void **state) {
  (void)state;
  stop_phase s;
  stop_phase_init(&s, T, 0);
  for (int k = 0; k < 40; k++) { /* 40 knocks of 10 us, 37 us apart in phase */
    double t = 10 * T + k * (T + 37e-6);
    assert_true(isnan(stop_phase_cover(&s, t, t + 10e-6)));
    assert_true(s.gaps >= 1 && s.gaps <= STOP_PHASE_GAPS);
  }
  double tc = 200 * T + 0.3e-3, trip = feed(&s, tc, tc + 3 * T, 1e-6);
  assert_true(trip > tc && trip <= tc + T + 1e-12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_steady_crossing),
      cmocka_unit_test(test_transient),
      cmocka_unit_test(test_above),
      cmocka_unit_test(test_capacity),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
