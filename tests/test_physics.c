/* tests/test_physics.c: the impact model against its closed forms, an independent RK4 reference
 * (tests/reference/rk4.c), its own energy balance, and the trace and device helpers (issue 2, "Tests").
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

#include "physics/device.h"
#include "physics/model.h"
#include "physics/simulate.h"
#include "physics/trace.h"
#include "physics/world.h"
#include "tests/reference/accuracy.h"
#include "tests/reference/fixture.h"
#include "tests/reference/matrix.h"
#include "tests/reference/models.h"
#include "tests/reference/peers.h"
#include "tests/reference/rk4.h"

#define PI 3.14159265358979323846

/* Runs one impact and fails the test on an error status. */
static void simulate(const phys_model *m, const phys_options *o, const phys_device *dev, phys_result *r) {
  char msg[256] = "";
  phys_status st = phys_simulate(world, m, o, dev, r, msg, sizeof msg);
  if (st != PHYS_OK) fail_msg("phys_simulate returned %d: %s", (int)st, msg);
}

/* Options of the closed-form tests: the default step, and a small onset fraction (1e-3) so that t0 is
 * the contact start; the default 1 % onset would shorten tmax - t0 by asin(0.01)/(pi/2) = 0.64 %. */
static void closed_form_options(phys_options *o) {
  phys_options_default(o);
  o->onset_fraction = 1e-3;
}

/* Bumper mass of the closed-form grid as a fraction of the reduced mass: the ripple is then
 * sqrt(1e-5)/2 = 0.16 % of the peak (at 1e-3 it would be 1.6 %, more than the 0.5 % tolerance). */
#define GRID_BUMPER_RATIO 1e-5
#define GRID_PAD_RATIO 1.0

typedef struct {
  double worst_peak, worst_p, worst_rise, worst_t0;
  char where_peak[128], where_p[128], where_rise[128];
  int failures, runs;
  double worst_energy;
  long max_steps;
} grid_stats;

static void grid_point(grid_stats *g, double mass, double k, double free_mass, double v) {
  phys_model m;
  phys_options o;
  phys_result r = {0};
  model_series(&m, mass, k, free_mass, v, GRID_BUMPER_RATIO, GRID_PAD_RATIO);
  closed_form_options(&o);
  simulate(&m, &o, NULL, &r);
  double mu = free_mass > 0 ? mass * free_mass / (mass + free_mass) : mass;
  double omega = sqrt(k / mu);
  double peak = v * sqrt(k * mu), p = mu * v, rise = 0.5 * PI / omega;
  double e_peak = rel_err(r.features.peak_force, peak);
  double e_p = rel_err(r.features.momentum, p);
  double e_rise = rel_err(r.features.peak_time - r.features.contact_start, rise);
  double e_t0 = (r.features.contact_start - o.approach_time) / rise; /* onset delay, fraction of the rise */
  char where[128];
  snprintf(where, sizeof where, "m=%g kg k=%g N/mm m_H=%g kg v=%g m/s", mass, k * 1e-3, free_mass, v);
  if (fabs(e_peak) > fabs(g->worst_peak)) g->worst_peak = e_peak, snprintf(g->where_peak, 128, "%s", where);
  if (fabs(e_p) > fabs(g->worst_p)) g->worst_p = e_p, snprintf(g->where_p, 128, "%s", where);
  if (fabs(e_rise) > fabs(g->worst_rise)) g->worst_rise = e_rise, snprintf(g->where_rise, 128, "%s", where);
  if (fabs(e_t0) > fabs(g->worst_t0)) g->worst_t0 = e_t0;
  if (r.energy_error > g->worst_energy) g->worst_energy = r.energy_error;
  if (r.steps > g->max_steps) g->max_steps = r.steps;
  g->runs++;
  int bad = fabs(e_peak) > 5e-3 || fabs(e_p) > 1e-2 || fabs(e_rise) > 1e-2 ||
            (r.warnings & (PHYS_WARN_DIVERGED | PHYS_WARN_NO_SEPARATION | PHYS_WARN_TIME_LIMIT));
  if (bad) {
    g->failures++;
    print_error("FAIL %s: peak %+.3f %% p %+.3f %% tmax-t0 %+.3f %% warnings 0x%x (dt %.3g s, %ld steps)\n", where,
                100 * e_peak, 100 * e_p, 100 * e_rise, r.warnings, r.dt, r.steps);
  }
  phys_result_free(&r);
}

static void print_grid(const char *name, const grid_stats *g) {
  print_message("%s: %d runs, bumper %.0e x mu, pad = %g x spring, ripple bound %.3f %%\n", name, g->runs,
                GRID_BUMPER_RATIO, GRID_PAD_RATIO, 100 * model_ripple_amplitude(GRID_BUMPER_RATIO, GRID_PAD_RATIO));
  print_message("  worst peak error      %+.4f %% (tolerance 0.5 %%) at %s\n", 100 * g->worst_peak, g->where_peak);
  print_message("  worst p(tmax) error   %+.4f %% (tolerance 1 %%)   at %s\n", 100 * g->worst_p, g->where_p);
  print_message("  worst tmax-t0 error   %+.4f %% (tolerance 1 %%)   at %s\n", 100 * g->worst_rise,
                g->where_rise);
  print_message("  worst t0 delay        %.4f %% of the rise time; worst energy error %.2e; most steps %ld\n",
                100 * g->worst_t0, g->worst_energy, g->max_steps);
}

/* Fixed PFMD: F^ = v sqrt(k m), p(tmax) = m v, tmax - t0 = (pi/2) sqrt(m/k), over the grid. */
static void test_closed_form_fixed(void **state) {
  (void)state;
  const double masses[] = {1, 10, 60}, ks[] = {10e3, 40e3, 150e3}, vs[] = {0.05, 0.3, 1.0};
  grid_stats g = {0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int l = 0; l < 3; l++) grid_point(&g, masses[i], ks[j], 0.0, vs[l]);
  print_grid("fixed PFMD closed forms", &g);
  assert_int_equal(g.failures, 0);
  assert_true(fabs(g.worst_peak) < 5e-3);
  assert_true(fabs(g.worst_p) < 1e-2);
  assert_true(fabs(g.worst_rise) < 1e-2);
}

/* Free PFMD: F^ = v sqrt(k mu), mu = m m_H / (m + m_H). Up to the peak the PFMD takes the momentum
 * m_H * (common speed) = m_H m v / (m + m_H) = mu v (not m v): at the peak both move at m v / (m + m_H);
 * and tmax - t0 = (pi/2) sqrt(mu/k). */
