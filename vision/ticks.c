/* vision/ticks.c: round-number ticks (1-2-5 steps, log decades), their labels, and the axis transform. */
#include "vision/ticks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define TIMES_SIGN "\xC3\x97" /* U+00D7, drawn by vision/text.c */

/* 10^e for integer e, exact for |e| <= 22. */
static double pow10i(int e) { return pow(10.0, (double)e); }

double vis_nice_step(double raw) {
  if (!(raw > 0.0) || !isfinite(raw)) return NAN;
  int e = (int)floor(log10(raw));
  static const double mantissa[] = {1.0, 2.0, 5.0, 10.0};
  for (int pass = 0; pass < 2; pass++, e++) {
    for (int i = 0; i < 4; i++) {
      double v = mantissa[i] * pow10i(e);
      if (v >= raw * (1.0 - 1e-12)) return v;
    }
  }
  return 10.0 * pow10i(e);
}

/* Splits a 1-2-5 step into mantissa m (1, 2 or 5) and exponent e. */
static void split_step(double step, int *m, int *e) {
  *e = (int)floor(log10(step) + 1e-9);
  double r = step / pow10i(*e);
  *m = r < 1.5 ? 1 : (r < 3.5 ? 2 : 5);
}

/* The next larger / smaller 1-2-5 step. */
static double step_up(double step) {
  int m, e;
  split_step(step, &m, &e);
  return m == 1 ? 2.0 * pow10i(e) : (m == 2 ? 5.0 * pow10i(e) : pow10i(e + 1));
}
static double step_down(double step) {
  int m, e;
  split_step(step, &m, &e);
  return m == 5 ? 2.0 * pow10i(e) : (m == 2 ? pow10i(e) : 5.0 * pow10i(e - 1));
}

/* Indices k of the multiples k*step inside [lo, hi] (with a relative tolerance). */
static void multiples(double lo, double hi, double step, double *k0, double *k1) {
  *k0 = ceil(lo / step - 1e-9);
  *k1 = floor(hi / step + 1e-9);
}

static double count_multiples(double lo, double hi, double step) {
  double k0, k1;
  multiples(lo, hi, step, &k0, &k1);
  return k1 - k0 + 1.0;
}

/* k * step computed as an integer times or over a power of ten, so that 3 x 0.1 gives 0.3. */
static double multiple_value(double k, double step) {
  int m, e;
  split_step(step, &m, &e);
  double km = k * (double)m;
  return e < 0 ? km / pow10i(-e) : km * pow10i(e);
}

void vis_format_fixed(double v, int decimals, char *buf, size_t size) {
  if (!buf || !size) return;
  if (decimals < 0) decimals = 0;
  if (decimals > 15) decimals = 15;
  snprintf(buf, size, "%.*f", decimals, v);
  /* "-0", "-0.00" -> without the sign */
  if (buf[0] == '-') {
    int all_zero = 1;
    for (const char *p = buf + 1; *p; p++)
      if (*p != '0' && *p != '.') all_zero = 0;
    if (all_zero) memmove(buf, buf + 1, strlen(buf));
  }
}

void vis_format_short(double v, char *buf, size_t size) {
  if (!buf || !size) return;
  if (v == 0.0) v = 0.0; /* no "-0" */
  snprintf(buf, size, "%.4g", v);
}

/* Labels of linear ticks: fixed decimals from the step, or a common power of ten for huge/tiny values. */
static void label_linear(vis_ticks *t) {
  int m, e;
  split_step(t->step, &m, &e);
  double max_abs = 0.0;
  for (int i = 0; i < t->count; i++) max_abs = fmax(max_abs, fabs(t->value[i]));
  int scientific = max_abs >= 1e6 || (max_abs > 0.0 && max_abs < 1e-3);
  if (!scientific) {
    int decimals = e < 0 ? -e : 0;
    for (int i = 0; i < t->count; i++) {
      if (t->value[i] == 0.0) snprintf(t->label[i], VIS_TICK_LABEL_SIZE, "0"); /* "0", not "0.0" */
      else vis_format_fixed(t->value[i], decimals, t->label[i], VIS_TICK_LABEL_SIZE);
    }
    return;
  }
  int big = (int)floor(log10(max_abs) + 1e-9);
  int decimals = big - e > 0 ? big - e : 0;
  for (int i = 0; i < t->count; i++) {
    if (t->value[i] == 0.0) {
      snprintf(t->label[i], VIS_TICK_LABEL_SIZE, "0");
      continue;
    }
    char mant[24];
    vis_format_fixed(t->value[i] / pow10i(big), decimals, mant, sizeof mant);
    snprintf(t->label[i], VIS_TICK_LABEL_SIZE, "%s" TIMES_SIGN "10^{%d}", mant, big);
  }
}

