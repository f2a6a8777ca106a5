/* vision/chart.h: charts for safety documentation, returned as PNG (OpenCV draws them) or SVG bytes in memory.
 *
 * Life cycle (as SUNDIALS and MuJoCo do it: create, set, draw, free):
 *
 *   vis_figure *fig = vis_figure_create(1600, 1000);
 *   vis_axes_options o;  vis_axes_options_default(&o);
 *   o.x_label = "speed v [mm/s]";  o.y_label = "peak force F [N]";  o.y_min = 0;
 *   vis_axes *ax = vis_axes_create(fig, &o);
 *   vis_style s = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed PFMD");
 *   vis_plot(ax, v, F, n, &s);
 *   vis_hline(ax, 280.0, "limit 280 N", NULL);
 *   unsigned char *png; size_t size; char msg[256];
 *   if (vis_figure_png(fig, &png, &size, msg, sizeof msg) == VIS_OK) { ...write...; vis_free(png); }
 *   vis_figure_free(fig);
 *
 * vision/ gets arrays and labels, never scenarios, and does no file I/O. Every series function copies its
 * data; the caller's arrays may be freed right after the call. A figure is not thread-safe; different
 * figures may be drawn in different threads.
 *
 * Bad data never crashes: NaN/inf points are skipped (a line breaks there), non-positive values on a log
 * axis are left out when drawing, and a series with nothing drawable returns VIS_ERR_NO_DATA and is not
 * added. An axes that ends up with nothing to draw says "no data" in its plot area.
 *
 * The plain types this header uses (vis_status, vis_color and the Okabe-Ito palette, vis_style, vis_theme,
 * vis_scale, vis_legend_position, vis_heatmap_options, vis_anchor ...) are in vision/types.h, which it
 * includes. This is the one public header of vision/: include it, not the internal headers beside it.
 *
 * Text is UTF-8 with a small markup: "x^{2}" superscript, "m_{H}" subscript (a "_" or "^" not followed by
 * "{" is literal). Printable ASCII is drawn with a Hershey font; these other characters are drawn too:
 * Δ δ ∂ μ σ τ · ± × ° ≤ ≥ ≈ ≠ √ ∞ → − – ² ³, and ½ ¼ ¾ as 1/2 1/4 3/4 (anything else shows as "?").
 */
#ifndef VIS_CHART_H
#define VIS_CHART_H

#include <stddef.h>

#include "vision/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- colours: 0xRRGGBB (vis_color and the Okabe-Ito palette are in vision/types.h) ---- */

/* One colour per method, the same in every chart. */
#define VIS_COLOR_FIXED VIS_OKABE_BLUE                      /* fixed (clamped) PFMD */
#define VIS_COLOR_FREE VIS_OKABE_ORANGE                     /* free PFMD (simulated or measured) */
#define VIS_COLOR_CONVERTED VIS_OKABE_BLUISH_GREEN          /* conversion with p */
#define VIS_COLOR_CONVERTED_TRIANGLE VIS_OKABE_REDDISH_PURPLE /* conversion with the triangle p_app */
#define VIS_COLOR_ISO VIS_OKABE_SKY_BLUE                    /* ISO/TS 15066 Annex A */
#define VIS_COLOR_LIMIT VIS_OKABE_BLACK                     /* body-area force limit: no method's colour */

/* Palette colour i (any i >= 0, cycling) for series that are not a method: the Okabe-Ito colours in an
 * order that keeps neighbours distinct, yellow last (weak on white). */
vis_color vis_palette(int i);

/* ---- styles ---- */

/* Fills *style: palette colour 0, 3 px solid line, no marker, 14 px markers when set, fill alpha 0.3. */
void vis_style_default(vis_style *style);
/* A line of colour c and style ls (3 px; 2.5 px when dashed or dotted), no markers. */
vis_style vis_style_line(vis_color c, vis_line_style ls, const char *label);
/* Filled markers of shape m and colour c, no line. */
vis_style vis_style_markers(vis_color c, vis_marker m, const char *label);

/* ---- theme: sizes and colours of the frame and the text, all in pixels ---- */

/* Fills *theme for a 1600 x 1000 px figure: 17 px tick labels, 19 px axis labels, 25 px title. */
void vis_theme_default(vis_theme *theme);
/* Multiplies every size of *theme (text, lines, margins, stroke widths, legend_crowding) by factor
 * (0.25..8). vis_figure_create uses the default theme scaled by min(width/1600, height/1000), kept within
 * 0.85..3, so text stays readable on small figures and grows on large ones. */
void vis_theme_scale(vis_theme *theme, double factor);

/* ---- figure ---- */


/* A white figure of width x height px (each 100..8000) with the default theme scaled to its size (see
 * vis_theme_scale). Returns NULL on a bad size or no memory. */
