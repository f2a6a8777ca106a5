/* tests/test_linear_speed.c: the permissible speed of a model linear in the speed (physics/linearity.h) from
 * one simulated point, against the root finding of explorer/sweep/speed_search.c on the same simulations:
 * - the linear configurations (rigid and two-mass robots, fixed and free, a structured free body, a
 *   compliant mount, the automatic and a fixed step, both end rules): peak and p scale with v; the
 *   shortcut's speed of fixed, free, converted and converted_triangle is the root-found one to the
 *   search's tolerance, and a simulation at it gives peak = limit to 2e-9 relative, never above;
 * - the predicate is false, each with its reason, for the stop drive, guide friction (sliding or static
 *   only), gravity, Hunt-Crossley and tabulated pads, an absolute onset threshold and a device's recording
 *   (and there the force is indeed not proportional: F / v moves between two speeds); a fixed PFMD's
 *   friction is moot;
 * - the search falls back to root finding when the known points are not proportional.
 *
 * Every test prints its measured figures with print_message, so a reader sees the margins. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "explorer/sweep/speed_search.h"
#include "physics/conversion.h"
#include "physics/linearity.h"
#include "physics/simulate.h"
#include "tests/reference/fixture.h"
#include "tests/reference/models.h"

/* What a search's force function computes: a fixed or free PFMD's peak, or the conversion of a fixed
 * trace to a free body of human_mass (seed Eq. 2.1, rectangle or triangle momentum). */
typedef enum { PEAK, CONVERTED, CONVERTED_TRIANGLE } force_kind;

typedef struct {
  phys_model model;
  phys_options options;
  force_kind kind;
  double human_mass; /* [kg] m_H of the conversions */
  int simulations;
} force_ctx;

static double force_at(void *context, double v, int *ok) {
  force_ctx *c = context;
  phys_result r = {0};
  c->model.speed = v;
  c->simulations++;
  *ok = phys_simulate(world, &c->model, &c->options, NULL, &r, NULL, 0) == PHYS_OK;
  const phys_trace_features f = r.features;
  phys_result_free(&r);
  if (!*ok || c->kind == PEAK) return f.peak_force;
  phys_conversion conv;
  *ok = phys_convert(f.peak_force, f.momentum, f.momentum_triangle, v, c->human_mass, NULL, &conv, NULL, 0) ==
        PHYS_OK;
  return c->kind == CONVERTED ? conv.free_peak_force : conv.free_peak_force_triangle;
}

/* ---- the linear configurations ---- */

#define CONFIGS 7

/* Configuration i: a model and options the predicate calls linear. */
static void linear_config(int i, phys_model *m, phys_options *o, const char **name) {
  static const char *const names[CONFIGS] = {
      "rigid 10 kg, fixed",          "two-mass, fixed",           "two-mass, fixed, fixed dt 20 us",
      "two-mass, free 17 kg",        "rigid 20 kg, free 6 kg, whole contact", "two-mass, structured free body",
      "two-mass, compliant mount"};
  phys_options_default(o);
  o->stop = PHYS_STOP_FEATURES_CERTAIN; /* the sweep's rule */
  if (i == 0 || i == 4) phys_model_default(m);
  else model_two_mass(m);
  switch (i) {
    case 2: o->dt = 2e-5; break;
    case 3: m->free_mass = 17; break;
    case 4: m->link_mass = 20, m->free_mass = 6, m->pad_stiffness = 3e5, m->spring_stiffness = 75e3;
            o->stop = PHYS_STOP_AFTER_CONTACT; break;
    case 5: m->free_mass = 17, m->front_mass = 2, m->coupling_stiffness = 1.8e5, m->coupling_damping = 20; break;
    case 6: m->mount_mass = 20, m->mount_stiffness = 2e6, m->mount_damping = 100; break;
    default: break;
  }
  *name = names[i];
}

/* Peak force [N] and p [N s] of m at speed v. */
static void peak_and_momentum(phys_model *m, const phys_options *o, double v, double *peak, double *p) {
  phys_result r = {0};
  m->speed = v;
  assert_int_equal(phys_simulate(world, m, o, NULL, &r, NULL, 0), PHYS_OK);
  *peak = r.features.peak_force;
  *p = r.features.momentum;
  phys_result_free(&r);
}

