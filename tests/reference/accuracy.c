/* tests/reference/accuracy.c: a phys_simulate run against the RK4 reference (see accuracy.h). */
#include "tests/reference/accuracy.h"

#include <stdio.h>

#include "tests/reference/rk4.h"

int ref_accuracy_run(phys_world *w, const phys_model *m, const phys_options *o, ref_accuracy *a, char *msg,
                     size_t size) {
  phys_result r = {0};
  phys_trace ref = {0};
  int status = -1;
  if (phys_simulate(w, m, o, NULL, &r, msg, size) != PHYS_OK) goto done;
  ref_options ro;
  ref_options_default(&ro);
  ro.gap = m->speed * o->approach_time;
  ro.duration = r.features.peak_time + 3e-3;
  if (ref_rk4_simulate(m, &ro, &ref, NULL, NULL, NULL) != 0) {
    if (msg) snprintf(msg, size, "the RK4 reference failed");
    goto done;
  }
  if (phys_trace_analyse(&ref, o, &a->reference, msg, size) != PHYS_OK) goto done;
  a->run = r.features;
  a->peak_error = r.features.peak_force / a->reference.peak_force - 1;
  a->momentum_error = r.features.momentum / a->reference.momentum - 1;
  a->peak_time_error = r.features.peak_time - a->reference.peak_time;
  a->reference_momentum_from_contact = phys_trace_integral(&ref, o->approach_time, a->reference.peak_time);
  a->dt = r.dt;
  a->steps = r.steps;
  a->warnings = r.warnings;
  status = 0;
done:
  phys_result_free(&r);
  phys_trace_free(&ref);
  return status;
}
