/* explorer/report/charts.c: the charts of a sweep, of the conversion's sensitivity and of one trace. */
#include "explorer/report/charts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/io/outfile.h"
#include "explorer/store/method.h"
#include "explorer/study/layout.h"
#include "physics/conversion.h"
#include "vision/chart.h"

#define W 1600
#define H 1000

/* Says "out of memory" in msg; returns -1. */
static int out_of_memory(char *msg, size_t size) { return err_set(msg, size, -1, "out of memory drawing a chart"); }

/* Encodes fig and writes it to path whole or not at all; frees fig. Returns 0 or -1 with msg. */
static int save_png(vis_figure *fig, const char *path, char *msg, size_t size) {
  unsigned char *png = NULL;
  size_t n = 0;
  char why[512] = "";
  vis_status st = vis_figure_png(fig, &png, &n, why, sizeof why);
  vis_figure_free(fig);
  if (st != VIS_OK) return err_set(msg, size, -1, "%s: %s: %s", path, vis_status_text(st), why);
  int rc = outfile_write_bytes(path, png, n, msg, size);
  vis_free(png);
  return rc;
}

/* Longest robot or device name part of a chart file name, and what a changed one keeps before its hash. */
enum { NAME_PART = 47, NAME_KEPT = 38, SETUP_SIZE = 136 };

/* FNV-1a 32 of text (not a security hash): tells apart names that sanitising made equal. */
static unsigned name_hash(const char *text) {
  unsigned h = 2166136261u;
  for (; *text; text++) h = (h ^ (unsigned char)*text) * 16777619u;
  return h;
}

/* A file-name-safe copy of text (charts.h): letters, digits, '.', '-', '_' kept; when another character
 * was replaced by '_' or the text is longer than NAME_PART, cut to NAME_KEPT and "-HASH" added. */
static void safe(const char *text, char out[NAME_PART + 1]) {
  size_t i = 0;
  int changed = 0;
  for (; text[i] && i < NAME_PART; i++) {
    char ch = text[i];
    int ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
             ch == '-' || ch == '_';
    out[i] = ok ? ch : '_';
    changed |= !ok;
  }
  out[i] = '\0';
  size_t at = i < NAME_KEPT ? i : NAME_KEPT;
  if (changed || text[i]) snprintf(out + at, NAME_PART + 1 - at, "-%08x", name_hash(text));
}

static void setup_name(const cases_combination *c, char *out, size_t size) {
  char robot[NAME_PART + 1], device[NAME_PART + 1];
  safe(c->robot->name, robot);
  safe(c->device->name, device);
  snprintf(out, size, "%s_%gkg_%s_area%d", robot, c->payload->mass, device, c->body_area->id);
}

void charts_force_speed_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  char setup[SETUP_SIZE];
  setup_name(c, setup, sizeof setup);
  snprintf(name, CHARTS_NAME_SIZE, "force_speed_%s_free%gkg.png", setup, c->free_mass);
}

void charts_overview_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  char setup[SETUP_SIZE];
  setup_name(c, setup, sizeof setup);
  snprintf(name, CHARTS_NAME_SIZE, "force_speed_%s.png", setup);
}

void charts_map_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  char setup[SETUP_SIZE];
  setup_name(c, setup, sizeof setup);
  snprintf(name, CHARTS_NAME_SIZE, "conservativeness_%s.png", setup);
}

static vis_axes *axes(vis_figure *fig, int row, int col, const char *title, const char *x, const char *y) {
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.row = row;
  o.col = col;
  o.title = title;
  o.x_label = x;
  o.y_label = y;
  return vis_axes_create(fig, &o);
}

/* ---- force over speed per configuration ---- */

/* Permissible speeds [mm/s] of every combination and method, read before drawing in parallel, and
 * whether each lies above the speeds studied (store_speed_result.extrapolated). */
typedef struct {
  double v[STORE_METHOD_COUNT];
  int above[STORE_METHOD_COUNT];
} comb_speeds;

static void read_speeds(const sweep_plan *p, store *db, comb_speeds *out) {
  for (size_t c = 0; c < p->comb_count; c++) {
    for (int m = 0; m < STORE_METHOD_COUNT; m++) {
      bool found = false;
      store_speed_result r;
      if (store_get_speed_result(db, p->speeds_keys[c], (store_method)m, &r, &found, NULL, 0) != STORE_OK) found = false;
      out[c].v[m] = found ? r.speed_mm_s : NAN;
      out[c].above[m] = found && r.extrapolated == 1;
    }
  }
}

