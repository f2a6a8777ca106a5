/* explorer/report/report.c: report.html of a sweep (plain HTML and CSS, images from charts/, prints to A4). */
#include "explorer/report/report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "explorer/report/charts.h"
#include "explorer/io/outfile.h"
#include "explorer/report/mechanisms.h"
#include "explorer/report/published.h"
#include "explorer/report/study_tables.h"
#include "explorer/store/method.h"
#include "explorer/study/layout.h"
#include "physics/model.h"

/* Writes text with &, <, >, " escaped. */
static void esc(FILE *f, const char *text) {
  for (const char *c = text ? text : ""; *c; c++) {
    if (*c == '&') fputs("&amp;", f);
    else if (*c == '<') fputs("&lt;", f);
    else if (*c == '>') fputs("&gt;", f);
    else if (*c == '"') fputs("&quot;", f);
    else fputc(*c, f);
  }
}

static void head(FILE *f, const char *study) {
  fputs("<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pfmd-explorer: ", f);
  esc(f, study);
  fputs("</title>\n<style>\n"
        "body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1180px;margin:24px auto;color:#111;line-height:1.4}\n"
        "h1{font-size:26px}h2{font-size:21px;border-bottom:2px solid #0072B2;margin-top:34px}h3{font-size:17px}\n"
        "table{border-collapse:collapse;margin:8px 0 14px}td,th{border:1px solid #999;padding:4px 9px}\n"
        "td.n{text-align:right;font-variant-numeric:tabular-nums}th{background:#eef3f8}\n"
        "img{width:100%;height:auto;border:1px solid #ddd;margin:6px 0}a.fig{display:block}\n"
        ".pair{display:flex;gap:10px;flex-wrap:wrap}.pair a.fig{width:calc(50% - 8px)}.note{color:#444;font-size:14px}\n"
        "td.within{color:#006400}td.outside{color:#b00000;font-weight:bold}td.not{color:#666}\n"
        ".caveat{background:#fde3e3;padding:4px 8px}td.extrapolated{background:#fff1c7}td.notconservative{color:#b00000;font-weight:bold;background:#fde3e3}\n"
        "table.params td{font-size:13px;padding:2px 6px}td.label{min-width:150px}td.code{font-family:monospace;font-size:12px;word-break:break-all}\n"
        "table.summary td,table.summary th{font-size:13px;padding:2px 6px}\n"
        /* print: A4, each set-up's table, overview and map at 70 % of the page width (13 cm: tick labels about 5.5 pt);
         * the per-mass charts stay in the HTML, linked */
        "@page{size:A4;margin:12mm}\n"
        "@media print{body{margin:0;max-width:none;font-size:9pt;line-height:1.25}h1{font-size:15pt}"
        "h2{font-size:13pt;margin-top:10pt}h3{font-size:10pt;margin:8pt 0 2pt;break-after:avoid}"
        "table{font-size:7.5pt;margin:2pt 0 4pt;break-inside:avoid}td,th{padding:0 3px}"
        ".screen{display:none}a.fig{width:70%;margin:0 auto;break-inside:avoid}img{border:none;margin:1px 0}"
        "a{color:inherit;text-decoration:none}.note{font-size:7.5pt}"
        "table.summary{break-inside:auto}table.summary td,table.summary th{font-size:6.5pt;padding:0 2px}"
        "table.params td,table.params th{font-size:5.5pt;padding:0 1px}}\n"
        "</style></head><body>\n",
        f);
}

/* A chart as an image linked to its full-size file: charts/NAME.svg when the run drew SVG (sharp at any
 * print size), else the PNG. name ends in ".png"; dir is the report's folder, charts the charts' folder in it. */
static void figure(FILE *f, const char *dir, const char *charts, const char *name, const char *alt, const char *cls) {
  char file[CHARTS_NAME_SIZE], path[1600];
  struct stat info;
  snprintf(file, sizeof file, "%.*s.svg", (int)(strlen(name) > 4 ? strlen(name) - 4 : 0), name);
  snprintf(path, sizeof path, "%s/%s/%s", dir, charts, file);
  const char *use = stat(path, &info) == 0 ? file : name;
  fprintf(f, "<a class=\"fig%s%s\" href=\"%s/%s\"><img src=\"%s/%s\" alt=\"", cls ? " " : "", cls ? cls : "", charts, use,
          charts, use);
  esc(f, alt);
  fputs("\"></a>\n", f);
}

