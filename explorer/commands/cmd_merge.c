/* explorer/commands/cmd_merge.c: `pfmd-explorer merge OUT DIR...`, the output folders of a study's shards
 * (`sweep --shard K/N`) combined into one store with the study's exports, charts and report. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/version.h"
#include "explorer/cli/cli.h"
#include "explorer/commands/commands.h"
#include "explorer/store/hash.h"
#include "explorer/store/store.h"
#include "explorer/study/cases.h"
#include "explorer/study/layout.h"
#include "explorer/study/scenario.h"
#include "explorer/sweep/sweep.h"

#define PROG "pfmd-explorer merge"

typedef struct {
  const char *out;
  const char *const *dirs;
  size_t dir_count;
  const char *study;      /* --study: NULL, the one the shards recorded */
  const char *cases;      /* --cases: NULL, the one the shards recorded */
  sweep_options run;
} merge_args;

static void print_help(void) {
  printf("Usage: " PROG " OUT DIR... [--study FILE] [--cases DIR] [--threads N] [--no-charts] [--quiet]\n"
         "Combines the output folders DIR... of the shards of one study ('pfmd-explorer sweep STUDY --shard\n"
         "K/N --output DIR' for K = 1..N) into OUT: a fresh results.sqlite holding every shard's results and\n"
         "the study's results.csv, permissible_speeds.csv, summary.json, charts/ and report.html, the same as\n"
         "one sweep of the whole study gives (only the run's record differs). Nothing is simulated: a shard\n"
         "missing or not finished is refused with how many scenarios none of the folders holds.\n\n"
         "  --study FILE    the study (default: the one the shards' runs recorded, checked by its hash)\n"
         "  --cases DIR     the cases/ folder (default: the one the shards' runs recorded)\n"
         "  --threads N     threads for the charts (default: all cores)\n"
         "  --no-charts     skip the charts and report.html\n"
         "  --quiet         no progress on stderr\n\n"
         "Exit status: 0 done, 1 runtime failure (also: scenarios none of the folders holds), 2 bad input\n"
         "(shards of different studies, a shard not finished, a study file changed since).\n");
}

