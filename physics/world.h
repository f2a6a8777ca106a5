/* physics/world.h: the Bullet realisation of the impact model, behind a C interface.
 *
 * Life cycle (as SUNDIALS'): phys_world_create once per worker thread (building Bullet's collision
 * configuration costs tens of milliseconds), phys_world_setup per scenario, phys_world_step until done,
 * phys_world_free. A world holds the state and scratch of one run; the phys_model stays read-only.
 *
 * Every body is a btRigidBody restricted to the x axis; none takes part in collision detection, so a step
 * is Bullet's step without its collision pipeline (gravity, the sequential-impulse solver, the positions
 * advanced by the new velocities). Every spring is a one-row Bullet constraint along x whose impulse bounds
 * are the spring-damper impulse of the state at the start of the step, so the solver applies exactly that:
 * a symplectic Euler (leapfrog) step, in which Bullet's velocities are those of the half steps. The damper
 * therefore takes the rate at the start of the step extrapolated from the last two half-step rates,
 * (3 r_now - r_before) / 2, which makes damping second-order accurate, while the step allows it
 * (phys_model_extrapolates_damping; else the latest rate). The pad is such a spring, re-parameterised before
 * each step from phys_pad_coefficients() and disabled while it is not pushing (unilateral); in the step it
 * starts to push, its impulse is weighted by the part of the step after contact (1/2 at a run's start, which
 * is contact: a Kelvin-Voigt pad's force jumps to d_D v there). Guide friction and the stop-mode drive are
 * one-row velocity motors against a static body, bounded by the friction force (Coulomb friction: the
 * static friction while the carrier sticks, the sliding one while it slides) or by the drive's force limit
 * (a torque-limited speed controller); they are solved after the springs, so one solver iteration is exact.
 * A front body (structured free PFMD, compliant mount) is a body of its own between spring and carrier
 * (or ground), joined by one more spring row.
 */
#ifndef PHYS_WORLD_H
#define PHYS_WORLD_H

#include "physics/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Bodies of the model, in the order of phys_state's arrays. */
enum { PHYS_DRIVE = 0, PHYS_LINK = 1, PHYS_BUMPER = 2, PHYS_CARRIER = 3, PHYS_FRONT = 4, PHYS_NBODY = 5 };

/* State after a step. A rigid robot reports its one body as both drive and link; a fixed PFMD reports
 * the carrier at rest; without a front body (phys_model_has_front) the front is reported as the carrier
 * (the spring's base either way: the load cell reads c_S (x_B - x_F)). */
typedef struct {
  double time;                  /* [s] */
  double position[PHYS_NBODY];  /* [m]; at first contact link and bumper are at 0, so compression = x_L - x_B */
  double velocity[PHYS_NBODY];  /* [m/s] */
  double friction_impulse;      /* [N s] impulse of the guide friction on the carrier during the step     */
  double drive_impulse;         /* [N s] impulse of the stop-mode drive on the drive body during the step */
  int pad_active;               /* 1 when the pad pushed during the step                                 */
  double pad_force;             /* [N] the pad's force at this state by its law, with the rate the next
                                   step takes                                                            */
  double pad_damping_force;     /* [N] damping part of the pad's force during the step (its energy loss is
                                   this times the change of compression)                                 */
  double joint_damping_force;   /* [N] damping part of the joint's force during the step, c_T times the
                                   rate of x_L - x_D it used                                              */
  double coupling_damping_force; /* [N] damping part of the front's coupling (or mount) force during the
                                   step, d_C times the rate of x_front - x_rest it used (x_rest 0 on the
                                   ground): times the change of x_front - x_rest, its energy loss        */
} phys_state;

typedef struct phys_world phys_world;

/* Creates an empty world; returns NULL on failure with a message in msg (may be NULL). */
phys_world *phys_world_create(char *msg, size_t msg_size);

/* Frees a world and everything in it; NULL is allowed. */
void phys_world_free(phys_world *world);

/* Builds the bodies and constraints of `model` at the start of a run (impactor approaching at
 * `model->speed`, `gap` [m] before contact; with gravity it starts slower and nearer so as to meet the
 * bumper at model->speed after gap / speed seconds) with step dt [s]; the world's clock starts at
 * start_time [s]. The model must outlive the run and have passed phys_model_check(). Returns PHYS_OK or an
 * error with a message. */
phys_status phys_world_setup(phys_world *world, const phys_model *model, double dt, double gap, double start_time,
                             int solver_iterations, char *msg, size_t msg_size);

/* Sets the velocity [m/s] the stop-mode drive aims at in the next step (with at most the model's
 * drive_force_limit); ignored in passive mode. */
void phys_world_set_drive_velocity(phys_world *world, double velocity);

/* Advances one step: re-parameterises the pad from the current state, lets Bullet step, and fills
 * *state (not NULL). Returns PHYS_OK or PHYS_ERR_ENGINE with a message. */
phys_status phys_world_step(phys_world *world, phys_state *state, char *msg, size_t msg_size);

/* Reads the current state without stepping. */
void phys_world_state(const phys_world *world, phys_state *state);

/* Benchmark floor: `steps` Bullet steps of the same bodies and constraints with no per-step update or
 * read-out. Returns PHYS_OK or PHYS_ERR_ENGINE. */
phys_status phys_world_step_engine_only(phys_world *world, long steps);

#ifdef __cplusplus
}
#endif

#endif
