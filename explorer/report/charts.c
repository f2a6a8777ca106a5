/* explorer/report/charts.c: chart file names, the saving of a chart as PNG and/or SVG, and the loop that
 * draws every chart of a sweep (the charts: charts_force.c, charts_errors.c, charts_formula.c). */
#include "explorer/report/charts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "base/error.h"
#include "explorer/io/outfile.h"
#include "explorer/report/charts_draw.h"
#include "explorer/study/layout.h"

int charts_out_of_memory(char *msg, size_t size) { return err_set(msg, size, -1, "out of memory drawing a chart"); }

/* path with its ".png" replaced by ext (".svg"); 0, or -1 when it does not end in ".png" or is too long. */
static int with_extension(const char *path, const char *ext, char *out, size_t size) {
  size_t n = strlen(path);
  if (n < 4 || strcmp(path + n - 4, ".png") != 0 || n + 1 > size) return -1;
  snprintf(out, size, "%.*s%s", (int)(n - 4), path, ext);
  return 0;
}

int charts_path_format(const char *path) {
  size_t n = path ? strlen(path) : 0;
  if (n < 4) return 0;
  if (strcasecmp(path + n - 4, ".png") == 0) return CHARTS_PNG;
  return strcasecmp(path + n - 4, ".svg") == 0 ? CHARTS_SVG : 0;
}

int charts_save(vis_figure *fig, const char *path, int formats, char *msg, size_t size) {
  unsigned char *png = NULL, *svg = NULL;
  size_t png_n = 0, svg_n = 0;
  char why[512] = "", svg_path[1400];
  int want_png = formats & CHARTS_PNG, want_svg = (formats & CHARTS_SVG) != 0;
  int named_png = with_extension(path, ".svg", svg_path, sizeof svg_path) == 0; /* else no SVG beside it */
  if ((formats & CHARTS_TRACE) && !want_png) named_png = snprintf(svg_path, sizeof svg_path, "%s", path) > 0;
  if (want_svg && !named_png) {
    vis_figure_free(fig);
    return err_set(msg, size, -1, "%s: a chart's name must end in .png", path);
  }
  vis_status st = vis_figure_draw(fig, want_png ? &png : NULL, want_png ? &png_n : NULL, want_svg ? &svg : NULL,
                                  want_svg ? &svg_n : NULL, why, sizeof why);
  vis_figure_free(fig);
  if (st != VIS_OK) return err_set(msg, size, -1, "%s: %s: %s", path, vis_status_text(st), why);
  int rc = want_png ? outfile_write_bytes_regenerable(path, png, png_n, msg, size) : 0;
  if (rc == 0 && want_svg) rc = outfile_write_bytes_regenerable(svg_path, svg, svg_n, msg, size);
  /* a format not drawn now must not show an earlier run's chart under this name (report.html prefers SVG) */
  if (rc == 0 && !(formats & CHARTS_TRACE) && !want_svg && named_png) remove(svg_path);
  if (rc == 0 && !(formats & CHARTS_TRACE) && !want_png) remove(path);
  vis_free(png);
  vis_free(svg);
  return rc;
}

int charts_format_parse(const char *text, int *formats) {
  static const struct {
    const char *name;
    int formats;
  } known[] = {{"png", CHARTS_PNG}, {"svg", CHARTS_SVG}, {"both", CHARTS_PNG | CHARTS_SVG}};
  for (size_t k = 0; k < sizeof known / sizeof known[0]; k++)
    if (text && strcmp(text, known[k].name) == 0) {
      *formats = known[k].formats;
      return 0;
    }
  return -1;
}

/* Longest robot or device name part of a chart file name, and what a changed one keeps before its hash. */
enum { NAME_PART = 47, NAME_KEPT = 38, SETUP_SIZE = 136, VARY_PART = 60, VARY_KEPT = 51 };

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
  char vary[256];
  scenario_vary_text(c, 1, vary, sizeof vary); /* a `vary:` point: "_pad_stiffness_N_per_m300000" */
  if (strlen(vary) > VARY_PART) snprintf(vary + VARY_KEPT, sizeof vary - VARY_KEPT, "-%08x", name_hash(vary));
  snprintf(out, size, "%s_%gkg_%s_area%d%s", robot, c->payload->mass, device, c->body_area->id, vary);
}

/* "PREFIX_SETUP[SUFFIX].png": a chart file of c's set-up. */
static void setup_file(const char *prefix, const cases_combination *c, const char *suffix,
                       char name[CHARTS_NAME_SIZE]) {
  char setup[SETUP_SIZE];
  setup_name(c, setup, sizeof setup);
  snprintf(name, CHARTS_NAME_SIZE, "%s_%s%s.png", prefix, setup, suffix);
}

void charts_force_speed_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  char free_mass[32];
  snprintf(free_mass, sizeof free_mass, "_free%gkg", c->free_mass);
  setup_file("force_speed", c, free_mass, name);
}

void charts_overview_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  setup_file("force_speed", c, "", name);
}

void charts_map_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  setup_file("conservativeness", c, "", name);
}

void charts_p_map_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  setup_file("p_conservative", c, "", name);
}

void charts_sobol_name(const cases_combination *c, char name[CHARTS_NAME_SIZE]) {
  setup_file("sobol", c, "", name);
}

vis_axes *charts_axes(vis_figure *fig, int row, int col, const char *title, const char *x, const char *y) {
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.row = row;
  o.col = col;
  o.title = title;
  o.x_label = x;
  o.y_label = y;
  return vis_axes_create(fig, &o);
}

