/* vision/series.c: the series calls of vision/chart.h (plots, error bars, areas, polygons, histograms,
 * reference lines, heat maps, contours, text and notes). Each validates its arguments, copies the caller's
 * data into a new series of the model (vision/figure.h) and records why when it adds none; nothing is
 * drawn here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vision/chart.h"
#include "vision/contour.h"
#include "vision/figure.h"
#include "vision/ticks.h"

enum { MAX_POINTS = 50000000, MAX_LEVELS = 64, MAX_BINS = 10000 };

/* ---- series ---- */

/* A new zeroed series at the end of ax->series (NULL when out of memory). */
static vis_series *push_series(vis_axes *ax) {
  if (ax->series_count == ax->series_capacity) {
    size_t cap = ax->series_capacity ? 2 * ax->series_capacity : 8;
    vis_series *grown = realloc(ax->series, cap * sizeof *grown);
    if (!grown) return NULL;
    ax->series = grown;
    ax->series_capacity = cap;
  }
  vis_series *s = &ax->series[ax->series_count];
  memset(s, 0, sizeof *s);
  return s;
}

/* Validates a style (NULL: the default) into *out. */
static vis_status take_style(vis_axes *ax, const vis_style *in, vis_style *out, const char *what) {
  if (in) *out = *in;
  else vis_style_default(out);
  if (!vis_within(out->line_width, 0, 50) || !vis_within(out->marker_size, 0, 200) ||
      !vis_within(out->fill_alpha, 0, 1))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: style line_width 0..50, marker_size 0..200, fill_alpha 0..1",
                    what);
  if ((int)out->line_style < 0 || out->line_style > VIS_LINE_DASH_DOT || (int)out->marker < 0 ||
      out->marker > VIS_MARKER_PLUS)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: unknown line style or marker", what);
  if (out->color > 0xFFFFFFu) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: colour must be 0xRRGGBB", what);
  return VIS_OK;
}

/* Commits *s (already filled) with a copy of the style and label. */
static vis_status commit(vis_axes *ax, vis_series *s, const vis_style *style, int failed) {
  s->style = *style;
  s->label = vis_copy_text(style->label, &failed);
  s->style.label = s->label;
  if (failed) {
    vis_series_free(s);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  ax->series_count++;
  return vis_succeed(ax->fig);
}

static const char *name_of(const vis_style *style, const char *kind) {
  return style && style->label && style->label[0] ? style->label : kind;
}

/* Common checks of n points: NULL arrays, count. */
static vis_status check_points(vis_axes *ax, size_t n, const char *what, const char *name, int arrays_ok) {
  if (n == 0) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (0 points)", what, name);
  if (n > MAX_POINTS) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s '%s': too many points (%zu)", what, name, n);
  if (!arrays_ok) return vis_fail(ax->fig, VIS_ERR_INVALID, "%s '%s': data array is NULL", what, name);
  return VIS_OK;
}

/* Number of points that can be drawn on ax's current scales. */
static size_t drawable_points(const vis_axes *ax, const double *x, const double *y, size_t n) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (vis_scale_accepts(ax->scale[0], x[i]) && vis_scale_accepts(ax->scale[1], y[i])) k++;
  return k;
}

static size_t finite_points(const double *x, const double *y, size_t n) {
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(x[i]) && isfinite(y[i])) k++;
  return k;
}

/* NO_DATA when no point is finite, or none is drawable on a log axis. */
static vis_status check_drawable(vis_axes *ax, const double *x, const double *y, size_t n, const char *what,
                                 const char *name) {
  if (!finite_points(x, y, n))
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (no finite point among %zu)", what, name, n);
  if (!drawable_points(ax, x, y, n))
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (no positive values for the log axis)", what, name);
  return VIS_OK;
}

vis_status vis_plot(vis_axes *ax, const double *x, const double *y, size_t n, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "line");
  vis_status st = check_points(ax, n, "plot", name, x && y);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "plot")) != VIS_OK) return st;
  if (sty.line_width <= 0.0 && sty.marker == VIS_MARKER_NONE)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "plot '%s': style has neither a line nor markers", name);
  if ((st = check_drawable(ax, x, y, n, "plot", name)) != VIS_OK) return st;
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_PLOT;
  s->n = n;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = vis_copy_doubles(y, n, &failed);
  return commit(ax, s, &sty, failed);
}