static void test_closed_form_free(void **state) {
  (void)state;
  const double masses[] = {1, 10, 60}, ks[] = {10e3, 40e3, 150e3}, mhs[] = {0.6, 4.4, 75}, vs[] = {0.05, 1.0};
  grid_stats g = {0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int h = 0; h < 3; h++)
        for (int l = 0; l < 2; l++) grid_point(&g, masses[i], ks[j], mhs[h], vs[l]);
  print_grid("free PFMD closed forms", &g);
  assert_int_equal(g.failures, 0);
  assert_true(fabs(g.worst_peak) < 5e-3);
  assert_true(fabs(g.worst_p) < 1e-2);
  assert_true(fabs(g.worst_rise) < 1e-2);
}

static void reference_run(const phys_model *m, const phys_options *o, double duration, phys_trace *out,
                          ref_result *rr) {
  ref_options ro;
  ref_options_default(&ro);
  ro.gap = m->speed * o->approach_time;
  ro.duration = duration;
  assert_int_equal(ref_rk4_simulate(m, &ro, out, NULL, NULL, rr), 0);
}

/* The bumper's own mode ripples the load cell near the flat top: the closed-form errors shrink with the
 * bumper mass, as sqrt(m_B/m) / 2 for pad = spring. */
static void test_bumper_mass_convergence(void **state) {
  (void)state;
  const double ratios[] = {1e-2, 1e-3, 1e-4, 1e-5};
  const double mass = 10, k = 25e3, v = 0.3;
  double e_peak[4], e_rise[4], e_p[4], e_ref[4];
  for (int i = 0; i < 4; i++) {
    phys_model m;
    phys_options o;
    phys_result r = {0};
    model_series(&m, mass, k, 0.0, v, ratios[i], 1.0);
    closed_form_options(&o);
    simulate(&m, &o, NULL, &r);
    double peak = v * sqrt(k * mass), rise = 0.5 * PI * sqrt(mass / k);
    e_peak[i] = rel_err(r.features.peak_force, peak);
    e_p[i] = rel_err(r.features.momentum, mass * v);
    e_rise[i] = rel_err(r.features.peak_time - r.features.contact_start, rise);
    phys_trace ref = {0};
    ref_result rr;
    reference_run(&m, &o, o.approach_time + 4 * rise, &ref, &rr);
    double ref_peak = model_trace_max(&ref, NULL);
    e_ref[i] = rel_err(ref_peak, peak);
    double a = model_ripple_amplitude(ratios[i], 1.0);
    print_message("m_B/m = %.0e (ripple bound %.3f %%): Bullet peak %+.4f %%, p(tmax) %+.4f %%, tmax-t0 %+.4f %%; "
                  "RK4 reference peak %+.4f %%; Bullet vs RK4 %+.4f %% (dt %.3g s, %ld steps)\n",
                  ratios[i], 100 * a, 100 * e_peak[i], 100 * e_p[i], 100 * e_rise[i], 100 * e_ref[i],
                  100 * rel_err(r.features.peak_force, ref_peak), r.dt, r.steps);
    /* the error is the ripple: bounded by its amplitude, and the engine agrees with the exact model */
    assert_true(fabs(e_peak[i]) <= 1.2 * a + 1e-3);
    /* the peak moves to the ripple crest nearest the true top, within half a ripple period: tmax - t0 by
     * up to 2a, and p(tmax), which grows at the rate F^ there, by up to (pi/2) 2a = pi a */
    assert_true(fabs(e_rise[i]) <= 2.4 * a + 2e-3);
    assert_true(fabs(e_p[i]) <= 1.2 * PI * a + 2e-3);
    assert_true(fabs(rel_err(r.features.peak_force, ref_peak)) < 5e-3);
    phys_trace_free(&ref);
    phys_result_free(&r);
  }
  assert_true(fabs(e_peak[0]) > fabs(e_peak[1]));
  assert_true(fabs(e_peak[0]) > fabs(e_peak[2]));
  assert_true(fabs(e_peak[1]) > fabs(e_peak[3]));
  assert_true(fabs(e_ref[0]) > fabs(e_ref[1]) && fabs(e_ref[1]) > fabs(e_ref[2]));
  assert_true(fabs(e_p[0]) > fabs(e_p[3]) && fabs(e_rise[0]) > fabs(e_rise[3]));
}

/* --- the full damped model against the RK4 reference --- */

/* Compares a phys_simulate run with the reference: peak within 0.5 %, RMS over the contact within 1 %. */
static void compare_with_reference(const char *name, const phys_model *m) {
  phys_options o;
  phys_options_default(&o);
  phys_result r = {0};
  simulate(m, &o, NULL, &r);
  phys_trace ref = {0};
  ref_result rr;
  ref_options ro;
  ref_options_default(&ro);
  ro.gap = m->speed * o.approach_time;
  ro.duration = r.end_time;
  assert_int_equal(ref_rk4_simulate(m, &ro, &ref, NULL, NULL, &rr), 0);
  double ref_t = NAN, ref_peak = model_trace_max(&ref, &ref_t);
  double t_from = rr.contact_time, t_to = isnan(rr.separation_time) ? r.end_time : rr.separation_time;
  if (t_to > r.end_time) t_to = r.end_time;
  size_t count = 0;
  double rms = model_rms_difference(&r.load_cell, &ref, t_from, t_to, &count) / ref_peak;
  double e_peak = rel_err(r.features.peak_force, ref_peak);
  print_message("%s: peak Bullet %.4f N, RK4 %.4f N (%+.4f %%, tolerance 0.5 %%), peak time %.5f vs %.5f s; "
                "RMS over the contact [%.4f, %.4f] s: %.4f %% of the peak (tolerance 1 %%); energy error %.2e "
                "(RK4 %.1e); dt %.3g s, %ld steps\n",
                name, r.features.peak_force, ref_peak, 100 * e_peak, r.features.peak_time, ref_t, t_from, t_to,
                100 * rms, r.energy_error, rr.energy_error, r.dt, r.steps);
  assert_true(count > 100);
  assert_true(fabs(e_peak) < 5e-3);
  assert_true(rms < 1e-2);
  phys_trace_free(&ref);
  phys_result_free(&r);
}

