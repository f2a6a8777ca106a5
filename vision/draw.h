/* vision/draw.h: what the public calls (chart.c) ask of the drawing. Each call lays the figure out afresh
 * from the model (vision/figure.h), builds the display list (vision/internal.h) and leaves the model as it
 * was but for fig->message. Internal to vision/; C only.
 */
#ifndef VIS_DRAW_H
#define VIS_DRAW_H

#include <stddef.h>

#include "vision/figure.h"
#include "vision/ticks.h"

/* Lays the figure out and turns it into pixels: want_png 0 gives RGB rows, 1 gives PNG bytes (*out is
 * malloc'd, *out_size its size). Writes the warnings, or the error, into fig->message. */
vis_status vis_draw_figure(vis_figure *fig, int want_png, unsigned char **out, size_t *out_size);

/* The plot rectangle (rect: left, top, right, bottom [px]) and the transforms of ax as the next drawing will
 * lay it out. */
vis_status vis_draw_axes_geometry(vis_axes *ax, double rect[4], vis_transform *x_map, vis_transform *y_map);

/* The boxes (left, top, right, bottom [px]) of the labels, legend and notes placed inside the plot of ax in
 * the next drawing: up to max of them into boxes, their number into *count. For tests. */
vis_status vis_draw_axes_labels(vis_axes *ax, double (*boxes)[4], size_t max, size_t *count);

#endif