/* One row "<tr><th>NAME</th><td>VALUE</td></tr>", the value escaped, in `cls` when given. */
static void meta_row(FILE *f, const char *name, const char *value, const char *cls) {
  fprintf(f, "<tr><th>%s</th><td%s%s%s>", name, cls ? " class=\"" : "", cls ? cls : "", cls ? "\"" : "");
  esc(f, value && *value ? value : "(not recorded)");
  fputs("</td></tr>\n", f);
}

/* The run's record: where its numbers come from (study, case files, program, command) and when. */
static void metadata(FILE *f, store *db) {
  store_run_row *run = calloc(1, sizeof *run);
  bool found = false;
  if (run) store_last_run(db, run, &found, NULL, 0);
  fputs("<h2>Provenance of this run</h2>\n<table>\n", f);
  if (!found) {
    fputs("<tr><td>no run recorded</td></tr></table>\n", f);
    free(run);
    return;
  }
  char physics[32], threads[32];
  snprintf(physics, sizeof physics, "%d", run->physics_version);
  snprintf(threads, sizeof threads, "%d", run->threads);
  meta_row(f, "study file", run->study_path, NULL);
  meta_row(f, "study file hash", run->study_hash, "code");
  meta_row(f, "cases folder", run->cases_dir, NULL);
  meta_row(f, "cases hash (body_areas, materials, devices, robots)", run->cases_hash, "code");
  meta_row(f, "program version", run->program_version, NULL);
  meta_row(f, "physics version", physics, NULL);
  meta_row(f, "command line", run->command_line, "code");
  meta_row(f, "started (UTC)", run->started_utc, NULL);
  meta_row(f, "finished (UTC)", run->finished_utc, NULL);
  meta_row(f, "status", store_run_status_name(run->status), NULL);
  meta_row(f, "threads", threads, NULL);
  fputs("</table>\n<p class=note>Every number below comes from the parameters in &ldquo;Parameters of every "
        "configuration&rdquo; at the end; results.sqlite holds all of them (table configuration_parameters) and "
        "summary.json lists them.</p>\n", f);
  free(run);
}

/* The study's published accuracy of `method`, or NULL. */
static const cases_published_accuracy *published_accuracy(const cases_study *study, store_method method) {
  const char *name = store_method_name(method);
  for (size_t i = 0; i < study->published.accuracy_count; i++)
    if (strcmp(study->published.accuracy[i].method, name) == 0) return &study->published.accuracy[i];
  return NULL;
}

/* A number cell "%+.1f unit", or a dash for NAN. */
static void number_cell(FILE *f, const char *fmt, double v) {
  if (isnan(v)) fputs("<td class=n>&mdash;</td>", f);
  else {
    fputs("<td class=n>", f);
    fprintf(f, fmt, v);
    fputs("</td>", f);
  }
}

static void summary_row(FILE *f, const char *name, const store_error_summary *e, const cases_published_accuracy *pub,
                        int with_published) {
  fprintf(f, "<tr><th>%s</th>", name);
  number_cell(f, "%+.1f %%", 100 * e->mean_dx_rel);
  number_cell(f, "%+.1f N", e->mean_dx_abs_N);
  number_cell(f, "%.0f %%", 100 * e->share_conservative);
  fprintf(f, "<td class=n>%zu</td>", e->count);
  if (with_published) {
    number_cell(f, "%+.0f %%", pub ? 100 * pub->mean_dx_rel : NAN);
    number_cell(f, "%+.0f N", pub ? pub->mean_dx_abs : NAN);
    number_cell(f, "%.0f %%", pub ? 100 * pub->share_conservative : NAN);
  }
  fputs("</tr>\n", f);
}

