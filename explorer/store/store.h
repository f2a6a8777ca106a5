/* explorer/store/store.h: the results store of a sweep, an SQLite database (`results.sqlite` in the output
 * folder), and its exports (results.csv, permissible_speeds.csv) and summary figures (design.md §2, §4).
 *
 * The store holds run metadata and provenance, configurations with the resolved parameters they were
 * computed from, scenarios (one simulation each, identified by the caller's key), their impact results,
 * the conversion of each free scenario from its fixed one, and permissible speeds per configuration and
 * method. Writes go through transactions (store_begin / store_commit): with the database in WAL mode and
 * synchronous=NORMAL, a committed transaction survives Ctrl-C and kill -9 (only a power failure or OS
 * crash may lose the last commits, never consistency). So an interrupted sweep loses at most the points of
 * the transaction in flight, and a rerun resumes from the stored keys (store_load_done_keys) without
 * recomputing or duplicating points; store_reset starts over (--fresh).
 *
 * Identity. A key is the caller's identity of what determines a result (explorer/study/scenario.h hashes
 * the fully resolved parameters): the same key always means the same result, so a stored row is reused
 * exactly when its key is asked for again, and a changed parameter is a new key, never a stale row.
 *
 * The plan. Every run records the scenarios and permissible speeds it consists of (run_scenarios,
 * run_speeds). Rows of earlier runs stay in the store for reuse, but the exports, store_summary_compute,
 * store_speed_flags_count and store_plan_configurations read the latest run's plan only: what the
 * current study consists of, never rows of a wider or different earlier study.
 *
 * Safety. Opening an existing store checks it (PRAGMA integrity_check and foreign_key_check) and refuses a
 * damaged one (STORE_ERR_CORRUPT: "damaged ... start over or use another output folder"); with
 * store_options.replace_unusable a damaged or older results store is deleted and created anew (--fresh).
 * Checkpoints copy the WAL into results.sqlite only after the room for it is reserved, so that after a
 * failure (a full disk) results.sqlite alone is a consistent store of what was checkpointed, and the -wal
 * beside it holds the rest. store_lock_take keeps a second writer out of an output folder.
 *
 * Schema, version 2 (PRAGMA user_version = 2, PRAGMA application_id = 0x50464D44 "PFMD"). Units are in
 * the column names; a NULL number is "none" (a non-finite double is stored as NULL and read back as NAN).
 * A store of version 1 (no parameters, no plan) is refused with STORE_ERR_VERSION: its rows cannot be told
 * apart from results of other parameters, so they are not migrated.
 *
 *   runs                  one row per sweep run
 *     id INTEGER PRIMARY KEY, study_name, study_path (as opened), study_hash ("sha256:HEX" of the study
 *     file), cases_dir (the cases/ folder), cases_hash ("sha256:HEX" of the case files' contents),
 *     program_version, command_line TEXT, physics_version INTEGER (explorer/study/scenario.h),
 *     started_utc TEXT (ISO 8601, "...Z"), finished_utc TEXT (NULL while running, or when killed),
 *     threads INTEGER >= 1, status TEXT in ('running', 'finished', 'interrupted', 'failed')
 *   configurations        one row per configuration: what a scenario is without its speed
 *     id INTEGER PRIMARY KEY, key TEXT UNIQUE (the caller's identity), label TEXT (readable), robot TEXT,
 *     payload_kg REAL, device TEXT, body_area INTEGER (ISO/TS 15066 ID), free_mass_kg REAL (0 = fixed)
 *   configuration_parameters   the resolved parameters a configuration's identity was computed from
 *     configuration_id INTEGER -> configurations.id, position INTEGER (order), name TEXT (with its unit,
 *     "link_mass_kg"), value REAL (NULL for a text), text TEXT (NULL for a number);
 *     PRIMARY KEY (configuration_id, position), UNIQUE (configuration_id, name)
 *   scenarios             one row per simulation
 *     id INTEGER PRIMARY KEY, key TEXT UNIQUE (the caller's scenario identity), configuration_id INTEGER
 *     -> configurations.id, speed_mm_s REAL
 *   impacts               the result of one simulation; at most one per scenario
 *     scenario_id INTEGER PRIMARY KEY -> scenarios.id, run_id INTEGER -> runs.id (NULL: no run started),
 *     peak_force_N, peak_time_s, contact_start_s, momentum_Ns (p), momentum_triangle_Ns (p_app),
 *     contact_duration_s (NULL when the run stopped once its features were certain: a study's
 *     `run_until: features`, the default), energy_error (relative, -, up to where the run stopped),
 *     sampled_peak_force_N (as the device records it;
 *     NULL without a device) REAL, warnings TEXT (names, comma-separated, '' for none), dt_s REAL,
 *     steps INTEGER
 *   conversions           one per free scenario: its fixed scenario converted and compared with it
 *     free_scenario_id INTEGER PRIMARY KEY -> scenarios.id, fixed_scenario_id INTEGER -> scenarios.id,
 *     run_id INTEGER -> runs.id, apparent_mass_kg, apparent_mass_triangle_kg (m_R* from p, p_app),
 *     factor, factor_triangle (c, -), converted_force_N, converted_force_triangle_N (F_free from the
 *     fixed peak), free_force_N (the free simulated peak compared with), dx_rel, dx_abs_N,
 *     dx_rel_triangle, dx_abs_triangle_N (seed Eqs. 6.6, 6.7: F_conv / F_free - 1 and F_conv - F_free;
 *     >= 0 is conservative) REAL
 *   permissible_speeds    one per configuration's speed search and method
 *     id INTEGER PRIMARY KEY, speeds_key TEXT (the caller's identity of the search: configuration,
 *     speeds studied, limit), configuration_id INTEGER -> configurations.id, method TEXT in ('fixed',
 *     'free', 'converted', 'converted_triangle', 'iso_annex_a'), permissible_speed_mm_s REAL (NULL: none),
 *     extrapolated INTEGER (1: above the speeds studied, found by simulating beyond them or in
 *     proportion (a model linear in v); 0: within;
 *     NULL: not a simulated method, or no speed), note TEXT (why none, or NULL), force_limit_N,
 *     speed_from_mm_s, speed_to_mm_s, speed_step_mm_s REAL (what the search compared with and where the
 *     study's speeds lay), run_id INTEGER -> runs.id; UNIQUE (speeds_key, method)
 *   run_scenarios         the plan of a run: its scenarios
 *     run_id INTEGER -> runs.id, scenario_id INTEGER -> scenarios.id; PRIMARY KEY (run_id, scenario_id)
 *   run_speeds            the plan of a run: its permissible speeds
 *     run_id INTEGER -> runs.id, speeds_key TEXT, method TEXT; PRIMARY KEY (run_id, speeds_key, method)
 *
 * A converted method's speed is conservative when it is at most the free PFMD's speed of the same search
 * (speeds_key): exports and store_get_speed_result say so. Every function returns a store_status and, on
 * failure, writes one line into msg (msg may be NULL; the line names the database file). A store is used
 * from one thread at a time. Exports sort their rows, so they do not depend on the order points were
 * stored in.
 */
