/* physics/model.h: parameters of one impact scenario (read-only during a run) and the solver options.
 *
 * One axis, x positive in the robot's direction of motion (design.md §3). All quantities are SI.
 *
 *   drive m_D --c_T,d_T-- link m_L |pad c_D,d_D| bumper m_B --c_S-- base (fixed, or free carrier)
 *
 * and, when a device or study asks for structure (by default the base is rigid, as above):
 *   free:  bumper --c_S-- front m_F --c_C,d_C-- rest (carrier and weights, m_H - m_B - m_F) ~guide~
 *   fixed: bumper --c_S-- mount m_M --c_M,d_M-- ground
 *
 * Symbols of the seed, defined once here:
 *   m_D  drive-side mass of the robot (reflected motor and gear inertia at the contact point)
 *   m_L  link-side mass (arm at the contact point, payload and impactor)
 *   c_T  joint/transmission stiffness between drive and link, d_T its damping
 *   c_D  pad (damping material) stiffness, d_D pad damping
 *   m_B  bumper mass; c_S the PFMD spring that carries the bumper; the load cell measures c_S x compression
 *   m_H  mass of the human body part: the whole moving PFMD (bumper + carrier) weighs m_H when it is free
 *   m_F  front mass of a structured free PFMD: housing and load cell, which carry the spring; c_C, d_C its
 *        coupling to the rest (carrier and weights on the guides)
 *   m_M  mass of a compliant mount of the fixed PFMD; c_M, d_M its stiffness and damping to the ground
 */
#ifndef PHYS_MODEL_H
#define PHYS_MODEL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status of every physics call that can fail; 0 is success. */
typedef enum {
  PHYS_OK = 0,
  PHYS_ERR_INVALID = 1,   /* a parameter or option is out of range; the message names it */
  PHYS_ERR_NOMEM = 2,     /* an allocation failed */
  PHYS_ERR_ENGINE = 3     /* the physics engine raised an error (caught at the adapter boundary) */
} phys_status;

/* Force law of the pad. All are unilateral: the pad only pushes, so a negative force is cut to zero. */
typedef enum {
  PHYS_PAD_KELVIN_VOIGT = 0,  /* F = c_D d + d_D d'                 (d: compression, m)          */
  PHYS_PAD_HUNT_CROSSLEY = 1, /* F = c_D d^n + d_D d^n d'  with n = pad_exponent                  */
  PHYS_PAD_TABULATED = 2      /* F = F_qs(d) + eta / (2 pi f) k_t(d) d': F_qs the quasi-static curve, linear
                                 between the table's points (and past the last, along its last segment),
                                 k_t = dF_qs/dd its slope there, eta the loss factor at frequency f: a
                                 Kelvin-Voigt pad at every compression whose loss factor at f is eta        */
} phys_pad_law;

/* Most points of a tabulated pad curve. */
#define PHYS_PAD_TABLE_MAX 16

/* What the robot's drive does after contact. */
typedef enum {
  PHYS_DRIVE_PASSIVE = 0,  /* no motor force after contact (the seed's simplified model)              */
  PHYS_DRIVE_STOP = 1      /* a cobot's force-monitoring stop: the drive's speed controller holds the speed;
                              the contact force is compared with the threshold once every controller cycle,
                              at the worst phase of the cycle (physics/stop_phase.h: the latest trip);
                              after the reaction time the controller ramps the speed down at the braking
                              deceleration and then holds still. The motor force on the drive (m_D, which
                              moves the link only through c_T) never exceeds drive_force_limit, so the drive
                              lags the ramp when the contact pushes harder: never a rigid servo          */
} phys_drive_mode;

