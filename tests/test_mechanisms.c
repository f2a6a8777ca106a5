/* tests/test_mechanisms.c: the mechanisms beyond the seed's linear passive model (issue 16, design.md §7)
 * against closed forms and the independent RK4 reference (tests/reference/rk4.c):
 * - pads: Hunt-Crossley's free/fixed peak ratio (mu/m)^(n/(n+1)); a tabulated curve equal to Kelvin-Voigt
 *   when linear; a progressive table against the reference;
 * - a structured PFMD: the modes of a coupled free body and of a compliant mount against the roots of
 *   det(K - w^2 M); runs against the reference; static friction holding the carrier up to its breakaway;
 * - the cobot's stop drive: the trip at a controller cycle, the torque-limited braking against the
 *   reference, the clamping force bounded by the drive's force limit;
 * - every mechanism's energy book closes, and the automatic step keeps 1e-3 in peak and p.
 *
 * Every test prints its measured errors with print_message, so a reader sees the margins. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "physics/model.h"
#include "physics/simulate.h"
#include "physics/world.h"
#include "tests/reference/accuracy.h"
#include "tests/reference/fixture.h"
#include "tests/reference/models.h"
#include "tests/reference/rk4.h"

/* Runs one impact and fails the test on an error status. */
static void simulate(const phys_model *m, const phys_options *o, phys_result *r) {
  char msg[256] = "";
  phys_status st = phys_simulate(world, m, o, NULL, r, msg, sizeof msg);
  if (st != PHYS_OK) fail_msg("phys_simulate returned %d: %s", (int)st, msg);
}

/* Runs m at the automatic step against the reference; prints the errors and returns 1 when peak and p are
 * within 1e-3 and no warning came (a stop drive clamps: no separation is expected there). */
static int accurate(const char *name, const phys_model *m) {
  phys_options o;
  phys_options_default(&o);
  ref_accuracy a;
  char msg[256] = "";
  if (ref_accuracy_run(world, m, &o, &a, msg, sizeof msg) != 0) fail_msg("%s: %s", name, msg);
  unsigned expected = m->drive == PHYS_DRIVE_STOP ? PHYS_WARN_NO_SEPARATION : 0;
  int ok = fabs(a.peak_error) <= 1e-3 && fabs(a.momentum_error) <= 1e-3 && (a.warnings & ~expected) == 0;
  print_message("%s %-58s peak %+.4f %%, p %+.4f %%; dt %.3g s, %ld steps\n", ok ? "  ok" : "FAIL", name,
                100 * a.peak_error, 100 * a.momentum_error, a.dt, a.steps);
  return ok;
}

/* Runs m at the automatic step; returns its energy book's error and fails on a warning in `forbidden`. */
static double energy_error(const char *name, const phys_model *m, unsigned forbidden) {
  phys_options o;
  phys_options_default(&o);
  phys_result r = {0};
  simulate(m, &o, &r);
  double e = r.energy_error;
  unsigned w = r.warnings;
  print_message("energy book %-44s error %.2e, %ld steps, warnings 0x%x\n", name, e, r.steps, w);
  phys_result_free(&r);
  if (w & forbidden) fail_msg("%s: warnings 0x%x", name, w);
  return e;
}

/* ---- pads ---- */

/* A rigid impactor of `mass` on a Hunt-Crossley pad alone: the spring 1000x stiffer than the pad at its
 * peak, the bumper 1e-4 of the impactor, no damping. */
static void pad_alone(phys_model *m, double mass, double n, double free_mass) {
  phys_model_default(m);
  m->link_mass = mass;
  m->speed = 0.5;
  m->pad_law = PHYS_PAD_HUNT_CROSSLEY;
  m->pad_exponent = n;
  m->pad_stiffness = 1e5 * pow(1e3, n - 1); /* 100 N at 1 mm */
  m->pad_damping = 0;
  m->bumper_mass = 1e-4 * mass;
  m->spring_stiffness = 1e10;
  m->free_mass = free_mass;
}

/* F^ = c^(1/(n+1)) ((n+1) m v^2 / 2)^(n/(n+1)): the pad stores the impact's kinetic energy at the peak. */
static double hunt_crossley_peak(const phys_model *m, double mass) {
  double n = m->pad_exponent;
  return pow(m->pad_stiffness, 1 / (n + 1)) * pow((n + 1) * 0.5 * mass * m->speed * m->speed, n / (n + 1));
}

