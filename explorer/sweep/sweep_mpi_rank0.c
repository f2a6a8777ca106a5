/* explorer/sweep/sweep_mpi_rank0.c: rank 0 of a sweep's MPI job — one queue of a phase's items (scenarios,
 * then searches) handed out in batches to the workers and taken one at a time by rank 0's own threads; the
 * replies go into the run as its own results do (sweep_mpi.h). */
#include "explorer/sweep/sweep_mpi_wire.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct dispatch dispatch;

/* One phase's queue and what its items are. */
struct dispatch {
  sweep_cluster *c;
  sweep_ctx *x;
  int work_tag, reply_tag;
  size_t count;          /* items */
  size_t per_thread;     /* most items a batch holds per thread of the worker it goes to */
  uint64_t (*code)(const dispatch *d, size_t position);      /* what a worker is sent for an item */
  void (*local)(dispatch *d, size_t position, phys_world *w, phys_result *r); /* rank 0 runs one */
  void (*take)(dispatch *d, const wire_reply *head, const void *rows);        /* a worker's reply */
  void (*side)(dispatch *d);                                 /* the store's work beside the phase */
  const size_t *todo;    /* grid: the points */
  speed_task *tasks;     /* speeds: the searches */
  const char *dir;       /* speeds: where results.csv goes */
  size_t next;           /* the next item to hand out (critical(sweep_queue)) */
  size_t outstanding;    /* batches sent and not answered */
  MPI_Request *sends;    /* batches being sent, with their buffers */
  uint64_t **buffers;
  size_t send_count, send_cap;
};

void sweep_mpi_begin_study(sweep_cluster *c, const char *name, const sweep_plan *plan) {
  wire_study s;
  memset(&s, 0, sizeof s);
  snprintf(s.name, sizeof s.name, "%s", name);
  wire_plan_digest(plan, s.digest);
  for (int r = 1; r < c->size; r++) wire_send(c, r, WIRE_STUDY, &s, sizeof s);
}

/* Takes up to `most` items off the queue: returns how many, the first at *first. */
static size_t take_items(dispatch *d, size_t most, size_t *first) {
  size_t n;
#pragma omp critical(sweep_queue)
  {
    *first = d->next;
    n = d->count - d->next < most ? d->count - d->next : most;
    d->next += n;
  }
  return n;
}

/* Frees the buffers of the batches sent; with `all`, waits for every send. */
static void reap_sends(dispatch *d, int all) {
  size_t kept = 0;
  for (size_t i = 0; i < d->send_count; i++) {
    int done = 0;
    if (all) MPI_Wait(&d->sends[i], MPI_STATUS_IGNORE), done = 1;
    else MPI_Test(&d->sends[i], &done, MPI_STATUS_IGNORE);
    if (done) free(d->buffers[i]);
    else d->sends[kept] = d->sends[i], d->buffers[kept++] = d->buffers[i];
  }
  d->send_count = kept;
}

/* Sends rank r its next batch: a share of what is left that keeps its threads busy, so that the last
 * batches are small and no rank finishes long after the others. Returns 0 when none is left or the run
 * stops. */
static int send_batch(dispatch *d, int r) {
  if (sweep_stop_requested(d->x)) return 0;
  size_t threads = (size_t)(d->c->threads[r] > 0 ? d->c->threads[r] : 1), first;
  size_t share = (d->count - d->next) / (4 * (size_t)d->c->size);
  size_t most = share < threads ? threads : share > d->per_thread * threads ? d->per_thread * threads : share;
  if (d->send_count == d->send_cap) {
    size_t cap = d->send_cap ? 2 * d->send_cap : 64;
    MPI_Request *s = realloc(d->sends, cap * sizeof *s);
    if (s) d->sends = s;
    uint64_t **b = s ? realloc(d->buffers, cap * sizeof *b) : NULL;
    if (!b) sweep_mpi_abort(d->c, "out of memory");
    d->buffers = b, d->send_cap = cap;
  }
  uint64_t *batch = malloc((most + 1) * sizeof *batch);
  if (!batch) sweep_mpi_abort(d->c, "out of memory");
  size_t n = take_items(d, most, &first);
  if (n == 0) {
    free(batch);
    return 0;
  }
  batch[0] = first;
  for (size_t k = 0; k < n; k++) batch[1 + k] = d->code(d, first + k);
  wire_isend(d->c, r, d->work_tag, batch, (n + 1) * sizeof *batch, &d->sends[d->send_count]);
  d->buffers[d->send_count++] = batch;
  d->outstanding++;
  return 1;
}