/* The two-mass model, with a free PFMD of free_mass kg (0: fixed), guide friction [N], optionally Hunt-Crossley. */
static void compare_two_mass(const char *name, double free_mass, double friction, int hunt_crossley) {
  phys_model m;
  model_two_mass(&m);
  if (hunt_crossley) model_hunt_crossley(&m);
  m.free_mass = free_mass;
  m.guide_friction = friction; /* reference: Coulomb regularised with tanh(v / 1e-4 m/s) */
  compare_with_reference(name, &m);
}

static void test_reference_two_mass_fixed(void **state) { (void)state, compare_two_mass("two-mass, Kelvin-Voigt, fixed", 0, 0, 0); }
static void test_reference_two_mass_free(void **state) { (void)state, compare_two_mass("two-mass, Kelvin-Voigt, free 17 kg", 17, 0, 0); }
static void test_reference_two_mass_free_friction(void **state) {
  (void)state, compare_two_mass("two-mass, Kelvin-Voigt, free 4 kg, friction 2 N", 4, 2, 0);
}
static void test_reference_hunt_crossley_fixed(void **state) { (void)state, compare_two_mass("two-mass, Hunt-Crossley, fixed", 0, 0, 1); }
static void test_reference_hunt_crossley_free(void **state) {
  (void)state, compare_two_mass("two-mass, Hunt-Crossley, free 10 kg", 10, 0, 1);
}

static void test_reference_rigid_damped(void **state) {
  (void)state;
  phys_model m;
  phys_model_default(&m); /* rigid 10 kg, default Kelvin-Voigt pad, 0.1 kg bumper */
  m.speed = 0.5;
  compare_with_reference("rigid 10 kg, default pad, fixed, 0.5 m/s", &m);
  m.free_mass = 4.4;
  compare_with_reference("rigid 10 kg, default pad, free 4.4 kg", &m);
}

/* --- energy balance, unilateral pad, separation --- */

/* One passive run: the self-reported energy balance (result.energy_error), the warnings, and the true
 * energy of the Bullet trajectory: the mechanical energy of its final state against the RK4 reference's
 * at the same time (the reference's own balance is exact to 1e-9). Returns 1 when every check holds. */
static int check_energy_at(const char *name, const phys_model *m, double dt, double tolerance,
                           double *worst_reported, double *worst_true) {
  phys_options o;
  phys_options_default(&o);
  o.dt = dt;
  phys_result r = {0};
  simulate(m, &o, NULL, &r);
  phys_state s;
  phys_world_state(world, &s);
  phys_trace ref = {0};
  ref_result rr;
  ref_options ro;
  ref_options_default(&ro);
  ro.gap = m->speed * o.approach_time;
  ro.duration = s.time;
  assert_int_equal(ref_rk4_simulate(m, &ro, &ref, NULL, NULL, &rr), 0);
  double e0 = 0.5 * phys_model_robot_mass(m) * m->speed * m->speed;
  double true_err = (model_mechanical_energy(m, s.position, s.velocity) - model_mechanical_energy(m, rr.position, rr.velocity)) / e0;
  int ok = isfinite(r.energy_error) && r.energy_error < tolerance && fabs(true_err) < tolerance &&
           !(r.warnings & (PHYS_WARN_NO_SEPARATION | PHYS_WARN_TIME_LIMIT | PHYS_WARN_DIVERGED | PHYS_WARN_NO_CONTACT)) &&
           isfinite(r.features.contact_duration) && r.features.contact_duration > 0;
  print_message("%s %-46s energy_error %.3e (tolerance %.0e); Bullet end energy vs RK4 %+.2e E0; dissipated "
                "%.1f %% of E0; warnings 0x%x; dt %.3g s\n",
                ok ? "  ok" : "FAIL", name, r.energy_error, tolerance, true_err, 100 * rr.dissipated / e0, r.warnings,
                r.dt);
  if (r.energy_error > *worst_reported) *worst_reported = r.energy_error;
  if (fabs(true_err) > *worst_true) *worst_true = fabs(true_err);
  phys_trace_free(&ref);
  phys_result_free(&r);
  return ok;
}

/* At the default step with the tolerance of 0.5 % of the input energy. */
static int check_energy(const char *name, const phys_model *m, double *worst_reported, double *worst_true) {
  return check_energy_at(name, m, 0.0, 5e-3, worst_reported, worst_true);
}

/* Undamped: nothing is dissipated, so the balance checks the integrator and the pad's unilateral switch. */
static void test_energy_balance_undamped(void **state) {
  (void)state;
  phys_model m;
  double worst = 0, worst_true = 0;
  int ok = 1;
  model_series(&m, 10, 25e3, 0, 0.3, 1e-3, 1.0);
  ok &= check_energy("rigid 10 kg, fixed", &m, &worst, &worst_true);
  model_series(&m, 60, 150e3, 0.6, 1.0, 1e-3, 1.0);
  ok &= check_energy("rigid 60 kg, free 0.6 kg, 1 m/s", &m, &worst, &worst_true);
  model_series(&m, 1, 10e3, 75, 0.05, 1e-3, 4.0);
  ok &= check_energy("rigid 1 kg, free 75 kg, 0.05 m/s", &m, &worst, &worst_true);
  model_two_mass(&m);
  m.joint_damping = 0;
  m.pad_damping = 0;
  ok &= check_energy("two-mass, fixed", &m, &worst, &worst_true);
  m.free_mass = 17;
  ok &= check_energy("two-mass, free 17 kg", &m, &worst, &worst_true);
  print_message("undamped: worst energy_error %.3e, worst true energy error %.2e E0\n", worst, worst_true);
  assert_true(ok);
}

/* Damped (joint and pad damping, Hunt-Crossley, friction) at the default step: the balance must include
 * what was dissipated. */
