/* tests/bench/bench_impacts.c: speed of one impact and peak error against the step (prints a table), and
 * the peer benchmarks' study side by side with the MuJoCo peer.
 *
 * Not a timed test: it prints figures. Each figure is the median of several repetitions in one run, so
 * ratios between rows are meaningful on a shared, noisy machine.
 *   build/tests/bench_impacts [repetitions]
 *   build/tests/bench_impacts --peer-study [--mujoco PATH] [--mujoco-runs K] [--cpu N] [--rounds R]
 * --peer-study pins itself to one core (N, default 1) and runs the peers' study (tests/reference/peers.h):
 * 1500 impacts, cases B and C alternating, v = 0.05 ... 0.65 m/s, at the automatic step the way a sweep
 * runs them, against the fine-step RK4 reference; with --mujoco it runs the MuJoCo peer's `study` (PATH is
 * its binary) K times (default 3) pinned to the same core between groups of its own rounds, and prints
 * both (the peer's rows: medians over its K runs).
 */
#define _GNU_SOURCE
#include <math.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "physics/simulate.h"
#include "tests/reference/peers.h"
#include "tests/reference/rk4.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, n, sizeof *v, cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void die(const char *what, const char *msg) {
  fprintf(stderr, "bench_impacts: %s: %s\n", what, msg);
  exit(1);
}

/* The benchmark's scenarios: the default PFMD (25 N/mm, pad 100 N/mm, bumper 0.1 kg) hit by a two-mass
 * robot (m_D 4 kg, m_L 6 kg, c_T 1000 N/mm), fixed or free (17 kg, 2 N friction). */
static void scenario(phys_model *m, int free_pfmd) {
  phys_model_default(m);
  m->drive_mass = 4;
  m->link_mass = 6;
  m->joint_stiffness = 1e6;
  m->joint_damping = 20;
  m->free_mass = free_pfmd ? 17 : 0;
  m->guide_friction = free_pfmd ? 2 : 0;
}

/* Median seconds per impact over `reps` batches of `batch` impacts, and steps per impact. */
static double time_impacts(phys_world *w, const phys_model *m, const phys_options *o, int reps, int batch,
                           long *steps) {
  double t[64];
  char msg[256];
  phys_result r = {0};
  for (int k = 0; k < reps; k++) {
    double t0 = now();
    for (int i = 0; i < batch; i++)
      if (phys_simulate(w, m, o, NULL, &r, msg, sizeof msg) != PHYS_OK) die("simulate", msg);
    t[k] = (now() - t0) / batch;
  }
  *steps = r.steps;
  phys_result_free(&r);
  return median(t, reps);
}

/* Median seconds per step of the same bodies and constraints stepped by Bullet alone. */
static double time_bare(phys_world *w, const phys_model *m, double dt, int reps, long steps) {
  double t[64];
  char msg[256];
  phys_options o;
  phys_options_default(&o);
  for (int k = 0; k < reps; k++) {
    if (phys_world_setup(w, m, dt, 0.0, 0.0, o.solver_iterations, msg, sizeof msg) != PHYS_OK) die("setup", msg);
    double t0 = now();
    if (phys_world_step_engine_only(w, steps) != PHYS_OK) die("bare", "step failed");
    t[k] = (now() - t0) / steps;
  }
  return median(t, reps);
}

static double peak_at(phys_world *w, const phys_model *m, double dt) {
  phys_options o;
  phys_options_default(&o);
  o.dt = dt;
  phys_result r = {0};
  char msg[256];
  if (phys_simulate(w, m, &o, NULL, &r, msg, sizeof msg) != PHYS_OK) die("simulate", msg);
  double peak = r.features.peak_force;
  phys_result_free(&r);
  return peak;
}

/* ---- the peers' study, side by side with the MuJoCo peer ---- */

#define STUDY_MAX_ROUNDS 32

/* One way of running the study: its options, what the untimed accuracy pass found, the timed rounds. */
typedef struct {
  const char *name;
  phys_options options;
  double peak_error, momentum_error; /* worst |relative error| against the reference [-] */
  double time_error;                 /* worst |peak time error| [s] */
  long steps;                        /* over the whole study */
  unsigned warnings;                 /* union of the runs' warnings */
  double seconds[STUDY_MAX_ROUNDS];  /* of each timed round */
  int rounds;
} study_run;

/* A MuJoCo peer row of its `study` output. */
typedef struct {
  char pad[16];
  double dt, max_error_percent, us_per_step, impacts_per_s;
  long steps;
  int found;
} peer_row;

/* The fine-step reference of the two cases at their peer speed: the RK4 oracle from first contact (t = 0),
 * analysed with the study's onset rule as phys_simulate's traces are. */
