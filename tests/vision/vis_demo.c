/* tests/vision/vis_demo.c: writes sample charts as PNG files into the folder given on the command line,
 * for people to look at: a force-speed chart, an impact trace, error histograms, a conservativeness map, a
 * sensitivity map with log axes, and a chart whose data are all bad ("no data").
 *
 *   vis_demo OUTDIR
 *
 * The numbers are illustrative (shaped like the seed's Figs. 2, 5, 7, 8), not results of the model.
 * File writing is here, in the demo; vision/ itself only returns PNG bytes.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "vision/chart.h"

static const char *out_dir;
static int failures;

/* Writes the figure's PNG to OUTDIR/name (through a temporary name and a rename). */
static void save(vis_figure *fig, const char *name) {
  unsigned char *png = NULL;
  size_t size = 0;
  char msg[512];
  vis_status st = vis_figure_png(fig, &png, &size, msg, sizeof msg);
  if (st != VIS_OK) {
    fprintf(stderr, "%s: %s: %s\n", name, vis_status_text(st), msg);
    failures++;
    return;
  }
  if (msg[0]) printf("%s: warnings: %s\n", name, msg);
  char path[1024], tmp[1100];
  snprintf(path, sizeof path, "%s/%s", out_dir, name);
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *f = fopen(tmp, "wb");
  if (!f || fwrite(png, 1, size, f) != size || fclose(f) != 0 || rename(tmp, path) != 0) {
    fprintf(stderr, "%s: cannot write: %s\n", path, strerror(errno));
    failures++;
  } else {
    printf("wrote %s (%zu bytes)\n", path, size);
  }
  vis_free(png);
}

static void check(vis_status st, const char *what, vis_figure *fig) {
  if (st != VIS_OK) {
    fprintf(stderr, "%s: %s: %s\n", what, vis_status_text(st), vis_figure_message(fig));
    failures++;
  }
}

/* Deterministic pseudo-random numbers (no global state of libc). */
static unsigned long long rng_state = 0x9E3779B97F4A7C15ull;
static double uniform01(void) {
  rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
  return ((rng_state >> 11) + 0.5) / 9007199254740992.0;
}
static double gaussian(void) {
  return sqrt(-2.0 * log(uniform01())) * cos(2.0 * 3.14159265358979323846 * uniform01());
}

/* 1. Force over speed: fixed and free results as markers, conversions as lines, the limit and the
 *    permissible speeds (seed Fig. 2: back of the hand, limit 280 N, fixed 261 mm/s). */