static void test_energy_balance_damped(void **state) {
  (void)state;
  phys_model m;
  double worst = 0, worst_true = 0;
  int ok = 1;
  model_two_mass(&m);
  ok &= check_energy("two-mass KV, fixed", &m, &worst, &worst_true);
  m.free_mass = 17;
  ok &= check_energy("two-mass KV, free 17 kg", &m, &worst, &worst_true);
  m.guide_friction = 2;
  m.free_mass = 4;
  ok &= check_energy("two-mass KV, free 4 kg, friction 2 N", &m, &worst, &worst_true);
  model_two_mass(&m);
  m.pad_damping = 0;
  ok &= check_energy("two-mass, joint damping only, fixed", &m, &worst, &worst_true);
  model_two_mass(&m);
  model_hunt_crossley(&m);
  ok &= check_energy("two-mass Hunt-Crossley, fixed", &m, &worst, &worst_true);
  m.pad_damping = 5e6; /* strongly damped */
  ok &= check_energy("two-mass Hunt-Crossley, fixed, d_D 5e6", &m, &worst, &worst_true);
  phys_model_default(&m);
  ok &= check_energy("default model (rigid 10 kg, KV d_D 50)", &m, &worst, &worst_true);
  m.free_mass = 4.4;
  ok &= check_energy("default model, free 4.4 kg", &m, &worst, &worst_true);
  phys_model_default(&m);
  m.pad_damping = 300;
  ok &= check_energy("rigid 10 kg, KV d_D 300, fixed", &m, &worst, &worst_true);
  print_message("damped, default step: worst energy_error %.3e, worst true energy error %.2e E0\n", worst,
                worst_true);
  assert_true(ok);
}

/* The balance is a consistency check, so it must converge with the step: at dt = 1e-5 s it stays within
 * 0.1 %, also for a pad damped enough to stop pushing while still compressed (end of restitution). */
static void test_energy_balance_fine_step(void **state) {
  (void)state;
  phys_model m;
  double worst = 0, worst_true = 0;
  int ok = 1;
  model_two_mass(&m);
  ok &= check_energy_at("two-mass KV, fixed", &m, 1e-5, 1e-3, &worst, &worst_true);
  phys_model_default(&m);
  ok &= check_energy_at("default model", &m, 1e-5, 1e-3, &worst, &worst_true);
  m.pad_damping = 300;
  ok &= check_energy_at("rigid 10 kg, KV d_D 300", &m, 1e-5, 1e-3, &worst, &worst_true);
  m.pad_damping = 700;
  ok &= check_energy_at("rigid 10 kg, KV d_D 700", &m, 1e-5, 1e-3, &worst, &worst_true);
  print_message("damped, dt 1e-5 s: worst energy_error %.3e, worst true energy error %.2e E0\n", worst, worst_true);
  assert_true(ok);
}

/* A heavily damped pad (d_D 500 ... 2000 N s/m on the default 0.1 kg bumper) is a valid model: the
 * automatic step must stay stable and accurate. An explicit damper needs d_D dt / m_B < 2 to be stable,
 * and well below that to be accurate. */
static void test_heavy_pad_damping_auto_step(void **state) {
  (void)state;
  const double dampings[] = {200, 300, 500, 2000};
  int ok = 1;
  for (int i = 0; i < 4; i++) {
    phys_model m;
    phys_model_default(&m);
    m.pad_damping = dampings[i];
    phys_options o;
    phys_options_default(&o);
    phys_result r = {0};
    simulate(&m, &o, NULL, &r);
    phys_trace ref = {0};
    ref_result rr;
    reference_run(&m, &o, r.end_time > 0.1 ? r.end_time : 0.1, &ref, &rr);
    double ref_peak = model_trace_max(&ref, NULL), e = rel_err(r.features.peak_force, ref_peak);
    double mu_pad = m.link_mass * m.bumper_mass / (m.link_mass + m.bumper_mass);
    int good = !(r.warnings & PHYS_WARN_DIVERGED) && fabs(e) < 5e-3;
    print_message("%s d_D %.0f N s/m: automatic dt %.3g s, d_D dt / mu_pad = %.2f; peak %.2f N vs RK4 %.2f N "
                  "(%+.2f %%); energy_error %.3g; warnings 0x%x\n",
                  good ? "  ok" : "FAIL", m.pad_damping, r.dt, m.pad_damping * r.dt / mu_pad, r.features.peak_force,
                  ref_peak, 100 * e, r.energy_error, r.warnings);
    ok &= good;
    phys_trace_free(&ref);
    phys_result_free(&r);
  }
  assert_true(ok);
}

/* The reference's own energy balance, so that the oracle is itself checked. */
static void test_reference_energy(void **state) {
  (void)state;
  phys_model m;
  model_two_mass(&m);
  m.free_mass = 4;
  m.guide_friction = 2;
  phys_trace tr = {0};
  ref_result rr;
  ref_options ro;
  ref_options_default(&ro);
  ro.duration = 0.1;
  assert_int_equal(ref_rk4_simulate(&m, &ro, &tr, NULL, NULL, &rr), 0);
  double e0 = 0.5 * (m.drive_mass + m.link_mass) * m.speed * m.speed;
  print_message("RK4 reference (damped, free, friction): energy error %.2e, dissipated %.4f of %.4f J\n",
                rr.energy_error, rr.dissipated, e0);
  assert_true(rr.energy_error < 1e-6);
  assert_true(rr.dissipated > 0 && rr.dissipated < e0);
  model_hunt_crossley(&m);
  assert_int_equal(ref_rk4_simulate(&m, &ro, &tr, NULL, NULL, &rr), 0);
  print_message("RK4 reference (Hunt-Crossley): energy error %.2e\n", rr.energy_error);
  assert_true(rr.energy_error < 1e-6);
  phys_trace_free(&tr);
}

/* The pad law itself, from the documented formula: never negative, zero without compression, equal to
 * max(0, law) while compressed (also at the end of restitution, with a negative rate). */
