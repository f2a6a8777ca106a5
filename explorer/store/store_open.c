/* explorer/store/store_open.c: opening a store (new, existing, read-only; version, integrity and
 * foreign-key checks; replacing an unusable one) and closing it, and the checkpoints that keep
 * results.sqlite readable on its own (store.h, "Safety"). */
#include "explorer/store/store_internal.h"

#include "base/error.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* UPSERT needs 3.24, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE 3.28. */
#define STORE_MIN_SQLITE 3028000

/* What to do with a damaged store, for its messages. */
#define DAMAGED_ADVICE "start over (sweep --fresh replaces it) or use another output folder"

void store_options_default(store_options *options) {
  *options = (store_options){.read_only = false, .busy_timeout_ms = 5000, .replace_unusable = false};
}

/* The header fields that say what a database holds. */
typedef struct {
  int64_t user_version, application_id, objects;
} db_header;

static store_status read_header(store *s, db_header *h, char *msg, size_t size) {
  store_status st = store_query_int(s, "PRAGMA user_version", &h->user_version, msg, size);
  if (st == STORE_OK) st = store_query_int(s, "PRAGMA application_id", &h->application_id, msg, size);
  if (st == STORE_OK) st = store_query_int(s, "SELECT count(*) FROM sqlite_master", &h->objects, msg, size);
  return st;
}

/* True when the first bytes of the file `path` are an SQLite header with the results store's
 * application_id (offset 68, big-endian): a store of ours, however damaged the rest is. */
static bool file_is_results_store(const char *path) {
  unsigned char h[100];
  FILE *f = fopen(path, "rb");
  size_t n = f ? fread(h, 1, sizeof h, f) : 0;
  if (f) fclose(f);
  if (n < sizeof h || memcmp(h, "SQLite format 3", 16) != 0) return false;
  uint32_t id = (uint32_t)h[68] << 24 | (uint32_t)h[69] << 16 | (uint32_t)h[70] << 8 | h[71];
  return id == STORE_APPLICATION_ID;
}

/* Reports a damaged store: "PATH: the results store is damaged (a malformed database: DETAIL): ADVICE". */
static store_status damaged(store *s, const char *detail, char *msg, size_t size) {
  static const char header[] = "*** in database main ***\n"; /* integrity_check's first line */
  if (strncmp(detail, header, sizeof header - 1) == 0) detail += sizeof header - 1;
  char text[200];
  size_t n = 0;
  for (const char *p = detail; *p && n + 3 < sizeof text; p++) {
    if (*p == '\n') text[n++] = ';', text[n++] = ' ';
    else text[n++] = *p;
  }
  text[n] = '\0';
  return err_set(msg, size, STORE_ERR_CORRUPT, "%s: the results store is damaged (a malformed database: %s): %s",
                 s->path, text, file_is_results_store(s->path) ? DAMAGED_ADVICE : "move it away or use another output folder");
}

/* Runs the one-off query `sql` and copies the first column of its first row into out ("" for none).
 * Returns the SQLite code of the step (SQLITE_ROW, SQLITE_DONE or an error). */
static int first_text(store *s, const char *sql, char *out, size_t size) {
  sqlite3_stmt *st = NULL;
  out[0] = '\0';
  int rc = sqlite3_prepare_v2(s->db, sql, -1, &st, NULL);
  if (rc == SQLITE_OK) rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    const unsigned char *t = sqlite3_column_text(st, 0);
    snprintf(out, size, "%s", t ? (const char *)t : "");
  }
  (void)sqlite3_finalize(st); /* repeats the step's code */
  return rc;
}

/* PRAGMA integrity_check and foreign_key_check: STORE_OK, or STORE_ERR_CORRUPT saying what is wrong. */
static store_status check_integrity(store *s, char *msg, size_t size) {
  char text[256];
  int rc = first_text(s, "PRAGMA integrity_check(1)", text, sizeof text);
  if (rc != SQLITE_ROW) {
    if ((rc & 0xff) == SQLITE_CORRUPT || (rc & 0xff) == SQLITE_NOTADB) return damaged(s, sqlite3_errmsg(s->db), msg, size);
    return store_sql_fail(s, rc, "check the database", msg, size);
  }
  if (strcmp(text, "ok") != 0) return damaged(s, text, msg, size);
  rc = first_text(s, "SELECT \"table\" || ' refers to a missing row of ' || parent FROM pragma_foreign_key_check",
                  text, sizeof text);
  if (rc == SQLITE_ROW) {
    char detail[300];
    snprintf(detail, sizeof detail, "a row of %s", text);
    return damaged(s, detail, msg, size);
  }
  if (rc != SQLITE_DONE) {
    if ((rc & 0xff) == SQLITE_CORRUPT) return damaged(s, sqlite3_errmsg(s->db), msg, size);
    return store_sql_fail(s, rc, "check the foreign keys", msg, size);
  }
  return STORE_OK;
}

