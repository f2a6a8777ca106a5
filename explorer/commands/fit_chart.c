/* explorer/commands/fit_chart.c: the picture of a fit (fit_chart.h). */
#include "explorer/commands/fit_chart.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/fit_gate.h"
#include "explorer/io/outfile.h"
#include "vision/chart.h"

/* The onset and the model's contact (its time offset) as vertical lines of a time trace. */
static void mark_alignment(vis_axes *ax, const fitcmd_item *it, double tau, int labels) {
  char text[96];
  vis_style onset = vis_style_line(VIS_COLOR_GREY, VIS_LINE_DOTTED, NULL);
  snprintf(text, sizeof text, "onset %.2f ms", it->pre.onset * 1e3);
  vis_vline(ax, it->pre.onset * 1e3, labels ? text : NULL, &onset);
  vis_style offset = vis_style_line(VIS_OKABE_REDDISH_PURPLE, VIS_LINE_DASHED, NULL);
  snprintf(text, sizeof text, "offset τ = %.3f ms", tau * 1e3);
  vis_vline(ax, (tau + it->model_onset) * 1e3, labels ? text : NULL, &offset);
}

/* Trace k's two cells: measured and fitted above, the residual below. x and e are scratch (n each). */
static void draw_trace(vis_figure *fig, const fitcmd_args *a, const fitcmd_run *run, size_t k, const double *model,
                       double *x, double *e) {
  const fitcmd_item *it = &a->items[k];
  const fit_trace_stats *q = &run->result.traces[k];
  int time = it->test.kind != FORWARD_COMPRESSION;
  for (size_t i = 0; i < it->data.n; i++) x[i] = it->data.time[i] * 1e3, e[i] = it->data.force[i] - model[i];
  char title[256];
  const char *name = strrchr(it->path, '/') ? strrchr(it->path, '/') + 1 : it->path;
  snprintf(title, sizeof title, "%s %s: R^{2} %.5f, DW %.2f%s", mopt_test_name(it->test.kind), name, q->r_squared,
           q->durbin_watson, fitcmd_trace_poor(run, k) ? ": POOR FIT" : "");
  vis_axes_options o; /* column k: the trace above, its residual below */
  vis_axes_options_default(&o);
  o.col = (int)k;
  o.x_label = time ? "time t [ms]" : "displacement d [mm]";
  o.title = title;
  o.y_label = "force F [N]";
  vis_axes *top = vis_axes_create(fig, &o);
  o.row = 1;
  o.title = "residual: measured − fitted";
  o.y_label = "residual [N]";
  vis_axes *bottom = vis_axes_create(fig, &o);
  if (!top || !bottom) return;
  vis_style measured = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, "measured");
  measured.line_width = 4;
  vis_plot(top, x, it->data.force, it->data.n, &measured);
  vis_style fitted = vis_style_line(VIS_OKABE_VERMILLION, VIS_LINE_DASHED, "fitted model");
  vis_plot(top, x, model, it->data.n, &fitted);
  vis_style res = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, NULL);
  res.line_width = 1.5;
  vis_plot(bottom, x, e, it->data.n, &res);
  char band[96];
  snprintf(band, sizeof band, "±2 noise (%.3g N)", 2 * it->noise);
  vis_style noise = vis_style_line(VIS_COLOR_GREY, VIS_LINE_DASHED, NULL);
  vis_hline(bottom, 2 * it->noise, band, &noise);
  vis_hline(bottom, -2 * it->noise, NULL, &noise);
  if (!time) return;
  double tau = it->offset;
  for (size_t v = 0; v < run->result.count; v++)
    if (run->result.estimates[v].kind == FIT_EST_TIME_OFFSET && run->result.estimates[v].trace_index == (int)k)
      tau = run->result.estimates[v].value;
  mark_alignment(top, it, tau, 1);
  mark_alignment(bottom, it, tau, 0);
}

/* Writes the figure's PNG to path. Returns 0 or 1 with err. */
static int save(vis_figure *fig, const char *path, char *err) {
  unsigned char *png = NULL;
  size_t n = 0;
  char why[CLI_ERR_SIZE - 64];
  if (vis_figure_png(fig, &png, &n, why, sizeof why) != VIS_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "--chart: cannot draw: %s", why);
  int rc = outfile_write_bytes(path, png, n, why, sizeof why);
  vis_free(png);
  return rc ? err_set(err, CLI_ERR_SIZE, 1, "--chart: %s", why) : 0;
}

int fitcmd_write_chart(const fitcmd_args *a, fitcmd_run *run, char *err) {
  size_t count = a->count < FITCMD_CHART_MAX_TRACES ? a->count : FITCMD_CHART_MAX_TRACES, most = 0;
  for (size_t k = 0; k < count; k++) most = a->items[k].data.n > most ? a->items[k].data.n : most;
  vis_figure *fig = vis_figure_create((int)fmax(1600, 900 * (double)count), 1200);
  double *model = malloc(most * sizeof *model), *x = malloc(most * sizeof *x), *e = malloc(most * sizeof *e);
  int rc = 0;
  if (!fig || !model || !x || !e || vis_figure_set_grid(fig, 2, (int)count) != VIS_OK)
    rc = err_set(err, CLI_ERR_SIZE, 1, "--chart: out of memory");
  char title[160], drawn[64] = "";
  if (a->count > count) snprintf(drawn, sizeof drawn, " (the first %zu drawn)", count);
  snprintf(title, sizeof title, "Fit of %zu trace%s: measured against the fitted model%s", a->count,
           a->count == 1 ? "" : "s", drawn);
  if (!rc) vis_figure_set_title(fig, title);
  for (size_t k = 0; !rc && k < count; k++) {
    char why[256];
    if (fit_evaluate_trace(run->problem, k, model, why, sizeof why) != FIT_OK)
      rc = err_set(err, CLI_ERR_SIZE, 1, "--chart: %s", why);
    else draw_trace(fig, a, run, k, model, x, e);
  }
  if (!rc) rc = save(fig, a->chart, err);
  free(model), free(x), free(e);
  vis_figure_free(fig);
  return rc;
}
