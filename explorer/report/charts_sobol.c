/* explorer/report/charts_sobol.c: the bar chart of a set-up's Sobol' indices (charts.h, sobol_report.h): per
 * conversion (p, p_app) one panel, per uncertain parameter a group of bars, one per free mass - the bar the
 * total index ST_i, the dot on it the first-order index S_i - so a reader sees which tolerance decides
 * whether the conversion stays conservative. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/error.h"
#include "explorer/report/charts_draw.h"
#include "explorer/report/sobol_report.h"
#include "explorer/report/uncertainty_report.h"
#include "explorer/study/layout.h"
#include "explorer/study/model_params.h"

/* The bars of one conversion's rows (rows[k], k < n: one free mass each) in panel col. */
static void panel(vis_figure *fig, int col, const sweep_plan *p, const sobrep_table *t, const sobrep_row *const *rows,
                  size_t n, const double range[2], const char *title) {
  vis_axes *ax = charts_axes(fig, 0, col, title, "uncertain parameter", "Sobol' index [-]");
  size_t d = t->design->count;
  vis_axes_set_range(ax, VIS_AXIS_X, -0.6, (double)d - 0.4);
  char names[CASES_MAX_UNCERTAIN][48];
  const char *labels[CASES_MAX_UNCERTAIN];
  double at[CASES_MAX_UNCERTAIN];
  for (size_t i = 0; i < d; i++) { /* the categories: one tick per parameter, under its group of bars */
    mopt_study_name((mopt_id)t->design->parameters[i].parameter, names[i], sizeof names[i]);
    labels[i] = names[i], at[i] = (double)i;
  }
  vis_axes_set_ticks(ax, VIS_AXIS_X, at, labels, d);
  vis_axes_set_range(ax, VIS_AXIS_Y, range[0], range[1]);
  vis_axes_set_legend(ax, VIS_LEGEND_BELOW);
  double width = 0.8 / (double)(n ? n : 1);
  for (size_t k = 0; k < n; k++) {
    char label[64];
    snprintf(label, sizeof label, "m_{H} %g kg: total ST (bar), first order S (dot)", p->combs[rows[k]->comb].free_mass);
    vis_style bar = vis_style_line(charts_mass_color(k), VIS_LINE_SOLID, label);
    bar.fill_alpha = 0.55;
    vis_style dot = vis_style_markers(VIS_OKABE_BLACK, VIS_MARKER_CIRCLE, NULL);
    for (size_t i = 0; i < d; i++) {
      double x0 = (double)i - 0.4 + width * (double)k, x[2] = {x0 + 0.05 * width, x0 + 0.95 * width};
      double total = rows[k]->total[i], first = rows[k]->first[i]; /* as sobol.csv has them, noise and all */
      double y[2] = {total, total}, xm = x0 + 0.5 * width;
      if (isfinite(rows[k]->total[i])) vis_fill(ax, x, y, 2, 0, &bar);
      if (isfinite(rows[k]->first[i])) vis_plot(ax, &xm, &first, 1, &dot);
      bar.label = NULL; /* one legend entry per free mass */
    }
  }
  char note[160];
  snprintf(note, sizeof note, "%zu x (%zu + 2) samples; S above ST: sampling noise", t->design->samples, d);
  vis_note(ax, note);
}

/* The chart of the set-up of group rows[0] (its free masses' rows of both conversions). */
static int draw_setup(const sweep_plan *p, const sobrep_table *t, size_t first_row, const char *dir, int formats,
                      char *msg, size_t size) {
  const sobrep_row *by_method[2][64];
  size_t n[2] = {0, 0};
  const cases_combination *setup = &p->combs[t->rows[first_row].comb];
  for (size_t k = first_row; k < t->count; k++) {
    const cases_combination *c = &p->combs[t->rows[k].comb];
    if (!uncrep_same_setup(c, setup)) break;
    int m = t->rows[k].method == STORE_METHOD_CONVERTED ? 0 : 1;
    if (n[m] == 64) return err_set(msg, size, -1, "a Sobol' chart of more than 64 free masses: too many bars");
    by_method[m][n[m]++] = &t->rows[k];
  }
  double range[2] = {0, 1}; /* one scale for both panels, wide enough for every estimate (none clipped) */
  for (int m = 0; m < 2; m++)
    for (size_t k = 0; k < n[m]; k++)
      for (size_t i = 0; i < t->design->count; i++) {
        const double v[2] = {by_method[m][k]->first[i], by_method[m][k]->total[i]};
        for (int j = 0; j < 2; j++)
          if (isfinite(v[j])) range[0] = fmin(range[0], v[j]), range[1] = fmax(range[1], v[j]);
      }
  double pad = 0.06 * (range[1] - range[0]); /* a dot at either end stays inside the frame */
  range[0] -= range[0] < 0 ? pad : 0, range[1] += pad;
  char title[600], vary[256], name[CHARTS_NAME_SIZE], path[2400];
  scenario_vary_title(setup, vary, sizeof vary);
  snprintf(title, sizeof title, "%s %g kg, %s, %s (area %d)%s%s: what drives the conversion's error", setup->robot->name,
           setup->payload->mass, setup->device->name, setup->body_area->name, setup->body_area->id,
           vary[0] ? "; " : "", vary);
  vis_figure *fig = vis_figure_create(CHARTS_W, CHARTS_H * 3 / 4);
  if (!fig) return charts_out_of_memory(msg, size);
  vis_figure_set_title(fig, title);
  vis_figure_set_grid(fig, 1, 2);
  panel(fig, 0, p, t, by_method[0], n[0], range, "converted with p (Eq. 2.1)");
  panel(fig, 1, p, t, by_method[1], n[1], range, "converted with the triangle p_{app}");
  charts_sobol_name(setup, name);
  layout_chart_path(dir, name, path, sizeof path);
  return charts_save(fig, path, formats, msg, size);
}

int charts_write_sobol(const sweep_plan *p, const sobrep_table *t, const char *dir, int formats, size_t *written,
                       char *msg, size_t size) {
  if (written) *written = 0;
  int rc = 0;
  for (size_t k = 0; rc == 0 && t && k < t->count; k++) {
    const cases_combination *c = &p->combs[t->rows[k].comb], *prev = k ? &p->combs[t->rows[k - 1].comb] : NULL;
    if (prev && uncrep_same_setup(prev, c)) continue; /* one chart per set-up, from its first row */
    rc = draw_setup(p, t, k, dir, formats, msg, size);
    if (rc == 0 && written) (*written)++;
  }
  return rc;
}
