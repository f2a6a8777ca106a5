/* tests/vision/test_vision_labels.c: where labels go and what colours say — reference-line labels that
 * overlap nothing and cover no data point (checked on the display list the backends draw), one hue per line
 * and its label, distinct colours for distinct methods, and readable text sizes. */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "vision/chart.h"
#include "vision/draw.h"     /* vis_draw_axes_labels, vis_draw_visit: where labels went */
#include "vision/internal.h" /* the display list */

#include "tests/vision/vision_support.h"

/* Axes as a force-speed chart has them: speed and force from 0, the legend where it fits. */
static vis_axes *charts_like_axes(vis_figure *fig) {
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "robot speed v [mm/s]";
  o.y_label = "peak force F [N]";
  o.x_min = 0;
  o.y_min = 0;
  vis_axes *ax = vis_axes_create(fig, &o);
  assert_non_null(ax);
  return ax;
}

/* A force-speed chart with crowded reference lines: no two labels overlap, all stay inside the plot, and
 * the legend covers no marker. */
static void test_labels_never_overlap(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_axes *ax = charts_like_axes(fig);
  double v[7], f[7];
  for (int i = 0; i < 7; i++) {
    v[i] = 50 + 100 * i;
    f[i] = 1.07 * v[i];
  }
  vis_style m = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed PFMD");
  assert_int_equal(vis_plot(ax, v, f, 7, &m), VIS_OK);
  double lv[2] = {0, 700}, lf[2] = {0, 430};
  vis_style line = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "converted with p");
  assert_int_equal(vis_plot(ax, lv, lf, 2, &line), VIS_OK);
  assert_int_equal(vis_hline(ax, 280, "limit F_{max} = 280 N", NULL), VIS_OK);
  const double speeds[] = {261, 300, 447, 454, 459, 462};
  for (int k = 0; k < 6; k++) {
    char text[64];
    snprintf(text, sizeof text, "v_{%d} = %.0f mm/s", k, speeds[k]);
    vis_style s = vis_style_line(vis_palette(k), VIS_LINE_DOTTED, NULL);
    assert_int_equal(vis_vline(ax, speeds[k], text, &s), VIS_OK);
  }
  assert_int_equal(vis_note(ax, "6 methods"), VIS_OK);
  double boxes[32][4], l, t, r, b;
  size_t n = 0;
  assert_int_equal(vis_draw_axes_labels(ax, boxes, 32, &n), VIS_OK);
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  assert_true(n >= 8); /* hline, six vlines, note (and the legend when inside) */
  for (size_t i = 0; i < n; i++) {
    assert_true(boxes[i][0] >= l - 0.5 && boxes[i][2] <= r + 0.5 && boxes[i][1] >= t - 0.5 && boxes[i][3] <= b + 0.5);
    for (size_t j = i + 1; j < n; j++) {
      int overlap = boxes[i][0] < boxes[j][2] && boxes[j][0] < boxes[i][2] && boxes[i][1] < boxes[j][3] &&
                    boxes[j][1] < boxes[i][3];
      if (overlap) fail_msg("label boxes %zu and %zu overlap", i, j);
    }
  }
  /* no box hides a marker */
  for (int k = 0; k < 7; k++) {
    double px, py;
    assert_int_equal(vis_axes_data_to_pixel(ax, v[k], f[k], &px, &py), VIS_OK);
    for (size_t i = 0; i < n; i++)
      assert_false(px > boxes[i][0] - 7 && px < boxes[i][2] + 7 && py > boxes[i][1] - 7 && py < boxes[i][3] + 7);
  }
  vis_figure_free(fig);
}

/* Text is at least ~14 px high on the default figure, and grows with the figure. */
static void test_text_sizes(void **state) {
  (void)state;
  vis_theme th;
  vis_theme_default(&th);
  assert_true(th.tick_size >= 14.0 && th.legend_size >= 14.0 && th.annotation_size >= 14.0);
  assert_true(th.label_size >= th.tick_size && th.title_size > th.label_size);
  vis_theme big = th;
  vis_theme_scale(&big, 2.0);
  assert_near(big.tick_size, 2.0 * th.tick_size, 1e-12);
  assert_int_equal(big.title_thickness, 2 * th.title_thickness);
  vis_theme same = th;
  vis_theme_scale(&same, 100.0); /* out of range: unchanged */
  assert_near(same.tick_size, th.tick_size, 0.0);
  /* a rendered capital of the tick labels is >= 14 px high: measure the "0" under the y axis */
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_min = o.y_min = 0;
  o.x_max = o.y_max = 1;
  o.grid = 0;
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[2] = {0, 1};
  assert_int_equal(vis_plot(ax, x, x, 2, NULL), VIS_OK);
  double l, t, r, b;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  image im = render(fig);
  /* dark pixels of the tick label "1.0" left of the top of the y axis */
  int top = -1, bottom = -1;
  for (int y = (int)fmax(0, t - 30); y <= (int)t + 30; y++)
    for (int xx = (int)fmax(0, l - 80); xx < (int)l - 12; xx++)
      if (color_distance(pixel(&im, xx, y), 0x000000u) < 120) {
        if (top < 0) top = y;
        bottom = y;
      }
  assert_true(top >= 0);
  assert_true(bottom - top + 1 >= 14);
  vis_free(im.rgb);
  vis_figure_free(fig);
}
/* ---- the display list of a crowded force-speed chart ---- */

