/* vision/draw_labels.c: where labels, legends and notes go, and their ops (vision/draw_labels.h). */
#include "vision/draw_labels.h"

#include <math.h>
#include <stdlib.h>

#include "vision/draw_layout.h"
#include "vision/draw_path.h"
#include "vision/draw_place.h"

static vis_box grow(vis_box b, double d) { return (vis_box){b.l - d, b.t - d, b.r + d, b.b + d}; }

/* Text with a translucent white box behind it. */
static void emit_halo_text(vis_ctx *c, const vis_text_line *t, vis_box b, int rotated, vis_color color, double pad) {
  vis_emit_box_fill(c, grow(b, pad), c->th->background, c->th->label_halo_alpha);
  vis_emit_text(c, t, b.l, b.t, rotated, color);
}

/* A darker tone of c for text, so light colours stay readable on white. */
static vis_color text_tone(vis_color c) {
  double r = (c >> 16) & 0xFF, g = (c >> 8) & 0xFF, b = c & 0xFF;
  double lum = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  if (lum <= 105.0) return c;
  double f = 105.0 / lum;
  return ((vis_color)lround(r * f) << 16) | ((vis_color)lround(g * f) << 8) | (vis_color)lround(b * f);
}

/* The text colour of a label of a line of colour c: its darker tone, or the text colour for near-white. */
static vis_color label_tone(const vis_ctx *cx, vis_color c) {
  double lum = 0.2126 * ((c >> 16) & 0xFF) + 0.7152 * ((c >> 8) & 0xFF) + 0.0722 * (c & 0xFF);
  return lum > 200.0 ? cx->th->text : text_tone(c);
}

/* Candidates along the line: the preferred ends first (top / right end), then every `step` px along it
 * on both sides; the cheapest wins, ties to the earliest. */
enum { MAX_REF_CANDIDATES = 160 };

/* *order_edge: the left edge (vertical lines) or top edge (horizontal lines) of the previous label of the
 * same kind; labels are placed in the order of their lines and keep it: a candidate before that edge costs
 * a near-hard penalty. Updated to this label's edge. */
static void place_refline_label(vis_ctx *c, vis_layout *L, const vis_refline *r, double *order_edge) {
  const vis_series *s = r->s;
  if (!s->text) return;
  vis_text_line *t = vis_ctx_text(c, s->text, c->th->annotation_size, c->th->text_thickness);
  /* gap - pad > one occupancy cell: the label's own line never counts against it */
  const double pad = 3.0, gap = pad + VIS_OCC_CELL + 2.0, inset = 10.0, step = 12.0;
  vis_box cand[MAX_REF_CANDIDATES];
  double penalty[MAX_REF_CANDIDATES] = {0};
  int n = 0;
  if (s->kind == VIS_SERIES_VLINE) {
    double w = vis_text_height(t), h = t->width;
    double y_first = L->plot.t + inset, y_last = L->plot.b - inset - h;
    cand[n++] = (vis_box){r->px + gap, y_first, r->px + gap + w, y_first + h};
    cand[n++] = (vis_box){r->px - gap - w, y_first, r->px - gap, y_first + h};
    for (double y = y_first + step; y <= y_last && n + 6 <= MAX_REF_CANDIDATES; y += step) {
      cand[n++] = (vis_box){r->px + gap, y, r->px + gap + w, y + h};
      cand[n++] = (vis_box){r->px - gap - w, y, r->px - gap, y + h};
    }
    /* crowded lines: one or two label widths away at the top (the colour tells which line it is) */
    for (int k = 1; k <= 2; k++) {
      double off = gap + k * (w + 2.0 * pad + 2.0);
      penalty[n] = 12.0 * k;
      cand[n++] = (vis_box){r->px + off, y_first, r->px + off + w, y_first + h};
      penalty[n] = 12.0 * k;
      cand[n++] = (vis_box){r->px - off - w, y_first, r->px - off, y_first + h};
    }
  } else {
    double w = t->width, h = vis_text_height(t);
    double x_first = L->plot.r - inset - w, x_last = L->plot.l + inset;
    cand[n++] = (vis_box){x_first, r->px - gap - h, x_first + w, r->px - gap};
    cand[n++] = (vis_box){x_first, r->px + gap, x_first + w, r->px + gap + h};
    for (double x = x_first - step; x >= x_last && n + 2 <= MAX_REF_CANDIDATES; x -= step) {
      cand[n++] = (vis_box){x, r->px - gap - h, x + w, r->px - gap};
      cand[n++] = (vis_box){x, r->px + gap, x + w, r->px + gap + h};
    }
  }
  const int vertical = s->kind == VIS_SERIES_VLINE;
  for (int k = 0; k < n; k++)
    if ((vertical ? cand[k].l : cand[k].t) < *order_edge - 0.5) penalty[k] += 1e5;
  int best = vis_best_candidate(L, cand, n, pad, penalty, NULL);
  vis_place(L, grow(cand[best], pad));
  *order_edge = vertical ? cand[best].l : cand[best].t;
  emit_halo_text(c, t, cand[best], vertical, text_tone(s->style.color), pad);
}