static void test_pad_force_unilateral(void **state) {
  (void)state;
  phys_model m;
  int checked = 0, pushing = 0, cut = 0;
  double worst_law = 0, worst_lin = 0, worst_energy = 0;
  for (int law = 0; law < 2; law++) {
    phys_model_default(&m);
    if (law) model_hunt_crossley(&m);
    else m.pad_damping = 500;
    for (int i = -20; i <= 200; i++) {
      double d = 1e-4 * i; /* -2 mm ... 20 mm */
      for (int j = -50; j <= 50; j++) {
        double rate = 0.1 * j; /* -5 ... 5 m/s */
        double f = phys_pad_force(&m, d, rate);
        double k, c;
        int active = phys_pad_coefficients(&m, d, rate, &k, &c);
        checked++;
        assert_true(isfinite(f));
        assert_true(f >= 0.0);
        double law_f = 0;
        if (d > 0)
          law_f = law ? pow(d, m.pad_exponent) * (m.pad_stiffness + m.pad_damping * rate)
                      : m.pad_stiffness * d + m.pad_damping * rate;
        double expected = law_f > 0 ? law_f : 0;
        if (d <= 0) assert_true(f == 0.0);
        double scale = fabs(m.pad_stiffness * (d > 0 ? pow(d, law ? m.pad_exponent : 1.0) : 0)) + 1e-9;
        double e = fabs(f - expected) / (scale + expected);
        if (e > worst_law) worst_law = e;
        assert_true(e < 1e-9);
        assert_int_equal(active, f > 0);
        double lin = fabs(k * d + c * rate - f) / (scale + f);
        if (lin > worst_lin) worst_lin = lin;
        assert_true(lin < 1e-9);
        if (f > 0) pushing++;
        if (d > 0 && f == 0) cut++;
      }
      if (d > 0) { /* elastic energy: its derivative is the elastic force */
        double h = 1e-7, de = (phys_pad_energy(&m, d + h) - phys_pad_energy(&m, d - h)) / (2 * h);
        double fel = law ? m.pad_stiffness * pow(d, m.pad_exponent) : m.pad_stiffness * d;
        double e = fabs(de - fel) / fel;
        if (d > 1e-3 && e > worst_energy) worst_energy = e;
        if (d > 1e-3) assert_true(e < 1e-5);
      } else {
        assert_true(phys_pad_energy(&m, d) == 0.0);
      }
    }
    /* end of restitution: compressed but opening faster than the pad recovers */
    double d = 1e-3, rate = law ? -2.0 : -m.pad_stiffness * d / m.pad_damping * 1.5;
    assert_true(phys_pad_force(&m, d, rate) == 0.0);
  }
  print_message("pad law: %d points, %d pushing, %d compressed but cut to 0; worst |F - max(0, law)| %.1e, "
                "worst linearisation mismatch %.1e, worst dE/dd vs elastic force %.1e\n",
                checked, pushing, cut, worst_law, worst_lin, worst_energy);
  assert_true(cut > 0 && pushing > 0);
}

/* --- Coulomb friction of the free carrier: a sliding block after the impact --- */

static void test_guide_friction_sliding_block(void **state) {
  (void)state;
  phys_model m;
  phys_model_default(&m);
  m.link_mass = 2.0; /* lighter than the PFMD: the robot bounces back and cannot hit it again */
  m.speed = 0.5;
  m.pad_damping = 0;
  m.bumper_mass = 1e-3; /* light: the bumper's ringing after separation hardly moves the carrier */
  m.free_mass = 10.0;
  m.guide_friction = 5.0;
  phys_options o;
  phys_options_default(&o);
  double dt = phys_model_step(&m, &o);
  char msg[256] = "";
  assert_int_equal(phys_model_check(&m, &o, msg, sizeof msg), PHYS_OK);
  assert_int_equal(phys_world_setup(world, &m, dt, m.speed * o.approach_time, 0.0, o.solver_iterations, msg, sizeof msg),
                   PHYS_OK);
  const double mc = m.free_mass - m.bumper_mass, F = m.guide_friction, duration = 0.8;
  const long n = (long)(duration / dt);
  double *time = test_malloc(sizeof(double) * (size_t)n), *mom = test_malloc(sizeof(double) * (size_t)n);
  double *vc = test_malloc(sizeof(double) * (size_t)n), *xc = test_malloc(sizeof(double) * (size_t)n);
  double *imp = test_malloc(sizeof(double) * (size_t)n);
  long last_active = -1;
  int episodes = 0, was_active = 0;
  for (long k = 0; k < n; k++) {
    phys_state s;
    assert_int_equal(phys_world_step(world, &s, msg, sizeof msg), PHYS_OK);
    time[k] = s.time;
    mom[k] = m.bumper_mass * s.velocity[PHYS_BUMPER] + mc * s.velocity[PHYS_CARRIER]; /* PFMD momentum */
    vc[k] = s.velocity[PHYS_CARRIER];
    xc[k] = s.position[PHYS_CARRIER];
    imp[k] = s.friction_impulse;
    if (s.pad_active) last_active = k;
    episodes += s.pad_active && !was_active;
    was_active = s.pad_active;
  }
  /* The light bumper rings back into the pad once (the RK4 reference shows the same second contact), so
   * the block is free from the step after the last pad activity. */
  assert_true(last_active > 0 && last_active + 1000 < n);
  long k0 = last_active + 1, k_stop = -1;
  double t_sep = time[k0], p_sep = mom[k0];
  double worst_slope = 0, worst_impulse = 0, worst_rest_v = 0, worst_rest_x = 0;
  long sliding = 0;
  for (long k = k0 + 1; k < n; k++) {
    if (k_stop < 0 && vc[k] > 0) {
      /* sliding: the PFMD's momentum falls at exactly F, the friction impulse is F dt against the motion */
      double e = fabs(mom[k] - (p_sep - F * (time[k] - t_sep))) / p_sep;
      if (e > worst_slope) worst_slope = e;
      double ei = fabs(-imp[k] - F * dt) / (F * dt);
      if (ei > worst_impulse) worst_impulse = ei;
      sliding++;
    } else if (k_stop < 0) {
      k_stop = k;
    } else if (time[k] <= time[k_stop] + 0.2) {
      double ev = fabs(vc[k]), ex = fabs(xc[k] - xc[k_stop]);
      if (ev > worst_rest_v) worst_rest_v = ev;
      if (ex > worst_rest_x) worst_rest_x = ex;
    }
  }
  double t_stop = k_stop >= 0 ? time[k_stop] : NAN;
  double t_expected = t_sep + p_sep / F; /* stops m_H v0 / F after separation */
  print_message("sliding block (m_H %g kg, F %g N, dt %.3g s, %d contact episodes): free from %.5f s at %.5f m/s "
                "(frictionless elastic impact %.5f); deceleration F/m_H = %.4f m/s^2; worst momentum deviation from "
                "p0 - F t %.2e of p0 over %ld steps; worst |friction impulse| vs F dt %.2e; stop at %.5f s, "
                "expected %.5f s (%+.3f ms); at rest for 0.2 s: |v| <= %.2e m/s, drift %.2e m\n",
                m.free_mass, F, dt, episodes, t_sep, p_sep / m.free_mass,
                2 * m.link_mass * m.speed / (m.link_mass + m.free_mass), F / m.free_mass, worst_slope, sliding,
                worst_impulse, t_stop, t_expected, 1e3 * (t_stop - t_expected), worst_rest_v, worst_rest_x);
  test_free(time);
  test_free(mom);
  test_free(vc);
  test_free(xc);
  test_free(imp);
  assert_true(p_sep > 0);
  assert_true(k_stop > 0); /* stopped ... */
  assert_true(t_stop + 0.2 < duration); /* ... with 0.2 s of rest observed */
  assert_true(sliding > 1000);
  assert_true(worst_slope < 1e-3);
  assert_true(worst_impulse < 1e-3);
  assert_true(fabs(t_stop - t_expected) < 0.01 * (t_expected - t_sep) + 3 * dt);
  assert_true(worst_rest_v < 1e-6);
  assert_true(worst_rest_x < 1e-6);
}

