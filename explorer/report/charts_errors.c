/* explorer/report/charts_errors.c: the errors of the conversion against the free PFMD: histograms over the
 * study (seed Figs. 7, 9) and, per set-up, where over speed x free mass the conversion is conservative.
 *
 * Histograms: bins fine enough for errors of a few per cent (Freedman-Diaconis width rounded down to
 * 1-2-5), the same bins for p and p_app; "exact" (0) a thin solid black line over the mean's thick dashed
 * one in the histogram's colour, so one never hides the other, both named in the legend; the statistics in
 * the panel's title, where they cover no bar.
 *
 * Maps: one flat cell per simulated (speed, free mass), no interpolation between the few free masses, a dot
 * on every sample, and one symmetric colour scale shared by the p and p_app panels.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/report/charts_draw.h"

typedef struct {
  double *rel_p, *abs_p, *rel_t, *abs_t;
  size_t n;
} error_lists;

static int collect_errors(const sweep_plan *p, error_lists *e) {
  size_t cap = p->point_count_total + 1;
  e->rel_p = malloc(cap * sizeof(double)), e->abs_p = malloc(cap * sizeof(double));
  e->rel_t = malloc(cap * sizeof(double)), e->abs_t = malloc(cap * sizeof(double));
  if (!e->rel_p || !e->abs_p || !e->rel_t || !e->abs_t) return -1;
  e->n = 0;
  for (size_t i = 0; i < p->point_count_total; i++) {
    store_conversion_row r;
    if (sweep_plan_conversion(p, i, &r) != 0 || !isfinite(r.dx_rel)) continue;
    e->rel_p[e->n] = 100 * r.dx_rel, e->abs_p[e->n] = r.dx_abs_N;
    e->rel_t[e->n] = 100 * r.dx_rel_triangle, e->abs_t[e->n] = r.dx_abs_triangle_N;
    e->n++;
  }
  return 0;
}

static void free_errors(error_lists *e) {
  free(e->rel_p);
  free(e->abs_p);
  free(e->rel_t);
  free(e->abs_t);
}

/* One histogram; its statistics go into the axes title (outside the plot, over no bar), "exact" and the
 * mean into the legend (placed where it hides no bar, else below). */
static void histogram(vis_figure *fig, int row, int col, const char *what, const char *unit, const double *x,
                      size_t n, const double *edges, size_t edge_count, vis_color color) {
  char label[64], title[200], mean_text[64];
  int percent = strcmp(unit, "[%]") == 0;
  double mean = 0;
  size_t safe_side = 0;
  for (size_t i = 0; i < n; i++) mean += x[i] / n, safe_side += x[i] >= 0;
  snprintf(label, sizeof label, "error %s (conversion - free)", unit);
  /* the share conservative is the same in N as in %: said once, in the relative panel, so that a title
   * fits above its panel */
  if (percent)
    snprintf(title, sizeof title, "%s: mean %+.2f %%, %.0f %% conservative", what, mean, n ? 100.0 * safe_side / n : 0.0);
  else
    snprintf(title, sizeof title, "%s: mean %+.2f N", what, mean);
  vis_axes *ax = charts_axes(fig, row, col, title, label, "scenarios");
  vis_histogram_bins bins = {edges, edge_count, 0};
  vis_style s = vis_style_line(color, VIS_LINE_SOLID, NULL);
  s.fill_alpha = 0.45;
  s.line_width = 1.5;
  vis_histogram(ax, x, n, &bins, &s);
  snprintf(mean_text, sizeof mean_text, "mean %+.2f %s", mean, percent ? "%" : "N");
  vis_style m = vis_style_line(color, VIS_LINE_DASHED, mean_text);
  m.line_width = 3.5;
  vis_vline(ax, mean, NULL, &m);
  vis_style zero = vis_style_line(VIS_OKABE_BLACK, VIS_LINE_SOLID, "exact (0); right of it: conservative");
  zero.line_width = 1.5;
  vis_vline(ax, 0, NULL, &zero); /* drawn over the mean: thin and solid, seen through its dashes */
}

static int compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* 1, 2 or 5 times a power of ten, the largest at most w. */
static double nice_width(double w) {
  double decade = pow(10, floor(log10(w)));
  return w >= 5 * decade ? 5 * decade : w >= 2 * decade ? 2 * decade : decade;
}

