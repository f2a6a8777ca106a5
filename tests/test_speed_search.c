/* tests/test_speed_search.c: permissible-speed root finding against closed forms. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "explorer/sweep/speed_search.h"
#include "physics/simulate.h"

/* F = a v^q: the crossing of L is (L/a)^(1/q). */
typedef struct {
  double a, q;
  int calls;
} power_law;

static double power_force(void *ctx, double v, int *ok) {
  power_law *p = ctx;
  p->calls++;
  *ok = 1;
  return p->a * pow(v, p->q);
}

static void finds_power_law_crossings(void **state) {
  (void)state;
  speed_search_options o;
  speed_search_options_default(&o);
  double qs[] = {1.0, 0.8, 1.3};
  for (int i = 0; i < 3; i++) {
    power_law p = {500.0, qs[i], 0};
    double v, want = pow(280.0 / p.a, 1 / p.q);
    int n;
    assert_int_equal(speed_search(power_force, &p, 280, NULL, NULL, 0, &o, &v, &n), SPEED_FOUND);
    assert_true(v <= want && want - v <= o.tolerance);
    assert_true(n <= 12);
  }
}

static void brackets_from_known_points(void **state) {
  (void)state;
  speed_search_options o;
  speed_search_options_default(&o);
  power_law p = {800.0, 1.0, 0};
  double vs[] = {0.1, 0.2, 0.3, 0.4}, fs[4];
  for (int i = 0; i < 4; i++) fs[i] = 800 * vs[i];
  double v;
  int n;
  assert_int_equal(speed_search(power_force, &p, 280, vs, fs, 4, &o, &v, &n), SPEED_FOUND);
  assert_true(0.35 - v >= 0 && 0.35 - v <= o.tolerance);
  assert_true(n <= 4); /* the grid brackets it: a few secant steps */
}

static void reports_limit_beyond_max_speed(void **state) {
  (void)state;
  speed_search_options o;
  speed_search_options_default(&o);
  power_law p = {10.0, 1.0, 0};
  double v;
  assert_int_equal(speed_search(power_force, &p, 280, NULL, NULL, 0, &o, &v, NULL), SPEED_ABOVE_MAX);
  assert_true(isnan(v));
}

/* A simulated undamped impact: F = v sqrt(k m) exactly, so the permissible speed is L / sqrt(k m). */
typedef struct {
  phys_world *world;
  phys_model model;
  phys_options options;
} sim_ctx;

static double simulated_peak(void *ctx, double v, int *ok) {
  sim_ctx *s = ctx;
  s->model.speed = v;
  phys_result r = {0};
  *ok = phys_simulate(s->world, &s->model, &s->options, NULL, &r, NULL, 0) == PHYS_OK;
  double peak = r.features.peak_force;
  phys_result_free(&r);
  return peak;
}

static void finds_closed_form_speed_of_simulation(void **state) {
  (void)state;
  sim_ctx s;
  s.world = phys_world_create(NULL, 0);
  assert_non_null(s.world);
  phys_model_default(&s.model);
  phys_options_default(&s.options);
  s.model.link_mass = 20;
  s.model.pad_stiffness = 2.5e6;
  s.model.pad_damping = 0;
  s.model.bumper_mass = 2e-4;
  double k = 1 / (1 / s.model.pad_stiffness + 1 / s.model.spring_stiffness);
  double want = 280 / sqrt(k * s.model.link_mass);
  speed_search_options o;
  speed_search_options_default(&o);
  double v;
  int n;
  assert_int_equal(speed_search(simulated_peak, &s, 280, NULL, NULL, 0, &o, &v, &n), SPEED_FOUND);
  print_message("closed form %.4f mm/s, found %.4f mm/s with %d simulations\n", want * 1e3, v * 1e3, n);
  assert_true(fabs(v - want) <= 1e-3 * want + o.tolerance);
  phys_world_free(s.world);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(finds_power_law_crossings),
      cmocka_unit_test(brackets_from_known_points),
      cmocka_unit_test(reports_limit_beyond_max_speed),
      cmocka_unit_test(finds_closed_form_speed_of_simulation),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
