/* tests/bench/bench_fit.c: time of a fit from 3 traces of ~1000 samples (prints tables): 2 and 3 model
 * parameters, alone, with each trace's time offset (as `fit` runs by default), and with its baseline too.
 *
 * Not a timed test: it prints figures, each the median of several repetitions. The traces are the seed's
 * abdomen set-up (10 N/mm spring, SH10-like pad 30 N/mm and 40 N s/m, bumper 0.1 kg) hit by a 6.5 kg
 * robot at 200, 350 and 500 mm/s, recorded at 10 kHz with 1 % noise (about 950 samples each).
 *   build/tests/bench_fit [repetitions]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "explorer/commands/fit_build.h"
#include "explorer/study/fit_forward.h"
#include "fit/fit.h"
#include "physics/simulate.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void die(const char *what, const char *msg) {
  fprintf(stderr, "bench_fit: %s: %s\n", what, msg);
  exit(1);
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The truth recorded at `speed` with 1 % noise, at a fine step. */
static void synthesize(phys_world *w, const phys_model *truth, double speed, unsigned long seed, phys_trace *out) {
  phys_model m = *truth;
  m.speed = speed;
  phys_options o;
  phys_options_default(&o);
  o.dt = forward_fit_step(&m, &o, 0) / 30;
  o.dt = o.approach_time / ceil(o.approach_time / o.dt - 1e-9);
  o.approach_time = forward_contact_approach(&o);
  phys_device d;
  phys_device_default(&d);
  phys_result r = {0};
  char msg[256];
  if (phys_simulate(w, &m, &o, &d, &r, msg, sizeof msg) != PHYS_OK) die("simulate", msg);
  d.noise_std = 0.01 * r.features.peak_force;
  d.seed = seed;
  if (phys_device_record(&d, &r.load_cell, out, NULL) != PHYS_OK) die("record", "failed");
  phys_result_free(&r);
}

typedef struct {
  double seconds;
  int iterations, solves;
  long evaluations, simulations;
  double error[3];  /* relative errors of c_D, d_D, c_S */
  double rel_se[3]; /* relative standard errors */
} fit_figures;

/* One fit of nparams of c_D, d_D, c_S; `aligned` 1: each trace's time offset fitted too (as `fit` does by
 * default), 2: and its baseline offset and drift. */
static void fit_once(const phys_model *truth, const phys_model *start, int nparams, int aligned, const double *speeds,
                     phys_trace *data, fit_figures *out) {
  phys_options o;
  phys_options_default(&o);
  o.dt = forward_fit_step(start, &o, 1);
  char msg[256];
  double t0 = now();
  forward_model *fw = forward_create(start, &o, 1, msg, sizeof msg);
  fit_problem *p = fw ? fit_create(forward_evaluate, fw, msg, sizeof msg) : NULL;
  if (!p) die("create", msg);
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    fit_parameter q;
    fit_parameter_default(&q);
    q.name = forward_param_name(i);
    q.value = forward_param_get(start, i);
    q.fitted = i < nparams;
    q.lower = i == FORWARD_PAD_DAMPING ? 0 : i == FORWARD_PAD_EXPONENT ? 1 : 1e-3 * q.value;
    q.upper = i == FORWARD_PAD_EXPONENT ? 3 : 1e3 * q.value;
    if (fit_add_parameter(p, &q, msg, sizeof msg) != FIT_OK) die("parameter", msg);
  }
  for (int k = 0; k < 3; k++) {
    forward_test t = {.kind = FORWARD_IMPACT, .speed = speeds[k], .duration = data[k].time[data[k].n - 1] + 0.05};
    if (forward_add_test(fw, &t)) die("test", "out of memory");
    fit_trace ft;
    fit_trace_default(&ft);
    ft.x = data[k].time;
    ft.force = data[k].force;
    ft.n = data[k].n;
    ft.fit_offset = aligned >= 1;
    ft.offset_lower = -0.02;
    ft.offset_upper = 0.02;
    ft.fit_baseline_offset = ft.fit_baseline_drift = aligned >= 2;
    if (fit_add_trace(p, &ft, msg, sizeof msg) != FIT_OK) die("trace", msg);
  }
  fit_result r = {0};
  if (fitcmd_solve(fw, p, 1, &r, &out->solves, NULL, msg, sizeof msg) != FIT_OK) die("solve", msg); /* as `fit` solves */
  out->seconds = now() - t0;
  out->iterations = r.iterations;
  out->evaluations = r.model_calls;
  out->simulations = forward_simulations(fw);
  for (size_t v = 0; v < (size_t)nparams; v++) {
    double t = forward_param_get(truth, r.estimates[v].model_index);
    out->error[v] = r.estimates[v].value / t - 1;
    out->rel_se[v] = r.estimates[v].std_error / r.estimates[v].value;
  }
  fit_result_free(&r);
  fit_free(p);
  forward_free(fw);
}

