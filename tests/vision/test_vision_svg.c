/* tests/vision/test_vision_svg.c: the SVG backend — one drawing gives PNG and SVG from the same display
 * list; the SVG is a document of the figure's size with its text as text and lines as heavy as the PNG's. */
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

#include "tests/vision/vision_support.h"

/* The SVG backend: one drawing gives PNG and SVG; the SVG is a document with the figure's text as text
 * (escaped, glyphs the raster strokes written as characters), its clip paths closed, and the same size. */
static void test_svg_from_the_display_list(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(800, 500);
  vis_figure_set_title(fig, "speeds & forces <UR10e>");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "\xce\x94x_{rel} [%]";
  o.y_label = "F [N]";
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[] = {1, 2, 3, 4}, y[] = {2, 3, 5, 4};
  vis_style st = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, "fixed PFMD");
  assert_int_equal(vis_plot(ax, x, y, 4, &st), VIS_OK);
  assert_int_equal(vis_hline(ax, 4.5, "limit 4.5 N", NULL), VIS_OK);
  unsigned char *png = NULL, *svg = NULL;
  size_t png_n = 0, svg_n = 0;
  char msg[256];
  assert_int_equal(vis_figure_draw(fig, &png, &png_n, &svg, &svg_n, msg, sizeof msg), VIS_OK);
  assert_non_null(png);
  assert_true(png_n > 1000 && memcmp(png + 1, "PNG", 3) == 0);
  assert_non_null(svg);
  const char *text = (const char *)svg;
  assert_int_equal(strlen(text), svg_n);
  assert_true(strncmp(text, "<?xml", 5) == 0);
  assert_non_null(strstr(text, "width=\"800\" height=\"500\""));
  assert_non_null(strstr(text, "speeds &amp; forces &lt;UR10e&gt;"));
  assert_null(strstr(text, "<UR10e>"));
  assert_non_null(strstr(text, ">fixed PFMD</tspan>"));
  assert_non_null(strstr(text, ">limit 4.5 N</tspan>"));
  assert_non_null(strstr(text, ">\xce\x94</tspan>")); /* the Delta the raster draws as strokes */
  assert_non_null(strstr(text, ">rel</tspan>"));            /* the subscript as its own run */
  size_t opened = 0, closed = 0;
  for (const char *p = text; (p = strstr(p, "<g clip-path")); p++) opened++;
  for (const char *p = text; (p = strstr(p, "</g>")); p++) closed++;
  assert_true(opened >= 1 && opened == closed);
  assert_non_null(strstr(text, "</svg>\n"));
  vis_free(png);
  vis_free(svg);
  assert_int_equal(vis_figure_svg(fig, &svg, &svg_n, msg, sizeof msg), VIS_OK);
  assert_true(svg_n > 1000);
  vis_free(svg);
  assert_int_equal(vis_figure_draw(fig, NULL, NULL, NULL, NULL, msg, sizeof msg), VIS_ERR_INVALID);
  vis_figure_free(fig);
}

/* Lines in the SVG are as heavy as in the PNG: the stroke width of a horizontal 3 px line equals the width
 * its anti-aliased raster covers (summed coverage across the line), within half a pixel. */
static void test_svg_line_width_as_raster(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(400, 300);
  vis_axes *ax = plain_axes(fig);
  double x[2] = {0, 10}, y[2] = {5, 5};
  vis_style st = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, NULL);
  assert_true(st.line_width == 3.0);
  assert_int_equal(vis_plot(ax, x, y, 2, &st), VIS_OK);
  unsigned char *rgb = NULL, *svg = NULL;
  int w = 0, h = 0;
  size_t n = 0;
  char msg[256];
  assert_int_equal(vis_figure_render_rgb(fig, &rgb, &w, &h, msg, sizeof msg), VIS_OK);
  assert_int_equal(vis_figure_svg(fig, &svg, &n, msg, sizeof msg), VIS_OK);
  double left, top, right, bottom, covered = 0.0;
  assert_int_equal(vis_axes_plot_area(ax, &left, &top, &right, &bottom), VIS_OK);
  int column = (int)(0.5 * (left + right));
  for (int row = (int)top; row < (int)bottom; row++) { /* red: 255 on white, 0 on the blue; grey (frame) skipped */
    const unsigned char *px = rgb + ((size_t)row * w + column) * 3;
    if (px[2] > px[0] + 30) covered += (255.0 - px[0]) / 255.0;
  }
  const char *line = strstr((const char *)svg, "<polyline fill=\"none\" stroke=\"#0072B2\" stroke-width=\"");
  assert_non_null(line);
  double stroke = atof(line + strlen("<polyline fill=\"none\" stroke=\"#0072B2\" stroke-width=\""));
  if (fabs(stroke - covered) > 0.5) fail_msg("SVG stroke %.2f px, raster %.2f px", stroke, covered);
  assert_true(covered > 4.0); /* heavier than the nominal 3 px: what the SVG must match */
  vis_free(rgb);
  vis_free(svg);
  vis_figure_free(fig);
}

