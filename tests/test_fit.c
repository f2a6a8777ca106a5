/* tests/test_fit.c: parameter identification (fit/ with the physics forward model of explorer/fit_forward).
 *
 * Synthetic traces come from phys_simulate at a step 30 times finer than the plain rule's, recorded by a 10 kHz
 * device: the fit's forward model (a coarser fixed step, Richardson-extrapolated) is not the generator,
 * so recovering the truth also checks that the model's discretisation does not bias the estimates.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "explorer/commands/fit_build.h"
#include "explorer/commands/fit_precontact.h"
#include "explorer/study/fit_forward.h"
#include "fit/fit.h"
#include "physics/simulate.h"

static phys_world *world;

/* The test PFMD: a 6.5 kg rigid robot on 25 N/mm and a pad of 100 N/mm, 60 N s/m; bumper 0.1 kg. */
static void truth_model(phys_model *m) {
  phys_model_default(m);
  m->link_mass = 6.5;
  m->pad_stiffness = 100e3;
  m->pad_damping = 60;
  m->spring_stiffness = 25e3;
  m->bumper_mass = 0.1;
}

/* Records model *m at `speed` (drop: with gravity) at a fine step by a 10 kHz device, with Gaussian noise
 * of noise_fraction x the peak force (seeded), into *out. */
static void synthesize(const phys_model *truth, forward_kind kind, double speed, double noise_fraction,
                       unsigned long seed, double duration, phys_trace *out) {
  phys_model m = *truth;
  m.speed = speed;
  m.gravity = kind == FORWARD_DROP ? FORWARD_GRAVITY : 0;
  phys_options o;
  phys_options_default(&o);
  o.dt = forward_fit_step(&m, &o, 0) / 30;
  o.dt = o.approach_time / ceil(o.approach_time / o.dt - 1e-9);
  o.approach_time = forward_contact_approach(&o);
  if (duration > 0) o.max_duration = duration;
  phys_device d;
  phys_device_default(&d);
  phys_result r = {0};
  char msg[256];
  assert_int_equal(phys_simulate(world, &m, &o, &d, &r, msg, sizeof msg), PHYS_OK);
  if (noise_fraction > 0) {
    d.noise_std = noise_fraction * r.features.peak_force;
    d.seed = seed;
    assert_int_equal(phys_device_record(&d, &r.load_cell, &r.recorded, NULL), PHYS_OK);
  }
  phys_trace_clear(out);
  for (size_t i = 0; i < r.recorded.n; i++) assert_int_equal(phys_trace_push(out, r.recorded.time[i], r.recorded.force[i]), PHYS_OK);
  phys_result_free(&r);
}

/* A fit in the making: forward model, problem, result. */
typedef struct {
  forward_model *forward;
  fit_problem *problem;
  fit_result result;
  phys_model start;
} fit_case;

/* Starts a fit from *start with the parameters of `fitted` (FORWARD_* bits) free, default bounds. */
static void fit_begin(fit_case *c, const phys_model *start, unsigned fitted) {
  memset(c, 0, sizeof *c);
  c->start = *start;
  phys_options o;
  phys_options_default(&o);
  o.dt = forward_fit_step(start, &o, 1);
  char msg[256];
  c->forward = forward_create(start, &o, 1, msg, sizeof msg);
  assert_non_null(c->forward);
  c->problem = fit_create(forward_evaluate, c->forward, msg, sizeof msg);
  assert_non_null(c->problem);
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    fit_parameter q;
    fit_parameter_default(&q);
    q.name = forward_param_label(i, start->pad_law);
    q.unit = forward_param_unit(i, start->pad_law);
    q.value = forward_param_get(start, i);
    q.fitted = (fitted >> i) & 1u;
    q.lower = i == FORWARD_PAD_DAMPING ? 0 : i == FORWARD_PAD_EXPONENT ? 1 : 1e-3 * q.value;
    q.upper = i == FORWARD_PAD_EXPONENT ? 3 : 1e3 * (q.value > 0 ? q.value : 1);
    assert_int_equal(fit_add_parameter(c->problem, &q, msg, sizeof msg), FIT_OK);
  }
}

/* Adds a time trace of test `kind` at `speed` (the duration covers its samples). */
static void fit_add_time_trace(fit_case *c, forward_kind kind, double speed, const phys_trace *data, int fit_offset) {
  forward_test t = {.kind = kind, .speed = speed, .duration = data->time[data->n - 1] + 0.05};
  assert_int_equal(forward_add_test(c->forward, &t), 0);
  fit_trace ft;
  fit_trace_default(&ft);
  ft.name = "synthetic";
  ft.x = data->time;
  ft.force = data->force;
  ft.n = data->n;
  ft.fit_offset = fit_offset;
  ft.offset_lower = -0.02;
  ft.offset_upper = 0.02;
  char msg[256];
  assert_int_equal(fit_add_trace(c->problem, &ft, msg, sizeof msg), FIT_OK);
}

