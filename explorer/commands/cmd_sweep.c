/* explorer/commands/cmd_sweep.c: `pfmd-explorer sweep`, the main job: a whole study with a resumable results
 * store. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/version.h"
#include "explorer/cli/cli.h"
#include "explorer/cli/progress.h"
#include "explorer/study/cases.h"
#include "explorer/commands/commands.h"
#include "explorer/io/outfile.h"
#include "explorer/report/published.h"
#include "explorer/store/method.h"
#include "explorer/store/store.h"
#include "explorer/study/layout.h"
#include "explorer/study/sweep_plan.h"
#include "explorer/report/charts.h"
#include "explorer/sweep/sweep.h"
#include "explorer/sweep/sweep_mpi.h"
#include "physics/model.h"

#define PROG "pfmd-explorer sweep"
#define DEFAULT_STUDY "seed_test_plan"

/* The signal that asked the sweep to stop (SIGINT, SIGTERM); 0: none. */
static volatile sig_atomic_t stop_flag = 0;

/* What a second SIGINT or SIGTERM does: end the process at once. Filled before the handler is set. */
static struct sigaction default_action;

/* First SIGINT (Ctrl-C) or SIGTERM: every phase stops within moments after storing what has finished; a
 * second one ends the process at once. Only async-signal-safe calls. */
static void on_stop_signal(int sig) {
  stop_flag = sig;
  sigaction(SIGINT, &default_action, NULL);
  sigaction(SIGTERM, &default_action, NULL);
}

/* Sets the handler of SIGINT and SIGTERM, keeping the previous ones in previous[2]. */
static void catch_stop_signals(struct sigaction previous[2]) {
  struct sigaction act;
  memset(&act, 0, sizeof act);
  memset(&default_action, 0, sizeof default_action);
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  act.sa_handler = on_stop_signal;
  sigemptyset(&act.sa_mask);
  act.sa_flags = SA_RESTART; /* a write or fsync under way goes on instead of failing with EINTR */
  stop_flag = 0;
  sigaction(SIGINT, &act, &previous[0]);
  sigaction(SIGTERM, &act, &previous[1]);
}

static void print_help(void) {
  printf("Usage: " PROG " [STUDY] [--threads N] [--output DIR] [--fresh] [--quiet] [--no-charts] [--cases DIR]\n"
         "                           [--max-scenarios N] [--chart-format png|svg|both] [--shard K/N]\n"
         "       mpirun -np RANKS " PROG " [STUDY] [options]\n"
         "Runs every fixed and free impact of a study in Bullet, converts each fixed result into the free\n"
         "force (seed Eq. 2.1), and finds per configuration the permissible speed of each method: fixed,\n"
         "free, converted (p), converted_triangle (p_app) and iso_annex_a.\n\n"
         "  STUDY           a study file, or the name of one in cases/studies (default " DEFAULT_STUDY ",\n"
         "                  the seed's test plan)\n"
         "  --threads N     worker threads (default: all cores); results do not depend on it\n"
         "  --output DIR    where results go (default: the study's output option)\n"
         "  --fresh         discard stored results and start over (default: continue where it stopped);\n"
         "                  also replaces a damaged store, or one of an older pfmd-explorer\n"
         "  --quiet         no progress (default: a bar on a terminal, else a line every %.0f s on stderr)\n"
         "  --no-charts     skip the charts and report.html (numbers and exports only)\n"
         "  --chart-format F  svg, png or both (default svg): each chart of charts/ as an SVG drawing\n"
         "                  (sharp at any size, text as text) and/or a PNG raster, from one drawing;\n"
         "                  PNGs later without simulating: chart RESULTS.sqlite --chart-format png\n"
         "  --cases DIR     the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
         "  --max-scenarios N  run a study of up to N scenarios, its companions' included (default %zu);\n"
         "                  a bigger one is refused with its estimated time, memory and disk\n"
         "  --shard K/N     run only part K of N of the study (whole set-ups: a fixed configuration with its\n"
         "                  free ones), e.g. one task of an array job each; 'pfmd-explorer merge' combines\n"
         "                  the N output folders into the study's results\n\n"
         "Under mpirun (Open MPI) every rank runs the same command: rank 0 hands the scenarios and the\n"
         "permissible-speed searches out to the others and alone writes the store, the exports and the\n"
         "report; results are the same for any number of ranks and threads (--threads is per rank).\n\n"
         "Writes DIR/results.sqlite (every scenario, impact, conversion and speed; read it with\n"
         "'sqlite3'), results.csv, permissible_speeds.csv, summary.json, charts/ and report.html; a study\n"
         "with `uncertainty:` also uncertainty.csv and p_conservative_map.csv (and sobol.csv with `sobol:\n"
         "true`; README). A rerun reuses exactly the stored results whose parameters (study options and\n"
         "case-file values, resolved) are unchanged and simulates the rest; the exports and the report hold\n"
         "the current study only. One sweep per output folder: a second one stops at once (results.lock\n"
         "names the process). Ctrl-C (SIGINT) or SIGTERM stops any phase within a second after storing what\n"
         "has finished, says what is stored and records the run as interrupted; run the same command again\n"
         "to continue (a second signal ends it at once).\n"
         "Exit status: 0 done, 130 stopped by SIGINT, 143 by SIGTERM, 1 runtime failure (also: the folder in\n"
         "use, a damaged store), 2 bad input.\n",
         PROGRESS_LINE_INTERVAL, SWEEP_PLAN_DEFAULT_MAX_SCENARIOS);
}

