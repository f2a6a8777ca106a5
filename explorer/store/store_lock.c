/* explorer/store/store_lock.c: the advisory lock that keeps a second sweep out of an output folder
 * (store.h). flock() on a file of its own, never on results.sqlite: SQLite's POSIX locks on the database
 * would be dropped by closing any other descriptor of it, flock's are not shared with them. */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

struct store_lock {
  int fd;
};

/* The process ID written in the lock file `fd`, or 0 when there is none (yet). */
static long holder_of(int fd) {
  char text[32] = "";
  ssize_t n = pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return 0;
  text[n] = '\0';
  return strtol(text, NULL, 10);
}

/* Writes this process's ID into the lock file, replacing what was there. Returns 0 or -1 with errno. */
static int write_pid(int fd) {
  char text[32];
  int n = snprintf(text, sizeof text, "%ld\n", (long)getpid());
  if (ftruncate(fd, 0) != 0) return -1;
  return pwrite(fd, text, (size_t)n, 0) == n ? 0 : -1;
}

store_status store_lock_take(const char *path, store_lock **out, char *msg, size_t size) {
  if (out) *out = NULL;
  if (!path || !*path || !out) return store_invalid(NULL, "lock: no path or no result pointer", msg, size);
  int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return err_set(msg, size, STORE_ERR_OPEN, "cannot create the lock %s: %s", path, strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    int err = errno;
    long pid = err == EWOULDBLOCK ? holder_of(fd) : 0;
    close(fd);
    if (err != EWOULDBLOCK) return err_set(msg, size, STORE_ERR_IO, "cannot lock %s: %s", path, strerror(err));
    if (pid > 0) return err_set(msg, size, STORE_ERR_BUSY, "%s is held by process %ld", path, pid);
    return err_set(msg, size, STORE_ERR_BUSY, "%s is held by another process", path);
  }
  store_lock *lock = malloc(sizeof *lock);
  bool no_memory = !lock;
  if (no_memory || write_pid(fd) != 0) {
    int err = no_memory ? ENOMEM : errno;
    free(lock);
    close(fd); /* drops the lock */
    return err_set(msg, size, no_memory ? STORE_ERR_NOMEM : STORE_ERR_IO, "cannot write the lock %s: %s", path,
                   strerror(err));
  }
  lock->fd = fd;
  *out = lock;
  return STORE_OK;
}

void store_lock_release(store_lock *lock) {
  if (!lock) return;
  (void)flock(lock->fd, LOCK_UN);
  close(lock->fd);
  free(lock);
}