static void force_speed(void) {
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_figure_set_title(fig, "UR10e, payload 66 %, back of the hand (75 N/mm, SH70)");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "robot speed v [mm/s]";
  o.y_label = "peak force F [N]";
  o.x_min = 0.0;
  o.y_min = 0.0;
  vis_axes *ax = vis_axes_create(fig, &o);

  enum { N = 7 };
  double v[N], fixed[N], free7[N], free18[N];
  const double k_fixed = 280.0 / 261.0; /* N per mm/s */
  const double c7 = 0.396, c18 = 0.5686;
  for (int i = 0; i < N; i++) {
    v[i] = 50.0 + 100.0 * i;
    fixed[i] = k_fixed * v[i] * (1.0 + 0.015 * sin(3.0 * i));
    free7[i] = c7 * k_fixed * v[i] * (1.0 + 0.02 * cos(2.0 * i));
    free18[i] = c18 * k_fixed * v[i] * (1.0 + 0.02 * sin(1.3 * i));
  }
  double line_v[2] = {0.0, 700.0};
  double conv18[2] = {0.0, 0.575 * k_fixed * 700.0}, tri18[2] = {0.0, 0.584 * k_fixed * 700.0};
  double conv7[2] = {0.0, 0.401 * k_fixed * 700.0}, tri7[2] = {0.0, 0.41 * k_fixed * 700.0};
  double iso[2] = {0.0, 280.0 / 300.0 * 700.0};

  /* the uncertainty band of the conversion with p (seed Eq. 6.3), +-6 % here */
  double band_lo[2] = {0.0, 0.94 * conv18[1]}, band_hi[2] = {0.0, 1.06 * conv18[1]};
  vis_style band = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "band of p: Δc from Δm_{H}, Δv, Δp");
  band.line_width = 0.0;
  band.fill_alpha = 0.15;
  check(vis_fill_between(ax, line_v, band_lo, band_hi, 2, &band), "band", fig);
  vis_style s = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "converted with p, m_{H} = 18 kg");
  check(vis_plot(ax, line_v, conv18, 2, &s), "conv18", fig);
  s = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_DASHED, "converted with p, m_{H} = 7 kg");
  check(vis_plot(ax, line_v, conv7, 2, &s), "conv7", fig);
  s = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_SOLID, "converted with p_{app}, m_{H} = 18 kg");
  check(vis_plot(ax, line_v, tri18, 2, &s), "tri18", fig);
  s = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_DASHED, "converted with p_{app}, m_{H} = 7 kg");
  check(vis_plot(ax, line_v, tri7, 2, &s), "tri7", fig);
  s = vis_style_line(VIS_COLOR_ISO, VIS_LINE_DASH_DOT, "ISO/TS 15066 Annex A");
  check(vis_plot(ax, line_v, iso, 2, &s), "iso", fig);

  s = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_CIRCLE, "fixed PFMD (simulated)");
  s.line_width = 2.0;
  check(vis_plot(ax, v, fixed, N, &s), "fixed", fig);
  /* the spread of repeated free measurements: +-4 % */
  double lo18[N], hi18[N];
  for (int i = 0; i < N; i++) {
    lo18[i] = 0.96 * free18[i];
    hi18[i] = 1.04 * free18[i];
  }
  s = vis_style_markers(VIS_COLOR_FREE, VIS_MARKER_SQUARE, "free PFMD, m_{H} = 18 kg (±4 %)");
  s.line_width = 2.0;
  check(vis_errorbars(ax, v, free18, lo18, hi18, N, &s), "free18", fig);
  s = vis_style_markers(VIS_COLOR_FREE, VIS_MARKER_TRIANGLE_UP, "free PFMD, m_{H} = 7 kg");
  s.marker_filled = 0;
  check(vis_plot(ax, v, free7, N, &s), "free7", fig);

  vis_style lim = vis_style_line(VIS_COLOR_LIMIT, VIS_LINE_SOLID, NULL);
  check(vis_hline(ax, 280.0, "transient limit F_{max} = 280 N", &lim), "limit", fig);
  vis_style vl = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_DOTTED, NULL);
  vl.line_width = 2.0;
  check(vis_vline(ax, 261.0, "v_{fixed} = 261 mm/s", &vl), "vfixed", fig);
  vl.color = VIS_COLOR_CONVERTED;
  check(vis_vline(ax, 454.0, "v_{p} = 454 mm/s", &vl), "vp", fig);
  vl.color = VIS_COLOR_CONVERTED_TRIANGLE;
  check(vis_vline(ax, 447.0, "v_{p,app} = 447 mm/s", &vl), "vpapp", fig);
  vl.color = VIS_COLOR_FREE;
  check(vis_vline(ax, 459.0, "v_{free} = 459 mm/s (18 kg)", &vl), "vfree", fig);
  vl.color = VIS_COLOR_ISO;
  check(vis_vline(ax, 300.0, "v_{ISO} = 300 mm/s", &vl), "viso", fig);
  save(fig, "force_speed.png");
  vis_figure_free(fig);
}

