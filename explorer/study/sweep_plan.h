/* explorer/study/sweep_plan.h: a study expanded into the scenarios a sweep runs (internal to the sweep). */
#ifndef EXPLORER_SWEEP_PLAN_H
#define EXPLORER_SWEEP_PLAN_H

#include <stddef.h>

#include "explorer/study/cases.h"
#include "explorer/study/scenario.h"
#include "explorer/store/store.h"

#define SWEEP_NONE ((size_t)-1)

/* One scenario: a combination at one speed, and its impact once known. */
typedef struct {
  size_t comb;          /* index into the plan's combinations */
  size_t fixed_point;   /* the fixed-PFMD scenario at the same speed (itself when fixed; SWEEP_NONE) */
  double speed;         /* [m/s] */
  char key[SCENARIO_KEY_SIZE];
  int done;             /* 1 once the impact is known (simulated now or read from the store) */
  store_impact_row impact;
} sweep_point;

/* The study expanded: combinations, and for each its points in speed order. */
typedef struct {
  cases_combination *combs;
  size_t comb_count;
  scenario_setup *setups;              /* per combination: what it runs with, kinematic masses applied */
  char (*config_keys)[SCENARIO_KEY_SIZE]; /* per combination: its configuration's identity */
  char (*speeds_keys)[SCENARIO_KEY_SIZE]; /* per combination: the identity of its permissible speeds */
  size_t *fixed_comb;    /* per combination: its fixed-PFMD combination (itself when fixed; SWEEP_NONE) */
  size_t *first_point;   /* per combination: index of its first point */
  size_t *point_count;   /* per combination: number of points (speeds) */
  double *link_mass;     /* per combination: m_L [kg] from the kinematics, NAN for the payload table's */
  double *drive_mass;    /* per combination: m_D [kg] likewise */
  sweep_point *points;
  size_t point_count_total;
} sweep_plan;

/* The largest study (scenarios, its companions' included) a sweep runs unless told otherwise: a bigger
 * one is most likely a mistake in its ranges (21.6 million scenarios took 9 GB of memory). */
#define SWEEP_PLAN_DEFAULT_MAX_SCENARIOS ((size_t)1000000)

/* What sweeping a study (its companions' included) would take, estimated before anything is built. */
typedef struct {
  size_t scenarios;      /* cases_study_scenario_count */
  double core_seconds;   /* [s] of one core: about 2.1 ms per scenario, root finding and exports included
                            (the default study, tests/bench/bench_sweep); rougher for other steps dt */
  double memory_bytes;   /* [B] the plan's points and the sweep's work lists, held in memory throughout */
  double disk_bytes;     /* [B] results.sqlite: about 600 bytes per scenario, conversions and speeds included */
} sweep_plan_estimate;

/* Estimates what sweeping `study` would take (sweep_plan_estimate). */
void sweep_plan_estimate_study(const cases_study *study, sweep_plan_estimate *estimate);

/* Expands `study` into *plan (zero-initialised), with the kinematic masses of campaigns that ask for them,
 * each combination's set-up under the study's options and the keys of every configuration, scenario and
 * search (explorer/study/scenario.h). Returns 0, or -1 with one line in msg. */
int sweep_plan_build(const cases_study *study, sweep_plan *plan, char *msg, size_t msg_size);

/* Expands shard `index` (0-based) of `count` of `study` into *plan, as sweep_plan_build: its set-ups (a
 * fixed combination with the free ones converted from it) dealt out in turn to the shards, so that every
 * conversion and permissible speed lies within one shard and the shards together are the whole plan.
 * count <= 1 is the whole study. Returns 0, or -1 with one line in msg. */
int sweep_plan_build_shard(const cases_study *study, size_t index, size_t count, sweep_plan *plan, char *msg,
                           size_t msg_size);

/* The model of combination c at speed v [m/s]: its set-up's, at that speed. */
void sweep_plan_model(const sweep_plan *plan, size_t c, double speed, phys_model *model);

/* Frees what a plan holds; NULL is allowed. */
void sweep_plan_free(sweep_plan *plan);

/* The store's scenario row of point i; its strings point into the plan. */
store_scenario_row sweep_plan_scenario_row(const sweep_plan *plan, size_t i);

/* The store's configuration row of combination c with its parameters. */
void sweep_plan_configuration(const sweep_plan *plan, size_t c, store_configuration *out);

/* The methods whose permissible speeds combination c has, in store_method order, into out: the fixed
 * PFMD's for a fixed combination; for a free one the free PFMD's, both conversions (when it has a fixed
 * counterpart) and Annex A. Returns how many. */
size_t sweep_plan_methods(const sweep_plan *plan, size_t c, store_method out[STORE_METHOD_COUNT]);

/* Records the plan in db as the plan of the run in progress (store_run_start): every configuration with
 * its parameters, every scenario and every permissible speed it consists of, in one transaction. Returns
 * 0, or -1 with one line in msg (nothing recorded). */
int sweep_plan_record(const sweep_plan *plan, store *db, char *msg, size_t msg_size);

/* The last speed [m/s] studied for combination c (its campaign's fastest); a permissible speed above it
 * was found by simulating beyond the study's speeds (or in proportion, for a model linear in v). */
double sweep_plan_top_speed(const sweep_plan *plan, size_t c);

/* The conversion of free point i from the fixed point at its speed (seed Eqs. 2.1, 6.6, 6.7). Returns 0,
 * or -1 when i is not a free point or an impact is missing or not convertible. */
int sweep_plan_conversion(const sweep_plan *plan, size_t i, store_conversion_row *row);

/* Most free combinations sweep_plan_free_of lists for one fixed combination. */
#define SWEEP_PLAN_MAX_FREE CASES_MAX_FREE_MASSES

/* The free combinations of fixed combination f (its set-up's free masses), by increasing free mass (at most
 * SWEEP_PLAN_MAX_FREE), into out; their number. */
size_t sweep_plan_free_of(const sweep_plan *plan, size_t f, size_t *out);

/* The peak force [N] of `method` at point i: its simulated peak (fixed, free) or its conversion (the two
 * converted methods); NAN when unknown. */
double sweep_plan_force(const sweep_plan *plan, size_t i, store_method method);

#endif