typedef struct {
  const char *study;
  const char *cases_dir;
  size_t max_scenarios;
  sweep_options run;
} sweep_args;

/* "K/N" with 1 <= K <= N <= 1 000 000 into the options' 0-based shard index and count. */
static int parse_shard(const char *text, sweep_options *o, char *err) {
  char *slash, *end;
  long k = strtol(text, &slash, 10), n = *slash == '/' ? strtol(slash + 1, &end, 10) : 0;
  if (slash == text || *slash != '/' || end == slash + 1 || *end || k < 1 || n < k || n > 1000000)
    return cli_usage(err, "shard", "expected K/N with 1 <= K <= N (part K of N), not '%s'", text);
  o->shard_index = (int)(k - 1);
  o->shard_count = (int)n;
  return 0;
}

static int parse_threads(const char *text, int *out, char *err) {
  char *end;
  long n = strtol(text, &end, 10);
  if (end == text || *end || n < 1 || n > 1024)
    return cli_usage(err, "threads", "expected a whole number from 1 to 1024, not '%s'", text);
  *out = (int)n;
  return 0;
}

static int parse_max_scenarios(const char *text, size_t *out, char *err) {
  char *end;
  errno = 0;
  unsigned long long n = strtoull(text, &end, 10);
  if (end == text || *end || errno || n < 1 || text[0] == '-' || n > (unsigned long long)SIZE_MAX)
    return cli_usage(err, "max-scenarios", "expected a whole number of at least 1, not '%s'", text);
  *out = (size_t)n;
  return 0;
}