static void fit_add_compression(fit_case *c, forward_element element, const double *d, const double *f, size_t n) {
  forward_test t = {.kind = FORWARD_COMPRESSION, .element = element};
  assert_int_equal(forward_add_test(c->forward, &t), 0);
  fit_trace ft;
  fit_trace_default(&ft);
  ft.kind = FIT_TRACE_DISPLACEMENT;
  ft.x = d;
  ft.force = f;
  ft.n = n;
  char msg[256];
  assert_int_equal(fit_add_trace(c->problem, &ft, msg, sizeof msg), FIT_OK);
}

/* Solves as `fit` does: the fixed step chosen again at the solution. */
static void fit_run(fit_case *c) {
  char msg[256] = "";
  fit_status st = fitcmd_solve(c->forward, c->problem, 1, &c->result, NULL, NULL, msg, sizeof msg);
  if (st != FIT_OK) fail_msg("fit_solve: %s", msg);
  assert_true(c->result.stop != FIT_STOP_FAILURE);
}

static void fit_end(fit_case *c) {
  fit_result_free(&c->result);
  fit_free(c->problem);
  forward_free(c->forward);
}

/* The estimate of model parameter i, or NULL. */
static const fit_estimate *estimate(const fit_case *c, int i) {
  for (size_t v = 0; v < c->result.count; v++)
    if (c->result.estimates[v].model_index == i) return &c->result.estimates[v];
  return NULL;
}

#define BIT(i) (1u << (i))

/* Noise-free traces at three speeds: c_D, d_D and c_S come back within 0.5 % from 15-25 % off. */
static void test_noise_free_recovery(void **state) {
  (void)state;
  phys_model truth, start;
  truth_model(&truth);
  start = truth;
  start.pad_stiffness *= 1.25;
  start.pad_damping *= 0.75;
  start.spring_stiffness *= 1.15;
  const double speeds[3] = {0.2, 0.35, 0.5};
  phys_trace data[3] = {{0}};
  fit_case c;
  fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING) | BIT(FORWARD_SPRING));
  for (int k = 0; k < 3; k++) {
    synthesize(&truth, FORWARD_IMPACT, speeds[k], 0, 1, 0, &data[k]);
    fit_add_time_trace(&c, FORWARD_IMPACT, speeds[k], &data[k], 0);
  }
  fit_run(&c);
  const int ids[3] = {FORWARD_PAD_STIFFNESS, FORWARD_PAD_DAMPING, FORWARD_SPRING};
  for (int j = 0; j < 3; j++) {
    double t = forward_param_get(&truth, ids[j]), e = estimate(&c, ids[j])->value;
    print_message("noise-free %-14s %.6g (truth %.6g): %+.4f %%\n", forward_param_name(ids[j]), e, t, 100 * (e / t - 1));
    assert_true(fabs(e / t - 1) < 0.005);
  }
  assert_true(c.result.r_squared > 0.99999);
  fit_end(&c);
  for (int k = 0; k < 3; k++) phys_trace_free(&data[k]);
}

/* 1 % noise, 20 seeds: the truth lies within 3 standard errors in at least 19 fits, for each parameter. */
static void test_coverage(void **state) {
  (void)state;
  phys_model truth, start;
  truth_model(&truth);
  start = truth;
  start.pad_stiffness *= 1.2;
  start.pad_damping *= 0.8;
  const double speeds[2] = {0.2, 0.5};
  int covered[2] = {0, 0};
  const int ids[2] = {FORWARD_PAD_STIFFNESS, FORWARD_PAD_DAMPING};
  double worst[2] = {0, 0};
  phys_trace data[2] = {{0}};
  for (unsigned long seed = 1; seed <= 20; seed++) {
    fit_case c;
    fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING));
    for (int k = 0; k < 2; k++) {
      synthesize(&truth, FORWARD_IMPACT, speeds[k], 0.01, 100 * seed + (unsigned long)k, 0, &data[k]);
      fit_add_time_trace(&c, FORWARD_IMPACT, speeds[k], &data[k], 0);
    }
    fit_run(&c);
    for (int j = 0; j < 2; j++) {
      const fit_estimate *e = estimate(&c, ids[j]);
      double z = fabs(e->value - forward_param_get(&truth, ids[j])) / e->std_error;
      if (z > worst[j]) worst[j] = z;
      if (z <= 3) covered[j]++;
    }
    fit_end(&c);
  }
  print_message("coverage within 3 std errors: pad_stiffness %d/20 (worst %.2f), pad_damping %d/20 (worst %.2f)\n",
                covered[0], worst[0], covered[1], worst[1]);
  assert_true(covered[0] >= 19);
  assert_true(covered[1] >= 19);
  for (int k = 0; k < 2; k++) phys_trace_free(&data[k]);
}