/* The speeds [mm/s] and forces of `method` along the points of combination c (NAN where unknown). */
static size_t series(const sweep_plan *p, size_t c, store_method method, double *v, double *f) {
  size_t n = p->point_count[c], first = p->first_point[c];
  for (size_t k = 0; k < n; k++) {
    v[k] = p->points[first + k].speed * 1e3;
    f[k] = sweep_plan_force(p, first + k, method);
  }
  return n;
}

static void plot_series(vis_axes *ax, const sweep_plan *p, size_t c, store_method m, vis_style *s) {
  size_t n = p->point_count[c];
  double *v = malloc(n * sizeof *v), *f = malloc(n * sizeof *f);
  if (v && f) vis_plot(ax, v, f, series(p, c, m, v, f), s);
  free(v);
  free(f);
}

static void speed_lines(vis_axes *ax, const comb_speeds *s, size_t fixed, size_t c) {
  for (int m = 0; m < STORE_METHOD_COUNT; m++) {
    double v = m == STORE_METHOD_FIXED ? (fixed == SWEEP_NONE ? NAN : s[fixed].v[m]) : s[c].v[m];
    if (!isfinite(v)) continue;
    const store_method_info *info = store_method_info_of((store_method)m);
    char text[64];
    snprintf(text, sizeof text, "%s %.0f mm/s", info->chart_label, v);
    vis_style st = vis_style_line(info->color, VIS_LINE_DOTTED, NULL);
    st.line_width = 2.0;
    vis_vline(ax, v, text, &st);
  }
}

/* A figure titled with the set-up of cb and `what`, with one force-over-speed axes in *ax; NULL: no memory. */
static vis_figure *force_speed_figure(const cases_combination *cb, const char *what, vis_axes **ax) {
  char title[320];
  snprintf(title, sizeof title, "%s %g kg, %s, %s (%d: %g N/mm, %s)%s", cb->robot->name, cb->payload->mass,
           cb->device->name, cb->body_area->name, cb->body_area->id, cb->body_area->pfmd_spring * 1e-3,
           cb->body_area->pfmd_pad, what);
  vis_figure *fig = vis_figure_create(W, H);
  if (!fig) return NULL;
  vis_figure_set_title(fig, title);
  *ax = axes(fig, 0, 0, NULL, "impact speed v [mm/s]", "peak force F [N]");
  vis_axes_set_range(*ax, VIS_AXIS_X, 0, NAN);
  vis_axes_set_range(*ax, VIS_AXIS_Y, 0, NAN);
  return fig;
}

/* The body area's transient limit as a line, or a note that it permits no transient contact. Returns 1
 * when there is a limit. */
static int limit_line(vis_axes *ax, const cases_body_area *area) {
  double limit = cases_transient_force_limit(area);
  if (!(limit > 0)) {
    vis_note(ax, "ISO/TS 15066 permits no transient contact\nwith this body area: no permissible speed");
    return 0;
  }
  char text[64];
  snprintf(text, sizeof text, "transient limit %.0f N", limit);
  vis_style lim = vis_style_line(VIS_COLOR_LIMIT, VIS_LINE_SOLID, NULL);
  vis_hline(ax, limit, text, &lim);
  return 1;
}

static int draw_force_speed(const sweep_plan *p, const comb_speeds *speeds, size_t c, const char *path, char *msg,
                            size_t size) {
  const cases_combination *cb = &p->combs[c];
  size_t fixed = p->fixed_comb[c];
  char what[64], free_label[64];
  vis_axes *ax = NULL;
  snprintf(what, sizeof what, ", m_{H} = %g kg", cb->free_mass);
  vis_figure *fig = force_speed_figure(cb, what, &ax);
  if (!fig) return out_of_memory(msg, size);
  vis_style s = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "converted with p (seed Eq. 2.1)");
  plot_series(ax, p, c, STORE_METHOD_CONVERTED, &s);
  s = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_DASHED, "converted with p_{app} (Eq. 6.8)");
  plot_series(ax, p, c, STORE_METHOD_CONVERTED_TRIANGLE, &s);
  if (fixed != SWEEP_NONE) {
    s = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed PFMD (simulated)");
    plot_series(ax, p, fixed, STORE_METHOD_FIXED, &s);
  }
  snprintf(free_label, sizeof free_label, "free PFMD, m_{H} = %g kg (simulated)", cb->free_mass);
  s = vis_style_markers(VIS_COLOR_FREE, VIS_MARKER_SQUARE, free_label);
  plot_series(ax, p, c, STORE_METHOD_FREE, &s);
  limit_line(ax, cb->body_area);
  speed_lines(ax, speeds, fixed, c);
  return save_png(fig, path, msg, size);
}