#ifndef EXPLORER_STORE_H
#define EXPLORER_STORE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The schema version this program writes and reads (PRAGMA user_version). */
#define STORE_SCHEMA_VERSION 2
/* PRAGMA application_id of a results store: "PFMD" in ASCII. */
#define STORE_APPLICATION_ID 0x50464D44
/* Room for an impact's warning names, with the NUL ("diverged,saturated,no_separation,..."). */
#define STORE_WARNINGS_SIZE 128
/* Room for the text fields of a run row read back, with the NUL (longer values are truncated). */
#define STORE_RUN_TEXT_SIZE 256
#define STORE_RUN_PATH_SIZE 4096
/* Room for a key, a configuration's label, a robot's or device's name, read back, with the NUL. */
#define STORE_KEY_TEXT_SIZE 128
#define STORE_LABEL_SIZE 192
#define STORE_NAME_SIZE 64
/* A configuration parameter whose name starts with this prefix is a dimension of a study's grid (its
 * `vary:`, explorer/study/scenario.h): the exports show it as a column named by the rest of its name
 * ("vary:pad_stiffness_N_per_m" -> pad_stiffness_N_per_m), right after free_mass_kg, and sort by it. */
#define STORE_VARY_PREFIX "vary:"
/* A configuration parameter whose name starts with this prefix belongs to a Monte Carlo sample
 * ("sample:index", "sample:guide_friction_N"): the exports show it as "sample_" and the rest, after the
 * grid's dimensions. */