/* 2. One impact trace: force over time, t0 and tmax, the area p shaded and the triangle p_app (Fig. 8). */
static void trace(void) {
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_figure_set_title(fig, "Fixed PFMD trace, sternum (25 N/mm, SH70), v = 300 mm/s");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "time t [ms]";
  o.y_label = "force F_{I} [N]";
  o.y_min = 0.0;
  vis_axes *ax = vis_axes_create(fig, &o);
  enum { N = 1201 };
  static double t[N], f[N];
  const double t0 = 12.0, tmax = 31.0, peak = 262.0, t_end = 68.0;
  for (int i = 0; i < N; i++) {
    t[i] = 0.1 * i - 10.0 + 10.0;
    double tt = t[i];
    if (tt < t0 || tt > t_end) f[i] = 0.0;
    else if (tt <= tmax) f[i] = peak * sin(0.5 * 3.14159265358979323846 * (tt - t0) / (tmax - t0));
    else f[i] = peak * cos(0.5 * 3.14159265358979323846 * (tt - tmax) / (t_end - tmax));
    f[i] *= 1.0 + 0.004 * sin(0.11 * i);
    if (f[i] < 0) f[i] = 0;
  }
  /* the area p: from t0 to tmax */
  int i0 = (int)lround(t0 / 0.1), i1 = (int)lround(tmax / 0.1);
  vis_style area = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "p = 3.35 N s (integral t_{0}...t_{max})");
  area.line_width = 0.0;
  area.fill_alpha = 0.35;
  check(vis_fill(ax, t + i0, f + i0, (size_t)(i1 - i0 + 1), 0.0, &area), "area", fig);
  double tri_t[3] = {t0, tmax, tmax}, tri_f[3] = {0.0, peak, 0.0};
  vis_style tri = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_SOLID, "p_{app} = 2.49 N s (triangle)");
  tri.line_width = 2.5;
  tri.fill_alpha = 0.0;
  check(vis_polygon(ax, tri_t, tri_f, 3, 1, &tri), "triangle", fig);
  vis_style line = vis_style_line(VIS_COLOR_FIXED, VIS_LINE_SOLID, "load-cell force F_{I}(t)");
  check(vis_plot(ax, t, f, N, &line), "trace", fig);
  vis_style vl = vis_style_line(VIS_COLOR_GREY, VIS_LINE_DOTTED, NULL);
  vl.line_width = 2.0;
  check(vis_vline(ax, t0, "t_{0} = 12.0 ms", &vl), "t0", fig);
  check(vis_vline(ax, tmax, "t_{max} = 31.0 ms", &vl), "tmax", fig);
  vis_style pk = vis_style_markers(VIS_COLOR_FIXED, VIS_MARKER_DIAMOND, NULL);
  double pt[1] = {tmax}, pf[1] = {peak};
  check(vis_plot(ax, pt, pf, 1, &pk), "peak", fig);
  check(vis_text(ax, tmax + 6.0, peak, "peak F = 262 N at t_{max}", VIS_ANCHOR_LEFT, 0x1E1E1Eu), "peak text", fig);
  save(fig, "trace.png");
  vis_figure_free(fig);
}

