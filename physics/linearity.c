/* physics/linearity.c: the conditions under which a run scales exactly with the impact speed
 * (physics/linearity.h gives the reasons). */
#include "physics/linearity.h"

#include <math.h>

/* The automatic step at two speeds a decade apart agree (a fixed step does trivially). */
static int step_independent_of_speed(const phys_model *m, const phys_options *o) {
  if (o->dt > 0) return 1;
  phys_model slow = *m, fast = *m;
  slow.speed = 0.1;
  fast.speed = 1.0;
  double a = phys_model_step(&slow, o), b = phys_model_step(&fast, o);
  return fabs(a - b) <= 1e-12 * fmax(a, b);
}

/* The first reason a run is not linear in the speed, NULL when there is none. */
static const char *nonlinearity(const phys_model *m, const phys_options *o, const phys_device *analysed) {
  if (m->drive != PHYS_DRIVE_PASSIVE) return "the stop drive trips at a force threshold";
  if (m->gravity != 0) return "gravity is a force of fixed size";
  if (m->pad_law != PHYS_PAD_KELVIN_VOIGT) return "the pad's stiffness depends on its depth";
  if (m->free_mass > 0 && (m->guide_friction != 0 || m->guide_static_friction != 0))
    return "the guide's friction is a force of fixed size";
  if (o->onset_force > 0) return "the onset threshold is an absolute force";
  if (analysed) return "a device's recording clips at its range and adds noise of fixed size";
  if (!step_independent_of_speed(m, o)) return "the automatic step depends on the speed";
  return NULL;
}

int phys_model_is_linear_in_speed(const phys_model *m, const phys_options *o, const phys_device *analysed,
                                  const char **why) {
  const char *reason = nonlinearity(m, o, analysed);
  if (why) *why = reason;
  return reason == NULL;
}
