/* tests/store_fixture.c: what the results-store tests share (store_fixture.h). */
#include <ftw.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

#include "store_fixture.h"

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw) {
  (void)sb, (void)flag, (void)ftw;
  return remove(path);
}

int setup(void **state) {
  fixture *f = calloc(1, sizeof *f);
  if (!f) return -1;
  snprintf(f->dir, sizeof f->dir, "/tmp/test_store.XXXXXX");
  if (!mkdtemp(f->dir)) {
    free(f);
    return -1;
  }
  snprintf(f->db, sizeof f->db, "%s/results.sqlite", f->dir);
  *state = f;
  return 0;
}

int teardown(void **state) {
  fixture *f = *state;
  nftw(f->dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
  free(f);
  return 0;
}

store *open_store(const char *path) {
  char msg[512] = "";
  store *s = NULL;
  CHECK(store_open(path, &s, msg, sizeof msg));
  assert_non_null(s);
  return s;
}

void close_store(store *s) {
  char msg[512] = "";
  CHECK(store_close(s, msg, sizeof msg));
}


/* A configuration with one parameter, keyed `key`. */
void make_configuration(store_configuration *c, const char *key, const char *robot, double payload,
                               const char *device, int area, double free_mass) {
  memset(c, 0, sizeof *c);
  snprintf(c->key, sizeof c->key, "%s", key);
  snprintf(c->label, sizeof c->label, "%s", key);
  snprintf(c->robot, sizeof c->robot, "%s", robot);
  snprintf(c->device, sizeof c->device, "%s", device);
  c->payload_kg = payload, c->body_area = area, c->free_mass_kg = free_mass;
  c->parameter_count = 1;
  snprintf(c->parameters[0].name, sizeof c->parameters[0].name, "free_mass_kg");
  c->parameters[0].value = free_mass;
}

void make_scenario(test_scenario *t, const char *robot, double payload, const char *device, int area,
                          double free_mass, double speed) {
  snprintf(t->config_key, sizeof t->config_key, "%s|%.6g kg|%s|area %d|free %.6g kg", robot, payload, device,
           area, free_mass);
  snprintf(t->key, sizeof t->key, "%s|%.6f mm/s", t->config_key, speed);
  make_configuration(&t->config, t->config_key, robot, payload, device, area, free_mass);
  t->row = (store_scenario_row){.key = t->key, .config_key = t->config_key, .speed_mm_s = speed};
}

/* A permissible speed of the configuration `config_key` (its search keyed the same), no flags. */
store_speed_row make_speed(const char *config_key, store_method method, double mm_s, const char *note) {
  return (store_speed_row){.speeds_key = config_key, .config_key = config_key, .method = method,
                           .permissible_speed_mm_s = mm_s, .extrapolated = -1, .note = note, .force_limit_N = NAN,
                           .speed_from_mm_s = NAN, .speed_to_mm_s = NAN, .speed_step_mm_s = NAN};
}

/* What a run records, for the tests. */
store_run_info make_run_info(void) {
  return (store_run_info){.study_name = "seed_test_plan", .study_path = "cases/studies/seed_test_plan.yaml",
                          .study_hash = "sha256:abc123", .cases_dir = "cases", .cases_hash = "sha256:def456",
                          .program_version = "0.1.0", .command_line = "pfmd-explorer sweep", .physics_version = 1,
                          .threads = 2};
}

/* An impact whose numbers derive from `seed`, so rows differ and can be checked. */
store_impact_row make_impact(double seed, const char *warnings) {
  store_impact_row r = {.peak_force_N = 100 + seed, .peak_time_s = 0.01 * seed, .contact_start_s = 1e-4 * seed,
                        .momentum_Ns = 0.5 + seed / 7, .momentum_triangle_Ns = 0.6 + seed / 9,
                        .contact_duration_s = 0.02 + seed * 1e-3, .energy_error = 1e-6 * seed,
                        .sampled_peak_force_N = 99 + seed, .dt_s = 1e-5, .steps = 1000 + (int64_t)seed};
  snprintf(r.warnings, sizeof r.warnings, "%s", warnings);
  return r;
}

void assert_same_double(double a, double b) {
  if (isnan(a) && isnan(b)) return;
  if (a != b) fail_msg("got %.17g, expected %.17g", a, b);
}

void assert_same_impact(const store_impact_row *a, const store_impact_row *b) {
  assert_same_double(a->peak_force_N, b->peak_force_N);
  assert_same_double(a->peak_time_s, b->peak_time_s);
  assert_same_double(a->contact_start_s, b->contact_start_s);
  assert_same_double(a->momentum_Ns, b->momentum_Ns);
  assert_same_double(a->momentum_triangle_Ns, b->momentum_triangle_Ns);
  assert_same_double(a->contact_duration_s, b->contact_duration_s);
  assert_same_double(a->energy_error, b->energy_error);
  assert_same_double(a->sampled_peak_force_N, b->sampled_peak_force_N);
  assert_string_equal(a->warnings, b->warnings);
  assert_same_double(a->dt_s, b->dt_s);
  assert_int_equal(a->steps, b->steps);
}

/* Stores one finished point (scenario + impact) in its own transaction, as the sweep does. */
void store_point(store *s, const test_scenario *t, const store_impact_row *impact) {
  char msg[512] = "";
  bool existed = true;
  CHECK(store_begin(s, msg, sizeof msg));
  CHECK(store_put_configuration(s, &t->config, NULL, msg, sizeof msg));
  CHECK(store_insert_scenario(s, &t->row, &existed, msg, sizeof msg));
  assert_false(existed);
  CHECK(store_insert_impact(s, t->key, impact, &existed, msg, sizeof msg));
  assert_false(existed);
  CHECK(store_commit(s, msg, sizeof msg));
}

char *read_file(const char *path) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  char *buf = NULL;
  size_t n = 0, cap = 0;
  int ch;
  while ((ch = fgetc(fp)) != EOF) {
    if (n + 2 > cap) {
      cap = cap ? 2 * cap : 4096;
      char *grown = realloc(buf, cap);
      assert_non_null(grown);
      buf = grown;
    }
    buf[n++] = (char)ch;
  }
  fclose(fp);
  if (!buf) buf = calloc(1, 1);
  else buf[n] = '\0';
  return buf;
}