/* Returns 0, 2 (bad usage, with err) or -1 (help shown). */
static int collect(int argc, char **argv, sweep_args *a, char *err) {
  enum { O_THREADS = 256, O_OUTPUT, O_FRESH, O_QUIET, O_NO_CHARTS, O_CASES, O_MAX_SCENARIOS, O_CHART_FORMAT, O_SHARD,
         O_HELP };
  static const struct option options[] = {
      {"threads", required_argument, NULL, O_THREADS}, {"output", required_argument, NULL, O_OUTPUT},
      {"fresh", no_argument, NULL, O_FRESH},           {"quiet", no_argument, NULL, O_QUIET},
      {"no-charts", no_argument, NULL, O_NO_CHARTS},
      {"cases", required_argument, NULL, O_CASES},     {"help", no_argument, NULL, O_HELP},
      {"max-scenarios", required_argument, NULL, O_MAX_SCENARIOS},
      {"chart-format", required_argument, NULL, O_CHART_FORMAT},
      {"shard", required_argument, NULL, O_SHARD},
      {NULL, 0, NULL, 0}};
  opterr = 0;
  optind = 1;
  int code;
  while ((code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    switch (code) {
      case O_THREADS: if (parse_threads(optarg, &a->run.threads, err)) return 2; break;
      case O_OUTPUT: a->run.output_dir = optarg; break;
      case O_FRESH: a->run.fresh = 1; break;
      case O_QUIET: a->run.progress = 0; break;
      case O_NO_CHARTS: a->run.no_charts = 1; break;
      case O_CASES: a->cases_dir = optarg; break;
      case O_MAX_SCENARIOS: if (parse_max_scenarios(optarg, &a->max_scenarios, err)) return 2; break;
      case O_CHART_FORMAT:
        if (charts_format_parse(optarg, &a->run.chart_formats) != 0)
          return cli_usage(err, "chart-format", "expected png, svg or both, not '%s'", optarg);
        break;
      case O_SHARD: if (parse_shard(optarg, &a->run, err)) return 2; break;
      case O_HELP: print_help(); return -1;
      case ':': return cli_fail(err, "%s: missing value", argv[optind - 1]);
      default: return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", argv[optind - 1]);
    }
  }
  if (optind + 1 < argc) return cli_fail(err, "one study at a time (got '%s' and '%s')", argv[optind], argv[optind + 1]);
  if (optind < argc) a->study = argv[optind];
  return 0;
}

/* Loads the study: a file when one exists at that path, else a study of cases/studies by name. Returns 0,
 * or 2 with err. */
static int load_study(const cases_set *set, const char *name, cases_study *study, const char **path, char *err) {
  struct stat st;
  const cases_study *known = NULL;
  if (stat(name, &st) == 0) *path = name;
  else if ((known = cases_find_study(set, name))) *path = known->path;
  else return cli_fail(err, "no study file '%s' and no study of that name in %s/studies", name, set->dir);
  return cases_load_study(*path, set, study, err, CLI_ERR_SIZE) == CASES_OK ? 0 : 2;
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
           "or in proportion where the model is linear in speed (extrapolated = yes)\n", above);
}

/* Says which payloads robots.yaml does not pin (their masses computed from the kinematics) and which exceed
 * the robot's rated payload, one line per campaign; summary.json's computed_payloads has each. */
static void print_computed_payloads(const cases_study *study) {
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    size_t computed = 0, above = 0;
    double heaviest = 0;
    for (size_t i = 0; i < cp->payload_count; i++) {
      if (!cp->payloads[i]->from_kinematics) continue;
      computed++;
      above += cp->payloads[i]->above_rated;
      if (cp->payloads[i]->mass > heaviest) heaviest = cp->payloads[i]->mass;
    }
    const cases_payload_model *m = &cp->robot->payload_model;
    if (computed)
      printf("note: %zu payloads of %s are not pinned in robots.yaml: m_L and m_D from its kinematics (Khatib at "
             "its joint configuration, rotor inertias x %g), c_T %g N/mm, from its payload_model (summary.json "
             "computed_payloads)\n", computed, cp->robot->name, m->rotor_inertia_factor, m->joint_stiffness / 1e3);
    if (above)
      printf("warning: %zu computed payloads of %s exceed its rated payload of %g kg (up to %g kg, %.0f %%): the "
             "robot is not rated for them (above_rated_payload in summary.json)\n", above, cp->robot->name,
             cp->robot->rated_payload, heaviest, 100.0 * heaviest / cp->robot->rated_payload);
  }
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
  const char *caveat = phys_drive_caveat(study->options.drive);
  if (caveat) printf("caveat: %s (summary.json: model_caveat)\n", caveat);
  print_computed_payloads(study);
  if (db) print_comparison(study, db, r->output_dir);
  store_close(db, NULL, 0);
  printf("results in %s/: results.sqlite, results.csv, permissible_speeds.csv, summary.json", r->output_dir);
  if (study->uncertainty)
    printf(", uncertainty.csv%s, p_conservative_map.csv", study->uncertainty->sobol ? ", sobol.csv" : "");
  if (r->charts) printf(", report.html and %zu charts in charts/", r->charts);
  for (size_t i = 0; i < study->companion_count; i++)
    printf("%s %s/", i ? "," : "; companion studies in", study->companions[i].name);
  if (r->companion_charts) printf(" (with %zu charts of their own)", r->companion_charts);
  printf("\n");
}