vis_status vis_ticks_linear(double lo, double hi, int max_ticks, vis_ticks *t) {
  if (!t) return VIS_ERR_INVALID;
  memset(t, 0, sizeof *t);
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || max_ticks < 2 || max_ticks > VIS_TICKS_MAX)
    return VIS_ERR_INVALID;
  double span = hi - lo;
  if (!isfinite(span)) return VIS_ERR_INVALID;
  double step = vis_nice_step(span / (double)(max_ticks + 1));
  if (!isfinite(step) || step <= 0.0) return VIS_ERR_INVALID;
  for (int guard = 0; guard < 64 && count_multiples(lo, hi, step) > max_ticks; guard++) step = step_up(step);
  if (count_multiples(lo, hi, step) < 2.0) {
    double finer = step_down(step);
    double c = count_multiples(lo, hi, finer);
    if (c >= 2.0 && c <= max_ticks + 1 && c <= VIS_TICKS_MAX) step = finer;
  }
  double k0, k1;
  multiples(lo, hi, step, &k0, &k1);
  t->step = step;
  for (double k = k0; k <= k1 && t->count < VIS_TICKS_MAX; k += 1.0) {
    double v = multiple_value(k, step);
    if (fabs(v) < step * 1e-9) v = 0.0;
    t->value[t->count++] = v;
  }
  label_linear(t);
  return VIS_OK;
}

/* Plain text for m x 10^d when -3 <= d <= 4, else "10^{d}" / "m x 10^{d}". */
static void label_power(int m, int d, int plain, char *buf) {
  if (plain) {
    vis_format_fixed((double)m * pow10i(d), d < 0 ? -d : 0, buf, VIS_TICK_LABEL_SIZE);
  } else if (m == 1) {
    snprintf(buf, VIS_TICK_LABEL_SIZE, "10^{%d}", d);
  } else {
    snprintf(buf, VIS_TICK_LABEL_SIZE, "%d" TIMES_SIGN "10^{%d}", m, d);
  }
}

static void add_minor(vis_ticks *t, double v) {
  if (t->minor_count < VIS_MINOR_TICKS_MAX) t->minor[t->minor_count++] = v;
}

/* 1 when m x 10^d (computed, so with a relative tolerance) lies in [lo, hi]. */
static int in_log_range(double v, double lo, double hi) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); }

/* Up to three decades: majors at 1, 2 and 5 x 10^d, minors at the other m x 10^d. 0 (t untouched) when that
 * would be more than max_ticks majors. */
static int log_ticks_125(double lo, double hi, int max_ticks, vis_ticks *t) {
  double l0 = log10(lo), l1 = log10(hi);
  int d_lo = (int)floor(l0 + 1e-9), d_hi = (int)floor(l1 + 1e-9);
  int n125 = 0;
  for (int d = d_lo; d <= d_hi; d++)
    for (int m = 1; m <= 5; m += (m == 1 ? 1 : 3))
      if (in_log_range(m * pow10i(d), lo, hi)) n125++;
  if (n125 > max_ticks) return 0;
  int plain = d_lo >= -3 && d_hi <= 4;
  for (int d = d_lo; d <= d_hi; d++) {
    for (int m = 1; m <= 9; m++) {
      double v = m * pow10i(d);
      if (!in_log_range(v, lo, hi)) continue;
      if ((m == 1 || m == 2 || m == 5) && t->count < VIS_TICKS_MAX) {
        t->value[t->count] = v;
        label_power(m, d, plain, t->label[t->count]);
        t->count++;
      } else if (m != 1 && m != 2 && m != 5) {
        add_minor(t, v);
      }
    }
  }
  t->step = 0.0;
  return 1;
}

/* Decades d0..d1 (two or more): majors at every decade, or at every 2nd, 3rd, 4th, 5th, 10th ... when more
 * than max_ticks would show; minors at 2..9 x 10^d (every decade, up to 8 decades) or at the decades left
 * without a label. */
static void log_ticks_decades(double lo, double hi, int d0, int d1, int max_ticks, vis_ticks *t) {
  static const int strides[] = {1, 2, 3, 4, 5, 10, 20, 25, 50, 100, 200, 250, 500};
  int stride = 1;
  for (size_t i = 0; i < sizeof strides / sizeof strides[0]; i++) {
    stride = strides[i];
    int first = (int)ceil((double)d0 / stride), last = (int)floor((double)d1 / stride);
    if (last - first + 1 <= max_ticks) break;
  }
  int first = (int)ceil((double)d0 / stride), last = (int)floor((double)d1 / stride);
  int plain = first * stride >= -3 && last * stride <= 4;
  for (int k = first; k <= last && t->count < VIS_TICKS_MAX; k++) {
    int d = k * stride;
    t->value[t->count] = pow10i(d);
    label_power(1, d, plain, t->label[t->count]);
    t->count++;
  }
  t->step = (double)stride;
  if (stride == 1 && d1 - d0 + 1 <= 8) {
    for (int d = d0 - 1; d <= d1; d++)
      for (int m = 2; m <= 9; m++) {
        double v = m * pow10i(d);
        if (in_log_range(v, lo, hi)) add_minor(t, v);
      }
  } else if (stride > 1) {
    for (int d = d0; d <= d1; d++)
      if (d % stride != 0) add_minor(t, pow10i(d));
  }
}