/* --- device sampling, saturation, noise --- */

static void ramp(phys_trace *tr, double t_first, double t_last, double step, double slope, double offset) {
  phys_trace_clear(tr);
  long n = lround((t_last - t_first) / step);
  for (long i = 0; i <= n; i++) {
    double t = t_first + (double)i * step;
    assert_int_equal(phys_trace_push(tr, t, offset + slope * (t - t_first)), PHYS_OK);
  }
}

static void test_device_sampling(void **state) {
  (void)state;
  phys_trace in = {0}, out = {0};
  phys_device dev;
  phys_device_default(&dev);
  dev.sample_rate = 2000;
  int saturated = -1;
  ramp(&in, 0.0123, 0.1123, 1e-5, 1000.0, 5.0); /* F = 5 + 1000 (t - 0.0123) N */
  assert_int_equal(phys_device_record(&dev, &in, &out, &saturated), PHYS_OK);
  assert_int_equal(saturated, 0);
  assert_int_equal(out.n, 201);
  double worst_t = 0, worst_f = 0;
  for (size_t k = 0; k < out.n; k++) {
    double t = 0.0123 + 5e-4 * (double)k;
    double et = fabs(out.time[k] - t), ef = fabs(out.force[k] - phys_trace_at(&in, t));
    if (et > worst_t) worst_t = et;
    if (ef > worst_f) worst_f = ef;
    if (k) assert_true(fabs(out.time[k] - out.time[k - 1] - 5e-4) < 1e-12);
    assert_true(fabs(out.force[k] - (5.0 + 1000.0 * (t - 0.0123))) < 1e-9);
  }
  print_message("2 kHz ramp: %zu samples, worst time error %.1e s, worst force vs interpolation %.1e N\n", out.n,
                worst_t, worst_f);
  assert_true(worst_t < 1e-12 && worst_f < 1e-9);
  /* a coarse input (1 ms) sampled at 2 kHz: the samples between input points are interpolated */
  ramp(&in, 0.0, 0.01, 1e-3, 100.0, 0.0);
  for (size_t i = 0; i < in.n; i++) in.force[i] = (i % 2) ? 10.0 : 0.0; /* zigzag */
  assert_int_equal(phys_device_record(&dev, &in, &out, NULL), PHYS_OK);
  assert_int_equal(out.n, 21);
  for (size_t k = 0; k < out.n; k++) assert_true(fabs(out.force[k] - ((k % 2) ? 5.0 : (k % 4 == 2 ? 10.0 : 0.0))) < 1e-9);
  phys_trace_free(&in);
  phys_trace_free(&out);
}

static void test_device_saturation(void **state) {
  (void)state;
  phys_trace in = {0}, out = {0};
  phys_device dev;
  phys_device_default(&dev);
  dev.sample_rate = 2000;
  dev.range_max = 500;
  int saturated = 0;
  ramp(&in, 0.0, 0.1, 1e-5, 8000.0, -100.0); /* -100 ... 700 N */
  assert_int_equal(phys_device_record(&dev, &in, &out, &saturated), PHYS_OK);
  assert_int_equal(saturated, 1);
  int clipped = 0, zeroed = 0;
  for (size_t k = 0; k < out.n; k++) {
    double f = phys_trace_at(&in, out.time[k]);
    double expected = f > 500 ? 500 : (f < 0 ? 0 : f);
    assert_true(fabs(out.force[k] - expected) < 1e-9);
    clipped += f > 500;
    zeroed += f < 0;
  }
  print_message("saturation: %d of %zu samples clipped at 500 N, %d negative read as 0\n", clipped, out.n, zeroed);
  assert_true(clipped > 0 && zeroed > 0);
  dev.range_max = 1000;
  saturated = 1;
  assert_int_equal(phys_device_record(&dev, &in, &out, &saturated), PHYS_OK);
  assert_int_equal(saturated, 0);
  /* through phys_simulate: an impact of about 600 N on a PRMS-like recorder (2 kHz, 0...500 N) */
  phys_model m;
  phys_model_default(&m);
  m.speed = 1.3;
  phys_options o;
  phys_options_default(&o);
  phys_result r = {0};
  dev.range_max = 500;
  simulate(&m, &o, &dev, &r);
  double rec_max = model_trace_max(&r.recorded, NULL);
  print_message("impact peak %.1f N recorded by a 2 kHz 500 N device: recorded max %.1f N, warnings 0x%x\n",
                r.features.peak_force, rec_max, r.warnings);
  assert_true(r.features.peak_force > 500);
  assert_true(r.warnings & PHYS_WARN_SATURATED);
  assert_true(fabs(rec_max - 500) < 1e-9);
  assert_true(fabs(r.recorded.time[1] - r.recorded.time[0] - 5e-4) < 1e-12);
  dev.range_max = 1000;
  simulate(&m, &o, &dev, &r);
  print_message("same impact on a 1000 N range: recorded peak %.2f N vs step trace %.2f N (%+.3f %%)\n",
                r.recorded_features.peak_force, r.features.peak_force,
                100 * rel_err(r.recorded_features.peak_force, r.features.peak_force));
  assert_false(r.warnings & PHYS_WARN_SATURATED);
  assert_true(fabs(rel_err(r.recorded_features.peak_force, r.features.peak_force)) < 0.01);
  phys_result_free(&r);
  phys_trace_free(&in);
  phys_trace_free(&out);
}