/* ---- error histograms over the study (seed Figs. 7, 9) ---- */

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

static void histogram(vis_figure *fig, int row, int col, const char *title, const char *unit, const double *x,
                      size_t n, const double *edges, size_t edge_count, vis_color color) {
  char label[64], note[160];
  snprintf(label, sizeof label, "error %s (conversion - free)", unit);
  vis_axes *ax = axes(fig, row, col, title, label, "scenarios");
  double mean = 0;
  size_t safe_side = 0;
  for (size_t i = 0; i < n; i++) mean += x[i] / n, safe_side += x[i] >= 0;
  vis_histogram_bins bins = {edges, edge_count, 0};
  vis_style s = vis_style_line(color, VIS_LINE_SOLID, NULL);
  s.fill_alpha = 0.45;
  vis_histogram(ax, x, n, &bins, &s);
  vis_style zero = vis_style_line(VIS_COLOR_LIMIT, VIS_LINE_SOLID, NULL);
  vis_vline(ax, 0, "exact", &zero);
  vis_style m = vis_style_line(VIS_OKABE_BLACK, VIS_LINE_DASHED, NULL);
  char text[48];
  snprintf(text, sizeof text, "mean %+.1f", mean);
  vis_vline(ax, mean, text, &m);
  snprintf(note, sizeof note, "mean %+.2f %s\n%.0f %% conservative (right of 0)\n%zu scenarios", mean,
           strcmp(unit, "[%]") == 0 ? "%" : "N", n ? 100.0 * safe_side / n : 0.0, n);
  vis_note(ax, note);
}

/* Shared bin edges for the p and p_app histograms of one quantity. */
static size_t shared_edges(const double *a, const double *b, size_t n, double *edges, size_t max) {
  double *both = malloc((2 * n + 1) * sizeof *both);
  size_t count = 0;
  if (!both) return 0;
  memcpy(both, a, n * sizeof *a);
  memcpy(both + n, b, n * sizeof *b);
  if (vis_histogram_auto_edges(both, 2 * n, edges, max, &count) != VIS_OK) count = 0;
  free(both);
  return count;
}

static int draw_histograms(const sweep_plan *p, const char *path, char *msg, size_t size) {
  error_lists e = {0};
  vis_figure *fig = collect_errors(p, &e) == 0 ? vis_figure_create(W, H) : NULL;
  if (!fig) {
    free_errors(&e);
    return out_of_memory(msg, size);
  }
  vis_figure_set_title(fig, "Errors of the conversion against the free PFMD, all scenarios (seed Figs. 7, 9)");
  vis_figure_set_grid(fig, 2, 2);
  double rel_edges[256], abs_edges[256];
  size_t nr = shared_edges(e.rel_p, e.rel_t, e.n, rel_edges, 256), na = shared_edges(e.abs_p, e.abs_t, e.n, abs_edges, 256);
  histogram(fig, 0, 0, "relative, with p", "[%]", e.rel_p, e.n, rel_edges, nr, VIS_COLOR_CONVERTED);
  histogram(fig, 0, 1, "absolute, with p", "[N]", e.abs_p, e.n, abs_edges, na, VIS_COLOR_CONVERTED);
  histogram(fig, 1, 0, "relative, with p_{app}", "[%]", e.rel_t, e.n, rel_edges, nr, VIS_COLOR_CONVERTED_TRIANGLE);
  histogram(fig, 1, 1, "absolute, with p_{app}", "[N]", e.abs_t, e.n, abs_edges, na, VIS_COLOR_CONVERTED_TRIANGLE);
  free_errors(&e);
  return save_png(fig, path, msg, size);
}

