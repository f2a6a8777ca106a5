/* explorer/sweep/speed_search.h: the speed at which a peak force reaches a limit, by bracketing root finding
 * on simulated forces (not read off a coarse grid). */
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
} speed_search_options;

/* Outcome of a search. */
typedef enum {
  SPEED_FOUND = 0,       /* speed holds the permissible speed                                         */
  SPEED_ABOVE_MAX = 1,   /* the force stays below the limit up to max_speed                             */
  SPEED_FAILED = 2       /* an evaluation failed, or the search did not converge                        */
} speed_search_status;

/* The defaults: 0.5 mm/s, 5 m/s, 40 evaluations. */
void speed_search_options_default(speed_search_options *options);

/* Finds the speed where force(v) = limit for a force that grows with speed and is 0 at v = 0. `known`
 * holds n already computed (speed, force) pairs, sorted by speed, to bracket from (n may be 0). The
 * answer is the lower end of a bracket narrower than the tolerance, so it never exceeds the true
 * crossing. Sets *speed [m/s] and *evaluations (may be NULL). */
speed_search_status speed_search(speed_force_fn force, void *context, double limit, const double *known_speed,
                                 const double *known_force, size_t n, const speed_search_options *options,
                                 double *speed, int *evaluations);

#endif
