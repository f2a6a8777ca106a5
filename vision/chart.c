/* vision/chart.c: figure state of vision/chart.h: creation, options, validated and copied series. Drawing
 * is in draw.c; the pixels are made by the OpenCV adapter chart_opencv.cpp. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vision/chart.h"
#include "vision/draw.h"
#include "vision/figure.h"
#include "vision/ticks.h"

enum { MAX_POINTS = 50000000, MAX_LEVELS = 64, MAX_BINS = 10000 };


void vis_free(void *p) { free(p); }

vis_color vis_palette(int i) {
  static const vis_color order[] = {VIS_OKABE_BLUE,       VIS_OKABE_ORANGE,         VIS_OKABE_BLUISH_GREEN,
                                    VIS_OKABE_VERMILLION, VIS_OKABE_REDDISH_PURPLE, VIS_OKABE_SKY_BLUE,
                                    VIS_OKABE_BLACK,      VIS_OKABE_YELLOW};
  if (i < 0) i = -i;
  return order[i % 8];
}

/* ---- styles, theme, options ---- */

void vis_style_default(vis_style *s) {
  if (!s) return;
  memset(s, 0, sizeof *s);
  s->color = vis_palette(0);
  s->line_width = 3.0;
  s->line_style = VIS_LINE_SOLID;
  s->marker = VIS_MARKER_NONE;
  s->marker_size = 14.0;
  s->marker_filled = 1;
  s->fill_alpha = 0.3;
  s->label = NULL;
}

vis_style vis_style_line(vis_color c, vis_line_style ls, const char *label) {
  vis_style s;
  vis_style_default(&s);
  s.color = c;
  s.line_style = ls;
  s.line_width = ls == VIS_LINE_SOLID ? 3.0 : 2.5;
  s.label = label;
  return s;
}

vis_style vis_style_markers(vis_color c, vis_marker m, const char *label) {
  vis_style s;
  vis_style_default(&s);
  s.color = c;
  s.line_width = 0.0;
  s.marker = m;
  s.label = label;
  return s;
}

void vis_theme_default(vis_theme *t) {
  if (!t) return;
  memset(t, 0, sizeof *t);
  t->background = 0xFFFFFFu;
  t->text = 0x1E1E1Eu;
  t->frame = 0x3C3C3Cu;
  t->grid = 0xE2E2E2u;
  t->tick_text = 0x2A2A2Au;
  t->no_data = 0xD4D4D4u;
  t->font = VIS_FONT_SANS_DOUBLE;
  t->title_size = 25.0;
  t->axes_title_size = 21.0;
  t->label_size = 19.0;
  t->tick_size = 17.0;
  t->legend_size = 17.0;
  t->annotation_size = 17.0;
  t->title_thickness = 2;
  t->text_thickness = 1;
  t->frame_width = 2.0;
  t->grid_width = 1.0;
  t->tick_length = 8.0;
  t->margin = 24.0;
  t->data_padding = 0.04;
  t->label_halo_alpha = 0.85;
  t->colorbar_width = 28.0;
  t->legend_crowding = 120.0;
}

void vis_theme_scale(vis_theme *t, double f) {
  if (!t || !isfinite(f) || f < 0.25 || f > 8.0) return;
  t->title_size *= f;
  t->axes_title_size *= f;
  t->label_size *= f;
  t->tick_size *= f;
  t->legend_size *= f;
  t->annotation_size *= f;
  t->title_thickness = (int)fmax(1.0, round(t->title_thickness * f));
  t->text_thickness = (int)fmax(1.0, round(t->text_thickness * f));
  t->frame_width *= f;
  t->grid_width = fmax(1.0, t->grid_width * f);
  t->tick_length *= f;
  t->margin *= f;
  t->colorbar_width *= f;
  t->legend_crowding *= f * f; /* an area */
}

void vis_axes_options_default(vis_axes_options *o) {
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->x_scale = o->y_scale = VIS_SCALE_LINEAR;
  o->x_min = o->x_max = o->y_min = o->y_max = NAN;
  o->legend = VIS_LEGEND_BEST;
  o->grid = 1;
  o->reference_lines_in_range = 1;
}

void vis_heatmap_options_default(vis_heatmap_options *o) {
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->colormap = VIS_COLORMAP_SEQUENTIAL;
  o->center = 0.0;
  o->z_min = o->z_max = NAN;
  o->smooth = 1;
  o->reverse = 0;
  o->colorbar = 1;
  o->colorbar_label = NULL;
}


/* Replaces *slot with a copy of text. */
static vis_status set_text(vis_figure *fig, char **slot, const char *text) {
  int failed = 0;
  char *copy = vis_copy_text(text, &failed);
  if (failed) return vis_fail(fig, VIS_ERR_NOMEM, "out of memory");
  free(*slot);
  *slot = copy;
  return vis_succeed(fig);
}

/* ---- figure ---- */