/* Takes a worker's reply into the run, and sends that worker its next batch. */
static void receive_reply(dispatch *d, const MPI_Status *st) {
  size_t bytes = 0;
  wire_reply *head = wire_receive(d->c, st, &bytes);
  d->outstanding--;
  if (bytes < sizeof *head) {
    sweep_mpi_abort(d->c, "a worker's reply is cut short");
  }
  head->error[sizeof head->error - 1] = '\0';
  if (head->failed) {
#pragma omp critical(sweep_store)
    sweep_set_error(d->x, "%s", head->error);
  }
  if (head->signal && d->x->opt->stop && !*d->x->opt->stop) *d->x->opt->stop = head->signal;
  d->take(d, head, head + 1);
  free(head);
  send_batch(d, st->MPI_SOURCE);
}

/* Thread 0 (the one that may call MPI): keeps every worker two batches ahead and takes their replies,
 * running items itself while none arrives, until the queue is empty and every batch answered. */
static void coordinate(dispatch *d, phys_world *w, phys_result *r) {
  for (int pass = 0; pass < 2; pass++)
    for (int rank = 1; rank < d->c->size; rank++) send_batch(d, rank);
  if (d->x->threads == 1) d->side(d);
  for (;;) {
    MPI_Status st;
    size_t position;
    reap_sends(d, 0);
    if (d->outstanding && wire_poll(MPI_ANY_SOURCE, d->reply_tag, &st)) receive_reply(d, &st);
    else if (w && !sweep_stop_requested(d->x) && take_items(d, 1, &position)) d->local(d, position, w, r);
    else if (d->outstanding) wire_nap(50);
    else break;
  }
  reap_sends(d, 1);
}

/* Runs a phase's queue on every rank: thread 0 coordinates, the others take items one at a time, thread 1
 * (thread 0 when it is alone) does the side job first. */
static void run_dispatch(dispatch *d) {
  d->x->threads = d->x->threads > 0 ? d->x->threads : 1;
#pragma omp parallel num_threads(d->x->threads)
  {
    char msg[SWEEP_ERR - 64];
    phys_world *w = phys_world_create(msg, sizeof msg);
    phys_result r = {0};
    size_t position;
    if (!w) {
#pragma omp critical(sweep_store)
      sweep_set_error(d->x, "cannot create a physics world: %s", msg);
    }
    if (omp_get_thread_num() == 0) {
      coordinate(d, w, &r);
    } else {
      if (omp_get_thread_num() == 1) d->side(d);
      while (w && !sweep_stop_requested(d->x) && take_items(d, 1, &position)) d->local(d, position, w, &r);
    }
    phys_result_free(&r);
    phys_world_free(w);
  }
  free(d->sends);
  free(d->buffers);
}

/* ---- the impacts ---- */

static uint64_t grid_code(const dispatch *d, size_t position) { return d->todo[position]; }

static void grid_local(dispatch *d, size_t position, phys_world *w, phys_result *r) {
  char msg[SWEEP_ERR - 64];
  store_impact_row row;
  phys_status st = sweep_simulate_point(d->x, w, r, d->todo[position], &row, msg, sizeof msg);
#pragma omp critical(sweep_store)
  {
    if (st != PHYS_OK && st != PHYS_ERR_INVALID) sweep_set_error(d->x, "simulation failed: %s", msg);
    sweep_point_finished(d->x, d->todo[position], &row, st != PHYS_OK);
  }
}

