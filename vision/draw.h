/* vision/draw.h: what the public calls (chart.c) ask of the drawing. Each call lays the figure out afresh
 * from the model (vision/figure.h), builds the display list (vision/internal.h) and leaves the model as it
 * was but for fig->message. Internal to vision/; C only.
 */
#ifndef VIS_DRAW_H
#define VIS_DRAW_H

#include <stddef.h>

#include "vision/figure.h"
#include "vision/internal.h"
#include "vision/ticks.h"

/* What one drawing produces from its display list: each pointer pair that is not NULL gets malloc'd bytes
 * and their number (RGB rows, PNG, SVG text); visit (may be NULL) is shown the display list first. */
typedef struct {
  unsigned char **rgb, **png, **svg;
  size_t *rgb_size, *png_size, *svg_size;
  void (*visit)(const vis_op *ops, size_t count, void *context);
  void *visit_context;
} vis_draw_outputs;

/* Lays the figure out once and turns the display list into every output asked for (on error none is
 * left allocated). Writes the warnings, or the error, into fig->message. */
vis_status vis_draw_figure(vis_figure *fig, const vis_draw_outputs *out);

/* The plot rectangle (rect: left, top, right, bottom [px]) and the transforms of ax as the next drawing will
 * lay it out. */
vis_status vis_draw_axes_geometry(vis_axes *ax, double rect[4], vis_transform *x_map, vis_transform *y_map);

/* Lays the figure out and builds its display list, as a drawing would, and hands it to visit (ops live until
 * visit returns); nothing is rendered. For tests that check what a chart draws where. */
vis_status vis_draw_visit(vis_figure *fig, void (*visit)(const vis_op *ops, size_t count, void *context),
                          void *context);

/* The boxes (left, top, right, bottom [px]) of the labels, legend and notes placed inside the plot of ax in
 * the next drawing: up to max of them into boxes, their number into *count. For tests. */
vis_status vis_draw_axes_labels(vis_axes *ax, double (*boxes)[4], size_t max, size_t *count);

#endif