vis_figure *vis_figure_create(int width_px, int height_px);
/* Frees fig and all its axes and series (fig may be NULL). */
void vis_figure_free(vis_figure *fig);
/* Sets the figure title (NULL clears it). */
vis_status vis_figure_set_title(vis_figure *fig, const char *title);
/* Splits the figure into rows x cols cells (1..8 each) for axes; set it before creating axes. */
vis_status vis_figure_set_grid(vis_figure *fig, int rows, int cols);
/* Replaces the theme (copied). */
vis_status vis_figure_set_theme(vis_figure *fig, const vis_theme *theme);
/* The message of the last failed call on fig or its axes, or the warnings of the last drawing (points
 * left out); "" when none. Never NULL; valid until the next call on fig. */
const char *vis_figure_message(const vis_figure *fig);

/* ---- axes ---- */

typedef struct {
  int row, col;                 /* cell of the figure grid, from 0 */
  const char *title;            /* NULL: none (copied, as are the labels) */
  const char *x_label, *y_label;/* with units, e.g. "speed v [mm/s]" */
  vis_scale x_scale, y_scale;
  double x_min, x_max, y_min, y_max; /* NaN: from the data; either end may be given alone */
  vis_legend_position legend;
  int grid;                     /* 1: light grid lines at the major ticks */
  int reference_lines_in_range; /* 1: automatic ranges include horizontal/vertical reference lines */
} vis_axes_options;

/* Fills *options: cell (0,0), linear axes, automatic ranges, legend VIS_LEGEND_BEST, grid on, reference
 * lines in range. */
void vis_axes_options_default(vis_axes_options *options);

/* Adds axes to fig in the given cell (options NULL: the defaults). Returns NULL when the cell is outside
 * the grid or taken, a range is invalid, or no memory; vis_figure_message says why. */
vis_axes *vis_axes_create(vis_figure *fig, const vis_axes_options *options);
/* Sets the axes title, an axis label, or an axis scale (text may be NULL: none). */
vis_status vis_axes_set_title(vis_axes *ax, const char *title);
vis_status vis_axes_set_label(vis_axes *ax, vis_axis axis, const char *label);
vis_status vis_axes_set_scale(vis_axes *ax, vis_axis axis, vis_scale scale);
/* Sets the range of an axis; NaN leaves that end automatic. VIS_ERR_INVALID when min >= max,
 * VIS_ERR_LOG_DOMAIN when a given end is not positive on a log axis. */
vis_status vis_axes_set_range(vis_axes *ax, vis_axis axis, double min, double max);
vis_status vis_axes_set_legend(vis_axes *ax, vis_legend_position position);
/* Replaces the automatic ticks of an axis by n (at most 64) given ones: at values[k] (finite, increasing),
 * labelled labels[k] (markup, cut to 39 bytes; copied) - e.g. the names of categories drawn at 0, 1, 2, ...
 * Ticks outside the axis' range are not drawn; labels are drawn as given, so keep them short enough not to
 * touch. n 0 restores the automatic ticks. VIS_ERR_INVALID for bad values or a missing label. */
vis_status vis_axes_set_ticks(vis_axes *ax, vis_axis axis, const double *values, const char *const *labels, size_t n);

/* ---- series (each returns VIS_OK, VIS_ERR_INVALID, VIS_ERR_NO_DATA or VIS_ERR_NOMEM) ---- */

/* Points (x[i], y[i]) as a line and/or markers as the style says (NULL: vis_style_default). A non-finite
 * point breaks the line; a point standing alone is drawn as a dot. */
vis_status vis_plot(vis_axes *ax, const double *x, const double *y, size_t n, const vis_style *style);

/* Vertical error bars from y_low[i] to y_high[i] at x[i], with caps; a marker at y[i] when y is not NULL and
 * the style has one. */
vis_status vis_errorbars(vis_axes *ax, const double *x, const double *y, const double *y_low,
                         const double *y_high, size_t n, const vis_style *style);

/* The area between the curve (x, y) and the horizontal line y = baseline, filled with style->fill_alpha
 * (0 is taken as 0.3); the curve itself is drawn when style->line_width > 0. */
vis_status vis_fill(vis_axes *ax, const double *x, const double *y, size_t n, double baseline,
                    const vis_style *style);
/* The band between y_low and y_high over x. */
vis_status vis_fill_between(vis_axes *ax, const double *x, const double *y_low, const double *y_high,
                            size_t n, const vis_style *style);
/* A polyline through the points, closed back to the first when `closed`, filled when closed and
 * style->fill_alpha > 0 (e.g. the triangle p_app). */
vis_status vis_polygon(vis_axes *ax, const double *x, const double *y, size_t n, int closed,
                       const vis_style *style);

