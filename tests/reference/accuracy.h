/* tests/reference/accuracy.h: one phys_simulate run against the RK4 reference of the same impact.
 *
 * The reference (rk4.h: dt 1e-6 s, samples every 1e-5 s) starts o->approach_time before contact, as the
 * run's trace does, and its load-cell trace is analysed with the run's onset rule, so that both give t0,
 * the peak and p the same way. It runs to 3 ms past the run's peak.
 */
#ifndef TESTS_REFERENCE_ACCURACY_H
#define TESTS_REFERENCE_ACCURACY_H

#include <stddef.h>

#include "physics/simulate.h"

/* A run, its reference, and the run's errors. */
typedef struct {
  phys_trace_features run, reference;
  double peak_error;      /* run / reference - 1 of the peak force [-] */
  double momentum_error;  /* ... of p [-] */
  double peak_time_error; /* run - reference [s] */
  double reference_momentum_from_contact; /* [N s] the reference's p from first contact to its peak */
  double dt;              /* [s] the run's step */
  long steps;
  unsigned warnings;
} ref_accuracy;

/* Runs `model` with `options` in `world` and its RK4 reference into *a (none may be NULL). Returns 0, or
 * -1 with a message in msg (may be NULL) when either fails. */
int ref_accuracy_run(phys_world *world, const phys_model *model, const phys_options *options, ref_accuracy *a,
                     char *msg, size_t msg_size);

#endif