/* d_D (with c_D and c_S free, time offsets free as with measured traces) from each of three traces alone
 * and from all three jointly, 1 % noise: no single trace pins d_D down to 8 %; the joint fit does to 6 %
 * and finds the truth within 3 standard errors. (With a linear pad the traces' shapes do not depend on
 * the speed: the joint fit gains by its amount of data, not by resolving a degeneracy.) */
static void test_joint_speeds(void **state) {
  (void)state;
  phys_model truth, start;
  truth_model(&truth);
  start = truth;
  start.pad_stiffness *= 0.8;
  start.pad_damping *= 0.7;
  const double speeds[3] = {0.1, 0.3, 0.7};
  const unsigned fitted = BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING) | BIT(FORWARD_SPRING);
  phys_trace data[3] = {{0}};
  for (int k = 0; k < 3; k++) synthesize(&truth, FORWARD_IMPACT, speeds[k], 0.01, 7 + (unsigned long)k, 0, &data[k]);
  for (int k = 0; k < 3; k++) {
    fit_case c;
    fit_begin(&c, &start, fitted);
    fit_add_time_trace(&c, FORWARD_IMPACT, speeds[k], &data[k], 1);
    fit_run(&c);
    const fit_estimate *e = estimate(&c, FORWARD_PAD_DAMPING);
    print_message("single trace at %.0f mm/s: d_D %.4g +- %.3g (%.1f %%)\n", speeds[k] * 1e3, e->value, e->std_error,
                  100 * e->std_error / e->value);
    assert_true(e->std_error / e->value > 0.08);
    fit_end(&c);
  }
  fit_case c;
  fit_begin(&c, &start, fitted);
  for (int k = 0; k < 3; k++) fit_add_time_trace(&c, FORWARD_IMPACT, speeds[k], &data[k], 1);
  fit_run(&c);
  const fit_estimate *e = estimate(&c, FORWARD_PAD_DAMPING);
  print_message("joint fit: d_D %.4g +- %.3g (%.1f %%), truth %.4g\n", e->value, e->std_error,
                100 * e->std_error / e->value, truth.pad_damping);
  assert_true(e->std_error / e->value < 0.06);
  assert_true(fabs(e->value - truth.pad_damping) < 3 * e->std_error);
  fit_end(&c);
  for (int k = 0; k < 3; k++) phys_trace_free(&data[k]);
}

/* Compression tests: a linear spring (c_S), a progressive Hunt-Crossley pad (c_D, n), and the pad on the
 * spring in series (c_D, n with c_S known), each with 0.2 % noise. */
static void test_compression(void **state) {
  (void)state;
  enum { N = 200 };
  double d[N], f[N];
  unsigned short rng[3] = {1, 2, 3};
  phys_model truth;
  truth_model(&truth);
  /* linear spring */
  for (int i = 0; i < N; i++) {
    d[i] = 8e-3 * (i + 1) / N;
    f[i] = forward_compression_force(&truth, FORWARD_ELEMENT_SPRING, d[i]) * (1 + 0.002 * (erand48(rng) - 0.5) * 3.46);
  }
  phys_model start = truth;
  start.spring_stiffness *= 1.4;
  fit_case c;
  fit_begin(&c, &start, BIT(FORWARD_SPRING));
  fit_add_compression(&c, FORWARD_ELEMENT_SPRING, d, f, N);
  fit_run(&c);
  double e = estimate(&c, FORWARD_SPRING)->value;
  print_message("linear spring: c_S %.6g N/m (truth %.6g)\n", e, truth.spring_stiffness);
  assert_true(fabs(e / truth.spring_stiffness - 1) < 2e-3);
  fit_end(&c);
  /* progressive pad: F = c_D d^n */
  phys_model hc = truth;
  hc.pad_law = PHYS_PAD_HUNT_CROSSLEY;
  hc.pad_stiffness = 6e5;
  hc.pad_exponent = 1.6;
  hc.pad_damping = 1e5;
  for (int pass = 0; pass < 2; pass++) {
    forward_element el = pass ? FORWARD_ELEMENT_STACK : FORWARD_ELEMENT_PAD;
    for (int i = 0; i < N; i++) {
      d[i] = 6e-3 * (i + 1) / N;
      f[i] = forward_compression_force(&hc, el, d[i]) * (1 + 0.002 * (erand48(rng) - 0.5) * 3.46);
    }
    start = hc;
    start.pad_stiffness *= 0.6;
    start.pad_exponent = 1.3;
    fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_EXPONENT));
    fit_add_compression(&c, el, d, f, N);
    fit_run(&c);
    double f1 = estimate(&c, FORWARD_PAD_STIFFNESS)->value, n = estimate(&c, FORWARD_PAD_EXPONENT)->value;
    double f1_truth = forward_param_get(&hc, FORWARD_PAD_STIFFNESS);
    print_message("progressive pad (%s): force at 1 mm %.6g N (truth %.6g), n %.5f (truth %.5f)\n",
                  pass ? "on the spring" : "alone", f1, f1_truth, n, hc.pad_exponent);
    assert_true(fabs(f1 / f1_truth - 1) < 0.005);
    assert_true(fabs(n - hc.pad_exponent) < 0.005);
    fit_end(&c);
  }
  /* a compression test says nothing of the damping: fitting it is reported as not identifiable */
  fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING));
  fit_add_compression(&c, FORWARD_ELEMENT_PAD, d, f, N);
  fit_run(&c);
  assert_true(c.result.rank_deficient);
  assert_false(estimate(&c, FORWARD_PAD_DAMPING)->identifiable);
  assert_true(isnan(estimate(&c, FORWARD_PAD_DAMPING)->std_error));
  fit_end(&c);
}

