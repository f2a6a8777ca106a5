/* explorer/report/charts_force.c: force over speed, per free configuration (seed Figs. 4, 10) and per set-up
 * with every free mass (Fig. 2), with the body area's limit and the permissible speeds.
 *
 * What a reader must not misread: the x axis spans the speeds studied only; a permissible speed above them
 * (found by simulating beyond, extrapolated = yes) is not drawn as a line but listed with a "*" and said in
 * words. Speed lines carry no text on the plot (their labels covered data and each other when speeds lie
 * close): the legend names each, with its value; each method has its own dash so that lines a few mm/s
 * apart stay apart. The limit line is black, a colour no series uses.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/report/charts_draw.h"

/* The speeds [mm/s] and forces of `method` along the points of combination c (NAN where unknown); the
 * largest finite force into *top. */
static size_t series(const sweep_plan *p, size_t c, store_method method, double *v, double *f, double *top) {
  size_t n = p->point_count[c], first = p->first_point[c];
  for (size_t k = 0; k < n; k++) {
    v[k] = p->points[first + k].speed * 1e3;
    f[k] = sweep_plan_force(p, first + k, method);
    if (isfinite(f[k]) && f[k] > *top) *top = f[k];
  }
  return n;
}

/* Plots method m of combination c; raises *top to its largest force. */
static void plot_series(vis_axes *ax, const sweep_plan *p, size_t c, store_method m, vis_style *s, double *top) {
  size_t n = p->point_count[c];
  double *v = malloc(n * sizeof *v), *f = malloc(n * sizeof *f);
  if (v && f) vis_plot(ax, v, f, series(p, c, m, v, f, top), s);
  free(v);
  free(f);
}

/* "*" speeds above the studied range, for the note: "free 1006*, conv. p 980*", three to a line; *count
 * counts them. */
static void add_beyond(char *out, size_t size, const char *what, double v, int *count) {
  size_t used = strlen(out);
  const char *sep = !*count ? "" : *count % 3 ? ", " : ",\n";
  if (used < size) snprintf(out + used, size - used, "%s%s %.0f*", sep, what, v);
  (*count)++;
}

/* One dotted/dashed vertical line per method's permissible speed within the studied range, named in the
 * legend ("permissible, free PFMD: 598 mm/s"); those above it into `beyond`. */
static void speed_lines(vis_axes *ax, const charts_speeds *s, size_t fixed, size_t c, double top_speed,
                        char *beyond, size_t beyond_size) {
  int count = 0;
  static const vis_line_style dash[STORE_METHOD_COUNT] = {VIS_LINE_DOTTED, VIS_LINE_DASHED, VIS_LINE_DASH_DOT,
                                                          VIS_LINE_DOTTED, VIS_LINE_DASHED};
  for (int m = 0; m < STORE_METHOD_COUNT; m++) {
    const charts_speeds *from = m == STORE_METHOD_FIXED ? (fixed == SWEEP_NONE ? NULL : &s[fixed]) : &s[c];
    double v = from ? from->v[m] : NAN;
    if (!isfinite(v)) continue;
    const store_method_info *info = store_method_info_of((store_method)m);
    if (from->above[m] || v > top_speed + 0.5) {
      add_beyond(beyond, beyond_size, info->chart_label, v, &count);
      continue;
    }
    char text[96];
    snprintf(text, sizeof text, "permissible, %s: %.0f mm/s", info->chart_label, v);
    vis_style st = vis_style_line(info->color, dash[m % STORE_METHOD_COUNT], text);
    st.line_width = 2.5;
    vis_vline(ax, v, NULL, &st);
  }
}

/* A figure titled with the set-up of cb and `what`, with one force-over-speed axes in *ax over the studied
 * speeds [0, top_speed] mm/s; NULL: no memory. */