size_t charts_error_edges(const double *a, const double *b, size_t n, double *edges, size_t max) {
  double *both = malloc((2 * n + 1) * sizeof *both);
  size_t m = 0;
  if (!both || max < 3) return free(both), 0;
  for (size_t i = 0; i < n; i++) {
    if (isfinite(a[i])) both[m++] = a[i];
    if (isfinite(b[i])) both[m++] = b[i];
  }
  if (!m) return free(both), 0;
  qsort(both, m, sizeof *both, compare_doubles);
  double lo = both[0], hi = both[m - 1], iqr = both[(3 * (m - 1)) / 4] - both[(m - 1) / 4];
  free(both);
  /* Freedman-Diaconis, rounded down to 1-2-5: fine enough for errors of a few per cent */
  double w = nice_width(fmax(2.0 * iqr / cbrt((double)m), fmax(hi - lo, 1e-9) / (double)(max - 1)));
  while (ceil(hi / w) - floor(lo / w) + 1 > (double)max) w = nice_width(w * 2.5);
  size_t count = 0;
  for (double k = floor(lo / w); count < max && k <= ceil(hi / w); k += 1) edges[count++] = k * w;
  if (count < 2) edges[count++] = edges[0] + w;
  return count;
}

int charts_draw_histograms(const sweep_plan *p, const char *path, int formats, char *msg, size_t size) {
  error_lists e = {0};
  vis_figure *fig = collect_errors(p, &e) == 0 ? vis_figure_create(CHARTS_W, CHARTS_H) : NULL;
  if (!fig) {
    free_errors(&e);
    return charts_out_of_memory(msg, size);
  }
  char title[160];
  snprintf(title, sizeof title, "Errors of the conversion against the free PFMD, all %zu scenarios (seed Figs. 7, 9)", e.n);
  vis_figure_set_title(fig, title);
  vis_figure_set_grid(fig, 2, 2);
  double rel_edges[201], abs_edges[201];
  size_t nr = charts_error_edges(e.rel_p, e.rel_t, e.n, rel_edges, 201);
  size_t na = charts_error_edges(e.abs_p, e.abs_t, e.n, abs_edges, 201);
  histogram(fig, 0, 0, "relative, with p", "[%]", e.rel_p, e.n, rel_edges, nr, VIS_COLOR_CONVERTED);
  histogram(fig, 0, 1, "absolute, with p", "[N]", e.abs_p, e.n, abs_edges, na, VIS_COLOR_CONVERTED);
  histogram(fig, 1, 0, "relative, with p_{app}", "[%]", e.rel_t, e.n, rel_edges, nr, VIS_COLOR_CONVERTED_TRIANGLE);
  histogram(fig, 1, 1, "absolute, with p_{app}", "[N]", e.abs_t, e.n, abs_edges, na, VIS_COLOR_CONVERTED_TRIANGLE);
  free_errors(&e);
  return charts_save(fig, path, formats, msg, size);
}

/* ---- conservativeness map per set-up: dx_rel over speed x free mass, from the simulations ---- */

/* One panel: a flat cell per grid point coloured as o says, a dot on every point when dots names them. */
static vis_axes *map_axes(vis_figure *fig, int col, const char *title, const double *x, size_t nx, const double *y,
                          size_t ny, const double *z, const vis_heatmap_options *o, const char *dots_label) {
  vis_axes *ax = charts_axes(fig, 0, col, title, "impact speed v [mm/s]", "free mass m_{H} [kg]");
  vis_axes_set_legend(ax, VIS_LEGEND_BELOW);
  vis_heatmap(ax, x, nx, y, ny, z, o);
  double *sx = dots_label ? malloc(nx * ny * sizeof *sx) : NULL, *sy = dots_label ? malloc(nx * ny * sizeof *sy) : NULL;
  if (sx && sy) {
    for (size_t j = 0; j < ny; j++)
      for (size_t i = 0; i < nx; i++) sx[j * nx + i] = x[i], sy[j * nx + i] = y[j];
    vis_style dots = vis_style_markers(VIS_OKABE_BLACK, VIS_MARKER_CIRCLE, dots_label);
    dots.marker_size = 6;
    vis_plot(ax, sx, sy, nx * ny, &dots);
  }
  free(sx);
  free(sy);
  return ax;
}

