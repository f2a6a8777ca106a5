/* vision/chart.c: the public calls of vision/chart.h on figures, axes, styles and themes, and the ones that
 * draw. They validate their arguments and fill the model (vision/figure.h); the series are added in
 * series.c, the drawing is in draw.h, the pixels are made by the OpenCV adapter chart_opencv.cpp. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vision/chart.h"
#include "vision/draw.h"
#include "vision/figure.h"
#include "vision/ticks.h"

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
  if (!vis_within(t->title_size, 4, 200) || !vis_within(t->axes_title_size, 4, 200) ||
      !vis_within(t->label_size, 4, 200) || !vis_within(t->tick_size, 4, 200) || !vis_within(t->legend_size, 4, 200) ||
      !vis_within(t->annotation_size, 4, 200))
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

vis_status vis_axes_set_ticks(vis_axes *ax, vis_axis axis, const double *values, const char *const *labels, size_t n) {
  if (!ax) return VIS_ERR_INVALID;
  if (axis != VIS_AXIS_X && axis != VIS_AXIS_Y) return vis_fail(ax->fig, VIS_ERR_INVALID, "ticks: unknown axis");
  if (n > VIS_TICKS_MAX || (n && (!values || !labels)))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "ticks: give 0 to %d values, each with a label", VIS_TICKS_MAX);
  for (size_t k = 0; k < n; k++)
    if (!isfinite(values[k]) || !labels[k] || (k && !(values[k] > values[k - 1])))
      return vis_fail(ax->fig, VIS_ERR_INVALID, "ticks: values must be finite and increasing, each with a label");
  vis_ticks *t = n ? calloc(1, sizeof *t) : NULL;
  if (n && !t) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  for (size_t k = 0; k < n; k++) {
    t->value[k] = values[k];
    snprintf(t->label[k], sizeof t->label[k], "%s", labels[k]);
  }
  if (t) t->count = (int)n;
  free(ax->given_ticks[axis]);
  ax->given_ticks[axis] = t;
  return vis_succeed(ax->fig);
}

vis_status vis_axes_set_legend(vis_axes *ax, vis_legend_position position) {
  if (!ax) return VIS_ERR_INVALID;
  if ((int)position < 0 || position > VIS_LEGEND_BELOW)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "legend: unknown position");
  ax->legend = position;
  return vis_succeed(ax->fig);
}

/* ---- drawing ---- */

vis_status vis_figure_png(vis_figure *fig, unsigned char **png, size_t *size, char *msg, size_t msg_size) {
  if (png) *png = NULL;
  if (size) *size = 0;
  if (!png || !size) {
    if (msg && msg_size) snprintf(msg, msg_size, "png: figure and output pointers are required");
    return VIS_ERR_INVALID;
  }
  return vis_figure_draw(fig, png, size, NULL, NULL, msg, msg_size);
}

vis_status vis_figure_svg(vis_figure *fig, unsigned char **svg, size_t *size, char *msg, size_t msg_size) {
  if (svg) *svg = NULL;
  if (size) *size = 0;
  if (!svg || !size) {
    if (msg && msg_size) snprintf(msg, msg_size, "svg: figure and output pointers are required");
    return VIS_ERR_INVALID;
  }
  return vis_figure_draw(fig, NULL, NULL, svg, size, msg, msg_size);
}

vis_status vis_figure_draw(vis_figure *fig, unsigned char **png, size_t *png_size, unsigned char **svg,
                           size_t *svg_size, char *msg, size_t msg_size) {
  if (png) *png = NULL;
  if (svg) *svg = NULL;
  if (msg && msg_size) msg[0] = '\0';
  if (!fig || (!png && !svg) || (png && !png_size) || (svg && !svg_size)) {
    if (msg && msg_size) snprintf(msg, msg_size, "draw: a figure and at least one pair of output pointers are required");
    return VIS_ERR_INVALID;
  }
  vis_draw_outputs out = {.png = png, .png_size = png_size, .svg = svg, .svg_size = svg_size};
  vis_status st = vis_draw_figure(fig, &out);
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
  vis_draw_outputs out = {.rgb = rgb, .rgb_size = &size};
  vis_status st = vis_draw_figure(fig, &out);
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