/* The WAL hook: remembers how many frames the WAL holds after a commit (store_commit checkpoints). */
static int wal_hook(void *data, sqlite3 *db, const char *name, int frames) {
  (void)db, (void)name;
  ((store *)data)->wal_frames = frames;
  return SQLITE_OK;
}

/* Sets the connection up for writing: WAL with synchronous=NORMAL (a file system that cannot hold a WAL
 * keeps its rollback journal: still correct, only less concurrent), and checkpoints only by
 * store_checkpoint: no automatic one (the WAL hook replaces it) and none on close. */
static store_status set_write_mode(store *s, char *msg, size_t size) {
  store_status st = store_exec(s, "PRAGMA journal_mode = WAL", "set WAL journal mode", msg, size);
  if (st == STORE_OK) st = store_exec(s, "PRAGMA synchronous = NORMAL", "set synchronous mode", msg, size);
  int64_t page = 4096;
  if (st == STORE_OK) st = store_query_int(s, "PRAGMA page_size", &page, msg, size);
  if (st != STORE_OK) return st;
  int chunk = (int)page; /* so that SQLITE_FCNTL_SIZE_HINT reserves the room (fallocate) */
  (void)sqlite3_file_control(s->db, "main", SQLITE_FCNTL_CHUNK_SIZE, &chunk);
  (void)sqlite3_wal_hook(s->db, wal_hook, s);
  int rc = sqlite3_db_config(s->db, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, (int *)NULL);
  return rc == SQLITE_OK ? STORE_OK : store_sql_fail(s, rc, "configure checkpoints", msg, size);
}

bool store_checkpoint(store *s, bool all) {
  int64_t pages = 0, page_size = 0;
  if (s->read_only || store_query_int(s, "PRAGMA page_count", &pages, NULL, 0) != STORE_OK ||
      store_query_int(s, "PRAGMA page_size", &page_size, NULL, 0) != STORE_OK)
    return false;
  sqlite3_int64 need = (sqlite3_int64)(pages * page_size);
  if (sqlite3_file_control(s->db, "main", SQLITE_FCNTL_SIZE_HINT, &need) != SQLITE_OK) return false; /* no room */
  int rc = sqlite3_wal_checkpoint_v2(s->db, "main", all ? SQLITE_CHECKPOINT_TRUNCATE : SQLITE_CHECKPOINT_PASSIVE,
                                     NULL, NULL);
  if (rc == SQLITE_OK) s->wal_frames = 0;
  return rc == SQLITE_OK;
}

/* Opens the connection of s at s->path with its options (no checks yet). */
static store_status connect(store *s, const store_options *opt, char *msg, size_t size) {
  int flags = opt->read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  int rc = sqlite3_open_v2(s->path, &s->db, flags, NULL);
  if (rc != SQLITE_OK) {
    if (!s->db) return err_set(msg, size, STORE_ERR_NOMEM, "%s: out of memory", s->path);
    int err = sqlite3_system_errno(s->db);
    store_status st = store_sql_status(rc) == STORE_ERR_NOMEM ? STORE_ERR_NOMEM : STORE_ERR_OPEN;
    return err_set(msg, size, st, "cannot open %s: %s%s%s", s->path, sqlite3_errmsg(s->db), err ? ": " : "",
                   err ? strerror(err) : "");
  }
  if ((rc = sqlite3_extended_result_codes(s->db, 1)) != SQLITE_OK)
    return store_sql_fail(s, rc, "enable extended result codes", msg, size);
  if ((rc = sqlite3_busy_timeout(s->db, opt->busy_timeout_ms)) != SQLITE_OK)
    return store_sql_fail(s, rc, "set busy timeout", msg, size);
  return store_register_functions(s, msg, size);
}