enum { MAX_SEEN = 4096 };

/* What a drawing put where: the boxes of the speed lines' labels (left, top, right, bottom [px]) with their
 * colours, and the marker centres and line vertices drawn in a data series' colour. */
typedef struct {
  const vis_color *data_colors;
  size_t data_color_count;
  double label[16][4];
  vis_color label_color[16];
  char label_text[16][64];
  size_t labels;
  vis_point data[MAX_SEEN];
  size_t data_count;
} seen;

/* The text of a laid-out line, its runs joined. */
static void line_text(const vis_text_line *t, char *out, size_t size) {
  out[0] = '\0';
  for (size_t k = 0; k < t->count; k++)
    if (t->runs[k].text) strncat(out, t->runs[k].text, size - strlen(out) - 1);
}

static int is_data_color(const seen *s, vis_color c) {
  for (size_t k = 0; k < s->data_color_count; k++)
    if (s->data_colors[k] == c) return 1;
  return 0;
}

static void collect(const vis_op *ops, size_t count, void *context) {
  seen *s = context;
  for (size_t k = 0; k < count; k++) {
    const vis_op *op = &ops[k];
    if (op->kind == VIS_OP_TEXT && op->rotated && s->labels < 16) {
      char text[64];
      line_text(op->text, text, sizeof text);
      if (strncmp(text, "v", 1) != 0 || !strstr(text, "mm/s")) continue; /* not a speed line's label */
      double w = op->text->ascent + op->text->descent, h = op->text->width; /* turned 90 degrees */
      double *b = s->label[s->labels];
      b[0] = op->x, b[1] = op->y, b[2] = op->x + w, b[3] = op->y + h;
      s->label_color[s->labels] = op->color;
      snprintf(s->label_text[s->labels++], 64, "%s", text);
    } else if (op->kind == VIS_OP_CIRCLE && is_data_color(s, op->color) && s->data_count < MAX_SEEN) {
      s->data[s->data_count++] = (vis_point){op->x, op->y};
    } else if (op->kind == VIS_OP_POLYLINE && is_data_color(s, op->color)) {
      for (size_t i = 0; i < op->count && s->data_count < MAX_SEEN; i++) s->data[s->data_count++] = op->points[i];
    }
  }
}

/* The chromaticity (r, g, b shares of their sum) of c: a colour's hue and saturation without its lightness. */
static void chroma(vis_color c, double out[3]) {
  double r = (c >> 16) & 0xFF, g = (c >> 8) & 0xFF, b = c & 0xFF, sum = r + g + b;
  out[0] = sum > 0 ? r / sum : 1.0 / 3, out[1] = sum > 0 ? g / sum : 1.0 / 3, out[2] = sum > 0 ? b / sum : 1.0 / 3;
}

static double chroma_distance(vis_color a, vis_color b) {
  double x[3], y[3];
  chroma(a, x);
  chroma(b, y);
  return fmax(fabs(x[0] - y[0]), fmax(fabs(x[1] - y[1]), fabs(x[2] - y[2])));
}

/* The case of issue "Charts and report": a converted line whose last points (630-650 mm/s) sit where the
 * permissible speeds are, speed lines at 591, 592 and 598 mm/s almost on top of each other, and the limit.
 * Every speed label keeps clear of every marker and line vertex of the data (by a marker's radius), of the
 * other labels and of the frame; each label has the hue of its line, and lines of different methods have
 * labels of different colours. */
