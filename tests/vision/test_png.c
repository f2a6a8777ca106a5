/* tests/vision/test_png.c: the PNG encoder of vision/ (png.c, libpng). A chart's PNG decodes (with
 * libpng's own reader) to exactly the pixels of the raw rendering; RGBA images (embedded in SVGs) round
 * trip with their alpha; bad arguments are refused without output. */
#include <png.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "vision/chart.h"
#include "vision/internal.h"

/* Decodes PNG bytes into 8-bit pixels of `format` (PNG_FORMAT_RGB or _RGBA); returns them, malloc'd. */
static unsigned char *decode(const unsigned char *png, size_t size, png_uint_32 format, int *w, int *h) {
  png_image im;
  memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  assert_true(png_image_begin_read_from_memory(&im, png, size));
  im.format = format;
  unsigned char *pixels = malloc(PNG_IMAGE_SIZE(im));
  assert_non_null(pixels);
  assert_true(png_image_finish_read(&im, NULL, pixels, 0, NULL));
  *w = (int)im.width, *h = (int)im.height;
  return pixels;
}

/* A small chart with a line, text and a filled area: every kind of op the raster draws. */
static vis_figure *sample_chart(void) {
  vis_figure *fig = vis_figure_create(320, 200);
  assert_non_null(fig);
  vis_axes *ax = vis_axes_create(fig, NULL);
  assert_non_null(ax);
  const double x[] = {0, 1, 2, 3}, y[] = {1, 3, 2, 4};
  assert_int_equal(vis_plot(ax, x, y, 4, NULL), VIS_OK);
  assert_int_equal(vis_fill(ax, x, y, 4, 0, NULL), VIS_OK);
  assert_int_equal(vis_axes_set_title(ax, "force [N]"), VIS_OK);
  return fig;
}

static void test_chart_png_decodes_to_the_raw_pixels(void **state) {
  (void)state;
  vis_figure *fig = sample_chart();
  unsigned char *rgb = NULL, *png = NULL;
  int w = 0, h = 0;
  size_t size = 0;
  assert_int_equal(vis_figure_render_rgb(fig, &rgb, &w, &h, NULL, 0), VIS_OK);
  assert_int_equal(vis_figure_png(fig, &png, &size, NULL, 0), VIS_OK);
  assert_true(size > 8 && memcmp(png, "\x89PNG\r\n\x1a\n", 8) == 0);
  int dw = 0, dh = 0;
  unsigned char *decoded = decode(png, size, PNG_FORMAT_RGB, &dw, &dh);
  assert_int_equal(dw, w);
  assert_int_equal(dh, h);
  assert_memory_equal(decoded, rgb, (size_t)w * (size_t)h * 3u);
  size_t distinct = 0; /* the chart is not blank: some pixels differ from the first */
  for (size_t i = 3; i < (size_t)w * (size_t)h * 3u; i += 3) distinct += memcmp(rgb, rgb + i, 3) != 0;
  assert_true(distinct > 100);
  free(decoded);
  vis_free(rgb);
  vis_free(png);
  vis_figure_free(fig);
}

static void test_rgba_round_trips_with_alpha(void **state) {
  (void)state;
  enum { W = 7, H = 5 };
  unsigned char rgba[W * H * 4];
  for (size_t i = 0; i < sizeof rgba; i++) rgba[i] = (unsigned char)(i * 37u + 11u);
  unsigned char *png = NULL;
  size_t size = 0;
  assert_int_equal(vis_png_encode(rgba, W, H, 4, &png, &size), VIS_OK);
  int w = 0, h = 0;
  unsigned char *decoded = decode(png, size, PNG_FORMAT_RGBA, &w, &h);
  assert_int_equal(w, W);
  assert_int_equal(h, H);
  assert_memory_equal(decoded, rgba, sizeof rgba);
  free(decoded);
  free(png);
}

static void test_bad_arguments_are_refused(void **state) {
  (void)state;
  unsigned char px[12] = {0};
  unsigned char *png = (unsigned char *)px; /* must be reset to NULL on failure */
  size_t size = 99;
  assert_int_equal(vis_png_encode(px, 2, 2, 2, &png, &size), VIS_ERR_INVALID);
  assert_null(png);
  assert_int_equal(size, 0);
  assert_int_equal(vis_png_encode(px, 0, 2, 3, &png, &size), VIS_ERR_INVALID);
  assert_int_equal(vis_png_encode(NULL, 2, 2, 3, &png, &size), VIS_ERR_INVALID);
  assert_int_equal(vis_png_encode(px, 2, 2, 3, NULL, &size), VIS_ERR_INVALID);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_chart_png_decodes_to_the_raw_pixels),
      cmocka_unit_test(test_rgba_round_trips_with_alpha),
      cmocka_unit_test(test_bad_arguments_are_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
