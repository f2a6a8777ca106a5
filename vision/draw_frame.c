/* vision/draw_frame.c: grid, frame, ticks, axis labels and colour bar (vision/draw_frame.h). */
#include "vision/draw_frame.h"

#include <math.h>

#include "vision/draw_layout.h"
#include "vision/draw_series.h"

void vis_draw_grid(vis_ctx *c, vis_layout *L) {
  const vis_theme *th = c->th;
  int t = vis_line_px(th->grid_width);
  if (!L->ax->grid || t <= 0) return;
  for (int a = 0; a < 2; a++) {
    vis_ticks *tk = &L->ticks[a];
    for (int pass = 0; pass < 2; pass++) {
      int count = pass ? tk->count : (L->ax->scale[a] == VIS_SCALE_LOG ? tk->minor_count : 0);
      for (int k = 0; k < count; k++) {
        double v = pass ? tk->value[k] : tk->minor[k];
        double p = vis_transform_to_pixel(&L->tf[a], v);
        if (!isfinite(p)) continue;
        vis_color col = pass ? th->grid : 0xF1F1F1u;
        if (a == 0 && p > L->plot.l + 1 && p < L->plot.r - 1) vis_emit_segment(c, p, L->plot.t, p, L->plot.b, col, t);
        if (a == 1 && p > L->plot.t + 1 && p < L->plot.b - 1) vis_emit_segment(c, L->plot.l, p, L->plot.r, p, col, t);
      }
    }
  }
}

void vis_draw_frame_and_ticks(vis_ctx *c, vis_layout *L) {
  const vis_theme *th = c->th;
  const vis_box p = L->plot;
  int ft = vis_line_px(th->frame_width);
  if (ft > 0) vis_emit_box_outline(c, p, th->frame, ft);
  double tick_gap = th->tick_length + 0.35 * th->tick_size;
  for (int k = 0; k < L->ticks[0].count; k++) {
    double x = vis_transform_to_pixel(&L->tf[0], L->ticks[0].value[k]);
    if (!isfinite(x) || x < p.l - 0.5 || x > p.r + 0.5) continue;
    vis_emit_segment(c, x, p.b, x, p.b + th->tick_length, th->frame, ft > 0 ? ft : 1);
    const vis_text_line *t = L->tick_text[0][k];
    vis_emit_text(c, t, x - 0.5 * t->width, p.b + tick_gap + L->x_tick_ascent - t->ascent, 0, th->tick_text);
  }
  for (int k = 0; k < L->ticks[1].count; k++) {
    double y = vis_transform_to_pixel(&L->tf[1], L->ticks[1].value[k]);
    if (!isfinite(y) || y < p.t - 0.5 || y > p.b + 0.5) continue;
    vis_emit_segment(c, p.l - th->tick_length, y, p.l, y, th->frame, ft > 0 ? ft : 1);
    const vis_text_line *t = L->tick_text[1][k];
    vis_emit_text(c, t, p.l - tick_gap - t->width, y + 0.5 * th->tick_size - t->ascent, 0, th->tick_text);
  }
  /* minor ticks of log axes */
  for (int a = 0; a < 2; a++) {
    if (L->ax->scale[a] != VIS_SCALE_LOG) continue;
    for (int k = 0; k < L->ticks[a].minor_count; k++) {
      double v = vis_transform_to_pixel(&L->tf[a], L->ticks[a].minor[k]);
      if (!isfinite(v)) continue;
      if (a == 0 && v > p.l && v < p.r) vis_emit_segment(c, v, p.b, v, p.b + 0.5 * th->tick_length, th->frame, 1);
      if (a == 1 && v > p.t && v < p.b) vis_emit_segment(c, p.l - 0.5 * th->tick_length, v, p.l, v, th->frame, 1);
    }
  }
  /* axis labels and title */
  double gap = 0.6 * th->label_size;
  if (L->label[0]) {
    const vis_text_line *t = L->label[0];
    vis_emit_text(c, t, 0.5 * (p.l + p.r) - 0.5 * t->width, vis_x_label_top(c, L), 0, th->text);
  }
  if (L->label[1]) {
    const vis_text_line *t = L->label[1];
    vis_emit_text(c, t, L->cell.l, 0.5 * (p.t + p.b) - 0.5 * t->width, 1, th->text);
  }
  if (L->title) {
    const vis_text_line *t = L->title;
    vis_emit_text(c, t, 0.5 * (p.l + p.r) - 0.5 * t->width, p.t - gap - vis_text_height(t), 0, th->text);
  }
}

void vis_draw_colorbar(vis_ctx *c, vis_layout *L) {
  const vis_series *s = L->heat;
  if (!s) return;
  const vis_theme *th = c->th;
  vis_box b = L->bar;
  int ix0 = (int)ceil(b.l), ix1 = (int)floor(b.r), iy0 = (int)ceil(b.t), iy1 = (int)floor(b.b);
  int w = ix1 - ix0 + 1, h = iy1 - iy0 + 1;
  if (w > 0 && h > 0) {
    unsigned char *rgba = vis_arena_alloc(&c->arena, (size_t)w * h * 4);
    if (!rgba) {
      vis_ctx_fail(c, VIS_ERR_NOMEM);
      return;
    }
    for (int v = 0; v < h; v++) {
      vis_color col = vis_heat_color(s, vis_transform_to_data(&L->bar_tf, iy0 + v), th->no_data);
      for (int u = 0; u < w; u++) vis_put_pixel(rgba + ((size_t)v * w + u) * 4, col);
    }
    vis_emit_image(c, rgba, ix0, iy0, w, h);
  }
  vis_emit_box_outline(c, b, th->frame, 1);
  double tick_gap = th->tick_length + 0.35 * th->tick_size;
  for (int k = 0; k < L->bar_ticks.count; k++) {
    double y = vis_transform_to_pixel(&L->bar_tf, L->bar_ticks.value[k]);
    if (!isfinite(y) || y < b.t - 0.5 || y > b.b + 0.5) continue;
    vis_emit_segment(c, b.r, y, b.r + th->tick_length, y, th->frame, 1);
    const vis_text_line *t = L->bar_tick_text[k];
    vis_emit_text(c, t, b.r + tick_gap, y + 0.5 * th->tick_size - t->ascent, 0, th->tick_text);
  }
  if (L->bar_label) {
    const vis_text_line *t = L->bar_label;
    vis_emit_text(c, t, b.r + tick_gap + L->bar_tick_width + 0.6 * th->label_size, 0.5 * (b.t + b.b) - 0.5 * t->width,
                  1, th->text);
  }
}