/* Returns 0, 2 with err, or -1 when the help was printed. */
static int collect(int argc, char **argv, merge_args *a, char *err) {
  enum { O_STUDY = 256, O_CASES, O_THREADS, O_NO_CHARTS, O_QUIET, O_HELP };
  static const struct option options[] = {
      {"study", required_argument, NULL, O_STUDY},     {"cases", required_argument, NULL, O_CASES},
      {"threads", required_argument, NULL, O_THREADS}, {"no-charts", no_argument, NULL, O_NO_CHARTS},
      {"quiet", no_argument, NULL, O_QUIET},           {"help", no_argument, NULL, O_HELP},
      {NULL, 0, NULL, 0}};
  opterr = 0;
  optind = 1;
  int code;
  char *end;
  while ((code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    switch (code) {
      case O_STUDY: a->study = optarg; break;
      case O_CASES: a->cases = optarg; break;
      case O_THREADS:
        a->run.threads = (int)strtol(optarg, &end, 10);
        if (end == optarg || *end || a->run.threads < 1 || a->run.threads > 1024)
          return cli_usage(err, "threads", "expected a whole number from 1 to 1024, not '%s'", optarg);
        break;
      case O_NO_CHARTS: a->run.no_charts = 1; break;
      case O_QUIET: a->run.progress = 0; break;
      case O_HELP: print_help(); return -1;
      case ':': return cli_fail(err, "%s: missing value", argv[optind - 1]);
      default: return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", argv[optind - 1]);
    }
  }
  if (argc - optind < 2) return cli_fail(err, "expected the output folder OUT and at least one shard folder DIR");
  a->out = argv[optind];
  a->dirs = (const char *const *)&argv[optind + 1];
  a->dir_count = (size_t)(argc - optind - 1);
  return 0;
}

/* Reads the last run of shard folder `dir` into *run; refuses one that is not finished. Returns 0 or 2. */
static int shard_run(const char *dir, store_run_row *run, char *err) {
  char path[1200];
  store *db = NULL;
  bool found = false;
  layout_path(dir, LAYOUT_STORE, path, sizeof path);
  if (store_open_readonly(path, &db, err, CLI_ERR_SIZE) != STORE_OK ||
      store_last_run(db, run, &found, err, CLI_ERR_SIZE) != STORE_OK) {
    store_close(db, NULL, 0);
    return 2;
  }
  store_close(db, NULL, 0);
  if (!found) return cli_fail(err, "%s records no run", path);
  if (run->status != STORE_RUN_FINISHED)
    return cli_fail(err, "the run in %s is %s, not finished: run its sweep again (the same command) first", dir,
                    store_run_status_name(run->status));
  return 0;
}

/* Checks that every shard ran the same study on the same case files with this program's physics; copies
 * the first's study path and cases folder. Returns 0 or 2 with err. */
static int check_shards(const merge_args *a, char *study, char *cases, char *hash, size_t size, char *err) {
  store_run_row *first = calloc(2, sizeof *first), *run = first + 1;
  int rc = first ? shard_run(a->dirs[0], first, err) : cli_fail(err, "out of memory");
  for (size_t i = 1; rc == 0 && i < a->dir_count; i++) {
    if ((rc = shard_run(a->dirs[i], run, err)) != 0) break;
    if (strcmp(run->study_hash, first->study_hash) != 0 || strcmp(run->cases_hash, first->cases_hash) != 0 ||
        run->physics_version != first->physics_version)
      rc = cli_fail(err, "%s ran another study, other case files or another physics version than %s: shards of one "
                    "study only", a->dirs[i], a->dirs[0]);
  }
  if (rc == 0 && first->physics_version != SCENARIO_PHYSICS_VERSION)
    rc = cli_fail(err, "the shards were computed with physics version %d, this program has %d: run them again",
                  first->physics_version, SCENARIO_PHYSICS_VERSION);
  if (rc == 0) {
    snprintf(study, size, "%s", first->study_path);
    snprintf(cases, size, "%s", first->cases_dir);
    snprintf(hash, size, "%s", first->study_hash);
  }
  free(first);
  return rc;
}

/* Loads the cases and the study, refusing a study file that changed since the shards ran. Returns 0 or 2. */
static int load(const merge_args *a, cases_set *set, cases_study *study, const char **path, char *err) {
  static char recorded[4096], cases[4096], hash[256];
  int rc = check_shards(a, recorded, cases, hash, sizeof recorded, err);
  if (rc) return rc;
  *path = a->study ? a->study : recorded;
  if (cases_load_all(a->cases ? a->cases : cases, set, err, CLI_ERR_SIZE) != CASES_OK) return 2;
  if (cases_load_study(*path, set, study, err, CLI_ERR_SIZE) != CASES_OK) return 2;
  store_hash h;
  char hex[STORE_HASH_HEX_SIZE], now[80];
  store_hash_init(&h);
  if (store_hash_add_file(&h, *path) != 0) return cli_fail(err, "cannot read the study %s", *path);
  store_hash_hex(&h, hex);
  snprintf(now, sizeof now, "sha256:%s", hex);
  if (strcmp(now, hash) != 0)
    return cli_fail(err, "the study %s is not the one the shards ran (its SHA-256 differs from their record)", *path);
  return 0;
}

/* "pfmd-explorer merge ..." as typed (words joined), for the run's record. */
static void typed_command(int argc, char **argv, char *out, size_t size) {
  size_t used = (size_t)snprintf(out, size, "pfmd-explorer");
  for (int i = 0; i < argc && used < size; i++) used += (size_t)snprintf(out + used, size - used, " %s", argv[i]);
}

int cmd_merge(int argc, char **argv) {
  merge_args a = {0};
  sweep_options_default(&a.run);
  a.run.progress = 1;
  a.run.program_version = PFMD_VERSION;
  char typed[4096], err[CLI_ERR_SIZE] = "", msg[768];
  typed_command(argc, argv, typed, sizeof typed);
  int rc = collect(argc, argv, &a, err);
  if (rc) {
    if (rc == 2) fprintf(stderr, PROG ": %s\n", err);
    return rc < 0 ? 0 : rc;
  }
  cases_set set = {0};
  cases_study study = {0};
  rc = load(&a, &set, &study, &a.run.study_path, err);
  if (rc) fprintf(stderr, PROG ": %s\n", err);
  a.run.output_dir = a.out;
  a.run.fresh = 1; /* the merged store is derived from the shards': built anew each time */
  a.run.merge_from = a.dirs;
  a.run.merge_count = a.dir_count;
  a.run.cases = &set;
  a.run.command_line = typed;
  sweep_report report;
  if (rc == 0 && (rc = sweep_run(&study, &a.run, &report, msg, sizeof msg)) != 0) fprintf(stderr, PROG ": %s\n", msg);
  if (rc == 0) {
    printf("merged %zu folders: %zu scenarios of %s, none simulated; results in %s/: results.sqlite, results.csv, "
           "permissible_speeds.csv, summary.json", a.dir_count, report.scenarios, study.name, a.out);
    if (report.charts) printf(", report.html and %zu charts in charts/", report.charts);
    printf("\n");
  }
  cases_study_free(&study);
  cases_free(&set);
  return rc;
}
