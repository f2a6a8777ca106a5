/* explorer/io/outfile.h: output files that appear whole or not at all.
 *
 * An outfile is written under a temporary name beside its final path ("<path>.tmp.<pid>"), flushed to
 * disk and renamed into place on commit, so an interrupted run never leaves half a file. Missing parent
 * folders are created. A path that names a device, FIFO or socket (/dev/full, /dev/stdout on a pipe) is
 * written in place instead (tmp stays NULL), and a symbolic link to a file replaces the file, not the link.
 */
#ifndef EXPLORER_OUTFILE_H
#define EXPLORER_OUTFILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
  char *path;  /* final path */
  char *tmp;   /* temporary path while open; NULL when written in place */
  FILE *fp;    /* open for writing until commit or abort */
} outfile;

/* Opens `path` for writing through a temporary file, creating missing parent folders. Returns 0, or -1
 * with one line in msg (may be NULL) naming the file and the reason. */
int outfile_open(outfile *file, const char *path, char *msg, size_t msg_size);

/* Flushes, syncs and closes the file, then renames it into place. Returns 0, or -1 with a message; on
 * failure the temporary file is removed. Either way *file is released. */
int outfile_commit(outfile *file, char *msg, size_t msg_size);

/* Closes and removes the temporary file and releases *file; safe on a file never opened. */
void outfile_abort(outfile *file);

/* Creates the folder `dir` and its missing parents (like mkdir -p). Returns 0 or -1 with errno set. */
int outfile_make_dirs(const char *dir);

#endif
