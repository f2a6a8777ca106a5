/* explorer/study/layout.h: the layout of a study's output folder, defined once.
 *
 *   DIR/results.sqlite          the results store (every scenario, impact, conversion and speed)
 *   DIR/results.csv             one row per scenario
 *   DIR/permissible_speeds.csv  one row per configuration and method
 *   DIR/summary.json            the study's figures
 *   DIR/report.html             the report; its images come from DIR/charts/
 *   DIR/uncertainty.csv         an uncertainty study's percentiles and P(conservative) per set-up and method
 *   DIR/sobol.csv               its Sobol' indices (with `sobol: true`)
 *   DIR/p_conservative_map.csv  its P(conservative) per set-up, free mass, speed and conversion
 *   DIR/results.lock            held (flock) by the sweep writing into DIR, with its process ID
 *   DIR/charts/NAME.png         the charts
 *   DIR/COMPANION/...           each companion study, with the same layout
 *
 * Every function writes a path into out (out_size bytes) and returns 0, or -1 when it does not fit.
 */
#ifndef EXPLORER_LAYOUT_H
#define EXPLORER_LAYOUT_H

#include <stddef.h>

#include "explorer/study/cases.h"

/* The files of an output folder. */
typedef enum {
  LAYOUT_STORE,        /* results.sqlite */
  LAYOUT_RESULTS_CSV,  /* results.csv */
  LAYOUT_SPEEDS_CSV,   /* permissible_speeds.csv */
  LAYOUT_SUMMARY,      /* summary.json */
  LAYOUT_REPORT,       /* report.html */
  LAYOUT_LOCK,         /* results.lock */
  LAYOUT_UNCERTAINTY_CSV, /* uncertainty.csv */
  LAYOUT_SOBOL_CSV,    /* sobol.csv */
  LAYOUT_P_CONSERVATIVE_CSV /* p_conservative_map.csv */
} layout_file;

/* The name of `file` inside its folder ("results.sqlite"); never NULL. */
const char *layout_file_name(layout_file file);

/* DIR/NAME of `file`. */
int layout_path(const char *dir, layout_file file, char *out, size_t out_size);

/* DIR/charts/NAME of the chart `name` ("error_histograms.png"). */
int layout_chart_path(const char *dir, const char *name, char *out, size_t out_size);

/* DIR/COMPANION, the output folder of a companion study. */
int layout_companion_dir(const char *dir, const cases_study *companion, char *out, size_t out_size);

#endif