vis_status vis_errorbars(vis_axes *ax, const double *x, const double *y, const double *y_low,
                         const double *y_high, size_t n, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "error bars");
  vis_status st = check_points(ax, n, "errorbars", name, x && y_low && y_high);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "errorbars")) != VIS_OK) return st;
  if (sty.line_width <= 0.0) sty.line_width = 2.0;
  size_t finite = 0, drawable = 0;
  for (size_t i = 0; i < n; i++) {
    if (isfinite(x[i]) && isfinite(y_low[i]) && isfinite(y_high[i])) finite++;
    if (vis_scale_accepts(ax->scale[0], x[i]) && vis_scale_accepts(ax->scale[1], y_low[i]) &&
        vis_scale_accepts(ax->scale[1], y_high[i]))
      drawable++;
  }
  if (!finite) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "errorbars '%s': no data (no finite bar)", name);
  if (!drawable)
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "errorbars '%s': no data (no positive values for the log axis)", name);
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_ERRORBARS;
  s->n = n;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = y ? vis_copy_doubles(y, n, &failed) : NULL;
  s->low = vis_copy_doubles(y_low, n, &failed);
  s->high = vis_copy_doubles(y_high, n, &failed);
  return commit(ax, s, &sty, failed);
}

static vis_status add_fill(vis_axes *ax, const double *x, const double *low, const double *high, size_t n,
                           double baseline, const vis_style *style, const char *what) {
  const char *name = name_of(style, "area");
  vis_status st = check_points(ax, n, what, name, x && high);
  if (st != VIS_OK) return st;
  if (!low && !isfinite(baseline))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s '%s': baseline must be finite", what, name);
  vis_style sty;
  if ((st = take_style(ax, style, &sty, what)) != VIS_OK) return st;
  if (sty.fill_alpha <= 0.0) sty.fill_alpha = 0.3;
  if ((st = check_drawable(ax, x, high, n, what, name)) != VIS_OK) return st;
  if (low && (st = check_drawable(ax, x, low, n, what, name)) != VIS_OK) return st;
  if (!low && !vis_scale_accepts(ax->scale[1], baseline))
    return vis_fail(ax->fig, VIS_ERR_LOG_DOMAIN, "%s '%s': baseline %g is not positive on the log y axis", what,
                    name, baseline);
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_FILL;
  s->n = n;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = vis_copy_doubles(high, n, &failed);
  s->low = low ? vis_copy_doubles(low, n, &failed) : NULL;
  s->baseline = baseline;
  return commit(ax, s, &sty, failed);
}

vis_status vis_fill(vis_axes *ax, const double *x, const double *y, size_t n, double baseline,
                    const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  return add_fill(ax, x, NULL, y, n, baseline, style, "fill");
}

vis_status vis_fill_between(vis_axes *ax, const double *x, const double *y_low, const double *y_high, size_t n,
                            const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  if (!y_low && n) return vis_fail(ax->fig, VIS_ERR_INVALID, "fill_between: y_low is NULL");
  return add_fill(ax, x, y_low, y_high, n, 0.0, style, "fill_between");
}

vis_status vis_polygon(vis_axes *ax, const double *x, const double *y, size_t n, int closed,
                       const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "polygon");
  vis_status st = check_points(ax, n, "polygon", name, x && y);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "polygon")) != VIS_OK) return st;
  if (style == NULL) sty.fill_alpha = 0.0;
  if (sty.line_width <= 0.0 && !(closed && sty.fill_alpha > 0.0))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "polygon '%s': neither an outline nor a fill", name);
  if ((st = check_drawable(ax, x, y, n, "polygon", name)) != VIS_OK) return st;
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_POLYGON;
  s->n = n;
  s->closed = closed != 0;
  s->x = vis_copy_doubles(x, n, &failed);
  s->y = vis_copy_doubles(y, n, &failed);
  return commit(ax, s, &sty, failed);
}

/* ---- histograms ---- */