static void test_speed_labels_clear_of_data(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_axes *ax = charts_like_axes(fig);
  double v[56], conv[56], fixed[56];
  for (int i = 0; i < 56; i++) {
    v[i] = 100 + 10 * i; /* 100 .. 650 mm/s */
    conv[i] = 0.43 * v[i];
    fixed[i] = 0.52 * v[i];
  }
  vis_style m = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed PFMD");
  assert_int_equal(vis_plot(ax, v, fixed, 45, &m), VIS_OK); /* up to 540 mm/s */
  vis_style cs = vis_style_markers(VIS_COLOR_CONVERTED, VIS_MARKER_CIRCLE, "converted with p");
  cs.line_width = 3;
  assert_int_equal(vis_plot(ax, v, conv, 56, &cs), VIS_OK);
  vis_style limit = vis_style_line(VIS_COLOR_LIMIT, VIS_LINE_DASH_DOT, "limit 280 N");
  assert_int_equal(vis_hline(ax, 280, NULL, &limit), VIS_OK);
  const struct {
    double v;
    vis_color color;
  } lines[] = {{538, VIS_COLOR_FIXED}, {591, VIS_COLOR_FREE}, {592, VIS_COLOR_CONVERTED_TRIANGLE},
               {598, VIS_COLOR_ISO}, {645, VIS_COLOR_CONVERTED}};
  const size_t n_lines = sizeof lines / sizeof lines[0];
  for (size_t k = 0; k < n_lines; k++) {
    char text[64];
    snprintf(text, sizeof text, "v = %.0f mm/s", lines[k].v);
    vis_style s = vis_style_line(lines[k].color, VIS_LINE_DOTTED, NULL);
    assert_int_equal(vis_vline(ax, lines[k].v, text, &s), VIS_OK);
  }
  const vis_color data_colors[] = {VIS_COLOR_FIXED, VIS_COLOR_CONVERTED};
  seen *s = calloc(1, sizeof *s);
  assert_non_null(s);
  s->data_colors = data_colors;
  s->data_color_count = 2;
  assert_int_equal(vis_draw_visit(fig, collect, s), VIS_OK);
  assert_int_equal(s->labels, n_lines);
  assert_true(s->data_count > 100); /* the markers of both series and the converted line's vertices */
  double l, t, r, b;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  const double radius = 7.0; /* half of a 14 px marker */
  for (size_t i = 0; i < s->labels; i++) {
    const double *box = s->label[i];
    assert_true(box[0] >= l && box[2] <= r && box[1] >= t && box[3] <= b);
    for (size_t k = 0; k < s->data_count; k++) {
      const vis_point p = s->data[k];
      if (p.x > box[0] - radius && p.x < box[2] + radius && p.y > box[1] - radius && p.y < box[3] + radius)
        fail_msg("label '%s' covers a data point at (%.1f, %.1f) px", s->label_text[i], p.x, p.y);
    }
    for (size_t j = i + 1; j < s->labels; j++)
      if (box[0] < s->label[j][2] && s->label[j][0] < box[2] && box[1] < s->label[j][3] && s->label[j][1] < box[3])
        fail_msg("labels '%s' and '%s' overlap", s->label_text[i], s->label_text[j]);
  }
  /* each label in the hue of its own line (found by its text), different lines' labels in different colours */
  for (size_t i = 0; i < s->labels; i++) {
    size_t k;
    for (k = 0; k < n_lines; k++) {
      char want[32];
      snprintf(want, sizeof want, "%.0f", lines[k].v);
      if (strstr(s->label_text[i], want)) break;
    }
    assert_true(k < n_lines);
    assert_true(chroma_distance(s->label_color[i], lines[k].color) < 0.01);
    for (size_t j = 0; j < s->labels; j++)
      if (j != i) assert_true(color_distance(s->label_color[i], s->label_color[j]) >= 40);
  }
  free(s);
  vis_figure_free(fig);
}

/* The method colours, the limit's and the palette's: distinct enough to tell apart (each pair differs by
 * at least 60 in some channel), the limit in no method's colour, neighbours of the palette distinct. */
static void test_distinct_colours(void **state) {
  (void)state;
  const vis_color methods[] = {VIS_COLOR_FIXED, VIS_COLOR_FREE, VIS_COLOR_CONVERTED, VIS_COLOR_CONVERTED_TRIANGLE,
                               VIS_COLOR_ISO, VIS_COLOR_LIMIT};
  const size_t n = sizeof methods / sizeof methods[0];
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) assert_true(color_distance(methods[i], methods[j]) >= 60);
  for (int i = 0; i < 8; i++)
    for (int j = i + 1; j < 8; j++) assert_true(vis_palette(i) != vis_palette(j));
  assert_int_equal(vis_palette(8), vis_palette(0));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_labels_never_overlap),
      cmocka_unit_test(test_speed_labels_clear_of_data),
      cmocka_unit_test(test_distinct_colours),
      cmocka_unit_test(test_text_sizes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
