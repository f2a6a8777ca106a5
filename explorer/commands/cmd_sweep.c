/* explorer/commands/cmd_sweep.c: `pfmd-explorer sweep` (the main job) and `pfmd-explorer init` (a study template). */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "explorer/study/cases.h"
#include "base/version.h"
#include "explorer/commands/commands.h"
#include "explorer/io/outfile.h"
#include "explorer/report/published.h"
#include "explorer/store/method.h"
#include "explorer/store/store.h"
#include "explorer/study/layout.h"
#include "explorer/sweep/sweep.h"

#define PROG "pfmd-explorer sweep"
#define DEFAULT_STUDY "seed_test_plan"

static volatile sig_atomic_t stop_flag = 0;

/* First Ctrl-C: finish what is running, store it and stop; a second one ends the process at once. */
static void on_sigint(int sig) {
  stop_flag = 1;
  signal(sig, SIG_DFL);
}

static void print_help(void) {
  printf("Usage: " PROG " [STUDY] [--threads N] [--output DIR] [--fresh] [--quiet] [--no-charts] [--cases DIR]\n"
         "Runs every fixed and free impact of a study in Bullet, converts each fixed result into the free\n"
         "force (seed Eq. 2.1), and finds per configuration the permissible speed of each method: fixed,\n"
         "free, converted (p), converted_triangle (p_app) and iso_annex_a.\n\n"
         "  STUDY           a study file, or the name of one in cases/studies (default " DEFAULT_STUDY ",\n"
         "                  the seed's test plan)\n"
         "  --threads N     worker threads (default: all cores); results do not depend on it\n"
         "  --output DIR    where results go (default: the study's output option)\n"
         "  --fresh         discard stored results and start over (default: continue where it stopped);\n"
         "                  also replaces a damaged store, or one of an older pfmd-explorer\n"
         "  --quiet         no progress bar\n"
         "  --no-charts     skip the charts and report.html (numbers and exports only)\n"
         "  --cases DIR     the cases/ folder (default: $PFMD_CASES, else the installed cases)\n\n"
         "Writes DIR/results.sqlite (every scenario, impact, conversion and speed; read it with\n"
         "'sqlite3'), results.csv, permissible_speeds.csv, summary.json, charts/ and report.html. Ctrl-C stops after storing what\n"
         "has finished; run the same command again to continue. A rerun reuses exactly the stored results\n"
         "whose parameters (study options and case-file values, resolved) are unchanged and simulates the\n"
         "rest; the exports and the report hold the current study only. One sweep per output folder: a\n"
         "second one stops at once (results.lock names the process). Exit status: 0 done, 130 interrupted,\n"
         "1 runtime failure (also: the folder in use, a damaged store), 2 bad input.\n");
}

typedef struct {
  const char *study;
  const char *cases_dir;
  sweep_options run;
} sweep_args;

static int parse_threads(const char *text, int *out) {
  char *end;
  long n = strtol(text, &end, 10);
  if (end == text || *end || n < 1 || n > 1024) {
    fprintf(stderr, PROG ": --threads: expected a whole number from 1 to 1024, not '%s'\n", text);
    return 2;
  }
  *out = (int)n;
  return 0;
}

