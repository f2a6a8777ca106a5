/* explorer/report/uncertainty_report.h: what a study's Monte Carlo samples (`uncertainty:`) say per set-up
 * and method - the spread of the permissible speed and how often a conversion is conservative - as
 * uncertainty.csv, summary.json's "uncertainty" and a table of report.html.
 *
 * A group is a combination without its sample: robot, payload, device, body area, free mass and `vary:`
 * point. For each group and method the permissible speeds of samples 1..n (the design's A rows; a Sobol'
 * design's extra rows are not among them) give the 5th, 50th and 95th percentiles (GSL, by interpolation
 * between order statistics) and, for the two conversions, P(conservative): the share of samples whose
 * converted speed is at most the same sample's free one (the store's `conservative`), of those where both
 * are known. */
#ifndef EXPLORER_UNCERTAINTY_REPORT_H
#define EXPLORER_UNCERTAINTY_REPORT_H

#include <stdio.h>

#include <cjson/cJSON.h>

#include "explorer/store/store.h"
#include "explorer/study/layout.h"
#include "explorer/study/sweep_plan.h"

/* One group and method. */
typedef struct {
  size_t comb;           /* the group's combination of sample 1 (its set-up and free mass) */
  store_method method;
  size_t samples;        /* samples with a permissible speed: the percentiles are of these */
  size_t no_speed;       /* samples without one (above the search's limit, a failed search, a model
                            refused): left out of the percentiles, so said beside them */
  size_t extrapolated;   /* of `samples`, those found above the speeds studied */
  double p05, p50, p95;  /* [mm/s]; NAN without any */
  size_t compared;       /* conversions: samples with both speeds known */
  size_t conservative;   /* of them, conservative */
} uncrep_row;

/* Everything a study's samples say. */
typedef struct {
  size_t samples;        /* n of the study's design; 0: not an uncertainty study (no rows) */
  uncrep_row *rows;
  size_t count;
  size_t compared[2], conservative[2]; /* over the study: converted, converted_triangle */
  size_t no_speed, extrapolated;       /* over every row */
} uncrep_table;

/* Computes *t from the plan's samples and their speeds in db (t->samples 0 without samples). Returns 0,
 * or -1 with msg (out of memory, a store error). */
int uncrep_compute(const sweep_plan *plan, store *db, uncrep_table *t, char *msg, size_t msg_size);

/* Frees what t holds; NULL is allowed. */
void uncrep_free(uncrep_table *t);

/* Writes DIR/uncertainty.csv (whole or not at all): robot, payload_kg, device, body_area, free_mass_kg,
 * the plan's varied parameters, method, samples, speed_p05_mm_s, speed_p50_mm_s, speed_p95_mm_s,
 * p_conservative (empty but for the conversions). Returns 0, or -1 with msg. */
int uncrep_write_csv(const sweep_plan *plan, const uncrep_table *t, const char *dir, char *msg, size_t msg_size);

/* summary.json's "uncertainty": samples, seed, parameters and their distributions, p_conservative per
 * conversion over the study; NULL when t has no samples or out of memory. */
cJSON *uncrep_json(const cases_study *study, const uncrep_table *t);

/* report.html's section: the distributions and a table per group and method. */
void uncrep_html(FILE *f, const sweep_plan *plan, const uncrep_table *t, void (*esc)(FILE *, const char *));

/* Words for what the percentiles leave out (samples without a speed) or extrapolate, into out; returns their
 * length, 0 (out "") when every sample has a speed within the speeds studied. */
size_t uncrep_caveat(const uncrep_table *t, char *out, size_t size);

/* 1 when combination c's group and d's are the same (they differ at most in the sample). */
int uncrep_same_group(const cases_combination *c, const cases_combination *d);
/* 1 when c and d are of the same set-up (campaign, payload, device, body area, vary: point): they differ at
 * most in the sample and the free mass. Compared field by field, never bytewise (structs have padding). */
int uncrep_same_setup(const cases_combination *c, const cases_combination *d);

/* The combinations of the group of `first` (its sample 1) for samples 1..rows into index[0..rows)
 * (SWEEP_NONE where the plan has none, e.g. in another shard). */
void uncrep_group_index(const sweep_plan *plan, size_t first, size_t rows, size_t *index);

/* The parameters (mopt_id, table order, each once) some combination of the plan varies, into ids (room for
 * MOPT_COUNT); returns how many. */
size_t uncrep_plan_varied(const sweep_plan *plan, int *ids);

/* The CSV columns of a group: "robot,payload_kg,device,body_area,free_mass_kg" and the plan's varied
 * parameters; and the cells of combination c's group under them. */
void uncrep_setup_header(FILE *f, const sweep_plan *plan);
void uncrep_setup_cells(FILE *f, const sweep_plan *plan, const cases_combination *c);

/* Writes the rows of a plan's table (header included) to f; returns 0 (a write error shows in f's flag). */
typedef int (*uncrep_csv_rows)(FILE *f, const sweep_plan *plan, const void *table);

/* Writes DIR/`file` whole or not at all with rows(f, plan, table): the CSVs of the uncertainty tables.
 * Returns 0, or -1 with msg. */
int uncrep_write_table(const sweep_plan *plan, const void *table, layout_file file, uncrep_csv_rows rows, const char *dir,
                       char *msg, size_t msg_size);

/* A CSV number: the shortest %g that reads back to the same double; nothing for a non-finite one. */
void uncrep_cell(FILE *f, double x);

/* "uniform [0, 5] N", "normal_relative 0.1": parameter p's distribution, into out. */
void uncrep_describe(const cases_uncertain *p, char *out, size_t size);

#endif