/* The free combinations of fixed combination f, by increasing free mass (at most 64); returns their number. */
static size_t free_of(const sweep_plan *p, size_t f, size_t *out) {
  size_t n = 0;
  for (size_t c = 0; c < p->comb_count && n < 64; c++)
    if (c != f && p->fixed_comb[c] == f && p->combs[c].free_mass > 0) {
      size_t k = n++;
      while (k > 0 && p->combs[out[k - 1]].free_mass > p->combs[c].free_mass) out[k] = out[k - 1], k--;
      out[k] = c;
    }
  return n;
}

size_t charts_free_mass_count(const sweep_plan *p, size_t fixed) {
  size_t frees[64];
  return free_of(p, fixed, frees);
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
static void overview_note(const comb_speeds *s, size_t f, const size_t *frees, size_t nf, const sweep_plan *p,
                          char *out, size_t size) {
  double base = s[f].v[STORE_METHOD_FIXED], top = sweep_plan_top_speed(p, f) * 1e3;
  char a[24], b[24];
  int above = 0;
  size_t used = (size_t)snprintf(out, size, "permissible speeds: fixed %s mm/s",
                                 speed_text(base, s[f].above[STORE_METHOD_FIXED], a, &above));
  for (size_t j = 0; j < nf && used < size; j++) {
    const comb_speeds *q = &s[frees[j]];
    used += (size_t)snprintf(out + used, size - used, "\n%g kg: free %s (%+.0f %%), conv. p %s (%+.0f %%)",
                             p->combs[frees[j]].free_mass,
                             speed_text(q->v[STORE_METHOD_FREE], q->above[STORE_METHOD_FREE], a, &above),
                             100 * (q->v[STORE_METHOD_FREE] / base - 1),
                             speed_text(q->v[STORE_METHOD_CONVERTED], q->above[STORE_METHOD_CONVERTED], b, &above),
                             100 * (q->v[STORE_METHOD_CONVERTED] / base - 1));
  }
  if (above && used < size)
    snprintf(out + used, size - used, "\n* above the studied %.0f mm/s (simulated there, not plotted)", top);
}

static int draw_overview(const sweep_plan *p, const comb_speeds *speeds, size_t f, const char *path, char *msg,
                         size_t size) {
  static const vis_marker markers[] = {VIS_MARKER_SQUARE, VIS_MARKER_DIAMOND, VIS_MARKER_TRIANGLE_UP,
                                       VIS_MARKER_TRIANGLE_DOWN, VIS_MARKER_CROSS, VIS_MARKER_PLUS};
  size_t frees[64], nf = free_of(p, f, frees);
  char label[96], note[1024];
  vis_axes *ax = NULL;
  vis_figure *fig = force_speed_figure(&p->combs[f], ": fixed and every free mass", &ax);
  if (!fig) return out_of_memory(msg, size);
  vis_style s = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, "fixed PFMD (simulated)");
  s.marker = VIS_MARKER_CIRCLE;
  plot_series(ax, p, f, STORE_METHOD_FIXED, &s);
  for (size_t j = 0; j < nf; j++) {
    vis_color color = vis_palette((int)j + 1);
    snprintf(label, sizeof label, "free PFMD %g kg (simulated)", p->combs[frees[j]].free_mass);
    s = vis_style_line(color, VIS_LINE_SOLID, label);
    s.marker = markers[j % (sizeof markers / sizeof markers[0])];
    plot_series(ax, p, frees[j], STORE_METHOD_FREE, &s);
    snprintf(label, sizeof label, "converted with p, %g kg (Eq. 2.1)", p->combs[frees[j]].free_mass);
    s = vis_style_line(color, VIS_LINE_DASHED, label);
    plot_series(ax, p, frees[j], STORE_METHOD_CONVERTED, &s);
  }
  if (limit_line(ax, p->combs[f].body_area)) {
    overview_note(speeds, f, frees, nf, p, note, sizeof note);
    vis_note(ax, note);
  }
  return save_png(fig, path, msg, size);
}

/* ---- conservativeness map per set-up: dx_rel over speed x free mass, from the simulations ---- */