vis_figure *vis_figure_create(int width_px, int height_px) {
  if (width_px < 100 || height_px < 100 || width_px > 8000 || height_px > 8000) return NULL;
  vis_figure *fig = calloc(1, sizeof *fig);
  if (!fig) return NULL;
  fig->width = width_px;
  fig->height = height_px;
  fig->rows = fig->cols = 1;
  vis_theme_default(&fig->theme);
  double f = fmin(width_px / 1600.0, height_px / 1000.0);
  vis_theme_scale(&fig->theme, f < 0.85 ? 0.85 : (f > 3.0 ? 3.0 : f));
  return fig;
}

void vis_figure_free(vis_figure *fig) {
  if (!fig) return;
  for (size_t k = 0; k < fig->axes_count; k++) vis_axes_free(fig->axes[k]);
  free(fig->axes);
  free(fig->title);
  free(fig);
}

vis_status vis_figure_set_title(vis_figure *fig, const char *title) {
  if (!fig) return VIS_ERR_INVALID;
  return set_text(fig, &fig->title, title);
}

vis_status vis_figure_set_grid(vis_figure *fig, int rows, int cols) {
  if (!fig) return VIS_ERR_INVALID;
  if (rows < 1 || rows > 8 || cols < 1 || cols > 8)
    return vis_fail(fig, VIS_ERR_INVALID, "grid: rows and cols must be 1..8 (got %d x %d)", rows, cols);
  for (size_t k = 0; k < fig->axes_count; k++)
    if (fig->axes[k]->row >= rows || fig->axes[k]->col >= cols)
      return vis_fail(fig, VIS_ERR_INVALID, "grid: %d x %d leaves out existing axes", rows, cols);
  fig->rows = rows;
  fig->cols = cols;
  return vis_succeed(fig);
}

vis_status vis_figure_set_theme(vis_figure *fig, const vis_theme *t) {
  if (!fig) return VIS_ERR_INVALID;
  if (!t) return vis_fail(fig, VIS_ERR_INVALID, "theme: NULL");
  if (!vis_within(t->title_size, 4, 200) || !vis_within(t->axes_title_size, 4, 200) || !vis_within(t->label_size, 4, 200) ||
      !vis_within(t->tick_size, 4, 200) || !vis_within(t->legend_size, 4, 200) || !vis_within(t->annotation_size, 4, 200))
    return vis_fail(fig, VIS_ERR_INVALID, "theme: text sizes must be 4..200 px");
  if (t->title_thickness < 1 || t->title_thickness > 10 || t->text_thickness < 1 || t->text_thickness > 10)
    return vis_fail(fig, VIS_ERR_INVALID, "theme: text thickness must be 1..10 px");
  if (!vis_within(t->frame_width, 0, 20) || !vis_within(t->grid_width, 0, 20) || !vis_within(t->tick_length, 0, 100) ||
      !vis_within(t->margin, 0, 500) || !vis_within(t->data_padding, 0, 1) || !vis_within(t->label_halo_alpha, 0, 1) ||
      !vis_within(t->colorbar_width, 4, 500) || !vis_within(t->legend_crowding, 0, 1e9))
    return vis_fail(fig, VIS_ERR_INVALID, "theme: a line width, margin, padding or alpha is out of range");
  if ((int)t->font < 0 || (int)t->font > 2) return vis_fail(fig, VIS_ERR_INVALID, "theme: unknown font");
  fig->theme = *t;
  return vis_succeed(fig);
}

const char *vis_figure_message(const vis_figure *fig) { return fig ? fig->message : ""; }

/* ---- axes ---- */

static vis_status check_range(vis_figure *fig, vis_scale scale, double lo, double hi, const char *name) {
  if ((!isnan(lo) && !isfinite(lo)) || (!isnan(hi) && !isfinite(hi)))
    return vis_fail(fig, VIS_ERR_INVALID, "%s range: ends must be finite or NaN (automatic)", name);
  if (!isnan(lo) && !isnan(hi) && !(lo < hi))
    return vis_fail(fig, VIS_ERR_INVALID, "%s range: min %g must be below max %g", name, lo, hi);
  if (scale == VIS_SCALE_LOG && ((!isnan(lo) && lo <= 0.0) || (!isnan(hi) && hi <= 0.0)))
    return vis_fail(fig, VIS_ERR_LOG_DOMAIN, "%s range: a log axis needs positive ends", name);
  return VIS_OK;
}

