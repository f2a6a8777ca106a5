/* vision/draw_path.c: clipping, dashes, filled polygons and markers (vision/draw_path.h). */
#include "vision/draw_path.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vision/draw_place.h"

typedef struct {
  vis_point *p;
  size_t n, cap;
} pbuf;

static int pbuf_add(pbuf *b, double x, double y) {
  if (b->n == b->cap) {
    size_t cap = b->cap ? 2 * b->cap : 64;
    vis_point *grown = realloc(b->p, cap * sizeof *grown);
    if (!grown) return 0;
    b->p = grown;
    b->cap = cap;
  }
  b->p[b->n++] = (vis_point){x, y};
  return 1;
}

static void emit_polyline_copy(vis_ctx *c, const vis_point *src, size_t n, vis_color color, int thickness) {
  if (n < 1) return;
  vis_point *p = vis_points(c, n);
  if (!p) return;
  memcpy(p, src, n * sizeof *p);
  vis_emit_polyline(c, p, n, 0, color, thickness);
}

int vis_dash_pattern(vis_line_style ls, double w, double *pat) {
  switch (ls) {
    case VIS_LINE_DASHED: pat[0] = 4.5 * w + 4; pat[1] = 2.2 * w + 3; return 2;
    case VIS_LINE_DOTTED: pat[0] = 0.2; pat[1] = 2.2 * w + 1; return 2;
    case VIS_LINE_DASH_DOT:
      pat[0] = 4.5 * w + 4; pat[1] = 1.6 * w + 2; pat[2] = 0.2; pat[3] = 1.6 * w + 2; return 4;
    default: return 0;
  }
}

void vis_emit_chain(vis_ctx *c, const vis_point *ch, size_t n, const vis_style *st, int thickness) {
  double pat[4];
  int np = vis_dash_pattern(st->line_style, thickness, pat);
  if (!np) {
    emit_polyline_copy(c, ch, n, st->color, thickness);
    return;
  }
  pbuf on = {0};
  int k = 0;
  double rem = pat[0];
  for (size_t i = 0; i + 1 < n; i++) {
    double ax = ch[i].x, ay = ch[i].y, bx = ch[i + 1].x, by = ch[i + 1].y;
    double len = hypot(bx - ax, by - ay), pos = 0.0;
    if (len <= 0.0) continue;
    while (pos < len) {
      double step = fmin(rem, len - pos);
      if (k % 2 == 0) {
        if (on.n == 0 && !pbuf_add(&on, ax + (bx - ax) * pos / len, ay + (by - ay) * pos / len)) goto oom;
        if (!pbuf_add(&on, ax + (bx - ax) * (pos + step) / len, ay + (by - ay) * (pos + step) / len)) goto oom;
      }
      pos += step;
      rem -= step;
      if (rem <= 1e-9) {
        if (k % 2 == 0 && on.n) {
          emit_polyline_copy(c, on.p, on.n, st->color, thickness);
          on.n = 0;
        }
        k = (k + 1) % np;
        rem = pat[k];
      }
    }
  }
  if (on.n >= 2) emit_polyline_copy(c, on.p, on.n, st->color, thickness);
  free(on.p);
  return;
oom:
  free(on.p);
  vis_ctx_fail(c, VIS_ERR_NOMEM);
}