static void map_axes(vis_figure *fig, int col, const char *title, const double *x, size_t nx, const double *y,
                     size_t ny, const double *z) {
  vis_axes *ax = axes(fig, 0, col, title, "impact speed v [mm/s]", "free mass m_{H} [kg]");
  vis_heatmap_options o;
  vis_heatmap_options_default(&o);
  o.colormap = VIS_COLORMAP_DIVERGING;
  o.center = 0;
  o.colorbar = 1;
  o.colorbar_label = "\xce\x94x_{rel} [%]  (> 0 conservative)";
  vis_heatmap(ax, x, nx, y, ny, z, &o);
  double zero = 0;
  vis_style s = vis_style_line(VIS_OKABE_BLACK, VIS_LINE_SOLID, NULL);
  vis_contour(ax, x, nx, y, ny, z, &zero, 1, &s, 1);
}

/* 1 when fixed combination f has a map: two free masses or more, 2 to 256 speeds. */
static int has_map(const sweep_plan *p, size_t f) {
  return charts_free_mass_count(p, f) >= 2 && p->point_count[f] >= 2 && p->point_count[f] <= 256;
}

static int draw_map(const sweep_plan *p, size_t f, const char *path, char *msg, size_t size) {
  size_t frees[64], nf = free_of(p, f, frees), nx = p->point_count[f];
  if (!has_map(p, f)) return 1; /* not a map */
  double x[256], y[64], *zp = malloc(nx * nf * sizeof *zp), *zt = malloc(nx * nf * sizeof *zt);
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
  char title[256];
  snprintf(title, sizeof title, "Where the conversion is conservative: %s %g kg, %s, %s (area %d)", c->robot->name,
           c->payload->mass, c->device->name, c->body_area->name, c->body_area->id);
  vis_figure *fig = vis_figure_create(W, H * 3 / 4);
  int rc = -1;
  if (fig) {
    vis_figure_set_title(fig, title);
    vis_figure_set_grid(fig, 1, 2);
    map_axes(fig, 0, "with p", x, nx, y, nf, zp);
    map_axes(fig, 1, "with p_{app}", x, nx, y, nf, zt);
    rc = save_png(fig, path, msg, size);
  } else {
    out_of_memory(msg, size);
  }
  free(zp);
  free(zt);
  return rc;
}

/* ---- all charts of a sweep ---- */

typedef struct {
  size_t comb;
  int kind; /* 0 force-speed, 1 map, 2 histograms, 3 overview of a set-up */
} chart_task;

/* The file name of task t into name. */
static void task_name(const sweep_plan *p, const chart_task *t, char name[CHARTS_NAME_SIZE]) {
  if (t->kind == 0) charts_force_speed_name(&p->combs[t->comb], name);
  else if (t->kind == 1) charts_map_name(&p->combs[t->comb], name);
  else if (t->kind == 3) charts_overview_name(&p->combs[t->comb], name);
  else snprintf(name, CHARTS_NAME_SIZE, "error_histograms.png");
}

static int draw_task(const sweep_plan *p, const comb_speeds *speeds, const char *dir, const chart_task *t, char *msg,
                     size_t size) {
  char name[CHARTS_NAME_SIZE], path[1400];
  task_name(p, t, name);
  layout_chart_path(dir, name, path, sizeof path);
  if (t->kind == 0) return draw_force_speed(p, speeds, t->comb, path, msg, size);
  if (t->kind == 1) return draw_map(p, t->comb, path, msg, size);
  if (t->kind == 3) return draw_overview(p, speeds, t->comb, path, msg, size);
  return draw_histograms(p, path, msg, size);
}

/* The charts of a plan: per free combination its force-speed chart, per fixed one its map (when it has
 * one) and its overview (when it has a free mass), and the histograms. tasks: NULL to count only. */
static size_t list_chart_tasks(const sweep_plan *p, chart_task *tasks) {
  size_t n = 0;
  for (size_t c = 0; c < p->comb_count; c++) {
    int fixed = p->combs[c].free_mass == 0;
    if (!fixed || has_map(p, c)) {
      if (tasks) tasks[n] = (chart_task){c, fixed ? 1 : 0};
      n++;
    }
    if (fixed && charts_free_mass_count(p, c) > 0) {
      if (tasks) tasks[n] = (chart_task){c, 3};
      n++;
    }
  }
  if (tasks) tasks[n] = (chart_task){0, 2};
  return n + 1;
}