typedef struct {
  peer_case cases[2];
  phys_trace_features features[2];
  double momentum_from_contact[2]; /* [N s] the peers' p: from first contact to the peak */
} study_reference;

static void rk4_features(const phys_model *m, const phys_options *o, double duration, phys_trace *tr,
                         phys_trace_features *f) {
  ref_options ro;
  ref_options_default(&ro);
  ro.gap = 0.0;
  ro.duration = duration;
  char msg[128];
  if (ref_rk4_simulate(m, &ro, tr, NULL, NULL, NULL) != 0) die("reference", "RK4 failed");
  if (phys_trace_analyse(tr, o, f, msg, sizeof msg) != PHYS_OK) die("reference", msg);
}

/* The reference of both cases, and a check of the scaling in v the study's errors rely on. */
static void study_reference_make(study_reference *ref, const phys_options *o) {
  phys_trace tr = {0};
  double worst_scaling = 0;
  for (int c = 0; c < 2; c++) {
    peer_case_get(c ? 'C' : 'B', &ref->cases[c]);
    const peer_case *pc = &ref->cases[c];
    rk4_features(&pc->model, o, 1.5 * pc->peak_time, &tr, &ref->features[c]);
    ref->momentum_from_contact[c] = phys_trace_integral(&tr, 0.0, ref->features[c].peak_time);
    phys_model slow = pc->model;
    phys_trace_features f;
    slow.speed = c ? PEER_STUDY_SPEED_MAX : PEER_STUDY_SPEED_MIN;
    rk4_features(&slow, o, 1.5 * pc->peak_time, &tr, &f);
    double scaled = ref->features[c].peak_force * slow.speed / pc->model.speed;
    worst_scaling = fmax(worst_scaling, fabs(f.peak_force / scaled - 1));
  }
  phys_trace_free(&tr);
  printf("reference (RK4, dt 1e-6 s, from contact), peers' values in brackets; peak and p scale with v to %.1e\n",
         worst_scaling);
  for (int c = 0; c < 2; c++)
    printf("  %s at %.2f m/s: peak %.4f N (%.4f) at %.3f ms (%.3f), p from contact %.5f N s (%.5f), p from t0 "
           "%.5f N s\n",
           ref->cases[c].name, ref->cases[c].model.speed, ref->features[c].peak_force, ref->cases[c].peak_force,
           1e3 * ref->features[c].peak_time, 1e3 * ref->cases[c].peak_time, ref->momentum_from_contact[c],
           ref->cases[c].momentum, ref->features[c].momentum);
}

/* Untimed pass over the whole study: worst errors against the reference scaled to each speed. */
static void study_accuracy(phys_world *w, const study_reference *ref, study_run *run) {
  phys_result r = {0};
  char msg[256];
  run->peak_error = run->momentum_error = run->time_error = 0;
  run->steps = 0;
  run->warnings = 0;
  for (int i = 0; i < PEER_STUDY_IMPACTS; i++) {
    phys_model m;
    int c = peer_study_model(i, &m) == 'C';
    if (phys_simulate(w, &m, &run->options, NULL, &r, msg, sizeof msg) != PHYS_OK) die("simulate", msg);
    double scale = m.speed / ref->cases[c].model.speed, contact = run->options.approach_time;
    const phys_trace_features *f = &ref->features[c];
    run->peak_error = fmax(run->peak_error, fabs(r.features.peak_force / (scale * f->peak_force) - 1));
    run->momentum_error = fmax(run->momentum_error, fabs(r.features.momentum / (scale * f->momentum) - 1));
    run->time_error = fmax(run->time_error, fabs(r.features.peak_time - contact - f->peak_time));
    run->steps += r.steps;
    run->warnings |= r.warnings;
  }
  phys_result_free(&r);
}

/* One timed pass over the whole study [s]. */
static double study_time(phys_world *w, const study_run *run, phys_result *r) {
  char msg[256];
  double t0 = now();
  for (int i = 0; i < PEER_STUDY_IMPACTS; i++) {
    phys_model m;
    peer_study_model(i, &m);
    if (phys_simulate(w, &m, &run->options, NULL, r, msg, sizeof msg) != PHYS_OK) die("simulate", msg);
  }
  return now() - t0;
}

