/* vision/draw_place.c: the occupancy grid and the cost of a label's place (vision/draw_place.h). */
#include "vision/draw_place.h"

#include <math.h>

void vis_occ_init(vis_ctx *c, vis_layout *L) {
  L->occ_w = (int)ceil((L->plot.r - L->plot.l) / VIS_OCC_CELL) + 1;
  L->occ_h = (int)ceil((L->plot.b - L->plot.t) / VIS_OCC_CELL) + 1;
  L->occ = vis_arena_alloc(&c->arena, (size_t)L->occ_w * (size_t)L->occ_h * sizeof *L->occ);
  if (!L->occ) vis_ctx_fail(c, VIS_ERR_NOMEM);
}

void vis_occ_cell(vis_layout *L, double x, double y, int weight) {
  if (!L->occ || !isfinite(x) || !isfinite(y)) return;
  int i = (int)floor((x - L->plot.l) / VIS_OCC_CELL), j = (int)floor((y - L->plot.t) / VIS_OCC_CELL);
  if (i < 0 || j < 0 || i >= L->occ_w || j >= L->occ_h) return;
  unsigned short *cell = &L->occ[(size_t)j * L->occ_w + i];
  unsigned v = *cell + (unsigned)weight;
  *cell = v > 60000u ? 60000u : (unsigned short)v;
}

void vis_occ_segment(vis_layout *L, double x0, double y0, double x1, double y1, int weight) {
  if (!vis_clip_segment(L->plot, &x0, &y0, &x1, &y1)) return;
  double len = hypot(x1 - x0, y1 - y0);
  int steps = (int)ceil(len / 2.0);
  if (steps > 100000) steps = 100000;
  for (int k = 0; k <= steps; k++) {
    double f = steps ? (double)k / steps : 0.0;
    vis_occ_cell(L, x0 + f * (x1 - x0), y0 + f * (y1 - y0), weight);
  }
}

void vis_occ_box(vis_layout *L, vis_box b, int weight) {
  /* only the part inside the plot (bars may reach far beyond it) */
  b.l = fmax(b.l, L->plot.l);
  b.t = fmax(b.t, L->plot.t);
  b.r = fmin(b.r, L->plot.r);
  b.b = fmin(b.b, L->plot.b);
  if (!(b.l <= b.r && b.t <= b.b)) return;
  for (double y = b.t; y <= b.b + VIS_OCC_CELL - 1; y += VIS_OCC_CELL)
    for (double x = b.l; x <= b.r + VIS_OCC_CELL - 1; x += VIS_OCC_CELL)
      vis_occ_cell(L, fmin(x, b.r), fmin(y, b.b), weight);
}

double vis_occ_score(const vis_layout *L, vis_box b) {
  if (!L->occ) return 0.0;
  int i0 = (int)floor((b.l - L->plot.l) / VIS_OCC_CELL), i1 = (int)floor((b.r - L->plot.l) / VIS_OCC_CELL);
  int j0 = (int)floor((b.t - L->plot.t) / VIS_OCC_CELL), j1 = (int)floor((b.b - L->plot.t) / VIS_OCC_CELL);
  double sum = 0.0;
  for (int j = j0 < 0 ? 0 : j0; j <= j1 && j < L->occ_h; j++)
    for (int i = i0 < 0 ? 0 : i0; i <= i1 && i < L->occ_w; i++) sum += L->occ[(size_t)j * L->occ_w + i];
  return sum;
}

static int boxes_overlap(vis_box a, vis_box b) { return a.l < b.r && b.l < a.r && a.t < b.b && b.t < a.b; }

static int box_inside(vis_box a, vis_box outer) {
  return a.l >= outer.l - 0.5 && a.r <= outer.r + 0.5 && a.t >= outer.t - 0.5 && a.b <= outer.b + 0.5;
}

double vis_place_cost(const vis_layout *L, vis_box b, double pad) {
  b = (vis_box){b.l - pad, b.t - pad, b.r + pad, b.b + pad};
  double cost = vis_occ_score(L, b);
  if (!box_inside(b, L->plot)) cost += 1e7;
  for (int k = 0; k < L->placed_count; k++)
    if (boxes_overlap(b, L->placed[k])) cost += 1e6;
  return cost;
}

void vis_place(vis_layout *L, vis_box b) {
  if (L->placed_count < VIS_MAX_PLACED) L->placed[L->placed_count++] = b;
}

int vis_best_candidate(const vis_layout *L, const vis_box *cand, int n, double pad, const double *penalty,
                       double *cost_out) {
  int best = 0;
  double best_cost = INFINITY;
  for (int k = 0; k < n; k++) {
    double cost = vis_place_cost(L, cand[k], pad) + 0.01 * k + (penalty ? penalty[k] : 0.0);
    if (cost < best_cost) {
      best_cost = cost;
      best = k;
    }
  }
  if (cost_out) *cost_out = best_cost;
  return best;
}