vis_axes *vis_axes_create(vis_figure *fig, const vis_axes_options *options) {
  if (!fig) return NULL;
  vis_axes_options o;
  if (options) o = *options;
  else vis_axes_options_default(&o);
  if (o.row < 0 || o.row >= fig->rows || o.col < 0 || o.col >= fig->cols) {
    vis_fail(fig, VIS_ERR_INVALID, "axes: cell (%d, %d) is outside the %d x %d grid", o.row, o.col, fig->rows,
             fig->cols);
    return NULL;
  }
  for (size_t k = 0; k < fig->axes_count; k++)
    if (fig->axes[k]->row == o.row && fig->axes[k]->col == o.col) {
      vis_fail(fig, VIS_ERR_INVALID, "axes: cell (%d, %d) already has axes", o.row, o.col);
      return NULL;
    }
  if ((o.x_scale != VIS_SCALE_LINEAR && o.x_scale != VIS_SCALE_LOG) ||
      (o.y_scale != VIS_SCALE_LINEAR && o.y_scale != VIS_SCALE_LOG)) {
    vis_fail(fig, VIS_ERR_INVALID, "axes: unknown scale");
    return NULL;
  }
  if ((int)o.legend < 0 || o.legend > VIS_LEGEND_BELOW) {
    vis_fail(fig, VIS_ERR_INVALID, "axes: unknown legend position");
    return NULL;
  }
  if (check_range(fig, o.x_scale, o.x_min, o.x_max, "x") != VIS_OK ||
      check_range(fig, o.y_scale, o.y_min, o.y_max, "y") != VIS_OK)
    return NULL;
  if (fig->axes_count == fig->axes_capacity) {
    size_t cap = fig->axes_capacity ? 2 * fig->axes_capacity : 4;
    vis_axes **grown = realloc(fig->axes, cap * sizeof *grown);
    if (!grown) {
      vis_fail(fig, VIS_ERR_NOMEM, "out of memory");
      return NULL;
    }
    fig->axes = grown;
    fig->axes_capacity = cap;
  }
  vis_axes *ax = calloc(1, sizeof *ax);
  int failed = 0;
  if (ax) {
    ax->fig = fig;
    ax->row = o.row;
    ax->col = o.col;
    ax->title = vis_copy_text(o.title, &failed);
    ax->label[0] = vis_copy_text(o.x_label, &failed);
    ax->label[1] = vis_copy_text(o.y_label, &failed);
    ax->scale[0] = o.x_scale;
    ax->scale[1] = o.y_scale;
    ax->given_min[0] = o.x_min;
    ax->given_max[0] = o.x_max;
    ax->given_min[1] = o.y_min;
    ax->given_max[1] = o.y_max;
    ax->legend = o.legend;
    ax->grid = o.grid != 0;
    ax->reference_lines_in_range = o.reference_lines_in_range != 0;
  }
  if (!ax || failed) {
    vis_axes_free(ax);
    vis_fail(fig, VIS_ERR_NOMEM, "out of memory");
    return NULL;
  }
  fig->axes[fig->axes_count++] = ax;
  vis_succeed(fig);
  return ax;
}

vis_status vis_axes_set_title(vis_axes *ax, const char *title) {
  if (!ax) return VIS_ERR_INVALID;
  return set_text(ax->fig, &ax->title, title);
}

vis_status vis_axes_set_label(vis_axes *ax, vis_axis axis, const char *label) {
  if (!ax) return VIS_ERR_INVALID;
  if (axis != VIS_AXIS_X && axis != VIS_AXIS_Y) return vis_fail(ax->fig, VIS_ERR_INVALID, "label: unknown axis");
  return set_text(ax->fig, &ax->label[axis], label);
}

vis_status vis_axes_set_scale(vis_axes *ax, vis_axis axis, vis_scale scale) {
  if (!ax) return VIS_ERR_INVALID;
  if (axis != VIS_AXIS_X && axis != VIS_AXIS_Y) return vis_fail(ax->fig, VIS_ERR_INVALID, "scale: unknown axis");
  if (scale != VIS_SCALE_LINEAR && scale != VIS_SCALE_LOG)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "scale: unknown scale");
  vis_status s = check_range(ax->fig, scale, ax->given_min[axis], ax->given_max[axis], axis ? "y" : "x");
  if (s != VIS_OK) return s;
  ax->scale[axis] = scale;
  return vis_succeed(ax->fig);
}

vis_status vis_axes_set_range(vis_axes *ax, vis_axis axis, double min, double max) {
  if (!ax) return VIS_ERR_INVALID;
  if (axis != VIS_AXIS_X && axis != VIS_AXIS_Y) return vis_fail(ax->fig, VIS_ERR_INVALID, "range: unknown axis");
  vis_status s = check_range(ax->fig, ax->scale[axis], min, max, axis ? "y" : "x");
  if (s != VIS_OK) return s;
  ax->given_min[axis] = min;
  ax->given_max[axis] = max;
  return vis_succeed(ax->fig);
}

vis_status vis_axes_set_legend(vis_axes *ax, vis_legend_position position) {
  if (!ax) return VIS_ERR_INVALID;
  if ((int)position < 0 || position > VIS_LEGEND_BELOW)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "legend: unknown position");
  ax->legend = position;
  return vis_succeed(ax->fig);
}

/* ---- series ---- */