/* A histogram of values (non-finite ones are skipped). Bins: the given edges (edge_count >= 2, strictly
 * increasing), else `bins` equal bins over the data, else (bins 0) automatic: Freedman-Diaconis width
 * rounded to 1-2-5, edges at multiples of it. Bars are filled with style->fill_alpha and outlined. */
typedef struct {
  const double *edges;
  size_t edge_count;
  size_t bins;
} vis_histogram_bins;
vis_status vis_histogram(vis_axes *ax, const double *values, size_t n, const vis_histogram_bins *bins,
                         const vis_style *style);
/* The automatic bin edges vis_histogram would use for values, written to edges (room for max_edges);
 * *edge_count gets their number. Use it to give two histograms the same bins. */
vis_status vis_histogram_auto_edges(const double *values, size_t n, double *edges, size_t max_edges,
                                    size_t *edge_count);

/* Horizontal (y = value) and vertical (x = value) reference lines across the plot, with `text` (may be
 * NULL) written along the line where it overlaps no other label and as little data as possible. style
 * NULL: 2 px solid grey; style->label (if any) also puts the line in the legend. */
vis_status vis_hline(vis_axes *ax, double y, const char *text, const vis_style *style);
vis_status vis_vline(vis_axes *ax, double x, const char *text, const vis_style *style);

/* ---- heat maps and contours: z[j * nx + i] is the value at (x[i], y[j]); x, y strictly increasing ---- */

/* Fills *options: sequential, centre 0, automatic range, smooth, colour bar without label. */
void vis_heatmap_options_default(vis_heatmap_options *options);

/* A heat map of the grid (nx, ny >= 2); non-finite z are drawn light grey. VIS_ERR_NO_DATA when no z is
 * finite. options NULL: the defaults. */
vis_status vis_heatmap(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                       const vis_heatmap_options *options);

/* Contour lines of the grid at the given levels (marching squares), in the style (NULL: 2 px black), each
 * labelled with its value when label_levels is 1. Levels the field does not cross draw nothing. */
vis_status vis_contour(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                       const double *levels, size_t level_count, const vis_style *style, int label_levels);

/* ---- text ---- */

/* Text at data point (x, y); `anchor` names the point of the text box placed there. Not drawn when the
 * point is outside the axes' range. */
vis_status vis_text(vis_axes *ax, double x, double y, const char *text, vis_anchor anchor, vis_color color);
/* A boxed note of one or more lines ("\n" separates them), placed inside the plot in the corner that covers
 * the fewest data and no legend or label (e.g. "mean +4.2 %\n92 % conservative"); below the plot when
 * every corner would cover more than theme.legend_crowding. */
vis_status vis_note(vis_axes *ax, const char *text);

/* ---- drawing ---- */

/* Draws fig and encodes it as PNG in memory: *png (free it with vis_free) and *size. msg (may be NULL)
 * gets the error, or the warnings of the drawing (points left out), or "". On error *png is NULL. */
vis_status vis_figure_png(vis_figure *fig, unsigned char **png, size_t *size, char *msg, size_t msg_size);
/* Draws fig as an SVG document in memory: *svg (NUL-terminated UTF-8, free it with vis_free) and *size (its
 * length), from the same display list as the PNG: the same geometry, text as <text>. msg as for PNG. */
vis_status vis_figure_svg(vis_figure *fig, unsigned char **svg, size_t *size, char *msg, size_t msg_size);
/* Draws fig once into the outputs asked for: PNG (png, png_size) and/or SVG (svg, svg_size); a pair may be
 * NULL, not both. On error no output is left allocated. msg as for vis_figure_png. */
vis_status vis_figure_draw(vis_figure *fig, unsigned char **png, size_t *png_size, unsigned char **svg,
                           size_t *svg_size, char *msg, size_t msg_size);
/* Draws fig into raw pixels: *rgb (free with vis_free) holds height rows of width x 3 bytes (R, G, B). */
vis_status vis_figure_render_rgb(vis_figure *fig, unsigned char **rgb, int *width, int *height, char *msg,
                                 size_t msg_size);
/* The pixel (column, row; fractional, pixel centres at integers) where data point (x, y) lands, as laid out
 * for the next drawing. VIS_ERR_INVALID when a coordinate cannot be shown on its axis. */
vis_status vis_axes_data_to_pixel(vis_axes *ax, double x, double y, double *px, double *py);
/* The plot rectangle (inside the frame) of ax as laid out for the next drawing [px]. */
vis_status vis_axes_plot_area(vis_axes *ax, double *left, double *top, double *right, double *bottom);

/* Frees memory returned by this module (p may be NULL). */
void vis_free(void *p);

#ifdef __cplusplus
}
#endif

#endif