#define STORE_SAMPLE_PREFIX "sample:"
/* Most such dimensions and sample columns an export shows (every vary: name of any campaign, the sampled
 * parameters and the sample index); a plan with more is an error, never cut. */
#define STORE_MAX_VARY 40
/* Room for a parameter's name and text value, with the NUL; most parameters of a configuration. */
#define STORE_PARAMETER_NAME_SIZE 48
#define STORE_PARAMETER_TEXT_SIZE 32
#define STORE_MAX_PARAMETERS 64

/* Outcome of a store call; 0 is success. */
typedef enum {
  STORE_OK = 0,
  STORE_ERR_INVALID = 1,   /* a bad argument: NULL where not allowed, empty key, non-finite column value */
  STORE_ERR_OPEN = 2,      /* the database file cannot be opened or created                            */
  STORE_ERR_NOT_STORE = 3, /* the file is not an SQLite database, or not a results store                */
  STORE_ERR_VERSION = 4,   /* the store has a schema version this program does not read (older or newer) */
  STORE_ERR_READONLY = 5,  /* a write to a store opened read-only, or to a read-only file               */
  STORE_ERR_BUSY = 6,      /* another process holds the database (or its lock) longer than allowed       */
  STORE_ERR_NOT_FOUND = 7, /* a key that a write refers to is not in the store                          */
  STORE_ERR_IO = 8,        /* a read or write of the database or an export file failed (disk full, ...) */
  STORE_ERR_CORRUPT = 9,   /* the database file is damaged                                               */
  STORE_ERR_NOMEM = 10,    /* an allocation failed                                                       */
  STORE_ERR_SQL = 11       /* any other SQLite failure (the message says which)                          */
} store_status;

/* A method of finding a permissible speed (design.md §4), in the order exports list them; method.h holds
 * the table of what else a method has (texts, colour, whether it converts). */
typedef enum {
  STORE_METHOD_FIXED = 0,              /* "fixed": the fixed PFMD's simulated peak                      */
  STORE_METHOD_FREE = 1,               /* "free": the free PFMD's simulated peak                        */
  STORE_METHOD_CONVERTED = 2,          /* "converted": the fixed peak converted with p                  */
  STORE_METHOD_CONVERTED_TRIANGLE = 3, /* "converted_triangle": converted with the triangle p_app       */
  STORE_METHOD_ISO_ANNEX_A = 4         /* "iso_annex_a": ISO/TS 15066 Annex A                           */
} store_method;
#define STORE_METHOD_COUNT 5

/* How a run ended, as runs.status says it. */
typedef enum {
  STORE_RUN_RUNNING = 0,     /* "running": started, not finished (also what a killed run leaves)        */
  STORE_RUN_FINISHED = 1,    /* "finished": every scenario and permissible speed done                   */
  STORE_RUN_INTERRUPTED = 2, /* "interrupted": stopped by the user (Ctrl-C) after storing what finished  */
  STORE_RUN_FAILED = 3       /* "failed": stopped by an error                                            */
} store_run_status;

/* The results store: an open database connection and its prepared statements. */
typedef struct store store;

/* How to open a store. Fill with store_options_default(), then set what differs. */
typedef struct {
  bool read_only;        /* open for reading only (`chart`): no schema is created, writes fail (false)   */
  int busy_timeout_ms;   /* how long a call waits for another process's lock before STORE_ERR_BUSY (5000) */
  bool replace_unusable; /* a results store that is damaged or of an older schema is deleted (with its
                            -wal, -shm, -journal) and created anew instead of refused (false; --fresh).
                            Never a file that is not a results store, nor one of a newer schema.        */
} store_options;