static int compare_reflines(const void *a, const void *b) {
  const vis_refline *p = a, *q = b;
  if (p->s->kind != q->s->kind) return (int)p->s->kind - (int)q->s->kind;
  return (p->px > q->px) - (p->px < q->px);
}

static void place_contour_label(vis_ctx *c, vis_layout *L, const vis_contour_label *cl, vis_color color) {
  const vis_text_line *t = cl->text;
  double w = t->width, h = vis_text_height(t);
  vis_box b = {cl->at.x - 0.5 * w, cl->at.y - 0.5 * h, cl->at.x + 0.5 * w, cl->at.y + 0.5 * h};
  vis_box padded = grow(b, 3.0);
  double cost = vis_place_cost(L, b, 3.0);
  if (cost >= 1e6) return; /* would cover another label or leave the plot */
  vis_place(L, padded);
  vis_emit_box_fill(c, padded, c->th->background, c->th->label_halo_alpha);
  vis_emit_text(c, t, b.l, b.t, 0, label_tone(c, color));
}

static void place_text(vis_ctx *c, vis_layout *L, const vis_series *s) {
  double px = vis_transform_to_pixel(&L->tf[0], s->tx), py = vis_transform_to_pixel(&L->tf[1], s->ty);
  if (!vis_inside_plot(L, px, py)) return;
  vis_text_line *t = vis_ctx_text(c, s->text, c->th->annotation_size, c->th->text_thickness);
  double w = t->width, h = vis_text_height(t);
  int col = (int)s->anchor % 3, row = (int)s->anchor / 3;
  vis_box b = {px - 0.5 * col * w, py - 0.5 * row * h, 0, 0};
  /* nudged inside the plot when the anchor puts it across the frame */
  b.l = vis_clamp(b.l, L->plot.l + 4.0, fmax(L->plot.l + 4.0, L->plot.r - 4.0 - w));
  b.t = vis_clamp(b.t, L->plot.t + 4.0, fmax(L->plot.t + 4.0, L->plot.b - 4.0 - h));
  b.r = b.l + w;
  b.b = b.t + h;
  /* a halo where the text would cross data, so that it stays readable */
  if (vis_occ_score(L, b) > 0.0) vis_emit_box_fill(c, grow(b, 3.0), c->th->background, c->th->label_halo_alpha);
  vis_place(L, grow(b, 3.0));
  vis_emit_text(c, t, b.l, b.t, 0, s->color);
}

/* Candidate corners of a w x h box inside the plot: UR, UL, LR, LL, upper centre, lower centre, centre
 * right, centre left, in the order given by `first`. */
static int corner_candidates(const vis_layout *L, double w, double h, vis_legend_position first, vis_box *cand) {
  const double in = 12.0;
  vis_box p = L->plot;
  vis_box ur = {p.r - in - w, p.t + in, p.r - in, p.t + in + h};
  vis_box ul = {p.l + in, p.t + in, p.l + in + w, p.t + in + h};
  vis_box lr = {p.r - in - w, p.b - in - h, p.r - in, p.b - in};
  vis_box ll = {p.l + in, p.b - in - h, p.l + in + w, p.b - in};
  double cx = 0.5 * (p.l + p.r) - 0.5 * w, cy = 0.5 * (p.t + p.b) - 0.5 * h;
  vis_box uc = {cx, p.t + in, cx + w, p.t + in + h};
  vis_box lc = {cx, p.b - in - h, cx + w, p.b - in};
  vis_box cr = {p.r - in - w, cy, p.r - in, cy + h};
  vis_box cl = {p.l + in, cy, p.l + in + w, cy + h};
  switch (first) {
    case VIS_LEGEND_UPPER_LEFT: cand[0] = ul; return 1;
    case VIS_LEGEND_UPPER_RIGHT: cand[0] = ur; return 1;
    case VIS_LEGEND_LOWER_LEFT: cand[0] = ll; return 1;
    case VIS_LEGEND_LOWER_RIGHT: cand[0] = lr; return 1;
    default: break;
  }
  cand[0] = ur;
  cand[1] = ul;
  cand[2] = lr;
  cand[3] = ll;
  cand[4] = uc;
  cand[5] = lc;
  cand[6] = cr;
  cand[7] = cl;
  return 8;
}

