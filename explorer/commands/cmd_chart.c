/* explorer/commands/cmd_chart.c: `pfmd-explorer chart RESULTS.sqlite`, a sweep's charts and report drawn again
 * from its results store. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/study/cases.h"
#include "explorer/commands/commands.h"
#include "explorer/store/store.h"
#include "explorer/sweep/sweep.h"

/* The folder of `path` ("." when it has none) into out. */
static void folder_of(const char *path, char *out, size_t size) {
  const char *slash = strrchr(path, '/');
  if (!slash) snprintf(out, size, ".");
  else snprintf(out, size, "%.*s", (int)(slash - path), path);
}

/* The study path recorded by the store's last run. Returns 0 or 2 with a message printed. */
static int recorded_study(const char *db_path, char *study, size_t size) {
  store *db = NULL;
  store_run_row run;
  bool found = false;
  char msg[768];
  if (store_open_readonly(db_path, &db, msg, sizeof msg) != STORE_OK ||
      store_last_run(db, &run, &found, msg, sizeof msg) != STORE_OK) {
    fprintf(stderr, "pfmd-explorer chart: %s\n", msg);
    store_close(db, NULL, 0);
    return 2;
  }
  store_close(db, NULL, 0);
  if (!found) {
    fprintf(stderr, "pfmd-explorer chart: %s records no run, so no study to draw\n", db_path);
    return 2;
  }
  snprintf(study, size, "%s", run.study_path);
  return 0;
}

int cmd_chart(int argc, char **argv) {
  static const struct option options[] = {{"threads", required_argument, NULL, 't'},
                                          {"cases", required_argument, NULL, 'c'},
                                          {"help", no_argument, NULL, 'h'},
                                          {NULL, 0, NULL, 0}};
  int threads = 0, code;
  const char *cases_arg = NULL;
  opterr = 0;
  optind = 1;
  while ((code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    if (code == 'h') {
      printf("Usage: pfmd-explorer chart RESULTS.sqlite [--threads N] [--cases DIR]\n"
             "Draws the charts (charts/) and report.html of a sweep again from its results store, without\n"
             "simulating; the study is the one the store's last run recorded.\n");
      return 0;
    }
    if (code == 't') {
      char *end;
      long n = strtol(optarg, &end, 10);
      if (end != optarg && !*end && n >= 1 && n <= 1024) {
        threads = (int)n;
        continue;
      }
      fprintf(stderr, "pfmd-explorer chart: --threads: expected a whole number from 1 to 1024, not '%s'\n", optarg);
      return 2;
    }
    if (code == 'c') {
      cases_arg = optarg;
      continue;
    }
    fprintf(stderr, "pfmd-explorer chart: bad option '%s' (run 'pfmd-explorer chart --help')\n", argv[optind - 1]);
    return 2;
  }
  if (optind + 1 != argc) {
    fprintf(stderr, "pfmd-explorer chart: expected one RESULTS.sqlite (run 'pfmd-explorer chart --help')\n");
    return 2;
  }
  const char *db_path = argv[optind];
  char study_path[4096], dir[4096], msg[768];
  int rc = recorded_study(db_path, study_path, sizeof study_path);
  if (rc) return rc;
  folder_of(db_path, dir, sizeof dir);
  cases_set set = {0};
  cases_study study = {0};
  if (cases_load_all(cases_dir(cases_arg), &set, msg, sizeof msg) != CASES_OK ||
      cases_load_study(study_path, &set, &study, msg, sizeof msg) != CASES_OK) {
    fprintf(stderr, "pfmd-explorer chart: %s\n", msg);
    cases_free(&set);
    return 2;
  }
  size_t charts = 0;
  rc = sweep_redraw(&study, dir, threads, &charts, msg, sizeof msg);
  if (rc) fprintf(stderr, "pfmd-explorer chart: %s\n", msg);
  else {
    printf("%zu charts in %s/charts/", charts, dir);
    for (size_t i = 0; i < study.companion_count; i++) printf(" and %s/%s/charts/", dir, study.companions[i].name);
    printf(", report in %s/report.html\n", dir);
  }
  cases_study_free(&study);
  cases_free(&set);
  return rc;
}