/* What a run records when it starts: where its results come from. The strings are copied; none may be
 * NULL (empty is allowed where nothing is known). */
typedef struct {
  const char *study_name;
  const char *study_path;      /* the study file as opened */
  const char *study_hash;      /* the caller's hash of the study file's bytes ("sha256:HEX") */
  const char *cases_dir;       /* the cases/ folder the set-ups were read from */
  const char *cases_hash;      /* the caller's hash of the case files' contents ("sha256:HEX") */
  const char *program_version;
  const char *command_line;    /* the command as typed, for the record */
  int physics_version;         /* the model's version the results were computed with, >= 1 */
  int threads;                 /* worker threads, >= 1 */
} store_run_info;

/* A run as stored, read back (texts truncated to their arrays). */
typedef struct {
  int64_t id;
  char study_name[STORE_RUN_TEXT_SIZE];
  char study_path[STORE_RUN_PATH_SIZE];
  char study_hash[STORE_RUN_TEXT_SIZE];
  char cases_dir[STORE_RUN_PATH_SIZE];
  char cases_hash[STORE_RUN_TEXT_SIZE];
  char program_version[STORE_RUN_TEXT_SIZE];
  char command_line[STORE_RUN_PATH_SIZE];
  int physics_version;
  char started_utc[STORE_RUN_TEXT_SIZE];  /* "YYYY-MM-DDTHH:MM:SS.SSSZ" */
  char finished_utc[STORE_RUN_TEXT_SIZE]; /* "" while running or after a kill */
  int threads;
  store_run_status status;
} store_run_row;

/* One resolved parameter of a configuration: a number or a text. */
typedef struct {
  char name[STORE_PARAMETER_NAME_SIZE];  /* with its unit: "link_mass_kg", "pad_law" */
  double value;                          /* NAN when the parameter is a text */
  char text[STORE_PARAMETER_TEXT_SIZE];  /* "" when it is a number */
} store_parameter;

/* A configuration: a scenario without its speed, with the parameters its key was computed from. Used to
 * store one (store_put_configuration) and to read them back (store_plan_configurations). */
typedef struct {
  char key[STORE_KEY_TEXT_SIZE];   /* the caller's identity (unique) */
  char label[STORE_LABEL_SIZE];    /* readable: "UR10e|10.2 kg|KOLROBOT|area 8|free 17.1 kg" */
  char robot[STORE_NAME_SIZE];
  double payload_kg;
  char device[STORE_NAME_SIZE];
  int body_area;                   /* ISO/TS 15066 body area ID */
  double free_mass_kg;             /* free PFMD mass m_H; 0 = fixed PFMD */
  size_t parameter_count;          /* <= STORE_MAX_PARAMETERS, names unique */
  store_parameter parameters[STORE_MAX_PARAMETERS];
} store_configuration;

/* One scenario (one simulation) to store. The strings are copied; none may be NULL or empty. */
typedef struct {
  const char *key;        /* unique, deterministic scenario identity (the same simulation, the same key) */
  const char *config_key; /* its configuration, stored before (store_put_configuration)                  */
  double speed_mm_s;
} store_scenario_row;

/* The impact result of one scenario. Any number may be NAN (stored as NULL). */
typedef struct {
  double peak_force_N;
  double peak_time_s;
  double contact_start_s;        /* t0 */
  double momentum_Ns;            /* p, integral of F from t0 to the peak */
  double momentum_triangle_Ns;   /* p_app = (t_max - t0) F_peak / 2 */
  double contact_duration_s;
  double energy_error;           /* relative energy-balance error [-] */
  double sampled_peak_force_N;   /* the peak as the device records it; NAN without a device */
  char warnings[STORE_WARNINGS_SIZE]; /* warning names, comma-separated ("" for none) */
  double dt_s;                   /* the simulation step */
  int64_t steps;
} store_impact_row;

/* The conversion of a free scenario's fixed scenario and its error against the free simulation. Any
 * number may be NAN (stored as NULL). "_triangle" fields use p_app instead of p. */