static void summary(FILE *f, const cases_study *study, store *db, const char *dir) {
  store_summary s;
  int with_published = study->published.accuracy_count > 0;
  fputs("<h2>Accuracy of the conversion</h2>\n", f);
  if (store_summary_compute(db, NULL, &s, NULL, 0) != STORE_OK || s.conversions == 0) {
    fputs("<p>No conversions stored.</p>\n", f);
    return;
  }
  fputs("<p>Each free scenario's converted peak against the free PFMD simulated at the same speed: "
        "&Delta;x<sub>rel</sub> = F<sub>conv</sub>/F<sub>free</sub> &minus; 1, &Delta;x<sub>abs</sub> = "
        "F<sub>conv</sub> &minus; F<sub>free</sub> (seed Eqs. 6.6, 6.7); &Delta;x &ge; 0 is conservative (the "
        "safe side).",
        f);
  if (with_published) {
    fputs(" Published: ", f);
    esc(f, study->published.source);
    fputs(".", f);
  }
  fputs("</p>\n<table><tr><th></th><th>mean &Delta;x<sub>rel</sub></th><th>mean &Delta;x<sub>abs</sub></th>"
        "<th>conservative</th><th>scenarios</th>", f);
  if (with_published)
    fputs("<th>seed mean &Delta;x<sub>rel</sub></th><th>seed mean &Delta;x<sub>abs</sub></th>"
          "<th>seed conservative</th>", f);
  fputs("</tr>\n", f);
  summary_row(f, "with p", &s.momentum, published_accuracy(study, STORE_METHOD_CONVERTED), with_published);
  summary_row(f, "with p<sub>app</sub>", &s.triangle, published_accuracy(study, STORE_METHOD_CONVERTED_TRIANGLE),
              with_published);
  fputs("</table>\n<p class=note>The histograms correspond to seed Fig. 7 (with p) and Fig. 9 (with "
        "p<sub>app</sub>).</p>\n", f);
  figure(f, dir, "charts", "error_histograms.png", "error histograms", NULL);
}

/* ---- seed vs pfmd-explorer ---- */

/* A value of a row in its table unit: "261 mm/s", "+76 %", "12 N", "yes". */
static void row_value(FILE *f, const published_row *r, double v) {
  const char *unit = published_row_unit(r);
  double d = published_row_display(r, v);
  if (isnan(v)) fputs("&mdash;", f);
  else if (r->kind == PUBLISHED_FASTER) fputs(v == 1 ? "yes" : "no", f);
  else if (r->kind == PUBLISHED_SPEED || r->kind == PUBLISHED_SHARE) fprintf(f, "%.1f %s", d, unit);
  else fprintf(f, "%+.1f %s", d, unit);
}

/* One table row: source, figure, seed, pfmd-explorer, deviation, tolerance, result, remark. */
static void comparison_row(FILE *f, const published_row *r, const char *previous_note) {
  static const char *const verdicts[] = {"not judged", "outside", "within"};
  char label[200];
  const char *dev_unit = r->kind == PUBLISHED_SPEED ? "%" : r->kind == PUBLISHED_MEAN_ABS ? "N" : "pts";
  double scale = r->kind == PUBLISHED_MEAN_ABS ? 1 : 100;
  published_row_label(r, label, sizeof label);
  fputs("<tr><td>", f);
  esc(f, r->study->published.source);
  fputs("</td><td>", f);
  esc(f, label);
  fputs("</td><td class=n>", f);
  row_value(f, r, r->published);
  fputs("</td><td class=n>", f);
  row_value(f, r, r->reproduced);
  if (r->kind == PUBLISHED_GAIN && isfinite(r->speed)) fprintf(f, " (%.1f mm/s)", 1e3 * r->speed);
  if (r->kind == PUBLISHED_FASTER && isfinite(r->speed) && isfinite(r->base_speed))
    fprintf(f, " (%.1f vs %.1f mm/s)", 1e3 * r->speed, 1e3 * r->base_speed);
  fputs("</td>", f);
  if (isnan(r->deviation)) fputs("<td class=n>&mdash;</td>", f);
  else fprintf(f, "<td class=n>%+.1f %s</td>", scale * r->deviation, dev_unit);
  if (isnan(r->tolerance)) fputs("<td class=n>&mdash;</td>", f);
  else fprintf(f, "<td class=n>&plusmn;%g %s</td>", scale * r->tolerance, dev_unit);
  fprintf(f, "<td class=\"%s\">%s</td><td class=note>", verdicts[r->verdict + 1], verdicts[r->verdict + 1]);
  if (r->note != previous_note) esc(f, r->note); /* an entry's several figures share its remark */
  fputs("</td></tr>\n", f);
}

