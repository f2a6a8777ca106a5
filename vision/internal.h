/* vision/internal.h: what the C side of vision/ hands the OpenCV adapter (vision/chart_opencv.cpp).
 *
 * The drawing (vision/draw.h and the draw_*.c files) lays a figure out in C and turns it into a display list
 * of primitives in pixel coordinates; the adapter only measures text and rasterises the list. Also the
 * arena, the text layout (text.c) and the colour maps (colormap.c) that the drawing builds the list with.
 * Not part of the public API.
 */
#ifndef VIS_INTERNAL_H
#define VIS_INTERNAL_H

#include <stddef.h>

#include "vision/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- arena: many small allocations freed at once ---- */

typedef struct vis_arena_block vis_arena_block;
typedef struct {
  vis_arena_block *head;
  int failed; /* 1 once an allocation failed */
} vis_arena;

/* size bytes, aligned for any type, zeroed; NULL (and failed set) when out of memory. */
void *vis_arena_alloc(vis_arena *arena, size_t size);
/* A copy of s (NULL for NULL). */
char *vis_arena_strdup(vis_arena *arena, const char *s);
/* Frees every block. */
void vis_arena_release(vis_arena *arena);

/* ---- display list ---- */

typedef struct {
  double x, y;
} vis_point;

typedef enum {
  VIS_RUN_TEXT = 0,  /* a printable-ASCII string drawn with the Hershey font */
  VIS_RUN_STROKE = 1 /* a polyline of a glyph the font lacks */
} vis_run_kind;

/* One piece of a line of text, placed relative to the left end of the baseline. A glyph the font lacks is
 * one or more STROKE runs; the first carries the glyph as text, so that a vector backend can write it. */
typedef struct {
  vis_run_kind kind;
  const char *text;        /* TEXT: printable ASCII; STROKE: the glyph's UTF-8 on its first stroke, else NULL */
  double scale;            /* TEXT: Hershey font scale */
  double x, y;             /* baseline-left of the run (STROKE: of its glyph) */
  double width;            /* advance of the run (STROKE: of its glyph) [px] */
  double size;             /* cap height of the run [px] (scripts are smaller) */
  const vis_point *points; /* STROKE: polyline points */
  size_t count;
} vis_text_run;

/* A laid-out line of text; width/ascent/descent in px, unrotated. */
typedef struct {
  vis_text_run *runs;
  size_t count;
  double width, ascent, descent;
  int thickness;
} vis_text_line;

typedef enum {
  VIS_OP_POLYLINE = 0, /* points, closed, thickness, colour; opaque, anti-aliased */
  VIS_OP_FILL = 1,     /* polygon points filled with colour at alpha */
  VIS_OP_CIRCLE = 2,   /* centre, radius; thickness 0: filled; colour at alpha */
  VIS_OP_TEXT = 3,     /* a text line with its box's top-left at (x, y); rotated: 90 deg anticlockwise */
  VIS_OP_IMAGE = 4,    /* RGBA pixels (A 0 or 255 blends) at integer (ix, iy), iw x ih */
  VIS_OP_CLIP = 5      /* later ops are clipped to (ix, iy, iw, ih); iw <= 0: the whole canvas */
} vis_op_kind;

typedef struct {
  vis_op_kind kind;
  vis_color color;
  double alpha;
  int thickness;
  const vis_point *points;
  size_t count;
  int closed;
  double x, y, radius; /* CIRCLE centre; TEXT top-left of the drawn box */
  const vis_text_line *text;
  int rotated;
  int font;
  const unsigned char *rgba;
  int ix, iy, iw, ih;
} vis_op;

typedef struct {
  vis_op *ops;
  size_t count, capacity;
} vis_display_list;

/* ---- the adapter (chart_opencv.cpp) ---- */

/* Width and height above/below the baseline [px] of printable-ASCII text at a Hershey scale. */
vis_status vis_backend_text_size(int font, double scale, int thickness, const char *ascii, double *width,
                                 double *ascent, double *descent);

/* Rasterises ops onto a width x height canvas of colour background: *out gets RGB rows (width*3 bytes
 * each), malloc'd; *out_size its size. */
vis_status vis_backend_render(const vis_op *ops, size_t count, int width, int height, vis_color background,
                              unsigned char **out, size_t *out_size, char *msg, size_t msg_size);

/* ---- PNG encoding (png.c, libpng) ---- */

/* Encodes w x h pixels of `channels` bytes (3: RGB, 4: RGBA; rows of w * channels bytes) as PNG: *out
 * malloc'd, *out_size its size. VIS_ERR_INVALID for bad arguments, VIS_ERR_NOMEM, VIS_ERR_BACKEND. */
vis_status vis_png_encode(const unsigned char *pixels, int w, int h, int channels, unsigned char **out,
                          size_t *out_size);

/* ---- the SVG backend (svg.c) ---- */

/* Writes ops as an SVG document of width x height px on background: *out malloc'd (NUL-terminated UTF-8),
 * *out_size its length. Text is <text> (one <tspan> per run, stretched to the raster's measured width), clip
 * rectangles are clipPaths, images embedded PNGs. */
vis_status vis_svg_render(const vis_op *ops, size_t count, int width, int height, vis_color background,
                          unsigned char **out, size_t *out_size, char *msg, size_t msg_size);

/* ---- text layout (text.c) ---- */

/* Lays out one line of markup text (see chart.h) at cap height cap_px; runs and strokes live in arena.
 * Returns NULL when out of memory or the backend fails. */
vis_text_line *vis_text_layout(vis_arena *arena, const char *markup, int font, double cap_px, int thickness);

/* ---- colour maps (colormap.c) ---- */

/* The colour of t in [0, 1] (clamped; NaN gives no_data) on a colour map. */
vis_color vis_colormap_at(vis_colormap map, double t, vis_color no_data);

#ifdef __cplusplus
}
#endif

#endif