typedef struct {
  double apparent_mass_kg;           /* m_R* = p / v */
  double apparent_mass_triangle_kg;
  double factor;                     /* c = sqrt(m_H / (m_H + m_R*)) [-] */
  double factor_triangle;
  double converted_force_N;          /* c F_fixed */
  double converted_force_triangle_N;
  double free_force_N;               /* the free simulated peak the conversion is compared with */
  double dx_rel;                     /* F_conv / F_free - 1 [-] (Eq. 6.6) */
  double dx_abs_N;                   /* F_conv - F_free (Eq. 6.7) */
  double dx_rel_triangle;
  double dx_abs_triangle_N;
} store_conversion_row;

/* The permissible speed of one configuration's search by one method. The strings are copied; note may be
 * NULL. */
typedef struct {
  const char *speeds_key; /* the caller's identity of the search; with method, unique                */
  const char *config_key; /* its configuration, stored before                                        */
  store_method method;
  double permissible_speed_mm_s; /* NAN: there is none (stored as NULL, exported as an empty cell)  */
  int extrapolated;       /* 1: above the speeds studied (simulated beyond them), 0: within, -1: not
                             applicable (a closed formula, or no speed)                              */
  const char *note;       /* why there is none, or a remark; NULL or "" for none (stored as NULL)   */
  double force_limit_N;   /* the limit the peak force was compared with (NAN: unknown)              */
  double speed_from_mm_s, speed_to_mm_s, speed_step_mm_s; /* the speeds studied (NAN: unknown)     */
} store_speed_row;

/* A stored permissible speed read back with what it says about itself. */
typedef struct {
  double speed_mm_s;      /* NAN: none */
  char note[256];         /* why none ("" for no note), truncated */
  int extrapolated;       /* 1, 0, or -1 (not applicable) as stored */
  int conservative;       /* conversion methods: 1 when at most the free PFMD's speed of the same search,
                             0 when above it; -1 when not a conversion or either speed is unknown */
} store_speed_result;

/* What the latest run's plan holds of one method's permissible speeds. */
typedef struct {
  size_t count;           /* rows of the method in the plan */
  size_t with_speed;      /* of them, with a speed */
  size_t extrapolated;    /* of them, above the speeds studied */
  size_t not_conservative;/* conversion methods: above the free PFMD's speed */
} store_speed_flags;

/* A sorted set of scenario keys, for fast membership tests while resuming. */
typedef struct {
  char **keys;    /* count keys in strcmp order, each a NUL-terminated string in one block */
  size_t count;
  char *block;    /* storage of the keys */
} store_key_set;

/* Which conversions store_summary looks at; zero-initialise for all. */
typedef struct {
  const char *robot;   /* NULL: any */
  const char *device;  /* NULL: any */
  int body_area;       /* 0: any */
} store_summary_filter;

/* The seed's summary figures for one conversion (with p or with p_app). */
typedef struct {
  size_t count;              /* conversions with both dx_rel and dx_abs known (not NULL) */
  double mean_dx_rel;        /* [-]; NAN when count is 0 */
  double mean_dx_abs_N;      /* [N]; NAN when count is 0 */
  double share_conservative; /* fraction of the count with dx_abs >= 0 [-]; NAN when count is 0 */
} store_error_summary;

/* Whether one conversion's error (dx_rel, dx_abs_N of store_conversion_row, with p or with p_app) is
 * conservative, the one definition the store's figures use: 1 when dx_abs >= 0 (F_conv >= F_free, the
 * safe side), 0 when below; -1 when either is not finite (the conversion is not known). */
int store_conversion_conservative(double dx_rel, double dx_abs_N);

/* Summary figures over the stored conversions of the latest run's plan. Sums run in scenario-key order,
 * so the figures do not depend on the order the points were stored in. */
typedef struct {
  size_t conversions;              /* conversions matching the filter */
  store_error_summary momentum;    /* conversion with p */
  store_error_summary triangle;    /* conversion with p_app */
} store_summary;

/* Row counts of the tables (all rows, not only the plan's). */
typedef struct {
  int64_t runs, configurations, scenarios, impacts, conversions, permissible_speeds;
} store_counts;