/* The free/fixed peak ratio of a progressive contact F = c x^n is (mu/m)^(n/(n+1)), not sqrt(mu/m). */
static void test_hunt_crossley_free_fixed_ratio(void **state) {
  (void)state;
  const double exponents[] = {1.0, 1.5, 2.0, 3.0}, mass = 28, free_mass = 17.1, mu = mass * free_mass / (mass + free_mass);
  phys_options o;
  phys_options_default(&o);
  for (int i = 0; i < 4; i++) {
    phys_model fixed, free;
    pad_alone(&fixed, mass, exponents[i], 0);
    pad_alone(&free, mass, exponents[i], free_mass);
    phys_result a = {0}, b = {0};
    simulate(&fixed, &o, &a);
    simulate(&free, &o, &b);
    double n = exponents[i], ratio = b.features.peak_force / a.features.peak_force, expected = pow(mu / mass, n / (n + 1));
    double fixed_err = rel_err(a.features.peak_force, hunt_crossley_peak(&fixed, mass));
    double free_err = rel_err(b.features.peak_force, hunt_crossley_peak(&free, mu));
    print_message("n = %.1f: fixed %.3f N (%+.4f %%), free %.3f N (%+.4f %%), ratio %.5f vs (mu/m)^(n/(n+1)) %.5f "
                  "(%+.4f %%; sqrt(mu/m) %.5f)\n", n, a.features.peak_force, 100 * fixed_err, b.features.peak_force,
                  100 * free_err, ratio, expected, 100 * rel_err(ratio, expected), sqrt(mu / mass));
    phys_result_free(&a);
    phys_result_free(&b);
    assert_true(fabs(fixed_err) < 1e-3 && fabs(free_err) < 1e-3 && fabs(rel_err(ratio, expected)) < 1e-3);
  }
}

/* A table of points on the line F = c d, with loss factor eta at f: the Kelvin-Voigt pad c, eta c / (2 pi f). */
static void linear_table(phys_model *m, double c, double eta, double f) {
  m->pad_law = PHYS_PAD_TABULATED;
  m->pad_table_count = 4;
  const double x[] = {0, 1e-3, 4e-3, 10e-3};
  for (int i = 0; i < 4; i++) m->pad_table_compression[i] = x[i], m->pad_table_force[i] = c * x[i];
  m->pad_loss_factor = eta;
  m->pad_loss_frequency = f;
}

static void test_table_equals_kelvin_voigt(void **state) {
  (void)state;
  phys_model kv, tab;
  model_two_mass(&kv);
  kv.free_mass = 12;
  tab = kv;
  linear_table(&tab, kv.pad_stiffness, 0.3, 30.0);
  kv.pad_damping = 0.3 * kv.pad_stiffness / (2 * M_PI * 30.0);
  phys_options o;
  phys_options_default(&o);
  phys_result a = {0}, b = {0};
  simulate(&kv, &o, &a);
  simulate(&tab, &o, &b);
  double peak = rel_err(b.features.peak_force, a.features.peak_force);
  double p = rel_err(b.features.momentum, a.features.momentum), worst = 0;
  for (size_t i = 0; i < a.load_cell.n && i < b.load_cell.n; i++)
    worst = fmax(worst, fabs(a.load_cell.force[i] - b.load_cell.force[i]));
  print_message("linear table vs Kelvin-Voigt (d_D %.1f N s/m): peak %+.2e, p %+.2e, worst sample %.2e N, steps %ld / %ld\n",
                kv.pad_damping, peak, p, worst, a.steps, b.steps);
  assert_int_equal(a.steps, b.steps);
  assert_true(fabs(peak) < 1e-9 && fabs(p) < 1e-9 && worst < 1e-6 * a.features.peak_force);
  phys_result_free(&a);
  phys_result_free(&b);
}

/* A progressive SH70-like curve (stiffening 4x over 1.5 mm) on the UR10e-like two-mass robot. */
static void progressive_table(phys_model *m) {
  const double x[] = {0, 0.2e-3, 0.5e-3, 1.0e-3, 1.5e-3, 3e-3}, f[] = {0, 120, 420, 1150, 2300, 6000};
  m->pad_law = PHYS_PAD_TABULATED;
  m->pad_table_count = 6;
  for (int i = 0; i < 6; i++) m->pad_table_compression[i] = x[i], m->pad_table_force[i] = f[i];
  m->pad_loss_factor = 0.2;
  m->pad_loss_frequency = 20;
}

