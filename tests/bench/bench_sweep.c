/* tests/bench/bench_sweep.c: wall time of the default study with 1 and 2 threads, and peak memory of a
 * synthetic study of about 100 000 scenarios, the main job with its charts (SVG, the default; also with
 * PNG) against --no-charts, and the time to draw every chart (prints tables; not a timed test).
 *   build/tests/bench_sweep [repetitions] [--memory]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "explorer/report/charts.h"
#include "explorer/study/cases.h"
#include "explorer/sweep/sweep.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void die(const char *what, const char *msg) {
  fprintf(stderr, "bench_sweep: %s: %s\n", what, msg);
  exit(1);
}

/* Median wall time of `reps` fresh runs of `study` with `threads` threads into `dir`, with or without its
 * charts and report; chart_formats as sweep_options (0: the default, SVG). */
static double time_run(const cases_study *study, int threads, int reps, const char *dir, int charts,
                       int chart_formats, size_t *scenarios) {
  double t[16];
  char msg[768];
  for (int k = 0; k < reps; k++) {
    sweep_options o;
    sweep_options_default(&o);
    o.threads = threads;
    o.fresh = 1;
    o.output_dir = dir;
    o.no_charts = !charts;
    o.chart_formats = chart_formats;
    sweep_report r;
    if (sweep_run(study, &o, &r, msg, sizeof msg) != 0) die("sweep", msg);
    t[k] = r.seconds;
    *scenarios = r.scenarios;
  }
  qsort(t, reps, sizeof *t, cmp);
  return t[reps / 2];
}

/* A study of 8 combinations x 12 500 speeds = 100 000 scenarios (UR10e, fixed and free, 1 mm/s steps). */
static const char big_study[] =
    "name: bench_100k\n"
    "campaigns:\n"
    "  - {robot: UR10e, payloads_kg: [10.2], devices: [KOLROBOT], body_areas: [10, 8],\n"
    "     speeds: {from_mm_s: 1, to_mm_s: 12500, step_mm_s: 1}, free_masses_kg: [6, 17, 40]}\n";

static void memory_run(const cases_set *set, const char *dir) {
  char path[512], msg[768];
  snprintf(path, sizeof path, "%s/bench_100k.yaml", dir);
  FILE *f = fopen(path, "w");
  if (!f || fputs(big_study, f) < 0 || fclose(f) != 0) die("write", path);
  cases_study study = {0};
  if (cases_load_study(path, set, &study, msg, sizeof msg) != CASES_OK) die("study", msg);
  char out[600];
  snprintf(out, sizeof out, "%s/out_100k", dir);
  sweep_options o;
  sweep_options_default(&o);
  o.fresh = 1;
  o.output_dir = out;
  sweep_report r;
  if (sweep_run(&study, &o, &r, msg, sizeof msg) != 0) die("sweep", msg);
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  printf("\nsynthetic study: %zu scenarios in %.1f s (%.0f /s); peak resident memory %.1f MB\n", r.scenarios,
         r.seconds, r.scenarios / r.seconds, ru.ru_maxrss / 1024.0);
  cases_study_free(&study);
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 3;
  if (reps < 1 || reps > 16) reps = 3;
  int memory = argc > 2 && strcmp(argv[2], "--memory") == 0;
  char dir[] = "/tmp/bench_sweep_XXXXXX";
  if (!mkdtemp(dir)) die("mkdtemp", dir);
  cases_set set = {0};
  char msg[768];
  if (cases_load_all(NULL, &set, msg, sizeof msg) != CASES_OK) die("cases", msg);
  const cases_study *study = cases_find_study(&set, "seed_test_plan");
  if (!study) die("cases", "no seed_test_plan study");
  size_t n = 0;
  double t1 = time_run(study, 1, reps, dir, 0, 0, &n);
  double t2 = time_run(study, 2, reps, dir, 0, 0, &n);
  double main_job = time_run(study, 2, reps, dir, 1, 0, &n);
  double with_png = time_run(study, 2, reps, dir, 1, CHARTS_PNG | CHARTS_SVG, &n);
  printf("default study (seed_test_plan, %zu scenarios, all permissible speeds and exports), median of %d\n", n,
         reps);
  printf("%8s %10s %14s\n", "threads", "wall [s]", "scenarios/s");
  printf("%8d %10.2f %14.0f\n", 1, t1, n / t1);
  printf("%8d %10.2f %14.0f\n", 2, t2, n / t2);
  printf("speed-up 1 -> 2 threads: %.2fx\n", t1 / t2);
  printf("\nmain job (fresh, 2 threads, all charts as SVG, report.html): %.2f s, %.2fx the run with "
         "--no-charts (%.2f s), median of %d\n", main_job, main_job / t2, t2, reps);
  printf("the same with every chart also as PNG (--chart-format both): %.2f s, %.2fx\n", with_png, with_png / t2);
  printf("\ndrawing every chart (SVG) and report.html of the default study from its store, median of %d\n", reps);
  printf("%8s %10s %8s\n", "threads", "wall [s]", "charts");
  for (int threads = 1; threads <= 2; threads++) {
    double t[16];
    size_t charts = 0;
    for (int k = 0; k < reps; k++) {
      double start = now();
      if (sweep_redraw(study, dir, threads, 0, &charts, NULL, msg, sizeof msg) != 0) die("chart", msg);
      t[k] = now() - start;
    }
    qsort(t, reps, sizeof *t, cmp);
    printf("%8d %10.2f %8zu\n", threads, t[reps / 2], charts);
  }
  if (memory) memory_run(&set, dir);
  cases_free(&set);
  char command[64];
  snprintf(command, sizeof command, "rm -rf %s", dir); /* mkdtemp's name: no characters to quote */
  if (system(command) != 0) fprintf(stderr, "bench_sweep: could not remove %s\n", dir);
  return 0;
}