/* An advisory lock on an output folder, held by one process (store_lock_take). */
typedef struct store_lock store_lock;

/* Fills *options with the defaults: read-write, busy timeout 5000 ms, refuse an unusable store. */
void store_options_default(store_options *options);

/* Opens (creating the file and schema if new) the store at `path` for reading and writing, in WAL mode
 * with synchronous=NORMAL; the parent folder must exist. Sets *out (NULL on failure). Returns STORE_OK,
 * STORE_ERR_OPEN, _NOT_STORE (not a database, or a database of something else), _VERSION (an older or
 * newer schema), _CORRUPT (damaged: the integrity or foreign-key check fails), _BUSY, ... with a message. */
store_status store_open(const char *path, store **out, char *msg, size_t msg_size);

/* Opens an existing store for reading only (never creates or changes the file). Returns as store_open;
 * a missing file is STORE_ERR_OPEN. */
store_status store_open_readonly(const char *path, store **out, char *msg, size_t msg_size);

/* Opens the store at `path` with `options` (NULL: the defaults). Returns as store_open. */
store_status store_open_options(const char *path, const store_options *options, store **out, char *msg,
                                size_t msg_size);

/* Finalizes the statements and closes the database; an open transaction is rolled back. Returns
 * STORE_OK or an error with a message (the store is released either way). NULL is allowed. */
store_status store_close(store *s, char *msg, size_t msg_size);

/* Short text of a status ("ok", "not a results store", ...); never NULL. */
const char *store_status_name(store_status status);

/* Name of a method ("fixed", "free", "converted", "converted_triangle", "iso_annex_a"), NULL if unknown. */
const char *store_method_name(store_method method);

/* Finds the method named `name`; returns true and sets *method, or false for an unknown name. */
bool store_method_from_name(const char *name, store_method *method);

/* Name of a run status ("running", "finished", "interrupted", "failed"), NULL if unknown. */
const char *store_run_status_name(store_run_status status);

/* Starts a write transaction (BEGIN IMMEDIATE: takes the write lock now). Returns STORE_OK, or
 * STORE_ERR_INVALID when one is already open, _BUSY, _READONLY, ... */
store_status store_begin(store *s, char *msg, size_t msg_size);

/* Commits the open transaction. Returns STORE_OK or an error; on an error the transaction may still be
 * open: call store_rollback. */
store_status store_commit(store *s, char *msg, size_t msg_size);

/* Rolls back the open transaction, if any (no transaction: nothing happens). Returns STORE_OK or an
 * error with a message. */
store_status store_rollback(store *s, char *msg, size_t msg_size);

/* True while a transaction is open. */
bool store_in_transaction(const store *s);

/* Records the start of a run (status running, started now) and makes it the run that later rows are
 * attributed to and whose plan later inserts join (store_insert_scenario, store_plan_speed). Sets *run_id
 * (may be NULL). Returns STORE_OK or an error. */
store_status store_run_start(store *s, const store_run_info *info, int64_t *run_id, char *msg,
                             size_t msg_size);

/* Records the end of run `run_id`: finished now, with `status` (again: a later status replaces an
 * earlier one). Returns STORE_OK, STORE_ERR_NOT_FOUND for an unknown run, or an error. */
store_status store_run_finish(store *s, int64_t run_id, store_run_status status, char *msg,
                              size_t msg_size);

/* Reads the latest run (highest id) into *row and sets *found; *found false when there is none. Returns
 * STORE_OK or an error. */
store_status store_last_run(store *s, store_run_row *row, bool *found, char *msg, size_t msg_size);

/* Stores a configuration and its parameters unless its key is stored already; sets *existed (may be
 * NULL) to whether it was (then nothing changes: the same key means the same parameters). Returns
 * STORE_OK or an error (STORE_ERR_INVALID for an empty key, label, robot or device, a non-finite mass,
 * more than STORE_MAX_PARAMETERS or a repeated parameter name). */
store_status store_put_configuration(store *s, const store_configuration *configuration, bool *existed,
                                     char *msg, size_t msg_size);