static void test_table_against_reference(void **state) {
  (void)state;
  phys_model m;
  model_two_mass(&m);
  progressive_table(&m);
  int ok = accurate("tabulated pad, fixed", &m);
  m.free_mass = 17;
  ok &= accurate("tabulated pad, free 17 kg", &m);
  m.pad_table_count = 2; /* compressed past the table's end (0.1 mm): extrapolated, and said so */
  m.pad_table_compression[1] = 0.1e-3, m.pad_table_force[1] = 60;
  phys_options o;
  phys_options_default(&o);
  phys_result r = {0};
  simulate(&m, &o, &r);
  print_message("pad compressed %.2f mm on a table of 0.1 mm, warnings 0x%x\n", 1e3 * r.max_pad_compression,
                r.warnings);
  unsigned w = r.warnings;
  phys_result_free(&r);
  assert_true(ok && (w & PHYS_WARN_PAD_TABLE));
}

/* ---- a structured PFMD ---- */

/* The sweep's sternum UR10e on a free PFMD of 17 kg whose 2 kg front carries the spring, coupled to the
 * rest (15 kg less the bumper) through c_C; or fixed on a mount of 5 kg and c_M. */
static void structured(phys_model *m, double coupling, int fixed) {
  model_two_mass(m);
  if (fixed) {
    m->mount_mass = 5, m->mount_stiffness = coupling, m->mount_damping = 100;
  } else {
    m->free_mass = 17, m->front_mass = 2, m->coupling_stiffness = coupling, m->coupling_damping = 20;
  }
}

/* det(K - lambda M) of the tridiagonal chain (continuant recurrence), from the chain's springs k[i] between
 * body i and i + 1 (k[n-1] to the ground, 0 when free). */
static double chain_det(int n, const double *mass, const double *k, double lambda) {
  double prev = 1, cur = 1;
  for (int i = 0; i < n; i++) {
    double diag = (i > 0 ? k[i - 1] : 0) + k[i] - lambda * mass[i];
    double next = diag * cur - (i > 0 ? k[i - 1] * k[i - 1] * prev : 0);
    prev = cur, cur = next;
  }
  return cur;
}

/* The roots lambda = w^2 > 0 of det(K - lambda M) by bisection between sign changes on a log grid. */
static int chain_roots(int n, const double *mass, const double *k, double *roots) {
  int count = 0;
  double lo = 1e-2, f_lo = chain_det(n, mass, k, lo);
  for (double hi = lo * 1.01; hi < 1e12; hi *= 1.01) {
    double f_hi = chain_det(n, mass, k, hi);
    if ((f_lo < 0) != (f_hi < 0)) {
      double a = lo, b = hi;
      for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (a + b);
        if ((chain_det(n, mass, k, mid) < 0) == (chain_det(n, mass, k, a) < 0)) a = mid;
        else b = mid;
      }
      roots[count++] = 0.5 * (a + b);
    }
    lo = hi, f_lo = f_hi;
  }
  return count;
}

/* The contact's modes against the closed form of a rigid robot on pad, bumper and spring (fixed), undamped. */
static void test_contact_modes(void **state) {
  (void)state;
  phys_model m;
  phys_modes modes;
  double slow, fast;
  phys_model_default(&m);
  m.pad_damping = 0;
  phys_model_modes(&m, &modes);
  model_rigid_modes(&m, &slow, &fast);
  print_message("modes: %.4f and %.4f rad/s (closed form %.4f, %.4f), decay %g, %g; load shares %g, %g\n",
                modes.frequency[0], modes.frequency[1], slow, fast, modes.decay[0], modes.decay[1], modes.load_share[0],
                modes.load_share[1]);
  assert_int_equal(modes.count, 2);
  assert_true(fabs(modes.frequency[0] / slow - 1) < 1e-12 && fabs(modes.frequency[1] / fast - 1) < 1e-12);
  assert_true(modes.decay[0] == 0 && modes.decay[1] == 0 && modes.load_share[0] == 1);
  m.free_mass = 4.4; /* the free PFMD's rigid motion is not a mode */
  phys_model_modes(&m, &modes);
  assert_int_equal(modes.count, 2);
}

