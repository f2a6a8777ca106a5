/* vision/draw_series.c: every kind of series turned into ops (vision/draw_series.h). */
#include "vision/draw_series.h"

#include <math.h>
#include <string.h>

#include "vision/draw_layout.h"
#include "vision/draw_path.h"
#include "vision/draw_place.h"

enum { MAX_CONTOUR_LABELS = 128 }; /* per axes */

static const char *series_name(const vis_series *s) {
  if (s->label) return s->label;
  switch (s->kind) {
    case VIS_SERIES_PLOT: return "line";
    case VIS_SERIES_ERRORBARS: return "error bars";
    case VIS_SERIES_FILL: return "area";
    case VIS_SERIES_POLYGON: return "polygon";
    case VIS_SERIES_HISTOGRAM: return "histogram";
    case VIS_SERIES_HEATMAP: return "heat map";
    case VIS_SERIES_CONTOUR: return "contour";
    default: return "series";
  }
}

/* Pixels of (x[i], y[i]); NaN where not drawable. Counts what was left out. */
static vis_point *to_pixels(vis_ctx *c, vis_layout *L, const double *x, const double *y, size_t n, size_t *nonfinite,
                            size_t *nonpositive) {
  vis_point *p = vis_points(c, n);
  if (!p) return NULL;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(x[i]) || !isfinite(y[i])) {
      (*nonfinite)++;
      p[i] = (vis_point){NAN, NAN};
      continue;
    }
    double px = vis_transform_to_pixel(&L->tf[0], x[i]), py = vis_transform_to_pixel(&L->tf[1], y[i]);
    if (!isfinite(px) || !isfinite(py)) (*nonpositive)++;
    p[i] = (vis_point){px, py};
  }
  return p;
}

static void report(vis_ctx *c, const vis_series *s, size_t nonfinite, size_t nonpositive, size_t total) {
  if (nonfinite + nonpositive >= total && total) {
    vis_warn(c, "'%s' not drawn (no point positive on the log axis)", series_name(s));
    return;
  }
  if (nonfinite)
    vis_warn(c, "'%s': %zu non-finite point%s skipped", series_name(s), nonfinite, nonfinite == 1 ? "" : "s");
  if (nonpositive)
    vis_warn(c, "'%s': %zu point%s not positive on the log axis left out", series_name(s), nonpositive,
         nonpositive == 1 ? "" : "s");
}

static void draw_plot_line(vis_ctx *c, vis_layout *L, const vis_series *s) {
  size_t nf = 0, np = 0;
  vis_point *p = to_pixels(c, L, s->x, s->y, s->n, &nf, &np);
  if (!p) return;
  report(c, s, nf, np, s->n);
  if (s->style.line_width > 0.0)
    vis_emit_path(c, L, p, s->n, &s->style, s->style.marker == VIS_MARKER_NONE, VIS_OCC_LINE);
}

static void draw_plot_markers(vis_ctx *c, vis_layout *L, const vis_series *s) {
  if (s->style.marker == VIS_MARKER_NONE) return;
  for (size_t i = 0; i < s->n; i++) {
    double px = vis_transform_to_pixel(&L->tf[0], s->x[i]), py = vis_transform_to_pixel(&L->tf[1], s->y[i]);
    if (vis_inside_plot(L, px, py)) vis_emit_marker(c, L, px, py, &s->style);
  }
}

static void draw_errorbars(vis_ctx *c, vis_layout *L, const vis_series *s) {
  int t = vis_line_px(s->style.line_width);
  double cap = fmax(4.0, 0.45 * s->style.marker_size);
  size_t left_out = 0;
  for (size_t i = 0; i < s->n; i++) {
    double px = vis_transform_to_pixel(&L->tf[0], s->x[i]);
    double a = vis_transform_to_pixel(&L->tf[1], s->low[i]), b = vis_transform_to_pixel(&L->tf[1], s->high[i]);
    if (!isfinite(px) || !isfinite(a) || !isfinite(b)) {
      left_out++;
      continue;
    }
    if (px < L->plot.l || px > L->plot.r) continue;
    double y0 = vis_clamp(fmin(a, b), L->plot.t, L->plot.b), y1 = vis_clamp(fmax(a, b), L->plot.t, L->plot.b);
    vis_emit_segment(c, px, y0, px, y1, s->style.color, t);
    vis_occ_segment(L, px, y0, px, y1, VIS_OCC_LINE);
    if (a >= L->plot.t && a <= L->plot.b) vis_emit_segment(c, px - cap, a, px + cap, a, s->style.color, t);
    if (b >= L->plot.t && b <= L->plot.b) vis_emit_segment(c, px - cap, b, px + cap, b, s->style.color, t);
  }
  if (left_out)
    vis_warn(c, "'%s': %zu bar%s left out (not finite or not positive on the log axis)", series_name(s), left_out,
             left_out == 1 ? "" : "s");
}