/* The table of fits of the three traces of `truth` from 30 % off (c_D: `stiffer` times the truth), rows
 * [first, last) of: 2 or 3 parameters, alone, with offsets, with offsets and baselines. */
static void bench_set(phys_world *w, const phys_model *truth, double stiffer, const char *what, int first, int last,
                      int reps) {
  const double speeds[3] = {0.2, 0.35, 0.5};
  phys_trace data[3] = {{0}};
  size_t samples = 0;
  for (int k = 0; k < 3; k++) {
    synthesize(w, truth, speeds[k], 11 + (unsigned long)k, &data[k]);
    samples += data[k].n;
  }
  phys_model start = *truth;
  start.pad_stiffness *= stiffer;
  start.pad_damping *= 0.7;
  start.spring_stiffness *= 1.2;
  printf("%s: fit of 3 traces (%zu samples in all, 1 %% noise), start c_D x %g, d_D x 0.7, c_S x 1.2; median of %d "
         "runs\n", what, samples, stiffer, reps);
  printf("%-34s %9s %6s %6s %6s %6s  %s\n", "parameters", "time [s]", "solves", "iter", "evals", "sims",
         "errors / std errors [%]");
  static const char *const extra[3] = {"", " + 3 offsets", " + offsets, baselines"};
  for (int row = first; row < last; row++) {
    int np = 2 + row % 2, aligned = row / 2;
    phys_model s = start;
    if (np == 2) s.spring_stiffness = truth->spring_stiffness;
    double t[64];
    fit_figures f = {0};
    for (int r = 0; r < reps; r++) {
      fit_once(truth, &s, np, aligned, speeds, data, &f);
      t[r] = f.seconds;
    }
    qsort(t, (size_t)reps, sizeof *t, cmp);
    char label[64];
    snprintf(label, sizeof label, "%s%s", np == 2 ? "c_D, d_D" : "c_D, d_D, c_S", extra[aligned]);
    printf("%-34s %9.3f %6d %6d %6ld %6ld ", label, t[reps / 2], f.solves, f.iterations, f.evaluations, f.simulations);
    for (int v = 0; v < np; v++) printf(" %+.3f/%.3f", 100 * f.error[v], 100 * f.rel_se[v]);
    printf("\n");
  }
  for (int k = 0; k < 3; k++) phys_trace_free(&data[k]);
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 5;
  if (reps < 1 || reps > 64) reps = 5;
  phys_world *w = phys_world_create(NULL, 0);
  if (!w) die("world", "cannot create");
  phys_model truth;
  phys_model_default(&truth);
  truth.link_mass = 6.5;
  truth.spring_stiffness = 10e3;
  truth.pad_stiffness = 30e3;
  truth.pad_damping = 40;
  truth.bumper_mass = 0.1;
  bench_set(w, &truth, 1.3, "abdomen (SH10-like 30 N/mm on 10 N/mm)", 0, 6, reps);
  /* a stiffer pad started at twice its c_D: the step (from the fastest mode) differs at the start and at the
   * solution, so fit solves again at the solution's step */
  truth.spring_stiffness = 25e3;
  truth.pad_stiffness = 300e3;
  truth.pad_damping = 150;
  printf("\n");
  bench_set(w, &truth, 2.0, "SH70-like 300 N/mm on 25 N/mm", 2, 4, reps);
  phys_world_free(w);
  return 0;
}
