/* explorer/report/sobol_report.h: what drives conservativeness - Sobol' first-order and total indices of
 * the converted speed's error against the free one, per set-up and free mass, from an uncertainty study's
 * Saltelli design (`sobol: true`; explorer/study/uncertainty.h has the estimators), as sobol.csv,
 * summary.json's "sobol" and a bar chart per set-up.
 *
 * The output of sample k is y = v_conv / v_free - 1 (the converted permissible speed's relative error
 * against the same sample's free one; > 0: the conversion allows more than the free PFMD, not conservative),
 * for the conversion with p and with p_app. S_i: the share of y's variance parameter i explains alone; ST_i:
 * with its interactions. Samples without both speeds are left out (`rows_used`). */
#ifndef EXPLORER_SOBOL_REPORT_H
#define EXPLORER_SOBOL_REPORT_H

#include <stdio.h>

#include <cjson/cJSON.h>

#include "explorer/store/store.h"
#include "explorer/study/sweep_plan.h"

/* One group (a free combination without its sample) and conversion. */
typedef struct {
  size_t comb;          /* the group's sample-1 combination */
  store_method method;  /* converted or converted_triangle */
  int ok;               /* 0: too few usable rows (indices NAN) */
  size_t used;          /* rows of the design used */
  double mean, variance; /* of y */
  double first[CASES_MAX_UNCERTAIN], total[CASES_MAX_UNCERTAIN];
} sobrep_row;

/* A study's indices; count 0 without a Sobol' design. */
typedef struct {
  const cases_uncertainty *design;
  sobrep_row *rows;
  size_t count;
} sobrep_table;

/* Computes *t from the plan's samples (all n (d + 2) rows of the design) and their speeds in db. Returns 0,
 * or -1 with msg. */
int sobrep_compute(const sweep_plan *plan, store *db, sobrep_table *t, char *msg, size_t msg_size);

/* Frees what t holds; NULL is allowed. */
void sobrep_free(sobrep_table *t);

/* Writes DIR/sobol.csv (nothing without indices): the group's columns as uncertainty.csv, method, output,
 * rows_used, variance, parameter, first_order, total. Returns 0, or -1 with msg. */
int sobrep_write_csv(const sweep_plan *plan, const sobrep_table *t, const char *dir, char *msg, size_t msg_size);

/* summary.json's "sobol": per group and conversion its indices by parameter; NULL without any. */
cJSON *sobrep_json(const sweep_plan *plan, const sobrep_table *t);

#endif