/* One permissible speed of combination k by method m: "341", "1006*" above the speeds studied, "560&dagger;"
 * for a conversion above the free PFMD's speed (not conservative), a dash for none. */
static void speed_cell(FILE *f, store *db, const sweep_plan *p, size_t k, store_method m) {
  store_speed_result r;
  bool found = false;
  if (store_get_speed_result(db, p->speeds_keys[k], m, &r, &found, NULL, 0) != STORE_OK) found = false;
  if (!found || !isfinite(r.speed_mm_s)) {
    fputs("<td title=\"", f);
    esc(f, found ? r.note : "not computed");
    fputs("\">&mdash;</td>", f);
    return;
  }
  int above = r.extrapolated == 1, unsafe = r.conservative == 0;
  fprintf(f, "<td class=\"n%s%s\" title=\"", above ? " extrapolated" : "", unsafe ? " notconservative" : "");
  if (above) fprintf(f, "above the studied speeds (up to %.0f mm/s): found by simulating beyond them (in proportion where the model is linear in speed). ", 1e3 * sweep_plan_top_speed(p, k));
  if (unsafe) fputs("above the free PFMD's permissible speed: the conversion is not conservative here.", f);
  fprintf(f, "\">%.0f%s%s</td>", r.speed_mm_s, above ? "*" : "", unsafe ? "&dagger;" : "");
}

/* The set-up of fixed combination c in words, escaped: "UR10e 3.6 kg, KOLROBOT, sternum (area 8: 25 N/mm + SH70)". */
static void setup_title(FILE *f, const cases_combination *c) {
  esc(f, c->robot->name);
  fprintf(f, " %g kg, ", c->payload->mass);
  esc(f, c->device->name);
  fputs(", ", f);
  esc(f, c->body_area->name);
  fprintf(f, " (area %d: %g N/mm + ", c->body_area->id, c->body_area->pfmd_spring * 1e-3);
  esc(f, scenario_pad(c) ? scenario_pad(c)->name : c->body_area->pfmd_pad);
  fputs(")", f);
  char vary[256];
  scenario_vary_title(c, vary, sizeof vary); /* a `vary:` point: a dimension of the report too */
  if (vary[0]) {
    fputs("; ", f);
    esc(f, vary);
  }
}

/* One PFMD set-up: the table of permissible speeds by free mass and method, the overview, the map and the
 * charts; `charts` is the folder of its PNG files ("charts" or a companion's "NAME/charts"). */
static void setup_section(FILE *f, const sweep_plan *p, store *db, size_t fixed, const char *dir, const char *charts) {
  const cases_combination *c = &p->combs[fixed];
  fputs("<section>\n<h3>", f);
  setup_title(f, c);
  fputs("</h3>\n<table><tr><th>free mass m<sub>H</sub></th>", f);
  for (int m = 0; m < STORE_METHOD_COUNT; m++)
    fprintf(f, "<th>%s [mm/s]</th>", store_method_info_of((store_method)m)->html_title);
  fputs("</tr>\n", f);
  for (size_t k = 0; k < p->comb_count; k++) {
    if (p->fixed_comb[k] != fixed || p->combs[k].free_mass == 0) continue;
    fprintf(f, "<tr><th>%g kg</th>", p->combs[k].free_mass);
    speed_cell(f, db, p, fixed, STORE_METHOD_FIXED);
    for (int m = 1; m < STORE_METHOD_COUNT; m++) speed_cell(f, db, p, k, (store_method)m);
    fputs("</tr>\n", f);
  }
  fputs("</table>\n", f);
  char name[CHARTS_NAME_SIZE];
  size_t frees = charts_free_mass_count(p, fixed);
  charts_overview_name(c, name);
  if (frees > 0) figure(f, dir, charts, name, "force over speed, every free mass", NULL);
  charts_map_name(c, name);
  if (frees > 1) figure(f, dir, charts, name, "conservativeness map", NULL);
  fputs("<p class=\"note screen\">One chart per free mass, with both conversions and every method's permissible "
        "speed (click for the full-size file):</p>\n<div class=\"pair screen\">\n", f);
  for (size_t k = 0; k < p->comb_count; k++)
    if (p->fixed_comb[k] == fixed && p->combs[k].free_mass > 0) {
      charts_force_speed_name(&p->combs[k], name);
      figure(f, dir, charts, name, "force over speed", NULL);
    }
  fputs("</div>\n</section>\n", f);
}