/* Parameters of one impact. Fill with phys_model_default(), then set what differs. */
typedef struct {
  /* robot */
  double drive_mass;          /* m_D [kg]; 0 means a rigid robot: one body of mass link_mass           */
  double link_mass;           /* m_L [kg] (the whole apparent mass m_R when drive_mass is 0)          */
  double joint_stiffness;     /* c_T [N/m]; unused when drive_mass is 0                                */
  double joint_damping;       /* d_T [N s/m]                                                           */
  double speed;               /* v [m/s], speed of drive and link at first contact                    */
  phys_drive_mode drive;
  double force_threshold;     /* [N] contact force that trips the stop (drive STOP)                    */
  double reaction_time;       /* [s] from trip to the start of braking                                 */
  double brake_deceleration;  /* [m/s^2] of the drive's speed ramp while braking                      */
  double controller_cycle;    /* [s] the threshold is checked once a cycle, at an unknown phase: the model
                                 trips at the worst one (stop_phase.h); 0: continuously, no delay       */
  double drive_force_limit;   /* [N] largest motor force at the contact point (joint torque limits over their
                                 lever arms): bounds holding the speed, braking and holding at rest      */
  /* pad */
  phys_pad_law pad_law;
  double pad_stiffness;       /* c_D [N/m] (Kelvin-Voigt) or [N/m^n] (Hunt-Crossley)                   */
  double pad_damping;         /* d_D [N s/m] (Kelvin-Voigt) or [N s/m^(n+1)] (Hunt-Crossley)          */
  double pad_exponent;        /* n of Hunt-Crossley [-]; unused by Kelvin-Voigt                        */
  int pad_table_count;        /* tabulated: points of the curve, 2 ... PHYS_PAD_TABLE_MAX                */
  double pad_table_compression[PHYS_PAD_TABLE_MAX]; /* [m] tabulated: from 0, increasing             */
  double pad_table_force[PHYS_PAD_TABLE_MAX];       /* [N] tabulated: quasi-static, from 0, increasing */
  double pad_loss_factor;     /* eta [-] tabulated: loss factor                                        */
  double pad_loss_frequency;  /* f [Hz] tabulated: the frequency eta holds at                          */
  /* PFMD */
  double bumper_mass;         /* m_B [kg]                                                              */
  double spring_stiffness;    /* c_S [N/m]                                                             */
  double free_mass;           /* m_H [kg] of the whole moving PFMD; 0 means the PFMD is fixed (clamped) */
  double guide_friction;      /* [N] Coulomb friction of the free carrier on its guide while it slides */
  double guide_static_friction; /* [N] ... and to break it away from rest: the larger of this and
                                 guide_friction (0, the default: the same as sliding)                   */
  double front_mass;          /* m_F [kg] free PFMD with coupling_stiffness > 0: part of m_H carrying the spring */
  double coupling_stiffness;  /* c_C [N/m] front to rest; 0 (default): rigid, front and rest one body   */
  double coupling_damping;    /* d_C [N s/m]                                                           */
  double mount_mass;          /* m_M [kg] fixed PFMD with mount_stiffness > 0: the mount that carries it  */
  double mount_stiffness;     /* c_M [N/m] mount to ground; 0 (default): rigid, the spring on the ground */
  double mount_damping;       /* d_M [N s/m]                                                           */
  /* environment */
  double gravity;             /* [m/s^2] along +x (the impact direction): a drop test's weight; 0 by default.
                                 It acts on the robot's bodies (drive and link) only: the PFMD's own weight
                                 just shifts its linear spring's equilibrium, which a tared load cell hides */
} phys_model;

/* Largest dt x (fastest damping rate, phys_model_max_damping_rate) + (dt x fastest frequency bound)^2 / 4
 * at which a run extrapolates its dampers' rates to the start of each step (second-order damping, see
 * world.h). The extrapolated scheme is stable below 1 on that measure and damps fast modes as the model
 * does up to about 0.9; above the limit a run takes the latest rate (first order, stable to dt x rate 1). */
#define PHYS_EXTRAPOLATED_DAMPING_LIMIT 0.8

/* The automatic step (phys_model_step, model.c states its error model): it spends this fraction of
 * options->accuracy on each error it bounds, ... */