/* The Δx_rel scale: diverging about 0 over [-span, span], no interpolation between the few free masses. */
static void dx_rel_scale(vis_heatmap_options *o, double span) {
  vis_heatmap_options_default(o);
  o->colormap = VIS_COLORMAP_DIVERGING;
  o->center = 0;
  o->z_min = -span;
  o->z_max = span;
  o->smooth = 0;
  o->colorbar = 1;
  o->colorbar_label = "\xce\x94x_{rel} [%]  (> 0 conservative)";
}

int charts_has_map(const sweep_plan *p, size_t f) {
  return charts_free_mass_count(p, f) >= 2 && p->point_count[f] >= 2 && p->point_count[f] <= 256;
}

int charts_has_p_map(const sweep_plan *p, const pcmap_setup *s) { return s && charts_has_map(p, s->fixed); }

/* The largest |z| of both grids (at least 1, so that an exact conversion still has a scale). */
static double shared_span(const double *a, const double *b, size_t n) {
  double span = 1.0;
  for (size_t k = 0; k < n; k++) {
    if (isfinite(a[k])) span = fmax(span, fabs(a[k]));
    if (isfinite(b[k])) span = fmax(span, fabs(b[k]));
  }
  return span;
}

/* "UR10e 10.2 kg, KOLROBOT, sternum (area 8)", and a `vary:` point, of set-up c into out. */
static void map_setup(const cases_combination *c, char *out, size_t size) {
  char vary[256];
  scenario_vary_title(c, vary, sizeof vary);
  snprintf(out, size, "%s %g kg, %s, %s (area %d)%s%s", c->robot->name, c->payload->mass, c->device->name,
           c->body_area->name, c->body_area->id, vary[0] ? "; " : "", vary);
}

int charts_draw_map(const sweep_plan *p, size_t f, const char *path, int formats, char *msg, size_t size) {
  size_t frees[SWEEP_PLAN_MAX_FREE], nf = sweep_plan_free_of(p, f, frees), nx = p->point_count[f];
  if (!charts_has_map(p, f)) return 1; /* not a map */
  double x[256], y[SWEEP_PLAN_MAX_FREE], *zp = malloc(nx * nf * sizeof *zp), *zt = malloc(nx * nf * sizeof *zt);
  if (!zp || !zt || nx > 256) return free(zp), free(zt), 1;
  for (size_t j = 0; j < nf; j++) {
    y[j] = p->combs[frees[j]].free_mass;
    for (size_t i = 0; i < nx; i++) {
      store_conversion_row r;
      size_t pt = p->first_point[frees[j]] + i;
      int ok = sweep_plan_conversion(p, pt, &r) == 0;
      x[i] = p->points[pt].speed * 1e3;
      zp[j * nx + i] = ok ? 100 * r.dx_rel : NAN;
      zt[j * nx + i] = ok ? 100 * r.dx_rel_triangle : NAN;
    }
  }
  const cases_combination *c = &p->combs[f];
  char title[512], setup[400], sample[96] = "";
  map_setup(c, setup, sizeof setup);
  if (c->sample) /* an uncertainty study's: one draw of its tolerances (the nominal values are not run) */
    snprintf(sample, sizeof sample, "; sample %zu of %zu", c->sample, c->campaign->uncertainty->samples);
  snprintf(title, sizeof title, "Where the conversion is conservative: %s%s", setup, sample);
  vis_figure *fig = vis_figure_create(CHARTS_W, CHARTS_H * 3 / 4);
  int rc = -1;
  if (fig) {
    vis_heatmap_options o;
    dx_rel_scale(&o, shared_span(zp, zt, nx * nf));
    vis_figure_set_title(fig, title);
    vis_figure_set_grid(fig, 1, 2);
    map_axes(fig, 0, "with p", x, nx, y, nf, zp, &o, "simulated sample (one cell each)");
    map_axes(fig, 1, "with p_{app}", x, nx, y, nf, zt, &o, "simulated sample (one cell each)");
    rc = charts_save(fig, path, formats, msg, size);
  } else {
    charts_out_of_memory(msg, size);
  }
  free(zp);
  free(zt);
  return rc;
}

/* ---- P(conservative) map per set-up of an uncertainty study: the share of samples, cell by cell ---- */