/* A new zeroed series at the end of ax->series (NULL when out of memory). */
static vis_series *push_series(vis_axes *ax) {
  if (ax->series_count == ax->series_capacity) {
    size_t cap = ax->series_capacity ? 2 * ax->series_capacity : 8;
    vis_series *grown = realloc(ax->series, cap * sizeof *grown);
    if (!grown) return NULL;
    ax->series = grown;
    ax->series_capacity = cap;
  }
  vis_series *s = &ax->series[ax->series_count];
  memset(s, 0, sizeof *s);
  return s;
}

/* Validates a style (NULL: the default) into *out. */
static vis_status take_style(vis_axes *ax, const vis_style *in, vis_style *out, const char *what) {
  if (in) *out = *in;
  else vis_style_default(out);
  if (!vis_within(out->line_width, 0, 50) || !vis_within(out->marker_size, 0, 200) || !vis_within(out->fill_alpha, 0, 1))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: style line_width 0..50, marker_size 0..200, fill_alpha 0..1",
                    what);
  if ((int)out->line_style < 0 || out->line_style > VIS_LINE_DASH_DOT || (int)out->marker < 0 ||
      out->marker > VIS_MARKER_PLUS)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: unknown line style or marker", what);
  if (out->color > 0xFFFFFFu) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: colour must be 0xRRGGBB", what);
  return VIS_OK;
}

/* Commits *s (already filled) with a copy of the style and label. */
static vis_status commit(vis_axes *ax, vis_series *s, const vis_style *style, int failed) {
  s->style = *style;
  s->label = vis_copy_text(style->label, &failed);
  s->style.label = s->label;
  if (failed) {
    vis_series_free(s);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  ax->series_count++;
  return vis_succeed(ax->fig);
}

static const char *name_of(const vis_style *style, const char *kind) {
  return style && style->label && style->label[0] ? style->label : kind;
}

/* Common checks of n points: NULL arrays, count. */
static vis_status check_points(vis_axes *ax, size_t n, const char *what, const char *name, int arrays_ok) {
  if (n == 0) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (0 points)", what, name);
  if (n > MAX_POINTS) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s '%s': too many points (%zu)", what, name, n);
  if (!arrays_ok) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s '%s': data array is NULL", what, name);
  return VIS_OK;
}

/* Number of points that can be drawn on ax's current scales. */
static size_t drawable_points(const vis_axes *ax, const double *x, const double *y, size_t n) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (vis_scale_accepts(ax->scale[0], x[i]) && vis_scale_accepts(ax->scale[1], y[i])) k++;
  return k;
}

static size_t finite_points(const double *x, const double *y, size_t n) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(x[i]) && isfinite(y[i])) k++;
  return k;
}

/* NO_DATA when no point is finite, or none is drawable on a log axis. */
static vis_status check_drawable(vis_axes *ax, const double *x, const double *y, size_t n, const char *what,
                                 const char *name) {
  if (!finite_points(x, y, n))
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (no finite point among %zu)", what, name, n);
  if (!drawable_points(ax, x, y, n))
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (no positive values for the log axis)", what, name);
  return VIS_OK;
}

vis_status vis_plot(vis_axes *ax, const double *x, const double *y, size_t n, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "line");
  vis_status st = check_points(ax, n, "plot", name, x && y);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "plot")) != VIS_OK) return st;
  if (sty.line_width <= 0.0 && sty.marker == VIS_MARKER_NONE)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "plot '%s': style has neither a line nor markers", name);
  if ((st = check_drawable(ax, x, y, n, "plot", name)) != VIS_OK) return st;
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_PLOT;
  s->n = n;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = vis_copy_doubles(y, n, &failed);
  return commit(ax, s, &sty, failed);
}

vis_status vis_errorbars(vis_axes *ax, const double *x, const double *y, const double *y_low,
                         const double *y_high, size_t n, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "error bars");
  vis_status st = check_points(ax, n, "errorbars", name, x && y_low && y_high);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "errorbars")) != VIS_OK) return st;
  if (sty.line_width <= 0.0) sty.line_width = 2.0;
  size_t finite = 0, drawable = 0;
  for (size_t i = 0; i < n; i++) {
    if (isfinite(x[i]) && isfinite(y_low[i]) && isfinite(y_high[i])) finite++;
    if (vis_scale_accepts(ax->scale[0], x[i]) && vis_scale_accepts(ax->scale[1], y_low[i]) &&
        vis_scale_accepts(ax->scale[1], y_high[i]))
      drawable++;
  }
  if (!finite) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "errorbars '%s': no data (no finite bar)", name);
  if (!drawable)
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "errorbars '%s': no data (no positive values for the log axis)", name);
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_ERRORBARS;
  s->n = n;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = y ? vis_copy_doubles(y, n, &failed) : NULL;
  s->low = vis_copy_doubles(y_low, n, &failed);
  s->high = vis_copy_doubles(y_high, n, &failed);
  return commit(ax, s, &sty, failed);
}