static int compare_doubles(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double quantile(const double *sorted, size_t n, double q) {
  double pos = q * (double)(n - 1);
  size_t k = (size_t)floor(pos);
  if (k + 1 >= n) return sorted[n - 1];
  return sorted[k] + (pos - (double)k) * (sorted[k + 1] - sorted[k]);
}

vis_status vis_histogram_auto_edges(const double *values, size_t n, double *edges, size_t max_edges,
                                    size_t *edge_count) {
  if (edge_count) *edge_count = 0;
  if (!edges || !edge_count || max_edges < 2 || (n && !values) || n > MAX_POINTS) return VIS_ERR_INVALID;
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(values[i])) m++;
  if (!m) return VIS_ERR_NO_DATA;
  double *v = malloc(m * sizeof *v);
  if (!v) return VIS_ERR_NOMEM;
  m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(values[i])) v[m++] = values[i];
  qsort(v, m, sizeof *v, compare_doubles);
  double lo = v[0], hi = v[m - 1];
  double iqr = quantile(v, m, 0.75) - quantile(v, m, 0.25);
  free(v);
  double width;
  if (!(hi > lo)) {
    width = vis_nice_step(lo != 0.0 ? fabs(lo) * 0.1 : 1.0);
    edges[0] = lo - 0.5 * width;
    edges[1] = lo + 0.5 * width;
    *edge_count = 2;
    return VIS_OK;
  }
  double span = hi - lo;
  double raw = iqr > 0.0 ? 2.0 * iqr / cbrt((double)m) : span / (ceil(log2((double)m)) + 1.0);
  size_t most = max_edges - 1 < 200 ? max_edges - 1 : 200;
  width = vis_nice_step(fmax(raw, span * 1e-9));
  if (!isfinite(width)) return VIS_ERR_INVALID;
  for (int guard = 0; guard < 200 && span / width > (double)most; guard++) width = vis_nice_step(width * 1.01);
  /* at least ~6 bins when there are enough values to fill them */
  for (int guard = 0; guard < 200 && m >= 20 && span / width < 6.0; guard++) {
    double finer = width / 2.0;
    double smaller = vis_nice_step(finer * 0.999);
    if (smaller >= width) break;
    width = smaller;
  }
  double k0 = floor(lo / width + 1e-9), k1 = floor(hi / width + 1e-9) + 1.0;
  size_t count = (size_t)(k1 - k0) + 1;
  if (count > max_edges) count = max_edges;
  for (size_t k = 0; k < count; k++) {
    double e = (k0 + (double)k) * width;
    if (fabs(e) < width * 1e-9) e = 0.0;
    edges[k] = e;
  }
  *edge_count = count;
  return VIS_OK;
}

/* The bin edges that bins asks for over the finite values (from lo to hi), malloc'd into *out with their
 * number; on bad bins or no memory the status, with the message on the figure of ax. */
static vis_status histogram_edges(vis_axes *ax, const char *name, const double *values, size_t n,
                                  const vis_histogram_bins *bins, double lo, double hi, double **out,
                                  size_t *edge_count) {
  double *edges = NULL;
  *out = NULL;
  if (bins && bins->edges) {
    if (bins->edge_count < 2 || bins->edge_count > MAX_BINS + 1)
      return vis_fail(ax->fig, VIS_ERR_INVALID, "histogram '%s': needs 2..%d bin edges", name, MAX_BINS + 1);
    for (size_t k = 0; k < bins->edge_count; k++)
      if (!isfinite(bins->edges[k]) || (k && !(bins->edges[k] > bins->edges[k - 1])))
        return vis_fail(ax->fig, VIS_ERR_INVALID, "histogram '%s': bin edges must be finite and increasing", name);
    *edge_count = bins->edge_count;
    edges = malloc(*edge_count * sizeof *edges);
    if (!edges) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
    memcpy(edges, bins->edges, *edge_count * sizeof *edges);
  } else if (bins && bins->bins) {
    if (bins->bins > MAX_BINS)
      return vis_fail(ax->fig, VIS_ERR_INVALID, "histogram '%s': at most %d bins", name, MAX_BINS);
    *edge_count = bins->bins + 1;
    edges = malloc(*edge_count * sizeof *edges);
    if (!edges) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
    if (!(hi > lo)) {
      double w = lo != 0.0 ? fabs(lo) * 0.1 : 1.0;
      lo -= 0.5 * w;
      hi += 0.5 * w;
    }
    for (size_t k = 0; k < *edge_count; k++) edges[k] = lo + (hi - lo) * (double)k / (double)bins->bins;
  } else {
    edges = malloc(202 * sizeof *edges);
    if (!edges) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
    vis_status st = vis_histogram_auto_edges(values, n, edges, 202, edge_count);
    if (st != VIS_OK) {
      free(edges);
      return vis_fail(ax->fig, st, "histogram '%s': automatic bins failed", name);
    }
  }
  *out = edges;
  return VIS_OK;
}

