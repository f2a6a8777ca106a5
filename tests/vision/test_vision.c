/* tests/vision/test_vision.c: ticks and scaling, contours on analytic fields, pixels landing where their
 * data say, and every bad-data case giving a status or a "no data" chart instead of a crash (labels and
 * colours: test_vision_labels.c; the SVG backend: test_vision_svg.c). */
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
#include "vision/contour.h"
#include "vision/internal.h" /* vis_colormap_at: the expected colours */
#include "vision/ticks.h"

#include "tests/vision/vision_support.h"

/* ---- helpers ---- */

static int is_nice(double step) {
  double e = floor(log10(step));
  double m = step / pow(10.0, e);
  return fabs(m - 1.0) < 1e-9 || fabs(m - 2.0) < 1e-9 || fabs(m - 5.0) < 1e-9 || fabs(m - 10.0) < 1e-9;
}

/* ---- ticks ---- */

static void test_nice_step(void **state) {
  (void)state;
  assert_near(vis_nice_step(0.7), 1.0, 1e-12);
  assert_near(vis_nice_step(1.0), 1.0, 1e-12);
  assert_near(vis_nice_step(1.1), 2.0, 1e-12);
  assert_near(vis_nice_step(2.1), 5.0, 1e-12);
  assert_near(vis_nice_step(5.1), 10.0, 1e-12);
  assert_near(vis_nice_step(0.00034), 0.0005, 1e-15);
  assert_near(vis_nice_step(3.2e7), 5e7, 1e-3);
  assert_true(isnan(vis_nice_step(0.0)));
  assert_true(isnan(vis_nice_step(-1.0)));
  assert_true(isnan(vis_nice_step(NAN)));
  assert_true(isnan(vis_nice_step(INFINITY)));
}

static void check_linear_ticks(double lo, double hi, int max_ticks) {
  vis_ticks t;
  assert_int_equal(vis_ticks_linear(lo, hi, max_ticks, &t), VIS_OK);
  if (t.count < 2 || t.count > max_ticks + (max_ticks < 4 ? 1 : 0))
    fail_msg("[%g, %g] max %d: %d ticks", lo, hi, max_ticks, t.count);
  assert_true(is_nice(t.step));
  double span = hi - lo;
  for (int k = 0; k < t.count; k++) {
    double v = t.value[k];
    assert_true(v >= lo - 1e-9 * span && v <= hi + 1e-9 * span);
    double q = v / t.step;
    if (fabs(q - round(q)) > 1e-6) fail_msg("[%g, %g]: tick %.17g not a multiple of %g", lo, hi, v, t.step);
    assert_true(t.label[k][0] != '\0');
    if (k) {
      assert_true(v > t.value[k - 1]);
      assert_near(v - t.value[k - 1], t.step, 1e-6 * t.step);
      if (strcmp(t.label[k], t.label[k - 1]) == 0) fail_msg("[%g, %g]: repeated label %s", lo, hi, t.label[k]);
    }
    if (v == 0.0) assert_string_equal(t.label[k], "0");
    if (t.label[k][0] == '-') assert_true(v < 0.0); /* no "-0" */
  }
}

static void test_ticks_linear_many_ranges(void **state) {
  (void)state;
  const double ranges[][2] = {{0, 1},          {0, 700},       {-3.7, 12.2},    {1e-9, 3e-9},      {1e12, 5e12},
                              {-1e6, -2e5},    {0.999, 1.001}, {-0.5, 0.5},     {1000, 1000.001},  {0, 1e300},
                              {-1e-300, 1e-300}, {-273.15, 1e4}, {3.3, 3.31},   {-17.3, 17.3},     {0.05, 0.65},
                              {12, 68},        {1, 2},         {-1e-3, 2e-3},   {123456789, 123456790}};
  for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++)
    for (int m = 2; m <= 16; m += 2) check_linear_ticks(ranges[i][0], ranges[i][1], m);
}

static void test_ticks_linear_labels(void **state) {
  (void)state;
  vis_ticks t;
  assert_int_equal(vis_ticks_linear(0, 700, 8, &t), VIS_OK);
  assert_int_equal(t.count, 8);
  assert_string_equal(t.label[0], "0");
  assert_string_equal(t.label[1], "100");
  assert_string_equal(t.label[7], "700");

  assert_int_equal(vis_ticks_linear(0, 1, 6, &t), VIS_OK);
  assert_int_equal(t.count, 6);
  assert_string_equal(t.label[0], "0");
  assert_string_equal(t.label[1], "0.2");
  assert_near(t.value[3], 0.6, 1e-15);

  assert_int_equal(vis_ticks_linear(-1, 1, 5, &t), VIS_OK);
  assert_string_equal(t.label[0], "-1.0");
  assert_string_equal(t.label[2], "0");
  assert_string_equal(t.label[4], "1.0");

  /* huge and tiny values share a power of ten */
  assert_int_equal(vis_ticks_linear(0, 5e6, 6, &t), VIS_OK);
  assert_string_equal(t.label[1], "1" "\xC3\x97" "10^{6}");
  assert_int_equal(vis_ticks_linear(0, 2e-5, 5, &t), VIS_OK);
  assert_string_equal(t.label[1], "0.5" "\xC3\x97" "10^{-5}");

  /* 0.1 + 0.2 style rounding never shows */
  assert_int_equal(vis_ticks_linear(0, 0.3, 4, &t), VIS_OK);
  assert_near(t.value[3], 0.3, 0.0);

  /* bad arguments */
  assert_int_equal(vis_ticks_linear(1, 1, 5, &t), VIS_ERR_INVALID);
  assert_int_equal(vis_ticks_linear(2, 1, 5, &t), VIS_ERR_INVALID);
  assert_int_equal(vis_ticks_linear(NAN, 1, 5, &t), VIS_ERR_INVALID);
  assert_int_equal(vis_ticks_linear(0, INFINITY, 5, &t), VIS_ERR_INVALID);
  assert_int_equal(vis_ticks_linear(0, 1, 1, &t), VIS_ERR_INVALID);
  assert_int_equal(vis_ticks_linear(-1e308, 1e308, 5, &t), VIS_ERR_INVALID); /* the span overflows */
  assert_int_equal(vis_ticks_linear(0, 1, 5, NULL), VIS_ERR_INVALID);
}

