/* physics/stop_phase.h: when a cobot's force-monitoring stop trips, in the worst case over the phase of its
 * controller's cycle.
 *
 * The controller compares the contact force with its threshold once every cycle T. Where in the cycle the
 * contact begins is not known (a real test does not fix it, it is uniform), so the model takes the worst
 * case: the latest trip over every phase. A check at phase x (times x, x + T, x + 2T, ... after the cycle's
 * origin) has seen the threshold once one of its times fell where the force was at or above it; the worst
 * phase trips when no phase is left that has not, i.e. when the times at which the force was at or above the
 * threshold, taken modulo T, cover the whole cycle. For a force that rises through the threshold at t_c and
 * stays above, that is t_c + T; a short transient above it (a bumper's first knock) covers only its own
 * share of the cycle and trips nothing alone. The trip so found moves continuously with the force history,
 * so the peak force is continuous in the impact speed (a fixed phase makes it a sawtooth: the trip jumps by
 * a cycle where a crossing passes a check).
 *
 * Kept as the uncovered phases: disjoint gaps of [0, T), sorted. */
#ifndef PHYS_STOP_PHASE_H
#define PHYS_STOP_PHASE_H

#ifdef __cplusplus
extern "C" {
#endif

#define STOP_PHASE_GAPS 16

typedef struct {
  double cycle;                 /* T [s] > 0 */
  double origin;                /* [s] the time of phase 0 (any fixed time: the contact's start) */
  int gaps;                     /* uncovered phases: [lo[i], hi[i]) in [0, T), sorted and disjoint */
  double lo[STOP_PHASE_GAPS], hi[STOP_PHASE_GAPS];
} stop_phase;

/* Starts with every phase uncovered. cycle > 0 [s]; s must not be NULL. */
void stop_phase_init(stop_phase *s, double cycle, double origin);

/* The force was at or above the threshold over the times [a, b] (a <= b, in order of calls); returns the
 * worst phase's trip time [s] when that covers the last uncovered phase, else NAN. */
double stop_phase_cover(stop_phase *s, double a, double b);

/* The part [a, b] of the step from (t0, f0) to (t1, f1) in which the force, linear between them, is at or
 * above `threshold`; returns 0 when there is none. */
int stop_phase_above(double t0, double f0, double t1, double f1, double threshold, double *a, double *b);

#ifdef __cplusplus
}
#endif

#endif