/* Adds each finite value to counts[a] of the bin edges[a] <= v < edges[a + 1] of the nb bins (the last
 * edge counts in the last bin); returns how many values fall outside all bins. */
static size_t count_into_bins(const double *values, size_t n, const double *edges, size_t nb, double *counts) {
  size_t outside = 0;
  for (size_t i = 0; i < n; i++) {
    double v = values[i];
    if (!isfinite(v)) continue;
    if (v < edges[0] || v > edges[nb]) {
      outside++;
      continue;
    }
    size_t a = 0, b = nb; /* edges[a] <= v < edges[b] */
    while (b - a > 1) {
      size_t mid = (a + b) / 2;
      if (v >= edges[mid]) a = mid;
      else b = mid;
    }
    counts[a] += 1.0;
  }
  return outside;
}

vis_status vis_histogram(vis_axes *ax, const double *values, size_t n, const vis_histogram_bins *bins,
                         const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  const char *name = name_of(style, "histogram");
  vis_status st = check_points(ax, n, "histogram", name, values != NULL);
  if (st != VIS_OK) return st;
  vis_style sty;
  if ((st = take_style(ax, style, &sty, "histogram")) != VIS_OK) return st;
  if (sty.line_width <= 0.0) sty.line_width = 2.0;
  if (sty.fill_alpha <= 0.0) sty.fill_alpha = 0.3;
  size_t finite = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    if (isfinite(values[i])) {
      finite++;
      lo = fmin(lo, values[i]);
      hi = fmax(hi, values[i]);
    }
  if (!finite)
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "histogram '%s': no data (no finite value among %zu)", name, n);
  double *edges;
  size_t edge_count = 0;
  if ((st = histogram_edges(ax, name, values, n, bins, lo, hi, &edges, &edge_count)) != VIS_OK) return st;
  size_t nb = edge_count - 1;
  double *counts = calloc(nb, sizeof *counts);
  if (!counts) {
    free(edges);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  size_t outside = count_into_bins(values, n, edges, nb, counts);
  if (outside == finite) {
    free(edges);
    free(counts);
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "histogram '%s': no data (all %zu values outside the bins)", name,
                    finite);
  }
  vis_series *s = push_series(ax);
  if (!s) {
    free(edges);
    free(counts);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  s->kind = VIS_SERIES_HISTOGRAM;
  s->edges = edges;
  s->counts = counts;
  s->bins = nb;
  s->n = finite - outside;
  return commit(ax, s, &sty, 0);
}

/* ---- reference lines ---- */

static vis_status add_refline(vis_axes *ax, vis_series_kind kind, double value, const char *text,
                              const vis_style *style) {
  const char *what = kind == VIS_SERIES_HLINE ? "hline" : "vline";
  int axis = kind == VIS_SERIES_HLINE ? 1 : 0;
  if (!isfinite(value))
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s '%s': no data (value is not finite)", what, text ? text : "");
  if (!vis_scale_accepts(ax->scale[axis], value))
    return vis_fail(ax->fig, VIS_ERR_LOG_DOMAIN, "%s '%s': %g is not positive on the log axis", what, text ? text : "",
                    value);
  vis_style sty;
  vis_status st;
  if (style) {
    if ((st = take_style(ax, style, &sty, what)) != VIS_OK) return st;
    if (sty.line_width <= 0.0) sty.line_width = 2.0;
  } else {
    vis_style_default(&sty);
    sty.color = VIS_COLOR_GREY;
    sty.line_width = 2.0;
  }
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = kind;
  s->value = value;
  s->n = 1;
  s->text = vis_copy_text(text, &failed);
  return commit(ax, s, &sty, failed);
}