static int is_power_of_ten(double v) {
  double e = log10(v);
  return fabs(e - round(e)) < 1e-9;
}

static void test_ticks_log(void **state) {
  (void)state;
  vis_ticks t;
  /* six decades: every decade, labelled 10^{k} */
  assert_int_equal(vis_ticks_log(1, 1e6, 10, &t), VIS_OK);
  assert_int_equal(t.count, 7);
  for (int k = 0; k < t.count; k++) {
    assert_true(is_power_of_ten(t.value[k]));
    char want[32];
    snprintf(want, sizeof want, "10^{%d}", k);
    assert_string_equal(t.label[k], want);
  }
  assert_true(t.minor_count > 0);
  /* plain labels when all decades are readable numbers */
  assert_int_equal(vis_ticks_log(0.001, 1000, 10, &t), VIS_OK);
  assert_int_equal(t.count, 7);
  assert_string_equal(t.label[0], "0.001");
  assert_string_equal(t.label[3], "1");
  assert_string_equal(t.label[6], "1000");
  /* 24 decades with at most 8 ticks: every 4th decade */
  assert_int_equal(vis_ticks_log(1e-12, 1e12, 8, &t), VIS_OK);
  assert_true(t.count >= 2 && t.count <= 8);
  for (int k = 0; k < t.count; k++) assert_true(is_power_of_ten(t.value[k]));
  for (int k = 1; k < t.count; k++) assert_near(log10(t.value[k]) - log10(t.value[k - 1]), t.step, 1e-9);
  /* up to three decades: 1-2-5 */
  assert_int_equal(vis_ticks_log(0.5, 100, 12, &t), VIS_OK);
  const double want125[] = {0.5, 1, 2, 5, 10, 20, 50, 100};
  assert_int_equal(t.count, 8);
  for (int k = 0; k < 8; k++) assert_near(t.value[k], want125[k], 1e-12);
  /* inside one decade */
  assert_int_equal(vis_ticks_log(1.5, 6, 8, &t), VIS_OK);
  assert_true(t.count >= 2);
  assert_int_equal(vis_ticks_log(2, 4, 8, &t), VIS_OK); /* no 1-2-5 pair: linear ticks */
  assert_true(t.count >= 2);
  for (int k = 0; k < t.count; k++) assert_true(t.value[k] >= 2 && t.value[k] <= 4);
  /* domain */
  assert_int_equal(vis_ticks_log(0, 10, 8, &t), VIS_ERR_LOG_DOMAIN);
  assert_int_equal(vis_ticks_log(-1, 10, 8, &t), VIS_ERR_LOG_DOMAIN);
  assert_int_equal(vis_ticks_log(10, 1, 8, &t), VIS_ERR_INVALID);
  /* tiny and huge */
  assert_int_equal(vis_ticks_log(1e-300, 1e300, 12, &t), VIS_OK);
  assert_true(t.count >= 2 && t.count <= 12);
}

static void test_transform(void **state) {
  (void)state;
  vis_transform t;
  assert_int_equal(vis_transform_init(&t, VIS_SCALE_LINEAR, 0, 10, 100, 300), VIS_OK);
  assert_near(vis_transform_to_pixel(&t, 5), 200, 1e-12);
  assert_near(vis_transform_to_pixel(&t, 0), 100, 1e-12);
  assert_near(vis_transform_to_pixel(&t, -5), 0, 1e-12);
  assert_near(vis_transform_to_data(&t, 250), 7.5, 1e-12);
  assert_true(isnan(vis_transform_to_pixel(&t, NAN)));
  assert_true(isnan(vis_transform_to_pixel(&t, INFINITY)));
  /* y axis: pixels grow downwards */
  assert_int_equal(vis_transform_init(&t, VIS_SCALE_LINEAR, -1, 1, 500, 100), VIS_OK);
  assert_near(vis_transform_to_pixel(&t, 1), 100, 1e-12);
  assert_near(vis_transform_to_pixel(&t, 0), 300, 1e-12);
  /* log */
  assert_int_equal(vis_transform_init(&t, VIS_SCALE_LOG, 1, 100, 0, 200), VIS_OK);
  assert_near(vis_transform_to_pixel(&t, 10), 100, 1e-9);
  assert_near(vis_transform_to_data(&t, 50), pow(10, 0.5), 1e-9);
  assert_true(isnan(vis_transform_to_pixel(&t, 0)));
  assert_true(isnan(vis_transform_to_pixel(&t, -3)));
  for (double v = 1.0; v <= 100.0; v *= 1.7)
    assert_near(vis_transform_to_data(&t, vis_transform_to_pixel(&t, v)), v, 1e-9 * v);
  /* bad */
  assert_int_equal(vis_transform_init(&t, VIS_SCALE_LOG, 0, 100, 0, 200), VIS_ERR_LOG_DOMAIN);
  assert_int_equal(vis_transform_init(&t, VIS_SCALE_LINEAR, 1, 1, 0, 200), VIS_ERR_INVALID);
  assert_int_equal(vis_transform_init(&t, VIS_SCALE_LINEAR, 0, 1, 5, 5), VIS_ERR_INVALID);
}