/* c_D and c_S both free from one trace with a negligible bumper: they act in series, only their series
 * stiffness shows, and the fit says so. */
static void test_unidentifiable(void **state) {
  (void)state;
  phys_model truth, start;
  truth_model(&truth);
  truth.bumper_mass = 1e-3;
  start = truth;
  start.pad_stiffness *= 1.2;
  start.spring_stiffness *= 0.9;
  phys_trace data = {0};
  synthesize(&truth, FORWARD_IMPACT, 0.3, 0.01, 5, 0, &data);
  fit_case c;
  fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_SPRING));
  fit_add_time_trace(&c, FORWARD_IMPACT, 0.3, &data, 0);
  fit_run(&c);
  double rho = c.result.correlation[1];
  print_message("c_D and c_S from one trace, m_B 1 g: correlation %+.5f, rank deficient %d, 1/cond %.3g\n", rho,
                c.result.rank_deficient, c.result.reciprocal_condition);
  assert_true(c.result.correlated || c.result.rank_deficient);
  assert_true(!isfinite(rho) || fabs(rho) > 0.95);
  fit_end(&c);
  phys_trace_free(&data);
}

/* Drop tests (gravity): the peak of an undamped drop onto pad and spring in series is
 * m g + sqrt((m g)^2 + k m v^2) (1 %: the 1 g bumper rings), and a fit of a noisy, damped drop finds c_D
 * and d_D within 3 standard errors. */
static void test_drop_gravity(void **state) {
  (void)state;
  phys_model m;
  truth_model(&m);
  m.link_mass = 2;
  m.bumper_mass = 1e-3; /* negligible: pad and spring act in series */
  m.pad_damping = 0;
  double v = sqrt(2 * FORWARD_GRAVITY * 0.05), g = FORWARD_GRAVITY;
  double k = m.pad_stiffness * m.spring_stiffness / (m.pad_stiffness + m.spring_stiffness);
  phys_trace data = {0};
  synthesize(&m, FORWARD_DROP, v, 0, 1, 0.1, &data);
  double peak = 0;
  for (size_t i = 0; i < data.n; i++) peak = fmax(peak, data.force[i]);
  double expected = m.link_mass * g + sqrt(pow(m.link_mass * g, 2) + k * m.link_mass * v * v);
  print_message("undamped drop: peak %.5g N, closed form %.5g N\n", peak, expected);
  assert_true(fabs(peak / expected - 1) < 0.01);
  /* a fit of a noisy, damped drop recovers the pad */
  m.pad_damping = 300;
  m.bumper_mass = 0.1;
  phys_model start = m;
  start.pad_stiffness *= 1.2;
  start.pad_damping *= 0.8;
  synthesize(&m, FORWARD_DROP, v, 0.01, 3, 0.15, &data);
  fit_case c;
  fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING));
  fit_add_time_trace(&c, FORWARD_DROP, v, &data, 0);
  fit_run(&c);
  for (int i = 0; i < 2; i++) {
    const fit_estimate *e = estimate(&c, i);
    double t = forward_param_get(&m, i);
    print_message("drop fit %-14s %.5g +- %.3g (truth %.5g)\n", e->name, e->value, e->std_error, t);
    assert_true(fabs(e->value - t) < 3 * e->std_error);
  }
  fit_end(&c);
  phys_trace_free(&data);
}

