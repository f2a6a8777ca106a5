/* vision/draw_layout.c: the ranges of the axes and the layout of the figure (vision/draw_layout.h). */
#include "vision/draw_layout.h"

#include <math.h>
#include <string.h>

/* What the series of an axes cover on one axis. */
typedef struct {
  double pmin, pmax; /* padded data */
  double tmin, tmax; /* tight data (grids) */
  double sticky[4];
  int sticky_count;
  int has_p, has_t;
} extent;

static void ext_init(extent *e) {
  memset(e, 0, sizeof *e);
  e->pmin = e->tmin = INFINITY;
  e->pmax = e->tmax = -INFINITY;
}

static void ext_add(extent *e, vis_scale sc, double v, int tight) {
  if (!vis_scale_accepts(sc, v)) return;
  if (tight) {
    e->tmin = fmin(e->tmin, v);
    e->tmax = fmax(e->tmax, v);
    e->has_t = 1;
  } else {
    e->pmin = fmin(e->pmin, v);
    e->pmax = fmax(e->pmax, v);
    e->has_p = 1;
  }
}

static void ext_sticky(extent *e, vis_scale sc, double v) {
  if (vis_scale_accepts(sc, v) && e->sticky_count < 4) e->sticky[e->sticky_count++] = v;
}

void vis_cell_bounds(vis_scale sc, const double *g, size_t n, double *lo, double *hi) {
  size_t first = 0;
  while (first < n && !vis_scale_accepts(sc, g[first])) first++;
  if (first + 1 >= n) {
    *lo = *hi = NAN;
    return;
  }
  if (sc == VIS_SCALE_LOG) {
    *lo = g[first] / sqrt(g[first + 1] / g[first]);
    *hi = g[n - 1] * sqrt(g[n - 1] / g[n - 2]);
  } else {
    *lo = g[first] - 0.5 * (g[first + 1] - g[first]);
    *hi = g[n - 1] + 0.5 * (g[n - 1] - g[n - 2]);
  }
}

/* Adds what a series contributes to the ranges; returns 1 when it has something to draw. */
static int series_extent(const vis_axes *ax, const vis_series *s, extent ex[2]) {
  const vis_scale sx = ax->scale[0], sy = ax->scale[1];
  int data = 0;
  switch (s->kind) {
    case VIS_SERIES_PLOT:
    case VIS_SERIES_POLYGON:
      for (size_t i = 0; i < s->n; i++)
        if (vis_scale_accepts(sx, s->x[i]) && vis_scale_accepts(sy, s->y[i])) {
          ext_add(&ex[0], sx, s->x[i], 0);
          ext_add(&ex[1], sy, s->y[i], 0);
          data = 1;
        }
      break;
    case VIS_SERIES_ERRORBARS:
      for (size_t i = 0; i < s->n; i++)
        if (vis_scale_accepts(sx, s->x[i]) && vis_scale_accepts(sy, s->low[i]) && vis_scale_accepts(sy, s->high[i])) {
          ext_add(&ex[0], sx, s->x[i], 0);
          ext_add(&ex[1], sy, s->low[i], 0);
          ext_add(&ex[1], sy, s->high[i], 0);
          if (s->y) ext_add(&ex[1], sy, s->y[i], 0);
          data = 1;
        }
      break;
    case VIS_SERIES_FILL:
      for (size_t i = 0; i < s->n; i++) {
        double low = s->low ? s->low[i] : s->baseline;
        if (vis_scale_accepts(sx, s->x[i]) && vis_scale_accepts(sy, s->y[i]) && vis_scale_accepts(sy, low)) {
          ext_add(&ex[0], sx, s->x[i], 0);
          ext_add(&ex[1], sy, s->y[i], 0);
          ext_add(&ex[1], sy, low, 0);
          data = 1;
        }
      }
      if (data && !s->low) ext_sticky(&ex[1], sy, s->baseline);
      break;
    case VIS_SERIES_HISTOGRAM:
      for (size_t k = 0; k < s->bins; k++) {
        if (!vis_scale_accepts(sx, s->edges[k]) || !vis_scale_accepts(sx, s->edges[k + 1])) continue;
        ext_add(&ex[0], sx, s->edges[k], 0);
        ext_add(&ex[0], sx, s->edges[k + 1], 0);
        if (s->counts[k] > 0 && vis_scale_accepts(sy, s->counts[k])) {
          ext_add(&ex[1], sy, s->counts[k], 0);
          data = 1;
        }
      }
      if (data && sy == VIS_SCALE_LINEAR) {
        ext_add(&ex[1], sy, 0.0, 0);
        ext_sticky(&ex[1], sy, 0.0);
      }
      break;
    case VIS_SERIES_HEATMAP:
    case VIS_SERIES_CONTOUR: {
      int xs = 0, ys = 0;
      for (size_t i = 0; i < s->nx; i++) xs += vis_scale_accepts(sx, s->gx[i]);
      for (size_t j = 0; j < s->ny; j++) ys += vis_scale_accepts(sy, s->gy[j]);
      if (xs >= 2 && ys >= 2) {
        for (size_t i = 0; i < s->nx; i++) ext_add(&ex[0], sx, s->gx[i], 1);
        for (size_t j = 0; j < s->ny; j++) ext_add(&ex[1], sy, s->gy[j], 1);
        if (s->kind == VIS_SERIES_HEATMAP && !s->heat.smooth) {
          /* flat cells reach half a cell beyond the first and last grid points */
          double b[4];
          vis_cell_bounds(sx, s->gx, s->nx, &b[0], &b[1]);
          vis_cell_bounds(sy, s->gy, s->ny, &b[2], &b[3]);
          ext_add(&ex[0], sx, b[0], 1);
          ext_add(&ex[0], sx, b[1], 1);
          ext_add(&ex[1], sy, b[2], 1);
          ext_add(&ex[1], sy, b[3], 1);
        }
        data = 1;
      }
      break;
    }
    case VIS_SERIES_HLINE:
      if (ax->reference_lines_in_range) ext_add(&ex[1], sy, s->value, 0);
      break;
    case VIS_SERIES_VLINE:
      if (ax->reference_lines_in_range) ext_add(&ex[0], sx, s->value, 0);
      break;
    case VIS_SERIES_TEXT:
    case VIS_SERIES_NOTE:
      break;
  }
  return data;
}