/* Checks what the opened file holds; sets *fresh for an empty database (a new store) and *newer for a
 * store of a newer schema. */
static store_status inspect(store *s, const store_options *opt, bool *fresh, bool *newer, char *msg, size_t size) {
  db_header h = {0};
  store_status st = read_header(s, &h, msg, size);
  if (st == STORE_ERR_NOT_STORE)
    return err_set(msg, size, STORE_ERR_NOT_STORE, "%s: not an SQLite database (so not a results store)", s->path);
  if (st == STORE_ERR_CORRUPT) return damaged(s, sqlite3_errmsg(s->db), msg, size);
  if (st != STORE_OK) return st;
  *fresh = h.objects == 0 && h.user_version == 0 && h.application_id == 0;
  if (*fresh && opt->read_only)
    return err_set(msg, size, STORE_ERR_NOT_STORE, "%s: empty database: no results stored", s->path);
  if (*fresh) return STORE_OK;
  *newer = h.user_version > STORE_SCHEMA_VERSION;
  /* refuse a foreign, older, newer or damaged database before changing anything in it (even its journal) */
  st = store_check_header(s, h.user_version, h.application_id, msg, size);
  return st == STORE_OK ? check_integrity(s, msg, size) : st;
}

/* Deletes the store file `path` and the files SQLite keeps beside it. Returns 0, or -1 with errno. */
static int remove_store_files(const char *path) {
  static const char *const sides[] = {"-wal", "-shm", "-journal"};
  char side[4200];
  for (size_t i = 0; i < sizeof sides / sizeof sides[0]; i++) {
    snprintf(side, sizeof side, "%s%s", path, sides[i]);
    (void)remove(side); /* absent is fine */
  }
  return remove(path);
}

/* Closes a connection that failed to open (its first error is the one reported). */
static void discard(store *s) {
  char ignored[8];
  (void)store_close(s, ignored, sizeof ignored);
}

/* A new, empty store object for `path`, or NULL without memory. */
static store *new_store(const char *path, bool read_only) {
  store *s = calloc(1, sizeof *s);
  if (s && !(s->path = strdup(path))) {
    free(s);
    return NULL;
  }
  if (s) s->read_only = read_only;
  return s;
}

/* Opens and checks the store; with replace_unusable, deletes a damaged or older results store and opens
 * it anew once. */
static store_status open_checked(const char *path, const store_options *opt, store **out, char *msg, size_t size) {
  for (int attempt = 0;; attempt++) {
    store *s = new_store(path, opt->read_only);
    if (!s) return err_set(msg, size, STORE_ERR_NOMEM, "%s: out of memory", path);
    bool fresh = false, newer = false;
    store_status st = connect(s, opt, msg, size);
    if (st == STORE_OK) st = inspect(s, opt, &fresh, &newer, msg, size);
    bool unusable = st == STORE_ERR_CORRUPT || (st == STORE_ERR_VERSION && !newer);
    if (st != STORE_OK && opt->replace_unusable && !opt->read_only && unusable && attempt == 0 &&
        file_is_results_store(path)) {
      discard(s);
      if (remove_store_files(path) != 0)
        return err_set(msg, size, STORE_ERR_IO, "%s: cannot replace the unusable store: %s", path, strerror(errno));
      continue;
    }
    if (st == STORE_OK) st = store_exec(s, "PRAGMA foreign_keys = ON", "enable foreign keys", msg, size);
    if (st == STORE_OK && fresh) st = store_create_schema(s, msg, size); /* before WAL: the file holds it alone */
    if (st == STORE_OK && !opt->read_only) st = set_write_mode(s, msg, size);
    if (st != STORE_OK) {
      discard(s);
      return st;
    }
    *out = s;
    return STORE_OK;
  }
}

store_status store_open_options(const char *path, const store_options *options, store **out, char *msg,
                                size_t size) {
  if (out) *out = NULL;
  if (!path || !*path || !out) return store_invalid(NULL, "store_open: no path or no result pointer", msg, size);
  store_options opt;
  if (options)
    opt = *options;
  else
    store_options_default(&opt);
  if (opt.busy_timeout_ms < 0) return store_invalid(NULL, "store_open: negative busy timeout", msg, size);
  if (sqlite3_libversion_number() < STORE_MIN_SQLITE) {
    return err_set(msg, size, STORE_ERR_SQL, "%s: SQLite %s is too old: the results store needs 3.28 or newer",
                   path, sqlite3_libversion());
  }
  return open_checked(path, &opt, out, msg, size);
}