/* A 20 ms half-sine pulse of amplitude a [N] from t = t0 on a baseline b, at 10 kHz, Gaussian noise sigma,
 * read by a device that cuts at 0. */
static void pulse_trace(double a, double t0, double b, double sigma, unsigned short seed, double *t, double *f,
                        size_t n) {
  unsigned short rng[3] = {seed, 11, 12};
  for (size_t i = 0; i < n; i++) {
    t[i] = 1e-4 * (double)i;
    double s = t[i] > t0 && t[i] < t0 + 0.02 ? a * sin(M_PI * (t[i] - t0) / 0.02) : 0;
    double u1 = fmax(erand48(rng), 1e-300), u2 = erand48(rng);
    f[i] = fmax(0, b + s + sigma * sqrt(-2 * log(u1)) * cos(2 * M_PI * u2));
  }
}

/* The baseline outside the contact: a zero baseline cut at 0 comes out at 0 on average (from the fraction of
 * samples that read 0; their median sat a few tenths of the noise above, which biased d_D by +8 % on noisy
 * traces with a large d_D v: measured over 8 seeds of three 1 %-noise traces, now +0.2 %), and a baseline of
 * 15 % of the peak no longer hides the contact (the levels that find it are above a provisional baseline). */
static void test_precontact(void **state) {
  (void)state;
  enum { N = 600 };
  double t[N], f[N], sum = 0;
  fitcmd_precontact pre;
  for (unsigned short seed = 1; seed <= 40; seed++) {
    pulse_trace(100, 0.005, 0, 1, seed, t, f, N); /* about 30 samples before the contact */
    assert_int_equal(fitcmd_precontact_analyse(t, f, N, 1, &pre), 0);
    assert_true(pre.clipped && pre.baseline_estimated);
    sum += pre.baseline_offset;
  }
  print_message("zero baseline cut at 0: mean estimate %+.3f N (noise 1 N)\n", sum / 40);
  assert_true(fabs(sum / 40) < 0.04); /* their median: +0.074 N */
  pulse_trace(100, 0.02, 15, 1, 1, t, f, N);
  assert_int_equal(fitcmd_precontact_analyse(t, f, N, 1, &pre), 0);
  double onset = 0.02 + 0.02 * asin(pre.threshold / 100) / M_PI;
  print_message("baseline 15 N under a 100 N pulse: %.3f N, onset %.5f s (expected %.5f s)\n", pre.baseline_offset,
                pre.onset, onset);
  assert_true(fabs(pre.baseline_offset - 15) < 0.3 && !pre.clipped);
  assert_true(fabs(pre.onset - onset) < 1e-4);
}

/* A Hunt-Crossley pad from two drop tests and a compression test around 1 mm is fitted in the force at 1 mm
 * F1 and n (materials.yaml's keys): they come back within 3 standard errors, F1 and n correlate as the traces
 * say (measured -0.87, no warning), where c_D [N/m^n] and n would have correlated 0.999 through the unit. */
static void test_hunt_crossley(void **state) {
  (void)state;
  phys_model truth;
  truth_model(&truth);
  truth.link_mass = 2;
  truth.pad_law = PHYS_PAD_HUNT_CROSSLEY;
  truth.pad_exponent = 1.5;
  truth.pad_stiffness = 200 / pow(1e-3, 1.5); /* F1 200 N */
  truth.pad_damping = 0.8 * truth.pad_stiffness; /* alpha 0.8 s/m */
  phys_model start = truth;
  start.pad_exponent = 1.3;
  start.pad_stiffness = 150 / pow(1e-3, 1.3);
  start.pad_damping = 0.5 * start.pad_stiffness;
  const double heights[2] = {0.03, 0.06};
  phys_trace drops[2] = {{0}};
  fit_case c;
  fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING) | BIT(FORWARD_PAD_EXPONENT));
  for (int k = 0; k < 2; k++) {
    double v = sqrt(2 * FORWARD_GRAVITY * heights[k]);
    synthesize(&truth, FORWARD_DROP, v, 0.005, 60 + (unsigned long)k, 0.15, &drops[k]);
    fit_add_time_trace(&c, FORWARD_DROP, v, &drops[k], 1);
  }
  enum { N = 200 };
  double d[N], f[N];
  unsigned short rng[3] = {4, 5, 6};
  for (int i = 0; i < N; i++) {
    d[i] = 2e-3 * (i + 1) / N;
    f[i] = forward_compression_force(&truth, FORWARD_ELEMENT_PAD, d[i]) + 0.6 * (erand48(rng) - 0.5) * 3.46;
  }
  fit_add_compression(&c, FORWARD_ELEMENT_PAD, d, f, N);
  fit_run(&c);
  const int ids[3] = {FORWARD_PAD_STIFFNESS, FORWARD_PAD_DAMPING, FORWARD_PAD_EXPONENT};
  for (int j = 0; j < 3; j++) {
    const fit_estimate *e = estimate(&c, ids[j]);
    double t = forward_param_get(&truth, ids[j]);
    print_message("Hunt-Crossley %-14s %.6g +- %.3g %s (truth %.6g)\n", e->name, e->value, e->std_error, e->unit, t);
    assert_true(fabs(e->value - t) < 3 * e->std_error);
  }
  assert_string_equal(estimate(&c, FORWARD_PAD_STIFFNESS)->name, "force_at_1mm");
  /* estimates 0, 1, 2 are F1, alpha, n; the correlation of ln c_D = ln F1 + n ln(1000) with n from theirs */
  const fit_result *r = &c.result;
  double rho = r->correlation[0 * r->count + 2], a = r->estimates[0].std_error / r->estimates[0].value;
  double b = r->estimates[2].std_error, L = log(1e3), cov = rho * a * b;
  double raw = (cov + L * b * b) / (sqrt(a * a + 2 * L * cov + L * L * b * b) * b);
  print_message("correlation of F1 and n %+.4f; c_D and n would be %+.4f\n", rho, raw);
  assert_true(fabs(rho) < 0.95 && !r->correlated);
  assert_true(fabs(raw) > 0.99);
  fit_end(&c);
  for (int k = 0; k < 2; k++) phys_trace_free(&drops[k]);
}