size_t charts_sweep_count(const sweep_plan *p) { return list_chart_tasks(p, NULL); }

/* A chart file name and the task it belongs to, to find two tasks with one name. */
typedef struct {
  char name[CHARTS_NAME_SIZE];
  size_t task;
} named_task;

static int by_name(const void *a, const void *b) {
  return strcmp(((const named_task *)a)->name, ((const named_task *)b)->name);
}

/* "UR10e 10.2 kg, PRMS?, area 8, free 15 kg": the configuration of a task, for messages. */
static void describe(const cases_combination *c, char *out, size_t size) {
  snprintf(out, size, "%s %g kg, %s, area %d, %s %g kg", c->robot->name, c->payload->mass, c->device->name,
           c->body_area->id, c->free_mass > 0 ? "free" : "fixed", c->free_mass);
}

/* Refuses two tasks whose charts would have one file name (one set-up's chart would replace the other's).
 * Returns 0, or -1 with msg. */
static int check_names(const sweep_plan *p, const chart_task *tasks, size_t n, char *msg, size_t size) {
  named_task *names = malloc((n + 1) * sizeof *names);
  if (!names) return out_of_memory(msg, size);
  for (size_t k = 0; k < n; k++) {
    task_name(p, &tasks[k], names[k].name);
    names[k].task = k;
  }
  qsort(names, n, sizeof *names, by_name);
  int rc = 0;
  for (size_t k = 1; k < n && rc == 0; k++) {
    if (strcmp(names[k - 1].name, names[k].name) != 0) continue;
    char a[320], b[320];
    describe(&p->combs[tasks[names[k - 1].task].comb], a, sizeof a);
    describe(&p->combs[tasks[names[k].task].comb], b, sizeof b);
    rc = err_set(msg, size, -1, "the charts of %s and of %s would both be charts/%s; rename a robot or device so "
                 "their names differ", a, b, names[k].name);
  }
  free(names);
  return rc;
}

void charts_sweep_options_default(charts_sweep_options *o) {
  *o = (charts_sweep_options){.threads = 1, .stop = NULL, .on_chart = NULL, .context = NULL};
}

/* Draws tasks[0..n) on o->threads threads, each started only while no stop is asked; counts the charts
 * written into *count. Returns 0, or -1 with msg. */
static int draw_tasks(const sweep_plan *p, const comb_speeds *speeds, const char *dir, const chart_task *tasks,
                      size_t n, const charts_sweep_options *o, size_t *count, char *msg, size_t size) {
  int failed = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(o->threads > 0 ? o->threads : 1)
  for (long k = 0; k < (long)n; k++) {
    char why[512] = "";
    int rc = failed || (o->stop && *o->stop) ? 1 : draw_task(p, speeds, dir, &tasks[k], why, sizeof why);
#pragma omp critical(charts)
    {
      if (rc < 0 && !failed) failed = 1, err_set(msg, size, -1, "%s", why);
      *count += rc == 0;
      if (o->on_chart) o->on_chart(o->context);
    }
  }
  return failed ? -1 : 0;
}

int charts_write_sweep(const sweep_plan *p, store *db, const char *dir, const charts_sweep_options *o,
                       size_t *written, char *msg, size_t size) {
  comb_speeds *speeds = malloc((p->comb_count + 1) * sizeof *speeds);
  chart_task *tasks = malloc((2 * p->comb_count + 1) * sizeof *tasks);
  int rc = -1;
  size_t count = 0;
  if (!speeds || !tasks) {
    out_of_memory(msg, size);
  } else {
    size_t n = list_chart_tasks(p, tasks);
    rc = check_names(p, tasks, n, msg, size);
    if (rc == 0) read_speeds(p, db, speeds);
    if (rc == 0) rc = draw_tasks(p, speeds, dir, tasks, n, o, &count, msg, size);
  }
  free(speeds);
  free(tasks);
  if (written) *written = count;
  return rc;
}

/* ---- sensitivity maps of the formula (seed Figs. 5, 6) ---- */

enum { GRID = 61 };

static void linspace(double a, double b, double *out) {
  for (int i = 0; i < GRID; i++) out[i] = a + (b - a) * i / (GRID - 1);
}

/* A heat map of z over the grid with contour lines. With `log_abs`, z is shown as log10|z| and the
 * contours sit at whole decades, so the maps stay readable where a derivative grows without bound. */
