/* explorer/commands/cmd_chart.c: `pfmd-explorer chart RESULTS.sqlite` (redraw a sweep's charts and report) and
 * `pfmd-explorer sensitivity` (the conversion's sensitivity maps, seed Figs. 5 and 6). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "explorer/study/cases.h"
#include "explorer/report/charts.h"
#include "explorer/commands/commands.h"
#include "explorer/io/outfile.h"
#include "explorer/store/store.h"
#include "explorer/sweep/sweep.h"
#include "explorer/cli/units.h"

/* The folder of `path` ("." when it has none) into out. */
static void folder_of(const char *path, char *out, size_t size) {
  const char *slash = strrchr(path, '/');
  if (!slash) snprintf(out, size, ".");
  else snprintf(out, size, "%.*s", (int)(slash - path), path);
}

/* The study path and the cases folder recorded by the store's last run (the store is checked on opening:
 * a damaged one is refused). Returns 0 or 2 with a message printed. */
static int recorded_study(const char *db_path, char *study, char *cases, size_t size) {
  store *db = NULL;
  static store_run_row run;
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
  snprintf(cases, size, "%s", run.cases_dir);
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
             "simulating; the study and the cases folder are the ones the store's last run recorded (--cases:\n"
             "another). Only results of exactly the parameters the study and case files give are shown; a\n"
             "damaged store is refused.\n");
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
  char study_path[4096], run_cases[4096], dir[4096], msg[768];
  int rc = recorded_study(db_path, study_path, run_cases, sizeof study_path);
  if (rc) return rc;
  folder_of(db_path, dir, sizeof dir);
  struct stat info;
  /* the run's own case files, unless --cases says otherwise or they are gone: the same parameters, the
   * same keys, so the charts find the run's results */
  if (!cases_arg && run_cases[0] && stat(run_cases, &info) == 0 && S_ISDIR(info.st_mode)) cases_arg = run_cases;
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

/* Reads "MIN,MAX" with units into range[2] (SI). Returns 0 or 2 with a message printed. */
static int read_range(const units_system *sys, const char *option, const char *text, const char *si,
                      const char *bare, double range[2]) {
  char buf[128], why[256];
  const char *comma = strchr(text, ',');
  snprintf(buf, sizeof buf, "%s", text);
  if (comma) buf[comma - text] = '\0';
  if (!comma || units_parse(sys, buf, si, bare, &range[0], why, sizeof why) != UNITS_OK ||
      units_parse(sys, comma + 1, si, bare, &range[1], why, sizeof why) != UNITS_OK || !(range[0] > 0) ||
      !(range[1] > range[0])) {
    fprintf(stderr, "pfmd-explorer sensitivity: --%s: expected MIN,MAX with 0 < MIN < MAX (e.g. %s), not '%s'\n",
            option, strcmp(si, "kg") == 0 ? "1kg,80kg" : strcmp(si, "m/s") == 0 ? "50mm/s,650mm/s" : "0.5,20",
            text);
    return 2;
  }
  return 0;
}

int cmd_sensitivity(int argc, char **argv) {
  static const struct option options[] = {{"human-mass", required_argument, NULL, 'h'},
                                          {"apparent-mass", required_argument, NULL, 'a'},
                                          {"speed", required_argument, NULL, 'v'},
                                          {"momentum", required_argument, NULL, 'p'},
                                          {"output", required_argument, NULL, 'o'},
                                          {"help", no_argument, NULL, '?' + 256},
                                          {NULL, 0, NULL, 0}};
  double m_h[2] = {1, 80}, m_r[2] = {1, 60}, v[2] = {0.05, 0.65}, p[2] = {0.5, 20};
  const char *out = "output/sensitivity";
  char msg[768] = "";
  units_system *sys = units_create(msg, sizeof msg);
  if (!sys) {
    fprintf(stderr, "pfmd-explorer sensitivity: %s\n", msg);
    return 1;
  }
  int code, rc = 0;
  opterr = 0;
  optind = 1;
  while (!rc && (code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    if (code == 'h') rc = read_range(sys, "human-mass", optarg, "kg", "kg", m_h);
    else if (code == 'a') rc = read_range(sys, "apparent-mass", optarg, "kg", "kg", m_r);
    else if (code == 'v') rc = read_range(sys, "speed", optarg, "m/s", "mm/s", v);
    else if (code == 'p') rc = read_range(sys, "momentum", optarg, "N s", "N s", p);
    else if (code == 'o') out = optarg;
    else if (code == '?' + 256) {
      printf("Usage: pfmd-explorer sensitivity [--human-mass MIN,MAX] [--apparent-mass MIN,MAX]\n"
             "                                 [--speed MIN,MAX] [--momentum MIN,MAX] [--output DIR]\n"
             "Draws the sensitivity of the conversion factor c and of m_R* = p / v (seed Eqs. 6.2, 6.4; Figs. 5, 6)\n"
             "into DIR/sensitivity_factor.png and DIR/sensitivity_apparent_mass.png (default output/sensitivity).\n"
             "Defaults: m_H 1..80 kg [kg], m_R* 1..60 kg [kg], v 50..650 mm/s [mm/s], p 0.5..20 N s [N s].\n");
      units_free(sys);
      return 0;
    } else {
      fprintf(stderr, "pfmd-explorer sensitivity: bad option '%s' (run with --help)\n", argv[optind - 1]);
      rc = 2;
    }
  }
  units_free(sys);
  if (rc) return rc;
  if (optind < argc) {
    fprintf(stderr, "pfmd-explorer sensitivity: unexpected argument '%s' (run with --help)\n", argv[optind]);
    return 2;
  }
  if (outfile_make_dirs(out) != 0 || charts_write_sensitivity(out, m_h, m_r, v, p, msg, sizeof msg) != 0) {
    fprintf(stderr, "pfmd-explorer sensitivity: %s\n", msg[0] ? msg : "cannot create the output folder");
    return 1;
  }
  printf("wrote %s/sensitivity_factor.png and %s/sensitivity_apparent_mass.png\n", out, out);
  return 0;
}
