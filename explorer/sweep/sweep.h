/* explorer/sweep/sweep.h: the main job — every fixed and free impact of a study, their conversions and the
 * permissible speeds, kept in a resumable results store.
 *
 * Data flow (design.md §2): study → combinations × speeds (scenarios) → physics per scenario (OpenMP,
 * one Bullet world per thread) → results store, one transaction per finished scenario → conversions of
 * each free scenario from the fixed one at the same speed → permissible speed per configuration and
 * method by root finding on simulated forces → exports (results.csv, permissible_speeds.csv,
 * summary.json, charts/, report.html). Every number depends only on its scenario, so 1 and N threads give the same results.
 */
#ifndef EXPLORER_SWEEP_H
#define EXPLORER_SWEEP_H

#include <signal.h>
#include <stddef.h>

#include "explorer/study/cases.h"

/* The MPI job a sweep hands its work out to (explorer/sweep/sweep_mpi.h). */
typedef struct sweep_cluster sweep_cluster;

/* How to run a sweep. Fill with sweep_options_default(). */
typedef struct {
  int threads;                      /* worker threads; 0: all cores                                  */
  int fresh;                        /* 1: discard stored results and start over                      */
  int progress;                     /* 1: show each phase's progress on stderr (cli/progress.h)      */
  int no_charts;                    /* 1: skip the charts and report.html                             */
  int chart_formats;                /* CHARTS_PNG and/or CHARTS_SVG (explorer/report/charts.h); 0: SVG  */
  double commit_interval;           /* [s] finished scenarios are committed at least this often; a kill -9
                                       loses at most those of the last interval and those in flight     */
  const char *output_dir;           /* where results go; NULL: the study's output option             */
  const char *study_path;           /* the study file (for the run's metadata and hash)             */
  const char *program_version;
  const char *command_line;         /* the command as typed, for the run's record; NULL: none       */
  const cases_set *cases;           /* the set the study was loaded against: its folder and the hash of
                                       its case files go into the run's record; NULL: not recorded     */
  volatile sig_atomic_t *stop;      /* set (e.g. by SIGINT) to stop every phase within moments, after storing
                                       what has finished: no new scenario, speed or chart is started; may
                                       be NULL. Under MPI a rank that stopped sets rank 0's to its signal */
  sweep_cluster *cluster;           /* rank 0 of an MPI job: scenarios and searches go to every rank
                                       (sweep_mpi.h); NULL: this process alone                          */
  int shard_index, shard_count;     /* run only shard shard_index (0-based) of shard_count: whole set-ups
                                       (sweep_plan_build_shard); shard_count 0 or 1: the whole study    */
  const char *const *merge_from;    /* merge: the output folders (shards) whose stores are copied into a
                                       fresh store first, each companion's from its subfolder; then
                                       nothing is simulated: a scenario or speed none of them holds fails
                                       the run. NULL: a sweep                                             */
  size_t merge_count;
} sweep_options;

/* The phases of a study's run, in their order. */
typedef enum {
  SWEEP_PHASE_IMPACTS,  /* simulating the scenarios (and storing their conversions) */
  SWEEP_PHASE_SPEEDS,   /* finding the permissible speeds */
  SWEEP_PHASE_EXPORTS,  /* writing results.csv, permissible_speeds.csv and summary.json */
  SWEEP_PHASE_CHARTS,   /* drawing the charts and writing report.html */
  SWEEP_PHASE_DONE      /* all of it */
} sweep_phase;

/* Where a stop request cut a sweep short: the study (or companion) it was running and what of it is done. */
typedef struct {
  const char *study;    /* its name (points into the study); NULL when the sweep was not stopped */
  sweep_phase phase;    /* the phase it stopped in */
  size_t scenarios;     /* its scenarios */
  size_t stored;        /* of them in its store */
  size_t charts;        /* its charts this run drew */
  size_t chart_total;   /* of those it draws (0 before the charts phase) */
} sweep_stop;

/* What a sweep did. */
typedef struct {
  size_t scenarios;      /* in the study */
  size_t computed;       /* simulated by this run */
  size_t resumed;        /* found in the store */
  size_t rejected;       /* simulated now but rejected by the physics checks (stored with the reason) */
  size_t simulations;    /* all simulations, the root finding's included */
  size_t charts;         /* PNG charts written into the study's own charts/ */
  size_t companion_charts; /* PNG charts written into its companions' folders */
  int interrupted;       /* 1: stopped by *stop before the end (run recorded as interrupted) */
  sweep_stop stopped;    /* with interrupted: where */
  double seconds;        /* wall time */
  char output_dir[1024];
} sweep_report;

/* Fills *options with the defaults: all cores, resume, no progress bar, the study's output folder,
 * commits every 20 ms. */
void sweep_options_default(sweep_options *options);

/* Runs `study` (its cases set must outlive the call): first each of its companions into OUTPUT/NAME,
 * then the study itself, whose report shows their results; the report adds up all runs. The folders are
 * locked first (results.lock, explorer/study/layout.h): while another sweep holds one, this one stops at
 * once. Each run then removes the temporary files a killed run left in its folder and charts/
 * (io/outfile.h). Returns 0 on success (check report->interrupted: a stop request cut it short, the store
 * records the run as interrupted) or 1 on a runtime failure (a folder in use, store, files, engine) with one
 * line in msg. report may be NULL. */
int sweep_run(const cases_study *study, const sweep_options *options, sweep_report *report, char *msg,
              size_t msg_size);

/* Draws the charts and report.html of `study` (and its companions, in dir/NAME) again from the stores
 * without simulating (what a store lacks is left out). Sets *charts to the number in dir/charts/ and
 * *companion_charts to those in the companions' folders (either may be NULL); chart_formats as in
 * sweep_options. Returns 0, or 1 with one line in msg. */
int sweep_redraw(const cases_study *study, const char *dir, int threads, int chart_formats, size_t *charts,
                 size_t *companion_charts, char *msg, size_t size);

#endif