#define PHYS_STEP_SAFETY 0.5
/* ... takes at least this many steps per radian of every mode, ... */
#define PHYS_STEP_MODE_RESOLUTION 1.0
/* ... keeps dt x fastest damping rate + (dt x fastest frequency bound)^2 / 4 at most this (below
 * PHYS_EXTRAPOLATED_DAMPING_LIMIT), and weighs the errors of the bumper's transient at contact, of a
 * ripple's amplitude, of a ripple's phase and of the stop drive's trip with these constants (fitted to the
 * RK4 reference). */
#define PHYS_STEP_DAMPING_LIMIT 0.7
#define PHYS_STEP_K_SPIKE 0.12
#define PHYS_STEP_K_RIPPLE 1.0
#define PHYS_STEP_K_PHASE 0.3
#define PHYS_STEP_K_TRIP 0.01

/* Most modes of the contact: drive, link, bumper, front or mount, carrier. */
#define PHYS_MAX_MODES 5

/* The natural modes of the contact linearised with the pad pushing (phys_model_modes), slowest first:
 * the slowest is the impact itself; the rigid motion of a free PFMD is left out. */
typedef struct {
  int count;
  double frequency[PHYS_MAX_MODES]; /* [rad/s] */
  double decay[PHYS_MAX_MODES];     /* [1/s] amplitude decay rate of each mode by the model's dampers */
  double load_share[PHYS_MAX_MODES]; /* [-] the mode's load-cell amplitude after contact (undamped, from the
                                        robot's speed) over the slowest mode's */
} phys_modes;

/* When a run ends. */
typedef enum {
  PHYS_STOP_AFTER_CONTACT = 0,  /* after separation, once the load cell has relaxed (below onset_fraction of the
                                   peak) or the bumper stayed apart for a bumper period (or at rest, or at
                                   max_duration): the whole contact, every feature, the whole trace */
  PHYS_STOP_FEATURES_CERTAIN = 1 /* as soon as the peak, its time, t0, p and p_app are certain: the load has
                                   passed its peak and an energy bound shows no later load can reach it (with
                                   a device, also two of its samples after the peak). The trace ends there;
                                   contact_end and contact_duration are NaN unless the contact ended before.
                                   A stop drive or gravity feeds energy in, so those runs end as
                                   AFTER_CONTACT does */
} phys_stop_rule;

/* How a run is computed. Fill with phys_options_default(). */
typedef struct {
  double dt;               /* [s] simulation step; 0 picks one for `accuracy` from the contact's modes  */
  double accuracy;         /* with dt = 0: relative error of the peak force and of p the step aims at [-] */
  double dt_max;           /* [s] with dt = 0: the largest step chosen (a safety net)                  */
  double approach_time;    /* [s] contact is this long after the trace's start, so t0 lies in the trace
                              (the approach is free flight: its zero samples are not stepped)         */
  double max_duration;     /* [s] a run stops here at the latest (warning PHYS_WARN_TIME_LIMIT)         */
  double settle_time;      /* [s] drive STOP: once at rest and past the peak, stop after this long      */
  double onset_fraction;   /* contact start t0: first crossing of onset_fraction x peak force [-]       */
  double onset_force;      /* [N] ... or of this force, whichever is larger                            */
  int solver_iterations;   /* Bullet sequential-impulse iterations; 1 is exact (world.h): every spring row
                              applies a fixed impulse and the motor rows come after them              */
  phys_stop_rule stop;     /* when the run ends (default PHYS_STOP_AFTER_CONTACT)                      */
} phys_options;

/* Fills *model with the documented defaults: a rigid 10 kg robot at 0.3 m/s on a fixed PFMD with a
 * 25 N/mm spring, an illustrative Kelvin-Voigt pad and a 0.1 kg bumper, a rigid base; the stop drive (when
 * chosen) with a 2 ms cycle, 10 ms reaction, 10 m/s^2 and 400 N. model must not be NULL. */