/* The answer does not depend on the start through the fixed step: an ordinary pad (300 N/mm) and a stiff one
 * (2000 N/mm on 25 N/mm: the bumper chatters), each fitted from c_D 200 and 5000 N/mm, agree within 2 % of
 * their standard errors (measured: 3e-4; with the step kept from the start they differed by 1.3 standard
 * errors on the stiff pad). */
static void test_start_independence(void **state) {
  (void)state;
  const double speeds[3] = {0.2, 0.35, 0.5}, starts[2] = {200e3, 5000e3};
  phys_trace data[3] = {{0}};
  for (int stiff = 0; stiff < 2; stiff++) {
    phys_model truth;
    truth_model(&truth);
    truth.pad_stiffness = stiff ? 2000e3 : 300e3;
    truth.pad_damping = 150;
    for (int k = 0; k < 3; k++) synthesize(&truth, FORWARD_IMPACT, speeds[k], 0.005, 40 + (unsigned long)k, 0, &data[k]);
    double value[2][2], se[2][2], dt[2];
    for (int s = 0; s < 2; s++) {
      phys_model start = truth;
      start.pad_stiffness = starts[s];
      start.pad_damping = 100;
      fit_case c;
      fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING));
      for (int k = 0; k < 3; k++) fit_add_time_trace(&c, FORWARD_IMPACT, speeds[k], &data[k], 1);
      fit_run(&c);
      for (int i = 0; i < 2; i++) value[s][i] = estimate(&c, i)->value, se[s][i] = estimate(&c, i)->std_error;
      dt[s] = forward_step(c.forward);
      fit_end(&c);
    }
    for (int i = 0; i < 2; i++) {
      double z = fabs(value[0][i] - value[1][i]) / se[0][i];
      print_message("%s pad, %s from c_D 200 and 5000 N/mm: %.6g and %.6g (+- %.3g): %.2g std errors apart; steps %.4g "
                    "and %.4g s\n", stiff ? "stiff" : "ordinary", forward_param_name(i), value[0][i], value[1][i],
                    se[0][i], z, dt[0], dt[1]);
      assert_true(z < 0.02);
      assert_true(fabs(se[0][i] / se[1][i] - 1) < 0.02);
    }
    assert_true(dt[0] == dt[1]);
  }
  for (int k = 0; k < 3; k++) phys_trace_free(&data[k]);
}

/* A measured-like trace: contact `lead_in` after the start, 30 ms recorded after the run's end (separated),
 * the load cell's baseline b + s t added before a 10 kHz device reads it with noise noise_fraction x peak
 * (and reads what falls below 0 as 0). */