static void test_format(void **state) {
  (void)state;
  char buf[32];
  vis_format_fixed(-0.0001, 2, buf, sizeof buf);
  assert_string_equal(buf, "0.00");
  vis_format_fixed(-1.25, 1, buf, sizeof buf);
  assert_string_equal(buf, "-1.2");
  vis_format_short(-0.0, buf, sizeof buf);
  assert_string_equal(buf, "0");
  vis_format_short(0.25, buf, sizeof buf);
  assert_string_equal(buf, "0.25");
}

/* ---- contours ---- */

static void test_contour_circle(void **state) {
  (void)state;
  enum { N = 61 };
  double x[N], y[N], z[N * N];
  for (int i = 0; i < N; i++) x[i] = y[i] = -2.0 + 4.0 * i / (N - 1);
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) z[j * N + i] = x[i] * x[i] + y[j] * y[j] - 1.0;
  vis_contour_set set;
  assert_int_equal(vis_contour_compute(x, N, y, N, z, 0.0, &set), VIS_OK);
  assert_int_equal(set.count, 1);
  assert_true(set.lines[0].closed);
  assert_true(set.lines[0].count > 40);
  double area = 0.0;
  const vis_contour_line *l = &set.lines[0];
  for (size_t k = 0; k < l->count; k++) {
    double px = l->xy[2 * k], py = l->xy[2 * k + 1];
    assert_near(hypot(px, py), 1.0, 2e-3);
    size_t n = (k + 1) % l->count;
    area += px * l->xy[2 * n + 1] - l->xy[2 * n] * py;
  }
  assert_near(fabs(area) / 2.0, M_PI, 0.01 * M_PI);
  vis_contour_set_free(&set);

  /* a radius-1.5 circle at level 1.25 */
  assert_int_equal(vis_contour_compute(x, N, y, N, z, 1.25, &set), VIS_OK);
  assert_int_equal(set.count, 1);
  for (size_t k = 0; k < set.lines[0].count; k++)
    assert_near(hypot(set.lines[0].xy[2 * k], set.lines[0].xy[2 * k + 1]), 1.5, 3e-3);
  vis_contour_set_free(&set);

  /* a level the field never reaches */
  assert_int_equal(vis_contour_compute(x, N, y, N, z, 50.0, &set), VIS_OK);
  assert_int_equal(set.count, 0);
  vis_contour_set_free(&set);

  /* a hole of NaN cuts the circle open */
  for (int j = 25; j < 36; j++)
    for (int i = 45; i < 55; i++) z[j * N + i] = NAN;
  assert_int_equal(vis_contour_compute(x, N, y, N, z, 0.0, &set), VIS_OK);
  assert_true(set.count >= 1);
  for (size_t k = 0; k < set.count; k++) assert_false(set.lines[k].closed);
  vis_contour_set_free(&set);
}

static void test_contour_saddle_and_bad_grids(void **state) {
  (void)state;
  enum { N = 41 };
  double x[N], y[N], z[N * N];
  for (int i = 0; i < N; i++) x[i] = y[i] = -1.0 + 2.0 * i / (N - 1);
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) z[j * N + i] = x[i] * y[j];
  vis_contour_set set;
  /* x y = 0.1: two hyperbola branches, in the first and the third quadrant */
  assert_int_equal(vis_contour_compute(x, N, y, N, z, 0.1, &set), VIS_OK);
  assert_int_equal(set.count, 2);
  for (size_t k = 0; k < set.count; k++) {
    assert_false(set.lines[k].closed);
    for (size_t p = 0; p < set.lines[k].count; p++) {
      double px = set.lines[k].xy[2 * p], py = set.lines[k].xy[2 * p + 1];
      assert_near(px * py, 0.1, 2e-3);
    }
  }
  vis_contour_set_free(&set);
  /* bad grids */
  double unsorted[3] = {0, 2, 1}, z9[9] = {0};
  assert_int_equal(vis_contour_compute(unsorted, 3, unsorted, 3, z9, 0.5, &set), VIS_ERR_INVALID);
  assert_int_equal(vis_contour_compute(x, 1, y, 9, z9, 0.5, &set), VIS_ERR_INVALID);
  assert_int_equal(vis_contour_compute(x, 3, y, 3, NULL, 0.5, &set), VIS_ERR_INVALID);
  assert_int_equal(vis_contour_compute(x, 3, y, 3, z9, NAN, &set), VIS_ERR_INVALID);
  assert_int_equal(set.count, 0);
}

/* ---- pixels ---- */