/* The summary first: every set-up's permissible speeds by free mass and method, marks explained. */
static void speeds_summary(FILE *f, const sweep_plan *p, store *db) {
  fputs("<h2 style=\"break-before:avoid\">Summary: permissible speeds [mm/s]</h2>\n<p class=note>Per PFMD set-up and "
        "free mass, the speed at which each method's peak force reaches the body area's transient limit. "
        "<span class=extrapolated>*</span> above the speeds studied (extrapolated); "
        "<span class=notconservative>&dagger;</span> a conversion above the free PFMD's speed (not conservative); "
        "&mdash; none. Details, charts and how each is found: &ldquo;Permissible speeds&rdquo; below.</p>\n"
        "<table class=summary><tr><th>set-up</th><th>m<sub>H</sub></th>", f);
  for (int m = 0; m < STORE_METHOD_COUNT; m++) fprintf(f, "<th>%s</th>", store_method_info_of((store_method)m)->html_title);
  fputs("</tr>\n", f);
  for (size_t fixed = 0; fixed < p->comb_count; fixed++) {
    if (p->combs[fixed].free_mass != 0 || p->combs[fixed].sample) continue; /* samples: the uncertainty table */
    size_t rows = charts_free_mass_count(p, fixed), row = 0;
    for (size_t k = 0; k < p->comb_count; k++) {
      if (p->fixed_comb[k] != fixed || p->combs[k].free_mass == 0) continue;
      fputs("<tr>", f);
      if (row++ == 0) {
        fprintf(f, "<td rowspan=%zu>", rows);
        setup_title(f, &p->combs[fixed]);
        fputs("</td>", f);
      }
      fprintf(f, "<th>%g kg</th>", p->combs[k].free_mass);
      speed_cell(f, db, p, fixed, STORE_METHOD_FIXED);
      for (int m = 1; m < STORE_METHOD_COUNT; m++) speed_cell(f, db, p, k, (store_method)m);
      fputs("</tr>\n", f);
    }
  }
  fputs("</table>\n", f);
}

/* The table "seed vs pfmd-explorer": the study's own published figures and its companions'. */
static void comparison(FILE *f, const cases_study *study, store *db, const char *dir) {
  published_row *rows = NULL;
  size_t n = 0;
  char why[512] = "";
  if (published_compare_all(study, db, dir, &rows, &n, why, sizeof why) != 0) {
    fputs("<h2>Seed vs pfmd-explorer</h2>\n<p>Not compared: ", f);
    esc(f, why);
    fputs("</p>\n", f);
    return;
  }
  if (n == 0) return;
  fputs("<h2>Seed vs pfmd-explorer</h2>\n<p class=note>Each published figure against this run's. Deviation: "
        "relative for speeds, in percentage points (pts) for gains, mean relative errors and shares, in N for "
        "mean absolute errors; judged against the study's tolerance (&mdash;: no result). The model's "
        "parameters, how they were chosen and why some figures are out of reach: "
        "cases/calibration/README.md.</p>\n"
        "<table><tr><th>source</th><th>figure</th><th>seed</th><th>pfmd-explorer</th><th>deviation</th>"
        "<th>tolerance</th><th>result</th><th>remark</th></tr>\n", f);
  for (size_t i = 0; i < n; i++) comparison_row(f, &rows[i], i ? rows[i - 1].note : NULL);
  fputs("</table>\n", f);
  free(rows);
}

/* A companion's set-ups with their charts (under dir/NAME/charts). */
static void companion_section(FILE *f, const cases_study *c, const char *dir) {
  sweep_plan plan = {0};
  char charts[256], why[512];
  fputs("<h2>", f);
  esc(f, c->description ? c->description : c->name);
  fputs("</h2>\n<p class=note>Companion study ", f);
  esc(f, c->name);
  fputs(" (its own results, exports and report in ", f);
  esc(f, c->name);
  fputs("/)", f);
  if (c->published.source) {
    fputs("; compare with ", f);
    esc(f, c->published.source);
  }
  fputs(".</p>\n", f);
  store *db = published_companion_store(dir, c);
  if (!db || sweep_plan_build(c, &plan, why, sizeof why) != 0) {
    fputs("<p>Not run.</p>\n", f);
  } else {
    snprintf(charts, sizeof charts, "%s/charts", c->name);
    for (size_t k = 0; k < plan.comb_count; k++)
      if (plan.combs[k].free_mass == 0) setup_section(f, &plan, db, k, dir, charts);
  }
  sweep_plan_free(&plan);
  store_close(db, NULL, 0);
}