vis_status vis_hline(vis_axes *ax, double y, const char *text, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  return add_refline(ax, VIS_SERIES_HLINE, y, text, style);
}

vis_status vis_vline(vis_axes *ax, double x, const char *text, const vis_style *style) {
  if (!ax) return VIS_ERR_INVALID;
  return add_refline(ax, VIS_SERIES_VLINE, x, text, style);
}

/* ---- heat maps and contours ---- */

static vis_status check_grid(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny,
                             const double *z, const char *what) {
  char why[160];
  if (!vis_grid_check(x, nx, y, ny, z, why, sizeof why)) {
    if (nx == 0 || ny == 0) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s: no data (empty grid)", what);
    return vis_fail(ax->fig, VIS_ERR_INVALID, "%s: %s", what, why);
  }
  size_t finite = 0;
  for (size_t k = 0; k < nx * ny; k++)
    if (isfinite(z[k])) finite++;
  if (!finite) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s: no data (no finite z among %zu)", what, nx * ny);
  size_t xs = 0, ys = 0;
  for (size_t i = 0; i < nx; i++) xs += vis_scale_accepts(ax->scale[0], x[i]);
  for (size_t j = 0; j < ny; j++) ys += vis_scale_accepts(ax->scale[1], y[j]);
  if (xs < 2 || ys < 2)
    return vis_fail(ax->fig, VIS_ERR_NO_DATA, "%s: no data (grid not positive on the log axis)", what);
  return VIS_OK;
}

vis_status vis_heatmap(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                       const vis_heatmap_options *options) {
  if (!ax) return VIS_ERR_INVALID;
  vis_status st = check_grid(ax, x, nx, y, ny, z, "heatmap");
  if (st != VIS_OK) return st;
  vis_heatmap_options o;
  if (options) o = *options;
  else vis_heatmap_options_default(&o);
  if ((int)o.colormap < 0 || o.colormap > VIS_COLORMAP_DIVERGING)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "heatmap: unknown colour map");
  if ((!isnan(o.z_min) && !isfinite(o.z_min)) || (!isnan(o.z_max) && !isfinite(o.z_max)) ||
      (!isnan(o.z_min) && !isnan(o.z_max) && !(o.z_min < o.z_max)))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "heatmap: z range must be finite with min < max");
  if (o.colormap == VIS_COLORMAP_DIVERGING && !isfinite(o.center))
    return vis_fail(ax->fig, VIS_ERR_INVALID, "heatmap: diverging centre must be finite");
  double zmin = INFINITY, zmax = -INFINITY;
  for (size_t k = 0; k < nx * ny; k++)
    if (isfinite(z[k])) {
      zmin = fmin(zmin, z[k]);
      zmax = fmax(zmax, z[k]);
    }
  double lo = zmin, hi = zmax;
  if (o.colormap == VIS_COLORMAP_DIVERGING) {
    /* symmetric about the centre: from the given ends, else from the data */
    double half;
    if (!isnan(o.z_min) && !isnan(o.z_max)) half = fmax(fabs(o.z_min - o.center), fabs(o.z_max - o.center));
    else if (!isnan(o.z_min)) half = fabs(o.center - o.z_min);
    else if (!isnan(o.z_max)) half = fabs(o.z_max - o.center);
    else half = fmax(fabs(zmax - o.center), fabs(zmin - o.center));
    if (!(half > 0.0)) half = o.center != 0.0 ? fabs(o.center) * 0.1 : 1.0;
    lo = o.center - half;
    hi = o.center + half;
  } else {
    if (!isnan(o.z_min)) lo = o.z_min;
    if (!isnan(o.z_max)) hi = o.z_max;
    if (!(hi > lo)) {
      double d = lo != 0.0 ? fabs(lo) * 0.1 : 1.0;
      if (!isnan(o.z_min) && isnan(o.z_max)) hi = lo + 2 * d;
      else if (isnan(o.z_min) && !isnan(o.z_max)) lo = hi - 2 * d;
      else {
        lo -= d;
        hi += d;
      }
    }
  }
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_HEATMAP;
  s->nx = nx;
  s->ny = ny;
  s->n = nx * ny;
  s->gx = vis_copy_doubles(x, nx, &failed);
  s->gy = vis_copy_doubles(y, ny, &failed);
  s->z = vis_copy_doubles(z, nx * ny, &failed);
  s->text = vis_copy_text(o.colorbar_label, &failed);
  s->heat = o;
  s->heat.colorbar_label = s->text;
  s->z_lo = lo;
  s->z_hi = hi;
  vis_style sty;
  vis_style_default(&sty);
  return commit(ax, s, &sty, failed);
}