static void test_line_and_marker_land_on_data(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(500, 400);
  vis_axes *ax = plain_axes(fig);
  double lx[2] = {0, 10}, ly[2] = {5, 5};
  vis_style red = vis_style_line(0xFF0000u, VIS_LINE_SOLID, NULL);
  assert_int_equal(vis_plot(ax, lx, ly, 2, &red), VIS_OK);
  vis_style blue = vis_style_line(0x0000FFu, VIS_LINE_SOLID, NULL);
  assert_int_equal(vis_vline(ax, 2.0, NULL, &blue), VIS_OK);
  double mx[2] = {7, 8}, my[2] = {2, 8};
  vis_style green = vis_style_markers(0x00A000u, VIS_MARKER_SQUARE, NULL);
  assert_int_equal(vis_plot(ax, mx, my, 2, &green), VIS_OK);
  image im = render(fig);

  double px, py;
  assert_int_equal(vis_axes_data_to_pixel(ax, 5, 5, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0xFF0000u) < 40);
  assert_true(color_distance(pixel(&im, px, py - 8), 0xFFFFFFu) < 10);
  assert_true(color_distance(pixel(&im, px, py + 8), 0xFFFFFFu) < 10);
  /* the vertical reference line at x = 2 */
  assert_int_equal(vis_axes_data_to_pixel(ax, 2, 8, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0x0000FFu) < 60);
  assert_true(color_distance(pixel(&im, px + 6, py), 0xFFFFFFu) < 10);
  /* markers */
  for (int k = 0; k < 2; k++) {
    assert_int_equal(vis_axes_data_to_pixel(ax, mx[k], my[k], &px, &py), VIS_OK);
    assert_true(color_distance(pixel(&im, px, py), 0x00A000u) < 10);
    assert_true(color_distance(pixel(&im, px + 4, py - 4), 0x00A000u) < 10);
    assert_true(color_distance(pixel(&im, px + 15, py), 0xFFFFFFu) < 10);
  }
  /* the corners of the plot are the data range */
  double l, t, r, b;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  assert_int_equal(vis_axes_data_to_pixel(ax, 0, 0, &px, &py), VIS_OK);
  assert_near(px, l, 1e-9);
  assert_near(py, b, 1e-9);
  assert_int_equal(vis_axes_data_to_pixel(ax, 10, 10, &px, &py), VIS_OK);
  assert_near(px, r, 1e-9);
  assert_near(py, t, 1e-9);
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_log_axis_pixels(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(600, 400);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_scale = VIS_SCALE_LOG;
  o.x_min = 1;
  o.x_max = 1000;
  o.y_min = 0;
  o.y_max = 1;
  o.grid = 0;
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[1] = {10}, y[1] = {0.5};
  vis_style s = vis_style_markers(0xD55E00u, VIS_MARKER_CIRCLE, NULL);
  assert_int_equal(vis_plot(ax, x, y, 1, &s), VIS_OK);
  double l, t, r, b, px, py;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  assert_int_equal(vis_axes_data_to_pixel(ax, 10, 0.5, &px, &py), VIS_OK);
  assert_near(px, l + (r - l) / 3.0, 1e-6);
  assert_near(py, 0.5 * (t + b), 1e-6);
  image im = render(fig);
  assert_true(color_distance(pixel(&im, px, py), 0xD55E00u) < 10);
  assert_int_equal(vis_axes_data_to_pixel(ax, -1, 0.5, &px, &py), VIS_ERR_INVALID);
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_heatmap_colours(void **state) {
  (void)state;
  enum { N = 11 };
  double x[N], y[N], z[N * N];
  for (int i = 0; i < N; i++) x[i] = y[i] = i / (double)(N - 1);
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) z[j * N + i] = x[i];
  vis_figure *fig = vis_figure_create(600, 400);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.grid = 0;
  vis_axes *ax = vis_axes_create(fig, &o);
  vis_heatmap_options h;
  vis_heatmap_options_default(&h);
  h.z_min = 0;
  h.z_max = 1;
  assert_int_equal(vis_heatmap(ax, x, N, y, N, z, &h), VIS_OK);
  image im = render(fig);
  double px, py;
  assert_int_equal(vis_axes_data_to_pixel(ax, 0.01, 0.5, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px + 1, py), 0x440154u) < 16);
  assert_int_equal(vis_axes_data_to_pixel(ax, 0.99, 0.5, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px - 1, py), 0xFDE725u) < 16);
  vis_free(im.rgb);
  vis_figure_free(fig);

  /* diverging: white at the centre, red below, blue above */
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) z[j * N + i] = 20.0 * (x[i] - 0.5);
  fig = vis_figure_create(600, 400);
  ax = vis_axes_create(fig, &o);
  h.colormap = VIS_COLORMAP_DIVERGING;
  h.center = 0.0;
  h.z_min = h.z_max = NAN;
  assert_int_equal(vis_heatmap(ax, x, N, y, N, z, &h), VIS_OK);
  double level[1] = {0.0};
  im = render(fig);
  assert_int_equal(vis_axes_data_to_pixel(ax, 0.5, 0.3, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0xF7F7F7u) < 12);
  assert_int_equal(vis_axes_data_to_pixel(ax, 0.02, 0.3, &px, &py), VIS_OK);
  vis_color low = pixel(&im, px + 1, py);
  assert_true(((low >> 16) & 0xFF) > (low & 0xFF) + 60); /* red dominates */
  assert_int_equal(vis_axes_data_to_pixel(ax, 0.98, 0.3, &px, &py), VIS_OK);
  vis_color high = pixel(&im, px - 1, py);
  assert_true((high & 0xFF) > ((high >> 16) & 0xFF) + 60); /* blue dominates */
  vis_free(im.rgb);
  /* the zero contour is drawn where z = 0, in black */
  vis_style cs = vis_style_line(0x000000u, VIS_LINE_SOLID, NULL);
  assert_int_equal(vis_contour(ax, x, N, y, N, z, level, 1, &cs, 0), VIS_OK);
  im = render(fig);
  assert_int_equal(vis_axes_data_to_pixel(ax, 0.5, 0.3, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0x000000u) < 60);
  vis_free(im.rgb);
  vis_figure_free(fig);
}