/* Runs the MuJoCo peer's study pinned to `cpu` and picks its two Euler rows at the step it chose. */
static void run_mujoco(const char *path, int cpu, peer_row rows[2]) {
  char cmd[1200], line[512];
  snprintf(cmd, sizeof cmd, "taskset -c %d '%s' study", cpu, path);
  FILE *p = popen(cmd, "r");
  if (!p) die("mujoco", "cannot start the peer");
  while (fgets(line, sizeof line, p)) {
    peer_row row = {0};
    char integ[16], rule[16];
    double seconds, us_per_impact, best;
    if (sscanf(line, "%15s %15s %lf %15s %lf %ld %lf %lf %lf %lf %lf", row.pad, integ, &row.dt, rule,
               &row.max_error_percent, &row.steps, &row.us_per_step, &seconds, &row.impacts_per_s, &us_per_impact,
               &best) != 11 || strcmp(integ, "Euler") || strcmp(rule, "<=0.5%"))
      continue;
    row.found = 1;
    rows[strcmp(row.pad, "passive") ? 1 : 0] = row;
  }
  if (pclose(p) != 0 || !rows[0].found) die("mujoco", "the peer failed or printed no study rows");
}

static void print_study_row(const char *name, double ips, double us_step, double steps, double peak_percent,
                            const char *p_percent, double reference_ips) {
  printf("%-44s %10.0f %8.3f %8.1f %11.4f %9s %7.2f\n", name, ips, us_step, steps, peak_percent, p_percent,
         reference_ips > 0 ? ips / reference_ips : NAN);
}

/* The ways pfmd-explorer runs the study: the sweep's (first, the headline), simulate's, a fixed 5e-4 s. */
static int study_runs(study_run *runs) {
  for (int k = 0; k < 3; k++) {
    runs[k] = (study_run){.rounds = 0};
    phys_options_default(&runs[k].options);
  }
  runs[0].name = "pfmd-explorer, automatic step, sweep features";
  runs[1].name = "pfmd-explorer, automatic step, whole contact";
  runs[2].name = "pfmd-explorer, dt 5e-4 s, whole contact";
  runs[0].options.stop = PHYS_STOP_FEATURES_CERTAIN;
  runs[2].options.dt = 5e-4;
  return 3;
}

#define PEER_MAX_RUNS 8

/* Times `rounds` rounds of each run in mujoco_runs + 1 groups, with a run of the MuJoCo peer (mujoco may
 * be NULL: no peer, one group) between each two, so that load on the shared machine falls on both; fills
 * peers with each row's median over the peer's runs. */
static void time_side_by_side(phys_world *w, study_run *runs, int n, int rounds, const char *mujoco, int mujoco_runs,
                              int cpu, peer_row peers[2]) {
  peer_row got[PEER_MAX_RUNS][2];
  int groups = mujoco ? mujoco_runs + 1 : 1;
  phys_result r = {0};
  for (int g = 0; g < groups; g++) {
    for (int j = rounds * g / groups; j < rounds * (g + 1) / groups; j++)
      for (int k = 0; k < n; k++) runs[k].seconds[runs[k].rounds++] = study_time(w, &runs[k], &r);
    if (g + 1 < groups) {
      memset(got[g], 0, sizeof got[g]);
      run_mujoco(mujoco, cpu, got[g]);
    }
  }
  phys_result_free(&r);
  for (int row = 0; mujoco && row < 2; row++) {
    double ips[PEER_MAX_RUNS], us[PEER_MAX_RUNS];
    int found = 0;
    for (int g = 0; g < mujoco_runs; g++)
      if (got[g][row].found) ips[found] = got[g][row].impacts_per_s, us[found++] = got[g][row].us_per_step;
    if (!found) continue;
    peers[row] = got[0][row]; /* step, steps and error are the same in every run */
    peers[row].impacts_per_s = median(ips, found);
    peers[row].us_per_step = median(us, found);
  }
}

static int peer_study(const char *mujoco, int mujoco_runs, int cpu, int rounds) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0) die("--cpu", "cannot pin to that core");
  char msg[256];
  phys_world *w = phys_world_create(msg, sizeof msg);
  if (!w) die("create", msg);
  study_run runs[3];
  int n = study_runs(runs);
  study_reference ref;
  study_reference_make(&ref, &runs[0].options);
  for (int k = 0; k < n; k++) study_accuracy(w, &ref, &runs[k]); /* also the warm-up */
  peer_row peers[2] = {{.found = 0}, {.found = 0}};
  time_side_by_side(w, runs, n, rounds, mujoco, mujoco_runs, cpu, peers);
  phys_world_free(w);
  printf("\npeers' study: %d impacts, B and C alternating, v = %.2f ... %.2f m/s, core %d, median of %d rounds",
         PEER_STUDY_IMPACTS, PEER_STUDY_SPEED_MIN, PEER_STUDY_SPEED_MAX, cpu, rounds);
  if (mujoco) printf(" (MuJoCo: median of %d runs of its 9 rounds, run between ours)", mujoco_runs);
  printf("\n");
  printf("%-44s %10s %8s %8s %11s %9s %7s\n", "system", "impacts/s", "us/step", "steps", "max peak %", "max p %",
         "ratio");
  double base = peers[0].found ? peers[0].impacts_per_s : 0, headline = 0;
  for (int k = 0; k < n; k++) {
    double per_study = median(runs[k].seconds, runs[k].rounds), ips = PEER_STUDY_IMPACTS / per_study;
    char p_text[32];
    snprintf(p_text, sizeof p_text, "%.4f", 100 * runs[k].momentum_error);
    print_study_row(runs[k].name, ips, 1e6 * per_study / runs[k].steps, (double)runs[k].steps / PEER_STUDY_IMPACTS,
                    100 * runs[k].peak_error, p_text, base);
    if (k == 0) headline = ips;
    if (runs[k].warnings) printf("  (warnings 0x%x)\n", runs[k].warnings);
  }
  const char *peer_names[2] = {"MuJoCo 2.2.2, pad by callback", "MuJoCo 2.2.2, own soft contact"};
  for (int k = 0; k < 2; k++) {
    if (!peers[k].found) continue;
    char name[64];
    snprintf(name, sizeof name, "%s, dt %.0e s", peer_names[k], peers[k].dt);
    print_study_row(name, peers[k].impacts_per_s, peers[k].us_per_step, (double)peers[k].steps / PEER_STUDY_IMPACTS,
                    peers[k].max_error_percent, "-", base);
  }
  printf("peer study: %.0f impacts/s, max peak error %.4f %%\n", headline, 100 * runs[0].peak_error);
  return 0;
}