static void draw_errorbar_markers(vis_ctx *c, vis_layout *L, const vis_series *s) {
  if (!s->y || s->style.marker == VIS_MARKER_NONE) return;
  for (size_t i = 0; i < s->n; i++) {
    double px = vis_transform_to_pixel(&L->tf[0], s->x[i]), py = vis_transform_to_pixel(&L->tf[1], s->y[i]);
    if (vis_inside_plot(L, px, py)) vis_emit_marker(c, L, px, py, &s->style);
  }
}

static void draw_fill(vis_ctx *c, vis_layout *L, const vis_series *s) {
  size_t n = s->n, i = 0, left_out = 0;
  vis_point *poly = vis_points(c, 2 * n);
  if (!poly) return;
  while (i < n) {
    size_t m = 0;
    for (; i < n; i++) {
      double low = s->low ? s->low[i] : s->baseline;
      double px = vis_transform_to_pixel(&L->tf[0], s->x[i]);
      double ph = vis_transform_to_pixel(&L->tf[1], s->y[i]), pl = vis_transform_to_pixel(&L->tf[1], low);
      if (!isfinite(px) || !isfinite(ph) || !isfinite(pl)) {
        left_out++;
        if (m) {
          i++;
          break;
        }
        continue;
      }
      poly[m] = (vis_point){px, ph};
      poly[2 * n - 1 - m] = (vis_point){px, pl};
      m++;
    }
    if (m >= 2) {
      /* the run: upper edge forward, lower edge back */
      vis_point *ring = vis_points(c, 2 * m);
      if (!ring) return;
      memcpy(ring, poly, m * sizeof *ring);
      memcpy(ring + m, poly + 2 * n - m, m * sizeof *ring);
      vis_emit_polygon_fill(c, L, ring, 2 * m, s->style.color, s->style.fill_alpha);
      for (size_t k = 0; k < m; k++) vis_occ_cell(L, ring[k].x, ring[k].y, VIS_OCC_AREA);
      if (s->style.line_width > 0.0) {
        vis_emit_path(c, L, ring, m, &s->style, 0, VIS_OCC_LINE);
        if (s->low) vis_emit_path(c, L, ring + m, m, &s->style, 0, VIS_OCC_LINE);
      }
    }
  }
  if (left_out) vis_warn(c, "'%s': %zu point%s left out", series_name(s), left_out, left_out == 1 ? "" : "s");
}

static void draw_polygon(vis_ctx *c, vis_layout *L, const vis_series *s) {
  size_t nf = 0, np = 0;
  vis_point *p = to_pixels(c, L, s->x, s->y, s->n, &nf, &np);
  if (!p) return;
  report(c, s, nf, np, s->n);
  if (s->closed && s->style.fill_alpha > 0.0 && nf + np == 0)
    vis_emit_polygon_fill(c, L, p, s->n, s->style.color, s->style.fill_alpha);
  if (s->style.line_width > 0.0) {
    size_t n = s->n + (s->closed ? 1 : 0);
    vis_point *ring = vis_points(c, n);
    if (!ring) return;
    memcpy(ring, p, s->n * sizeof *ring);
    if (s->closed) ring[s->n] = p[0];
    vis_emit_path(c, L, ring, n, &s->style, 1, VIS_OCC_LINE);
  }
}

