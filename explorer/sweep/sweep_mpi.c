/* explorer/sweep/sweep_mpi.c: the MPI job of a sweep — starting it only under mpirun, agreeing after
 * loading, releasing and ending it — and the wire helpers its ranks talk through (sweep_mpi_wire.h). */
#include "explorer/sweep/sweep_mpi_wire.h"

#include <fcntl.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "base/error.h"

int sweep_mpi_launched(void) {
  /* mpirun (Open MPI) sets OMPI_COMM_WORLD_SIZE; srun and other PMIx launchers PMIX_RANK */
  return getenv("OMPI_COMM_WORLD_SIZE") != NULL || getenv("PMIX_RANK") != NULL;
}

/* Sends this rank's stdout and stderr to /dev/null, keeping stderr for sweep_mpi_abort. */
static void silence(sweep_cluster *c) {
  fflush(stdout);
  fflush(stderr);
  c->stderr_fd = dup(STDERR_FILENO);
  int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  dup2(null, STDOUT_FILENO);
  dup2(null, STDERR_FILENO);
  close(null);
}

int sweep_mpi_start(sweep_cluster **out, char *msg, size_t size) {
  *out = NULL;
  if (!sweep_mpi_launched()) return 0;
  int provided = 0;
  if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    return err_set(msg, size, 1, "cannot start MPI (MPI_Init_thread failed)");
  sweep_cluster *c = calloc(1, sizeof *c);
  if (!c || provided < MPI_THREAD_FUNNELED) {
    free(c);
    MPI_Finalize();
    return err_set(msg, size, 1, c ? "this MPI library runs no threads beside MPI (MPI_THREAD_FUNNELED)" : "out of memory");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &c->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &c->size);
  c->stderr_fd = STDERR_FILENO;
  c->threads = calloc((size_t)c->size, sizeof *c->threads);
  if (!c->threads) {
    sweep_mpi_abort(c, "out of memory");
  }
  if (c->rank > 0) silence(c);
  *out = c;
  return 0;
}

int sweep_mpi_rank(const sweep_cluster *c) { return c ? c->rank : 0; }

int sweep_mpi_size(const sweep_cluster *c) { return c ? c->size : 1; }

/* What a rank tells rank 0 once it has loaded its study. */
typedef struct {
  int32_t status, threads;
  char msg[512];
} agreement;

int sweep_mpi_agree(sweep_cluster *c, int status, int threads, char *msg, size_t size) {
  agreement mine = {status, threads > 0 ? threads : omp_get_num_procs(), ""}, *all = NULL;
  if (status && c->rank > 0) snprintf(mine.msg, sizeof mine.msg, "%s", msg);
  if (c->rank == 0 && !(all = calloc((size_t)c->size, sizeof *all))) sweep_mpi_abort(c, "out of memory");
  MPI_Gather(&mine, (int)sizeof mine, MPI_BYTE, all, (int)sizeof mine, MPI_BYTE, 0, MPI_COMM_WORLD);
  int job = status;
  for (int r = 0; c->rank == 0 && r < c->size; r++) {
    c->threads[r] = all[r].threads;
    if (job == 0 && all[r].status != 0) {
      job = all[r].status;
      snprintf(msg, size, "rank %d: %s", r, all[r].msg);
    }
  }
  free(all);
  MPI_Bcast(&job, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return job;
}

void sweep_mpi_release(sweep_cluster *c, int status) {
  int32_t s = status;
  for (int r = 1; r < c->size; r++) wire_send(c, r, WIRE_END, &s, sizeof s);
}

int sweep_mpi_threads(const sweep_cluster *c) {
  int n = 0;
  for (int r = 0; r < c->size; r++) n += c->threads[r] > 0 ? c->threads[r] : 1;
  return n;
}

void sweep_mpi_traffic(const sweep_cluster *c, uint64_t *bytes, uint64_t *messages) {
  *bytes = c->bytes;
  *messages = c->messages;
}

void sweep_mpi_abort(sweep_cluster *c, const char *msg) {
  dprintf(c ? c->stderr_fd : STDERR_FILENO, "pfmd-explorer: rank %d: %s\n", c ? c->rank : 0, msg);
  MPI_Abort(MPI_COMM_WORLD, 1);
  _exit(1); /* MPI_Abort does not return; should it, nothing here goes on */
}

void sweep_mpi_finish(sweep_cluster *c) {
  if (!c) return;
  MPI_Finalize();
  free(c->threads);
  free(c);
}

/* ---- the wire ---- */

void wire_send(sweep_cluster *c, int to, int tag, const void *data, size_t bytes) {
  MPI_Send(data, (int)bytes, MPI_BYTE, to, tag, MPI_COMM_WORLD);
  c->bytes += bytes;
  c->messages++;
}

void wire_isend(sweep_cluster *c, int to, int tag, const void *data, size_t bytes, MPI_Request *request) {
  MPI_Isend(data, (int)bytes, MPI_BYTE, to, tag, MPI_COMM_WORLD, request);
  c->bytes += bytes;
  c->messages++;
}

int wire_poll(int from, int tag, MPI_Status *status) {
  int flag = 0;
  MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, status);
  return flag;
}

void wire_nap(long us) {
  struct timespec ts = {0, us * 1000L};
  nanosleep(&ts, NULL);
}

void wire_wait(int from, int tag, MPI_Status *status) {
  /* MPI's blocking receive spins: a rank waiting through rank 0's exports and charts would take a core */
  long nap = 20;
  while (!wire_poll(from, tag, status)) {
    wire_nap(nap);
    if (nap < 2000) nap *= 2;
  }
}

void *wire_receive(sweep_cluster *c, const MPI_Status *status, size_t *bytes) {
  int n = 0;
  MPI_Get_count(status, MPI_BYTE, &n);
  void *data = malloc(n > 0 ? (size_t)n : 1);
  if (!data) sweep_mpi_abort(c, "out of memory receiving a message");
  MPI_Recv(data, n, MPI_BYTE, status->MPI_SOURCE, status->MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  c->bytes += (uint64_t)n;
  c->messages++;
  *bytes = (size_t)n;
  return data;
}

void wire_broadcast(sweep_cluster *c, void *data, size_t bytes) {
  /* in pieces below 2 GB: MPI counts are int */
  const size_t piece = (size_t)1 << 30;
  for (size_t at = 0; at < bytes; at += piece) {
    size_t n = bytes - at < piece ? bytes - at : piece;
    MPI_Bcast((char *)data + at, (int)n, MPI_BYTE, 0, MPI_COMM_WORLD);
    if (c->rank == 0) c->bytes += n * (uint64_t)(c->size - 1), c->messages += (uint64_t)(c->size - 1);
  }
}

void wire_plan_digest(const sweep_plan *p, char digest[STORE_HASH_HEX_SIZE]) {
  store_hash h;
  store_hash_init(&h);
  for (size_t i = 0; i < p->point_count_total; i++) store_hash_add(&h, p->points[i].key, strlen(p->points[i].key) + 1);
  store_hash_hex(&h, digest);
}
