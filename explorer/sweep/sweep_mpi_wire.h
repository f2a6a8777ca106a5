/* explorer/sweep/sweep_mpi_wire.h: the messages between the ranks of a sweep's MPI job (internal to
 * sweep_mpi*.c).
 *
 * Rank 0 → worker: STUDY (name and plan digest), GRID and TASKS (a batch: the position of its first item in
 * rank 0's list, then one uint64 code per item: a point's index, or comb × STORE_METHOD_COUNT + method),
 * SPEEDS (then a broadcast of the plan's impacts), END (an int exit status). Worker → rank 0: GRID_DONE
 * and TASKS_DONE (a wire_reply, then one row per item computed). Rows are sent as bytes: the ranks of a
 * job run the same program on the same kind of machine (homogeneous cluster).
 */
#ifndef EXPLORER_SWEEP_MPI_WIRE_H
#define EXPLORER_SWEEP_MPI_WIRE_H

#include <mpi.h>
#include <stddef.h>
#include <stdint.h>

#include "explorer/store/hash.h"
#include "explorer/sweep/sweep_internal.h"
#include "explorer/sweep/sweep_mpi.h"

enum { WIRE_STUDY = 1, WIRE_GRID, WIRE_GRID_DONE, WIRE_SPEEDS, WIRE_TASKS, WIRE_TASKS_DONE, WIRE_END };

#define WIRE_NAME_SIZE 256

struct sweep_cluster {
  int rank, size;
  int *threads;          /* per rank (rank 0 after sweep_mpi_agree) */
  int stderr_fd;         /* this rank's stderr before it went to /dev/null (ranks other than 0) */
  uint64_t bytes, messages;
};

/* STUDY: which study (or companion) the next batches belong to, and the digest of its plan. */
typedef struct {
  char name[WIRE_NAME_SIZE];
  char digest[STORE_HASH_HEX_SIZE];
} wire_study;

/* The head of a worker's reply. */
typedef struct {
  int32_t failed;        /* 1: error holds why (the job fails) */
  int32_t signal;        /* the signal that stopped the worker, 0: none (the job stops) */
  uint64_t simulations;  /* run for this batch */
  uint64_t count;        /* rows that follow */
  char error[384];
} wire_reply;

/* A row of GRID_DONE: the impact of the item at `position` of rank 0's list. */
typedef struct {
  uint64_t position;
  int32_t rejected;
  int32_t unused;
  store_impact_row row;
} wire_impact;

/* A row of TASKS_DONE: the permissible speed of the item at `position`. */
typedef struct {
  uint64_t position;
  double speed_m_s;      /* NAN: none */
  int32_t note;          /* index into sweep_speed_notes, -1: none */
  int32_t solved;
} wire_speed;

/* What the searches need of an impact (sweep_plan_force, sweep_plan_conversion), broadcast before them. */
typedef struct {
  double peak_force_N, momentum_Ns, momentum_triangle_Ns, done;
} wire_known;

/* Sends bytes to rank `to` (blocking until the buffer may be reused), counted. */
void wire_send(sweep_cluster *c, int to, int tag, const void *data, size_t bytes);

/* Starts sending bytes to rank `to`; *request completes when `data` may be reused. Counted. */
void wire_isend(sweep_cluster *c, int to, int tag, const void *data, size_t bytes, MPI_Request *request);

/* 1 with *status when a message from `from` (MPI_ANY_SOURCE) with `tag` (MPI_ANY_TAG) has arrived. */
int wire_poll(int from, int tag, MPI_Status *status);

/* Waits for a message as wire_poll, sleeping between polls so that an idle rank leaves its core free. */
void wire_wait(int from, int tag, MPI_Status *status);

/* Receives the message `status` announced into a malloc'd buffer (NULL when out of memory: the job is
 * aborted); sets *bytes. Counted. */
void *wire_receive(sweep_cluster *c, const MPI_Status *status, size_t *bytes);

/* Broadcasts bytes from rank 0 to every rank (collective), counted on rank 0 once per receiver. */
void wire_broadcast(sweep_cluster *c, void *data, size_t bytes);

/* The SHA-256 of a plan's scenario keys, in plan order: equal plans, equal digests. */
void wire_plan_digest(const sweep_plan *plan, char digest[STORE_HASH_HEX_SIZE]);

/* Sleeps about `us` microseconds. */
void wire_nap(long us);

#endif