static vis_figure *force_speed_figure(const cases_combination *cb, const char *what, double top_speed, vis_axes **ax) {
  char title[600], vary[256];
  scenario_vary_title(cb, vary, sizeof vary); /* a `vary:` point, "pad_stiffness 900 N/mm" */
  snprintf(title, sizeof title, "%s %g kg, %s, %s (%d: %g N/mm, %s)%s%s%s", cb->robot->name, cb->payload->mass,
           cb->device->name, cb->body_area->name, cb->body_area->id, cb->body_area->pfmd_spring * 1e-3,
           scenario_pad(cb) ? scenario_pad(cb)->name : cb->body_area->pfmd_pad, vary[0] ? "; " : "", vary, what);
  vis_figure *fig = vis_figure_create(CHARTS_W, CHARTS_H);
  if (!fig) return NULL;
  vis_figure_set_title(fig, title);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "impact speed v [mm/s]";
  o.y_label = "peak force F [N]";
  o.x_min = 0;
  o.x_max = top_speed * 1.02;
  o.y_min = 0;
  o.reference_lines_in_range = 0; /* the speeds studied, not the extrapolated ones */
  *ax = vis_axes_create(fig, &o);
  return fig;
}

/* The body area's transient limit as a line (the y axis set to show it clear of the frame: 12 % above the
 * larger of the limit and the largest force), or a note that it permits no transient contact. Returns 1
 * when there is a limit. */
static int limit_line(vis_axes *ax, const cases_body_area *area, double top_force) {
  double limit = cases_transient_force_limit(area);
  if (!(limit > 0)) {
    vis_note(ax, "ISO/TS 15066 permits no transient contact\nwith this body area: no permissible speed");
    return 0;
  }
  char text[64];
  snprintf(text, sizeof text, "transient limit %.0f N", limit);
  vis_style lim = vis_style_line(VIS_COLOR_LIMIT, VIS_LINE_DASH_DOT, NULL);
  lim.line_width = 3.0;
  vis_axes_set_range(ax, VIS_AXIS_Y, 0, 1.12 * fmax(limit, top_force));
  vis_hline(ax, limit, text, &lim);
  return 1;
}

/* The note under a chart for speeds above the studied range (beyond: "free 1006*, ..."; "" for none). */
static void beyond_note(vis_axes *ax, const char *beyond, double top_speed) {
  if (!beyond[0]) return;
  char note[640];
  snprintf(note, sizeof note, "* permissible speeds above the %.0f mm/s studied\n(extrapolated: found "
           "beyond them, not drawn) [mm/s]:\n%s", top_speed, beyond);
  vis_note(ax, note);
}

int charts_draw_force_speed(const sweep_plan *p, const charts_speeds *speeds, size_t c, const char *path,
                            int formats, char *msg, size_t size) {
  const cases_combination *cb = &p->combs[c];
  size_t fixed = p->fixed_comb[c];
  char what[64], free_label[64], beyond[400] = "";
  double top_speed = sweep_plan_top_speed(p, c) * 1e3, top = 0;
  vis_axes *ax = NULL;
  snprintf(what, sizeof what, ", m_{H} = %g kg", cb->free_mass);
  vis_figure *fig = force_speed_figure(cb, what, top_speed, &ax);
  if (!fig) return charts_out_of_memory(msg, size);
  vis_style s = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "converted with p (seed Eq. 2.1)");
  plot_series(ax, p, c, STORE_METHOD_CONVERTED, &s, &top);
  s = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_DASHED, "converted with p_{app} (Eq. 6.8)");
  plot_series(ax, p, c, STORE_METHOD_CONVERTED_TRIANGLE, &s, &top);
  if (fixed != SWEEP_NONE) {
    s = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed PFMD (simulated)");
    plot_series(ax, p, fixed, STORE_METHOD_FIXED, &s, &top);
  }
  snprintf(free_label, sizeof free_label, "free PFMD, m_{H} = %g kg (simulated)", cb->free_mass);
  s = vis_style_markers(VIS_COLOR_FREE, VIS_MARKER_SQUARE, free_label);
  plot_series(ax, p, c, STORE_METHOD_FREE, &s, &top);
  if (limit_line(ax, cb->body_area, top)) speed_lines(ax, speeds, fixed, c, top_speed, beyond, sizeof beyond);
  beyond_note(ax, beyond, top_speed);
  return charts_save(fig, path, formats, msg, size);
}

/* ---- one set-up, every free mass: fixed, free and converted (p) over speed (seed Fig. 2) ---- */

/* "490", or "1006*" for a speed above the study's fastest (`beyond`); counts those in *above. */
static const char *speed_text(double v, int beyond, char buf[24], int *above) {
  *above += beyond;
  snprintf(buf, 24, "%.0f%s", v, beyond ? "*" : "");
  return buf;
}

