/* vision/draw_frame.h: what frames the data of one laid-out axes: the grid lines, the frame with its ticks
 * and tick labels, the axis labels and the title, and the colour bar of a heat map. Internal to the drawing
 * of vision/; figure pixels.
 */
#ifndef VIS_DRAW_FRAME_H
#define VIS_DRAW_FRAME_H

#include "vision/draw_ctx.h"

/* Light lines at the major ticks (lighter ones at the minor ticks of a log axis) when the axes has a grid. */
void vis_draw_grid(vis_ctx *c, vis_layout *L);
/* The frame of the plot, the ticks and their labels (minor ticks on log axes), the axis labels and title. */
void vis_draw_frame_and_ticks(vis_ctx *c, vis_layout *L);
/* The colour bar of the heat map of L, with its ticks and label; nothing when L has none. */
void vis_draw_colorbar(vis_ctx *c, vis_layout *L);

#endif


