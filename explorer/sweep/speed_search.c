/* explorer/sweep/speed_search.c: bracketing (Illinois regula falsi) for the permissible speed, and the
 * proportional shortcut of a model linear in the speed. */
#include "explorer/sweep/speed_search.h"

#include <math.h>

void speed_search_options_default(speed_search_options *o) {
  *o = (speed_search_options){.tolerance = 0.5e-3, .max_speed = 5.0, .max_evaluations = 40, .linear = 0};
}

typedef struct {
  speed_force_fn force;
  void *context;
  double limit;
  int evaluations;
  int max_evaluations;
} search_state;

/* force(v) - limit, counting evaluations; NAN when the evaluation fails or the budget is spent. */
static double excess(search_state *s, double v) {
  if (s->evaluations >= s->max_evaluations) return NAN;
  s->evaluations++;
  int ok = 1;
  double f = s->force(s->context, v, &ok);
  return ok && isfinite(f) ? f - s->limit : NAN;
}

/* Initial bracket [lo, hi] with excess(lo) <= 0 < excess(hi), from the known points or by stepping up. */
static speed_search_status bracket(search_state *s, const double *vs, const double *fs, size_t n,
                                   const speed_search_options *o, double b[2], double e[2]) {
  b[0] = 0, e[0] = -s->limit; /* no force at rest */
  for (size_t i = 0; i < n; i++) {
    if (fs[i] - s->limit > 0) {
      b[1] = vs[i], e[1] = fs[i] - s->limit;
      return SPEED_FOUND;
    }
    b[0] = vs[i], e[0] = fs[i] - s->limit;
  }
  /* Above every known point: extrapolate the force line through the origin, then widen. */
  double v = (b[0] > 0 && e[0] + s->limit > 0) ? 1.1 * b[0] * s->limit / (e[0] + s->limit) : 0.1;
  for (;;) {
    if (v > o->max_speed) v = o->max_speed;
    double ev = excess(s, v);
    if (isnan(ev)) return SPEED_FAILED;
    if (ev > 0) {
      b[1] = v, e[1] = ev;
      return SPEED_FOUND;
    }
    b[0] = v, e[0] = ev;
    if (v >= o->max_speed) return SPEED_ABOVE_MAX;
    v *= 1.5;
  }
}

/* The linear shortcut: the crossing from the known point whose force is nearest the limit, or from one
 * evaluation at 0.1 m/s without any. Returns -1 (root finding decides) when the known points disagree on
 * force / speed, else the outcome with *v set. */
static int proportional(search_state *s, const double *vs, const double *fs, size_t n, const speed_search_options *o,
                        double *v) {
  double v0 = NAN, f0 = NAN, slope_lo = INFINITY, slope_hi = -INFINITY;
  for (size_t i = 0; i < n; i++) {
    if (!(vs[i] > 0 && fs[i] > 0)) continue;
    double slope = fs[i] / vs[i];
    slope_lo = fmin(slope_lo, slope), slope_hi = fmax(slope_hi, slope);
    if (isnan(f0) || fabs(fs[i] - s->limit) < fabs(f0 - s->limit)) v0 = vs[i], f0 = fs[i];
  }
  if (slope_hi - slope_lo > SPEED_LINEAR_AGREEMENT * slope_hi) return -1;
  if (isnan(f0)) {
    v0 = 0.1;
    f0 = excess(s, v0) + s->limit;
    if (!(f0 > 0)) return SPEED_FAILED;
  }
  *v = v0 * (s->limit / f0) * (1 - SPEED_LINEAR_MARGIN);
  return *v > o->max_speed ? SPEED_ABOVE_MAX : SPEED_FOUND;
}

speed_search_status speed_search(speed_force_fn force, void *context, double limit, const double *vs,
                                 const double *fs, size_t n, const speed_search_options *o, double *speed,
                                 int *evaluations) {
  search_state s = {force, context, limit, 0, o->max_evaluations};
  double b[2], e[2], found;
  int linear = o->linear ? proportional(&s, vs, fs, n, o, &found) : -1;
  if (linear >= 0) {
    if (evaluations) *evaluations = s.evaluations;
    *speed = linear == SPEED_FOUND ? found : NAN;
    return (speed_search_status)linear;
  }
  speed_search_status st = bracket(&s, vs, fs, n, o, b, e);
  int side = 0; /* Illinois: halve the stale end's excess when the same end moves twice */
  while (st == SPEED_FOUND && b[1] - b[0] > o->tolerance) {
    double v = b[1] - e[1] * (b[1] - b[0]) / (e[1] - e[0]);
    /* keep the new point strictly inside and the bracket shrinking by at least a quarter tolerance */
    double margin = 0.25 * o->tolerance;
    if (v < b[0] + margin) v = b[0] + margin;
    if (v > b[1] - margin) v = b[1] - margin;
    double ev = excess(&s, v);
    if (isnan(ev)) st = SPEED_FAILED;
    else if (ev > 0) {
      b[1] = v, e[1] = ev;
      if (side == 1) e[0] *= 0.5;
      side = 1;
    } else {
      b[0] = v, e[0] = ev;
      if (side == -1) e[1] *= 0.5;
      side = -1;
    }
  }
  if (evaluations) *evaluations = s.evaluations;
  *speed = st == SPEED_ABOVE_MAX ? NAN : b[0];
  return st;
}