/* The undamped modes of the coupled free PFMD and of the mounted fixed one against det(K - w^2 M) = 0; a
 * stiff coupling gives back the rigid base's modes. */
static void test_coupled_modes(void **state) {
  (void)state;
  for (int fixed = 0; fixed < 2; fixed++) {
    phys_model m;
    structured(&m, fixed ? 5e5 : 5e4, fixed);
    m.joint_damping = m.pad_damping = m.coupling_damping = m.mount_damping = 0;
    phys_modes modes;
    phys_model_modes(&m, &modes);
    double mass[5] = {m.drive_mass, m.link_mass, m.bumper_mass, fixed ? m.mount_mass : m.front_mass,
                      m.free_mass - m.bumper_mass - m.front_mass};
    double k[5] = {m.joint_stiffness, m.pad_stiffness, m.spring_stiffness, fixed ? m.mount_stiffness : m.coupling_stiffness, 0};
    double roots[5];
    int n = chain_roots(fixed ? 4 : 5, mass, k, roots);
    assert_int_equal(modes.count, n);
    for (int i = 0; i < n; i++) {
      print_message("%s: mode %d %.4f rad/s, det(K - w^2 M) = 0 at %.4f rad/s, load share %.4f\n",
                    fixed ? "mounted fixed PFMD" : "coupled free PFMD", i, modes.frequency[i], sqrt(roots[i]),
                    modes.load_share[i]);
      assert_true(fabs(rel_err(modes.frequency[i], sqrt(roots[i]))) < 1e-9);
    }
    phys_modes rigid, stiff;
    phys_model r = m;
    r.coupling_stiffness = r.mount_stiffness = 0;
    phys_model_modes(&r, &rigid);
    m.coupling_stiffness = m.mount_stiffness = 1e12;
    phys_model_modes(&m, &stiff);
    for (int i = 0; i < rigid.count; i++) assert_true(fabs(rel_err(stiff.frequency[i], rigid.frequency[i])) < 1e-4);
  }
}

static void test_structured_against_reference(void **state) {
  (void)state;
  const double couplings[] = {2e5, 5e4, 2e4};
  int ok = 1;
  for (int i = 0; i < 3; i++) {
    phys_model m;
    char name[96];
    structured(&m, couplings[i], 0);
    snprintf(name, sizeof name, "free 17 kg, 2 kg front coupled through %g N/mm", couplings[i] / 1e3);
    ok &= accurate(name, &m);
    structured(&m, couplings[i] * 10, 1);
    snprintf(name, sizeof name, "fixed on a 5 kg mount of %g N/mm", couplings[i] / 1e2);
    ok &= accurate(name, &m);
  }
  assert_true(ok);
}

/* Static friction holds the carrier until the spring's force reaches it; then it slides with the sliding
 * friction. With a static friction above every load the free PFMD is the fixed one. */
static void test_static_friction(void **state) {
  (void)state;
  phys_model m;
  model_two_mass(&m);
  phys_options o;
  phys_options_default(&o);
  phys_result fixed = {0}, held = {0};
  simulate(&m, &o, &fixed);
  o.dt = fixed.dt; /* the free PFMD's own step would differ: compare at the same one */
  m.free_mass = 17, m.guide_friction = 2, m.guide_static_friction = 1e4;
  simulate(&m, &o, &held);
  print_message("static friction 10 kN: free peak %.6f N, fixed %.6f N\n", held.features.peak_force,
                fixed.features.peak_force);
  assert_true(fabs(rel_err(held.features.peak_force, fixed.features.peak_force)) < 1e-12);
  m.guide_static_friction = 60; /* breaks away on the way up */
  char msg[256];
  assert_int_equal(phys_world_setup(world, &m, phys_model_step(&m, &o), 0, 0, 1, msg, sizeof msg), PHYS_OK);
  phys_state s;
  double load = 0, moved_at = NAN, load_before = 0, load_earlier = 0; /* at the start of this step, the last */
  for (int i = 0; i < 20000 && isnan(moved_at); i++) {
    load_earlier = load_before, load_before = load;
    assert_int_equal(phys_world_step(world, &s, msg, sizeof msg), PHYS_OK);
    load = m.spring_stiffness * (s.position[PHYS_BUMPER] - s.position[PHYS_FRONT]);
    if (fabs(s.velocity[PHYS_CARRIER]) > 1e-12) moved_at = s.time;
  }
  /* a step's spring impulse is the load at its start: the carrier moves in the first step that starts above */
  print_message("static friction 60 N: the carrier breaks away in the step from %.3f N (the step before from %.3f N)\n",
                load_before, load_earlier);
  assert_true(!isnan(moved_at) && load_earlier < 60 && load_before >= 60);
  phys_result_free(&fixed);
  phys_result_free(&held);
}

