/* physics/stop_phase.c: the worst phase's trip of a cycled force check (stop_phase.h). */
#include "physics/stop_phase.h"

#include <math.h>

/* A gap narrower than this share of the cycle counts as covered: rounding of the phases, not a phase. */
#define STOP_PHASE_EPS 1e-9

void stop_phase_init(stop_phase *s, double cycle, double origin) {
  *s = (stop_phase){.cycle = cycle, .origin = origin, .gaps = 1, .lo = {0}, .hi = {cycle}};
}

/* Keeps at most STOP_PHASE_GAPS gaps: joins the two neighbours with the least covered between them, which
 * uncovers it - a later trip, on the safe side. */
static void keep_capacity(stop_phase *s, int n, double *lo, double *hi) {
  while (n > STOP_PHASE_GAPS) {
    int k = 0;
    for (int i = 1; i + 1 < n; i++)
      if (lo[i + 1] - hi[i] < lo[k + 1] - hi[k]) k = i;
    hi[k] = hi[k + 1];
    for (int i = k + 1; i + 1 < n; i++) lo[i] = lo[i + 1], hi[i] = hi[i + 1];
    n--;
  }
  s->gaps = n;
  for (int i = 0; i < n; i++) s->lo[i] = lo[i], s->hi[i] = hi[i];
}

/* Covers the phases [from, to) of the cycle, passed from time `at` on (phase `from` at time `at`); *last is
 * raised to the time the last uncovered phase among them was passed. */
static void cover_phases(stop_phase *s, double from, double to, double at, double *last) {
  double lo[2 * STOP_PHASE_GAPS], hi[2 * STOP_PHASE_GAPS], eps = STOP_PHASE_EPS * s->cycle;
  int n = 0;
  for (int i = 0; i < s->gaps; i++) {
    double o0 = fmax(s->lo[i], from), o1 = fmin(s->hi[i], to);
    if (!(o1 > o0)) {
      lo[n] = s->lo[i], hi[n++] = s->hi[i];
      continue;
    }
    *last = fmax(*last, at + (o1 - from));
    if (o0 - s->lo[i] > eps) lo[n] = s->lo[i], hi[n++] = o0;
    if (s->hi[i] - o1 > eps) lo[n] = o1, hi[n++] = s->hi[i];
  }
  keep_capacity(s, n, lo, hi);
}

double stop_phase_cover(stop_phase *s, double a, double b) {
  if (s->gaps == 0 || !(b > a)) return NAN;
  double cycle = s->cycle, span = fmin(b - a, cycle), last = a;
  double p = fmod(a - s->origin, cycle);
  if (p < 0) p += cycle;
  cover_phases(s, p, fmin(p + span, cycle), a, &last);
  if (p + span > cycle) cover_phases(s, 0, p + span - cycle, a + (cycle - p), &last);
  return s->gaps == 0 ? last : NAN;
}

int stop_phase_above(double t0, double f0, double t1, double f1, double threshold, double *a, double *b) {
  int in0 = f0 >= threshold, in1 = f1 >= threshold;
  if (!in0 && !in1) return 0;
  *a = t0, *b = t1;
  if (in0 && in1) return 1;
  double crossing = t0 + (threshold - f0) / (f1 - f0) * (t1 - t0); /* f0 != f1: one side in, one out */
  if (in1) *a = crossing;
  else *b = crossing;
  return 1;
}