static double fwd(vis_scale sc, double v) { return sc == VIS_SCALE_LOG ? log10(v) : v; }

static double inv(vis_scale sc, double t) { return sc == VIS_SCALE_LOG ? pow(10.0, t) : t; }

/* One end beyond v when the range would otherwise be empty. */
static double above(vis_scale sc, double v) { return sc == VIS_SCALE_LOG ? v * 10.0 : v + (v != 0.0 ? fabs(v) : 1.0); }

static double below(vis_scale sc, double v) { return sc == VIS_SCALE_LOG ? v / 10.0 : v - (v != 0.0 ? fabs(v) : 1.0); }

static void finish_range_raw(const vis_axes *ax, int axis, const extent *e, double padding, double *lo_out,
                             double *hi_out) {
  const vis_scale sc = ax->scale[axis];
  const double gmin = ax->given_min[axis], gmax = ax->given_max[axis];
  const int has_min = !isnan(gmin), has_max = !isnan(gmax);
  double lo, hi;
  if (has_min && has_max) {
    *lo_out = gmin;
    *hi_out = gmax;
    return;
  }
  if (!e->has_p && !e->has_t) {
    lo = sc == VIS_SCALE_LOG ? 1.0 : 0.0;
    hi = sc == VIS_SCALE_LOG ? 10.0 : 1.0;
    if (has_min) lo = gmin, hi = above(sc, gmin);
    if (has_max) hi = gmax, lo = below(sc, gmax);
    *lo_out = lo;
    *hi_out = hi;
    return;
  }
  double dlo = fmin(e->has_p ? e->pmin : INFINITY, e->has_t ? e->tmin : INFINITY);
  double dhi = fmax(e->has_p ? e->pmax : -INFINITY, e->has_t ? e->tmax : -INFINITY);
  lo = has_min ? gmin : dlo;
  hi = has_max ? gmax : dhi;
  if (!(fwd(sc, hi) > fwd(sc, lo)) ||
      fwd(sc, hi) - fwd(sc, lo) <= 1e-12 * fmax(fabs(fwd(sc, hi)), fabs(fwd(sc, lo)))) {
    if (has_min) {
      hi = above(sc, lo);
    } else if (has_max) {
      lo = below(sc, hi);
    } else if (sc == VIS_SCALE_LOG) {
      lo = dlo / sqrt(10.0);
      hi = dhi * sqrt(10.0);
    } else {
      double d = dlo != 0.0 ? 0.1 * fabs(dlo) : 1.0;
      lo = dlo - d;
      hi = dhi + d;
    }
    *lo_out = lo;
    *hi_out = hi;
    return;
  }
  double t_lo = fwd(sc, lo), t_hi = fwd(sc, hi);
  double pad = padding * (t_hi - t_lo);
  double tol = 1e-9 * (t_hi - t_lo);
  if (!has_min) {
    double t = e->has_t ? fwd(sc, e->tmin) : INFINITY;
    if (e->has_p) t = fmin(t, fwd(sc, e->pmin) - pad);
    for (int k = 0; k < e->sticky_count; k++)
      if (fabs(fwd(sc, e->sticky[k]) - fwd(sc, dlo)) <= tol) t = fwd(sc, dlo);
    t_lo = t;
  }
  if (!has_max) {
    double t = e->has_t ? fwd(sc, e->tmax) : -INFINITY;
    if (e->has_p) t = fmax(t, fwd(sc, e->pmax) + pad);
    for (int k = 0; k < e->sticky_count; k++)
      if (fabs(fwd(sc, e->sticky[k]) - fwd(sc, dhi)) <= tol) t = fwd(sc, dhi);
    t_hi = t;
  }
  *lo_out = has_min ? gmin : inv(sc, t_lo);
  *hi_out = has_max ? gmax : inv(sc, t_hi);
  if (!(*hi_out > *lo_out)) *hi_out = above(sc, *lo_out);
}