/* 3. Error histograms of the conversion against free results (Figs. 7, 9): relative and absolute. */
static void histograms(void) {
  enum { N = 1000 };
  static double rel_p[N], rel_app[N], abs_p[N], abs_app[N];
  for (int i = 0; i < N; i++) {
    double g = gaussian();
    rel_p[i] = 13.0 + 11.0 * g;
    rel_app[i] = rel_p[i] + 2.0 + 1.5 * gaussian();
    abs_p[i] = 12.0 + 10.0 * g;
    abs_app[i] = abs_p[i] + 1.0 + 1.2 * gaussian();
  }
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_figure_set_title(fig, "Error of the conversion against the free PFMD, 1000 impacts");
  vis_figure_set_grid(fig, 1, 2);
  for (int panel = 0; panel < 2; panel++) {
    vis_axes_options o;
    vis_axes_options_default(&o);
    o.col = panel;
    o.x_label = panel ? "Δx_{abs} = F_{conv} - F_{meas} [N]" : "Δx_{rel} = F_{conv} / F_{meas} - 1 [%]";
    o.y_label = "impacts";
    o.title = panel ? "absolute error" : "relative error";
    vis_axes *ax = vis_axes_create(fig, &o);
    const double *a = panel ? abs_p : rel_p, *b = panel ? abs_app : rel_app;
    /* both histograms on the same bins */
    static double both[2 * N], edges[202];
    memcpy(both, a, sizeof rel_p);
    memcpy(both + N, b, sizeof rel_p);
    size_t ne = 0;
    check(vis_histogram_auto_edges(both, 2 * N, edges, 202, &ne), "edges", fig);
    vis_histogram_bins bins = {edges, ne, 0};
    vis_style sp = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_SOLID, "with p");
    sp.line_width = 2.0;
    sp.fill_alpha = 0.25;
    check(vis_histogram(ax, a, N, &bins, &sp), "hist p", fig);
    vis_style sa = vis_style_line(VIS_COLOR_CONVERTED_TRIANGLE, VIS_LINE_SOLID, "with p_{app}");
    sa.line_width = 2.0;
    sa.fill_alpha = 0.2;
    check(vis_histogram(ax, b, N, &bins, &sa), "hist papp", fig);
    vis_style zero = vis_style_line(VIS_COLOR_LIMIT, VIS_LINE_SOLID, NULL);
    check(vis_vline(ax, 0.0, panel ? "0 N: exact" : "0 %: exact", &zero), "zero", fig);
    double mp = 0, ma = 0;
    int cp = 0, ca = 0;
    for (int i = 0; i < N; i++) {
      mp += a[i] / N;
      ma += b[i] / N;
      cp += a[i] >= 0;
      ca += b[i] >= 0;
    }
    vis_style mean = vis_style_line(VIS_COLOR_CONVERTED, VIS_LINE_DASHED, NULL);
    mean.line_width = 2.0;
    char text[160];
    snprintf(text, sizeof text, "mean %+.1f %s", mp, panel ? "N" : "%");
    check(vis_vline(ax, mp, text, &mean), "mean", fig);
    snprintf(text, sizeof text, "p: mean %+.1f %s, %.0f %% conservative\np_{app}: mean %+.1f %s, %.0f %% conservative",
             mp, panel ? "N" : "%", 100.0 * cp / N, ma, panel ? "N" : "%", 100.0 * ca / N);
    check(vis_note(ax, text), "note", fig);
  }
  save(fig, "histogram.png");
  vis_figure_free(fig);
}

/* 4. Conservativeness map: Δx_rel over free mass x payload, diverging around 0, the zero contour. */
static void conservativeness(void) {
  enum { NX = 41, NY = 31 };
  static double x[NX], y[NY], z[NX * NY];
  for (int i = 0; i < NX; i++) x[i] = 4.0 + 18.0 * i / (NX - 1);    /* free mass [kg] */
  for (int j = 0; j < NY; j++) y[j] = 0.5 + 11.5 * j / (NY - 1);    /* payload [kg] */
  for (int j = 0; j < NY; j++)
    for (int i = 0; i < NX; i++) {
      double mh = x[i], pl = y[j];
      z[j * NX + i] = 14.0 - 0.9 * (mh - 4.0) - 1.4 * pl + 0.06 * (mh - 10) * (pl - 4) + 3.0 * sin(mh / 3.0);
    }
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_figure_set_title(fig, "Conservativeness of the conversion (p), back of the hand, v = 300 mm/s");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "free PFMD mass m_{H} [kg]";
  o.y_label = "payload m_{L} [kg]";
  o.grid = 0;
  o.legend = VIS_LEGEND_NONE;
  vis_axes *ax = vis_axes_create(fig, &o);
  vis_heatmap_options h;
  vis_heatmap_options_default(&h);
  h.colormap = VIS_COLORMAP_DIVERGING;
  h.center = 0.0;
  h.colorbar_label = "Δx_{rel} [%]  (< 0: not conservative)";
  check(vis_heatmap(ax, x, NX, y, NY, z, &h), "heatmap", fig);
  double zero[1] = {0.0};
  vis_style cs = vis_style_line(0x000000u, VIS_LINE_SOLID, NULL);
  cs.line_width = 3.0;
  check(vis_contour(ax, x, NX, y, NY, z, zero, 1, &cs, 1), "zero contour", fig);
  double others[4] = {-10.0, -5.0, 5.0, 10.0};
  vis_style co = vis_style_line(0x333333u, VIS_LINE_DASHED, NULL);
  co.line_width = 1.5;
  check(vis_contour(ax, x, NX, y, NY, z, others, 4, &co, 1), "contours", fig);
  check(vis_text(ax, 6.0, 1.5, "conservative", VIS_ANCHOR_BOTTOM_LEFT, 0x1E1E1Eu), "text", fig);
  check(vis_text(ax, 21.0, 11.0, "not conservative", VIS_ANCHOR_TOP_RIGHT, 0x1E1E1Eu), "text", fig);
  save(fig, "conservativeness.png");
  vis_figure_free(fig);
}