static void linear_configs_scale_with_speed(void **state) {
  (void)state;
  for (int i = 0; i < CONFIGS; i++) {
    phys_model m;
    phys_options o;
    const char *name, *why = "";
    linear_config(i, &m, &o, &name);
    assert_true(phys_model_is_linear_in_speed(&m, &o, NULL, &why));
    assert_null(why);
    double f1, p1, f2, p2;
    peak_and_momentum(&m, &o, 0.05, &f1, &p1);
    peak_and_momentum(&m, &o, 0.65, &f2, &p2);
    double ef = fabs(f2 / 0.65 / (f1 / 0.05) - 1), ep = fabs(p2 / 0.65 / (p1 / 0.05) - 1);
    print_message("%-40s F/v and p/v at 50 and 650 mm/s agree to %.1e and %.1e\n", name, ef, ep);
    assert_true(ef < 1e-11 && ep < 1e-11);
  }
}

/* Searches c's crossing of `limit` from the known points (vs, fs) both ways; checks the shortcut against
 * the root finding and a simulation at its speed. */
static void check_search(force_ctx *c, const char *name, double limit, const double *vs, const double *fs,
                         size_t n) {
  speed_search_options o;
  speed_search_options_default(&o);
  double root, shortcut;
  int root_runs, shortcut_runs;
  assert_int_equal(speed_search(force_at, c, limit, vs, fs, n, &o, &root, &root_runs), SPEED_FOUND);
  o.linear = 1;
  assert_int_equal(speed_search(force_at, c, limit, vs, fs, n, &o, &shortcut, &shortcut_runs), SPEED_FOUND);
  int ok = 0;
  double at = force_at(c, shortcut, &ok);
  assert_true(ok);
  print_message("%-40s %-9s root %.4f mm/s (%d runs), shortcut %.4f mm/s (%d), force there / limit - 1 = %.1e\n",
                name, c->kind == PEAK ? "peak" : c->kind == CONVERTED ? "converted" : "triangle", root * 1e3,
                root_runs, shortcut * 1e3, shortcut_runs, rel_err(at, limit));
  assert_true(shortcut_runs == (n ? 0 : 1));
  assert_true(shortcut >= root * (1 - 2 * SPEED_LINEAR_MARGIN) && shortcut - root <= o.tolerance);
  assert_true(fabs(rel_err(at, limit)) < 2e-9 && at <= limit);
}

/* The known points of a sweep's grid: 50 ... 650 mm/s by 100. */
static size_t grid(force_ctx *c, double *vs, double *fs) {
  size_t n = 0;
  for (double v = 0.05; v < 0.66; v += 0.1) {
    int ok;
    vs[n] = v;
    fs[n++] = force_at(c, v, &ok);
    assert_true(ok);
  }
  return n;
}

static void shortcut_matches_root_finding(void **state) {
  (void)state;
  for (int i = 0; i < CONFIGS; i++) {
    force_ctx c = {.human_mass = 12};
    const char *name;
    linear_config(i, &c.model, &c.options, &name);
    int fixed = c.model.free_mass == 0;
    for (int kind = PEAK; kind <= (fixed ? CONVERTED_TRIANGLE : PEAK); kind++) {
      c.kind = (force_kind)kind;
      double vs[8], fs[8];
      size_t n = grid(&c, vs, fs);
      double top = fs[n - 1];
      check_search(&c, name, 0.37 * top, vs, fs, n);  /* inside the grid */
      check_search(&c, name, 280, vs, fs, n);         /* the sternum's limit: inside or above */
      check_search(&c, name, 1.6 * top, vs, fs, n);   /* above it: extrapolated */
      if (i == 1) check_search(&c, name, 0.37 * top, NULL, NULL, 0); /* no grid: one run */
    }
  }
}

/* ---- where the predicate says no ---- */