/* In words: how many speeds lie above the studied range, how many conversions are not conservative. */
static void speed_flags(FILE *f, store *db) {
  store_speed_flags flags[STORE_METHOD_COUNT];
  if (store_speed_flags_count(db, flags, NULL, 0) != STORE_OK) return;
  size_t above = 0;
  for (int m = 0; m < STORE_METHOD_COUNT; m++) above += flags[m].extrapolated;
  fprintf(f, "<p><span class=extrapolated>%zu permissible speed%s</span> lie above the speeds studied (*).", above,
          above == 1 ? "" : "s");
  for (int m = 0; m < STORE_METHOD_COUNT; m++) {
    const store_method_info *info = store_method_info_of((store_method)m);
    if (!info->conversion || flags[m].count == 0) continue;
    fprintf(f, " <span class=notconservative>%zu of %zu</span> %s speeds are above the free PFMD's: not "
            "conservative (&dagger;).", flags[m].not_conservative, flags[m].with_speed, info->html_title);
  }
  fputs("</p>\n", f);
}

/* The columns of the parameter table: a parameter's name in the store, its head, the factor to the head's
 * unit (0: a text). */
static const struct {
  const char *name, *head;
  double scale;
} PARAMETER_COLUMNS[] = {
    {"link_mass_kg", "m<sub>L</sub> [kg]", 1},          {"drive_mass_kg", "m<sub>D</sub> [kg]", 1},
    {"joint_stiffness_N_per_m", "c<sub>T</sub> [N/mm]", 1e-3}, {"pad_law", "pad law", 0},
    {"pad_stiffness_N_per_m", "c<sub>D</sub> [N/mm]", 1e-3}, {"pad_damping_N_s_per_m", "d<sub>D</sub> [N s/m]", 1},
    {"spring_stiffness_N_per_m", "c<sub>S</sub> [N/mm]", 1e-3}, {"bumper_mass_kg", "m<sub>B</sub> [kg]", 1},
    {"free_mass_kg", "m<sub>H</sub> [kg]", 1},          {"guide_friction_N", "friction [N]", 1},
    {"drive", "drive", 0},                              {"dt_s", "dt [s]", 1},
    {"onset_fraction", "onset [-]", 1},                 {"trace", "trace", 0}};
#define PARAMETER_COLUMN_COUNT (sizeof PARAMETER_COLUMNS / sizeof PARAMETER_COLUMNS[0])

/* One cell of the parameter table: the parameter `column` of configuration c, or a dash. */
static void parameter_cell(FILE *f, const store_configuration *c, size_t column) {
  for (size_t i = 0; i < c->parameter_count; i++) {
    const store_parameter *q = &c->parameters[i];
    if (strcmp(q->name, PARAMETER_COLUMNS[column].name) != 0) continue;
    if (q->text[0]) {
      fputs("<td>", f);
      esc(f, q->text);
      fputs("</td>", f);
    } else {
      fprintf(f, "<td class=n>%.6g</td>", q->value * PARAMETER_COLUMNS[column].scale);
    }
    return;
  }
  fputs("<td>&mdash;</td>", f);
}