static void sensitivity_axes(vis_figure *fig, int col, const char *title, const char *x_label, const char *y_label,
                             const double *x, const double *y, double *z, const char *bar, int log_abs) {
  double lo = INFINITY, hi = -INFINITY, levels[16];
  size_t nl = 0;
  for (int i = 0; i < GRID * GRID; i++) {
    if (log_abs) z[i] = log10(fabs(z[i]));
    lo = fmin(lo, z[i]), hi = fmax(hi, z[i]);
  }
  if (log_abs) {
    for (double d = ceil(lo); d <= hi && nl < 16; d += 1) levels[nl++] = d;
  } else {
    static const double factor_levels[] = {0.3, 0.5, 0.7, 0.8, 0.9, 0.95};
    for (size_t k = 0; k < 6; k++)
      if (factor_levels[k] > lo && factor_levels[k] < hi) levels[nl++] = factor_levels[k];
  }
  vis_axes *ax = axes(fig, 0, col, title, x_label, y_label);
  vis_heatmap_options o;
  vis_heatmap_options_default(&o);
  o.colorbar = 1;
  o.colorbar_label = bar;
  vis_heatmap(ax, x, GRID, y, GRID, z, &o);
  vis_style s = vis_style_line(VIS_COLOR_WHITE, VIS_LINE_SOLID, NULL);
  s.line_width = 1.5;
  vis_contour(ax, x, GRID, y, GRID, z, levels, nl, &s, 1);
}

static int draw_factor_maps(const char *path, const double m_h[2], const double m_r[2], char *msg, size_t size) {
  double x[GRID], y[GRID], c[GRID * GRID], dh[GRID * GRID], dr[GRID * GRID];
  linspace(m_h[0], m_h[1], x);
  linspace(m_r[0], m_r[1], y);
  for (int j = 0; j < GRID; j++)
    for (int i = 0; i < GRID; i++) {
      phys_conversion cv; /* v = 1 m/s, p = m_R* v: the factor and Eq. 6.2 only depend on the masses */
      phys_convert(1, y[j], y[j], 1, x[i], NULL, &cv, NULL, 0);
      c[j * GRID + i] = cv.factor, dh[j * GRID + i] = cv.dc_dhuman_mass, dr[j * GRID + i] = cv.dc_dapparent_mass;
    }
  vis_figure *fig = vis_figure_create(W * 3 / 2, H * 2 / 3);
  if (!fig) return out_of_memory(msg, size);
  vis_figure_set_title(fig, "Sensitivity of the conversion factor c = \xe2\x88\x9a(m_{H} / (m_{H} + m_{R}*)) (seed Eqs. 6.1, 6.2, Fig. 5)");
  vis_figure_set_grid(fig, 1, 3);
  sensitivity_axes(fig, 0, "factor c", "m_{H} [kg]", "m_{R}* [kg]", x, y, c, "c [-]", 0);
  sensitivity_axes(fig, 1, "\xe2\x88\x82" "c / \xe2\x88\x82m_{H} (> 0)", "m_{H} [kg]", "m_{R}* [kg]", x, y, dh,
                   "log_{10} of the value in 1/kg", 1);
  sensitivity_axes(fig, 2, "\xe2\x88\x82" "c / \xe2\x88\x82m_{R}* (< 0)", "m_{H} [kg]", "m_{R}* [kg]", x, y, dr,
                   "log_{10} of |value| in 1/kg", 1);
  return save_png(fig, path, msg, size);
}

