/* vision/draw_path.h: lines and markers in pixels: polylines clipped to the plot and broken at non-finite
 * points, dashes, filled polygons clipped to the plot, and the marker shapes. What they draw inside an
 * axes is marked in its occupancy grid (vision/draw_place.h) so that labels keep clear of it. Internal to
 * the drawing of vision/; points in figure pixels. No memory fails the drawing (vis_ctx_fail).
 */
#ifndef VIS_DRAW_PATH_H
#define VIS_DRAW_PATH_H

#include <stddef.h>

#include "vision/draw_ctx.h"

/* The dashes of line style ls at width w [px] into pat (room for 4): on, off, on, off ... lengths [px].
 * Returns their number; 0 for a solid line. */
int vis_dash_pattern(vis_line_style ls, double w, double *pat);
/* A chain of n points, already clipped, solid or dashed as st says, thickness [px]; marks nothing. */
void vis_emit_chain(vis_ctx *c, const vis_point *ch, size_t n, const vis_style *st, int thickness);
/* A polyline (non-finite points break it) clipped to the plot of L, styled as st (nothing when it has no
 * line), marked as occupied with occ_weight. A point standing alone becomes a dot when dot_alone. */
void vis_emit_path(vis_ctx *c, vis_layout *L, const vis_point *pts, size_t n, const vis_style *st, int dot_alone,
                   int occ_weight);
/* The polygon pts filled with color at alpha, clipped to the plot of L; nothing for n < 3 or alpha <= 0. */
void vis_emit_polygon_fill(vis_ctx *c, vis_layout *L, const vis_point *pts, size_t n, vis_color color, double alpha);
/* The marker of st centred at (x, y) (nothing when st has none), marked in the occupancy of L; L NULL (a
 * legend swatch): not marked. */
void vis_emit_marker(vis_ctx *c, vis_layout *L, double x, double y, const vis_style *st);

#endif


