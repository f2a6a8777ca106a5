/* physics/linearity.h: when a run's forces scale exactly with the impact speed, so that one simulation
 * gives the speed at which the peak reaches any limit.
 *
 * A run is linear in v when every state it passes through at speed s v is s times the state at v, and
 * every feature of its analysed trace too. That holds when
 * - every force law is linear and homogeneous: a Kelvin-Voigt pad (its unilateral cut, c_D d + d_D d' <= 0,
 *   and its weight in the step it starts to push are scale-invariant), linear springs and dampers (joint,
 *   PFMD spring, a structured free body's coupling, a compliant mount); not Hunt-Crossley or tabulated
 *   pads, whose stiffness depends on the depth;
 * - nothing pushes with a force of its own: the drive is passive (a stop drive trips at an absolute force
 *   threshold and brakes at a fixed deceleration under a force limit), no gravity, and a free PFMD has no
 *   guide friction (a Coulomb force of fixed size; a fixed PFMD has no guide, so its friction is moot);
 * - the step does not depend on v: a fixed options->dt, or the automatic step, which reads the speed only
 *   through the pad's reference depth (Hunt-Crossley, tabulated) and the stop drive; checked here anyway
 *   (the step at 0.1 and 1 m/s must agree), so that a later change to phys_model_step cannot slip by;
 * - the run ends independently of v: the end rules compare the load with fractions of its peak, times with
 *   fixed spans, and the feature stop's energy bound (which scales with v) with the peak; only the stop
 *   drive's rest time is absolute, and it is excluded above. A run that ends one step earlier or later
 *   after the peak has the same peak, t0 and p;
 * - the analysis is scale-invariant: the onset threshold a fraction of the peak (options->onset_force 0),
 *   and the simulation's own trace analysed: a device's recording clips at its range and adds noise of a
 *   fixed size (its sampling alone would be time-invariant).
 * Then the peak force and p of fixed and free tests scale with v, m_R* = p / v does not change, and the
 * converted forces (seed Eq. 2.1) scale with v too. In floating point the scaling holds to rounding
 * (about 1e-13 relative over a run: tests/test_linear_speed.c). */
#ifndef PHYS_LINEARITY_H
#define PHYS_LINEARITY_H

#include "physics/device.h"
#include "physics/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 1 when a run of `model` with `options` (neither NULL; model->speed is not read) has a peak force and p
 * exactly proportional to the impact speed, its trace analysed as `analysed` records it (NULL: the
 * simulation's own trace); else 0, with *why (may be NULL) set to a static phrase naming the first reason
 * ("the stop drive trips at a force threshold", ...), NULL when linear. */
int phys_model_is_linear_in_speed(const phys_model *model, const phys_options *options,
                                  const phys_device *analysed, const char **why);

#ifdef __cplusplus
}
#endif

#endif