void phys_model_default(phys_model *model);

/* Words on what results of `drive` cannot be sure of, for every output that shows them; NULL when there is
 * nothing to say (the passive drive). The stop drive trips at the worst phase of the controller's cycle
 * (physics/stop_phase.h), which a real test does not fix: a test trips up to a cycle earlier. */
const char *phys_drive_caveat(phys_drive_mode drive);

/* Fills *options with the defaults (automatic step for an accuracy of 1e-3, at most 2e-3 s; the run goes
 * on until the contact is over). */
void phys_options_default(phys_options *options);

/* Checks model and options; returns PHYS_OK, or PHYS_ERR_INVALID with one line in msg (may be NULL)
 * naming the value and why it is wrong. */
phys_status phys_model_check(const phys_model *model, const phys_options *options, char *msg,
                             size_t msg_size);

/* Upper bound [rad/s] on the highest natural frequency of the contact (Gershgorin bound of M^-1 K). */
double phys_model_max_frequency(const phys_model *model);

/* Upper bound [1/s] on the rate d (1/m_i + 1/m_j) of the model's dampers: an explicit step must stay
 * well below its inverse. */
double phys_model_max_damping_rate(const phys_model *model);

/* The contact's natural modes into *modes (neither may be NULL): frequencies and decay rates of the chain
 * drive-link-bumper-carrier with the pad at its reference stiffness (the tangent at twice the depth that
 * absorbs the robot's energy for Hunt-Crossley). */
void phys_model_modes(const phys_model *model, phys_modes *modes);

/* 1 when a run of `model` at step dt [s] extrapolates its dampers' rates (second order), else 0. */
int phys_model_extrapolates_damping(const phys_model *model, double dt);

/* The step a run uses: options->dt, or when that is 0 the automatic choice: the largest step whose
 * estimated errors of the peak and of p stay within options->accuracy, from the contact's modes (the
 * impact's period, and each faster mode's period and how much of it survives to the peak) and its
 * dampers (model.c states the error model), at most options->dt_max. */
double phys_model_step(const phys_model *model, const phys_options *options);

/* 1 when the spring's base is a body of its own (front of a free PFMD, or a compliant mount), else 0. */
int phys_model_has_front(const phys_model *model);

/* Mass [kg] of the body the free PFMD's guide carries: m_H - m_B (- m_F with a front); 0 when fixed. */
double phys_model_carrier_mass(const phys_model *model);

/* Mass [kg] of the spring's base body (m_F or m_M), 0 without one. */
double phys_model_front_mass(const phys_model *model);

/* Stiffness [N/m] and damping [N s/m] joining the spring's base body to the rest or the ground (c_C, d_C or
 * c_M, d_M); both 0 without one. Neither pointer may be NULL. */
void phys_model_front_coupling(const phys_model *model, double *stiffness, double *damping);

/* Total moving mass of the robot, m_D + m_L [kg]. */
double phys_model_robot_mass(const phys_model *model);

/* The pad force for compression d [m] and its rate [m/s] by the model's law, cut at zero. */
double phys_pad_force(const phys_model *model, double compression, double rate);

/* The pad law linearised at compression d [m] and rate [m/s]: sets *stiffness [N/m] and *damping
 * [N s/m] so that stiffness*d + damping*rate is the pad force. Returns 1 while the pad pushes (force > 0),
 * else 0 with both set to 0. Neither pointer may be NULL. */
int phys_pad_coefficients(const phys_model *model, double compression, double rate, double *stiffness,
                          double *damping);

/* Elastic energy [J] stored in the pad at compression d [m] (0 when d <= 0). */
double phys_pad_energy(const phys_model *model, double compression);

/* Compression [m] of a tabulated pad's last point (beyond it the curve is extrapolated), INFINITY for the
 * other laws. */
double phys_pad_table_end(const phys_model *model);

#ifdef __cplusplus
}
#endif

#endif