store_status store_open(const char *path, store **out, char *msg, size_t size) {
  return store_open_options(path, NULL, out, msg, size);
}

store_status store_open_readonly(const char *path, store **out, char *msg, size_t size) {
  store_options opt;
  store_options_default(&opt);
  opt.read_only = true;
  return store_open_options(path, &opt, out, msg, size);
}

/* Removes a wal-index (-shm) that no connection can have mapped (shorter than its first 32 KiB region,
 * as a full disk leaves it) together with its empty -wal: they hold nothing, and a reader would fail on
 * them ("disk I/O error") instead of reading results.sqlite. Called after closing; another sweep cannot
 * be writing (the folder lock). */
static void drop_unusable_wal_index(const char *path) {
  char wal[4200], shm[4200];
  struct stat w, m;
  snprintf(wal, sizeof wal, "%s-wal", path);
  snprintf(shm, sizeof shm, "%s-shm", path);
  if (stat(wal, &w) == 0 && w.st_size == 0 && stat(shm, &m) == 0 && m.st_size < 32768) {
    (void)remove(shm);
    (void)remove(wal);
  }
}

/* True when the database file's header says WAL mode (file format versions 2 at offsets 18, 19). */
static bool file_in_wal_mode(const char *path) {
  unsigned char h[20];
  FILE *f = fopen(path, "rb");
  size_t n = f ? fread(h, 1, sizeof h, f) : 0;
  if (f) fclose(f);
  return n == sizeof h && h[18] == 2 && h[19] == 2;
}

/* After closing a store whose own close could not leave it in rollback-journal mode (a full disk: no room
 * to copy the WAL in, or not even for the wal-index): when its WAL holds nothing, switches it back without
 * a wal-index (exclusive locking keeps that in memory), so that results.sqlite reads on its own where no
 * -shm can be made. A WAL that holds results stays beside it. Best effort. */
static void leave_self_contained(const char *path) {
  char wal[4200];
  struct stat w;
  drop_unusable_wal_index(path);
  snprintf(wal, sizeof wal, "%s-wal", path);
  if ((stat(wal, &w) == 0 && w.st_size > 0) || !file_in_wal_mode(path)) return;
  sqlite3 *db = NULL;
  if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE, NULL) == SQLITE_OK)
    (void)sqlite3_exec(db, "PRAGMA locking_mode = EXCLUSIVE; PRAGMA journal_mode = DELETE", NULL, NULL, NULL);
  (void)sqlite3_close(db);
}

store_status store_close(store *s, char *msg, size_t size) {
  if (!s) return STORE_OK;
  store_status st = STORE_OK;
  if (s->db && !sqlite3_get_autocommit(s->db)) st = store_exec(s, "ROLLBACK", "roll back on close", msg, size);
  for (int i = 0; i < SQL_STATEMENT_COUNT; i++)
    if (s->stmt[i]) (void)sqlite3_finalize(s->stmt[i]); /* returns the last step's code, handled then */
  /* Leave a self-contained file: the WAL copied in, then back to a rollback journal, so that
   * results.sqlite alone holds every result and read-only openers (sqlite3, `chart`) leave no -wal/-shm
   * beside it. Only when the room for the copy is reserved: on a full disk the WAL stays beside an intact
   * results.sqlite. Best effort: while another connection reads, the file stays in WAL mode, which is
   * just as correct. */
  if (s->db && !s->read_only && st == STORE_OK && store_checkpoint(s, false))
    (void)sqlite3_exec(s->db, "PRAGMA journal_mode = DELETE", NULL, NULL, NULL);
  bool wrote = s->db && !s->read_only;
  if (s->db) {
    int rc = sqlite3_close(s->db);
    if (rc != SQLITE_OK) {
      if (st == STORE_OK) st = store_sql_fail(s, rc, "close", msg, size);
      (void)sqlite3_close_v2(s->db); /* frees the connection as soon as it can */
    }
  }
  if (wrote) leave_self_contained(s->path);
  free(s->path);
  free(s);
  return st;
}