static vis_status add_fill(vis_axes *ax, const double *x, const double *low, const double *high, size_t n,
                           double baseline, const vis_style *style, const char *what) {
  const char *name = name_of(style, "area");
  vis_status st = check_points(ax, n, what, name, x && high);
  if (st != VIS_OK) return st;
  if (!low && !isfinite(baseline)) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s '%s': baseline must be finite", what, name);
  vis_style sty;
  if ((st = take_style(ax, style, &sty, what)) != VIS_OK) return st;
  if (sty.fill_alpha <= 0.0) sty.fill_alpha = 0.3;
  if ((st = check_drawable(ax, x, high, n, what, name)) != VIS_OK) return st;
  if (low && (st = check_drawable(ax, x, low, n, what, name)) != VIS_OK) return st;
  if (!low && !vis_scale_accepts(ax->scale[1], baseline))
    return vis_fail(ax->fig, VIS_ERR_LOG_DOMAIN, "%s '%s': baseline %g is not positive on the log y axis", what,
                    name, baseline);
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_FILL;
  s->n = n;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = vis_copy_doubles(high, n, &failed);
  s->low = low ? vis_copy_doubles(low, n, &failed) : NULL;
  s->baseline = baseline;
  return commit(ax, s, &sty, failed);
}

vis_status vis_fill(vis_axes *ax, const double *x, const double *y, size_t n, double baseline,
                    const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  return add_fill(ax, x, NULL, y, n, baseline, style, "fill");
}

vis_status vis_fill_between(vis_axes *ax, const double *x, const double *y_low, const double *y_high, size_t n,
                            const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  if (!y_low && n) return vis_fail(ax->fig, VIS_ERR_INVALID, "fill_between: y_low is NULL");
  return add_fill(ax, x, y_low, y_high, n, 0.0, style, "fill_between");
}

vis_status vis_polygon(vis_axes *ax, const double *x, const double *y, size_t n, int closed,
                       const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "polygon");
  vis_status st = check_points(ax, n, "polygon", name, x && y);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "polygon")) != VIS_OK) return st;
  if (style == NULL) sty.fill_alpha = 0.0;
  if (sty.line_width <= 0.0 && !(closed && sty.fill_alpha > 0.0))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "polygon '%s': neither an outline nor a fill", name);
  if ((st = check_drawable(ax, x, y, n, "polygon", name)) != VIS_OK) return st;
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_POLYGON;
  s->n = n;
  s->closed = closed != 0;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = vis_copy_doubles(y, n, &failed);
  return commit(ax, s, &sty, failed);
}

/* ---- histograms ---- */

static int compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double quantile(const double *sorted, size_t n, double q) {
  double pos = q * (double)(n - 1);
  size_t k = (size_t)floor(pos);
  if (k + 1 >= n) return sorted[n - 1];
  return sorted[k] + (pos - (double)k) * (sorted[k + 1] - sorted[k]);
}

vis_status vis_histogram_auto_edges(const double *values, size_t n, double *edges, size_t max_edges,
                                    size_t *edge_count) {
  if (edge_count) *edge_count = 0;
  if (!edges || !edge_count || max_edges < 2 || (n && !values) || n > MAX_POINTS) return VIS_ERR_INVALID;
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(values[i])) m++;
  if (!m) return VIS_ERR_NO_DATA;
  double *v = malloc(m * sizeof *v);
  if (!v) return VIS_ERR_NOMEM;
  m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(values[i])) v[m++] = values[i];
  qsort(v, m, sizeof *v, compare_doubles);
  double lo = v[0], hi = v[m - 1];
  double iqr = quantile(v, m, 0.75) - quantile(v, m, 0.25);
  free(v);
  double width;
  if (!(hi > lo)) {
    width = vis_nice_step(lo != 0.0 ? fabs(lo) * 0.1 : 1.0);
    edges[0] = lo - 0.5 * width;
    edges[1] = lo + 0.5 * width;
    *edge_count = 2;
    return VIS_OK;
  }
  double span = hi - lo;
  double raw = iqr > 0.0 ? 2.0 * iqr / cbrt((double)m) : span / (ceil(log2((double)m)) + 1.0);
  size_t most = max_edges - 1 < 200 ? max_edges - 1 : 200;
  width = vis_nice_step(fmax(raw, span * 1e-9));
  if (!isfinite(width)) return VIS_ERR_INVALID;
  for (int guard = 0; guard < 200 && span / width > (double)most; guard++) width = vis_nice_step(width * 1.01);
  /* at least ~6 bins when there are enough values to fill them */
  for (int guard = 0; guard < 200 && m >= 20 && span / width < 6.0; guard++) {
    double finer = width / 2.0;
    double smaller = vis_nice_step(finer * 0.999);
    if (smaller >= width) break;
    width = smaller;
  }
  double k0 = floor(lo / width + 1e-9), k1 = floor(hi / width + 1e-9) + 1.0;
  size_t count = (size_t)(k1 - k0) + 1;
  if (count > max_edges) count = max_edges;
  for (size_t k = 0; k < count; k++) {
    double e = (k0 + (double)k) * width;
    if (fabs(e) < width * 1e-9) e = 0.0;
    edges[k] = e;
  }
  *edge_count = count;
  return VIS_OK;
}