/* The resolved parameters of every configuration of this run, as the store recorded them. */
static void parameters(FILE *f, store *db) {
  store_configuration *list = NULL;
  size_t n = 0;
  fputs("<h2>Parameters of every configuration</h2>\n<p class=note>As this run resolved them from the case files "
        "(cases folder and hash above) and the study, and as the store keeps them with each result: a result is "
        "reused only for exactly these parameters (dt 0: the step chosen from the stiffest mode). The table "
        "shows the main ones; summary.json "
        "(&ldquo;configurations&rdquo;) and the table configuration_parameters of results.sqlite have all.</p>\n",
        f);
  if (store_plan_configurations(db, &list, &n, NULL, 0) != STORE_OK || n == 0) {
    fputs("<p>None recorded.</p>\n", f);
    free(list);
    return;
  }
  fputs("<table class=params><tr><th>configuration</th>", f);
  for (size_t k = 0; k < PARAMETER_COLUMN_COUNT; k++) fprintf(f, "<th>%s</th>", PARAMETER_COLUMNS[k].head);
  fputs("</tr>\n", f);
  for (size_t i = 0; i < n; i++) {
    fputs("<tr><td class=label>", f);
    for (const char *ch = list[i].label; *ch; ch++) { /* "UR10e|3.6 kg|..." as "UR10e, 3.6 kg, ..." */
      char one[2] = {*ch, '\0'};
      esc(f, *ch == '|' ? ", " : one);
    }
    fputs("</td>", f);
    for (size_t k = 0; k < PARAMETER_COLUMN_COUNT; k++) parameter_cell(f, &list[i], k);
    fputs("</tr>\n", f);
  }
  fputs("</table>\n", f);
  free(list);
}

/* Per set-up of an uncertainty study: sample 1's Δx_rel map beside the map of P(conservative) over the
 * samples, where a set-up has both (two free masses or more). */
static void p_maps(FILE *f, const sweep_plan *p, const pcmap_table *t, const char *dir) {
  int first = 1;
  for (size_t k = 0; k < t->count; k++) {
    const pcmap_setup *s = &t->setups[k];
    if (!charts_has_p_map(p, s)) continue;
    if (first)
      fprintf(f, "<h3>Where the conversion is conservative, over the samples</h3>\n<p class=note>Per set-up, left: "
              "&Delta;x<sub>rel</sub> = F<sub>conv</sub>/F<sub>free</sub> &minus; 1 over impact speed and free mass "
              "of sample 1 only (one draw of the tolerances; the nominal values themselves are not simulated in "
              "an uncertainty study). Right: P(conservative) at each speed and free mass, the share of the %zu "
              "samples whose conversion there is conservative (F<sub>conv</sub> &ge; F<sub>free</sub>, as "
              "&Delta;x &ge; 0 above), of those where it is known; a grey cell marked &ldquo;none&rdquo; has no "
              "sample known, not 0. The numbers: p_conservative_map.csv. This compares forces at each speed; the "
              "table above compares permissible speeds, so the two can differ (conservative at the force limit, "
              "not at every speed below it).</p>\n", t->samples);
    first = 0;
    char name[CHARTS_NAME_SIZE];
    fputs("<p><strong>", f);
    setup_title(f, &p->combs[s->fixed]);
    fputs("</strong></p>\n<div class=pair>\n", f);
    charts_map_name(&p->combs[s->fixed], name);
    figure(f, dir, "charts", name, "conservativeness map of sample 1", NULL);
    charts_p_map_name(&p->combs[s->fixed], name);
    figure(f, dir, "charts", name, "P(conservative) over the samples", NULL);
    fputs("</div>\n", f);
  }
}

/* An uncertainty study's tables (study_tables.h); nothing for another study. */
static void uncertainty(FILE *f, const sweep_plan *p, const stables *t, const char *dir) {
  if (!t) return;
  uncrep_html(f, p, &t->uncertainty, esc);
  p_maps(f, p, &t->p_map, dir);
  const sobrep_table *s = &t->sobol;
  if (s->count == 0) return;
  fputs("<h3>What drives the conversion's error: Sobol' indices</h3>\n<p class=note>Per set-up, the share of the "
        "variance of v<sub>conv</sub> / v<sub>free</sub> - 1 over the samples that each uncertain parameter "
        "explains alone (first order S, the dot) and with its interactions (total ST, the bar), per free mass "
        "(sobol.csv, summary.json &ldquo;sobol&rdquo;). Estimates from a finite design: small negative values "
        "and S above ST are sampling noise.</p>\n", f);
  for (size_t k = 0; k < s->count; k++) {
    const cases_combination *c = &p->combs[s->rows[k].comb];
    char name[CHARTS_NAME_SIZE];
    if (k && uncrep_same_setup(&p->combs[s->rows[k - 1].comb], c)) continue; /* one chart per set-up */
    charts_sobol_name(c, name);
    figure(f, dir, "charts", name, "Sobol' indices", NULL);
  }
}