void vis_emit_path(vis_ctx *c, vis_layout *L, const vis_point *pts, size_t n, const vis_style *st, int dot_alone,
                   int occ_weight) {
  int thickness = vis_line_px(st->line_width);
  if (thickness <= 0) return;
  double pad = st->line_width + 2.0;
  vis_box clip = {L->plot.l - pad, L->plot.t - pad, L->plot.r + pad, L->plot.b + pad};
  pbuf chain = {0};
  size_t i = 0;
  while (i < n) {
    while (i < n && !(isfinite(pts[i].x) && isfinite(pts[i].y))) i++;
    size_t start = i;
    while (i < n && isfinite(pts[i].x) && isfinite(pts[i].y)) i++;
    size_t len = i - start;
    if (len == 0) break;
    if (len == 1) {
      double x = pts[start].x, y = pts[start].y;
      if (dot_alone && x >= L->plot.l && x <= L->plot.r && y >= L->plot.t && y <= L->plot.b) {
        vis_op *op = vis_push_op(c, VIS_OP_CIRCLE);
        op->x = x;
        op->y = y;
        op->radius = fmax(2.5, 1.2 * st->line_width);
        op->color = st->color;
        vis_occ_cell(L, x, y, occ_weight);
      }
      continue;
    }
    chain.n = 0;
    for (size_t k = start; k + 1 < start + len; k++) {
      double x0 = pts[k].x, y0 = pts[k].y, x1 = pts[k + 1].x, y1 = pts[k + 1].y;
      double ox0 = x0, oy0 = y0;
      if (!vis_clip_segment(clip, &x0, &y0, &x1, &y1)) {
        if (chain.n >= 2) vis_emit_chain(c, chain.p, chain.n, st, thickness);
        chain.n = 0;
        continue;
      }
      int entered = x0 != ox0 || y0 != oy0;
      if (entered && chain.n) {
        if (chain.n >= 2) vis_emit_chain(c, chain.p, chain.n, st, thickness);
        chain.n = 0;
      }
      if (chain.n == 0 && !pbuf_add(&chain, x0, y0)) goto oom;
      /* drop points closer than 0.3 px to the last one (dense traces), but keep the chain's end */
      vis_point lastp = chain.p[chain.n - 1];
      if (fabs(x1 - lastp.x) + fabs(y1 - lastp.y) >= 0.3 || k + 2 == start + len) {
        if (!pbuf_add(&chain, x1, y1)) goto oom;
      }
      vis_occ_segment(L, x0, y0, x1, y1, occ_weight);
      int left = x1 != pts[k + 1].x || y1 != pts[k + 1].y;
      if (left) {
        if (chain.n >= 2) vis_emit_chain(c, chain.p, chain.n, st, thickness);
        chain.n = 0;
      }
    }
    if (chain.n >= 2) vis_emit_chain(c, chain.p, chain.n, st, thickness);
    chain.n = 0;
  }
  free(chain.p);
  return;
oom:
  free(chain.p);
  vis_ctx_fail(c, VIS_ERR_NOMEM);
}

/* Sutherland-Hodgman clip of a polygon to b (into *out). */
static int clip_polygon(const vis_point *in, size_t n, vis_box b, pbuf *out) {
  pbuf cur = {0}, next = {0};
  for (size_t k = 0; k < n; k++)
    if (!pbuf_add(&cur, in[k].x, in[k].y)) goto oom;
  for (int edge = 0; edge < 4 && cur.n; edge++) {
    next.n = 0;
    for (size_t k = 0; k < cur.n; k++) {
      vis_point a = cur.p[k], q = cur.p[(k + 1) % cur.n];
      double da, dq;
      switch (edge) {
        case 0: da = a.x - b.l; dq = q.x - b.l; break;
        case 1: da = b.r - a.x; dq = b.r - q.x; break;
        case 2: da = a.y - b.t; dq = q.y - b.t; break;
        default: da = b.b - a.y; dq = b.b - q.y; break;
      }
      if (da >= 0 && !pbuf_add(&next, a.x, a.y)) goto oom;
      if ((da >= 0) != (dq >= 0)) {
        double f = da / (da - dq);
        if (!pbuf_add(&next, a.x + f * (q.x - a.x), a.y + f * (q.y - a.y))) goto oom;
      }
    }
    pbuf t = cur;
    cur = next;
    next = t;
  }
  free(next.p);
  out->n = 0;
  for (size_t k = 0; k < cur.n; k++)
    if (!pbuf_add(out, cur.p[k].x, cur.p[k].y)) {
      free(cur.p);
      return 0;
    }
  free(cur.p);
  return 1;
oom:
  free(cur.p);
  free(next.p);
  return 0;
}