/* The range of one axis, kept inside what doubles can span (1e-300..1e300 on a log axis, +-4e307 on a
 * linear one, so that the span itself stays finite). */
static void finish_range(const vis_axes *ax, int axis, const extent *e, double padding, double *lo_out,
                         double *hi_out) {
  finish_range_raw(ax, axis, e, padding, lo_out, hi_out);
  const vis_scale sc = ax->scale[axis];
  const double small = sc == VIS_SCALE_LOG ? 1e-300 : -4e307, big = sc == VIS_SCALE_LOG ? 1e300 : 4e307;
  double lo = *lo_out, hi = *hi_out;
  if (!(lo >= small)) lo = small; /* also NaN */
  if (!(hi <= big)) hi = big;
  if (!(lo < big)) lo = sc == VIS_SCALE_LOG ? big / 10.0 : big - 1.0;
  if (!(hi > lo))
    hi = sc == VIS_SCALE_LOG ? fmin(big, lo * 10.0) : (lo < 0 ? lo * 0.5 + 1.0 : fmin(big, lo * 2.0 + 1.0));
  *lo_out = lo;
  *hi_out = hi;
}

static const vis_series *colorbar_series(const vis_axes *ax) {
  const vis_series *found = NULL;
  for (size_t k = 0; k < ax->series_count; k++)
    if (ax->series[k].kind == VIS_SERIES_HEATMAP && ax->series[k].heat.colorbar) found = &ax->series[k];
  return found;
}

static int in_legend(const vis_series *s) {
  return s->label && s->kind != VIS_SERIES_HEATMAP && s->kind != VIS_SERIES_TEXT && s->kind != VIS_SERIES_NOTE;
}

/* Text no wider than max_w: set smaller (down to 60 %) when it would be wider. */
static vis_text_line *fitted(vis_ctx *c, const char *s, double size, int thickness, double max_w) {
  vis_text_line *t = vis_ctx_text(c, s, size, thickness);
  if (max_w > 0.0 && t->width > max_w) t = vis_ctx_text(c, s, size * fmax(0.6, 0.98 * max_w / t->width), thickness);
  return t;
}