static void synthesize_measured(const phys_model *truth, double speed, double lead_in, double b, double s,
                                double noise_fraction, unsigned long seed, phys_trace *out) {
  phys_model m = *truth;
  m.speed = speed;
  phys_options o;
  phys_options_default(&o);
  o.approach_time = lead_in;
  o.dt = forward_fit_step(&m, &o, 0) / 30;
  o.dt = o.approach_time / ceil(o.approach_time / o.dt - 1e-9);
  o.approach_time = forward_contact_approach(&o);
  phys_device d;
  phys_device_default(&d);
  phys_result r = {0};
  char msg[256];
  assert_int_equal(phys_simulate(world, &m, &o, NULL, &r, msg, sizeof msg), PHYS_OK);
  phys_trace *lc = &r.load_cell;
  double end = lc->time[lc->n - 1];
  for (double t = end + o.dt; t < end + 0.03; t += 1e-4) assert_int_equal(phys_trace_push(lc, t, 0), PHYS_OK);
  for (size_t i = 0; i < lc->n; i++) lc->force[i] += b + s * lc->time[i];
  d.noise_std = noise_fraction * r.features.peak_force;
  d.seed = seed;
  assert_int_equal(phys_device_record(&d, lc, out, NULL), PHYS_OK);
  phys_result_free(&r);
}

/* Adds a measured-like time trace as `fit` does: weighted by its noise, offset and baseline fitted from
 * where its onset and baseline samples put them. */
static void fit_add_measured(fit_case *c, double speed, const phys_trace *data) {
  forward_test t = {.kind = FORWARD_IMPACT, .speed = speed, .duration = data->time[data->n - 1] + 0.05};
  assert_int_equal(forward_add_test(c->forward, &t), 0);
  fitcmd_precontact pre;
  assert_int_equal(fitcmd_precontact_analyse(data->time, data->force, data->n, 1, &pre), 0);
  fit_trace ft;
  fit_trace_default(&ft);
  ft.name = "measured";
  ft.x = data->time;
  ft.force = data->force;
  ft.n = data->n;
  ft.weight = 1 / pre.noise;
  ft.fit_offset = 1;
  ft.offset = pre.onset - 1e-3; /* the model's contact is at 1 ms; its onset within a sample of it */
  ft.offset_lower = ft.offset - 0.02;
  ft.offset_upper = ft.offset + 0.02;
  ft.fit_baseline_offset = ft.fit_baseline_drift = 1;
  ft.baseline_offset = pre.baseline_offset;
  ft.baseline_drift = pre.baseline_drift;
  ft.clip_at_zero = 1; /* phys_device_record reads negative forces as 0 */
  char msg[256];
  assert_int_equal(fit_add_trace(c->problem, &ft, msg, sizeof msg), FIT_OK);
}

/* Coverage: three impact traces with a baseline offset and drift, unequal noise and misaligned starts,
 * 40 seeds: the truth of c_D and d_D lies within the reported +-2 standard errors in about 95 % of the fits
 * (accepted: 85 to 100 %; a true 95 % falls below 34 of 40 with probability 0.3 %). Measured: 37 and 39 of 40. */
static void test_coverage_measured(void **state) {
  (void)state;
  phys_model truth, start;
  truth_model(&truth);
  start = truth;
  start.pad_stiffness *= 1.2;
  start.pad_damping *= 0.8;
  const double speeds[3] = {0.2, 0.35, 0.5}, noise[3] = {0.003, 0.006, 0.012};
  const int ids[2] = {FORWARD_PAD_STIFFNESS, FORWARD_PAD_DAMPING};
  int covered[2] = {0, 0};
  double zsum[2] = {0, 0}, zsq[2] = {0, 0};
  phys_trace data[3] = {{0}};
  unsigned short rng[3] = {7, 8, 9};
  for (unsigned long seed = 1; seed <= 40; seed++) {
    fit_case c;
    fit_begin(&c, &start, BIT(FORWARD_PAD_STIFFNESS) | BIT(FORWARD_PAD_DAMPING));
    for (int k = 0; k < 3; k++) {
      double lead = 0.005 + 0.01 * erand48(rng), b = 2 * (erand48(rng) - 0.5), s = 40 * (erand48(rng) - 0.5);
      synthesize_measured(&truth, speeds[k], lead, 1 + b, s, noise[k], 1000 * seed + (unsigned long)k, &data[k]);
      fit_add_measured(&c, speeds[k], &data[k]);
    }
    fit_run(&c);
    for (int j = 0; j < 2; j++) {
      const fit_estimate *e = estimate(&c, ids[j]);
      double z = (e->value - forward_param_get(&truth, ids[j])) / e->std_error;
      zsum[j] += z;
      zsq[j] += z * z;
      if (fabs(z) <= 2) covered[j]++;
    }
    fit_end(&c);
  }
  print_message("coverage within 2 std errors (offset, drift, unequal noise, misaligned): pad_stiffness %d/40, "
                "pad_damping %d/40; (estimate - truth) / std error: mean %+.2f, %+.2f, rms %.2f, %.2f\n", covered[0],
                covered[1], zsum[0] / 40, zsum[1] / 40, sqrt(zsq[0] / 40), sqrt(zsq[1] / 40));
  for (int j = 0; j < 2; j++) assert_true(covered[j] >= 34);
  for (int k = 0; k < 3; k++) phys_trace_free(&data[k]);
}