static void test_device_noise(void **state) {
  (void)state;
  phys_trace in = {0}, a = {0}, b = {0}, c = {0};
  phys_device dev;
  phys_device_default(&dev);
  dev.noise_std = 2.0;
  dev.seed = 7;
  ramp(&in, 0.0, 1.0, 1e-3, 0.0, 100.0); /* constant 100 N for 1 s: 10001 samples at 10 kHz */
  assert_int_equal(phys_device_record(&dev, &in, &a, NULL), PHYS_OK);
  assert_int_equal(phys_device_record(&dev, &in, &b, NULL), PHYS_OK);
  dev.seed = 8;
  assert_int_equal(phys_device_record(&dev, &in, &c, NULL), PHYS_OK);
  assert_int_equal(a.n, 10001);
  assert_int_equal(a.n, b.n);
  assert_int_equal(a.n, c.n);
  assert_memory_equal(a.force, b.force, a.n * sizeof(double));
  size_t differ = 0;
  double sum = 0, sum2 = 0;
  for (size_t k = 0; k < a.n; k++) {
    differ += a.force[k] != c.force[k];
    double e = a.force[k] - 100.0;
    sum += e;
    sum2 += e * e;
  }
  double mean = sum / (double)a.n, std = sqrt(sum2 / (double)a.n - mean * mean);
  print_message("noise 2 N, seed 7: mean %+.4f N (4 sigma bound %.4f), std %.4f N (%+.2f %%); seed 8 differs in "
                "%zu of %zu samples; same seed identical\n",
                mean, 4 * 2.0 / sqrt((double)a.n), std, 100 * rel_err(std, 2.0), differ, a.n);
  assert_true(fabs(mean) < 4 * 2.0 / sqrt((double)a.n));
  assert_true(fabs(std / 2.0 - 1.0) < 0.05);
  assert_true(differ > a.n * 9 / 10);
  phys_trace_free(&in);
  phys_trace_free(&a);
  phys_trace_free(&b);
  phys_trace_free(&c);
}

/* --- trace analysis on a half-sine F = A sin(w (t - t0)) --- */

static void test_trace_half_sine(void **state) {
  (void)state;
  const double A = 200.0, w = 2 * PI * 10.0, t0 = 0.0123 + 3.7e-6, step = 1e-5;
  phys_trace tr = {0};
  for (long i = 0; i <= 10000; i++) {
    double t = step * (double)i, s = w * (t - t0);
    assert_int_equal(phys_trace_push(&tr, t, (s > 0 && s < PI) ? A * sin(s) : 0.0), PHYS_OK);
  }
  phys_options o;
  phys_options_default(&o);
  o.onset_fraction = 1e-4;
  o.onset_force = 0;
  phys_trace_features f;
  char msg[128];
  assert_int_equal(phys_trace_analyse(&tr, &o, &f, msg, sizeof msg), PHYS_OK);
  double e_peak = rel_err(f.peak_force, A), e_tp = f.peak_time - (t0 + 0.5 * PI / w);
  double e_p = rel_err(f.momentum, A / w), e_tri = rel_err(f.momentum_triangle, 0.5 * PI / w * A / 2);
  double t_on = t0 + asin(1e-4) / w, e_t0 = f.contact_start - t_on, e_t0_true = f.contact_start - t0;
  double e_end = f.contact_end - (t0 + (PI - asin(1e-4)) / w);
  print_message("half-sine A=%g N, w=%.2f rad/s, t0=%.7f s, samples every %g s: peak %+.2e, peak time %+.2e s, "
                "p %+.2e (A/w), p_app %+.2e, t0 %+.2e s vs the onset crossing (%+.2e s vs the true start), "
                "end %+.2e s, integral of the whole %+.2e (2A/w)\n",
                A, w, t0, step, e_peak, e_tp, e_p, e_tri, e_t0, e_t0_true, e_end,
                rel_err(phys_trace_integral(&tr, 0, 0.1), 2 * A / w));
  assert_true(fabs(e_peak) < 1e-6);
  assert_true(fabs(e_tp) < 1e-7);
  assert_true(fabs(e_p) < 1e-4);
  assert_true(fabs(e_tri) < 1e-4);
  /* the 1e-4 crossing lies inside the first sample interval after t0: linear interpolation from the zero
   * sample before t0 can only place it within one interval */
  assert_true(fabs(e_t0) < step);
  assert_true(fabs(e_t0_true) < step);
  assert_true(fabs(e_end) < step); /* the same at the end: the crossing lies in the last interval */
  assert_true(fabs(f.onset_threshold - 1e-4 * f.peak_force) < 1e-12);
  assert_true(fabs(f.contact_duration - (f.contact_end - f.contact_start)) < 1e-15);
  assert_true(fabs(rel_err(phys_trace_integral(&tr, 0, 0.1), 2 * A / w)) < 1e-4);
  /* a 1 % onset lies 16 samples in, where the interpolated crossing is exact to ~1e-10 s */
  o.onset_fraction = 1e-2;
  assert_int_equal(phys_trace_analyse(&tr, &o, &f, msg, sizeof msg), PHYS_OK);
  double e_t1 = f.contact_start - (t0 + asin(1e-2) / w), e_p1 = rel_err(f.momentum, A / w * sqrt(1 - 1e-4));
  print_message("onset 1 %%: t0 %+.2e s vs the crossing, p %+.2e vs A/w cos(asin 0.01)\n", e_t1, e_p1);
  assert_true(fabs(e_t1) < 1e-9);
  assert_true(fabs(e_p1) < 1e-6);
  o.onset_fraction = 1e-4;
  /* the onset force wins when it is larger: t0 moves to the 20 N crossing */
  o.onset_force = 20.0;
  assert_int_equal(phys_trace_analyse(&tr, &o, &f, msg, sizeof msg), PHYS_OK);
  assert_true(fabs(f.contact_start - (t0 + asin(0.1) / w)) < 1e-6);
  assert_true(fabs(f.onset_threshold - 20.0) < 1e-12);
  /* too short or empty traces are refused */
  tr.n = 2;
  assert_int_equal(phys_trace_analyse(&tr, &o, &f, msg, sizeof msg), PHYS_ERR_INVALID);
  phys_trace_free(&tr);
}

/* The stop drive (a torque-limited cobot drive that trips at controller cycles): tests/test_mechanisms.c. */

/* --- the automatic step: the peers' cases and the test matrix against the RK4 reference (issues 16, 18) --- */

/* Runs model m at the automatic step (with stop rule `stop`) against the reference; prints the errors and
 * returns 1 when peak and p are within 1e-3 and no warning came. */
