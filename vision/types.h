/* vision/types.h: the plain types of vision/ (status, colours, styles, theme, scales, legend positions,
 * heat-map options, anchors) and the text of a status.
 *
 * Every layer of vision/ shares these: the public header vision/chart.h includes this file, and the internal
 * helpers (ticks, contours, the figure model, the drawing, the OpenCV adapter) include it instead of
 * chart.h, so that no helper depends on the public calls. Outside vision/, include vision/chart.h only.
 * Nothing here allocates; all sizes are in pixels of the figure.
 */
#ifndef VIS_TYPES_H
#define VIS_TYPES_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- status ---- */

typedef enum {
  VIS_OK = 0,
  VIS_ERR_INVALID = 1,     /* an argument is wrong (NULL data, size out of range, unsorted grid, ...) */
  VIS_ERR_NO_DATA = 2,     /* nothing finite to draw (empty, all NaN, nothing positive on a log axis) */
  VIS_ERR_LOG_DOMAIN = 3,  /* a range or value given for a log axis is not positive */
  VIS_ERR_NOMEM = 4,       /* an allocation failed */
  VIS_ERR_BACKEND = 5      /* OpenCV raised an error (caught in the adapter); the message says which */
} vis_status;

/* A short English name of a status ("ok", "invalid argument", ...); never NULL. */
const char *vis_status_text(vis_status status);

/* ---- colours: 0xRRGGBB ---- */

typedef uint32_t vis_color;

/* The Okabe-Ito palette, safe for the common colour-vision deficiencies. */
#define VIS_OKABE_BLACK 0x000000u
#define VIS_OKABE_ORANGE 0xE69F00u
#define VIS_OKABE_SKY_BLUE 0x56B4E9u
#define VIS_OKABE_BLUISH_GREEN 0x009E73u
#define VIS_OKABE_YELLOW 0xF0E442u
#define VIS_OKABE_BLUE 0x0072B2u
#define VIS_OKABE_VERMILLION 0xD55E00u
#define VIS_OKABE_REDDISH_PURPLE 0xCC79A7u
#define VIS_COLOR_GREY 0x6E6E6Eu
#define VIS_COLOR_WHITE 0xFFFFFFu

/* ---- styles ---- */

typedef enum { VIS_LINE_SOLID = 0, VIS_LINE_DASHED = 1, VIS_LINE_DOTTED = 2, VIS_LINE_DASH_DOT = 3 } vis_line_style;

typedef enum {
  VIS_MARKER_NONE = 0,
  VIS_MARKER_CIRCLE = 1,
  VIS_MARKER_SQUARE = 2,
  VIS_MARKER_DIAMOND = 3,
  VIS_MARKER_TRIANGLE_UP = 4,
  VIS_MARKER_TRIANGLE_DOWN = 5,
  VIS_MARKER_CROSS = 6, /* x */
  VIS_MARKER_PLUS = 7
} vis_marker;

/* How a series looks. Fill with vis_style_default() or one of the vis_style_* helpers. */
typedef struct {
  vis_color color;
  double line_width;         /* [px]; 0: no line (markers only) */
  vis_line_style line_style;
  vis_marker marker;         /* VIS_MARKER_NONE: no markers */
  double marker_size;        /* [px] width of a marker */
  int marker_filled;         /* 1: filled in the colour with a white rim; 0: white inside, coloured rim */
  double fill_alpha;         /* opacity 0..1 of areas, bars and polygon interiors (0: not filled) */
  const char *label;         /* legend entry (copied); NULL or "": not in the legend */
} vis_style;

/* ---- theme: sizes and colours of the frame and the text, all in pixels ---- */

typedef enum { VIS_FONT_SANS = 0, VIS_FONT_SANS_DOUBLE = 1, VIS_FONT_SERIF = 2 } vis_font;

typedef struct {
  vis_color background, text, frame, grid, tick_text, no_data;
  vis_font font;
  double title_size;         /* cap height [px] of the figure title */
  double axes_title_size;    /* of an axes' title */
  double label_size;         /* of axis labels */
  double tick_size;          /* of tick labels */
  double legend_size;        /* of legend entries */
  double annotation_size;    /* of notes, reference-line and contour labels, text annotations */
  int title_thickness;       /* stroke width [px] of titles (1 or 2) */
  int text_thickness;        /* stroke width [px] of all other text */
  double frame_width, grid_width, tick_length;
  double margin;             /* around the figure and between grid cells */
  double data_padding;       /* share of the data span added at both ends of an automatic range */
  double label_halo_alpha;   /* opacity of the white box behind labels drawn over data */
  double colorbar_width;     /* [px] */
  double legend_crowding;    /* data covered (score per 4 x 4 px cell: 30 data or reference line, 40
                                marker, 15 contour, 1 filled area) above which a VIS_LEGEND_BEST
                                legend, or a note, moves below the plot */
} vis_theme;

/* ---- figure and axes: handles (the model is vision/figure.h) ---- */

typedef struct vis_figure vis_figure;
typedef struct vis_axes vis_axes; /* owned by its figure */

typedef enum { VIS_AXIS_X = 0, VIS_AXIS_Y = 1 } vis_axis;
typedef enum { VIS_SCALE_LINEAR = 0, VIS_SCALE_LOG = 1 } vis_scale;
typedef enum {
  VIS_LEGEND_BEST = 0,      /* the inside spot that covers the fewest data; below the plot (as
                               VIS_LEGEND_BELOW) when every inside spot would cover more than
                               theme.legend_crowding */
  VIS_LEGEND_NONE = 1,
  VIS_LEGEND_UPPER_LEFT = 2,
  VIS_LEGEND_UPPER_RIGHT = 3,
  VIS_LEGEND_LOWER_LEFT = 4,
  VIS_LEGEND_LOWER_RIGHT = 5,
  VIS_LEGEND_OUTSIDE_RIGHT = 6, /* right of the plot, one column; the plot narrows */
  VIS_LEGEND_BELOW = 7          /* under the x-axis label, in columns; the plot shortens */
} vis_legend_position;

/* ---- heat maps ---- */

typedef enum {
  VIS_COLORMAP_SEQUENTIAL = 0, /* viridis: dark blue (low) to yellow (high) */
  VIS_COLORMAP_DIVERGING = 1   /* vermillion (below centre), white (centre), blue (above) */
} vis_colormap;

typedef struct {
  vis_colormap colormap;
  double center;                /* diverging: the value drawn white (e.g. 0) */
  double z_min, z_max;          /* colour range; NaN: from the data (diverging: symmetric about center) */
  int smooth;                   /* 1: bilinear between grid points (the map spans the grid); 0: one flat
                                   cell centred on each point (the map reaches half a cell further) */
  int reverse;                  /* 1: the colour map runs the other way */
  int colorbar;                 /* 1: a colour bar right of the plot */
  const char *colorbar_label;   /* with unit; NULL: none */
} vis_heatmap_options;

/* ---- text ---- */

typedef enum {
  VIS_ANCHOR_TOP_LEFT = 0, VIS_ANCHOR_TOP = 1, VIS_ANCHOR_TOP_RIGHT = 2,
  VIS_ANCHOR_LEFT = 3, VIS_ANCHOR_CENTER = 4, VIS_ANCHOR_RIGHT = 5,
  VIS_ANCHOR_BOTTOM_LEFT = 6, VIS_ANCHOR_BOTTOM = 7, VIS_ANCHOR_BOTTOM_RIGHT = 8
} vis_anchor;

#ifdef __cplusplus
}
#endif

#endif
