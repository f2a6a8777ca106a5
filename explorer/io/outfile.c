/* explorer/io/outfile.c: atomic output files (temporary name, fsync, rename). */
#include "explorer/io/outfile.h"

#include "base/error.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void release(outfile *f) {
  free(f->path);
  free(f->tmp);
  *f = (outfile){0};
}

static int fail(outfile *f, const char *path, int err, char *msg, size_t size) {
  err_set(msg, size, -1, "cannot write %s: %s", path, strerror(err));
  outfile_abort(f);
  return -1;
}

int outfile_make_dirs(const char *dir) {
  char *buf = strdup(dir);
  if (!buf) return -1;
  int rc = 0;
  for (char *p = buf + 1; rc == 0; p++) {
    if (*p != '/' && *p != '\0') continue;
    char saved = *p;
    *p = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) rc = -1;
    *p = saved;
    if (saved == '\0') break;
  }
  free(buf);
  return rc;
}

/* Creates the folder that will hold `path`, if the path names one. */
static int make_parent(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash || slash == path) return 0;
  char *dir = strndup(path, (size_t)(slash - path));
  if (!dir) return -1;
  int rc = outfile_make_dirs(dir);
  free(dir);
  return rc;
}

int outfile_open(outfile *f, const char *path, char *msg, size_t size) {
  *f = (outfile){0};
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    /* A device, FIFO or socket (/dev/full, /dev/stdout to a pipe) is written in place: renaming a
     * temporary file over it would replace the device node itself. A directory fails here. */
    f->path = strdup(path);
    if (!f->path) return fail(f, path, ENOMEM, msg, size);
    if (S_ISDIR(st.st_mode)) return fail(f, path, EISDIR, msg, size);
    f->fp = fopen(path, "w");
    if (!f->fp) return fail(f, path, errno, msg, size);
    return 0;
  }
  /* A symbolic link to a file: the file is replaced, not the link. */
  char *real = NULL;
  struct stat lst;
  if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode)) real = realpath(path, NULL);
  const char *target = real ? real : path;
  size_t n = strlen(target) + 32;
  f->path = strdup(target);
  free(real);
  f->tmp = malloc(n);
  if (!f->path || !f->tmp) return fail(f, path, ENOMEM, msg, size);
  snprintf(f->tmp, n, "%s.tmp.%ld", f->path, (long)getpid());
  if (make_parent(path) != 0) return fail(f, path, errno, msg, size);
  f->fp = fopen(f->tmp, "w");
  if (!f->fp) return fail(f, path, errno, msg, size);
  return 0;
}

int outfile_commit(outfile *f, char *msg, size_t size) {
  int err = 0;
  /* written in place (no temporary): a device or FIFO, which need not support fsync */
  if (fflush(f->fp) != 0 || (f->tmp && !f->no_sync && fsync(fileno(f->fp)) != 0)) err = errno;
  if (fclose(f->fp) != 0 && !err) err = errno;
  f->fp = NULL;
  if (!err && f->tmp && rename(f->tmp, f->path) != 0) err = errno;
  if (err) {
    char *path = strdup(f->path ? f->path : "?");
    fail(f, path ? path : "?", err, msg, size);
    free(path);
    return -1;
  }
  release(f);
  return 0;
}

void outfile_abort(outfile *f) {
  if (f->fp) fclose(f->fp);
  if (f->tmp) remove(f->tmp);
  release(f);
}

/* outfile_write, syncing before the rename unless no_sync. */
static int write_file(const char *path, outfile_writer write, void *data, int no_sync, char *msg, size_t size) {
  outfile f;
  if (outfile_open(&f, path, msg, size) != 0) return -1;
  f.no_sync = no_sync;
  errno = 0;
  int rc = write(f.fp, data, msg, size);
  if (rc > 0) {
    outfile_abort(&f); /* the writer said why */
    return -1;
  }
  if (rc != 0 || ferror(f.fp)) {
    int err = errno ? errno : EIO;
    outfile_abort(&f);
    return err_set(msg, size, -1, "cannot write %s: %s", path, strerror(err));
  }
  return outfile_commit(&f, msg, size);
}

int outfile_write(const char *path, outfile_writer write, void *data, char *msg, size_t size) {
  return write_file(path, write, data, 0, msg, size);
}

/* The bytes of outfile_write_bytes. */
typedef struct {
  const void *bytes;
  size_t n;
} byte_span;

static int write_span(FILE *out, void *data, char *msg, size_t size) {
  (void)msg, (void)size;
  const byte_span *b = data;
  return fwrite(b->bytes, 1, b->n, out) == b->n ? 0 : -1;
}

int outfile_write_bytes(const char *path, const void *bytes, size_t n, char *msg, size_t size) {
  byte_span b = {bytes, n};
  return write_file(path, write_span, &b, 0, msg, size);
}

int outfile_write_bytes_regenerable(const char *path, const void *bytes, size_t n, char *msg, size_t size) {
  byte_span b = {bytes, n};
  return write_file(path, write_span, &b, 1, msg, size);
}

/* The PID of a temporary file's name "NAME.tmp.PID" (as outfile_open makes them), or 0 for any other name. */
static long leftover_pid(const char *name) {
  const char *mark = NULL;
  for (const char *p = strstr(name, ".tmp."); p; p = strstr(p + 1, ".tmp.")) mark = p;
  if (!mark || mark == name) return 0;
  const char *digits = mark + strlen(".tmp.");
  if (!*digits || strspn(digits, "0123456789") != strlen(digits) || strlen(digits) > 9) return 0;
  return strtol(digits, NULL, 10);
}

/* 1 when process `pid` runs (kill(pid, 0) succeeds or is refused for permission), other than this one. */
static int other_process_runs(long pid) {
  if (pid == (long)getpid()) return 0;
  return kill((pid_t)pid, 0) == 0 || errno == EPERM;
}

size_t outfile_remove_leftovers(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return 0;
  size_t removed = 0;
  for (struct dirent *e; (e = readdir(d)) != NULL;) {
    long pid = leftover_pid(e->d_name);
    if (pid <= 0 || other_process_runs(pid)) continue;
    size_t n = strlen(dir) + strlen(e->d_name) + 2;
    char *path = malloc(n);
    struct stat st;
    if (!path) break;
    snprintf(path, n, "%s/%s", dir, e->d_name);
    if (lstat(path, &st) == 0 && S_ISREG(st.st_mode) && unlink(path) == 0) removed++;
    free(path);
  }
  closedir(d);
  return removed;
}
