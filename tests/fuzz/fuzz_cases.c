/* tests/fuzz/fuzz_cases.c: libFuzzer harness for the cases/ and study loaders (explorer/study/cases.h).
 *
 * Each input is written to a temporary file and loaded
 *   - as a study, against the real cases set (PFMD_CASES, else the source tree's cases/, loaded once),
 *     then counted and expanded as the sweep does;
 *   - as body_areas.yaml, materials.yaml, devices.yaml and robots.yaml into a scratch set, which is then
 *     linked (fuzzed body areas' pads -> the real materials) and whose robots build their arms, as `mass`
 *     and studies do;
 *   - as the mechanism table cases/calibration/mechanisms.csv (explorer/study/mechanism_table.h).
 * Checked: every status is OK, INVALID or (for nothing but a full disk) IO/NOMEM; every failure has a
 * one-line message "FILE:LINE:COLUMN: ..." naming the file; a loaded study has campaigns whose counts
 * agree with its expansion; a loaded set has what its counts say. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "explorer/study/cases.h"
#include "explorer/study/mechanism_table.h"

#define CHECK(cond)                                                                  \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      fprintf(stderr, "fuzz_cases: %s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      abort();                                                                       \
    }                                                                                \
  } while (0)

static cases_set real;      /* the cases/ directory the studies are resolved against */
static char path[4096];     /* the temporary file the input is written to */

static void remove_tmp(void) { unlink(path); }

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  char msg[768];
  const char *dir = cases_dir(NULL);
  if (cases_load_all(dir, &real, msg, sizeof msg) != CASES_OK) {
    fprintf(stderr, "fuzz_cases: cannot load the cases set %s: %s\n", dir, msg);
    abort();
  }
  const char *tmp = getenv("TMPDIR");
  snprintf(path, sizeof path, "%s/pfmd_fuzz_cases_%ld.yaml", tmp && *tmp ? tmp : "/tmp", (long)getpid());
  atexit(remove_tmp);
  return 0;
}

/* A failed load's message: one non-empty line starting with the file's path (IO errors too). */
static void check_message(const char *msg, size_t size) {
  size_t len = strnlen(msg, size);
  CHECK(len > 0 && len < size);
  CHECK(strchr(msg, '\n') == NULL);
  CHECK(strncmp(msg, path, strlen(path)) == 0);
}

static void check_status(cases_status st) {
  CHECK(st == CASES_OK || st == CASES_ERR_INVALID || st == CASES_ERR_NOMEM);
}

static void load_study(void) {
  cases_study study;
  char msg[768];
  memset(msg, 'x', sizeof msg);
  cases_status st = cases_load_study(path, &real, &study, msg, sizeof msg);
  check_status(st);
  if (st != CASES_OK) {
    check_message(msg, sizeof msg);
    CHECK(study.campaigns == NULL && study.name == NULL);
    return;
  }
  CHECK(study.name && study.campaign_count > 0 && study.options.output);
  size_t fixed = 0, free_count = 0;
  size_t total = cases_study_count(&study, &fixed, &free_count);
  CHECK(total == fixed + free_count);
  for (size_t i = 0; i < study.campaign_count; i++) {
    const cases_campaign *cp = &study.campaigns[i];
    CHECK(cp->robot && cp->payload_count > 0 && cp->device_count > 0 && cp->body_area_count > 0);
    size_t n = cases_campaign_speed_count(cp);
    CHECK(n >= 1);
    double first = cases_campaign_speed(cp, 0), last = cases_campaign_speed(cp, n - 1);
    CHECK(isfinite(first) && first > 0 && isfinite(last) && last >= first);
  }
  cases_combination *combos = NULL;
  size_t count = 0;
  if (cases_study_expand(&study, &combos, &count) == CASES_OK) CHECK(count == total);
  free(combos);
  cases_study_free(&study);
}

/* Loads the input with one of the set loaders into a scratch set; returns the status. */
static cases_status load_part(cases_set *set, cases_status (*load)(const char *, cases_set *, char *, size_t)) {
  char msg[768];
  memset(msg, 'x', sizeof msg);
  cases_status st = load(path, set, msg, sizeof msg);
  check_status(st);
  if (st != CASES_OK) check_message(msg, sizeof msg);
  return st;
}

static void load_set(void) {
  cases_set set = {0};
  cases_status areas = load_part(&set, cases_load_body_areas);
  if (areas == CASES_OK) CHECK(set.body_area_count > 0 && set.region_count > 0);
  load_part(&set, cases_load_materials);
  if (load_part(&set, cases_load_devices) == CASES_OK)
    for (size_t i = 0; i < set.device_count; i++) CHECK(set.devices[i].name);
  if (load_part(&set, cases_load_robots) == CASES_OK)
    for (size_t i = 0; i < set.robot_count; i++) {
      CHECK(set.robots[i].name);
      phys_arm arm;
      char why[256];
      (void)cases_robot_arm(&set.robots[i], &arm, why, sizeof why);
    }
  /* link fuzzed body areas to the real materials (one input is never both files) */
  if (areas == CASES_OK) {
    char msg[768];
    if (cases_load_materials(real.materials_path, &set, msg, sizeof msg) == CASES_OK &&
        cases_link(&set, msg, sizeof msg) == CASES_OK)
      for (size_t i = 0; i < set.body_area_count; i++) CHECK(set.body_areas[i].pfmd_material);
  }
  cases_free(&set);
}

/* The input as a mechanism table: read with a one-line message naming the file, or refused so. */
static void load_mechanisms(void) {
  mechanism_table t;
  char msg[768];
  int rc = mechanism_table_read(path, &t, msg, sizeof msg);
  CHECK(rc == 1 || rc == -1);
  if (rc == 1) CHECK(t.count > 0 && t.count <= MECHANISM_ROWS_MAX);
  else check_message(msg, sizeof msg);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  FILE *f = fopen(path, "wb");
  if (!f) abort();
  if (size && fwrite(data, 1, size, f) != size) abort();
  if (fclose(f) != 0) abort();
  load_study();
  load_set();
  load_mechanisms();
  return 0;
}
