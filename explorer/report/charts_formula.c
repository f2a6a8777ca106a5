/* explorer/report/charts_formula.c: the charts of the formula rather than of a sweep: the sensitivity of the
 * conversion drawn as the seed draws it (Figs. 5, 6: one curve per value of the other input), and one impact
 * trace (Fig. 8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/report/charts_draw.h"
#include "physics/conversion.h"

enum { POINTS = 121, MAX_CURVES = 6 };

static void linspace(double a, double b, double *out) {
  for (int i = 0; i < POINTS; i++) out[i] = a + (b - a) * i / (POINTS - 1);
}

/* Up to MAX_CURVES round values spread over [lo, hi] (the ends included, rounded to 2 significant digits). */
static int curve_values(double lo, double hi, double *out) {
  int n = 0;
  for (int k = 0; k < MAX_CURVES; k++) {
    double v = lo * pow(hi / lo, (double)k / (MAX_CURVES - 1)); /* geometric: the curves spread evenly */
    double scale = pow(10, floor(log10(v)) - 1);
    v = round(v / scale) * scale;
    if (n == 0 || v > out[n - 1]) out[n++] = v;
  }
  return n;
}

/* What one curve of a panel shows: y(x; value) */
typedef double (*curve_fn)(double x, double value);

static double factor_of(double m_h, double m_r) {
  phys_conversion cv; /* v = 1 m/s, p = m_R* v: the factor and Eq. 6.2 depend on the masses only */
  phys_convert(1, m_r, m_r, 1, m_h, NULL, &cv, NULL, 0);
  return cv.factor;
}
static double dc_dmh(double m_h, double m_r) {
  phys_conversion cv;
  phys_convert(1, m_r, m_r, 1, m_h, NULL, &cv, NULL, 0);
  return cv.dc_dhuman_mass;
}
static double dc_dmr(double m_r, double m_h) {
  phys_conversion cv;
  phys_convert(1, m_r, m_r, 1, m_h, NULL, &cv, NULL, 0);
  return cv.dc_dapparent_mass;
}
static double dmr_dv(double v_mm_s, double p) {
  phys_conversion cv;
  phys_convert(1, p, p, v_mm_s * 1e-3, 1, NULL, &cv, NULL, 0);
  return cv.dmass_dspeed * 1e-3; /* per mm/s */
}
static double dmr_dp(double v_mm_s, double p) {
  phys_conversion cv;
  phys_convert(1, p, p, v_mm_s * 1e-3, 1, NULL, &cv, NULL, 0);
  return cv.dmass_dmomentum;
}

/* A panel of curves y = fn(x, value) over x in [x_lo, x_hi], one per value (legend "name = value unit"). */
static void curves(vis_figure *fig, int col, const char *title, const char *x_label, const char *y_label,
                   const double x_range[2], curve_fn fn, const char *name, const double *values, int nv, int log_y) {
  static const vis_line_style dash[] = {VIS_LINE_SOLID, VIS_LINE_DASHED, VIS_LINE_DASH_DOT, VIS_LINE_DOTTED};
  vis_axes *ax = charts_axes(fig, 0, col, title, x_label, y_label);
  if (log_y) vis_axes_set_scale(ax, VIS_AXIS_Y, VIS_SCALE_LOG);
  vis_axes_set_legend(ax, VIS_LEGEND_BELOW);
  double x[POINTS], y[POINTS];
  linspace(x_range[0], x_range[1], x);
  for (int k = 0; k < nv; k++) {
    for (int i = 0; i < POINTS; i++) y[i] = log_y ? fabs(fn(x[i], values[k])) : fn(x[i], values[k]);
    char label[64];
    snprintf(label, sizeof label, "%s = %g", name, values[k]);
    vis_style s = vis_style_line(vis_palette(k), dash[k % 4], label);
    vis_plot(ax, x, y, POINTS, &s);
  }
}