/* Legend entries and their box size. */
static void layout_legend(vis_ctx *c, vis_layout *L) {
  const vis_axes *ax = L->ax;
  L->legend_count = 0;
  if (L->legend == VIS_LEGEND_NONE) return;
  size_t n = 0;
  for (size_t k = 0; k < ax->series_count; k++) n += in_legend(&ax->series[k]);
  if (!n) return;
  L->legend_series = vis_arena_alloc(&c->arena, n * sizeof *L->legend_series);
  L->legend_text = vis_arena_alloc(&c->arena, n * sizeof *L->legend_text);
  if (!L->legend_series || !L->legend_text) {
    vis_ctx_fail(c, VIS_ERR_NOMEM);
    return;
  }
  const vis_theme *th = c->th;
  double width = 0.0, row = 0.0;
  for (size_t k = 0; k < ax->series_count; k++) {
    const vis_series *s = &ax->series[k];
    if (!in_legend(s)) continue;
    vis_text_line *t = vis_ctx_text(c, s->label, th->legend_size, th->text_thickness);
    L->legend_series[L->legend_count] = s;
    L->legend_text[L->legend_count] = t;
    L->legend_count++;
    width = fmax(width, t->width);
    row = fmax(row, vis_text_height(t));
    if (s->style.marker != VIS_MARKER_NONE) row = fmax(row, s->style.marker_size + 2.0);
  }
  L->legend_row = row + 0.45 * th->legend_size;
  double pad = 0.7 * th->legend_size;
  double swatch = 2.8 * th->legend_size;
  L->legend_w = pad + swatch + 0.6 * th->legend_size + width + pad;
  L->legend_h = pad + L->legend_row * (double)L->legend_count + pad * 0.5;
  L->legend_cols = 1;
  L->legend_rows = (int)L->legend_count;
  if (L->legend == VIS_LEGEND_BELOW) {
    /* as many columns as fit in most of the cell's width */
    L->legend_entry_w = swatch + 0.6 * th->legend_size + width + 1.6 * th->legend_size;
    double avail = 0.85 * (L->cell.r - L->cell.l) - 2.0 * pad;
    int cols = (int)floor(avail / L->legend_entry_w);
    if (cols < 1) cols = 1;
    if ((size_t)cols > L->legend_count) cols = (int)L->legend_count;
    L->legend_cols = cols;
    L->legend_rows = (int)((L->legend_count + (size_t)cols - 1) / (size_t)cols);
    L->legend_w = 2.0 * pad + cols * L->legend_entry_w - 1.6 * th->legend_size;
    L->legend_h = pad + L->legend_row * L->legend_rows + pad * 0.5;
  }
}

/* Labels of the ticks of one axis, and whether they fit along `length` px without touching. */
static int tick_texts(vis_ctx *c, const vis_ticks *t, vis_text_line **out) {
  for (int k = 0; k < t->count; k++) out[k] = vis_ctx_text(c, t->label[k], c->th->tick_size, c->th->text_thickness);
  return t->count;
}

/* The given ticks (vis_axes_set_ticks) that lie within [lo, hi], and their labels. */
static void given_ticks(vis_ctx *c, const vis_ticks *given, double lo, double hi, vis_ticks *ticks,
                        vis_text_line **labels) {
  memset(ticks, 0, sizeof *ticks);
  for (int k = 0; k < given->count; k++)
    if (given->value[k] >= lo && given->value[k] <= hi) {
      ticks->value[ticks->count] = given->value[k];
      memcpy(ticks->label[ticks->count], given->label[k], sizeof ticks->label[0]);
      ticks->count++;
    }
  tick_texts(c, ticks, labels);
}

