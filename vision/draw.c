/* vision/draw.c: the drawing of a figure (vision/draw.h). Each axes is laid out (draw_layout.c) and drawn
 * (draw_frame.c, draw_series.c, draw_labels.c) into one display list (vision/internal.h) that the OpenCV
 * adapter rasterises. All geometry is decided in C, in the draw_*.c files: ranges, ticks, the plot
 * rectangles, clipping, dashes, markers, heat-map pixels, and where labels, legends and notes go.
 */
#include "vision/draw.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vision/draw_ctx.h"
#include "vision/draw_frame.h"
#include "vision/draw_labels.h"
#include "vision/draw_layout.h"
#include "vision/draw_place.h"
#include "vision/draw_series.h"

/* "no data" in the middle of an axes that has nothing to draw. */
static void draw_no_data(vis_ctx *c, vis_layout *L) {
  const vis_theme *th = c->th;
  const vis_axes *ax = L->ax;
  if (ax->series_count) vis_warn(c, "axes (%d, %d): no data to draw", ax->row, ax->col);
  vis_text_line *t = vis_ctx_text(c, "no data", th->label_size * 1.3, th->title_thickness);
  double w = t->width, h = vis_text_height(t);
  vis_emit_text(c, t, 0.5 * (L->plot.l + L->plot.r) - 0.5 * w, 0.5 * (L->plot.t + L->plot.b) - 0.5 * h, 0,
                VIS_COLOR_GREY);
}

/* One laid-out axes: grid, data and the labels over them clipped to the plot, then frame, ticks, colour
 * bar and what goes outside the plot. */
static void draw_axes(vis_ctx *c, vis_layout *L) {
  vis_occ_init(c, L);
  if (c->failed) return;
  vis_draw_grid(c, L);
  vis_emit_clip(c, &L->plot);
  if (!L->has_data) {
    draw_no_data(c, L);
    vis_emit_clip(c, NULL);
    vis_draw_frame_and_ticks(c, L);
    return;
  }
  vis_series_labels labels;
  if (!vis_draw_series(c, L, &labels)) return;
  vis_place_labels_inside(c, L, &labels);
  vis_emit_clip(c, NULL);
  vis_draw_frame_and_ticks(c, L);
  vis_draw_colorbar(c, L);
  vis_place_labels_outside(c, L);
}

static void ctx_init(vis_ctx *c, vis_figure *fig) {
  memset(c, 0, sizeof *c);
  c->fig = fig;
  c->th = &fig->theme;
}

static void ctx_release(vis_ctx *c) {
  free(c->dl.ops);
  vis_arena_release(&c->arena);
}

/* Lays out and draws one axes. A BEST legend that would cover data goes below the plot instead, or right
 * of it when below would leave less than half the height, or stays inside when neither leaves enough
 * room; notes that find no empty corner go below the plot on the same terms. Each move is a new layout. */
static vis_status lay_and_draw(vis_ctx *c, vis_layout *L, vis_axes *ax) {
  const size_t ops = c->dl.count, warn_len = c->warn_len;
  static const vis_legend_position outside[] = {VIS_LEGEND_BELOW, VIS_LEGEND_OUTSIDE_RIGHT};
  vis_legend_position legend = ax->legend;
  int stage = 0; /* legend: 0 as asked, 1 below, 2 right, 3 back inside (nothing else fits) */
  int notes_below = 0, notes_stuck = 0;
  for (int attempt = 0; attempt < 8; attempt++) {
    c->dl.count = ops;
    c->warn_len = warn_len;
    c->warn[warn_len] = '\0';
    vis_status st = vis_layout_axes(c, L, ax, legend, notes_below);
    if (st != VIS_OK) return st;
    double cell_w = L->cell.r - L->cell.l, cell_h = L->cell.b - L->cell.t;
    int squeezed = L->plot.b - L->plot.t < 0.5 * cell_h || L->plot.r - L->plot.l < 0.5 * cell_w;
    if (squeezed && (stage == 1 || stage == 2)) {
      stage++;
      legend = stage < 3 ? outside[stage - 1] : VIS_LEGEND_BEST;
      continue;
    }
    if (squeezed && notes_below) {
      notes_below = 0;
      notes_stuck = 1;
      continue;
    }
    draw_axes(c, L);
    if (c->failed) break;
    if (stage == 0 && ax->legend == VIS_LEGEND_BEST && L->legend_count && L->legend_cost > c->th->legend_crowding) {
      stage = 1;
      legend = outside[0];
    } else if (!notes_below && !notes_stuck && L->note_cost > c->th->legend_crowding) {
      notes_below = 1;
    } else {
      break;
    }
  }
  return VIS_OK;
}