/* "permissible speeds: fixed 221 mm/s", then a line per free mass "7 kg: free 490 (+122 %), conv. p 486
 * (+120 %)", with speeds above the studied range starred and explained. */
static void overview_note(const charts_speeds *s, size_t f, const size_t *frees, size_t nf, const sweep_plan *p,
                          char *out, size_t size) {
  double base = s[f].v[STORE_METHOD_FIXED], top = sweep_plan_top_speed(p, f) * 1e3;
  char a[24], b[24];
  int above = 0;
  size_t used = (size_t)snprintf(out, size, "permissible speeds: fixed %s mm/s",
                                 speed_text(base, s[f].above[STORE_METHOD_FIXED], a, &above));
  for (size_t j = 0; j < nf && used < size; j++) {
    const charts_speeds *q = &s[frees[j]];
    used += (size_t)snprintf(out + used, size - used, "\n%g kg: free %s (%+.0f %%), conv. p %s (%+.0f %%)",
                             p->combs[frees[j]].free_mass,
                             speed_text(q->v[STORE_METHOD_FREE], q->above[STORE_METHOD_FREE], a, &above),
                             100 * (q->v[STORE_METHOD_FREE] / base - 1),
                             speed_text(q->v[STORE_METHOD_CONVERTED], q->above[STORE_METHOD_CONVERTED], b, &above),
                             100 * (q->v[STORE_METHOD_CONVERTED] / base - 1));
  }
  if (above && used < size)
    snprintf(out + used, size - used, "\n* above the studied %.0f mm/s (extrapolated: found beyond them, not drawn)", top);
}

vis_color charts_mass_color(size_t j) {
  /* neither the fixed PFMD's blue nor the limit's black */
  static const vis_color colors[] = {VIS_OKABE_ORANGE, VIS_OKABE_BLUISH_GREEN, VIS_OKABE_REDDISH_PURPLE,
                                     VIS_OKABE_SKY_BLUE, VIS_OKABE_VERMILLION, VIS_COLOR_GREY};
  return colors[j % (sizeof colors / sizeof colors[0])];
}

int charts_draw_overview(const sweep_plan *p, const charts_speeds *speeds, size_t f, const char *path, int formats,
                         char *msg, size_t size) {
  static const vis_marker markers[] = {VIS_MARKER_SQUARE, VIS_MARKER_DIAMOND, VIS_MARKER_TRIANGLE_UP,
                                       VIS_MARKER_TRIANGLE_DOWN, VIS_MARKER_CROSS, VIS_MARKER_PLUS};
  size_t frees[SWEEP_PLAN_MAX_FREE], nf = sweep_plan_free_of(p, f, frees);
  char label[96], note[1024];
  double top = 0;
  vis_axes *ax = NULL;
  vis_figure *fig = force_speed_figure(&p->combs[f], ": fixed and every free mass", sweep_plan_top_speed(p, f) * 1e3, &ax);
  if (!fig) return charts_out_of_memory(msg, size);
  vis_style s = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, "fixed PFMD (simulated)");
  s.marker = VIS_MARKER_CIRCLE;
  plot_series(ax, p, f, STORE_METHOD_FIXED, &s, &top);
  for (size_t j = 0; j < nf; j++) {
    vis_color color = charts_mass_color(j);
    snprintf(label, sizeof label, "free PFMD %g kg (simulated)", p->combs[frees[j]].free_mass);
    s = vis_style_line(color, VIS_LINE_SOLID, label);
    s.marker = markers[j % (sizeof markers / sizeof markers[0])];
    plot_series(ax, p, frees[j], STORE_METHOD_FREE, &s, &top);
    snprintf(label, sizeof label, "converted with p, %g kg (Eq. 2.1)", p->combs[frees[j]].free_mass);
    s = vis_style_line(color, VIS_LINE_DASHED, label);
    plot_series(ax, p, frees[j], STORE_METHOD_CONVERTED, &s, &top);
  }
  if (limit_line(ax, p->combs[f].body_area, top)) {
    overview_note(speeds, f, frees, nf, p, note, sizeof note);
    vis_note(ax, note);
  }
  return charts_save(fig, path, formats, msg, size);
}
