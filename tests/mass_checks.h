/* tests/mass_checks.h: what the robot-mass tests (test_robot_mass.c, test_urdf.c) share: cmocka checks of a
 * number against its expected value and a deterministic random number. Include after <cmocka.h>. */
#ifndef TESTS_MASS_CHECKS_H
#define TESTS_MASS_CHECKS_H

#include <math.h>

/* Fails unless |actual - expected| <= tolerance * |expected|. */
static inline void assert_rel(double actual, double expected, double tolerance) {
  if (!(fabs(actual - expected) <= tolerance * fabs(expected)))
    fail_msg("expected %.15g, got %.15g (relative tolerance %g)", expected, actual, tolerance);
}

/* Fails unless |actual - expected| <= tolerance. */
static inline void assert_abs(double actual, double expected, double tolerance) {
  if (!(fabs(actual - expected) <= tolerance))
    fail_msg("expected %.15g, got %.15g (tolerance %g)", expected, actual, tolerance);
}

/* A deterministic uniform number in [lo, hi) (a 64-bit linear congruential generator). */
static inline double uniform(unsigned long *seed, double lo, double hi) {
  *seed = *seed * 6364136223846793005UL + 1442695040888963407UL;
  return lo + (hi - lo) * (double)(*seed >> 11) / 9007199254740992.0;
}

#endif