/* Flat cells: centred on the grid points, the map reaching half a cell beyond the first and last. */
static void test_heatmap_cells(void **state) {
  (void)state;
  double x[3] = {10, 20, 30}, y[2] = {1, 2}, z[6] = {0, 1, 2, 3, 4, 5};
  vis_figure *fig = vis_figure_create(600, 400);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.grid = 0;
  vis_axes *ax = vis_axes_create(fig, &o);
  vis_heatmap_options h;
  vis_heatmap_options_default(&h);
  h.smooth = 0;
  h.z_min = 0;
  h.z_max = 5;
  assert_int_equal(vis_heatmap(ax, x, 3, y, 2, z, &h), VIS_OK);
  double l, t, r, b, px, py;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  assert_int_equal(vis_axes_data_to_pixel(ax, 5, 0.5, &px, &py), VIS_OK);
  assert_near(px, l, 1e-6);
  assert_near(py, b, 1e-6);
  assert_int_equal(vis_axes_data_to_pixel(ax, 35, 2.5, &px, &py), VIS_OK);
  assert_near(px, r, 1e-6);
  assert_near(py, t, 1e-6);
  image im = render(fig);
  for (int j = 0; j < 2; j++)
    for (int i = 0; i < 3; i++) {
      /* the whole cell has the colour of its point: test near its corner too */
      vis_color want = vis_colormap_at(VIS_COLORMAP_SEQUENTIAL, z[j * 3 + i] / 5.0, 0);
      assert_int_equal(vis_axes_data_to_pixel(ax, x[i] + 4.0, y[j] - 0.4, &px, &py), VIS_OK);
      assert_true(color_distance(pixel(&im, px, py), want) < 6);
      assert_int_equal(vis_axes_data_to_pixel(ax, x[i], y[j], &px, &py), VIS_OK);
      assert_true(color_distance(pixel(&im, px, py), want) < 6);
    }
  vis_free(im.rgb);
  vis_figure_free(fig);
}

/* ---- bad data ---- */

static int has_grey_text(const image *im, double l, double t, double r, double b) {
  /* "no data" is drawn in VIS_COLOR_GREY in the middle of the plot */
  return colour_near(im, 0.5 * (l + r), 0.5 * (t + b), (int)(0.25 * (r - l)), VIS_COLOR_GREY, 30);
}

