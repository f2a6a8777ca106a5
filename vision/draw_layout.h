/* vision/draw_layout.h: ranges and layout. The range of each axis comes from what its series cover (padded,
 * kept at a zero or a baseline they stand on, grids tight, flat heat-map cells half a cell beyond) unless
 * given; then the figure title, each axes' cell, title, axis labels, tick labels, legend, colour bar and
 * notes below take their room and the plot rectangle is what is left. Internal to the drawing of vision/;
 * figure pixels.
 */
#ifndef VIS_DRAW_LAYOUT_H
#define VIS_DRAW_LAYOUT_H

#include <stddef.h>

#include "vision/draw_ctx.h"

/* Where the grid of axes starts, below the figure title: sets c->fig_title and c->top. */
void vis_layout_figure_top(vis_ctx *c);
/* Lays ax out into *L (zeroed first) with the legend at `legend` and, when notes_below, the notes under the
 * plot: ranges, ticks and their labels, texts, the plot rectangle, the transforms and the colour bar.
 * Returns VIS_OK, or the status of a range that ticks or a transform cannot take. */
vis_status vis_layout_axes(vis_ctx *c, vis_layout *L, vis_axes *ax, vis_legend_position legend, int notes_below);
/* Top of the x-axis label (and the bottom of the tick labels) of the laid-out axes [px]. */
double vis_x_label_top(const vis_ctx *c, const vis_layout *L);

/* The outer edges of the flat cells around the usable grid points of g (half a cell beyond the first and
 * the last; geometric halves on a log axis); NaN when fewer than two points are usable. */
void vis_cell_bounds(vis_scale sc, const double *g, size_t n, double *lo, double *hi);

/* The lines of a note (at most 32) and the size of its box [px]. */
typedef struct {
  vis_text_line *lines[32];
  int count;
  double row, pad, w, h;
} vis_note_box;

/* Splits the text of note s at "\n" and measures its lines and box into *nb. */
void vis_measure_note(vis_ctx *c, const vis_series *s, vis_note_box *nb);

#endif
