/* explorer/sweep/sweep_mpi_worker.c: a worker rank of a sweep's MPI job — builds each study's plan as rank 0
 * does, runs the batches of scenarios and searches rank 0 sends on its threads and sends the results back
 * (sweep_mpi.h). */
#include "explorer/sweep/sweep_mpi_wire.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A worker's state: the study running, its plan, a physics world per thread, its reply in flight. */
typedef struct {
  sweep_cluster *c;
  const cases_study *top;   /* the study with its companions */
  sweep_ctx x;              /* study, opt, plan, threads: what sweep_simulate_point and sweep_solve_task read */
  char broken[384];         /* why this rank cannot take part ("": it can) */
  phys_world **worlds;      /* per thread, created on first use */
  phys_result *results;
  MPI_Request reply;        /* the last reply, MPI_REQUEST_NULL once sent */
  void *reply_data;
} worker;

/* The study called `name`: the top study or one of its companions; NULL when none is. */
static const cases_study *find_study(const cases_study *top, const char *name) {
  if (strcmp(top->name, name) == 0) return top;
  for (size_t i = 0; i < top->companion_count; i++)
    if (strcmp(top->companions[i].name, name) == 0) return &top->companions[i];
  return NULL;
}

/* STUDY: builds the plan of the study rank 0 runs next and checks it is rank 0's. */
static void begin_study(worker *w, const wire_study *s) {
  char msg[SWEEP_ERR - 64], digest[STORE_HASH_HEX_SIZE];
  sweep_plan_free(&w->x.plan);
  w->broken[0] = '\0';
  w->x.study = find_study(w->top, s->name);
  if (!w->x.study) {
    snprintf(w->broken, sizeof w->broken, "rank %d has no study %.200s (not the same study files on every node?)",
             w->c->rank, s->name);
    return;
  }
  if (sweep_plan_build_shard(w->x.study, (size_t)w->x.opt->shard_index, (size_t)w->x.opt->shard_count, &w->x.plan,
                             msg, sizeof msg) != 0) {
    snprintf(w->broken, sizeof w->broken, "rank %d: %.300s", w->c->rank, msg);
    return;
  }
  wire_plan_digest(&w->x.plan, digest);
  if (strcmp(digest, s->digest) != 0)
    snprintf(w->broken, sizeof w->broken, "rank %d built another plan of study %.100s than rank 0 (not the same "
             "study or case files on every node?)", w->c->rank, s->name);
}

/* The world of the calling thread, created on first use; NULL when it cannot be. */
static phys_world *thread_world(worker *w) {
  int t = omp_get_thread_num();
  if (!w->worlds[t]) w->worlds[t] = phys_world_create(NULL, 0);
  return w->worlds[t];
}

/* Sends a reply (head and rows, which it takes over) once the previous one has gone. */
static void send_reply(worker *w, int tag, wire_reply *head, size_t row_size) {
  MPI_Wait(&w->reply, MPI_STATUS_IGNORE);
  free(w->reply_data);
  if (w->x.opt->stop && *w->x.opt->stop) head->signal = (int32_t)*w->x.opt->stop;
  if (w->broken[0] && !head->failed) head->failed = 1, snprintf(head->error, sizeof head->error, "%s", w->broken);
  w->reply_data = head;
  wire_isend(w->c, 0, tag, head, sizeof *head + (size_t)head->count * row_size, &w->reply);
}

/* GRID: simulates the batch's points; a stop request leaves the rest out of the reply. */
static void run_grid_batch(worker *w, const uint64_t *batch, size_t n) {
  wire_reply *head = calloc(1, sizeof *head + n * sizeof(wire_impact));
  if (!head) sweep_mpi_abort(w->c, "out of memory");
  wire_impact *rows = (wire_impact *)(head + 1);
  char *computed = calloc(n + 1, 1);
  if (!computed) sweep_mpi_abort(w->c, "out of memory");
#pragma omp parallel for schedule(dynamic, 1) num_threads(w->x.threads)
  for (long k = 0; k < (long)n; k++) {
    phys_world *world = w->broken[0] || head->failed || (w->x.opt->stop && *w->x.opt->stop) ? NULL : thread_world(w);
    if (!world || batch[1 + k] >= w->x.plan.point_count_total) continue;
    char msg[SWEEP_ERR - 64];
    phys_status st = sweep_simulate_point(&w->x, world, &w->results[omp_get_thread_num()], (size_t)batch[1 + k],
                                          &rows[k].row, msg, sizeof msg);
    rows[k].position = batch[0] + (uint64_t)k;
    rows[k].rejected = st != PHYS_OK;
    computed[k] = st == PHYS_OK || st == PHYS_ERR_INVALID;
#pragma omp critical(sweep_worker)
    if (!computed[k] && !head->failed)
      head->failed = 1, snprintf(head->error, sizeof head->error, "rank %d: simulation failed: %.300s", w->c->rank, msg);
  }
  for (size_t k = 0; k < n; k++)
    if (computed[k]) rows[head->count++] = rows[k];
  head->simulations = head->count;
  free(computed);
  send_reply(w, WIRE_GRID_DONE, head, sizeof(wire_impact));
}