static void draw_histogram(vis_ctx *c, vis_layout *L, const vis_series *s, int alone) {
  double base = L->ax->scale[1] == VIS_SCALE_LOG
                    ? L->plot.b
                    : vis_clamp(vis_transform_to_pixel(&L->tf[1], 0.0), L->plot.t, L->plot.b);
  vis_point *step = vis_points(c, 2 * s->bins + 2);
  if (!step) return;
  size_t m = 0;
  int open = 0;
  vis_style outline = s->style;
  outline.line_style = VIS_LINE_SOLID;
  for (size_t k = 0; k < s->bins; k++) {
    double x0 = vis_transform_to_pixel(&L->tf[0], s->edges[k]), x1 = vis_transform_to_pixel(&L->tf[0], s->edges[k + 1]);
    double top = s->counts[k] > 0 ? vis_transform_to_pixel(&L->tf[1], s->counts[k]) : base;
    if (!isfinite(top)) top = base;
    if (!isfinite(x0) || !isfinite(x1)) continue;
    top = fmax(top, L->plot.t - 2.0);
    if (!open) {
      step[m++] = (vis_point){x0, base};
      open = 1;
    }
    step[m++] = (vis_point){x0, top};
    step[m++] = (vis_point){x1, top};
    if (s->counts[k] > 0) vis_occ_box(L, (vis_box){x0, top, x1, base}, VIS_OCC_BAR);
  }
  if (m < 3) return;
  step[m] = (vis_point){step[m - 1].x, base};
  m++;
  vis_emit_polygon_fill(c, L, step, m, s->style.color, s->style.fill_alpha);
  /* thin separators between neighbouring bars (not when histograms overlap: clutter), then the outline */
  for (size_t k = 1; k < s->bins && alone; k++) {
    if (!(s->counts[k - 1] > 0 && s->counts[k] > 0)) continue;
    double x = vis_transform_to_pixel(&L->tf[0], s->edges[k]);
    double top = vis_transform_to_pixel(&L->tf[1], fmin(s->counts[k - 1], s->counts[k]));
    if (isfinite(x) && isfinite(top)) vis_emit_segment(c, x, fmax(top, L->plot.t), x, base, s->style.color, 1);
  }
  vis_emit_path(c, L, step, m, &outline, 0, VIS_OCC_LINE);
}

/* Index i with g[i] <= v <= g[i+1] and the fraction, over the usable part [first, last] of g. */
static int locate(const double *g, size_t first, size_t last, double v, size_t *i, double *f) {
  if (!(v >= g[first] && v <= g[last])) return 0;
  size_t a = first, b = last;
  while (b - a > 1) {
    size_t mid = (a + b) / 2;
    if (v >= g[mid]) a = mid;
    else b = mid;
  }
  *i = a;
  *f = (v - g[a]) / (g[b] - g[a]);
  return 1;
}

/* Index of the flat cell of g[first..last] that holds v (cells split at the midpoints, the end cells
 * reach half a cell out); 0 when v is outside them. */
static int locate_cell(vis_scale sc, const double *g, size_t first, size_t last, double v, size_t *i) {
  double lo, hi;
  vis_cell_bounds(sc, g + first, last - first + 1, &lo, &hi);
  if (!(v >= lo && v <= hi)) return 0;
  size_t a = first, b = last;
  if (v <= g[first]) {
    *i = first;
    return 1;
  }
  if (v >= g[last]) {
    *i = last;
    return 1;
  }
  while (b - a > 1) {
    size_t mid = (a + b) / 2;
    if (v >= g[mid]) a = mid;
    else b = mid;
  }
  double split = sc == VIS_SCALE_LOG ? sqrt(g[a] * g[b]) : 0.5 * (g[a] + g[b]);
  *i = v < split ? a : b;
  return 1;
}

vis_color vis_heat_color(const vis_series *s, double z, vis_color no_data) {
  if (!isfinite(z)) return no_data;
  double t = (z - s->z_lo) / (s->z_hi - s->z_lo);
  if (s->heat.reverse) t = 1.0 - t;
  return vis_colormap_at(s->heat.colormap, t, no_data);
}