vis_status vis_contour(vis_axes *ax, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                       const double *levels, size_t level_count, const vis_style *style, int label_levels) {
  if (!ax) return VIS_ERR_INVALID;
  vis_status st = check_grid(ax, x, nx, y, ny, z, "contour");
  if (st != VIS_OK) return st;
  if (level_count == 0) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "contour: no levels");
  if (!levels || level_count > MAX_LEVELS)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "contour: 1..%d levels required", MAX_LEVELS);
  for (size_t k = 0; k < level_count; k++)
    if (!isfinite(levels[k])) return vis_fail(ax->fig, VIS_ERR_INVALID, "contour: level %zu is not finite", k);
  vis_style sty;
  if (style) {
    if ((st = take_style(ax, style, &sty, "contour")) != VIS_OK) return st;
    if (sty.line_width <= 0.0) sty.line_width = 2.0;
  } else {
    vis_style_default(&sty);
    sty.color = 0x000000u;
    sty.line_width = 2.0;
  }
  vis_contour_set *sets = calloc(level_count, sizeof *sets);
  if (!sets) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  for (size_t k = 0; k < level_count; k++) {
    st = vis_contour_compute(x, nx, y, ny, z, levels[k], &sets[k]);
    if (st != VIS_OK) {
      for (size_t j = 0; j < level_count; j++) vis_contour_set_free(&sets[j]);
      free(sets);
      return vis_fail(ax->fig, st, "contour: level %g failed (%s)", levels[k], vis_status_text(st));
    }
  }
  vis_series *s = push_series(ax);
  if (!s) {
    for (size_t j = 0; j < level_count; j++) vis_contour_set_free(&sets[j]);
    free(sets);
    return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  }
  int failed = 0;
  s->kind = VIS_SERIES_CONTOUR;
  s->nx = nx;
  s->ny = ny;
  s->gx = vis_copy_doubles(x, nx, &failed);
  s->gy = vis_copy_doubles(y, ny, &failed);
  s->levels = sets;
  s->level_count = level_count;
  s->label_levels = label_levels != 0;
  s->n = 1;
  return commit(ax, s, &sty, failed);
}

/* ---- text ---- */

vis_status vis_text(vis_axes *ax, double x, double y, const char *text, vis_anchor anchor, vis_color color) {
  if (!ax) return VIS_ERR_INVALID;
  if (!text || !text[0]) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "text: empty");
  if (!isfinite(x) || !isfinite(y)) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "text '%s': position not finite", text);
  if ((int)anchor < 0 || anchor > VIS_ANCHOR_BOTTOM_RIGHT || color > 0xFFFFFFu)
    return vis_fail(ax->fig, VIS_ERR_INVALID, "text '%s': unknown anchor or colour", text);
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_TEXT;
  s->tx = x;
  s->ty = y;
  s->anchor = anchor;
  s->color = color;
  s->n = 1;
  s->text = vis_copy_text(text, &failed);
  vis_style sty;
  vis_style_default(&sty);
  return commit(ax, s, &sty, failed);
}

vis_status vis_note(vis_axes *ax, const char *text) {
  if (!ax) return VIS_ERR_INVALID;
  if (!text || !text[0]) return vis_fail(ax->fig, VIS_ERR_NO_DATA, "note: empty");
  vis_series *s = push_series(ax);
  if (!s) return vis_fail(ax->fig, VIS_ERR_NOMEM, "out of memory");
  int failed = 0;
  s->kind = VIS_SERIES_NOTE;
  s->n = 1;
  s->text = vis_copy_text(text, &failed);
  vis_style sty;
  vis_style_default(&sty);
  return commit(ax, s, &sty, failed);
}