/* A share in whole per cent for a label: 100 and 0 only when every or no sample is conservative (199 of 200
 * would round to "100" and read as "all"), anything between at 1 ... 99. */
static int share_percent(double v) {
  if (!isfinite(v)) return 0;
  long pc = lround(100 * v);
  return v >= 1 ? 100 : v <= 0 ? 0 : pc >= 100 ? 99 : pc <= 0 ? 1 : (int)pc;
}

/* The share of every cell written on it in per cent, dark on the light end of the scale, white on the dark;
 * when the cells are wide enough for it. */
static void share_labels(vis_axes *ax, const pcmap_setup *s, const double *y, const double *z) {
  if (s->speeds > 10) return; /* "100" needs about 45 px: a panel holds ten of them side by side */
  for (size_t j = 0; j < s->masses; j++)
    for (size_t i = 0; i < s->speeds; i++) {
      double v = z[j * s->speeds + i];
      char text[16];
      snprintf(text, sizeof text, isfinite(v) ? "%d" : "none", share_percent(v));
      vis_color ink = isfinite(v) && v > 0.55 ? VIS_OKABE_BLACK : isfinite(v) ? VIS_COLOR_WHITE : VIS_OKABE_BLACK;
      vis_text(ax, s->speed_mm_s[i], y[j], text, VIS_ANCHOR_CENTER, ink);
    }
}

int charts_draw_p_map(const sweep_plan *p, const pcmap_setup *s, const char *path, int formats, char *msg,
                      size_t size) {
  if (!charts_has_p_map(p, s)) return 1; /* not a map */
  size_t cells = s->masses * s->speeds, missing = 0, fewest = SIZE_MAX, n = p->combs[s->fixed].campaign->uncertainty->samples;
  double y[PCMAP_MAX_MASSES], *z[2] = {malloc(cells * sizeof(double)), malloc(cells * sizeof(double))};
  vis_figure *fig = z[0] && z[1] ? vis_figure_create(CHARTS_W, CHARTS_H * 3 / 4) : NULL;
  if (!fig) return free(z[0]), free(z[1]), charts_out_of_memory(msg, size);
  for (size_t j = 0; j < s->masses; j++) {
    y[j] = p->combs[s->free_comb[j]].free_mass;
    for (size_t i = 0; i < s->speeds; i++)
      for (int m = 0; m < 2; m++) {
        z[m][j * s->speeds + i] = pcmap_share(s, m, j, i);
        missing += !isfinite(z[m][j * s->speeds + i]);
        size_t known = s->compared[m][j * s->speeds + i];
        if (known && known < fewest) fewest = known;
      }
  }
  char title[512], setup[400], bar[96];
  map_setup(&p->combs[s->fixed], setup, sizeof setup);
  snprintf(title, sizeof title, "How often the conversion is conservative over %zu samples: %s", n, setup);
  snprintf(bar, sizeof bar, "P(conservative) [-] (share of samples, n = %zu)", n);
  vis_heatmap_options o;
  vis_heatmap_options_default(&o); /* sequential, fixed 0..1: a share, comparable between set-ups */
  o.z_min = 0, o.z_max = 1, o.smooth = 0, o.colorbar = 1, o.colorbar_label = bar;
  vis_figure_set_title(fig, title);
  vis_figure_set_grid(fig, 1, 2);
  static const char *const PANELS[2] = {"with p: cell = % of samples with F_{conv} \xe2\x89\xa5 F_{free}",
                                        "with p_{app}: cell = % of samples with F_{conv} \xe2\x89\xa5 F_{free}"};
  char note[200] = "";
  if (missing) snprintf(note, sizeof note, "grey, \"none\": no sample's conversion known there");
  if (fewest < n) /* a share of fewer samples is coarser: said, the counts are in p_conservative_map.csv */
    snprintf(note + strlen(note), sizeof note - strlen(note), "%ssome cells rest on only %zu of the %zu samples",
             missing ? "\n" : "", fewest, n);
  for (int m = 0; m < 2; m++) {
    vis_axes *ax = map_axes(fig, m, PANELS[m], s->speed_mm_s, s->speeds, y, s->masses, z[m], &o, NULL);
    if (ax) share_labels(ax, s, y, z[m]);
    if (ax && note[0]) vis_note(ax, note);
  }
  free(z[0]);
  free(z[1]);
  return charts_save(fig, path, formats, msg, size);
}