static void draw_heatmap(vis_ctx *c, vis_layout *L, const vis_series *s) {
  size_t fx = 0, lx = s->nx - 1, fy = 0, ly = s->ny - 1;
  while (fx < s->nx && !vis_scale_accepts(L->ax->scale[0], s->gx[fx])) fx++;
  while (fy < s->ny && !vis_scale_accepts(L->ax->scale[1], s->gy[fy])) fy++;
  if (fx + 1 > lx || fy + 1 > ly) return;
  int ix0 = (int)ceil(L->plot.l), ix1 = (int)floor(L->plot.r), iy0 = (int)ceil(L->plot.t), iy1 = (int)floor(L->plot.b);
  int w = ix1 - ix0 + 1, h = iy1 - iy0 + 1;
  if (w <= 0 || h <= 0) return;
  unsigned char *rgba = vis_arena_alloc(&c->arena, (size_t)w * (size_t)h * 4);
  size_t *col_i = vis_arena_alloc(&c->arena, (size_t)w * sizeof *col_i);
  double *col_f = vis_arena_alloc(&c->arena, (size_t)w * sizeof *col_f);
  signed char *col_ok = vis_arena_alloc(&c->arena, (size_t)w);
  if (!rgba || !col_i || !col_f || !col_ok) {
    vis_ctx_fail(c, VIS_ERR_NOMEM);
    return;
  }
  const int smooth = s->heat.smooth;
  const vis_scale sx = L->ax->scale[0], sy = L->ax->scale[1];
  for (int u = 0; u < w; u++) {
    double d = vis_transform_to_data(&L->tf[0], ix0 + u);
    col_f[u] = 0.0;
    col_ok[u] = (signed char)(smooth ? locate(s->gx, fx, lx, d, &col_i[u], &col_f[u])
                                     : locate_cell(sx, s->gx, fx, lx, d, &col_i[u]));
  }
  for (int v = 0; v < h; v++) {
    size_t j = 0;
    double g = 0.0, d = vis_transform_to_data(&L->tf[1], iy0 + v);
    int row_ok = smooth ? locate(s->gy, fy, ly, d, &j, &g) : locate_cell(sy, s->gy, fy, ly, d, &j);
    unsigned char *out = rgba + (size_t)v * w * 4;
    size_t last_i = (size_t)-1; /* cells: the colour of the cell left of this pixel, computed once per cell */
    vis_color cell = 0;
    for (int u = 0; u < w; u++, out += 4) {
      if (!row_ok || !col_ok[u]) continue;
      size_t i = col_i[u];
      double f = col_f[u], z;
      if (!smooth && i == last_i) {
        vis_put_pixel(out, cell);
        continue;
      }
      if (smooth) {
        double z00 = s->z[j * s->nx + i], z10 = s->z[j * s->nx + i + 1];
        double z01 = s->z[(j + 1) * s->nx + i], z11 = s->z[(j + 1) * s->nx + i + 1];
        z = (1 - f) * (1 - g) * z00 + f * (1 - g) * z10 + (1 - f) * g * z01 + f * g * z11;
        if (!isfinite(z)) { /* a missing corner: the nearest point, if it has a value */
          size_t ni = f < 0.5 ? i : i + 1, nj = g < 0.5 ? j : j + 1;
          z = s->z[nj * s->nx + ni];
        }
      } else {
        z = s->z[j * s->nx + i]; /* the cell of grid point (i, j) */
      }
      cell = vis_heat_color(s, z, c->th->no_data);
      last_i = smooth ? (size_t)-1 : i;
      vis_put_pixel(out, cell);
    }
  }
  vis_emit_image(c, rgba, ix0, iy0, w, h);
}

static void draw_contour(vis_ctx *c, vis_layout *L, const vis_series *s, vis_contour_label *labels, int *label_count) {
  for (size_t k = 0; k < s->level_count; k++) {
    const vis_contour_set *set = &s->levels[k];
    char value[32];
    vis_format_short(set->level, value, sizeof value);
    for (size_t j = 0; j < set->count; j++) {
      const vis_contour_line *line = &set->lines[j];
      size_t n = line->count + (line->closed ? 1 : 0);
      vis_point *p = vis_points(c, n);
      if (!p) return;
      for (size_t i = 0; i < line->count; i++)
        p[i] = (vis_point){vis_transform_to_pixel(&L->tf[0], line->xy[2 * i]),
                           vis_transform_to_pixel(&L->tf[1], line->xy[2 * i + 1])};
      if (line->closed) p[line->count] = p[0];
      vis_emit_path(c, L, p, n, &s->style, 0, VIS_OCC_CONTOUR);
      if (!s->label_levels || *label_count >= MAX_CONTOUR_LABELS) continue;
      /* a label at the middle of the visible length, if the line is long enough */
      double total = 0.0;
      for (size_t i = 0; i + 1 < n; i++)
        if (vis_inside_plot(L, p[i].x, p[i].y) && vis_inside_plot(L, p[i + 1].x, p[i + 1].y))
          total += hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
      vis_text_line *t = vis_ctx_text(c, value, c->th->annotation_size, c->th->text_thickness);
      if (total < 3.0 * t->width + 40.0) continue;
      double want = 0.5 * total, run = 0.0;
      for (size_t i = 0; i + 1 < n; i++) {
        if (!(vis_inside_plot(L, p[i].x, p[i].y) && vis_inside_plot(L, p[i + 1].x, p[i + 1].y))) continue;
        double d = hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
        if (run + d >= want && d > 0) {
          double f = (want - run) / d;
          labels[*label_count].at = (vis_point){p[i].x + f * (p[i + 1].x - p[i].x), p[i].y + f * (p[i + 1].y - p[i].y)};
          labels[*label_count].text = t;
          (*label_count)++;
          break;
        }
        run += d;
      }
    }
  }
}