/* Returns 0, 2 (bad usage) or -1 (help shown). */
static int collect(int argc, char **argv, sweep_args *a) {
  enum { O_THREADS = 256, O_OUTPUT, O_FRESH, O_QUIET, O_NO_CHARTS, O_CASES, O_HELP };
  static const struct option options[] = {
      {"threads", required_argument, NULL, O_THREADS}, {"output", required_argument, NULL, O_OUTPUT},
      {"fresh", no_argument, NULL, O_FRESH},           {"quiet", no_argument, NULL, O_QUIET},
      {"no-charts", no_argument, NULL, O_NO_CHARTS},
      {"cases", required_argument, NULL, O_CASES},     {"help", no_argument, NULL, O_HELP},
      {NULL, 0, NULL, 0}};
  opterr = 0;
  optind = 1;
  int code;
  while ((code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    switch (code) {
      case O_THREADS: if (parse_threads(optarg, &a->run.threads)) return 2; break;
      case O_OUTPUT: a->run.output_dir = optarg; break;
      case O_FRESH: a->run.fresh = 1; break;
      case O_QUIET: a->run.progress = 0; break;
      case O_NO_CHARTS: a->run.no_charts = 1; break;
      case O_CASES: a->cases_dir = optarg; break;
      case O_HELP: print_help(); return -1;
      case ':': fprintf(stderr, PROG ": %s: missing value\n", argv[optind - 1]); return 2;
      default: fprintf(stderr, PROG ": unknown option '%s' (run '" PROG " --help')\n", argv[optind - 1]); return 2;
    }
  }
  if (optind + 1 < argc) {
    fprintf(stderr, PROG ": one study at a time (got '%s' and '%s')\n", argv[optind], argv[optind + 1]);
    return 2;
  }
  if (optind < argc) a->study = argv[optind];
  return 0;
}

/* Loads the study: a file when one exists at that path, else a study of cases/studies by name. */
static int load_study(const cases_set *set, const char *name, cases_study *study, const char **path) {
  struct stat st;
  char msg[768];
  if (stat(name, &st) == 0) {
    *path = name;
    if (cases_load_study(name, set, study, msg, sizeof msg) == CASES_OK) return 0;
    fprintf(stderr, PROG ": %s\n", msg);
    return 2;
  }
  const cases_study *known = cases_find_study(set, name);
  if (!known) {
    fprintf(stderr, PROG ": no study file '%s' and no study of that name in %s/studies\n", name, set->dir);
    return 2;
  }
  *path = known->path;
  if (cases_load_study(known->path, set, study, msg, sizeof msg) == CASES_OK) return 0;
  fprintf(stderr, PROG ": %s\n", msg);
  return 2;
}

/* "seed vs pfmd-explorer: 5 of 13 published figures within tolerance ..." when the study has any. */
static void print_comparison(const cases_study *study, store *db, const char *dir) {
  published_row *rows = NULL;
  size_t n = 0, within = 0, judged = 0;
  char why[512] = "";
  if (published_compare_all(study, db, dir, &rows, &n, why, sizeof why) != 0 || n == 0) return;
  for (size_t i = 0; i < n; i++) {
    judged += rows[i].verdict != PUBLISHED_NOT_JUDGED;
    within += rows[i].verdict == PUBLISHED_WITHIN;
  }
  printf("seed vs pfmd-explorer: %zu of %zu published figures within tolerance", within, judged);
  if (n > judged) printf(" (%zu not judged)", n - judged);
  printf("; the table is in report.html and summary.json\n");
  free(rows);
}

/* "warning: 32 of 96 converted (p) speeds lie above the free PFMD's ..." and the speeds found above the
 * studied range, when there are any. */
static void print_flags(store *db) {
  store_speed_flags flags[STORE_METHOD_COUNT];
  if (store_speed_flags_count(db, flags, NULL, 0) != STORE_OK) return;
  size_t above = 0;
  for (int m = 0; m < STORE_METHOD_COUNT; m++) {
    above += flags[m].extrapolated;
    const store_method_info *info = store_method_info_of((store_method)m);
    if (info->conversion && flags[m].not_conservative)
      printf("warning: %zu of %zu %s speeds lie above the free PFMD's: the conversion is not conservative there "
             "(conservative = no in permissible_speeds.csv)\n", flags[m].not_conservative, flags[m].with_speed,
             info->text);
  }
  if (above)
    printf("note: %zu permissible speeds lie above the speeds studied, found by simulating beyond them "
           "(extrapolated = yes)\n", above);
}

static void print_summary(const cases_study *study, const sweep_report *r) {
  char path[1100];
  layout_path(r->output_dir, LAYOUT_STORE, path, sizeof path);
  store *db = NULL;
  store_summary s;
  printf("%zu scenarios (%zu simulated now, %zu from the store), %zu simulations in all, %.1f s\n", r->scenarios,
         r->computed, r->resumed, r->simulations, r->seconds);
  if (r->rejected)
    printf("warning: %zu scenarios were rejected by the physics checks; the warnings column of results.csv "
           "says why\n", r->rejected);
  if (store_open_readonly(path, &db, NULL, 0) == STORE_OK && store_summary_compute(db, NULL, &s, NULL, 0) == STORE_OK &&
      s.conversions > 0) {
    printf("conversion against the free simulation:\n");
    printf("  with p      mean dx_rel %+.1f %%, mean dx_abs %+.1f N, conservative %.0f %% of %zu\n",
           100 * s.momentum.mean_dx_rel, s.momentum.mean_dx_abs_N, 100 * s.momentum.share_conservative,
           s.momentum.count);
    printf("  with p_app  mean dx_rel %+.1f %%, mean dx_abs %+.1f N, conservative %.0f %% of %zu\n",
           100 * s.triangle.mean_dx_rel, s.triangle.mean_dx_abs_N, 100 * s.triangle.share_conservative,
           s.triangle.count);
  }
  if (db) print_flags(db);
  if (db) print_comparison(study, db, r->output_dir);
  store_close(db, NULL, 0);
  printf("results in %s/: results.sqlite, results.csv, permissible_speeds.csv, summary.json", r->output_dir);
  if (r->charts) printf(", report.html and %zu charts in charts/", r->charts);
  for (size_t i = 0; i < study->companion_count; i++)
    printf("%s %s/", i ? "," : "; companion studies in", study->companions[i].name);
  printf("\n");
}

/* The command as typed, "pfmd-explorer sweep ...", for the run's record; words with a character a shell
 * would take apart are single-quoted. */
static void command_line(int argc, char **argv, char *out, size_t size) {
  size_t used = (size_t)snprintf(out, size, "pfmd-explorer");
  for (int i = 0; i < argc && used < size; i++) {
    const char *w = argv[i];
    int plain = *w && strspn(w, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%") == strlen(w);
    used += (size_t)snprintf(out + used, size - used, plain ? " %s" : " '", w);
    for (const char *c = w; !plain && *c && used < size; c++)
      used += (size_t)snprintf(out + used, size - used, *c == '\'' ? "'\\''" : "%c", *c);
    if (!plain && used < size) used += (size_t)snprintf(out + used, size - used, "'");
  }
}

int cmd_sweep(int argc, char **argv) {
  sweep_args a = {.study = DEFAULT_STUDY};
  sweep_options_default(&a.run);
  a.run.progress = 1;
  a.run.program_version = PFMD_VERSION;
  char typed[4096];
  command_line(argc, argv, typed, sizeof typed); /* before getopt reorders argv */
  a.run.command_line = typed;
  int rc = collect(argc, argv, &a);
  if (rc) return rc < 0 ? 0 : rc;
  cases_set set = {0};
  cases_study study = {0};
  char msg[768];
  if (cases_load_all(cases_dir(a.cases_dir), &set, msg, sizeof msg) != CASES_OK) {
    fprintf(stderr, PROG ": cases: %s\n", msg);
    return 2;
  }
  rc = load_study(&set, a.study, &study, &a.run.study_path);
  a.run.cases = &set;
  if (rc == 0) {
    stop_flag = 0;
    a.run.stop = &stop_flag;
    void (*previous)(int) = signal(SIGINT, on_sigint);
    sweep_report report;
    rc = sweep_run(&study, &a.run, &report, msg, sizeof msg);
    signal(SIGINT, previous);
    if (rc) fprintf(stderr, PROG ": %s\n", msg);
    else if (report.interrupted) {
      fprintf(stderr, PROG ": interrupted: %zu of %zu scenarios are stored; run the same command again to "
              "continue\n", report.resumed + report.computed, report.scenarios);
      rc = 130;
    } else {
      print_summary(&study, &report);
    }
  }
  cases_study_free(&study);
  cases_free(&set);
  return rc;
}
