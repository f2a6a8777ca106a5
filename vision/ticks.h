/* vision/ticks.h: axis ticks at round numbers and the data-to-pixel transform of an axis (linear or log).
 * Internal to vision/ (used by the drawing, by chart.c for vis_axes_data_to_pixel, by series.c and by
 * tests/vision); plain C, no OpenCV.
 *
 * Linear ticks sit at integer multiples of a 1-2-5 step (1, 2, 5 x 10^k); log ticks at 1-2-5 x 10^k when
 * the range spans at most three decades (and they fit), else at decades (every decade, or every 2nd, 3rd,
 * 5th... when many are visible); a range inside one decade without two such values gets linear ticks.
 * Labels are text in the markup of vision/chart.h ("10^{3}", "2.5x10^{-6}").
 */
#ifndef VIS_TICKS_H
#define VIS_TICKS_H

#include <stddef.h>

#include "vision/types.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { VIS_TICKS_MAX = 64, VIS_MINOR_TICKS_MAX = 128, VIS_TICK_LABEL_SIZE = 40 };

/* Ticks of one axis. */
typedef struct {
  int count;                                       /* major ticks, in increasing order */
  double value[VIS_TICKS_MAX];                     /* their data values */
  char label[VIS_TICKS_MAX][VIS_TICK_LABEL_SIZE];  /* their labels (markup) */
  int minor_count;                                 /* minor ticks (log axes: 2..9 x 10^k) */
  double minor[VIS_MINOR_TICKS_MAX];
  double step;  /* linear: the spacing; log: decades between majors (0 when 1-2-5 or linear fallback) */
} vis_ticks;

/* The smallest 1, 2 or 5 x 10^k that is >= raw (raw > 0 and finite); NaN otherwise. */
double vis_nice_step(double raw);

/* Ticks of [lo, hi] (finite, lo < hi) with at most max_ticks (2..VIS_TICKS_MAX) majors: the smallest 1-2-5
 * step that gives no more than max_ticks. When that step leaves a single tick, the next finer step is taken
 * if it gives at most max_ticks + 1 (an axis with one labelled tick cannot be read). Returns VIS_OK or
 * VIS_ERR_INVALID (bad range or count). */
vis_status vis_ticks_linear(double lo, double hi, int max_ticks, vis_ticks *ticks);

/* Ticks of [lo, hi] (0 < lo < hi, finite) on a log axis, at most max_ticks majors. Returns VIS_OK,
 * VIS_ERR_LOG_DOMAIN (lo <= 0) or VIS_ERR_INVALID. */
vis_status vis_ticks_log(double lo, double hi, int max_ticks, vis_ticks *ticks);

/* vis_ticks_linear or vis_ticks_log by scale. */
vis_status vis_ticks_make(vis_scale scale, double lo, double hi, int max_ticks, vis_ticks *ticks);

/* Writes v with `decimals` digits after the point ("-0" written as "0"). */
void vis_format_fixed(double v, int decimals, char *buf, size_t size);

/* Writes v compactly with up to 4 significant digits ("0.25", "-3", "1.5e-07"); for contour labels. */
void vis_format_short(double v, char *buf, size_t size);

/* The map of one axis from data to pixels: data lo..hi (log10 of them on a log axis) to pixels p0..p1. */
typedef struct {
  vis_scale scale;
  double lo, hi;  /* data range */
  double p0, p1;  /* pixels of lo and hi (p1 < p0 for a y axis: pixel rows grow downwards) */
  double t0, t1;  /* lo, hi after the scale's transform */
} vis_transform;

/* Sets up t; returns VIS_OK, VIS_ERR_INVALID (non-finite or lo >= hi or p0 == p1) or VIS_ERR_LOG_DOMAIN. */
vis_status vis_transform_init(vis_transform *t, vis_scale scale, double lo, double hi, double p0, double p1);

/* The pixel of data value v; NaN when v is not finite or not positive on a log axis. */
double vis_transform_to_pixel(const vis_transform *t, double v);

/* The data value at pixel p (inverse of vis_transform_to_pixel). */
double vis_transform_to_data(const vis_transform *t, double p);

/* 1 when v can be shown on an axis of this scale (finite, and > 0 on a log axis), else 0. */
int vis_scale_accepts(vis_scale scale, double v);

#ifdef __cplusplus
}
#endif

#endif