/* TASKS: finds the batch's permissible speeds. */
static void run_task_batch(worker *w, const uint64_t *batch, size_t n) {
  wire_reply *head = calloc(1, sizeof *head + n * sizeof(wire_speed));
  if (!head) sweep_mpi_abort(w->c, "out of memory");
  wire_speed *rows = (wire_speed *)(head + 1);
  long simulations = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(w->x.threads) reduction(+ : simulations)
  for (long k = 0; k < (long)n; k++) {
    rows[k].solved = 0;
    phys_world *world = w->broken[0] || (w->x.opt->stop && *w->x.opt->stop) ? NULL : thread_world(w);
    size_t comb = (size_t)(batch[1 + k] / STORE_METHOD_COUNT);
    if (!world || comb >= w->x.plan.comb_count) continue;
    speed_task t = {comb, (store_method)(batch[1 + k] % STORE_METHOD_COUNT), NAN, NULL, 0};
    sweep_solve_task(&w->x, world, &w->results[omp_get_thread_num()], &t, &simulations);
    int note = -1;
    for (int i = 0; t.note && sweep_speed_notes[i]; i++)
      if (t.note == sweep_speed_notes[i]) note = i;
    rows[k] = (wire_speed){batch[0] + (uint64_t)k, t.speed, note, t.solved};
  }
  for (size_t k = 0; k < n; k++)
    if (rows[k].solved) rows[head->count++] = rows[k];
  head->simulations = (uint64_t)simulations;
  send_reply(w, WIRE_TASKS_DONE, head, sizeof(wire_speed));
}

/* SPEEDS: takes the impacts rank 0 broadcasts into the plan. */
static void take_impacts(worker *w) {
  size_t n = w->x.plan.point_count_total;
  wire_known *known = malloc((n + 1) * sizeof *known);
  if (!known) sweep_mpi_abort(w->c, "out of memory");
  wire_broadcast(w->c, known, n * sizeof *known);
  for (size_t i = 0; i < n; i++) {
    sweep_point *pt = &w->x.plan.points[i];
    pt->impact.peak_force_N = known[i].peak_force_N;
    pt->impact.momentum_Ns = known[i].momentum_Ns;
    pt->impact.momentum_triangle_Ns = known[i].momentum_triangle_Ns;
    pt->done = known[i].done != 0;
  }
  free(known);
}

/* Handles one message from rank 0; returns 1 once it was END (status in *status). */
static int handle(worker *w, const MPI_Status *st, int *status) {
  size_t bytes = 0;
  void *data = wire_receive(w->c, st, &bytes);
  int end = st->MPI_TAG == WIRE_END;
  size_t items = bytes >= sizeof(uint64_t) ? bytes / sizeof(uint64_t) - 1 : 0;
  /* rank 0's own status: mpirun reports the first non-zero status of any rank, and a worker may end first */
  if (end && bytes >= sizeof(int32_t)) *status = *(int32_t *)data;
  else if (st->MPI_TAG == WIRE_STUDY && bytes == sizeof(wire_study)) begin_study(w, data);
  else if (st->MPI_TAG == WIRE_GRID) run_grid_batch(w, data, items);
  else if (st->MPI_TAG == WIRE_TASKS) run_task_batch(w, data, items);
  else if (st->MPI_TAG == WIRE_SPEEDS) take_impacts(w);
  free(data);
  return end;
}

int sweep_mpi_serve(sweep_cluster *c, const cases_study *study, const sweep_options *o) {
  int threads = o->threads > 0 ? o->threads : omp_get_num_procs();
  worker w = {.c = c, .top = study, .x = {.study = study, .opt = o, .threads = threads}, .reply = MPI_REQUEST_NULL};
  w.worlds = calloc((size_t)threads, sizeof *w.worlds);
  w.results = calloc((size_t)threads, sizeof *w.results);
  if (!w.worlds || !w.results) sweep_mpi_abort(c, "out of memory");
  int status = 1;
  MPI_Status st;
  do wire_wait(0, MPI_ANY_TAG, &st);
  while (!handle(&w, &st, &status));
  MPI_Wait(&w.reply, MPI_STATUS_IGNORE);
  free(w.reply_data);
  for (int t = 0; t < threads; t++) phys_result_free(&w.results[t]), phys_world_free(w.worlds[t]);
  free(w.worlds);
  free(w.results);
  sweep_plan_free(&w.x.plan);
  return status;
}