/* "45 s", "12 min", "3.4 h" or "2.1 days" for a duration of s seconds, into buf. */
static const char *duration_text(double s, char *buf, size_t size) {
  if (s < 90) snprintf(buf, size, "%.0f s", s);
  else if (s < 5400) snprintf(buf, size, "%.0f min", s / 60);
  else if (s < 172800) snprintf(buf, size, "%.1f h", s / 3600);
  else snprintf(buf, size, "%.1f days", s / 86400);
  return buf;
}

/* "450 MB" or "9.3 GB" for b bytes, into buf. */
static const char *bytes_text(double b, char *buf, size_t size) {
  if (b < 1e9) snprintf(buf, size, "%.0f MB", b / 1e6);
  else snprintf(buf, size, "%.1f GB", b / 1e9);
  return buf;
}

/* Refuses a study above the scenario limit with its estimated cost. Returns 0, or 2 with a message printed. */
static int check_size(const cases_study *study, size_t limit, int threads) {
  sweep_plan_estimate e;
  sweep_plan_estimate_study(study, &e);
  if (e.scenarios <= limit) return 0;
  long cores = threads > 0 ? threads : sysconf(_SC_NPROCESSORS_ONLN);
  if (cores < 1) cores = 1;
  char one[32], all[32], memory[32], disk[32];
  fprintf(stderr, PROG ": study %s has %zu scenarios%s, more than the limit of %zu: it would take roughly %s of one "
          "core (%s on %ld threads), %s of memory and %s of disk; check its speeds and lists, or raise the "
          "limit with --max-scenarios %zu\n", study->name, e.scenarios,
          study->companion_count ? " with its companions" : "", limit, duration_text(e.core_seconds, one, sizeof one),
          duration_text(e.core_seconds / (double)cores, all, sizeof all), cores,
          bytes_text(e.memory_bytes, memory, sizeof memory), bytes_text(e.disk_bytes, disk, sizeof disk), e.scenarios);
  return 2;
}

/* One line on stderr: which signal stopped the sweep, in which phase of which study, and what is stored. */
static void print_interrupted(const cases_study *study, const sweep_report *r, int sig) {
  const sweep_stop *t = &r->stopped;
  const char *name = t->study ? t->study : study->name;
  fprintf(stderr, PROG ": interrupted by %s ", sig == SIGTERM ? "SIGTERM" : "SIGINT");
  switch (t->phase) {
    case SWEEP_PHASE_IMPACTS:
      fprintf(stderr, "while simulating the impacts of %s: %zu of its %zu scenarios are stored", name, t->stored,
              t->scenarios);
      break;
    case SWEEP_PHASE_SPEEDS:
      fprintf(stderr, "while finding the permissible speeds of %s: its %zu scenarios are stored, of its "
              "permissible speeds those found", name, t->scenarios);
      break;
    case SWEEP_PHASE_EXPORTS:
      fprintf(stderr, "while writing the exports of %s: its %zu scenarios and their permissible speeds are stored",
              name, t->scenarios);
      break;
    default:
      fprintf(stderr, "while drawing the charts of %s: its %zu scenarios and their permissible speeds are stored, "
              "%zu of its %zu charts drawn, its report.html not written", name, t->scenarios, t->charts,
              t->chart_total);
  }
  if (strcmp(name, study->name) != 0) fprintf(stderr, "; %s has not started", study->name);
  fprintf(stderr, "; the run is recorded as interrupted; run the same command again to continue\n");
}

/* Under mpirun: the ranks and what rank 0 sent and received, per scenario (what a cluster's network
 * carries; tests/bench/bench_mpi.sh reads this line). */
static void print_traffic(const sweep_cluster *cluster, const sweep_report *r) {
  uint64_t bytes = 0, messages = 0;
  sweep_mpi_traffic(cluster, &bytes, &messages);
  double n = r->scenarios ? (double)r->scenarios : 1.0;
  printf("cluster: %d ranks; rank 0 sent and received %llu bytes in %llu messages (%.0f bytes, %.2f messages "
         "per scenario)\n", sweep_mpi_size(cluster), (unsigned long long)bytes, (unsigned long long)messages,
         (double)bytes / n, (double)messages / n);
}

