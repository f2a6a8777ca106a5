/* tests/vision/vision_support.h: what the vision tests share: a near-equality assertion, a figure rendered
 * to RGB pixels and read back, colour distances, and plain [0, 10] x [0, 10] axes. Include after cmocka.h. */
#ifndef TEST_VISION_SUPPORT_H
#define TEST_VISION_SUPPORT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vision/chart.h"

/* |a - b| <= eps (this cmocka has no assert_double_equal) */
#define assert_near(a, b, eps)                                                                            \
  do {                                                                                                    \
    double a_ = (a), b_ = (b), e_ = (eps);                                                                \
    if (!(fabs(a_ - b_) <= e_)) fail_msg("%s = %.17g, expected %.17g +- %g", #a, a_, b_, e_);             \
  } while (0)

typedef struct {
  unsigned char *rgb;
  int w, h;
} image;

static inline image render(vis_figure *fig) {
  image im = {NULL, 0, 0};
  char msg[512];
  vis_status st = vis_figure_render_rgb(fig, &im.rgb, &im.w, &im.h, msg, sizeof msg);
  if (st != VIS_OK) fprintf(stderr, "render: %s: %s\n", vis_status_text(st), msg);
  assert_int_equal(st, VIS_OK);
  assert_non_null(im.rgb);
  return im;
}

static inline vis_color pixel(const image *im, double x, double y) {
  int ix = (int)lround(x), iy = (int)lround(y);
  assert_true(ix >= 0 && iy >= 0 && ix < im->w && iy < im->h);
  const unsigned char *p = im->rgb + ((size_t)iy * im->w + ix) * 3;
  return ((vis_color)p[0] << 16) | ((vis_color)p[1] << 8) | p[2];
}

/* Largest channel difference between two colours. */
static inline int color_distance(vis_color a, vis_color b) {
  int d = 0;
  for (int s = 0; s <= 16; s += 8) {
    int x = (int)((a >> s) & 0xFF) - (int)((b >> s) & 0xFF);
    if (abs(x) > d) d = abs(x);
  }
  return d;
}

/* 1 when some pixel within r px of (x, y) is within tol of colour c. */
static inline int colour_near(const image *im, double x, double y, int r, vis_color c, int tol) {
  for (int dy = -r; dy <= r; dy++)
    for (int dx = -r; dx <= r; dx++) {
      int ix = (int)lround(x) + dx, iy = (int)lround(y) + dy;
      if (ix < 0 || iy < 0 || ix >= im->w || iy >= im->h) continue;
      if (color_distance(pixel(im, ix, iy), c) <= tol) return 1;
    }
  return 0;
}

/* An axes with fixed ranges [0, 10] x [0, 10], no grid, no legend. */
static inline vis_axes *plain_axes(vis_figure *fig) {
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_min = 0;
  o.x_max = 10;
  o.y_min = 0;
  o.y_max = 10;
  o.grid = 0;
  o.legend = VIS_LEGEND_NONE;
  vis_axes *ax = vis_axes_create(fig, &o);
  assert_non_null(ax);
  return ax;
}

#endif
