/* vision/draw_labels.h: label placement. Text annotations, reference-line labels, contour values, the legend
 * and notes each go where they overlap no label already placed and cover the fewest data
 * (vision/draw_place.h), with a translucent halo where they cross data; a legend or note asked to go
 * outside the plot goes right of it or under the x label. Internal to the drawing of vision/; figure pixels.
 */
#ifndef VIS_DRAW_LABELS_H
#define VIS_DRAW_LABELS_H

#include "vision/draw_ctx.h"
#include "vision/draw_series.h"

/* The labels inside the plot, once all data are drawn: fixed texts first, then the boxes with few possible
 * places (an inside legend, inside notes), the labels that can slide along their lines (labels->refs,
 * sorted here) last. Records in L what an inside legend and notes cover (legend_cost, note_cost). */
void vis_place_labels_inside(vis_ctx *c, vis_layout *L, vis_series_labels *labels);
/* The legend and notes that go outside the plot: right of it, or below the x label. */
void vis_place_labels_outside(vis_ctx *c, vis_layout *L);

#endif