/* Runs the loaded study with SIGINT and SIGTERM caught; prints the outcome. Returns the exit status. On a
 * worker rank of an MPI job: runs what rank 0 hands out, silently. */
static int run_study(const cases_study *study, sweep_args *a, sweep_cluster *cluster) {
  struct sigaction previous[2];
  char msg[768];
  sweep_report report;
  a->run.stop = &stop_flag;
  catch_stop_signals(previous);
  int rc;
  if (sweep_mpi_rank(cluster) > 0) {
    rc = sweep_mpi_serve(cluster, study, &a->run);
  } else {
    a->run.cluster = sweep_mpi_size(cluster) > 1 ? cluster : NULL;
    rc = sweep_run(study, &a->run, &report, msg, sizeof msg);
  }
  sigaction(SIGINT, &previous[0], NULL);
  sigaction(SIGTERM, &previous[1], NULL);
  if (sweep_mpi_rank(cluster) > 0) return rc;
  if (rc) {
    fprintf(stderr, PROG ": %s\n", msg);
  } else if (report.interrupted) {
    print_interrupted(study, &report, stop_flag ? stop_flag : SIGINT);
    rc = 128 + (stop_flag ? stop_flag : SIGINT);
  } else {
    print_summary(study, &report);
    if (a->run.cluster) print_traffic(cluster, &report);
  }
  if (a->run.cluster) sweep_mpi_release(cluster, rc);
  return rc;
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

/* Loads the cases and the study and runs it (on this rank of `cluster`, NULL without MPI). Returns the exit
 * status. */
static int load_and_run(sweep_args *a, sweep_cluster *cluster) {
  char msg[CLI_ERR_SIZE] = "";
  cases_set set = {0};
  cases_study study = {0};
  int rc = 0;
  if (cases_load_all(cases_dir(a->cases_dir), &set, msg, sizeof msg) != CASES_OK) {
    fprintf(stderr, PROG ": cases: %s\n", msg);
    rc = 2;
  } else if ((rc = load_study(&set, a->study, &study, &a->run.study_path, msg)) != 0) {
    fprintf(stderr, PROG ": %s\n", msg);
  }
  a->run.cases = &set;
  if (rc == 0) rc = check_size(&study, a->max_scenarios, a->run.threads);
  /* a node that cannot load what rank 0 loaded fails the job, with its message, before anything runs */
  if (sweep_mpi_size(cluster) > 1) {
    int mine = rc;
    rc = sweep_mpi_agree(cluster, rc, a->run.threads, msg, sizeof msg);
    if (rc && !mine && sweep_mpi_rank(cluster) == 0) fprintf(stderr, PROG ": %s\n", msg);
  }
  if (rc == 0) rc = run_study(&study, a, cluster);
  cases_study_free(&study);
  cases_free(&set);
  return rc;
}

int cmd_sweep(int argc, char **argv) {
  sweep_args a = {.study = DEFAULT_STUDY, .max_scenarios = SWEEP_PLAN_DEFAULT_MAX_SCENARIOS};
  sweep_options_default(&a.run);
  a.run.progress = 1;
  a.run.program_version = PFMD_VERSION;
  char typed[4096];
  command_line(argc, argv, typed, sizeof typed); /* before getopt reorders argv */
  a.run.command_line = typed;
  char msg[CLI_ERR_SIZE] = "";
  sweep_cluster *cluster = NULL; /* only under mpirun */
  if (sweep_mpi_start(&cluster, msg, sizeof msg) != 0) {
    fprintf(stderr, PROG ": %s\n", msg);
    return 1;
  }
  int rc = collect(argc, argv, &a, msg);
  if (rc == 2) fprintf(stderr, PROG ": %s\n", msg);
  if (rc == 0) rc = load_and_run(&a, cluster);
  sweep_mpi_finish(cluster);
  return rc < 0 ? 0 : rc;
}