static int accurate(const char *name, const phys_model *m, phys_stop_rule stop, ref_accuracy *a) {
  phys_options o;
  phys_options_default(&o);
  o.stop = stop;
  char msg[256] = "";
  if (ref_accuracy_run(world, m, &o, a, msg, sizeof msg) != 0) fail_msg("%s: %s", name, msg);
  int ok = fabs(a->peak_error) <= 1e-3 && fabs(a->momentum_error) <= 1e-3 && a->warnings == 0;
  print_message("%s %-64s peak %+.4f %%, p %+.4f %%, peak time %+.3f ms; dt %.3g s, %ld steps\n", ok ? "  ok" : "FAIL",
                name, 100 * a->peak_error, 100 * a->momentum_error, 1e3 * a->peak_time_error, a->dt, a->steps);
  return ok;
}

/* The peers' cases B and C: the RK4 reference gives the peers' values (to their printed digits; their p
 * runs from first contact), and the automatic step, whole contact or stopped once the features are
 * certain, is within 1e-3 of it in peak and p (from t0, analysed alike) and 0.1 % of the rise in peak time. */
static void test_peer_cases(void **state) {
  (void)state;
  const double contact = 1e-3; /* the default approach time: contact in the trace */
  for (int c = 0; c < 2; c++) {
    peer_case pc;
    peer_case_get(c ? 'C' : 'B', &pc);
    ref_accuracy a, stopped;
    int ok = accurate(c ? "peer case C" : "peer case B", &pc.model, PHYS_STOP_AFTER_CONTACT, &a);
    ok &= accurate(c ? "peer case C, features" : "peer case B, features", &pc.model, PHYS_STOP_FEATURES_CERTAIN, &stopped);
    print_message("  reference %s: peak %.4f N (peers %.4f) at %.3f ms (%.3f), p from contact %.5f N s (%.5f)\n",
                  pc.name, a.reference.peak_force, pc.peak_force, 1e3 * (a.reference.peak_time - contact),
                  1e3 * pc.peak_time, a.reference_momentum_from_contact, pc.momentum);
    assert_true(fabs(a.reference.peak_force / pc.peak_force - 1) < 1e-6);
    assert_true(fabs(a.reference.peak_time - contact - pc.peak_time) < 1.5e-6);
    assert_true(fabs(a.reference_momentum_from_contact / pc.momentum - 1) < 1e-5);
    assert_true(ok && fabs(a.peak_time_error) < 1e-3 * pc.peak_time && stopped.steps < a.steps);
  }
}

/* Issue 16's test matrix (tests/reference/matrix.h): every automatic step within 1e-3 in peak and p. */
static void test_step_matrix(void **state) {
  (void)state;
  int failures = 0;
  double worst_peak = 0, worst_p = 0, steps = 0;
  for (int i = 0; i < STEP_MATRIX_SIZE; i++) {
    phys_model m;
    char name[160];
    ref_accuracy a;
    step_matrix_model(i, &m, name, sizeof name);
    failures += !accurate(name, &m, PHYS_STOP_AFTER_CONTACT, &a);
    worst_peak = fmax(worst_peak, fabs(a.peak_error)), worst_p = fmax(worst_p, fabs(a.momentum_error));
    steps += (double)a.steps / STEP_MATRIX_SIZE;
  }
  print_message("step matrix: %d impacts, worst peak %.4f %%, worst p %.4f %% (tolerance 0.1 %%), %.0f steps on average\n",
                STEP_MATRIX_SIZE, 100 * worst_peak, 100 * worst_p, steps);
  assert_int_equal(failures, 0);
}

/* PHYS_STOP_FEATURES_CERTAIN ends a run early with the same peak, peak time, t0, p and p_app (its trace is
 * the start of the whole one), also as a device records them; a stop drive or gravity ends as before
 * (tests/reference/models.h). */
static void test_feature_stop(void **state) {
  (void)state;
  phys_device dev;
  phys_device_default(&dev);
  dev.sample_rate = 2000;
  for (int i = 0; i < MODEL_STOP_CASES; i++) {
    phys_model m;
    phys_options o;
    phys_result whole = {0}, early = {0};
    model_stop_case(i, &m);
    phys_options_default(&o);
    simulate(&m, &o, &dev, &whole);
    o.stop = PHYS_STOP_FEATURES_CERTAIN;
    simulate(&m, &o, &dev, &early);
    const phys_trace_features *a = &whole.features, *b = &early.features;
    print_message("case %d: %ld steps to %.1f ms, features certain after %ld steps (%.1f ms); peak %.4f N at %.3f ms, "
                  "device peak %.4f N vs %.4f N\n", i, whole.steps, 1e3 * whole.end_time, early.steps,
                  1e3 * early.end_time, b->peak_force, 1e3 * b->peak_time, early.recorded_features.peak_force,
                  whole.recorded_features.peak_force);
    assert_true(a->peak_force == b->peak_force && a->peak_time == b->peak_time && a->contact_start == b->contact_start);
    assert_true(a->momentum == b->momentum && a->momentum_triangle == b->momentum_triangle);
    assert_true(whole.recorded_features.peak_force == early.recorded_features.peak_force);
    assert_int_equal(whole.warnings, early.warnings);
    if (i < MODEL_STOP_BOUNDED) assert_true(early.steps < whole.steps && isnan(b->contact_duration));
    else assert_int_equal(early.steps, whole.steps);
    phys_result_free(&whole);
    phys_result_free(&early);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_closed_form_fixed),
      cmocka_unit_test(test_closed_form_free),
      cmocka_unit_test(test_bumper_mass_convergence),
      cmocka_unit_test(test_reference_energy),
      cmocka_unit_test(test_reference_two_mass_fixed),
      cmocka_unit_test(test_reference_two_mass_free),
      cmocka_unit_test(test_reference_two_mass_free_friction),
      cmocka_unit_test(test_reference_hunt_crossley_fixed),
      cmocka_unit_test(test_reference_hunt_crossley_free),
      cmocka_unit_test(test_reference_rigid_damped),
      cmocka_unit_test(test_energy_balance_undamped),
      cmocka_unit_test(test_energy_balance_damped),
      cmocka_unit_test(test_energy_balance_fine_step),
      cmocka_unit_test(test_heavy_pad_damping_auto_step),
      cmocka_unit_test(test_pad_force_unilateral),
      cmocka_unit_test(test_guide_friction_sliding_block),
      cmocka_unit_test(test_device_sampling),
      cmocka_unit_test(test_device_saturation),
      cmocka_unit_test(test_device_noise),
      cmocka_unit_test(test_trace_half_sine),
      cmocka_unit_test(test_peer_cases),
      cmocka_unit_test(test_step_matrix),
      cmocka_unit_test(test_feature_stop),
  };
  return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