static int draw_mass_maps(const char *path, const double v[2], const double p[2], char *msg, size_t size) {
  double x[GRID], y[GRID], dv[GRID * GRID], dp[GRID * GRID];
  linspace(v[0] * 1e3, v[1] * 1e3, x);
  linspace(p[0], p[1], y);
  for (int j = 0; j < GRID; j++)
    for (int i = 0; i < GRID; i++) {
      phys_conversion cv;
      phys_convert(1, y[j], y[j], x[i] * 1e-3, 1, NULL, &cv, NULL, 0);
      dv[j * GRID + i] = cv.dmass_dspeed * 1e-3, dp[j * GRID + i] = cv.dmass_dmomentum;
    }
  vis_figure *fig = vis_figure_create(W, H * 2 / 3);
  if (!fig) return out_of_memory(msg, size);
  vis_figure_set_title(fig, "Sensitivity of the apparent robot mass m_{R}* = p / v (seed Eq. 6.4, Fig. 6)");
  vis_figure_set_grid(fig, 1, 2);
  sensitivity_axes(fig, 0, "\xe2\x88\x82m_{R}* / \xe2\x88\x82v = -p / v^{2} (< 0)", "speed v [mm/s]",
                   "momentum p [N s]", x, y, dv, "log_{10} of |value| in kg per mm/s", 1);
  sensitivity_axes(fig, 1, "\xe2\x88\x82m_{R}* / \xe2\x88\x82p = 1 / v", "speed v [mm/s]", "momentum p [N s]", x, y,
                   dp, "log_{10} of the value in kg per N s", 1);
  return save_png(fig, path, msg, size);
}

int charts_write_sensitivity(const char *dir, const double m_h[2], const double m_r[2], const double v[2],
                             const double p[2], char *msg, size_t size) {
  char path[1200];
  snprintf(path, sizeof path, "%s/sensitivity_factor.png", dir);
  if (draw_factor_maps(path, m_h, m_r, msg, size) != 0) return -1;
  snprintf(path, sizeof path, "%s/sensitivity_apparent_mass.png", dir);
  return draw_mass_maps(path, v, p, msg, size);
}

/* ---- one trace (seed Fig. 8) ---- */

int charts_write_trace(const char *path, const char *title, const phys_trace *tr, const phys_trace_features *f,
                       char *msg, size_t size) {
  double *t = malloc((tr->n + 2) * sizeof *t), *force = malloc((tr->n + 2) * sizeof *force);
  vis_figure *fig = vis_figure_create(W, H);
  if (!t || !force || !fig) {
    free(t);
    free(force);
    vis_figure_free(fig);
    return out_of_memory(msg, size);
  }
  vis_figure_set_title(fig, title);
  vis_axes *ax = axes(fig, 0, 0, NULL, "time t [ms]", "load-cell force F [N]");
  size_t m = 0; /* the rise from t0 to t_max, for the shaded area p */
  for (size_t i = 0; i < tr->n; i++) {
    t[i] = tr->time[i] * 1e3;
    force[i] = tr->force[i];
  }
  vis_style s = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, "force F(t)");
  vis_plot(ax, t, force, tr->n, &s);
  double *rt = malloc((tr->n + 2) * sizeof *rt), *rf = malloc((tr->n + 2) * sizeof *rf);
  if (rt && rf) {
    rt[m] = f->contact_start * 1e3, rf[m++] = phys_trace_at(tr, f->contact_start);
    for (size_t i = 0; i < tr->n; i++)
      if (tr->time[i] > f->contact_start && tr->time[i] < f->peak_time) rt[m] = t[i], rf[m++] = force[i];
    rt[m] = f->peak_time * 1e3, rf[m++] = f->peak_force;
    char label[96];
    snprintf(label, sizeof label, "p = area from t_{0} to t_{max} = %.3f N s (Eq. 2.2)", f->momentum);
    vis_style area = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, label);
    area.line_width = 0;
    area.fill_alpha = 0.35;
    vis_fill(ax, rt, rf, m, 0.0, &area);
    double tx[3] = {f->contact_start * 1e3, f->peak_time * 1e3, f->peak_time * 1e3}, ty[3] = {0, f->peak_force, 0};
    snprintf(label, sizeof label, "triangle p_{app} = %.3f N s (Eq. 6.8)", f->momentum_triangle);
    vis_style tri = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_DASHED, label);
    vis_polygon(ax, tx, ty, 3, 1, &tri);
  }
  char text[64];
  vis_style vl = vis_style_line(VIS_COLOR_GREY, VIS_LINE_DOTTED, NULL);
  snprintf(text, sizeof text, "t_{0} = %.2f ms", f->contact_start * 1e3);
  vis_vline(ax, f->contact_start * 1e3, text, &vl);
  snprintf(text, sizeof text, "t_{max} = %.2f ms, F = %.1f N", f->peak_time * 1e3, f->peak_force);
  vis_vline(ax, f->peak_time * 1e3, text, &vl);
  free(t), free(force), free(rt), free(rf);
  return save_png(fig, path, msg, size);
}