/* The ticks of an axis: the given ones, else the most round-number ticks whose labels do not touch. */
static vis_status choose_ticks(vis_ctx *c, vis_scale sc, double lo, double hi, double p0, double p1, int vertical,
                               const vis_ticks *given, vis_ticks *ticks, vis_text_line **labels) {
  const vis_theme *th = c->th;
  if (given) {
    given_ticks(c, given, lo, hi, ticks, labels);
    return VIS_OK;
  }
  double length = fabs(p1 - p0);
  double per = vertical ? th->tick_size * 3.0 : th->tick_size * 4.5;
  int most = (int)vis_clamp(floor(length / per) + 1, 2, vertical ? 12 : 16);
  vis_transform tf;
  vis_status st = vis_transform_init(&tf, sc, lo, hi, p0, p1);
  if (st != VIS_OK) return st;
  for (int target = most; target >= 2; target--) {
    st = vis_ticks_make(sc, lo, hi, target, ticks);
    if (st != VIS_OK) return st;
    tick_texts(c, ticks, labels);
    int fits = 1;
    for (int k = 0; k + 1 < ticks->count && fits; k++) {
      double a = vis_transform_to_pixel(&tf, ticks->value[k]), b = vis_transform_to_pixel(&tf, ticks->value[k + 1]);
      double need = vertical ? 0.5 * (vis_text_height(labels[k]) + vis_text_height(labels[k + 1])) + 0.5 * th->tick_size
                             : 0.5 * (labels[k]->width + labels[k + 1]->width) + 1.2 * th->tick_size;
      if (fabs(b - a) < need) fits = 0;
    }
    if (fits || target == 2) break;
  }
  return VIS_OK;
}

void vis_measure_note(vis_ctx *c, const vis_series *s, vis_note_box *nb) {
  const vis_theme *th = c->th;
  memset(nb, 0, sizeof *nb);
  const char *p = s->text;
  char buf[512];
  while (p && *p && nb->count < 32) {
    const char *e = strchr(p, '\n');
    size_t len = e ? (size_t)(e - p) : strlen(p);
    if (len >= sizeof buf) len = sizeof buf - 1;
    memcpy(buf, p, len);
    buf[len] = '\0';
    nb->lines[nb->count++] = vis_ctx_text(c, buf, th->annotation_size, th->text_thickness);
    p = e ? e + 1 : NULL;
  }
  double w = 0.0, row = 0.0;
  for (int k = 0; k < nb->count; k++) {
    w = fmax(w, nb->lines[k]->width);
    row = fmax(row, vis_text_height(nb->lines[k]));
  }
  nb->row = row + 0.35 * th->annotation_size;
  nb->pad = 0.6 * th->annotation_size;
  nb->w = w + 2 * nb->pad;
  nb->h = nb->row * nb->count + 1.4 * nb->pad;
}

/* Height of all notes of ax stacked below the plot. */
static double notes_height(vis_ctx *c, const vis_axes *ax) {
  double h = 0.0;
  for (size_t k = 0; k < ax->series_count; k++)
    if (ax->series[k].kind == VIS_SERIES_NOTE) {
      vis_note_box nb;
      vis_measure_note(c, &ax->series[k], &nb);
      if (nb.count) h += nb.h + 0.4 * c->th->annotation_size;
    }
  return h;
}

/* The cell of L->ax in the grid of the figure, below the figure title. */
static void layout_cell(const vis_ctx *c, vis_layout *L) {
  const vis_figure *fig = c->fig;
  const vis_axes *ax = L->ax;
  const double m = c->th->margin;
  double cw = (fig->width - 2.0 * m - (fig->cols - 1) * m) / fig->cols;
  double ch = (fig->height - m - c->top - (fig->rows - 1) * m) / fig->rows;
  L->cell.l = m + ax->col * (cw + m);
  L->cell.r = L->cell.l + cw;
  L->cell.t = c->top + ax->row * (ch + m);
  L->cell.b = L->cell.t + ch;
}

/* The range of each axis from what the series cover; with nothing to draw, from the given ends alone. */
static void layout_ranges(const vis_theme *th, vis_layout *L) {
  const vis_axes *ax = L->ax;
  extent ex[2];
  ext_init(&ex[0]);
  ext_init(&ex[1]);
  for (size_t k = 0; k < ax->series_count; k++) L->has_data |= series_extent(ax, &ax->series[k], ex);
  if (!L->has_data) {
    ext_init(&ex[0]);
    ext_init(&ex[1]);
  }
  for (int a = 0; a < 2; a++) finish_range(ax, a, &ex[a], th->data_padding, &L->lo[a], &L->hi[a]);
}

/* The top and bottom of the plot p: below the title, above the x tick labels, the x label, and a legend and
 * notes that go below; then the y label, fitted to the height that is left. */
