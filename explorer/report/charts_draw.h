/* explorer/report/charts_draw.h: what the chart files of explorer/report/ share (internal to report/): the
 * permissible speeds read before drawing, the free masses of a set-up, axes with labels, and the saving of
 * a figure in the formats asked for (explorer/report/charts.h). The charts themselves: charts_force.c
 * (force over speed), charts_errors.c (histograms, conservativeness maps), charts_formula.c (sensitivity,
 * one trace); charts.c lists and draws them all.
 */
#ifndef EXPLORER_CHARTS_DRAW_H
#define EXPLORER_CHARTS_DRAW_H

#include <stddef.h>

#include "explorer/report/charts.h"
#include "explorer/report/pcons_map.h"
#include "explorer/store/method.h"
#include "vision/chart.h"

/* Figure size of a chart [px] (the theme is scaled to it: vision/chart.h). */
#define CHARTS_W 1600
#define CHARTS_H 1000

/* Permissible speeds [mm/s] of one combination by method, and whether each lies above the speeds studied
 * (store_speed_result.extrapolated). */
typedef struct {
  double v[STORE_METHOD_COUNT];
  int above[STORE_METHOD_COUNT];
} charts_speeds;

/* Says "out of memory" in msg; returns -1. */
int charts_out_of_memory(char *msg, size_t size);
/* A charts_save format bit: a chart file the user named (simulate/convert --chart), not a sweep's: files
 * beside it are the user's and stay; with CHARTS_SVG alone, `path` itself gets the SVG. */
enum { CHARTS_TRACE = 4 };

/* Draws fig once and writes it as `path` (PNG, name ending in ".png") and/or the same name ending in ".svg",
 * as formats says, each whole or not at all, and removes a sweep chart's file of the format not drawn (an
 * earlier run's, which report.html would show); frees fig. Returns 0 or -1 with msg. */
int charts_save(vis_figure *fig, const char *path, int formats, char *msg, size_t size);
/* New axes in cell (row, col) of fig with a title and axis labels (any may be NULL); NULL on failure. */
vis_axes *charts_axes(vis_figure *fig, int row, int col, const char *title, const char *x, const char *y);

/* The colour of the j-th free mass in an overview: never the fixed PFMD's nor the limit's. */
vis_color charts_mass_color(size_t j);

/* The charts (each returns 0, or -1 with msg; path is the PNG's). */
int charts_draw_force_speed(const sweep_plan *p, const charts_speeds *speeds, size_t c, const char *path,
                            int formats, char *msg, size_t size);
int charts_draw_overview(const sweep_plan *p, const charts_speeds *speeds, size_t f, const char *path, int formats,
                         char *msg, size_t size);
int charts_draw_histograms(const sweep_plan *p, const char *path, int formats, char *msg, size_t size);
/* Bin edges shared by the p and p_app histograms of one quantity (a[i], b[i], n each): the Freedman-Diaconis
 * width of both rounded down to 1-2-5 (wider when more than max edges would be needed), edges at its
 * multiples over all finite values. Returns their number (0: no finite value). */
size_t charts_error_edges(const double *a, const double *b, size_t n, double *edges, size_t max);
/* 1 when fixed combination f has a conservativeness map: two free masses or more, 2 to 256 speeds. */
int charts_has_map(const sweep_plan *p, size_t f);
int charts_draw_map(const sweep_plan *p, size_t f, const char *path, int formats, char *msg, size_t size);
/* The P(conservative) map of set-up s (pcons_map.h); 1 (nothing drawn) when s is NULL or has fewer than two
 * free masses or speeds. */
int charts_draw_p_map(const sweep_plan *p, const pcmap_setup *s, const char *path, int formats, char *msg,
                      size_t size);

#endif
