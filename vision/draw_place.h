/* vision/draw_place.h: where labels may go. What an axes draws is marked in a coarse occupancy grid of its
 * layout (VIS_OCC_CELL px cells, weighted by what a label would hide there); a label (reference-line text,
 * contour value, legend, note) tries a short list of candidate boxes and takes the cheapest: the fewest data
 * covered, no label already placed touched, inside the plot. Internal to the drawing of vision/; boxes and
 * points in figure pixels.
 */
#ifndef VIS_DRAW_PLACE_H
#define VIS_DRAW_PLACE_H

#include "vision/draw_ctx.h"

enum { VIS_OCC_CELL = 4 }; /* px */
/* Occupancy weights per cell: what a label would hide there. Filled areas matter least; histogram bars are
 * data (a note over the tallest bar hides it). */
enum { VIS_OCC_AREA = 1, VIS_OCC_BAR = 20, VIS_OCC_CONTOUR = 15, VIS_OCC_LINE = 30, VIS_OCC_REFERENCE = 30, VIS_OCC_MARKER = 40 };

/* The occupancy grid of L over its plot, empty; out of memory fails the drawing (and nothing is marked). */
void vis_occ_init(vis_ctx *c, vis_layout *L);
/* Adds weight to the cell of (x, y) (nothing when not finite or outside the plot). */
void vis_occ_cell(vis_layout *L, double x, double y, int weight);
/* Adds weight along the segment, clipped to the plot. */
void vis_occ_segment(vis_layout *L, double x0, double y0, double x1, double y1, int weight);
/* Adds weight to every cell of the part of b inside the plot. */
void vis_occ_box(vis_layout *L, vis_box b, int weight);
/* The sum of the weights under b (0 without a grid). */
double vis_occ_score(const vis_layout *L, vis_box b);

/* Cost of putting a label whose text covers b and its halo b grown by pad: the data under the halo, and
 * hard penalties for leaving the plot (1e7) or touching another label (1e6 each). */
double vis_place_cost(const vis_layout *L, vis_box b, double pad);
/* Records b as taken, for later labels to keep clear of (at most VIS_MAX_PLACED boxes are kept). */
void vis_place(vis_layout *L, vis_box b);
/* Index of the cheapest of n candidates (ties: the earliest) padded by pad, plus penalty[k] (penalty may be
 * NULL); *cost_out (may be NULL) gets its cost. */
int vis_best_candidate(const vis_layout *L, const vis_box *cand, int n, double pad, const double *penalty,
                       double *cost_out);

#endif