/* Inserts a scenario unless its key is stored already, and adds it to the plan of the run in progress
 * (store_run_start; none: no plan). Sets *existed (may be NULL) to whether it was stored. Returns
 * STORE_OK, STORE_ERR_NOT_FOUND when its configuration is not stored, or an error (STORE_ERR_INVALID for
 * a missing field or a non-finite speed). */
store_status store_insert_scenario(store *s, const store_scenario_row *row, bool *existed, char *msg,
                                   size_t msg_size);

/* Inserts the impact result of the scenario `key` unless it has one already; sets *existed (may be
 * NULL). Returns STORE_OK, STORE_ERR_NOT_FOUND when the scenario is not stored, or an error. */
store_status store_insert_impact(store *s, const char *key, const store_impact_row *row, bool *existed,
                                 char *msg, size_t msg_size);

/* Inserts the conversion of free scenario `free_key` from fixed scenario `fixed_key` unless the free
 * scenario has one already; sets *existed (may be NULL). Returns STORE_OK, STORE_ERR_NOT_FOUND when a
 * scenario is not stored, or an error. */
store_status store_insert_conversion(store *s, const char *free_key, const char *fixed_key,
                                     const store_conversion_row *row, bool *existed, char *msg,
                                     size_t msg_size);

/* Stores the permissible speed of a search (speeds_key) and method, replacing a stored one (a derived
 * value is always the latest), and adds it to the plan of the run in progress; sets *existed (may be NULL)
 * to whether one was replaced. Returns STORE_OK, STORE_ERR_NOT_FOUND when its configuration is not
 * stored, or an error. */
store_status store_put_speed(store *s, const store_speed_row *row, bool *existed, char *msg,
                             size_t msg_size);

/* Sets *yes to whether the scenario `key` has an impact result. Returns STORE_OK or an error. */
store_status store_has_impact(store *s, const char *key, bool *yes, char *msg, size_t msg_size);

/* Reads the impact result of scenario `key` into *row and sets *found (row untouched when not found).
 * Returns STORE_OK or an error. */
store_status store_get_impact(store *s, const char *key, store_impact_row *row, bool *found, char *msg,
                              size_t msg_size);

/* Reads the conversion of free scenario `free_key` into *row and sets *found; fixed_key (may be NULL)
 * receives the fixed scenario's key, truncated to fixed_key_size. Returns STORE_OK or an error. */
store_status store_get_conversion(store *s, const char *free_key, store_conversion_row *row,
                                  char *fixed_key, size_t fixed_key_size, bool *found, char *msg,
                                  size_t msg_size);

/* Adds the permissible speed (speeds_key, method) to the plan of the run in progress, stored or not
 * (yet). Returns STORE_OK, STORE_ERR_INVALID without a run in progress, or an error. */
store_status store_plan_speed(store *s, const char *speeds_key, store_method method, char *msg,
                              size_t msg_size);

/* Reads the permissible speed of search `speeds_key` by `method`: *speed_mm_s (NAN for none) and the
 * note (may be NULL; "" for none; truncated to note_size), and sets *found. Returns STORE_OK or an error. */
store_status store_get_speed(store *s, const char *speeds_key, store_method method, double *speed_mm_s,
                             char *note, size_t note_size, bool *found, char *msg, size_t msg_size);

/* Reads the permissible speed of search `speeds_key` by `method` with its flags into *result and sets
 * *found (result untouched when not found). Returns STORE_OK or an error. */
store_status store_get_speed_result(store *s, const char *speeds_key, store_method method,
                                    store_speed_result *result, bool *found, char *msg, size_t msg_size);

/* Loads the keys of all scenarios that have an impact result into *set, sorted (free it with
 * store_key_set_free). Returns STORE_OK or an error (then *set is empty). */
store_status store_load_done_keys(store *s, store_key_set *set, char *msg, size_t msg_size);

/* True when `key` is in the set (binary search). */
bool store_key_set_contains(const store_key_set *set, const char *key);

/* Frees the keys of *set and empties it; NULL is allowed. */
void store_key_set_free(store_key_set *set);

