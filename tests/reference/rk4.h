/* tests/reference/rk4.h: an independent reference integrator of the impact model, an oracle for the tests.
 *
 * Classic fixed-step fourth-order Runge-Kutta of the equations of motion of design.md §3, written from the
 * documented force laws in physics/model.h and sharing no code with physics/ beyond the phys_model struct
 * (the input) and phys_trace (the output storage). No Bullet, no phys_pad_force.
 *
 *   drive m_D --c_T,d_T-- link m_L |pad c_D,d_D unilateral| bumper m_B --c_S-- carrier (fixed or free)
 *
 * Coordinates (x positive in the robot's direction of motion): at first contact link and bumper are both
 * at 0; pad compression d = x_L - x_B (the pad pushes only while d > 0, with force max(0, law(d, d')));
 * spring compression s = x_B - x_C with the carrier's rest position at 0; the load cell reads c_S s.
 * The joint spring is relaxed at the start (x_D = x_L), drive and link both move at the model's speed.
 *
 * Guide friction of the free carrier (mass m_H - m_B) is Coulomb friction regularised as
 * F tanh(v_C / friction_speed), or omitted when friction_speed is 0 (or guide_friction is 0).
 *
 * A structured PFMD (coupling_stiffness > 0 on a free one, mount_stiffness > 0 on a fixed one) has a front
 * body between spring and carrier (or ground): x_F, joined to the carrier (or the ground, at 0) by its
 * stiffness and damping; the load cell then reads c_S (x_B - x_F). Static friction is not modelled.
 *
 * Drive STOP is a torque-limited servo on the drive body (the single body of a rigid robot): it follows a
 * speed profile (the model's speed; after the trip - at the worst phase of the controller's cycle: when
 * the times at or above the threshold cover the whole cycle - and reaction_time a ramp down at
 * brake_deceleration; then rest) with the force that keeps the body on it, while that stays within
 * drive_force_limit; beyond, it pushes with the limit towards the profile until the body is back at the
 * profile's speed. The energy balance is not computed in STOP mode.
 */
#ifndef TESTS_REFERENCE_RK4_H
#define TESTS_REFERENCE_RK4_H

#include "physics/model.h"
#include "physics/trace.h"

/* Which force trips the stop drive's threshold. */
typedef enum {
  REF_TRIP_PAD = 0,       /* the contact force on the robot (pad force) */
  REF_TRIP_LOAD_CELL = 1  /* the load-cell force c_S s */
} ref_trip_force;

/* How the reference run is computed. Fill with ref_options_default(). */
typedef struct {
  double dt;               /* [s] RK4 step (adjusted down so that sample_interval is a whole number of steps) */
  double sample_interval;  /* [s] spacing of the output samples */
  double duration;         /* [s] the run covers [0, duration] */
  double gap;              /* [m] distance between impactor and bumper at t = 0 */
  double friction_speed;   /* [m/s] regularisation speed of Coulomb friction; 0 omits friction */
  double stop_after_separation; /* [s] > 0: end this long after the pad separated (after the peak); 0: run to duration */
  ref_trip_force trip;     /* drive STOP: which force trips */
} ref_options;

/* Summary of a reference run. */
typedef struct {
  double energy_error;        /* passive: max |E(t) - E0| / E0 with E = kinetic + elastic + dissipated */
  double max_pad_compression; /* [m] */
  double contact_time;        /* [s] first time d > 0 */
  double separation_time;     /* [s] first time d <= 0 after contact (NaN if never) */
  double trip_time;           /* [s] drive STOP: when the threshold tripped (NaN if never) */
  double end_time;            /* [s] */
  double position[4];         /* final state, indexed drive, link, bumper, carrier [m] */
  double velocity[4];         /* [m/s] (a rigid robot reports its body as drive and link) */
  double dissipated;          /* [J] energy dissipated by dampers and friction */
  long steps;
} ref_result;

/* Fills *options: dt 1e-6 s, samples every 1e-5 s, 0.2 s, 1 mm gap, friction regularised at 1e-4 m/s. */
void ref_options_default(ref_options *options);

/* Integrates `model` and appends the load-cell force c_S s at every sample time to `load_cell` (cleared
 * first). carrier_velocity and pad_force (either may be NULL) get the carrier's velocity [m/s] and the pad
 * force [N] at the same times. result may be NULL. Returns 0, or -1 on invalid input or allocation
 * failure. */
int ref_rk4_simulate(const phys_model *model, const ref_options *options, phys_trace *load_cell,
                     phys_trace *carrier_velocity, phys_trace *pad_force, ref_result *result);

#endif