static void body(FILE *f, const sweep_plan *p, store *db, const cases_study *study, const stables *tables,
                 const char *dir) {
  fputs("<h1>pfmd-explorer report: ", f);
  esc(f, study->name);
  fputs("</h1>\n", f);
  speeds_summary(f, p, db);
  speed_flags(f, db);
  const char *caveat = phys_drive_caveat(study->options.drive);
  if (caveat) {
    fputs("<p class=caveat><b>Model caveat</b> &mdash; ", f);
    esc(f, caveat);
    fputs(" (summary.json: model_caveat).</p>\n", f);
  }
  metadata(f, db);
  comparison(f, study, db, dir);
  summary(f, study, db, dir);
  mechanisms_html(f, study, db, esc);
  fputs("<h2>Permissible speeds</h2>\n<p class=note>The speed at which each method's peak force reaches the body "
        "area's transient limit (2 &times; the quasi-static limit of ISO/TS 15066 Table A.2), found by root "
        "finding on simulated forces to 0.5 mm/s and never above the crossing it brackets, the first as the "
        "force grows with the speed; where the model is exactly linear in the speed (passive drive, "
        "Kelvin&ndash;Voigt pads, no guide friction), in proportion from one simulated speed. &mdash;: none (hover for "
        "why); <span class=extrapolated>*</span>: above the study's fastest speed, found by simulating beyond "
        "it or, for a model linear in the speed, in proportion (beyond the charts' data; permissible_speeds.csv: extrapolated = yes); "
        "<span class=notconservative>&dagger;</span>: a converted speed above the free PFMD's, so the "
        "conversion is not conservative there (conservative = no). Annex A uses "
        "Table A.3's spring constant, the free mass as m<sub>H</sub> and m<sub>R</sub> = M/2 + payload. Per "
        "set-up: the fixed PFMD with every free mass (as seed Fig. 2), then one chart per free mass with both "
        "conversions (as seed Figs. 4 and 10).</p>\n",
        f);
  uncertainty(f, p, tables, dir);
  for (size_t c = 0; c < p->comb_count; c++)
    if (p->combs[c].free_mass == 0 && !p->combs[c].sample) setup_section(f, p, db, c, dir, "charts");
  for (size_t i = 0; i < study->companion_count; i++) companion_section(f, &study->companions[i], dir);
  fputs("<h2>Sensitivity of the conversion</h2>\n<p class=note>As seed Fig. 5 (the factor c and its derivatives "
        "over m<sub>H</sub> and m<sub>R</sub>*, one curve per value of the other mass) and Fig. 6 (the derivatives "
        "of m<sub>R</sub>* over v, one curve per p).</p>\n", f);
  figure(f, dir, "charts", "sensitivity_factor.png", "sensitivity of c", NULL);
  figure(f, dir, "charts", "sensitivity_apparent_mass.png", "sensitivity of m_R*", NULL);
  if (!study->uncertainty) parameters(f, db); /* one configuration per sample: results.sqlite has them */
  fputs(
        "<h2>Conventions</h2>\n<ul class=note><li>m<sub>R</sub>* = p / v (seed Eq. 2.2); the seed's Eq. 7.1 prints "
        "v / p, a typo.</li><li>The robots' two-mass parameters and the pad parameters of cases/ are not "
        "published: they are calibrated against the seed's measurements where it gives some, and set by the "
        "same reasoning elsewhere (cases/calibration/README.md; each value's basis in cases/).</li><li>All "
        "results are simulations of the model of design.md &sect;3, not measurements.</li></ul>\n</body></html>\n",
        f);
}

/* What report.html is written from. */
typedef struct {
  const sweep_plan *plan;
  store *db;
  const cases_study *study;
  const stables *tables;
  const char *dir;
} report_input;

/* The page; a failed write shows in the stream's error flag, which outfile_write checks. */
static int write_page(FILE *f, void *data, char *msg, size_t size) {
  (void)msg, (void)size;
  const report_input *in = data;
  head(f, in->study->name);
  body(f, in->plan, in->db, in->study, in->tables, in->dir);
  return 0;
}

int report_write(const sweep_plan *p, store *db, const cases_study *study, const stables *tables, const char *dir,
                 char *msg, size_t size) {
  char path[1200];
  layout_path(dir, LAYOUT_REPORT, path, sizeof path);
  report_input in = {p, db, study, tables, dir};
  return outfile_write(path, write_page, &in, msg, size);
}