static void layout_rows(vis_ctx *c, vis_layout *L, vis_box *p) {
  const vis_theme *th = c->th;
  const vis_axes *ax = L->ax;
  const double cell_w = L->cell.r - L->cell.l;
  L->title = ax->title ? fitted(c, ax->title, th->axes_title_size, th->title_thickness, cell_w) : NULL;
  L->label[0] = ax->label[0] ? fitted(c, ax->label[0], th->label_size, th->text_thickness, 0.9 * cell_w) : NULL;
  L->label[1] = NULL; /* fitted to the plot height below */
  vis_text_line *probe =
      vis_ctx_text(c, ax->scale[0] == VIS_SCALE_LOG ? "10^{3}" : "0", th->tick_size, th->text_thickness);
  double gap = 0.6 * th->label_size;
  double tick_gap = th->tick_length + 0.35 * th->tick_size;

  layout_legend(c, L);
  p->t = L->cell.t + (L->title ? vis_text_height(L->title) + gap : 0.7 * th->tick_size);
  p->b = L->cell.b - (L->label[0] ? vis_text_height(L->label[0]) + 0.5 * gap : 0.0) - vis_text_height(probe) -
         tick_gap;
  if (L->legend == VIS_LEGEND_BELOW && L->legend_count) p->b -= L->legend_h + gap;
  if (L->notes_below) {
    L->notes_h = notes_height(c, ax);
    p->b -= L->notes_h + (L->legend == VIS_LEGEND_BELOW && L->legend_count ? 0.0 : gap);
  }
  if (p->b - p->t < 40.0) {
    double mid = 0.5 * (L->cell.t + L->cell.b);
    p->t = mid - 20.0;
    p->b = mid + 20.0;
  }
  if (ax->label[1]) L->label[1] = fitted(c, ax->label[1], th->label_size, th->text_thickness, p->b - p->t);
}

/* The ticks and label of the colour bar (when the axes has one) over the height of p, and *right: the room
 * [px] right of the plot for it and for a legend outside on the right. */
static vis_status layout_right(vis_ctx *c, vis_layout *L, vis_box p, double *right) {
  const vis_theme *th = c->th;
  double gap = 0.6 * th->label_size;
  double tick_gap = th->tick_length + 0.35 * th->tick_size;
  *right = 0.6 * th->tick_size;
  L->heat = L->has_data ? colorbar_series(L->ax) : NULL;
  if (L->heat) {
    vis_status st = choose_ticks(c, VIS_SCALE_LINEAR, L->heat->z_lo, L->heat->z_hi, p.b, p.t, 1, NULL, &L->bar_ticks,
                                 L->bar_tick_text);
    if (st != VIS_OK) return st;
    L->bar_tick_width = 0.0;
    for (int k = 0; k < L->bar_ticks.count; k++)
      L->bar_tick_width = fmax(L->bar_tick_width, L->bar_tick_text[k]->width);
    L->bar_label = L->heat->heat.colorbar_label
                       ? fitted(c, L->heat->heat.colorbar_label, th->label_size, th->text_thickness, p.b - p.t)
                       : NULL;
    *right = 1.2 * th->label_size + th->colorbar_width + tick_gap + L->bar_tick_width +
             (L->bar_label ? gap + vis_text_height(L->bar_label) : 0.0) + 0.3 * th->label_size;
  }
  if (L->legend == VIS_LEGEND_OUTSIDE_RIGHT && L->legend_count) *right += L->legend_w + 0.8 * th->label_size;
  return VIS_OK;
}

/* The left and right of the plot p: the y ticks (chosen for its height) decide the left edge, `right` px are
 * kept on the right; then the x ticks, narrowing the plot once if the last label sticks out of the cell. */