/* Renders the display list of c into every output of out; frees what was made when one fails. */
static vis_status render_outputs(vis_ctx *c, const vis_draw_outputs *out, char *msg, size_t msg_size) {
  const vis_figure *fig = c->fig;
  vis_status st = VIS_OK;
  if (out->visit) out->visit(c->dl.ops, c->dl.count, out->visit_context);
  unsigned char *rgb = NULL;
  size_t rgb_size = 0;
  if (out->rgb || out->png)
    st = vis_backend_render(c->dl.ops, c->dl.count, fig->width, fig->height, fig->theme.background, &rgb,
                            &rgb_size, msg, msg_size);
  if (st == VIS_OK && out->png) {
    st = vis_png_encode(rgb, fig->width, fig->height, 3, out->png, out->png_size);
    if (st != VIS_OK && msg && msg_size)
      snprintf(msg, msg_size, "render: PNG encoding failed%s", st == VIS_ERR_NOMEM ? ": out of memory" : "");
  }
  if (out->rgb)
    *out->rgb = rgb, *out->rgb_size = rgb_size;
  else
    free(rgb);
  if (st == VIS_OK && out->svg)
    st = vis_svg_render(c->dl.ops, c->dl.count, fig->width, fig->height, fig->theme.background, out->svg,
                        out->svg_size, msg, msg_size);
  if (st != VIS_OK) {
    unsigned char **all[3] = {out->rgb, out->png, out->svg};
    for (int k = 0; k < 3; k++)
      if (all[k]) free(*all[k]), *all[k] = NULL;
  }
  return st;
}

vis_status vis_draw_figure(vis_figure *fig, const vis_draw_outputs *out) {
  vis_ctx c;
  ctx_init(&c, fig);
  fig->message[0] = '\0';
  vis_layout_figure_top(&c);
  if (c.fig_title)
    vis_emit_text(&c, c.fig_title, 0.5 * fig->width - 0.5 * c.fig_title->width, fig->theme.margin, 0, fig->theme.text);
  vis_layout *lays = fig->axes_count ? vis_arena_alloc(&c.arena, fig->axes_count * sizeof *lays) : NULL;
  if (fig->axes_count && !lays) vis_ctx_fail(&c, VIS_ERR_NOMEM);
  for (size_t k = 0; k < fig->axes_count && !c.failed; k++) {
    vis_status st = lay_and_draw(&c, &lays[k], fig->axes[k]);
    if (st != VIS_OK) {
      ctx_release(&c);
      return vis_fail(fig, st, "layout of axes %zu failed (%s)", k, vis_status_text(st));
    }
  }
  if (!fig->axes_count) {
    vis_text_line *t = vis_ctx_text(&c, "no data", fig->theme.label_size * 1.3, fig->theme.title_thickness);
    vis_emit_text(&c, t, 0.5 * fig->width - 0.5 * t->width, 0.5 * fig->height - 0.5 * vis_text_height(t), 0,
                  VIS_COLOR_GREY);
  }
  if (c.failed) {
    vis_status st = c.fail_status;
    ctx_release(&c);
    return vis_fail(fig, st, "drawing failed (%s)", vis_status_text(st));
  }
  char msg[256];
  vis_status st = render_outputs(&c, out, msg, sizeof msg);
  if (st != VIS_OK) {
    ctx_release(&c);
    return vis_fail(fig, st, "%s", msg);
  }
  snprintf(fig->message, sizeof fig->message, "%s", c.warn);
  ctx_release(&c);
  return VIS_OK;
}

vis_status vis_draw_visit(vis_figure *fig, void (*visit)(const vis_op *ops, size_t count, void *context),
                          void *context) {
  if (!fig || !visit) return VIS_ERR_INVALID;
  vis_draw_outputs out = {.visit = visit, .visit_context = context};
  return vis_draw_figure(fig, &out);
}

vis_status vis_draw_axes_geometry(vis_axes *ax, double rect[4], vis_transform *x_map, vis_transform *y_map) {
  vis_ctx c;
  ctx_init(&c, ax->fig);
  vis_layout_figure_top(&c);
  vis_layout *L = vis_arena_alloc(&c.arena, sizeof *L);
  vis_status st = L ? lay_and_draw(&c, L, ax) : VIS_ERR_NOMEM;
  if (st == VIS_OK && c.failed) st = c.fail_status;
  if (st == VIS_OK) {
    rect[0] = L->plot.l;
    rect[1] = L->plot.t;
    rect[2] = L->plot.r;
    rect[3] = L->plot.b;
    *x_map = L->tf[0];
    *y_map = L->tf[1];
  }
  ctx_release(&c);
  return st == VIS_OK ? VIS_OK : vis_fail(ax->fig, st, "layout failed (%s)", vis_status_text(st));
}

vis_status vis_draw_axes_labels(vis_axes *ax, double (*boxes)[4], size_t max, size_t *count) {
  if (!ax || !count || (max && !boxes)) return VIS_ERR_INVALID;
  vis_ctx c;
  ctx_init(&c, ax->fig);
  vis_layout_figure_top(&c);
  vis_layout *L = vis_arena_alloc(&c.arena, sizeof *L);
  vis_status st = L ? lay_and_draw(&c, L, ax) : VIS_ERR_NOMEM;
  if (st == VIS_OK && c.failed) st = c.fail_status;
  *count = 0;
  if (st == VIS_OK)
    for (int k = 0; k < L->placed_count && (size_t)k < max; k++) {
      boxes[k][0] = L->placed[k].l;
      boxes[k][1] = L->placed[k].t;
      boxes[k][2] = L->placed[k].r;
      boxes[k][3] = L->placed[k].b;
      (*count)++;
    }
  ctx_release(&c);
  return st;
}