/* ---- the cobot's stop drive ---- */

/* The two-mass robot with the stop drive: threshold 80 N (above the Kelvin-Voigt pad's jump to d_D v =
 * 60 N at contact, where the force at a cycle would hang on the contact instant), cycle 2 ms, 10 ms
 * reaction, 10 m/s^2, F_max. */
static void stop_robot(phys_model *m, double force_limit) {
  model_two_mass(m);
  m->drive = PHYS_DRIVE_STOP;
  m->force_threshold = 80;
  m->controller_cycle = 2e-3;
  m->reaction_time = 10e-3;
  m->brake_deceleration = 10;
  m->drive_force_limit = force_limit;
}

/* The trip is at the worst phase of the controller's cycle: for a force that rises steadily through the
 * threshold, one whole cycle after the crossing, the crossing taken from the independent reference's pad
 * force (which finds its own worst phase on 4000 phases of the cycle). */
static void test_stop_trip_at_cycle(void **state) {
  (void)state;
  for (int variant = 0; variant < 2; variant++) {
    phys_model m;
    stop_robot(&m, 400);
    if (variant) m.controller_cycle = 1e-3, m.force_threshold = 100; /* Doosan's 1 kHz, UR10e's 100 N */
    phys_options o;
    phys_options_default(&o);
    phys_result r = {0};
    simulate(&m, &o, &r);
    ref_options ro;
    ref_options_default(&ro);
    ro.gap = m.speed * o.approach_time;
    ro.duration = r.trip_time + 5e-3;
    phys_trace load = {0}, pad = {0};
    ref_result rr;
    assert_int_equal(ref_rk4_simulate(&m, &ro, &load, NULL, &pad, &rr), 0);
    double expected = NAN; /* the reference's crossing, interpolated between its samples, plus a cycle */
    for (size_t i = 1; i < pad.n && isnan(expected); i++)
      if (pad.force[i] >= m.force_threshold && pad.force[i - 1] < m.force_threshold)
        expected = pad.time[i - 1] + (m.force_threshold - pad.force[i - 1]) / (pad.force[i] - pad.force[i - 1]) *
                                         (pad.time[i] - pad.time[i - 1]) + m.controller_cycle;
    print_message("cycle %.0f ms, threshold %.0f N: trip at %.4f ms after contact (reference %.4f ms, its own %.4f ms)\n",
                  1e3 * m.controller_cycle, m.force_threshold, 1e3 * (r.trip_time - o.approach_time),
                  1e3 * (expected - o.approach_time), 1e3 * (rr.trip_time - o.approach_time));
    assert_true(fabs(r.trip_time - expected) < 2e-6 && fabs(rr.trip_time - expected) < 2e-6);
    phys_trace_free(&load);
    phys_trace_free(&pad);
    phys_result_free(&r);
  }
}

/* The peak force over the impact speed has no steps: with the trip at one fixed phase of the cycle it fell
 * by several per cent wherever the crossing passed a check (the stop a cycle earlier); at the worst phase
 * the trip moves with the crossing. 0.2 to 0.5 m/s in 2 mm/s, the stop robot on the 25 N/mm spring. */
static void test_stop_no_sawtooth(void **state) {
  (void)state;
  phys_options o;
  phys_options_default(&o);
  double previous = 0, worst_drop = 0;
  for (int k = 0; k <= 150; k++) {
    phys_model m;
    stop_robot(&m, 400);
    m.speed = 0.2 + 2e-3 * k;
    phys_result r = {0};
    simulate(&m, &o, &r);
    double peak = r.features.peak_force;
    if (k) worst_drop = fmax(worst_drop, (previous - peak) / previous);
    previous = peak;
    phys_result_free(&r);
  }
  print_message("stop drive, 0.2-0.5 m/s: the largest fall of the peak from one speed to the next %.2e\n", worst_drop);
  assert_true(worst_drop < 1e-3);
}

