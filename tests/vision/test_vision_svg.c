/* tests/vision/test_vision_svg.c: the SVG backend — one drawing gives PNG and SVG from the same display
 * list; the SVG is a document of the figure's size with its text as text. */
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

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_svg_from_the_display_list),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