/* Always the same answer: a model that counts its calls and fails on demand. */
static int toy_model(void *user, size_t trace, const double *p, size_t np, const double *x, size_t n, double *out,
                     char *msg, size_t size) {
  (void)trace;
  (void)np;
  int *fail_now = user;
  if (*fail_now) {
    snprintf(msg, size, "refused");
    return 1;
  }
  for (size_t i = 0; i < n; i++) out[i] = p[0] * x[i] + p[1];
  return 0;
}

/* Bad input is refused with a message before Ceres sees it; a failing model is reported. */
static void test_api_validation(void **state) {
  (void)state;
  int fail_now = 0;
  char msg[256];
  assert_null(fit_create(NULL, NULL, msg, sizeof msg));
  fit_problem *p = fit_create(toy_model, &fail_now, msg, sizeof msg);
  assert_non_null(p);
  fit_parameter q;
  fit_parameter_default(&q);
  assert_int_equal(fit_add_parameter(p, &q, msg, sizeof msg), FIT_ERR_INVALID); /* no name */
  q.name = "slope";
  q.value = 5;
  q.lower = 0;
  q.upper = 1;
  assert_int_equal(fit_add_parameter(p, &q, msg, sizeof msg), FIT_ERR_INVALID); /* outside its bounds */
  assert_non_null(strstr(msg, "slope"));
  q.upper = 10;
  assert_int_equal(fit_add_parameter(p, &q, msg, sizeof msg), FIT_OK);
  assert_int_equal(fit_add_parameter(p, &q, msg, sizeof msg), FIT_ERR_INVALID); /* repeated */
  q.name = "intercept";
  q.value = 0;
  q.lower = -INFINITY;
  q.upper = INFINITY;
  q.fitted = 0;
  assert_int_equal(fit_add_parameter(p, &q, msg, sizeof msg), FIT_OK);
  fit_result r = {0};
  assert_int_equal(fit_solve(p, &r, msg, sizeof msg), FIT_ERR_INVALID); /* no trace */
  double x[5] = {0, 1, 2, 2, 4}, y[5] = {1, 3, 5, 7, 9};
  fit_trace t;
  fit_trace_default(&t);
  t.x = x;
  t.force = y;
  t.n = 5;
  assert_int_equal(fit_add_trace(p, &t, msg, sizeof msg), FIT_ERR_INVALID); /* time not increasing */
  x[3] = 3;
  t.weight = 0;
  assert_int_equal(fit_add_trace(p, &t, msg, sizeof msg), FIT_ERR_INVALID); /* weight */
  t.weight = 1;
  assert_int_equal(fit_add_trace(p, &t, msg, sizeof msg), FIT_OK);
  fit_options o;
  fit_options_default(&o);
  o.loss = FIT_LOSS_HUBER;
  o.loss_scale = -1;
  assert_int_equal(fit_set_options(p, &o, msg, sizeof msg), FIT_ERR_INVALID);
  o.loss_scale = 0.5;
  assert_int_equal(fit_set_options(p, &o, msg, sizeof msg), FIT_OK);
  fail_now = 1;
  assert_int_equal(fit_solve(p, &r, msg, sizeof msg), FIT_ERR_MODEL);
  assert_non_null(strstr(msg, "refused"));
  fail_now = 0;
  fit_options_default(&o);
  assert_int_equal(fit_set_options(p, &o, msg, sizeof msg), FIT_OK);
  /* y = 2 x + 1 fitted by b x (intercept fixed at 0): b = sum x y / sum x^2 = 70 / 30 */
  assert_int_equal(fit_solve(p, &r, msg, sizeof msg), FIT_OK);
  assert_int_equal(r.count, 1);
  assert_true(fabs(r.estimates[0].value - 70.0 / 30.0) < 1e-6);
  assert_true(r.estimates[0].std_error > 0);
  fit_result_free(&r);
  fit_free(p);
}

static int setup(void **state) {
  (void)state;
  world = phys_world_create(NULL, 0);
  return world ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  phys_world_free(world);
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_api_validation),   cmocka_unit_test(test_noise_free_recovery),
      cmocka_unit_test(test_coverage),         cmocka_unit_test(test_joint_speeds),
      cmocka_unit_test(test_compression),      cmocka_unit_test(test_unidentifiable),
      cmocka_unit_test(test_drop_gravity),     cmocka_unit_test(test_coverage_measured),
      cmocka_unit_test(test_start_independence), cmocka_unit_test(test_hunt_crossley),
      cmocka_unit_test(test_precontact),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