vis_status vis_histogram(vis_axes *ax, const double *values, size_t n, const vis_histogram_bins *bins,
                         const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "histogram");
  vis_status st = check_points(ax, n, "histogram", name, values != NULL);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "histogram")) != VIS_OK) return st;
  if (sty.line_width <= 0.0) sty.line_width = 2.0;
  if (sty.fill_alpha <= 0.0) sty.fill_alpha = 0.3;
  size_t finite = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    if (isfinite(values[i])) {
      finite++;
      lo = fmin(lo, values[i]);
      hi = fmax(hi, values[i]);
    }
  if (!finite) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "histogram '%s': no data (no finite value among %zu)", name, n);

  double *edges = NULL;
  size_t edge_count = 0;
  if (bins && bins->edges) {
    if (bins->edge_count < 2 || bins->edge_count > MAX_BINS + 1)
      return vis_fail(ax->fig, VIS_ERR_INVALID, "histogram '%s': needs 2..%d bin edges", name, MAX_BINS + 1);
    for (size_t k = 0; k < bins->edge_count; k++)
      if (!isfinite(bins->edges[k]) || (k && !(bins->edges[k] > bins->edges[k - 1])))
        return vis_fail(ax->fig, VIS_ERR_INVALID, "histogram '%s': bin edges must be finite and increasing", name);
    edge_count = bins->edge_count;
    edges = malloc(edge_count * sizeof *edges);
    if (!edges) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
    memcpy(edges, bins->edges, edge_count * sizeof *edges);
  } else if (bins && bins->bins) {
    if (bins->bins > MAX_BINS) return vis_fail(ax->fig, VIS_ERR_INVALID, "histogram '%s': at most %d bins", name, MAX_BINS);
    edge_count = bins->bins + 1;
    edges = malloc(edge_count * sizeof *edges);
    if (!edges) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
    if (!(hi > lo)) {
      double w = lo != 0.0 ? fabs(lo) * 0.1 : 1.0;
      lo -= 0.5 * w;
      hi += 0.5 * w;
    }
    for (size_t k = 0; k < edge_count; k++) edges[k] = lo + (hi - lo) * (double)k / (double)bins->bins;
  } else {
    edges = malloc(202 * sizeof *edges);
    if (!edges) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
    st = vis_histogram_auto_edges(values, n, edges, 202, &edge_count);
    if (st != VIS_OK) {
      free(edges);
      return vis_fail(ax->fig, st, "histogram '%s': automatic bins failed", name);
    }
  }
  size_t nb = edge_count - 1;
  double *counts = calloc(nb, sizeof *counts);
  if (!counts) {
    free(edges);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  size_t outside = 0;
  for (size_t i = 0; i < n; i++) {
    double v = values[i];
    if (!isfinite(v)) continue;
    if (v < edges[0] || v > edges[nb]) {
      outside++;
      continue;
    }
    size_t a = 0, b = nb; /* edges[a] <= v < edges[b] */
    while (b - a > 1) {
      size_t mid = (a + b) / 2;
      if (v >= edges[mid]) a = mid;
      else b = mid;
    }
    counts[a] += 1.0;
  }
  if (outside == finite) {
    free(edges);
    free(counts);
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "histogram '%s': no data (all %zu values outside the bins)", name, finite);
  }
  vis_series *s = push_series(ax);
  if (!s) {
    free(edges);
    free(counts);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  s->kind = VIS_SERIES_HISTOGRAM;
  s->edges = edges;
  s->counts = counts;
  s->bins = nb;
  s->n = finite - outside;
  return commit(ax, s, &sty, 0);
}

/* ---- reference lines ---- */

static vis_status add_refline(vis_axes *ax, vis_series_kind kind, double value, const char *text,
                              const vis_style *style) {
  const char *what = kind == VIS_SERIES_HLINE ? "hline" : "vline";
  int axis = kind == VIS_SERIES_HLINE ? 1 : 0;
  if (!isfinite(value)) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (value is not finite)", what, text ? text : "");
  if (!vis_scale_accepts(ax->scale[axis], value))
    return vis_fail(ax->fig, VIS_ERR_LOG_DOMAIN, "%s '%s': %g is not positive on the log axis", what, text ? text : "",
                    value);
  vis_style sty;
  vis_status st;
  if (style) {
    if ((st = take_style(ax, style, &sty, what)) != VIS_OK) return st;
    if (sty.line_width <= 0.0) sty.line_width = 2.0;
  } else {
    vis_style_default(&sty);
    sty.color = VIS_COLOR_GREY;
    sty.line_width = 2.0;
  }
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = kind;
  s->value = value;
  s->n = 1;
  s->text = vis_copy_text(text, &failed);
  return commit(ax, s, &sty, failed);
}

vis_status vis_hline(vis_axes *ax, double y, const char *text, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  return add_refline(ax, VIS_SERIES_HLINE, y, text, style);
}

