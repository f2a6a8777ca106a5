/* explorer/sweep/speed_search.h: the speed at which a peak force reaches a limit, by bracketing root finding
 * on simulated forces (not read off a coarse grid), or, where the force is exactly proportional to the
 * speed (physics/linearity.h), from one simulated point. */
#ifndef EXPLORER_SPEED_SEARCH_H
#define EXPLORER_SPEED_SEARCH_H

#include <stddef.h>

/* Peak force [N] at speed [m/s] by some method; sets *ok to 0 when the force cannot be had there. */
typedef double (*speed_force_fn)(void *context, double speed, int *ok);

/* How to search. Fill with speed_search_options_default(). */
typedef struct {
  double tolerance;   /* [m/s] the answer lies at most this far below the true speed (default 0.5 mm/s) */
  double max_speed;   /* [m/s] no speed above this is tried (default 5 m/s)                             */
  int max_evaluations;/* force evaluations at most (default 40)                                        */
  int linear;         /* 1: force(v) is exactly proportional to v (phys_model_is_linear_in_speed), so the
                         crossing is v0 limit / force(v0) from one point, a known one or one evaluation at
                         0.1 m/s; the known points must agree on force / speed to SPEED_LINEAR_AGREEMENT,
                         else the root finding decides (default 0)                                     */
} speed_search_options;

/* How closely [-, relative] the known points of a linear search must agree on force / speed (rounding
 * over a run is about 1e-13), and the share the answer is taken below the proportional crossing, so that
 * it never exceeds the true one, as the root finding's never does. */
#define SPEED_LINEAR_AGREEMENT 1e-10
#define SPEED_LINEAR_MARGIN 1e-9

/* Outcome of a search. */
typedef enum {
  SPEED_FOUND = 0,       /* speed holds the permissible speed                                         */
  SPEED_ABOVE_MAX = 1,   /* the force stays below the limit up to max_speed                             */
  SPEED_FAILED = 2       /* an evaluation failed, or the search did not converge                        */
} speed_search_status;

/* The defaults: 0.5 mm/s, 5 m/s, 40 evaluations, root finding. */
void speed_search_options_default(speed_search_options *options);

/* Finds the speed where force(v) = limit for a force that grows with speed and is 0 at v = 0. `known`
 * holds n already computed (speed, force) pairs, sorted by speed, to bracket from (n may be 0). The
 * answer is the lower end of a bracket narrower than the tolerance, so it never exceeds the true
 * crossing (with options->linear: the proportional crossing less SPEED_LINEAR_MARGIN of it). Sets *speed
 * [m/s] and *evaluations (may be NULL). */
speed_search_status speed_search(speed_force_fn force, void *context, double limit, const double *known_speed,
                                 const double *known_force, size_t n, const speed_search_options *options,
                                 double *speed, int *evaluations);

#endif