void vis_emit_polygon_fill(vis_ctx *c, vis_layout *L, const vis_point *pts, size_t n, vis_color color, double alpha) {
  if (n < 3 || alpha <= 0.0) return;
  vis_box clip = {L->plot.l - 1, L->plot.t - 1, L->plot.r + 1, L->plot.b + 1};
  pbuf out = {0};
  if (!clip_polygon(pts, n, clip, &out)) {
    free(out.p);
    vis_ctx_fail(c, VIS_ERR_NOMEM);
    return;
  }
  if (out.n >= 3) {
    vis_point *p = vis_points(c, out.n);
    if (p) {
      memcpy(p, out.p, out.n * sizeof *p);
      vis_emit_fill(c, p, out.n, color, alpha);
    }
  }
  free(out.p);
}

static void emit_shape(vis_ctx *c, const double *uv, int n, double x, double y, double h, const vis_style *st) {
  vis_point *p = vis_points(c, (size_t)n);
  if (!p) return;
  for (int k = 0; k < n; k++) p[k] = (vis_point){x + uv[2 * k] * h, y + uv[2 * k + 1] * h};
  vis_emit_polyline(c, p, (size_t)n, 1, st->marker_filled ? 0xFFFFFFu : st->color, st->marker_filled ? 3 : 2);
  vis_emit_fill(c, p, (size_t)n, st->marker_filled ? st->color : 0xFFFFFFu, 1.0);
  if (!st->marker_filled) vis_emit_polyline(c, p, (size_t)n, 1, st->color, 2); /* the rim over the white inside */
}

void vis_emit_marker(vis_ctx *c, vis_layout *L, double x, double y, const vis_style *st) {
  double s = st->marker_size;
  if (st->marker == VIS_MARKER_NONE || s <= 0.0) return;
  double h = 0.5 * s;
  static const double square[] = {-0.86, -0.86, 0.86, -0.86, 0.86, 0.86, -0.86, 0.86};
  static const double diamond[] = {0, -1.2, 1.2, 0, 0, 1.2, -1.2, 0};
  static const double up[] = {0, -1.18, 1.08, 0.7, -1.08, 0.7};
  static const double down[] = {0, 1.18, 1.08, -0.7, -1.08, -0.7};
  switch (st->marker) {
    case VIS_MARKER_CIRCLE: {
      vis_op *rim = vis_push_op(c, VIS_OP_CIRCLE);
      rim->x = x;
      rim->y = y;
      rim->radius = h + (st->marker_filled ? 1.5 : 0.0);
      rim->color = 0xFFFFFFu; /* a white rim (filled) or a white inside (outline only) */
      vis_op *dot = vis_push_op(c, VIS_OP_CIRCLE);
      dot->x = x;
      dot->y = y;
      dot->radius = st->marker_filled ? h : h - 1.0;
      dot->color = st->color;
      dot->thickness = st->marker_filled ? 0 : 2;
      break;
    }
    case VIS_MARKER_SQUARE: emit_shape(c, square, 4, x, y, h, st); break;
    case VIS_MARKER_DIAMOND: emit_shape(c, diamond, 4, x, y, h, st); break;
    case VIS_MARKER_TRIANGLE_UP: emit_shape(c, up, 3, x, y, h, st); break;
    case VIS_MARKER_TRIANGLE_DOWN: emit_shape(c, down, 3, x, y, h, st); break;
    case VIS_MARKER_CROSS:
    case VIS_MARKER_PLUS: {
      double d = st->marker == VIS_MARKER_CROSS ? 0.8 * h : h;
      int t = (int)vis_clamp(lround(s / 6.0), 2, 8);
      for (int pass = 0; pass < 2; pass++) {
        vis_color col = pass == 0 ? 0xFFFFFFu : st->color;
        int th = pass == 0 ? t + 2 : t;
        if (st->marker == VIS_MARKER_CROSS) {
          vis_emit_segment(c, x - d, y - d, x + d, y + d, col, th);
          vis_emit_segment(c, x - d, y + d, x + d, y - d, col, th);
        } else {
          vis_emit_segment(c, x - d, y, x + d, y, col, th);
          vis_emit_segment(c, x, y - d, x, y + d, col, th);
        }
      }
      break;
    }
    default: break;
  }
  if (L) vis_occ_box(L, (vis_box){x - h, y - h, x + h, y + h}, VIS_OCC_MARKER);
}