static void emit_legend_swatch(vis_ctx *c, const vis_series *s, double x0, double x1, double y, double row) {
  vis_style st = s->style;
  double h = 0.32 * row;
  switch (s->kind) {
    case VIS_SERIES_FILL:
    case VIS_SERIES_HISTOGRAM: {
      vis_box b = {x0 + 2, y - h, x1 - 2, y + h};
      vis_emit_box_fill(c, b, st.color, st.fill_alpha);
      if (s->kind == VIS_SERIES_HISTOGRAM) vis_emit_box_outline(c, b, st.color, vis_line_px(st.line_width));
      else if (st.line_width > 0) vis_emit_segment(c, b.l, b.t, b.r, b.t, st.color, vis_line_px(st.line_width));
      return;
    }
    case VIS_SERIES_POLYGON:
      if (s->closed) {
        vis_point *p = vis_points(c, 3);
        if (!p) return;
        p[0] = (vis_point){x0 + 4, y + h};
        p[1] = (vis_point){0.5 * (x0 + x1), y - h};
        p[2] = (vis_point){x1 - 4, y + h};
        if (st.fill_alpha > 0) vis_emit_fill(c, p, 3, st.color, st.fill_alpha);
        if (st.line_width > 0) vis_emit_polyline(c, p, 3, 1, st.color, vis_line_px(st.line_width));
        return;
      }
      break;
    case VIS_SERIES_ERRORBARS: {
      double xm = 0.5 * (x0 + x1);
      int t = vis_line_px(st.line_width);
      vis_emit_segment(c, xm, y - 1.3 * h, xm, y + 1.3 * h, st.color, t);
      vis_emit_segment(c, xm - 6, y - 1.3 * h, xm + 6, y - 1.3 * h, st.color, t);
      vis_emit_segment(c, xm - 6, y + 1.3 * h, xm + 6, y + 1.3 * h, st.color, t);
      if (s->y) vis_emit_marker(c, NULL, xm, y, &st);
      return;
    }
    default: break;
  }
  if (st.line_width > 0) {
    int t = vis_line_px(st.line_width);
    double pat[4];
    int np = vis_dash_pattern(st.line_style, t, pat);
    if (!np) {
      vis_emit_segment(c, x0, y, x1, y, st.color, t);
    } else {
      vis_point seg[2] = {{x0, y}, {x1, y}};
      vis_emit_chain(c, seg, 2, &st, t);
    }
  }
  if (st.marker != VIS_MARKER_NONE && s->kind == VIS_SERIES_PLOT) vis_emit_marker(c, NULL, 0.5 * (x0 + x1), y, &st);
}

static void place_legend(vis_ctx *c, vis_layout *L) {
  if (!L->legend_count) return;
  const vis_theme *th = c->th;
  double w = L->legend_w, h = L->legend_h;
  vis_box b;
  if (L->legend == VIS_LEGEND_OUTSIDE_RIGHT) {
    double x = (L->heat ? L->bar.r + L->bar_tick_width + th->tick_length + 0.35 * th->tick_size +
                              (L->bar_label ? 0.6 * th->label_size + vis_text_height(L->bar_label) : 0.0) +
                              0.3 * th->label_size
                        : L->plot.r) + 0.8 * th->label_size;
    b = (vis_box){x, L->plot.t, x + w, L->plot.t + h};
  } else if (L->legend == VIS_LEGEND_BELOW) {
    double top = vis_x_label_top(c, L) + (L->label[0] ? vis_text_height(L->label[0]) : 0.0) + 0.6 * th->label_size;
    double x = 0.5 * (L->plot.l + L->plot.r) - 0.5 * w;
    x = vis_clamp(x, L->cell.l, fmax(L->cell.l, L->cell.r - w));
    b = (vis_box){x, top, x + w, top + h};
  } else {
    vis_box cand[8];
    int n = corner_candidates(L, w, h, L->legend, cand);
    b = cand[vis_best_candidate(L, cand, n, 0.0, NULL, &L->legend_cost)];
    vis_place(L, b);
  }
  vis_emit_box_fill(c, b, th->background, 0.92);
  vis_emit_box_outline(c, b, 0xBBBBBBu, 1);
  double pad = 0.7 * th->legend_size, swatch = 2.8 * th->legend_size;
  for (size_t k = 0; k < L->legend_count; k++) {
    int col = (int)(k % (size_t)L->legend_cols), row = (int)(k / (size_t)L->legend_cols);
    double x0 = b.l + pad + col * L->legend_entry_w;
    double mid = b.t + pad + (row + 0.5) * L->legend_row;
    emit_legend_swatch(c, L->legend_series[k], x0, x0 + swatch, mid, L->legend_row);
    const vis_text_line *t = L->legend_text[k];
    /* caps centred on the row */
    vis_emit_text(c, t, x0 + swatch + 0.6 * th->legend_size, mid + 0.5 * th->legend_size - t->ascent, 0, th->text);
  }
}