/* Braking through c_T with a torque-limited drive against the reference. A drive too weak to hold the
 * clamp at rest gives way: the speed controller pushes with its limit while the PFMD pushes the robot back,
 * and holds again where the robot comes to rest, the clamping force then below the limit (by as much as it
 * was above: the swing about the equilibrium at the limit), as the reference has it. */
static void test_stop_drive_torque_limited(void **state) {
  (void)state;
  phys_model m;
  stop_robot(&m, 400);
  int ok = accurate("stop drive, two-mass, 400 N limit", &m);
  stop_robot(&m, 120);
  ok &= accurate("stop drive, two-mass, 120 N limit (lags the ramp)", &m);
  phys_model_default(&m); /* rigid 10 kg: its clamp would be ~200 N without a limit (quasi-static) */
  m.drive = PHYS_DRIVE_STOP, m.force_threshold = 50, m.drive_force_limit = 150;
  phys_options o;
  phys_options_default(&o);
  o.settle_time = 0.3;
  phys_result r = {0};
  simulate(&m, &o, &r);
  double final = r.load_cell.force[r.load_cell.n - 1];
  ref_options ro;
  ref_options_default(&ro);
  ro.gap = m.speed * o.approach_time;
  ro.duration = r.end_time;
  phys_trace ref = {0};
  assert_int_equal(ref_rk4_simulate(&m, &ro, &ref, NULL, NULL, NULL), 0);
  double ref_final = ref.force[ref.n - 1];
  print_message("rigid robot, 150 N drive limit: peak %.2f N, final clamp %.2f N (reference %.2f N, %+.3f %%; limit "
                "150 N), warnings 0x%x\n", r.features.peak_force, final, ref_final, 100 * rel_err(final, ref_final),
                r.warnings);
  assert_true(ok && final <= 150 && r.features.peak_force > 150 && (r.warnings & PHYS_WARN_NO_SEPARATION));
  assert_true(fabs(rel_err(final, ref_final)) < 0.01);
  phys_trace_free(&ref);
  phys_result_free(&r);
}

/* ---- energy books ---- */

static void test_energy_books(void **state) {
  (void)state;
  const unsigned bad = PHYS_WARN_DIVERGED | PHYS_WARN_TIME_LIMIT;
  double worst = 0;
  phys_model m;
  structured(&m, 5e4, 0);
  worst = fmax(worst, energy_error("coupled free PFMD (damped)", &m, bad));
  structured(&m, 5e5, 1);
  worst = fmax(worst, energy_error("mounted fixed PFMD (damped)", &m, bad));
  model_two_mass(&m);
  progressive_table(&m);
  worst = fmax(worst, energy_error("tabulated pad with loss factor", &m, bad));
  model_two_mass(&m);
  m.free_mass = 17, m.guide_friction = 2, m.guide_static_friction = 30;
  worst = fmax(worst, energy_error("static 30 N and sliding 2 N friction", &m, bad));
  stop_robot(&m, 400);
  worst = fmax(worst, energy_error("stop drive, 400 N limit", &m, bad));
  stop_robot(&m, 120);
  m.free_mass = 17, m.front_mass = 2, m.coupling_stiffness = 5e4, m.coupling_damping = 20;
  worst = fmax(worst, energy_error("stop drive 120 N on a coupled free PFMD", &m, bad));
  print_message("worst energy book error %.2e (tolerance 5e-3)\n", worst);
  assert_true(worst < 5e-3);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hunt_crossley_free_fixed_ratio),
      cmocka_unit_test(test_table_equals_kelvin_voigt),
      cmocka_unit_test(test_table_against_reference),
      cmocka_unit_test(test_contact_modes),
      cmocka_unit_test(test_coupled_modes),
      cmocka_unit_test(test_structured_against_reference),
      cmocka_unit_test(test_static_friction),
      cmocka_unit_test(test_stop_trip_at_cycle),
      cmocka_unit_test(test_stop_no_sawtooth),
      cmocka_unit_test(test_stop_drive_torque_limited),
      cmocka_unit_test(test_energy_books),
  };
  return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