size_t charts_free_mass_count(const sweep_plan *p, size_t fixed) {
  size_t frees[SWEEP_PLAN_MAX_FREE];
  return sweep_plan_free_of(p, fixed, frees);
}


/* The permissible speeds of every combination, read before drawing in parallel. */
static void read_speeds(const sweep_plan *p, store *db, charts_speeds *out) {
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

/* ---- all charts of a sweep ---- */

typedef struct {
  size_t comb;
  int kind; /* 0 force-speed, 1 map, 2 histograms, 3 overview of a set-up, 4 P(conservative) map */
} chart_task;

/* The file name of task t into name. */
static void task_name(const sweep_plan *p, const chart_task *t, char name[CHARTS_NAME_SIZE]) {
  if (t->kind == 0) charts_force_speed_name(&p->combs[t->comb], name);
  else if (t->kind == 1) charts_map_name(&p->combs[t->comb], name);
  else if (t->kind == 3) charts_overview_name(&p->combs[t->comb], name);
  else if (t->kind == 4) charts_p_map_name(&p->combs[t->comb], name);
  else snprintf(name, CHARTS_NAME_SIZE, "error_histograms.png");
}

static int draw_task(const sweep_plan *p, const charts_speeds *speeds, const char *dir, const chart_task *t,
                     const charts_sweep_options *o, char *msg, size_t size) {
  int formats = o->formats;
  char name[CHARTS_NAME_SIZE], path[1400];
  task_name(p, t, name);
  layout_chart_path(dir, name, path, sizeof path);
  if (t->kind == 0) return charts_draw_force_speed(p, speeds, t->comb, path, formats, msg, size);
  if (t->kind == 1) return charts_draw_map(p, t->comb, path, formats, msg, size);
  if (t->kind == 3) return charts_draw_overview(p, speeds, t->comb, path, formats, msg, size);
  if (t->kind == 4) return charts_draw_p_map(p, pcmap_find(o->p_map, t->comb), path, formats, msg, size);
  return charts_draw_histograms(p, path, formats, msg, size);
}

/* The charts of a plan: per free combination its force-speed chart, per fixed one its map (when it has
 * one) and its overview (when it has a free mass), and the histograms; of Monte Carlo samples only sample
 * 1's map, with the set-up's P(conservative) map beside it (when the options have the maps). tasks: NULL to
 * count only. */
static size_t list_chart_tasks(const sweep_plan *p, const charts_sweep_options *o, chart_task *tasks) {
  size_t n = 0;
  for (size_t c = 0; c < p->comb_count; c++) {
    if (p->combs[c].sample) { /* uncertainty.csv, p_conservative_map.csv and the report's tables say the rest */
      if (p->combs[c].sample != 1 || p->combs[c].free_mass != 0 || !charts_has_p_map(p, pcmap_find(o->p_map, c)))
        continue;
      if (tasks) tasks[n] = (chart_task){c, 1}, tasks[n + 1] = (chart_task){c, 4};
      n += 2;
      continue;
    }
    int fixed = p->combs[c].free_mass == 0;
    if (!fixed || charts_has_map(p, c)) {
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

size_t charts_sweep_count(const sweep_plan *p, const charts_sweep_options *o) { return list_chart_tasks(p, o, NULL); }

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
  char vary[256];
  scenario_vary_title(c, vary, sizeof vary);
  snprintf(out, size, "%s %g kg, %s, area %d, %s %g kg%s%s", c->robot->name, c->payload->mass, c->device->name,
           c->body_area->id, c->free_mass > 0 ? "free" : "fixed", c->free_mass, vary[0] ? ", " : "", vary);
}

/* Refuses two tasks whose charts would have one file name (one set-up's chart would replace the other's).
 * Returns 0, or -1 with msg. */
static int check_names(const sweep_plan *p, const chart_task *tasks, size_t n, char *msg, size_t size) {
  named_task *names = malloc((n + 1) * sizeof *names);
  if (!names) return charts_out_of_memory(msg, size);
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
  *o = (charts_sweep_options){.threads = 1, .formats = CHARTS_SVG, .stop = NULL, .on_chart = NULL,
                              .context = NULL, .p_map = NULL};
}

/* Draws tasks[0..n) on o->threads threads, each started only while no stop is asked; counts the charts
 * written into *count. Returns 0, or -1 with msg. */
static int draw_tasks(const sweep_plan *p, const charts_speeds *speeds, const char *dir, const chart_task *tasks,
                      size_t n, const charts_sweep_options *o, size_t *count, char *msg, size_t size) {
  int failed = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(o->threads > 0 ? o->threads : 1)
  for (long k = 0; k < (long)n; k++) {
    char why[512] = "";
    int rc = failed || (o->stop && *o->stop) ? 1 : draw_task(p, speeds, dir, &tasks[k], o, why, sizeof why);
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
  charts_speeds *speeds = malloc((p->comb_count + 1) * sizeof *speeds);
  chart_task *tasks = malloc((2 * p->comb_count + 1) * sizeof *tasks);
  int rc = -1;
  size_t count = 0;
  if (!speeds || !tasks) {
    charts_out_of_memory(msg, size);
  } else {
    size_t n = list_chart_tasks(p, o, tasks);
    rc = check_names(p, tasks, n, msg, size);
    if (rc == 0) read_speeds(p, db, speeds);
    if (rc == 0) rc = draw_tasks(p, speeds, dir, tasks, n, o, &count, msg, size);
  }
  free(speeds);
  free(tasks);
  if (written) *written = count;
  return rc;
}