static vis_status layout_columns(vis_ctx *c, vis_layout *L, vis_box *p, double right) {
  const vis_theme *th = c->th;
  const vis_axes *ax = L->ax;
  double gap = 0.6 * th->label_size;
  double tick_gap = th->tick_length + 0.35 * th->tick_size;
  vis_status st = choose_ticks(c, ax->scale[1], L->lo[1], L->hi[1], p->b, p->t, 1, ax->given_ticks[1], &L->ticks[1],
                               L->tick_text[1]);
  if (st != VIS_OK) return st;
  double yw = 0.0;
  for (int k = 0; k < L->ticks[1].count; k++) yw = fmax(yw, L->tick_text[1][k]->width);
  p->l = L->cell.l + (L->label[1] ? vis_text_height(L->label[1]) + gap : 0.0) + yw + tick_gap;
  p->r = L->cell.r - right;
  if (p->r - p->l < 40.0) {
    double mid = 0.5 * (L->cell.l + L->cell.r);
    p->l = mid - 20.0;
    p->r = mid + 20.0;
  }
  for (int pass = 0; pass < 2; pass++) {
    st = choose_ticks(c, ax->scale[0], L->lo[0], L->hi[0], p->l, p->r, 0, ax->given_ticks[0], &L->ticks[0],
                      L->tick_text[0]);
    if (st != VIS_OK) return st;
    if (pass == 1 || L->heat || (L->legend == VIS_LEGEND_OUTSIDE_RIGHT && L->legend_count)) break;
    vis_transform tf;
    if (vis_transform_init(&tf, ax->scale[0], L->lo[0], L->hi[0], p->l, p->r) != VIS_OK) break;
    int last = L->ticks[0].count - 1;
    if (last < 0) break;
    double end = vis_transform_to_pixel(&tf, L->ticks[0].value[last]) + 0.5 * L->tick_text[0][last]->width;
    if (end <= L->cell.r || p->r - (end - L->cell.r) - p->l < 80.0) break;
    p->r -= end - L->cell.r;
  }
  L->x_tick_ascent = 0.0;
  for (int k = 0; k < L->ticks[0].count; k++) L->x_tick_ascent = fmax(L->x_tick_ascent, L->tick_text[0][k]->ascent);
  return VIS_OK;
}

/* The plot rectangle p, the transforms of both axes, and the box and transform of the colour bar. */
static vis_status layout_transforms(const vis_theme *th, vis_layout *L, vis_box p) {
  const vis_axes *ax = L->ax;
  vis_status st;
  L->plot = p;
  if ((st = vis_transform_init(&L->tf[0], ax->scale[0], L->lo[0], L->hi[0], p.l, p.r)) != VIS_OK) return st;
  if ((st = vis_transform_init(&L->tf[1], ax->scale[1], L->lo[1], L->hi[1], p.b, p.t)) != VIS_OK) return st;
  if (L->heat) {
    L->bar.l = p.r + 1.2 * th->label_size;
    L->bar.r = L->bar.l + th->colorbar_width;
    L->bar.t = p.t;
    L->bar.b = p.b;
    if ((st = vis_transform_init(&L->bar_tf, VIS_SCALE_LINEAR, L->heat->z_lo, L->heat->z_hi, p.b, p.t)) != VIS_OK)
      return st;
  }
  return VIS_OK;
}

vis_status vis_layout_axes(vis_ctx *c, vis_layout *L, vis_axes *ax, vis_legend_position legend, int notes_below) {
  memset(L, 0, sizeof *L);
  L->ax = ax;
  L->legend = legend;
  L->notes_below = notes_below;
  layout_cell(c, L);
  layout_ranges(c->th, L);
  vis_box p = {0.0, 0.0, 0.0, 0.0};
  layout_rows(c, L, &p);
  double right = 0.0;
  vis_status st = layout_right(c, L, p, &right);
  if (st == VIS_OK) st = layout_columns(c, L, &p, right);
  if (st == VIS_OK) st = layout_transforms(c->th, L, p);
  return st;
}

void vis_layout_figure_top(vis_ctx *c) {
  const vis_theme *th = c->th;
  c->top = th->margin;
  c->fig_title = NULL;
  if (c->fig->title) {
    c->fig_title = fitted(c, c->fig->title, th->title_size, th->title_thickness, c->fig->width - 2.0 * th->margin);
    c->top += vis_text_height(c->fig_title) + 0.8 * th->label_size;
  }
}

double vis_x_label_top(const vis_ctx *c, const vis_layout *L) {
  double tick_gap = c->th->tick_length + 0.35 * c->th->tick_size;
  double descent = L->ticks[0].count ? L->tick_text[0][0]->descent : 0.0;
  return L->plot.b + tick_gap + L->x_tick_ascent + descent + 0.3 * c->th->label_size;
}