int main(int argc, char **argv) {
  const char *mujoco = NULL;
  int study = 0, cpu = 1, rounds = 9, mujoco_runs = 3;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--peer-study")) study = 1;
    else if (!strcmp(argv[i], "--mujoco") && i + 1 < argc) mujoco = argv[++i];
    else if (!strcmp(argv[i], "--cpu") && i + 1 < argc) cpu = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--mujoco-runs") && i + 1 < argc) mujoco_runs = atoi(argv[++i]);
    else if (argv[i][0] == '-')
      die(argv[i], "unknown option (--peer-study, --mujoco PATH, --mujoco-runs K, --cpu N, --rounds R)");
  }
  if (rounds < 1 || rounds > STUDY_MAX_ROUNDS) die("--rounds", "must lie in [1, 32]");
  if (mujoco_runs < 1 || mujoco_runs > PEER_MAX_RUNS || mujoco_runs >= rounds) die("--mujoco-runs", "must lie in [1, 8] and below --rounds");
  if (study || mujoco) return peer_study(mujoco, mujoco_runs, cpu, rounds);
  int reps = argc > 1 ? atoi(argv[1]) : 9;
  if (reps < 1 || reps > 64) reps = 9;
  char msg[256];
  phys_world *w = phys_world_create(msg, sizeof msg);
  if (!w) die("create", msg);
  phys_options o;
  phys_options_default(&o);

  printf("impact speed, default options (median of %d batches)\n", reps);
  printf("%-6s %10s %8s %12s %12s %12s %8s\n", "PFMD", "dt [s]", "steps", "impacts/s", "us/step", "bare us/step",
         "ratio");
  for (int f = 0; f < 2; f++) {
    phys_model m;
    scenario(&m, f);
    long steps;
    double per_impact = time_impacts(w, &m, &o, reps, 200, &steps);
    double dt = phys_model_step(&m, &o);
    double bare = time_bare(w, &m, dt, reps, 20000);
    double per_step = per_impact / steps;
    printf("%-6s %10.3g %8ld %12.0f %12.2f %12.2f %8.2f\n", f ? "free" : "fixed", dt, steps, 1 / per_impact,
           per_step * 1e6, bare * 1e6, per_step / bare);
  }

  printf("\npeak error against the step (reference: the same model at dt = 1e-6 s)\n");
  printf("%-6s %10s %14s %12s\n", "PFMD", "dt [s]", "peak [N]", "error [%]");
  double dts[] = {1e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 0};
  for (int f = 0; f < 2; f++) {
    phys_model m;
    scenario(&m, f);
    double ref = peak_at(w, &m, 1e-6);
    for (int i = 0; dts[i] > 0 || i == 6; i++) {
      double dt = dts[i] > 0 ? dts[i] : phys_model_step(&m, &o);
      phys_options check = o;
      check.dt = dt;
      if (phys_model_check(&m, &check, msg, sizeof msg) != PHYS_OK) {
        printf("%-6s %10.3g %14s %12s\n", f ? "free" : "fixed", dt, "rejected", "-");
      } else {
        double p = peak_at(w, &m, dt);
        printf("%-6s %10.3g %14.4f %12.4f%s\n", f ? "free" : "fixed", dt, p, 100 * (p / ref - 1),
               dts[i] > 0 ? "" : "  (automatic)");
      }
      if (dts[i] == 0) break;
    }
  }
  phys_world_free(w);
  return 0;
}
