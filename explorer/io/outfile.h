/* explorer/io/outfile.h: output files that appear whole or not at all.
 *
 * An outfile is written under a temporary name beside its final path ("<path>.tmp.<pid>"), flushed to
 * disk and renamed into place on commit, so an interrupted run never leaves half a file. Missing parent
 * folders are created. A path that names a device, FIFO or socket (/dev/full, /dev/stdout on a pipe) is
 * written in place instead (tmp stays NULL), and a symbolic link to a file replaces the file, not the link.
 *
 * outfile_write and outfile_write_bytes do the whole of it (open, write, check, commit or abort) and
 * say "cannot write PATH: reason" on a failure; outfile_open / _commit / _abort are the steps.
 */
#ifndef EXPLORER_OUTFILE_H
#define EXPLORER_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
  char *path;  /* final path */
  char *tmp;   /* temporary path while open; NULL when written in place */
  FILE *fp;    /* open for writing until commit or abort */
  int no_sync; /* 1: commit renames without syncing to disk first (files a command can write again) */
} outfile;

/* Opens `path` for writing through a temporary file, creating missing parent folders. Returns 0, or -1
 * with one line in msg (may be NULL) naming the file and the reason. */
int outfile_open(outfile *file, const char *path, char *msg, size_t msg_size);

/* Flushes, syncs and closes the file, then renames it into place. Returns 0, or -1 with a message; on
 * failure the temporary file is removed. Either way *file is released. */
int outfile_commit(outfile *file, char *msg, size_t msg_size);

/* Closes and removes the temporary file and releases *file; safe on a file never opened. */
void outfile_abort(outfile *file);

/* Writes a file's content to `out`. Returns 0; -1 when writing to the stream failed, with errno set; or
 * 1 when it failed for a reason of its own, having written the message into msg (may be NULL). */
typedef int (*outfile_writer)(FILE *out, void *data, char *msg, size_t msg_size);

/* Writes `path` whole or not at all with `write` (called once with `data`), creating missing parent
 * folders. Returns 0, or -1 with one line in msg (may be NULL): the writer's own, or "cannot write PATH:
 * reason" when the file cannot be opened, the writer or the stream reports an error, or the commit fails. */
int outfile_write(const char *path, outfile_writer write, void *data, char *msg, size_t msg_size);

/* Writes the n bytes at `bytes` as the file `path`, as outfile_write does. Returns 0, or -1 with msg. */
int outfile_write_bytes(const char *path, const void *bytes, size_t n, char *msg, size_t msg_size);

/* As outfile_write_bytes, but renamed into place without syncing to disk first: for files a command
 * draws again from the results store (charts). Still whole or absent after an interruption of the
 * process; after a power loss such a file may be empty. A sync per file costs more wall time than
 * drawing the chart on a busy disk. Returns 0, or -1 with msg. */
int outfile_write_bytes_regenerable(const char *path, const void *bytes, size_t n, char *msg, size_t msg_size);

/* Creates the folder `dir` and its missing parents (like mkdir -p). Returns 0 or -1 with errno set. */
int outfile_make_dirs(const char *dir);

/* Removes the temporary files ("NAME.tmp.PID", regular files) that a killed or crashed process left in the
 * folder `dir` (not below it): those of processes no longer running, and this process's own (a PID used
 * again), so call it before this process writes into dir; those of other running processes stay. Returns
 * the number removed: 0 when there are none or dir cannot be read. */
size_t outfile_remove_leftovers(const char *dir);

#endif