/* F / v and p / v at 50 and 650 mm/s: the larger relative difference. */
static double proportionality_error(phys_model *m, const phys_options *o) {
  double f1, p1, f2, p2;
  peak_and_momentum(m, o, 0.05, &f1, &p1);
  peak_and_momentum(m, o, 0.65, &f2, &p2);
  return fmax(fabs(f2 / 0.65 / (f1 / 0.05) - 1), fabs(p2 / 0.65 / (p1 / 0.05) - 1));
}

static void predicate_refuses_nonlinear_models(void **state) {
  (void)state;
  static const char *const names[] = {"stop drive", "guide friction", "static friction only", "gravity",
                                      "Hunt-Crossley pad", "tabulated pad", "absolute onset threshold"};
  static const char *const reasons[] = {"stop drive", "friction", "friction", "gravity", "depth", "depth",
                                        "absolute"};
  for (int i = 0; i < 7; i++) {
    phys_model m;
    phys_options o;
    const char *name, *why = NULL;
    linear_config(1, &m, &o, &name);
    if (i == 0) m.drive = PHYS_DRIVE_STOP, m.force_threshold = 100;
    if (i == 1 || i == 2) m.free_mass = 17, m.guide_static_friction = 2, m.guide_friction = i == 1 ? 2 : 0;
    if (i == 3) m.gravity = 9.81;
    if (i == 4) model_hunt_crossley(&m);
    if (i == 5) {
      static const double x[] = {0, 0.2e-3, 0.5e-3, 1e-3, 3e-3}, f[] = {0, 40, 150, 400, 1600};
      m.pad_law = PHYS_PAD_TABULATED, m.pad_table_count = 5, m.pad_loss_factor = 0.3;
      memcpy(m.pad_table_compression, x, sizeof x), memcpy(m.pad_table_force, f, sizeof f);
    }
    if (i == 6) o.onset_force = 5;
    assert_false(phys_model_is_linear_in_speed(&m, &o, NULL, &why));
    assert_non_null(why);
    assert_non_null(strstr(why, reasons[i]));
    double e = proportionality_error(&m, &o);
    print_message("%-26s not linear (%s); F/v or p/v moves by %.1e from 50 to 650 mm/s\n", names[i], why, e);
    assert_true(e > 1e-6);
  }
  phys_model m;
  phys_options o;
  phys_device dev;
  const char *name, *why = NULL;
  linear_config(1, &m, &o, &name);
  phys_device_default(&dev);
  assert_false(phys_model_is_linear_in_speed(&m, &o, &dev, &why));
  assert_non_null(strstr(why, "device"));
  m.guide_friction = m.guide_static_friction = 2; /* a fixed PFMD has no guide: its friction is moot */
  assert_true(phys_model_is_linear_in_speed(&m, &o, NULL, NULL));
}

/* F = a v^1.3 at the known points: not proportional, so a linear search finds the root-found answer. */
static double power_force(void *context, double v, int *ok) {
  (void)context;
  *ok = 1;
  return 500 * pow(v, 1.3);
}

static void disagreeing_points_fall_back_to_root_finding(void **state) {
  (void)state;
  speed_search_options o;
  speed_search_options_default(&o);
  double vs[] = {0.1, 0.2, 0.3}, fs[3], root, linear;
  for (int i = 0; i < 3; i++) fs[i] = 500 * pow(vs[i], 1.3);
  assert_int_equal(speed_search(power_force, NULL, 280, vs, fs, 3, &o, &root, NULL), SPEED_FOUND);
  o.linear = 1;
  int runs;
  assert_int_equal(speed_search(power_force, NULL, 280, vs, fs, 3, &o, &linear, &runs), SPEED_FOUND);
  assert_true(linear == root && runs > 0);
  /* a proportional force above max_speed: none, as the root finding says */
  double line[] = {10 * 0.1, 10 * 0.2, 10 * 0.3};
  assert_int_equal(speed_search(power_force, NULL, 280, vs, line, 3, &o, &linear, &runs), SPEED_ABOVE_MAX);
  assert_true(isnan(linear) && runs == 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(linear_configs_scale_with_speed),
      cmocka_unit_test(shortcut_matches_root_finding),
      cmocka_unit_test(predicate_refuses_nonlinear_models),
      cmocka_unit_test(disagreeing_points_fall_back_to_root_finding),
  };
  return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
