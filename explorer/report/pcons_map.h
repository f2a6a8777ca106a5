/* explorer/report/pcons_map.h: where over impact speed x free mass the conversion is conservative, over an
 * uncertainty study's samples - P(conservative) per set-up, free mass, speed and conversion (p, p_app), as
 * p_conservative_map.csv and a chart per set-up beside sample 1's Δx_rel map (charts.h).
 *
 * A set-up is a fixed combination without its sample (uncrep_same_setup). At each of its free masses and
 * speeds, P(conservative) is the share of samples 1..n (the design's A rows; a Sobol' design's extra rows
 * are not among them) whose conversion at that scenario is conservative (store_conversion_conservative:
 * F_conv >= F_free), of those samples whose conversion there is known; a cell with none known has no value
 * (NAN, an empty cell, grey in the chart), never 0. The conversions are the plan's (sweep_plan_conversion). */
#ifndef EXPLORER_PCONS_MAP_H
#define EXPLORER_PCONS_MAP_H

#include <stddef.h>

#include "explorer/study/sweep_plan.h"

/* Most free masses of a set-up's map (as the charts: sweep_plan_free_of). */
#define PCMAP_MAX_MASSES SWEEP_PLAN_MAX_FREE

/* One set-up: its grid of free masses (rows) by speeds (columns) and the counts of each cell. */
typedef struct {
  size_t fixed;                        /* the set-up's fixed combination of sample 1 */
  size_t masses;                       /* free masses, 1..PCMAP_MAX_MASSES */
  size_t free_comb[PCMAP_MAX_MASSES];  /* each mass's free combination of sample 1, by increasing mass */
  size_t speeds;                       /* speeds of the grid (sample 1's of the first free mass) */
  double *speed_mm_s;                  /* [speeds] */
  size_t *compared[2];    /* [mass * speeds + speed]: samples whose conversion with p (0), p_app (1) is known */
  size_t *conservative[2];/* of them, conservative */
} pcmap_setup;

/* A study's maps; count 0 for a study without samples. */
typedef struct {
  size_t samples;        /* n of the design (0: not an uncertainty study) */
  pcmap_setup *setups;
  size_t count;
} pcmap_table;

/* Computes *t from the plan's conversions (every impact known: after the sweep). Returns 0, or -1 with msg
 * (out of memory). */
int pcmap_compute(const sweep_plan *plan, pcmap_table *t, char *msg, size_t msg_size);

/* Frees what t holds; NULL is allowed. */
void pcmap_free(pcmap_table *t);

/* P(conservative) of cell (mass, speed) of s by conversion (0: p, 1: p_app); NAN when no sample is known. */
double pcmap_share(const pcmap_setup *s, int conversion, size_t mass, size_t speed);

/* The set-up of t whose sample-1 fixed combination is `fixed`, or NULL (t may be NULL). */
const pcmap_setup *pcmap_find(const pcmap_table *t, size_t fixed);

/* Writes DIR/p_conservative_map.csv (whole or not at all; nothing without samples): the set-up's columns as
 * uncertainty.csv (free_mass_kg among them), speed_mm_s, method, samples_compared, samples_force_conservative,
 * p_force_conservative (empty when no sample is known). "force": at the cell's speed, F_conv >= F_free;
 * uncertainty.csv's p_conservative compares the permissible speeds instead (converted <= free), so the two
 * differ where a conversion is conservative at the limit but not at every speed. Returns 0, or -1 with msg. */
int pcmap_write_csv(const sweep_plan *plan, const pcmap_table *t, const char *dir, char *msg, size_t msg_size);

#endif