/* 5. Sensitivity map (Fig. 5): c = sqrt(m_H / (m_H + m_R*)) over log axes, sequential, contour lines. */
static void sensitivity(void) {
  enum { NX = 60, NY = 60 };
  static double x[NX], y[NY], z[NX * NY];
  for (int i = 0; i < NX; i++) x[i] = pow(10.0, -0.3 + 2.3 * i / (NX - 1)); /* m_H 0.5..100 kg */
  for (int j = 0; j < NY; j++) y[j] = pow(10.0, 0.0 + 2.0 * j / (NY - 1));  /* m_R* 1..100 kg */
  for (int j = 0; j < NY; j++)
    for (int i = 0; i < NX; i++) z[j * NX + i] = sqrt(x[i] / (x[i] + y[j]));
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_figure_set_title(fig, "Conversion factor c = √(m_{H} / (m_{H} + m_{R}*))");
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.x_label = "human body mass m_{H} [kg]";
  o.y_label = "apparent robot mass m_{R}* [kg]";
  o.x_scale = o.y_scale = VIS_SCALE_LOG;
  o.grid = 0;
  vis_axes *ax = vis_axes_create(fig, &o);
  vis_heatmap_options h;
  vis_heatmap_options_default(&h);
  h.colorbar_label = "factor c [-]";
  h.z_min = 0.0;
  h.z_max = 1.0;
  check(vis_heatmap(ax, x, NX, y, NY, z, &h), "heatmap", fig);
  double levels[5] = {0.2, 0.4, 0.6, 0.8, 0.9};
  vis_style cs = vis_style_line(0xFFFFFFu, VIS_LINE_SOLID, NULL);
  cs.line_width = 2.0;
  check(vis_contour(ax, x, NX, y, NY, z, levels, 5, &cs, 1), "contours", fig);
  save(fig, "sensitivity.png");
  vis_figure_free(fig);
}

/* 6. Bad data: a log axis with non-positive values and a NaN-only series: the chart says "no data". */
static void bad_data(void) {
  vis_figure *fig = vis_figure_create(1600, 1000);
  vis_figure_set_title(fig, "Bad data: nothing drawable");
  vis_figure_set_grid(fig, 1, 2);
  vis_axes_options o;
  vis_axes_options_default(&o);
  o.y_scale = VIS_SCALE_LOG;
  o.x_label = "speed v [mm/s]";
  o.y_label = "peak force F [N]";
  o.title = "log axis, values <= 0";
  vis_axes *ax = vis_axes_create(fig, &o);
  double x[3] = {1, 2, 3}, y[3] = {0.0, -1.0, 0.0}, nan3[3] = {NAN, NAN, NAN};
  vis_status st = vis_plot(ax, x, y, 3, NULL);
  printf("bad data: log axis: %s (%s)\n", vis_status_text(st), vis_figure_message(fig));
  o.col = 1;
  o.y_scale = VIS_SCALE_LINEAR;
  o.title = "only NaN";
  vis_axes *ax2 = vis_axes_create(fig, &o);
  st = vis_plot(ax2, x, nan3, 3, NULL);
  printf("bad data: NaN: %s (%s)\n", vis_status_text(st), vis_figure_message(fig));
  save(fig, "no_data.png");
  vis_figure_free(fig);
}

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  out_dir = argv[1];
  if (mkdir(out_dir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "%s: %s\n", out_dir, strerror(errno));
    return 1;
  }
  force_speed();
  trace();
  histograms();
  conservativeness();
  sensitivity();
  bad_data();
  return failures ? 1 : 0;
}