vis_status vis_vline(vis_axes *ax, double x, const char *text, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  return add_refline(ax, VIS_SERIES_VLINE, x, text, style);
}

/* ---- heat maps and contours ---- */

static vis_status check_grid(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny,
                             const double *z, const char *what) {
  char why[160];
  if (!vis_grid_check(x, nx, y, ny, z, why, sizeof why)) {
    if (nx == 0 || ny == 0) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s: no data (empty grid)", what);
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: %s", what, why);
  }
  size_t finite = 0;
  for (size_t k = 0; k < nx * ny; k++)
    if (isfinite(z[k])) finite++;
  if (!finite) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s: no data (no finite z among %zu)", what, nx * ny);
  size_t xs = 0, ys = 0;
  for (size_t i = 0; i < nx; i++) xs += vis_scale_accepts(ax->scale[0], x[i]);
  for (size_t j = 0; j < ny; j++) ys += vis_scale_accepts(ax->scale[1], y[j]);
  if (xs < 2 || ys < 2)
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s: no data (grid not positive on the log axis)", what);
  return VIS_OK;
}

vis_status vis_heatmap(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                       const vis_heatmap_options *options) {
  if (!ax) return VIS_ERR_INVALID;
  vis_status st = check_grid(ax, x, nx, y, ny, z, "heatmap");
  if (st != VIS_OK) return st;
  vis_heatmap_options o;
  if (options) o = *options;
  else vis_heatmap_options_default(&o);
  if ((int)o.colormap < 0 || o.colormap > VIS_COLORMAP_DIVERGING)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "heatmap: unknown colour map");
  if ((!isnan(o.z_min) && !isfinite(o.z_min)) || (!isnan(o.z_max) && !isfinite(o.z_max)) ||
      (!isnan(o.z_min) && !isnan(o.z_max) && !(o.z_min < o.z_max)))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "heatmap: z range must be finite with min < max");
  if (o.colormap == VIS_COLORMAP_DIVERGING && !isfinite(o.center))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "heatmap: diverging centre must be finite");
  double zmin = INFINITY, zmax = -INFINITY;
  for (size_t k = 0; k < nx * ny; k++)
    if (isfinite(z[k])) {
      zmin = fmin(zmin, z[k]);
      zmax = fmax(zmax, z[k]);
    }
  double lo = zmin, hi = zmax;
  if (o.colormap == VIS_COLORMAP_DIVERGING) {
    /* symmetric about the centre: from the given ends, else from the data */
    double half;
    if (!isnan(o.z_min) && !isnan(o.z_max)) half = fmax(fabs(o.z_min - o.center), fabs(o.z_max - o.center));
    else if (!isnan(o.z_min)) half = fabs(o.center - o.z_min);
    else if (!isnan(o.z_max)) half = fabs(o.z_max - o.center);
    else half = fmax(fabs(zmax - o.center), fabs(zmin - o.center));
    if (!(half > 0.0)) half = o.center != 0.0 ? fabs(o.center) * 0.1 : 1.0;
    lo = o.center - half;
    hi = o.center + half;
  } else {
    if (!isnan(o.z_min)) lo = o.z_min;
    if (!isnan(o.z_max)) hi = o.z_max;
    if (!(hi > lo)) {
      double d = lo != 0.0 ? fabs(lo) * 0.1 : 1.0;
      if (!isnan(o.z_min) && isnan(o.z_max)) hi = lo + 2 * d;
      else if (isnan(o.z_min) && !isnan(o.z_max)) lo = hi - 2 * d;
      else {
        lo -= d;
        hi += d;
      }
    }
  }
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_HEATMAP;
  s->nx = nx;
  s->ny = ny;
  s->n = nx * ny;
  s->gx = vis_copy_doubles(x, nx, &failed);
  s->gy = vis_copy_doubles(y, ny, &failed);
  s->z = vis_copy_doubles(z, nx * ny, &failed);
  s->text = vis_copy_text(o.colorbar_label, &failed);
  s->heat = o;
  s->heat.colorbar_label = s->text;
  s->z_lo = lo;
  s->z_hi = hi;
  vis_style sty;
  vis_style_default(&sty);
  return commit(ax, s, &sty, failed);
}

