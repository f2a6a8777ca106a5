/* tests/bench/bench_store.c: how many rows a second the results store's one writer commits — what caps a
 * sweep on many ranks, where rank 0 alone writes (README, "Running on a cluster"). It records a plan of N
 * scenarios (as a sweep does before its first impact), then commits their impact rows in transactions of
 * B rows (as a sweep's commits do), and prints the rates (a benchmark, not a test).
 *   build/tests/bench_store [scenarios] [rows per transaction]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "explorer/store/store.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void check(store_status st, const char *what, const char *msg) {
  if (st == STORE_OK) return;
  fprintf(stderr, "bench_store: %s: %s\n", what, msg);
  exit(1);
}

/* A scenario's key: 64 hex digits, as the SHA-256 identities are. */
static void key_of(size_t i, char *out, size_t size) {
  snprintf(out, size, "%016zx%016zx%016zx%016zx", i, i * 2654435761u, ~i, i ^ 0x5bd1e995u);
}

int main(int argc, char **argv) {
  size_t n = argc > 1 ? (size_t)atol(argv[1]) : 100000, batch = argc > 2 ? (size_t)atol(argv[2]) : 200;
  if (n < 1 || batch < 1) return fprintf(stderr, "usage: bench_store [scenarios] [rows per transaction]\n"), 2;
  char dir[] = "/tmp/bench_store.XXXXXX", path[64], msg[512] = "", key[80];
  if (!mkdtemp(dir)) return perror("mkdtemp"), 1;
  snprintf(path, sizeof path, "%s/results.sqlite", dir);
  store *db = NULL;
  check(store_open(path, &db, msg, sizeof msg), "open", msg);
  store_run_info info = {.study_name = "bench", .study_path = "bench.yaml", .study_hash = "", .cases_dir = "",
                         .cases_hash = "", .program_version = "bench", .command_line = "bench_store",
                         .physics_version = 1, .threads = 1};
  check(store_run_start(db, &info, NULL, msg, sizeof msg), "run start", msg);
  store_configuration config = {.key = "configuration", .label = "bench", .robot = "UR10e", .payload_kg = 10.2,
                                .device = "KOLROBOT", .body_area = 8, .free_mass_kg = 0};
  double t0 = now();
  check(store_begin(db, msg, sizeof msg), "begin", msg);
  check(store_put_configuration(db, &config, NULL, msg, sizeof msg), "configuration", msg);
  for (size_t i = 0; i < n; i++) {
    key_of(i, key, sizeof key);
    store_scenario_row row = {key, "configuration", 1.0 + (double)i};
    check(store_insert_scenario(db, &row, NULL, msg, sizeof msg), "scenario", msg);
  }
  check(store_commit(db, msg, sizeof msg), "commit", msg);
  double t1 = now();
  store_impact_row impact = {250.5, 0.031, 0.0014, 2.6, 2.06, 0.06, 1e-3, 250.4, "", 2e-4, 300};
  for (size_t i = 0; i < n; i += batch) {
    check(store_begin(db, msg, sizeof msg), "begin", msg);
    for (size_t k = i; k < n && k < i + batch; k++) {
      key_of(k, key, sizeof key);
      check(store_insert_impact(db, key, &impact, NULL, msg, sizeof msg), "impact", msg);
    }
    check(store_commit(db, msg, sizeof msg), "commit", msg);
  }
  double t2 = now();
  check(store_close(db, msg, sizeof msg), "close", msg);
  printf("results store, one writer, %zu scenarios:\n", n);
  printf("  plan recorded (one transaction)      %9.0f scenarios/s\n", n / (t1 - t0));
  printf("  impacts committed, %4zu per commit   %9.0f rows/s\n", batch, n / (t2 - t1));
  snprintf(path, sizeof path, "rm -rf %s", dir);
  return system(path) == 0 ? 0 : 1; /* the temporary folder and its store */
}
