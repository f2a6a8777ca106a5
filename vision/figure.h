/* vision/figure.h: the figure model behind vision/chart.h: a figure, its axes and their series as the
 * public calls left them (chart.c for the figure and axes, series.c for the series), with the message of
 * the last failed call. The drawing (draw.h) reads the model and writes nothing into it but the message.
 * Internal to vision/; C only. Every pointer of the model is owned by it (free it with the calls below).
 */
#ifndef VIS_FIGURE_H
#define VIS_FIGURE_H

#include <stddef.h>

#include "vision/contour.h"
#include "vision/ticks.h"
#include "vision/types.h"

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
  vis_ticks *given_ticks[2];         /* NULL: automatic; else these ticks and labels (vis_axes_set_ticks) */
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

/* Records a message on the figure (printf-style; fig may be NULL) and returns status. */
vis_status vis_fail(vis_figure *fig, vis_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Clears the message of fig (may be NULL) after a call that succeeded; returns VIS_OK. */
vis_status vis_succeed(vis_figure *fig);

/* 1 when v is finite and lo <= v <= hi (sizes, widths and alphas of styles and themes). */
int vis_within(double v, double lo, double hi);

/* A copy of s cut to 4000 bytes, NULL for NULL or ""; on no memory NULL with *failed set to 1 (so that a
 * caller copies all its fields first and checks once). */
char *vis_copy_text(const char *s, int *failed);
/* A copy of n doubles, NULL for NULL or n 0; on no memory NULL with *failed set to 1. */
double *vis_copy_doubles(const double *a, size_t n, int *failed);

/* Frees what series s owns (not s itself). */
void vis_series_free(vis_series *s);
/* Frees ax with its series and texts (ax may be NULL). */
void vis_axes_free(vis_axes *ax);

#endif
