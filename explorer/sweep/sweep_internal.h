/* explorer/sweep/sweep_internal.h: what sweep.c shares with sweep_mpi.c (not a public header): the state of
 * one study's run, one scenario's simulation, one permissible speed's search, and the steps of a phase that
 * touch the store — so that ranks of an MPI job run exactly the code a single process runs. */
#ifndef EXPLORER_SWEEP_INTERNAL_H
#define EXPLORER_SWEEP_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "explorer/cli/progress.h"
#include "explorer/store/store.h"
#include "explorer/study/sweep_plan.h"
#include "explorer/sweep/sweep.h"
#include "physics/simulate.h"

#define SWEEP_ERR 512

/* One study's run: its plan, its store and what it has done. Rank 0 of an MPI job (and a single process)
 * has all of it; the other ranks use study, opt, plan and threads only. */
typedef struct {
  const cases_study *study;
  const sweep_options *opt;
  sweep_plan plan;
  store *db;
  int threads;
  int failed;            /* set once; workers then stop taking new work */
  char error[SWEEP_ERR];
  size_t computed, rejected, simulations;
  size_t *pending;       /* finished points not yet committed */
  size_t pending_count;
  double last_commit;    /* [s] monotonic time of the last commit */
  int recorded;          /* 1 once the run's plan is in the store: impacts are committed only then */
  int64_t run_id;        /* this run in the store; 0 before it is recorded */
  int finished;          /* 1 once the run is recorded as finished (before its exports and report) */
  progress bar;
  sweep_phase phase;     /* the phase running, SWEEP_PHASE_DONE once all ran */
  size_t chart_total;    /* the charts the charts phase draws */
} sweep_ctx;

/* One permissible speed to find: a combination's method. */
typedef struct {
  size_t comb;
  store_method method;
  double speed;          /* [m/s] NAN: none */
  const char *note;      /* one of sweep_speed_notes, or NULL */
  int solved;            /* 1 once speed and note hold the answer */
} speed_task;

/* The notes a search leaves on a permissible speed (why there is none), NULL-terminated: a rank sends
 * the index of its note, not the text. */
extern const char *const sweep_speed_notes[];

/* 1 when the run is to stop: an error, or a stop request (options.stop). */
int sweep_stop_requested(const sweep_ctx *x);

/* Records the first failure, fmt with one %s for detail (call inside critical(sweep_store) or before the
 * threads start). */
void sweep_set_error(sweep_ctx *x, const char *fmt, const char *detail);

/* Simulates point i of the plan in world w (r: its scratch result) into *row. Returns PHYS_OK, or
 * PHYS_ERR_INVALID when the physics rejects the scenario (row then holds the reason), or another status
 * with msg: a failure of the engine. */
phys_status sweep_simulate_point(const sweep_ctx *x, phys_world *w, phys_result *r, size_t i, store_impact_row *row,
                                 char *msg, size_t msg_size);

/* Takes the impact of point i (rejected: 1 when the physics rejected it): kept in the plan, committed with
 * the next batch (options.commit_interval), counted and shown. Call inside critical(sweep_store). */
void sweep_point_finished(sweep_ctx *x, size_t i, const store_impact_row *row, int rejected);

/* Records the run's plan in the store (the first step of the impacts phase; impacts are committed only
 * after it). Takes critical(sweep_store) itself. */
void sweep_record_plan(sweep_ctx *x);

/* Stores the conversions and writes results.csv into dir (the impacts are all known). Takes
 * critical(sweep_store) itself to record a failure. */
void sweep_store_results(sweep_ctx *x, const char *dir);

/* Finds the permissible speed of task t from the plan's impacts, simulating in world w (r: its scratch);
 * adds the simulations it ran to *simulations. Fills t->speed, t->note, t->solved. */
void sweep_solve_task(const sweep_ctx *x, phys_world *w, phys_result *r, speed_task *t, long *simulations);

/* ---- rank 0 of an MPI job (sweep_mpi_rank0.c) ---- */

/* All the job's worker threads (each rank's, summed): what a run records. */
int sweep_mpi_threads(const sweep_cluster *c);

/* Tells the workers which study the next batches belong to, with its plan's digest (they check theirs). */
void sweep_mpi_begin_study(sweep_cluster *c, const char *name, const sweep_plan *plan);

/* The impacts phase on every rank: as the single process's (the plan recorded meanwhile), points todo[0..n)
 * handed out in batches from one queue. */
void sweep_mpi_grid(sweep_cluster *c, sweep_ctx *x, const size_t *todo, size_t n);

/* The permissible speeds on every rank: the impacts broadcast, tasks[0..m) handed out in batches, the
 * conversions and results.csv written meanwhile. */
void sweep_mpi_speeds(sweep_cluster *c, sweep_ctx *x, speed_task *tasks, size_t m, const char *dir);

#endif
