/* explorer/store/store_keys.c: the set of scenario keys already done, for resuming a sweep (store.h). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <stdlib.h>
#include <string.h>

/* ---- done keys ---------------------------------------------------------------------------------- */

static int compare_keys(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

store_status store_load_done_keys(store *s, store_key_set *set, char *msg, size_t size) {
  if (!s || !set) return store_invalid(s, "load done keys: missing argument", msg, size);
  *set = (store_key_set){0};
  sqlite3_stmt *st;
  store_status status = store_statement(s, SQL_DONE_KEYS, &st, msg, size);
  if (status != STORE_OK) return status;
  /* keys are gathered into one block; offsets become pointers once the block stops moving */
  char *block = NULL;
  size_t used = 0, capacity = 0, count = 0, offsets_capacity = 0;
  size_t *offsets = NULL;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    const char *key = (const char *)sqlite3_column_text(st, 0);
    if (!key) {
      rc = SQLITE_NOMEM; /* key is NOT NULL: only a failed conversion gives NULL */
      break;
    }
    size_t n = (size_t)sqlite3_column_bytes(st, 0) + 1;
    if (used + n > capacity) {
      size_t c = capacity ? capacity : 4096;
      while (c < used + n) c *= 2;
      char *grown = realloc(block, c);
      if (!grown) {
        rc = SQLITE_NOMEM;
        break;
      }
      block = grown, capacity = c;
    }
    if (count == offsets_capacity) {
      size_t c = offsets_capacity ? 2 * offsets_capacity : 256;
      size_t *grown = realloc(offsets, c * sizeof *offsets);
      if (!grown) {
        rc = SQLITE_NOMEM;
        break;
      }
      offsets = grown, offsets_capacity = c;
    }
    memcpy(block + used, key, n);
    offsets[count++] = used;
    used += n;
  }
  char **keys = NULL;
  if (rc == SQLITE_DONE && count > 0) {
    keys = malloc(count * sizeof *keys);
    if (!keys) rc = SQLITE_NOMEM;
  }
  if (rc != SQLITE_DONE) {
    if (rc == SQLITE_NOMEM) {
      status = store_no_memory(s, "load done keys", msg, size);
    } else {
      status = store_sql_fail(s, rc, "load done keys", msg, size);
    }
    store_release_statement(st);
    free(block);
    free(offsets);
    return status;
  }
  store_release_statement(st);
  bool sorted = true;
  for (size_t i = 0; i < count; i++) {
    keys[i] = block + offsets[i];
    if (i > 0 && strcmp(keys[i - 1], keys[i]) > 0) sorted = false;
  }
  free(offsets);
  if (!sorted) qsort(keys, count, sizeof *keys, compare_keys); /* SQLite's BINARY order is strcmp's */
  *set = (store_key_set){.keys = keys, .count = count, .block = block};
  return STORE_OK;
}

bool store_key_set_contains(const store_key_set *set, const char *key) {
  if (!set || !key || set->count == 0) return false;
  return bsearch(&key, set->keys, set->count, sizeof *set->keys, compare_keys) != NULL;
}

void store_key_set_free(store_key_set *set) {
  if (!set) return;
  free(set->keys);
  free(set->block);
  *set = (store_key_set){0};
}