/* The x of the <text> whose run is exactly `label` (its baseline-left), or NAN when the SVG has none. */
static double label_x(const char *svg, const char *label) {
  char run[96];
  snprintf(run, sizeof run, ">%s</tspan>", label);
  const char *at = strstr(svg, run), *t = NULL;
  for (const char *p = svg; at && (p = strstr(p, "<text transform=\"translate(")) && p < at; p++) t = p;
  return t ? strtod(t + strlen("<text transform=\"translate("), NULL) : NAN;
}

/* Given ticks (vis_axes_set_ticks): category names under their bars instead of numbers, one outside the
 * range left out, bad ones refused, and n 0 bringing the automatic ticks back. */
static void test_given_ticks(void **state) {
  (void)state;
  vis_figure *fig = vis_figure_create(900, 500);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_min = -0.6, o.x_max = 2.4;
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[] = {-0.3, 0.3, 0.7, 1.3, 1.7, 2.3}, y[] = {20, 20, 80, 80, 10, 10}; /* y ticks 20, 40 ...: no "0.5" of their own */
  assert_int_equal(vis_plot(ax, x, y, 6, NULL), VIS_OK);
  const double at[] = {0, 1, 2, 5};
  const char *names[] = {"pad_stiffness", "guide_friction", "joint_stiffness", "outside"};
  double bad[] = {0, 0};
  assert_int_equal(vis_axes_set_ticks(ax, VIS_AXIS_X, bad, names, 2), VIS_ERR_INVALID); /* not increasing */
  const char *missing[] = {"a", NULL};
  assert_int_equal(vis_axes_set_ticks(ax, VIS_AXIS_X, at, missing, 2), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_ticks(ax, (vis_axis)2, at, names, 2), VIS_ERR_INVALID);
  assert_int_equal(vis_axes_set_ticks(ax, VIS_AXIS_X, at, names, 4), VIS_OK);
  unsigned char *svg = NULL;
  size_t n = 0;
  char msg[256];
  assert_int_equal(vis_figure_svg(fig, &svg, &n, msg, sizeof msg), VIS_OK);
  const char *text = (const char *)svg;
  double left[3];
  for (int k = 0; k < 3; k++) {
    double px, py;
    left[k] = label_x(text, names[k]);
    assert_int_equal(vis_axes_data_to_pixel(ax, at[k], 50, &px, &py), VIS_OK);
    /* centred under its tick: starts left of it by about half its width (13-15 characters) */
    assert_true(left[k] < px && px - left[k] > 30 && px - left[k] < 120);
  }
  assert_true(left[0] < left[1] && left[1] < left[2]);
  assert_null(strstr(text, ">outside</tspan>"));   /* outside the range: not drawn */
  assert_null(strstr(text, ">0.5</tspan>"));       /* no automatic number beside the names */
  vis_free(svg);
  assert_int_equal(vis_axes_set_ticks(ax, VIS_AXIS_X, NULL, NULL, 0), VIS_OK); /* automatic again */
  assert_int_equal(vis_figure_svg(fig, &svg, &n, msg, sizeof msg), VIS_OK);
  assert_null(strstr((const char *)svg, ">guide_friction</tspan>"));
  assert_non_null(strstr((const char *)svg, ">0.5</tspan>"));
  vis_free(svg);
  vis_figure_free(fig);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_svg_from_the_display_list),
      cmocka_unit_test(test_svg_line_width_as_raster),
      cmocka_unit_test(test_given_ticks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