static void draw_refline(vis_ctx *c, vis_layout *L, const vis_series *s, vis_refline *out) {
  vis_point p[2];
  if (s->kind == VIS_SERIES_HLINE) {
    double y = vis_transform_to_pixel(&L->tf[1], s->value);
    if (!isfinite(y) || y < L->plot.t - 0.5 || y > L->plot.b + 0.5) return;
    p[0] = (vis_point){L->plot.l, y};
    p[1] = (vis_point){L->plot.r, y};
    out->px = y;
  } else {
    double x = vis_transform_to_pixel(&L->tf[0], s->value);
    if (!isfinite(x) || x < L->plot.l - 0.5 || x > L->plot.r + 0.5) return;
    p[0] = (vis_point){x, L->plot.t};
    p[1] = (vis_point){x, L->plot.b};
    out->px = x;
  }
  out->s = s;
  vis_emit_path(c, L, p, 2, &s->style, 0, VIS_OCC_REFERENCE);
}

static int layer_of(vis_series_kind k) {
  switch (k) {
    case VIS_SERIES_HEATMAP: return 0;
    case VIS_SERIES_FILL:
    case VIS_SERIES_HISTOGRAM: return 1;
    case VIS_SERIES_POLYGON:
    case VIS_SERIES_CONTOUR: return 2;
    case VIS_SERIES_HLINE:
    case VIS_SERIES_VLINE: return 3;
    case VIS_SERIES_ERRORBARS: return 4;
    case VIS_SERIES_PLOT: return 5;
    default: return -1;
  }
}

/* Room for the labels of the series of ax; 0 (and the drawing failed) when out of memory. */
static int series_labels_init(vis_ctx *c, const vis_axes *ax, vis_series_labels *labels) {
  size_t nref = 0;
  for (size_t k = 0; k < ax->series_count; k++)
    nref += ax->series[k].kind == VIS_SERIES_HLINE || ax->series[k].kind == VIS_SERIES_VLINE;
  memset(labels, 0, sizeof *labels);
  labels->refs = vis_arena_alloc(&c->arena, (nref ? nref : 1) * sizeof *labels->refs);
  labels->contours = vis_arena_alloc(&c->arena, MAX_CONTOUR_LABELS * sizeof *labels->contours);
  labels->contour_color = vis_arena_alloc(&c->arena, MAX_CONTOUR_LABELS * sizeof *labels->contour_color);
  if (!labels->refs || !labels->contours || !labels->contour_color) {
    vis_ctx_fail(c, VIS_ERR_NOMEM);
    return 0;
  }
  return 1;
}

/* One series without its markers; `alone`: the only histogram of the axes. */
static void draw_one_series(vis_ctx *c, vis_layout *L, const vis_series *s, int alone, vis_series_labels *labels) {
  switch (s->kind) {
    case VIS_SERIES_HEATMAP: draw_heatmap(c, L, s); break;
    case VIS_SERIES_FILL: draw_fill(c, L, s); break;
    case VIS_SERIES_HISTOGRAM: draw_histogram(c, L, s, alone); break;
    case VIS_SERIES_POLYGON: draw_polygon(c, L, s); break;
    case VIS_SERIES_CONTOUR: {
      int before = labels->contour_count;
      draw_contour(c, L, s, labels->contours, &labels->contour_count);
      for (int j = before; j < labels->contour_count; j++) labels->contour_color[j] = s->style.color;
      break;
    }
    case VIS_SERIES_HLINE:
    case VIS_SERIES_VLINE: {
      vis_refline *r = &labels->refs[labels->ref_count];
      r->s = NULL;
      draw_refline(c, L, s, r);
      if (r->s) labels->ref_count++;
      break;
    }
    case VIS_SERIES_ERRORBARS: draw_errorbars(c, L, s); break;
    case VIS_SERIES_PLOT: draw_plot_line(c, L, s); break;
    default: break;
  }
}

int vis_draw_series(vis_ctx *c, vis_layout *L, vis_series_labels *labels) {
  const vis_axes *ax = L->ax;
  if (!series_labels_init(c, ax, labels)) return 0;
  size_t histograms = 0;
  for (size_t k = 0; k < ax->series_count; k++) histograms += ax->series[k].kind == VIS_SERIES_HISTOGRAM;
  for (int layer = 0; layer <= 5; layer++)
    for (size_t k = 0; k < ax->series_count; k++)
      if (layer_of(ax->series[k].kind) == layer) draw_one_series(c, L, &ax->series[k], histograms == 1, labels);
  for (size_t k = 0; k < ax->series_count; k++) {
    const vis_series *s = &ax->series[k];
    if (s->kind == VIS_SERIES_PLOT) draw_plot_markers(c, L, s);
    if (s->kind == VIS_SERIES_ERRORBARS) draw_errorbar_markers(c, L, s);
  }
  return 1;
}
