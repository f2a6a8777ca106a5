/* vision/draw_ctx.h: what every draw_*.c file works on: the context of one drawing (vis_ctx: the display
 * list being built, its arena, the warnings, the first failure), the layout of one axes (vis_layout: cell,
 * plot rectangle, ranges, ticks, legend, occupancy grid, labels placed), boxes, and the calls that append
 * display-list ops (vision/internal.h). Internal to the drawing of vision/; C only.
 *
 * Coordinates are figure pixels (x to the right, y down). Points and text lines live in the context's arena,
 * the ops in its display list, until the drawing ends. Nothing here returns an error: the first failure (no memory, text the
 * backend cannot measure) is recorded in the context, later calls do no harm, and the drawing reports it.
 */
#ifndef VIS_DRAW_CTX_H
#define VIS_DRAW_CTX_H

#include <stddef.h>

#include "vision/figure.h"
#include "vision/internal.h"
#include "vision/ticks.h"

enum { VIS_MAX_PLACED = 256 }; /* label boxes of one axes that later labels keep clear of */

/* A rectangle [px]: left, top, right, bottom. */
typedef struct {
  double l, t, r, b;
} vis_box;

/* One axes as laid out for this drawing, and what its drawing has placed so far. */
typedef struct {
  vis_axes *ax;
  vis_box cell, plot;
  int has_data;
  double lo[2], hi[2];
  vis_transform tf[2];
  vis_ticks ticks[2];
  vis_text_line *tick_text[2][VIS_TICKS_MAX];
  vis_text_line *title, *label[2];
  double x_tick_ascent; /* common ascent of the x tick labels, so they share a baseline */
  /* colour bar */
  const vis_series *heat;
  vis_box bar;
  vis_transform bar_tf;
  vis_ticks bar_ticks;
  vis_text_line *bar_tick_text[VIS_TICKS_MAX];
  vis_text_line *bar_label;
  double bar_tick_width;
  /* legend */
  vis_legend_position legend; /* where it goes in this drawing (BEST may have become BELOW) */
  double legend_cost;         /* data an inside legend covers */
  int legend_cols, legend_rows;
  double legend_entry_w;      /* one column of a BELOW legend */
  int notes_below;            /* 1: notes go under the x label (and legend) instead of inside */
  double notes_h;             /* their height when below */
  double note_cost;           /* the most data an inside note covers */
  size_t legend_count;
  const vis_series **legend_series;
  vis_text_line **legend_text;
  double legend_w, legend_h, legend_row;
  /* occupancy and placed labels */
  unsigned short *occ;
  int occ_w, occ_h;
  vis_box placed[VIS_MAX_PLACED];
  int placed_count;
} vis_layout;

/* One drawing of a figure. */
typedef struct {
  vis_figure *fig;
  const vis_theme *th;
  vis_arena arena;
  vis_display_list dl;
  vis_op scratch;
  int failed;
  vis_status fail_status;
  char warn[1024];
  size_t warn_len;
  vis_text_line *fig_title;
  double top; /* where the grid of axes starts */
} vis_ctx;

/* v limited to lo..hi. */
double vis_clamp(double v, double lo, double hi);
/* A line width w [px] as a stroke thickness: 0 (no line) for w <= 0, else 1..50. */
int vis_line_px(double w);

/* Appends a warning (printf-style) to the message of the drawing, "; " between two; dropped when full. */
void vis_warn(vis_ctx *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Records st as the failure of the drawing unless one is recorded already. */
void vis_ctx_fail(vis_ctx *c, vis_status st);

/* A new zeroed op of kind at the end of the display list (alpha 1, the theme's font). Never NULL: when out
 * of memory a scratch op that is not in the list. */
vis_op *vis_push_op(vis_ctx *c, vis_op_kind kind);
/* Room for n points (at least one) in the arena; NULL when out of memory. */
vis_point *vis_points(vis_ctx *c, size_t n);
/* Markup text s (NULL: "") laid out at cap height size [px] with stroke thickness [px]. Never NULL: an empty
 * line when it fails. */
vis_text_line *vis_ctx_text(vis_ctx *c, const char *s, double size, int thickness);
/* The height of a text line: ascent + descent [px]. */
double vis_text_height(const vis_text_line *t);

/* Clips the ops that follow to b; b NULL: to the whole canvas again. */
void vis_emit_clip(vis_ctx *c, const vis_box *b);
/* Text t (NULL or empty: nothing) with the top-left of its box at (x, y); rotated: 90 deg anticlockwise. */
void vis_emit_text(vis_ctx *c, const vis_text_line *t, double x, double y, int rotated, vis_color color);
/* The polyline of n points p (in the arena, kept by the op), closed back to the first when `closed`,
 * thickness [px]. */
void vis_emit_polyline(vis_ctx *c, const vis_point *p, size_t n, int closed, vis_color color, int thickness);
/* The polygon of n points p (in the arena, kept by the op) filled with color at alpha (0..1). */
void vis_emit_fill(vis_ctx *c, const vis_point *p, size_t n, vis_color color, double alpha);
/* The RGBA image rgba (w x h pixels, in the arena) with its top-left pixel at (ix, iy). */
void vis_emit_image(vis_ctx *c, const unsigned char *rgba, int ix, int iy, int w, int h);
/* Writes color as one opaque RGBA pixel at o (4 bytes), for vis_emit_image. */
void vis_put_pixel(unsigned char *o, vis_color color);
/* Box b filled with color at alpha (0..1). */
void vis_emit_box_fill(vis_ctx *c, vis_box b, vis_color color, double alpha);
/* The outline of box b, thickness [px]. */
void vis_emit_box_outline(vis_ctx *c, vis_box b, vis_color color, int thickness);
/* The segment (x0, y0)-(x1, y1), thickness [px]. */
void vis_emit_segment(vis_ctx *c, double x0, double y0, double x1, double y1, vis_color color, int thickness);

/* Clips the segment (x0, y0)-(x1, y1) to b in place (Liang-Barsky); 0 when nothing of it is left. */
int vis_clip_segment(vis_box b, double *x0, double *y0, double *x1, double *y1);
/* 1 when (x, y) is finite and inside the plot of L, with half a pixel to spare. */
int vis_inside_plot(const vis_layout *L, double x, double y);

#endif
