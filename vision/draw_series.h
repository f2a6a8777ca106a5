/* vision/draw_series.h: the series of one laid-out axes as ops: lines, markers, error bars, areas, polygons,
 * histograms, heat-map pixels, contours and reference lines, in layers, with a warning for every point left
 * out. What their labels need is handed back, for vision/draw_labels.h to place once all data are drawn.
 * Internal to the drawing of vision/; figure pixels.
 */
#ifndef VIS_DRAW_SERIES_H
#define VIS_DRAW_SERIES_H

#include <stddef.h>

#include "vision/draw_ctx.h"

/* A reference line drawn inside the plot, whose text is still to be placed. */
typedef struct {
  const vis_series *s;
  vis_text_line *text;
  double px; /* pixel position of the line (x for vlines, y for hlines) */
} vis_refline;

/* The value of a contour level to write where its line is at mid-length. */
typedef struct {
  vis_point at;
  double angle;
  vis_text_line *text;
} vis_contour_label;

/* What the series leave for the labels to place once all data are drawn (arrays in the drawing's arena). */
typedef struct {
  vis_refline *refs;           /* reference lines inside the plot, in the order of the series */
  size_t ref_count;
  vis_contour_label *contours; /* contour labels and the colours of their lines */
  vis_color *contour_color;
  int contour_count;
} vis_series_labels;

/* Draws the series of L->ax in layers (heat maps; areas and bars; polygons and contours; reference lines;
 * error bars; lines), then all markers on top, and fills *labels (arrays in the drawing's arena). 0 when
 * out of memory (the drawing has failed). */
int vis_draw_series(vis_ctx *c, vis_layout *L, vis_series_labels *labels);
/* The colour of z on the colour map of heat-map series s (non-finite z: no_data). */
vis_color vis_heat_color(const vis_series *s, double z, vis_color no_data);

#endif