/* Less than two decades: majors at 1, 2 and 5 x 10^d inside the range, minors at 3, 4, 6..9 x 10^d. 0 (t
 * untouched) unless that gives 2..max_ticks majors. */
static int log_ticks_narrow(double lo, double hi, int max_ticks, vis_ticks *t) {
  static const int mant[] = {1, 2, 5};
  double l0 = log10(lo), l1 = log10(hi);
  int count = 0, plain = 1;
  for (int d = (int)floor(l0) - 1; d <= (int)floor(l1) + 1; d++)
    for (int i = 0; i < 3; i++)
      if (in_log_range(mant[i] * pow10i(d), lo, hi)) {
        count++;
        if (d < -3 || d > 4) plain = 0;
      }
  if (count < 2 || count > max_ticks) return 0;
  for (int d = (int)floor(l0) - 1; d <= (int)floor(l1) + 1; d++) {
    for (int i = 0; i < 3; i++) {
      double v = mant[i] * pow10i(d);
      if (in_log_range(v, lo, hi) && t->count < VIS_TICKS_MAX) {
        t->value[t->count] = v;
        label_power(mant[i], d, plain, t->label[t->count]);
        t->count++;
      }
    }
    for (int m = 3; m <= 9; m++) {
      if (m == 5) continue;
      double v = m * pow10i(d);
      if (in_log_range(v, lo, hi)) add_minor(t, v);
    }
  }
  t->step = 0.0;
  return 1;
}

vis_status vis_ticks_log(double lo, double hi, int max_ticks, vis_ticks *t) {
  if (!t) return VIS_ERR_INVALID;
  memset(t, 0, sizeof *t);
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || max_ticks < 2 || max_ticks > VIS_TICKS_MAX)
    return VIS_ERR_INVALID;
  if (!(lo > 0.0)) return VIS_ERR_LOG_DOMAIN;
  double l0 = log10(lo), l1 = log10(hi);
  int d0 = (int)ceil(l0 - 1e-9), d1 = (int)floor(l1 + 1e-9);
  if (d1 - d0 + 1 >= 2 && l1 - l0 <= 3.0 + 1e-9 && log_ticks_125(lo, hi, max_ticks, t)) return VIS_OK;
  if (d1 - d0 + 1 >= 2) {
    log_ticks_decades(lo, hi, d0, d1, max_ticks, t);
    return VIS_OK;
  }
  if (log_ticks_narrow(lo, hi, max_ticks, t)) return VIS_OK;
  /* Narrower still: linear ticks inside the range, which stay round numbers. */
  vis_status s = vis_ticks_linear(lo, hi, max_ticks, t);
  if (s == VIS_OK) t->step = 0.0;
  return s;
}

vis_status vis_ticks_make(vis_scale scale, double lo, double hi, int max_ticks, vis_ticks *t) {
  return scale == VIS_SCALE_LOG ? vis_ticks_log(lo, hi, max_ticks, t) : vis_ticks_linear(lo, hi, max_ticks, t);
}

int vis_scale_accepts(vis_scale scale, double v) {
  if (!isfinite(v)) return 0;
  return scale == VIS_SCALE_LOG ? v > 0.0 : 1;
}

vis_status vis_transform_init(vis_transform *t, vis_scale scale, double lo, double hi, double p0, double p1) {
  if (!t) return VIS_ERR_INVALID;
  memset(t, 0, sizeof *t);
  if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || !isfinite(p0) || !isfinite(p1) || p0 == p1)
    return VIS_ERR_INVALID;
  if (scale == VIS_SCALE_LOG && !(lo > 0.0)) return VIS_ERR_LOG_DOMAIN;
  t->scale = scale;
  t->lo = lo;
  t->hi = hi;
  t->p0 = p0;
  t->p1 = p1;
  t->t0 = scale == VIS_SCALE_LOG ? log10(lo) : lo;
  t->t1 = scale == VIS_SCALE_LOG ? log10(hi) : hi;
  if (!(t->t1 > t->t0)) return VIS_ERR_INVALID;
  return VIS_OK;
}

double vis_transform_to_pixel(const vis_transform *t, double v) {
  if (!vis_scale_accepts(t->scale, v)) return NAN;
  double tv = t->scale == VIS_SCALE_LOG ? log10(v) : v;
  return t->p0 + (tv - t->t0) / (t->t1 - t->t0) * (t->p1 - t->p0);
}

double vis_transform_to_data(const vis_transform *t, double p) {
  double tv = t->t0 + (p - t->p0) / (t->p1 - t->p0) * (t->t1 - t->t0);
  return t->scale == VIS_SCALE_LOG ? pow(10.0, tv) : tv;
}
