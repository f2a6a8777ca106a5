/* vision/draw_ctx.c: the context of one drawing and the display-list ops of vision/draw_ctx.h. */
#include "vision/draw_ctx.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* What vis_ctx_text returns when laying out fails, so that callers need no NULL checks. */
static vis_text_line empty_line;

double vis_clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

void vis_warn(vis_ctx *c, const char *fmt, ...) {
  if (c->warn_len + 4 >= sizeof c->warn) return;
  if (c->warn_len) {
    c->warn[c->warn_len++] = ';';
    c->warn[c->warn_len++] = ' ';
    c->warn[c->warn_len] = '\0';
  }
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(c->warn + c->warn_len, sizeof c->warn - c->warn_len, fmt, ap);
  va_end(ap);
  if (n > 0) c->warn_len = strlen(c->warn);
}

void vis_ctx_fail(vis_ctx *c, vis_status st) {
  if (!c->failed) c->fail_status = st;
  c->failed = 1;
}

vis_op *vis_push_op(vis_ctx *c, vis_op_kind kind) {
  if (c->dl.count == c->dl.capacity) {
    size_t cap = c->dl.capacity ? 2 * c->dl.capacity : 256;
    vis_op *grown = realloc(c->dl.ops, cap * sizeof *grown);
    if (!grown) {
      vis_ctx_fail(c, VIS_ERR_NOMEM);
      memset(&c->scratch, 0, sizeof c->scratch);
      return &c->scratch;
    }
    c->dl.ops = grown;
    c->dl.capacity = cap;
  }
  vis_op *op = &c->dl.ops[c->dl.count++];
  memset(op, 0, sizeof *op);
  op->kind = kind;
  op->alpha = 1.0;
  op->font = c->th->font;
  return op;
}

vis_point *vis_points(vis_ctx *c, size_t n) {
  vis_point *p = vis_arena_alloc(&c->arena, (n ? n : 1) * sizeof *p);
  if (!p) vis_ctx_fail(c, VIS_ERR_NOMEM);
  return p;
}

vis_text_line *vis_ctx_text(vis_ctx *c, const char *s, double size, int thickness) {
  vis_text_line *t = vis_text_layout(&c->arena, s ? s : "", c->th->font, size, thickness);
  if (!t) {
    vis_ctx_fail(c, c->arena.failed ? VIS_ERR_NOMEM : VIS_ERR_BACKEND);
    return &empty_line;
  }
  return t;
}

double vis_text_height(const vis_text_line *t) { return t->ascent + t->descent; }

void vis_emit_clip(vis_ctx *c, const vis_box *b) {
  vis_op *op = vis_push_op(c, VIS_OP_CLIP);
  if (!b) {
    op->iw = 0;
    return;
  }
  op->ix = (int)floor(b->l);
  op->iy = (int)floor(b->t);
  op->iw = (int)ceil(b->r) - op->ix + 1;
  op->ih = (int)ceil(b->b) - op->iy + 1;
}

void vis_emit_text(vis_ctx *c, const vis_text_line *t, double x, double y, int rotated, vis_color color) {
  if (!t || !t->count) return;
  vis_op *op = vis_push_op(c, VIS_OP_TEXT);
  op->text = t;
  op->x = x;
  op->y = y;
  op->rotated = rotated;
  op->color = color;
}

/* The four corners of b, clockwise from the top left, in the figure's point arena; NULL: no memory. */
static vis_point *box_corners(vis_ctx *c, vis_box b) {
  vis_point *p = vis_points(c, 4);
  if (!p) return NULL;
  p[0] = (vis_point){b.l, b.t};
  p[1] = (vis_point){b.r, b.t};
  p[2] = (vis_point){b.r, b.b};
  p[3] = (vis_point){b.l, b.b};
  return p;
}

void vis_emit_polyline(vis_ctx *c, const vis_point *p, size_t n, int closed, vis_color color, int thickness) {
  vis_op *op = vis_push_op(c, VIS_OP_POLYLINE);
  op->points = p;
  op->count = n;
  op->closed = closed;
  op->color = color;
  op->thickness = thickness;
}

void vis_emit_fill(vis_ctx *c, const vis_point *p, size_t n, vis_color color, double alpha) {
  vis_op *op = vis_push_op(c, VIS_OP_FILL);
  op->points = p;
  op->count = n;
  op->color = color;
  op->alpha = alpha;
}

void vis_emit_image(vis_ctx *c, const unsigned char *rgba, int ix, int iy, int w, int h) {
  vis_op *op = vis_push_op(c, VIS_OP_IMAGE);
  op->rgba = rgba;
  op->ix = ix;
  op->iy = iy;
  op->iw = w;
  op->ih = h;
}

void vis_put_pixel(unsigned char *o, vis_color color) {
  o[0] = (unsigned char)(color >> 16);
  o[1] = (unsigned char)(color >> 8);
  o[2] = (unsigned char)color;
  o[3] = 255;
}

void vis_emit_box_fill(vis_ctx *c, vis_box b, vis_color color, double alpha) {
  vis_point *p = box_corners(c, b);
  if (p) vis_emit_fill(c, p, 4, color, alpha);
}

void vis_emit_segment(vis_ctx *c, double x0, double y0, double x1, double y1, vis_color color, int thickness) {
  vis_point *p = vis_points(c, 2);
  if (!p) return;
  p[0] = (vis_point){x0, y0};
  p[1] = (vis_point){x1, y1};
  vis_emit_polyline(c, p, 2, 0, color, thickness);
}

void vis_emit_box_outline(vis_ctx *c, vis_box b, vis_color color, int thickness) {
  vis_point *p = box_corners(c, b);
  if (p) vis_emit_polyline(c, p, 4, 1, color, thickness);
}

int vis_line_px(double w) { return w <= 0 ? 0 : (int)vis_clamp(lround(w), 1, 50); }

int vis_clip_segment(vis_box b, double *x0, double *y0, double *x1, double *y1) {
  double t0 = 0.0, t1 = 1.0, dx = *x1 - *x0, dy = *y1 - *y0;
  double p[4] = {-dx, dx, -dy, dy}, q[4] = {*x0 - b.l, b.r - *x0, *y0 - b.t, b.b - *y0};
  for (int k = 0; k < 4; k++) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return 0;
    } else {
      double r = q[k] / p[k];
      if (p[k] < 0.0) {
        if (r > t1) return 0;
        if (r > t0) t0 = r;
      } else {
        if (r < t0) return 0;
        if (r < t1) t1 = r;
      }
    }
  }
  double ax = *x0, ay = *y0;
  *x0 = ax + t0 * dx;
  *y0 = ay + t0 * dy;
  *x1 = ax + t1 * dx;
  *y1 = ay + t1 * dy;
  return 1;
}

int vis_inside_plot(const vis_layout *L, double x, double y) {
  return isfinite(x) && isfinite(y) && x >= L->plot.l - 0.5 && x <= L->plot.r + 0.5 && y >= L->plot.t - 0.5 &&
         y <= L->plot.b + 0.5;
}
