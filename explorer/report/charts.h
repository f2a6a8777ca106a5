/* explorer/report/charts.h: what the explorer draws (vision/ draws it) and where the chart files go.
 *
 * A sweep writes into DIR/charts/: one force–speed chart per free configuration (seed Figs. 4, 10), one
 * overview per PFMD set-up with every free mass (Fig. 2), the error histograms of the study (Figs. 7, 9),
 * one conservativeness map per set-up with two or more free masses (Δx_rel over speed x free mass, from
 * the simulations), and the sensitivity curves of the formula (Figs. 5, 6). Of an uncertainty study's
 * samples only sample 1 gets a conservativeness map, beside the set-up's map of P(conservative) over all
 * samples (pcons_map.h), and the Sobol' bar charts. Each chart is drawn once and
 * written as PNG and/or SVG (same name, ".svg"), as the formats say. Files are written whole or not at all.
 */
#ifndef EXPLORER_CHARTS_H
#define EXPLORER_CHARTS_H

#include <signal.h>
#include <stddef.h>

#include "explorer/report/pcons_map.h"
#include "explorer/report/sobol_report.h"
#include "explorer/store/store.h"
#include "explorer/study/sweep_plan.h"
#include "physics/trace.h"

/* Longest chart file name (without folder), with its NUL. */
#define CHARTS_NAME_SIZE 200

/* The chart file names below are made of the set-up's robot, payload, device and body area. A robot or
 * device name is kept as it is when it has only letters, digits, '.', '-' and '_' and at most 47 of them
 * ("force_speed_UR10e_10.2kg_PRMS_area8_free15kg.png"); otherwise its other characters become '_', it is
 * cut to 38 and "-" and 8 hex digits of a hash of the whole name follow, so that "PRMS?" and "PRMS!", or
 * two names that differ after their 47th character, get different files. */

/* File name (in charts/) of the force–speed chart of combination c. */
void charts_force_speed_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]);

/* File name (in charts/) of the overview of the set-up of fixed combination c: the fixed PFMD, and the
 * free PFMD and its conversion with p for every free mass (seed Fig. 2). */
void charts_overview_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]);

/* Number of free combinations of fixed combination `fixed` (a map needs 2, an overview 1). */
size_t charts_free_mass_count(const sweep_plan *plan, size_t fixed);

/* File name (in charts/) of the conservativeness map of the set-up of fixed combination c. */
void charts_map_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]);

/* File name (in charts/) of the P(conservative) map of the set-up of fixed combination c, an uncertainty
 * study's (explorer/report/pcons_map.h). */
void charts_p_map_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]);

/* 1 when set-up s (may be NULL) gets a P(conservative) map: as a conservativeness map, two free masses or
 * more and 2 to 256 speeds. */
int charts_has_p_map(const sweep_plan *plan, const pcmap_setup *s);

/* File name (in charts/) of the Sobol' indices of the set-up of combination c (explorer/report/charts_sobol.c). */
void charts_sobol_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]);

/* Chart formats, a bit set: the PNG raster (OpenCV), the SVG drawn from the same display list. */
enum { CHARTS_PNG = 1, CHARTS_SVG = 2 };

/* Reads "png", "svg" or "both" into *formats. Returns 0, or -1 for any other text (text may be NULL). */
int charts_format_parse(const char *text, int *formats);

/* How to draw the charts of a sweep. Fill with charts_sweep_options_default(). */
typedef struct {
  int threads;                  /* drawing threads; 0: OpenMP's default */
  int formats;                  /* CHARTS_PNG and/or CHARTS_SVG */
  volatile sig_atomic_t *stop;  /* when set (e.g. by SIGINT), no further chart is started; may be NULL */
  void (*on_chart)(void *context); /* called after each chart, one call at a time; may be NULL */
  void *context;                /* passed to on_chart */
  const pcmap_table *p_map;     /* an uncertainty study's P(conservative) maps, drawn per set-up; may be NULL */
} charts_sweep_options;

/* Fills *options: one thread, SVG only (a PNG raster on request: README, "Charts"), no stop flag, no
 * callback, no P(conservative) maps. */
void charts_sweep_options_default(charts_sweep_options *options);

/* Number of charts charts_write_sweep draws for `plan` with `options`. */
size_t charts_sweep_count(const sweep_plan *plan, const charts_sweep_options *options);

/* Draws every chart of a sweep into dir/charts/ (the permissible speeds read from db). Refuses, before
 * drawing anything, a plan in which two charts would get the same file name. Sets *written (may be
 * NULL). Returns 0 (all drawn, or fewer when *options->stop was set), or -1 with one line in msg. */
int charts_write_sweep(const sweep_plan *plan, store *db, const char *dir, const charts_sweep_options *options,
                       size_t *written, char *msg, size_t msg_size);

/* Draws the bar chart of the Sobol' indices t (explorer/report/sobol_report.h; NULL or no rows: nothing) of
 * every set-up of an uncertainty study with a Saltelli design into dir/charts/; *written (may be NULL) gets
 * their number. Returns 0, or -1 with msg. */
int charts_write_sobol(const sweep_plan *plan, const sobrep_table *t, const char *dir, int formats, size_t *written,
                       char *msg, size_t msg_size);

/* Draws the sensitivity of the conversion (seed Figs. 5 and 6) as curves into dir/sensitivity_factor.png
 * and dir/sensitivity_apparent_mass.png (and/or .svg, as formats says) over m_H in [m_h_min, m_h_max] and
 * m_R* in [m_r_min, m_r_max] [kg], v in [v_min, v_max] [m/s] and p in [p_min, p_max] [N s]. Returns 0, or
 * -1 with msg. */
int charts_write_sensitivity(const char *dir, const double m_h[2], const double m_r[2], const double v[2],
                             const double p[2], int formats, char *msg, size_t msg_size);

/* The format a chart file name asks for by its extension: CHARTS_PNG for ".png", CHARTS_SVG for ".svg"
 * (either case), 0 for any other name (path may be NULL). */
int charts_path_format(const char *path);

/* Draws one impact trace (seed Fig. 8): force over time, t0 and t_max, the area p shaded and the triangle
 * p_app, into `path`, as PNG or SVG by its extension (charts_path_format; another name is refused). Returns 0,
 * or -1 with msg. */
int charts_write_trace(const char *path, const char *title, const phys_trace *trace,
                       const phys_trace_features *features, char *msg, size_t msg_size);

#endif