/* Reads the configurations of the latest run's plan with their parameters into *list (malloc'd, sorted by
 * robot, payload, device, body area, free mass; free it with free()) and *count. Returns STORE_OK or an
 * error (then *list is NULL). */
store_status store_plan_configurations(store *s, store_configuration **list, size_t *count, char *msg,
                                       size_t msg_size);

/* Counts, per method (in store_method order), the permissible speeds of the latest run's plan and their
 * flags into flags[STORE_METHOD_COUNT]. Returns STORE_OK or an error. */
store_status store_speed_flags_count(store *s, store_speed_flags flags[STORE_METHOD_COUNT], char *msg,
                                     size_t msg_size);

/* Counts the rows of every table into *counts. Returns STORE_OK or an error. */
store_status store_count(store *s, store_counts *counts, char *msg, size_t msg_size);

/* Deletes every row of every table (runs too), keeping the schema: `--fresh`. Runs in its own
 * transaction; not allowed inside one (STORE_ERR_INVALID). Returns STORE_OK or an error. */
store_status store_reset(store *s, char *msg, size_t msg_size);

/* Writes `path` (whole or not at all; missing parent folders are created) with one row per scenario of
 * the latest run's plan, sorted by robot, payload, device, body area, free mass, speed: the scenario's
 * columns, its impact, the fixed peak its conversion came from and the conversion (empty cells where
 * there is none); after free_mass_kg, a column per STORE_VARY_PREFIX parameter of the plan. Numbers in the C locale, the shortest form that reads back to the same double. Returns
 * STORE_OK or an error. */
store_status store_export_results_csv(store *s, const char *path, char *msg, size_t msg_size);

/* Writes `path` (whole or not at all) with the columns robot,payload_kg,device,body_area,free_mass_kg,
 * method,permissible_speed_mm_s,extrapolated,conservative, one row per permissible speed of the latest
 * run's plan, sorted by configuration and method (in store_method order); an empty cell where there is
 * no permissible speed. extrapolated: "yes" (found above the speeds studied, by simulating beyond them or
 * in proportion for a model linear in v),
 * "no", or empty (a closed formula, or no speed); conservative (the conversion methods): "yes" when at
 * most the free PFMD's speed of the same configuration, "no" when above it, empty otherwise; after
 * free_mass_kg, a column per STORE_VARY_PREFIX parameter of the plan, as results.csv. Returns STORE_OK or
 * an error. */
store_status store_export_permissible_speeds_csv(store *s, const char *path, char *msg, size_t msg_size);

/* Computes the summary figures over the conversions of the latest run's plan that match `filter` (NULL:
 * all) into *summary. Returns STORE_OK or an error. */
store_status store_summary_compute(store *s, const store_summary_filter *filter, store_summary *summary,
                                   char *msg, size_t msg_size);

/* Copies into s the rows of the results store at `path` (opened read-only and checked first, as
 * store_open_readonly): its configurations with their parameters, scenarios, impacts and permissible
 * speeds, matched by their keys; rows s holds already are kept (the same key, the same result), the copied
 * ones are attributed to s's run in progress (none: NULL). Conversions are not copied (a sweep derives them
 * from the impacts), nor runs and plans. One transaction; not allowed inside one. This is how `merge`
 * combines the stores of a study's shards. Returns STORE_OK or an error (nothing copied). */
store_status store_import(store *s, const char *path, char *msg, size_t msg_size);

/* Takes the advisory lock of an output folder: creates the lock file `path` if missing, locks it (flock,
 * exclusive, without waiting) and writes this process's ID into it. The kernel drops the lock when the
 * process ends, however it ends (kill -9 too). Sets *out (NULL on failure). Returns STORE_OK,
 * STORE_ERR_BUSY when another process holds it ("PATH is held by process PID"), or STORE_ERR_OPEN / _IO
 * with a message. */
store_status store_lock_take(const char *path, store_lock **out, char *msg, size_t msg_size);

/* Releases a lock (the file stays); NULL is allowed. */
void store_lock_release(store_lock *lock);

#ifdef __cplusplus
}
#endif

#endif