vis_status vis_contour(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                       const double *levels, size_t level_count, const vis_style *style, int label_levels) {
  if (!ax) return VIS_ERR_INVALID;
  vis_status st = check_grid(ax, x, nx, y, ny, z, "contour");
  if (st != VIS_OK) return st;
  if (level_count == 0) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "contour: no levels");
  if (!levels || level_count > MAX_LEVELS)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "contour: 1..%d levels required", MAX_LEVELS);
  for (size_t k = 0; k < level_count; k++)
    if (!isfinite(levels[k])) return vis_fail(ax->fig, VIS_ERR_INVALID, "contour: level %zu is not finite", k);
  vis_style sty;
  if (style) {
    if ((st = take_style(ax, style, &sty, "contour")) != VIS_OK) return st;
    if (sty.line_width <= 0.0) sty.line_width = 2.0;
  } else {
    vis_style_default(&sty);
    sty.color = 0x000000u;
    sty.line_width = 2.0;
  }
  vis_contour_set *sets = calloc(level_count, sizeof *sets);
  if (!sets) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  for (size_t k = 0; k < level_count; k++) {
    st = vis_contour_compute(x, nx, y, ny, z, levels[k], &sets[k]);
    if (st != VIS_OK) {
      for (size_t j = 0; j < level_count; j++) vis_contour_set_free(&sets[j]);
      free(sets);
      return vis_fail(ax->fig, st, "contour: level %g failed (%s)", levels[k], vis_status_text(st));
    }
  }
  vis_series *s = push_series(ax);
  if (!s) {
    for (size_t j = 0; j < level_count; j++) vis_contour_set_free(&sets[j]);
    free(sets);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  int failed = 0;
  s->kind = VIS_SERIES_CONTOUR;
  s->nx = nx;
  s->ny = ny;
  s->gx = vis_copy_doubles(x, nx, &failed);
  s->gy = vis_copy_doubles(y, ny, &failed);
  s->levels = sets;
  s->level_count = level_count;
  s->label_levels = label_levels != 0;
  s->n = 1;
  return commit(ax, s, &sty, failed);
}

/* ---- text ---- */

vis_status vis_text(vis_axes *ax, double x, double y, const char *text, vis_anchor anchor, vis_color color) {
  if (!ax) return VIS_ERR_INVALID;
  if (!text || !text[0]) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "text: empty");
  if (!isfinite(x) || !isfinite(y)) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "text '%s': position not finite", text);
  if ((int)anchor < 0 || anchor > VIS_ANCHOR_BOTTOM_RIGHT || color > 0xFFFFFFu)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "text '%s': unknown anchor or colour", text);
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_TEXT;
  s->tx = x;
  s->ty = y;
  s->anchor = anchor;
  s->color = color;
  s->n = 1;
  s->text = vis_copy_text(text, &failed);
  vis_style sty;
  vis_style_default(&sty);
  return commit(ax, s, &sty, failed);
}

vis_status vis_note(vis_axes *ax, const char *text) {
  if (!ax) return VIS_ERR_INVALID;
  if (!text || !text[0]) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "note: empty");
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_NOTE;
  s->n = 1;
  s->text = vis_copy_text(text, &failed);
  vis_style sty;
  vis_style_default(&sty);
  return commit(ax, s, &sty, failed);
}

/* ---- drawing ---- */

vis_status vis_figure_png(vis_figure *fig, unsigned char **png, size_t *size, char *msg, size_t msg_size) {
  if (png) *png = NULL;
  if (size) *size = 0;
  if (msg && msg_size) msg[0] = '\0';
  if (!fig || !png || !size) {
    if (msg && msg_size) snprintf(msg, msg_size, "png: figure and output pointers are required");
    return VIS_ERR_INVALID;
  }
  vis_status st = vis_draw_figure(fig, 1, png, size);
  if (msg && msg_size) snprintf(msg, msg_size, "%s", fig->message);
  return st;
}

vis_status vis_figure_render_rgb(vis_figure *fig, unsigned char **rgb, int *width, int *height, char *msg,
                                 size_t msg_size) {
  if (rgb) *rgb = NULL;
  if (msg && msg_size) msg[0] = '\0';
  if (!fig || !rgb || !width || !height) {
    if (msg && msg_size) snprintf(msg, msg_size, "render: figure and output pointers are required");
    return VIS_ERR_INVALID;
  }
  size_t size = 0;
  vis_status st = vis_draw_figure(fig, 0, rgb, &size);
  if (st == VIS_OK) {
    *width = fig->width;
    *height = fig->height;
  }
  if (msg && msg_size) snprintf(msg, msg_size, "%s", fig->message);
  return st;
}

vis_status vis_axes_data_to_pixel(vis_axes *ax, double x, double y, double *px, double *py) {
  if (!ax || !px || !py) return VIS_ERR_INVALID;
  double rect[4];
  vis_transform tx, ty;
  vis_status st = vis_draw_axes_geometry(ax, rect, &tx, &ty);
  if (st != VIS_OK) return st;
  *px = vis_transform_to_pixel(&tx, x);
  *py = vis_transform_to_pixel(&ty, y);
  if (!isfinite(*px) || !isfinite(*py))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "data_to_pixel: (%g, %g) cannot be shown on these axes", x, y);
  return VIS_OK;
}

vis_status vis_axes_plot_area(vis_axes *ax, double *left, double *top, double *right, double *bottom) {
  if (!ax || !left || !top || !right || !bottom) return VIS_ERR_INVALID;
  double rect[4];
  vis_transform tx, ty;
  vis_status st = vis_draw_axes_geometry(ax, rect, &tx, &ty);
  if (st != VIS_OK) return st;
  *left = rect[0];
  *top = rect[1];
  *right = rect[2];
  *bottom = rect[3];
  return VIS_OK;
}
