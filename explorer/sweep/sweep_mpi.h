/* explorer/sweep/sweep_mpi.h: a sweep on the ranks of an MPI job (Open MPI, `mpirun -np N pfmd-explorer
 * sweep ...`).
 *
 * Every rank loads the same study and builds the same plan (checked: rank 0 sends a SHA-256 of the plan's
 * scenario keys). Rank 0 runs the sweep as a single process does — it alone owns the results store, the
 * folder lock, progress, errors, exports, charts and report — but hands the scenarios, and then the
 * permissible-speed searches, out to the other ranks in batches from one queue (impacts take very
 * different times), its own threads taking from the same queue; the workers send the results back and
 * rank 0 commits them as it commits its own. Before the searches rank 0 broadcasts the impacts they need.
 * So every number, and every export, is the same for any number of ranks and threads. Without mpirun
 * (no Open MPI environment) nothing here starts MPI and a sweep is the single process it always was.
 */
#ifndef EXPLORER_SWEEP_MPI_H
#define EXPLORER_SWEEP_MPI_H

#include <stddef.h>
#include <stdint.h>

#include "explorer/study/cases.h"
#include "explorer/sweep/sweep.h"

/* 1 when this process was started by mpirun (or srun) with Open MPI's or PMIx's environment
 * (OMPI_COMM_WORLD_SIZE, PMIX_RANK), 0 otherwise. */
int sweep_mpi_launched(void);

/* When launched by mpirun: starts MPI (threads funneled through the main one) and sets *out to the job
 * (free it with sweep_mpi_finish); on ranks other than 0 stdout and stderr then go to /dev/null (rank 0
 * speaks for the job). Not launched: *out = NULL and nothing starts. Returns 0, or 1 with msg. */
int sweep_mpi_start(sweep_cluster **out, char *msg, size_t msg_size);

/* This rank (0 without a job) and the number of ranks (1 without a job); c may be NULL. */
int sweep_mpi_rank(const sweep_cluster *c);
int sweep_mpi_size(const sweep_cluster *c);

/* Every rank: agrees on how to go on once each has loaded its study (collective). status is this rank's
 * exit status so far (0: ready), threads its worker threads (0: all cores). Returns the job's status: the first non-zero
 * one of rank 0, else of the lowest other rank, whose message then goes into msg on rank 0 ("rank K:
 * ..."; msg otherwise untouched). */
int sweep_mpi_agree(sweep_cluster *c, int status, int threads, char *msg, size_t msg_size);

/* Ranks other than 0: runs what rank 0 hands out (options as rank 0's: threads, shard, stop flag) for
 * `study` and its companions until rank 0 releases the job. Returns rank 0's status, the job's (130 after
 * SIGINT, 143 after SIGTERM): mpirun reports the first non-zero status of any rank, whichever ends first. */
int sweep_mpi_serve(sweep_cluster *c, const cases_study *study, const sweep_options *options);

/* Rank 0: ends the job's work with exit status `status`, which every rank's sweep_mpi_serve returns. */
void sweep_mpi_release(sweep_cluster *c, int status);

/* Rank 0: the bytes and messages it sent and received, broadcasts counted once per receiving rank. */
void sweep_mpi_traffic(const sweep_cluster *c, uint64_t *bytes, uint64_t *messages);

/* Prints "pfmd-explorer: rank K: msg" on this rank's stderr and ends the whole job (MPI_Abort, status 1):
 * for a rank that cannot go on. */
void sweep_mpi_abort(sweep_cluster *c, const char *msg);

/* Ends MPI and frees the job; NULL is allowed (nothing started). */
void sweep_mpi_finish(sweep_cluster *c);

#endif