static int draw_factor(const char *path, const double m_h[2], const double m_r[2], int formats, char *msg, size_t size) {
  double mr_values[MAX_CURVES], mh_values[MAX_CURVES];
  int nr = curve_values(m_r[0], m_r[1], mr_values), nh = curve_values(m_h[0], m_h[1], mh_values);
  vis_figure *fig = vis_figure_create(CHARTS_W * 3 / 2, CHARTS_H * 3 / 4);
  if (!fig) return charts_out_of_memory(msg, size);
  vis_figure_set_title(fig, "Sensitivity of the conversion factor c = \xe2\x88\x9a(m_{H} / (m_{H} + m_{R}*)) "
                            "(seed Eqs. 6.1, 6.2, Fig. 5)");
  vis_figure_set_grid(fig, 1, 3);
  curves(fig, 0, "factor c", "m_{H} [kg]", "c [-]", m_h, factor_of, "m_{R}* [kg]", mr_values, nr, 0);
  curves(fig, 1, "\xe2\x88\x82" "c / \xe2\x88\x82m_{H} (> 0)", "m_{H} [kg]", "\xe2\x88\x82" "c / \xe2\x88\x82m_{H} [1/kg]",
         m_h, dc_dmh, "m_{R}* [kg]", mr_values, nr, 1);
  curves(fig, 2, "|\xe2\x88\x82" "c / \xe2\x88\x82m_{R}*| (\xe2\x88\x82" "c / \xe2\x88\x82m_{R}* < 0)", "m_{R}* [kg]",
         "|\xe2\x88\x82" "c / \xe2\x88\x82m_{R}*| [1/kg]", m_r, dc_dmr, "m_{H} [kg]", mh_values, nh, 1);
  return charts_save(fig, path, formats, msg, size);
}

static int draw_mass(const char *path, const double v[2], const double p[2], int formats, char *msg, size_t size) {
  double p_values[MAX_CURVES], one = 1, v_mm_s[2] = {v[0] * 1e3, v[1] * 1e3};
  int np = curve_values(p[0], p[1], p_values);
  vis_figure *fig = vis_figure_create(CHARTS_W, CHARTS_H * 3 / 4);
  if (!fig) return charts_out_of_memory(msg, size);
  vis_figure_set_title(fig, "Sensitivity of the apparent robot mass m_{R}* = p / v (seed Eq. 6.4, Fig. 6)");
  vis_figure_set_grid(fig, 1, 2);
  curves(fig, 0, "|\xe2\x88\x82m_{R}* / \xe2\x88\x82v| = p / v^{2}", "speed v [mm/s]",
         "|\xe2\x88\x82m_{R}* / \xe2\x88\x82v| [kg per mm/s]", v_mm_s, dmr_dv, "p [N s]", p_values, np, 1);
  curves(fig, 1, "\xe2\x88\x82m_{R}* / \xe2\x88\x82p = 1 / v (any p)", "speed v [mm/s]",
         "\xe2\x88\x82m_{R}* / \xe2\x88\x82p [kg per N s]", v_mm_s, dmr_dp, "p [N s]", &one, 1, 1);
  return charts_save(fig, path, formats, msg, size);
}

int charts_write_sensitivity(const char *dir, const double m_h[2], const double m_r[2], const double v[2],
                             const double p[2], int formats, char *msg, size_t size) {
  char path[1200];
  snprintf(path, sizeof path, "%s/sensitivity_factor.png", dir);
  if (draw_factor(path, m_h, m_r, formats, msg, size) != 0) return -1;
  snprintf(path, sizeof path, "%s/sensitivity_apparent_mass.png", dir);
  return draw_mass(path, v, p, formats, msg, size);
}

/* ---- one trace (seed Fig. 8) ---- */

int charts_write_trace(const char *path, const char *title, const phys_trace *tr, const phys_trace_features *f,
                       char *msg, size_t size) {
  int format = charts_path_format(path);
  if (!format) return err_set(msg, size, -1, "%s: a chart's name must end in .png or .svg", path ? path : "(none)");
  double *t = malloc((tr->n + 2) * sizeof *t), *force = malloc((tr->n + 2) * sizeof *force);
  vis_figure *fig = vis_figure_create(CHARTS_W, CHARTS_H);
  if (!t || !force || !fig) {
    free(t);
    free(force);
    vis_figure_free(fig);
    return charts_out_of_memory(msg, size);
  }
  vis_figure_set_title(fig, title);
  vis_axes *ax = charts_axes(fig, 0, 0, NULL, "time t [ms]", "load-cell force F [N]");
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
  return charts_save(fig, path, format | CHARTS_TRACE, msg, size);
}
