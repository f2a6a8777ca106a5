/* vision/figure.h: the figure model behind vision/chart.h, shared by chart.c (state and the public calls)
 * and draw.c (layout and display list). Internal to vision/; C only. */
#ifndef VIS_FIGURE_H
#define VIS_FIGURE_H

#include <stddef.h>

#include "vision/types.h"
#include "vision/contour.h"
#include "vision/ticks.h"

typedef enum {
  VIS_SERIES_PLOT,
  VIS_SERIES_ERRORBARS,
  VIS_SERIES_FILL,
  VIS_SERIES_POLYGON,
  VIS_SERIES_HISTOGRAM,
  VIS_SERIES_HEATMAP,
  VIS_SERIES_CONTOUR,
  VIS_SERIES_HLINE,
  VIS_SERIES_VLINE,
  VIS_SERIES_TEXT,
  VIS_SERIES_NOTE
} vis_series_kind;

/* One series; which fields are used depends on kind. All arrays are owned copies. */
typedef struct {
  vis_series_kind kind;
  vis_style style;         /* style.label points to label */
  char *label;             /* legend entry or NULL */
  size_t n;
  double *x, *y;           /* PLOT, POLYGON, ERRORBARS (y may be NULL), FILL (y: upper curve) */
  double *low, *high;      /* ERRORBARS bounds; FILL: low (NULL: baseline) and high = y */
  double baseline;         /* FILL with low NULL */
  int closed;              /* POLYGON */
  double *edges, *counts;  /* HISTOGRAM: bins + 1 edges, bins counts */
  size_t bins;
  size_t nx, ny;           /* HEATMAP, CONTOUR grid */
  double *gx, *gy, *z;
  vis_heatmap_options heat; /* HEATMAP; colorbar_label points to text */
  double z_lo, z_hi;       /* HEATMAP colour range, resolved when added */
  vis_contour_set *levels; /* CONTOUR, one set per level */
  size_t level_count;
  int label_levels;
  double value;            /* HLINE, VLINE */
  char *text;              /* HLINE/VLINE label, TEXT, NOTE, colour-bar label */
  double tx, ty;           /* TEXT position (data) */
  vis_anchor anchor;
  vis_color color;         /* TEXT colour */
} vis_series;

struct vis_axes {
  vis_figure *fig;
  int row, col;
  char *title;
  char *label[2];
  vis_scale scale[2];
  double given_min[2], given_max[2]; /* NaN: automatic */
  vis_legend_position legend;
  int grid;
  int reference_lines_in_range;
  vis_series *series;
  size_t series_count, series_capacity;
};

struct vis_figure {
  int width, height;
  int rows, cols;
  char *title;
  vis_theme theme;
  vis_axes **axes;
  size_t axes_count, axes_capacity;
  char message[1024];
};

/* Records a message on the figure (printf-style) and returns status. */
vis_status vis_fail(vis_figure *fig, vis_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Lays the figure out and turns it into pixels: want_png 0 gives RGB rows, 1 gives PNG bytes. Writes the
 * warnings into fig->message. */
vis_status vis_draw_figure(vis_figure *fig, int want_png, unsigned char **out, size_t *out_size);

/* The plot rectangle and the transforms of ax as the next drawing will lay it out. */
/* rect: left, top, right, bottom [px]. */
vis_status vis_draw_axes_geometry(vis_axes *ax, double rect[4], vis_transform *x_map, vis_transform *y_map);

/* The boxes (left, top, right, bottom [px]) of the labels, legend and notes placed inside the plot of ax in
 * the next drawing: up to max of them into boxes, their number into *count. For tests. */
vis_status vis_draw_axes_labels(vis_axes *ax, double (*boxes)[4], size_t max, size_t *count);

#endif