static void emit_note(vis_ctx *c, const vis_note_box *nb, vis_box b) {
  vis_emit_box_fill(c, b, c->th->background, 0.92);
  vis_emit_box_outline(c, b, 0xBBBBBBu, 1);
  for (int k = 0; k < nb->count; k++)
    vis_emit_text(c, nb->lines[k], b.l + nb->pad, b.t + nb->pad + k * nb->row, 0, c->th->text);
}

/* An inside note: the emptiest corner, upper left preferred. */
static void place_note(vis_ctx *c, vis_layout *L, const vis_series *s) {
  vis_note_box nb;
  vis_measure_note(c, s, &nb);
  if (!nb.count) return;
  vis_box cand[8];
  int nc = corner_candidates(L, nb.w, nb.h, VIS_LEGEND_BEST, cand);
  /* notes prefer the upper left, legends the upper right */
  vis_box order[8] = {cand[1], cand[0], cand[3], cand[2], cand[4], cand[5], cand[7], cand[6]};
  double cost = 0.0;
  vis_box b = order[vis_best_candidate(L, order, nc, 0.0, NULL, &cost)];
  L->note_cost = fmax(L->note_cost, cost);
  vis_place(L, b);
  emit_note(c, &nb, b);
}

/* Notes under the plot: below the x label and a legend that is there too, centred on the plot. */
static void place_notes_below(vis_ctx *c, vis_layout *L) {
  const vis_theme *th = c->th;
  double y = vis_x_label_top(c, L) + (L->label[0] ? vis_text_height(L->label[0]) : 0.0) + 0.6 * th->label_size;
  if (L->legend == VIS_LEGEND_BELOW && L->legend_count) y += L->legend_h + 0.4 * th->annotation_size;
  for (size_t k = 0; k < L->ax->series_count; k++) {
    const vis_series *s = &L->ax->series[k];
    if (s->kind != VIS_SERIES_NOTE) continue;
    vis_note_box nb;
    vis_measure_note(c, s, &nb);
    if (!nb.count) continue;
    double x = vis_clamp(0.5 * (L->plot.l + L->plot.r) - 0.5 * nb.w, L->cell.l, fmax(L->cell.l, L->cell.r - nb.w));
    emit_note(c, &nb, (vis_box){x, y, x + nb.w, y + nb.h});
    y += nb.h + 0.4 * th->annotation_size;
  }
}

void vis_place_labels_inside(vis_ctx *c, vis_layout *L, vis_series_labels *labels) {
  const vis_axes *ax = L->ax;
  for (size_t k = 0; k < ax->series_count; k++)
    if (ax->series[k].kind == VIS_SERIES_TEXT) place_text(c, L, &ax->series[k]);
  if (L->legend != VIS_LEGEND_OUTSIDE_RIGHT && L->legend != VIS_LEGEND_BELOW) place_legend(c, L);
  for (size_t k = 0; k < ax->series_count && !L->notes_below; k++)
    if (ax->series[k].kind == VIS_SERIES_NOTE) place_note(c, L, &ax->series[k]);
  /* left to right (top to bottom for horizontal lines), each label after the previous one */
  qsort(labels->refs, labels->ref_count, sizeof *labels->refs, compare_reflines);
  double edge_v = -INFINITY, edge_h = -INFINITY;
  for (size_t k = 0; k < labels->ref_count; k++) {
    const vis_refline *r = &labels->refs[k];
    place_refline_label(c, L, r, r->s->kind == VIS_SERIES_VLINE ? &edge_v : &edge_h);
  }
  for (int k = 0; k < labels->contour_count; k++)
    place_contour_label(c, L, &labels->contours[k], labels->contour_color[k]);
}

void vis_place_labels_outside(vis_ctx *c, vis_layout *L) {
  if (L->legend == VIS_LEGEND_OUTSIDE_RIGHT || L->legend == VIS_LEGEND_BELOW) place_legend(c, L);
  if (L->notes_below) place_notes_below(c, L);
}