static void test_bad_data_statuses(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(400, 300);
  vis_axes *ax = vis_axes_create(fig, NULL);
  assert_non_null(ax);
  double x[3] = {1, 2, 3}, y[3] = {1, 2, 3}, nan3[3] = {NAN, NAN, NAN}, inf3[3] = {INFINITY, -INFINITY, NAN};

  assert_int_equal(vis_plot(ax, x, y, 0, NULL), VIS_ERR_NO_DATA);
  assert_non_null(strstr(vis_figure_message(fig), "no data"));
  assert_int_equal(vis_plot(ax, NULL, NULL, 0, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_plot(ax, NULL, y, 3, NULL), VIS_ERR_INVALID);
  assert_int_equal(vis_plot(ax, x, nan3, 3, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_plot(ax, inf3, y, 3, NULL), VIS_ERR_NO_DATA);
  vis_style none = vis_style_line(0, VIS_LINE_SOLID, NULL);
  none.line_width = 0;
  assert_int_equal(vis_plot(ax, x, y, 3, &none), VIS_ERR_INVALID);
  vis_style bad = vis_style_line(0, VIS_LINE_SOLID, NULL);
  bad.line_width = NAN;
  assert_int_equal(vis_plot(ax, x, y, 3, &bad), VIS_ERR_INVALID);
  bad = vis_style_line(0x1000000u, VIS_LINE_SOLID, NULL);
  assert_int_equal(vis_plot(ax, x, y, 3, &bad), VIS_ERR_INVALID);
  bad = vis_style_line(0, (vis_line_style)42, NULL);
  assert_int_equal(vis_plot(ax, x, y, 3, &bad), VIS_ERR_INVALID);

  assert_int_equal(vis_errorbars(ax, x, NULL, nan3, nan3, 3, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_errorbars(ax, x, NULL, NULL, y, 3, NULL), VIS_ERR_INVALID);
  assert_int_equal(vis_fill(ax, x, nan3, 3, 0.0, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_fill(ax, x, y, 3, NAN, NULL), VIS_ERR_INVALID);
  assert_int_equal(vis_fill_between(ax, x, NULL, y, 3, NULL), VIS_ERR_INVALID);
  assert_int_equal(vis_polygon(ax, x, nan3, 3, 1, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_histogram(ax, nan3, 3, NULL, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_histogram(ax, y, 0, NULL, NULL), VIS_ERR_NO_DATA);
  double bad_edges[3] = {0, 2, 1};
  vis_histogram_bins hb = {bad_edges, 3, 0};
  assert_int_equal(vis_histogram(ax, y, 3, &hb, NULL), VIS_ERR_INVALID);
  double far_edges[2] = {100, 200};
  hb.edges = far_edges;
  hb.edge_count = 2;
  assert_int_equal(vis_histogram(ax, y, 3, &hb, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_hline(ax, NAN, "x", NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_vline(ax, INFINITY, "x", NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_text(ax, NAN, 1, "x", VIS_ANCHOR_CENTER, 0), VIS_ERR_NO_DATA);
  assert_int_equal(vis_text(ax, 1, 1, "", VIS_ANCHOR_CENTER, 0), VIS_ERR_NO_DATA);
  assert_int_equal(vis_text(ax, 1, 1, "x", (vis_anchor)99, 0), VIS_ERR_INVALID);
  assert_int_equal(vis_note(ax, NULL), VIS_ERR_NO_DATA);

  /* grids */
  double g[2] = {0, 1}, z4[4] = {NAN, NAN, NAN, NAN}, zok[4] = {0, 1, 2, 3}, desc[2] = {1, 0};
  assert_int_equal(vis_heatmap(ax, g, 2, g, 2, z4, NULL), VIS_ERR_NO_DATA);
  assert_int_equal(vis_heatmap(ax, g, 1, g, 2, zok, NULL), VIS_ERR_INVALID);
  assert_int_equal(vis_heatmap(ax, desc, 2, g, 2, zok, NULL), VIS_ERR_INVALID);
  assert_int_equal(vis_heatmap(ax, g, 0, g, 0, zok, NULL), VIS_ERR_NO_DATA);
  vis_heatmap_options ho;
  vis_heatmap_options_default(&ho);
  ho.z_min = 2;
  ho.z_max = 1;
  assert_int_equal(vis_heatmap(ax, g, 2, g, 2, zok, &ho), VIS_ERR_INVALID);
  double lv[1] = {NAN};
  assert_int_equal(vis_contour(ax, g, 2, g, 2, zok, lv, 1, NULL, 1), VIS_ERR_INVALID);
  assert_int_equal(vis_contour(ax, g, 2, g, 2, zok, lv, 0, NULL, 1), VIS_ERR_NO_DATA);

  /* ranges and options */
  assert_int_equal(vis_axes_set_range(ax, VIS_AXIS_X, 2, 1), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_range(ax, VIS_AXIS_X, 1, 1), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_range(ax, VIS_AXIS_X, INFINITY, NAN), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_range(ax, (vis_axis)5, 0, 1), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_scale(ax, VIS_AXIS_Y, (vis_scale)7), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_legend(ax, (vis_legend_position)99), VIS_ERR_INVALID);

  /* nothing was added: the chart says "no data" */
  double l, t, r, b;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  image im = render(fig);
  assert_true(has_grey_text(&im, l, t, r, b));
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_log_axis_bad_values(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(400, 300);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.y_scale = VIS_SCALE_LOG;
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[3] = {1, 2, 3}, y0[3] = {0, -1, 0}, ymix[3] = {-1, 10, 100};
  assert_int_equal(vis_plot(ax, x, y0, 3, NULL), VIS_ERR_NO_DATA);
  assert_non_null(strstr(vis_figure_message(fig), "log"));
  assert_int_equal(vis_hline(ax, 0.0, "zero", NULL), VIS_ERR_LOG_DOMAIN);
  assert_int_equal(vis_fill(ax, x, ymix, 3, 0.0, NULL), VIS_ERR_LOG_DOMAIN);
  assert_int_equal(vis_axes_set_range(ax, VIS_AXIS_Y, 0, 10), VIS_ERR_LOG_DOMAIN);
  assert_int_equal(vis_axes_set_range(ax, VIS_AXIS_Y, -5, NAN), VIS_ERR_LOG_DOMAIN);
  /* partly positive: drawn, the rest left out with a warning */
  assert_int_equal(vis_plot(ax, x, ymix, 3, NULL), VIS_OK);
  char msg[512];
  unsigned char *png = NULL;
  size_t size = 0;
  assert_int_equal(vis_figure_png(fig, &png, &size, msg, sizeof msg), VIS_OK);
  assert_non_null(strstr(msg, "not positive"));
  vis_free(png);
  vis_figure_free(fig);

  /* data added on a linear axis, the axis made log afterwards: nothing positive -> "no data" */
  fig = vis_figure_create(400, 300);
  ax = vis_axes_create(fig, NULL);
  assert_int_equal(vis_plot(ax, x, y0, 3, NULL), VIS_OK);
  assert_int_equal(vis_axes_set_scale(ax, VIS_AXIS_Y, VIS_SCALE_LOG), VIS_OK);
  double l, t, r, b;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  image im = render(fig);
  assert_true(has_grey_text(&im, l, t, r, b));
  assert_non_null(strstr(vis_figure_message(fig), "no data"));
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_nan_gaps_and_single_points(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(500, 400);
  vis_axes *ax = plain_axes(fig);
  /* a NaN breaks the line: nothing between x = 4 and x = 6 */
  double x[5] = {0, 4, 5, 6, 10}, y[5] = {5, 5, NAN, 5, 5};
  vis_style s = vis_style_line(0xFF0000u, VIS_LINE_SOLID, NULL);
  assert_int_equal(vis_plot(ax, x, y, 5, &s), VIS_OK);
  /* a single point of a line-only series is a dot */
  double sx[1] = {3}, sy[1] = {8};
  vis_style d = vis_style_line(0x0000FFu, VIS_LINE_SOLID, NULL);
  assert_int_equal(vis_plot(ax, sx, sy, 1, &d), VIS_OK);
  image im = render(fig);
  double px, py;
  assert_int_equal(vis_axes_data_to_pixel(ax, 2, 5, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0xFF0000u) < 40);
  assert_int_equal(vis_axes_data_to_pixel(ax, 5, 5, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0xFFFFFFu) < 10);
  assert_int_equal(vis_axes_data_to_pixel(ax, 3, 8, &px, &py), VIS_OK);
  assert_true(color_distance(pixel(&im, px, py), 0x0000FFu) < 40);
  assert_non_null(strstr(vis_figure_message(fig), "non-finite"));
  vis_free(im.rgb);
  vis_figure_free(fig);

  /* automatic ranges around a single point and a single histogram value */
  fig = vis_figure_create(400, 300);
  ax = vis_axes_create(fig, NULL);
  double one[1] = {42.0};
  vis_style m = vis_style_markers(0x009E73u, VIS_MARKER_DIAMOND, "one");
  assert_int_equal(vis_plot(ax, one, one, 1, &m), VIS_OK);
  assert_int_equal(vis_axes_data_to_pixel(ax, 42.0, 42.0, &px, &py), VIS_OK);
  double l, t, r, b;
  assert_int_equal(vis_axes_plot_area(ax, &l, &t, &r, &b), VIS_OK);
  assert_near(px, 0.5 * (l + r), 1e-6);
  assert_near(py, 0.5 * (t + b), 1e-6);
  im = render(fig);
  assert_true(color_distance(pixel(&im, px, py), 0x009E73u) < 10);
  vis_free(im.rgb);
  vis_figure_free(fig);

  fig = vis_figure_create(400, 300);
  ax = vis_axes_create(fig, NULL);
  assert_int_equal(vis_histogram(ax, one, 1, NULL, NULL), VIS_OK);
  im = render(fig);
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_figure_and_axes_misuse(void **state) {
  (void)state;
  assert_null(vis_figure_create(0, 100));
  assert_null(vis_figure_create(100, 99));
  assert_null(vis_figure_create(100000, 100));
  vis_figure_free(NULL);
  vis_free(NULL);
  assert_int_equal(vis_plot(NULL, NULL, NULL, 0, NULL), VIS_ERR_INVALID);
  assert_null(vis_axes_create(NULL, NULL));
  assert_string_equal(vis_figure_message(NULL), "");

  vis_figure *fig = vis_figure_create(800, 600);
  assert_int_equal(vis_figure_set_grid(fig, 0, 1), VIS_ERR_INVALID);
  assert_int_equal(vis_figure_set_grid(fig, 2, 2), VIS_OK);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.row = 2;
  assert_null(vis_axes_create(fig, &o));
  o.row = 1;
  o.col = 1;
  assert_non_null(vis_axes_create(fig, &o));
  assert_null(vis_axes_create(fig, &o)); /* the cell is taken */
  assert_int_equal(vis_figure_set_grid(fig, 1, 1), VIS_ERR_INVALID);
  o.row = 0;
  o.x_min = 3;
  o.x_max = 1;
  assert_null(vis_axes_create(fig, &o));
  o.x_min = o.x_max = NAN;
  o.y_scale = VIS_SCALE_LOG;
  o.y_min = -1;
  assert_null(vis_axes_create(fig, &o));
  assert_non_null(strstr(vis_figure_message(fig), "log"));

  vis_theme th;
  vis_theme_default(&th);
  th.tick_size = 0;
  assert_int_equal(vis_figure_set_theme(fig, &th), VIS_ERR_INVALID);
  vis_theme_default(&th);
  th.font = (vis_font)9;
  assert_int_equal(vis_figure_set_theme(fig, &th), VIS_ERR_INVALID);
  assert_int_equal(vis_figure_set_theme(fig, NULL), VIS_ERR_INVALID);

  unsigned char *png = (unsigned char *)1;
  size_t size = 1;
  assert_int_equal(vis_figure_png(NULL, &png, &size, NULL, 0), VIS_ERR_INVALID);
  assert_null(png);
  assert_int_equal(vis_figure_png(fig, NULL, &size, NULL, 0), VIS_ERR_INVALID);
  int w, h;
  assert_int_equal(vis_figure_render_rgb(fig, NULL, &w, &h, NULL, 0), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_data_to_pixel(NULL, 0, 0, NULL, NULL), VIS_ERR_INVALID);
  vis_figure_free(fig);

  /* a figure without axes still draws, and says "no data" */
  fig = vis_figure_create(300, 200);
  vis_figure_set_title(fig, "empty");
  image im = render(fig);
  assert_true(colour_near(&im, 150, 100, 60, VIS_COLOR_GREY, 30));
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_png_and_determinism(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(640, 480);
  vis_figure_set_title(fig, "PNG");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "speed v [mm/s]";
  o.y_label = "peak force F [N]";
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[4] = {50, 150, 250, 350}, y[4] = {60, 170, 260, 380};
  vis_style s = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed");
  assert_int_equal(vis_plot(ax, x, y, 4, &s), VIS_OK);
  assert_int_equal(vis_hline(ax, 280, "limit 280 N", NULL), VIS_OK);
  unsigned char *a = NULL, *b = NULL;
  size_t na = 0, nb = 0;
  char msg[256];
  assert_int_equal(vis_figure_png(fig, &a, &na, msg, sizeof msg), VIS_OK);
  assert_string_equal(msg, "");
  assert_true(na > 1000);
  assert_memory_equal(a, "\x89PNG\r\n\x1a\n", 8);
  assert_int_equal(vis_figure_png(fig, &b, &nb, msg, sizeof msg), VIS_OK);
  assert_int_equal(na, nb);
  assert_memory_equal(a, b, na);
  vis_free(a);
  vis_free(b);
  vis_figure_free(fig);
}

static void test_text_markup_and_glyphs(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(800, 400);
  vis_figure_set_title(fig, "Δx_{rel} ∂c/∂m_{H} μ σ τ δ · ± × ° ≤ ≥ ≈ ≠ √ ∞ → − – — … ² ³ m_R* ^x _y }{ \xff\xfe\xc3 é");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "a^{b^{c^{d^{e^{f}}}}} unbalanced ^{ _{ x";
  o.y_label = "}}}} {{{";
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[2] = {0, 1};
  assert_int_equal(vis_plot(ax, x, x, 2, NULL), VIS_OK);
  assert_int_equal(vis_note(ax, "line 1\n\nline 3 with Δ\n"), VIS_OK);
  assert_int_equal(vis_text(ax, 0.5, 0.5, "\t\x01\x7f", VIS_ANCHOR_CENTER, 0), VIS_OK);
  image im = render(fig);
  vis_free(im.rgb);
  vis_figure_free(fig);
}

static void test_histogram_edges(void **state) {
  (void)state;
  enum { N = 500 };
  double v[N];
  for (int i = 0; i < N; i++) v[i] = -7.3 + 0.05 * i + ((i * 7919) % 13) * 0.01;
  double edges[202];
  size_t n = 0;
  assert_int_equal(vis_histogram_auto_edges(v, N, edges, 202, &n), VIS_OK);
  assert_true(n >= 7 && n <= 202);
  double w = edges[1] - edges[0];
  assert_true(is_nice(w));
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < N; i++) {
    lo = fmin(lo, v[i]);
    hi = fmax(hi, v[i]);
  }
  assert_true(edges[0] <= lo && edges[n - 1] > hi);
  for (size_t k = 1; k < n; k++) {
    assert_near(edges[k] - edges[k - 1], w, 1e-9 * w);
    double q = edges[k] / w;
    assert_near(q, round(q), 1e-6);
  }
  /* one distinct value */
  double same[3] = {5, 5, 5};
  assert_int_equal(vis_histogram_auto_edges(same, 3, edges, 202, &n), VIS_OK);
  assert_int_equal(n, 2);
  assert_true(edges[0] < 5 && edges[1] > 5);
  assert_int_equal(vis_histogram_auto_edges(same, 3, edges, 1, &n), VIS_ERR_INVALID);
  double nan1[1] = {NAN};
  assert_int_equal(vis_histogram_auto_edges(nan1, 1, edges, 202, &n), VIS_ERR_NO_DATA);
}

static void test_extreme_values_do_not_crash(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(400, 300);
  vis_figure_set_grid(fig, 2, 2);
  vis_axes_options o;
  vis_axes_options_default(&o);
  vis_axes *a = vis_axes_create(fig, &o);
  double hx[3] = {-1e300, 0, 1e300}, hy[3] = {1e-300, -1e300, 1e300};
  assert_int_equal(vis_plot(a, hx, hy, 3, NULL), VIS_OK);
  o.col = 1;
  vis_axes *b = vis_axes_create(fig, &o);
  double tx[2] = {1.0, 1.0 + 1e-15}, ty[2] = {3.0, 3.0};
  assert_int_equal(vis_plot(b, tx, ty, 2, NULL), VIS_OK);
  /* a range far from the data: the data are clipped */
  o.row = 1;
  o.col = 0;
  o.x_min = 1e6;
  o.x_max = 2e6;
  vis_axes *c = vis_axes_create(fig, &o);
  double cx[2] = {-1e12, 1e12}, cy[2] = {0, 1};
  assert_int_equal(vis_plot(c, cx, cy, 2, NULL), VIS_OK);
  assert_int_equal(vis_vline(c, 5.0, "outside", NULL), VIS_OK);
  /* a long dense line */
  o.col = 1;
  o.x_min = o.x_max = NAN;
  vis_axes *d = vis_axes_create(fig, &o);
  enum { N = 200000 };
  double *lx = malloc(N * sizeof *lx), *ly = malloc(N * sizeof *ly);
  for (int i = 0; i < N; i++) {
    lx[i] = i;
    ly[i] = sin(i * 0.001) + ((i % 1000) ? 0 : NAN);
  }
  vis_style ds = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_DASHED, "dense");
  assert_int_equal(vis_plot(d, lx, ly, N, &ds), VIS_OK);
  free(lx);
  free(ly);
  image im = render(fig);
  vis_free(im.rgb);
  vis_figure_free(fig);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_nice_step),
      cmocka_unit_test(test_ticks_linear_many_ranges),
      cmocka_unit_test(test_ticks_linear_labels),
      cmocka_unit_test(test_ticks_log),
      cmocka_unit_test(test_transform),
      cmocka_unit_test(test_format),
      cmocka_unit_test(test_contour_circle),
      cmocka_unit_test(test_contour_saddle_and_bad_grids),
      cmocka_unit_test(test_line_and_marker_land_on_data),
      cmocka_unit_test(test_log_axis_pixels),
      cmocka_unit_test(test_heatmap_colours),
      cmocka_unit_test(test_heatmap_cells),
      cmocka_unit_test(test_bad_data_statuses),
      cmocka_unit_test(test_log_axis_bad_values),
      cmocka_unit_test(test_nan_gaps_and_single_points),
      cmocka_unit_test(test_figure_and_axes_misuse),
      cmocka_unit_test(test_png_and_determinism),
      cmocka_unit_test(test_text_markup_and_glyphs),
      cmocka_unit_test(test_histogram_edges),
      cmocka_unit_test(test_extreme_values_do_not_crash),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
