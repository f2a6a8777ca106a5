/* explorer/commands/cmd_chart.c: `pfmd-explorer chart RESULTS.sqlite`, a sweep's charts and report drawn again
 * from its results store. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/commands.h"
#include "explorer/report/charts.h"
#include "explorer/study/cases.h"
#include "explorer/store/store.h"
#include "explorer/sweep/sweep.h"

/* The folder of `path` ("." when it has none) into out. */
static void folder_of(const char *path, char *out, size_t size) {
  const char *slash = strrchr(path, '/');
  if (!slash) snprintf(out, size, ".");
  else snprintf(out, size, "%.*s", (int)(slash - path), path);
}

#define PROG "pfmd-explorer chart"

/* The study path and the cases folder recorded by the store's last run (the store is checked on opening:
 * a damaged one is refused). Returns 0, or 2 with err. */
static int recorded_study(const char *db_path, char *study, char *cases, size_t size, char *err) {
  store *db = NULL;
  static store_run_row run;
  bool found = false;
  if (store_open_readonly(db_path, &db, err, CLI_ERR_SIZE) != STORE_OK ||
      store_last_run(db, &run, &found, err, CLI_ERR_SIZE) != STORE_OK) {
    store_close(db, NULL, 0);
    return 2;
  }
  store_close(db, NULL, 0);
  if (!found) return cli_fail(err, "%s records no run, so no study to draw", db_path);
  snprintf(study, size, "%s", run.study_path);
  snprintf(cases, size, "%s", run.cases_dir);
  return 0;
}

/* Reads the options into *threads, *formats and *cases_arg, the store's path into *db_path. Returns 0, 2 with err, or
 * -1 when the help was printed. */
static int collect(int argc, char **argv, int *threads, int *formats, const char **cases_arg, const char **db_path,
                   char *err) {
  static const struct option options[] = {{"threads", required_argument, NULL, 't'},
                                          {"chart-format", required_argument, NULL, 'f'},
                                          {"cases", required_argument, NULL, 'c'},
                                          {"help", no_argument, NULL, 'h'},
                                          {NULL, 0, NULL, 0}};
  int code;
  opterr = 0;
  optind = 1;
  while ((code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    if (code == 'h') {
      printf("Usage: " PROG " RESULTS.sqlite [--threads N] [--cases DIR] [--chart-format png|svg|both]\n"
             "Draws the charts (charts/) and report.html of a sweep again from its results store, without\n"
             "simulating; the study and the cases folder are the ones the store's last run recorded (--cases:\n"
             "another). Only results of exactly the parameters the study and case files give are shown; a\n"
             "damaged store is refused. --chart-format: each chart as SVG, PNG or both (default svg).\n");
      return -1;
    }
    if (code == 't') {
      char *end;
      long n = strtol(optarg, &end, 10);
      if (end == optarg || *end || n < 1 || n > 1024)
        return cli_usage(err, "threads", "expected a whole number from 1 to 1024, not '%s'", optarg);
      *threads = (int)n;
    } else if (code == 'f') {
      if (charts_format_parse(optarg, formats) != 0)
        return cli_usage(err, "chart-format", "expected png, svg or both, not '%s'", optarg);
    } else if (code == 'c') {
      *cases_arg = optarg;
    } else {
      return cli_fail(err, "bad option '%s' (run '" PROG " --help')", argv[optind - 1]);
    }
  }
  if (optind + 1 != argc) return cli_fail(err, "expected one RESULTS.sqlite (run '" PROG " --help')");
  *db_path = argv[optind];
  return 0;
}

/* Draws the charts and the report again. Returns 0, or 1 or 2 with err. */
static int redraw(int argc, char **argv, char *err) {
  int threads = 0, formats = 0;
  const char *cases_arg = NULL, *db_path = NULL;
  char study_path[4096], run_cases[4096], dir[4096];
  int rc = collect(argc, argv, &threads, &formats, &cases_arg, &db_path, err);
  if (!rc) rc = recorded_study(db_path, study_path, run_cases, sizeof study_path, err);
  if (rc) return rc;
  folder_of(db_path, dir, sizeof dir);
  struct stat info;
  /* the run's own case files, unless --cases says otherwise or they are gone: the same parameters, the
   * same keys, so the charts find the run's results */
  if (!cases_arg && run_cases[0] && stat(run_cases, &info) == 0 && S_ISDIR(info.st_mode)) cases_arg = run_cases;
  cases_set set = {0};
  cases_study study = {0};
  if (cases_load_all(cases_dir(cases_arg), &set, err, CLI_ERR_SIZE) != CASES_OK ||
      cases_load_study(study_path, &set, &study, err, CLI_ERR_SIZE) != CASES_OK) {
    cases_free(&set);
    return 2;
  }
  size_t charts = 0, companion_charts = 0;
  rc = sweep_redraw(&study, dir, threads, formats, &charts, &companion_charts, err, CLI_ERR_SIZE);
  if (!rc) {
    printf("%zu charts in %s/charts/", charts, dir);
    if (study.companion_count) printf(" and %zu of the companion studies in", companion_charts);
    for (size_t i = 0; i < study.companion_count; i++)
      printf("%s %s/%s/charts/", i ? "," : "", dir, study.companions[i].name);
    printf(", report in %s/report.html\n", dir);
  }
  cases_study_free(&study);
  cases_free(&set);
  return rc;
}

int cmd_chart(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  int rc = redraw(argc, argv, err);
  if (rc > 0) fprintf(stderr, PROG ": %s\n", err);
  return rc < 0 ? 0 : rc;
}
