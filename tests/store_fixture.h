/* tests/store_fixture.h: what the results-store tests share (test_store.c, test_store_trust.c): a fresh
 * temporary folder per test with the database path in it, and CHECK for a store call that must succeed
 * (it reports the caller's `msg`). Include after <cmocka.h>. */
#ifndef TESTS_STORE_FIXTURE_H
#define TESTS_STORE_FIXTURE_H

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "explorer/store/store.h"

/* Per-test state: a fresh temporary folder and the database path in it. */
typedef struct {
  char dir[64];
  char db[128];
} fixture;

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw) {
  (void)sb, (void)flag, (void)ftw;
  return remove(path);
}

/* cmocka setup: makes /tmp/test_store.XXXXXX and the path of results.sqlite in it. */
static int setup(void **state) {
  fixture *f = calloc(1, sizeof *f);
  if (!f) return -1;
  snprintf(f->dir, sizeof f->dir, "/tmp/test_store.XXXXXX");
  if (!mkdtemp(f->dir)) {
    free(f);
    return -1;
  }
  snprintf(f->db, sizeof f->db, "%s/results.sqlite", f->dir);
  *state = f;
  return 0;
}

/* cmocka teardown: removes the folder and everything in it. */
static int teardown(void **state) {
  fixture *f = *state;
  nftw(f->dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
  free(f);
  return 0;
}

/* A store call that must succeed; on failure the test fails with the call, its status and `msg`. */
#define CHECK(call)                                                                                     \
  do {                                                                                                  \
    store_status st_ = (call);                                                                          \
    if (st_ != STORE_OK) fail_msg("%s -> %s: %s", #call, store_status_name(st_), msg);                  \
  } while (0)

#endif