static void grid_take(dispatch *d, const wire_reply *head, const void *data) {
  const wire_impact *rows = data;
#pragma omp critical(sweep_store)
  for (uint64_t k = 0; k < head->count; k++) {
    if (rows[k].position >= d->count) continue;
    store_impact_row row = rows[k].row;
    row.warnings[sizeof row.warnings - 1] = '\0';
    sweep_point_finished(d->x, d->todo[rows[k].position], &row, rows[k].rejected);
  }
}

static void grid_side(dispatch *d) { sweep_record_plan(d->x); }

void sweep_mpi_grid(sweep_cluster *c, sweep_ctx *x, const size_t *todo, size_t n) {
  dispatch d = {.c = c, .x = x, .work_tag = WIRE_GRID, .reply_tag = WIRE_GRID_DONE, .count = n, .per_thread = 16,
                .code = grid_code, .local = grid_local, .take = grid_take, .side = grid_side, .todo = todo};
  run_dispatch(&d);
}

/* ---- the permissible speeds ---- */

static uint64_t task_code(const dispatch *d, size_t position) {
  const speed_task *t = &d->tasks[position];
  return (uint64_t)t->comb * STORE_METHOD_COUNT + (uint64_t)t->method;
}

static void task_local(dispatch *d, size_t position, phys_world *w, phys_result *r) {
  long simulations = 0;
  sweep_solve_task(d->x, w, r, &d->tasks[position], &simulations);
#pragma omp critical(sweep_store)
  {
    d->x->simulations += (size_t)simulations;
    progress_step(&d->x->bar, 1);
  }
}

static void task_take(dispatch *d, const wire_reply *head, const void *data) {
  const wire_speed *rows = data;
  size_t n = 0;
  for (uint64_t k = 0; k < head->count; k++) {
    if (rows[k].position >= d->count) continue;
    speed_task *t = &d->tasks[rows[k].position];
    t->speed = rows[k].speed_m_s;
    t->note = rows[k].note >= 0 && rows[k].note < 3 ? sweep_speed_notes[rows[k].note] : NULL;
    t->solved = rows[k].solved;
    n++;
  }
#pragma omp critical(sweep_store)
  {
    d->x->simulations += (size_t)head->simulations;
    progress_step(&d->x->bar, n);
  }
}

static void task_side(dispatch *d) { sweep_store_results(d->x, d->dir); }

/* Broadcasts what the searches need of the plan's impacts (the workers computed them, rank 0 has them). */
static void share_impacts(sweep_cluster *c, const sweep_plan *p) {
  size_t n = p->point_count_total;
  wire_known *known = malloc((n + 1) * sizeof *known);
  if (!known) sweep_mpi_abort(c, "out of memory");
  for (size_t i = 0; i < n; i++) {
    const store_impact_row *row = &p->points[i].impact;
    known[i] = (wire_known){row->peak_force_N, row->momentum_Ns, row->momentum_triangle_Ns, p->points[i].done};
  }
  for (int r = 1; r < c->size; r++) wire_send(c, r, WIRE_SPEEDS, NULL, 0);
  wire_broadcast(c, known, n * sizeof *known);
  free(known);
}

void sweep_mpi_speeds(sweep_cluster *c, sweep_ctx *x, speed_task *tasks, size_t m, const char *dir) {
  if (m) share_impacts(c, &x->plan); /* none to search (all stored): the workers need nothing */
  dispatch d = {.c = c, .x = x, .work_tag = WIRE_TASKS, .reply_tag = WIRE_TASKS_DONE, .count = m, .per_thread = 2,
                .code = task_code, .local = task_local, .take = task_take, .side = task_side, .tasks = tasks,
                .dir = dir};
  run_dispatch(&d);
}
