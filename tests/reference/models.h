/* tests/reference/models.h: the impacts the physics tests run, and closed forms they check against.
 * Every filler starts from phys_model_default(); none of the arguments may be NULL. */
#ifndef TESTS_REFERENCE_MODELS_H
#define TESTS_REFERENCE_MODELS_H

#include "physics/model.h"
#include "physics/trace.h"
#include "physics/world.h"

/* Undamped rigid robot of mass `mass` [kg] at v [m/s] on a pad and spring in series of effective stiffness
 * k [N/m] (pad = pad_ratio x spring, so c_S = k (1 + r) / r and c_D = k (1 + r)), bumper = bumper_ratio x
 * the reduced mass of the impact (m for a fixed PFMD, m m_H / (m + m_H) for a free one, free_mass > 0),
 * no friction. */
void model_series(phys_model *m, double mass, double k, double free_mass, double v, double bumper_ratio,
                  double pad_ratio);

/* Relative amplitude of the bumper's ripple on the load cell for model_series: omega / omega_B, with
 * omega = sqrt(k / mu) and omega_B = sqrt((c_D + c_S) / m_B) (the bumper starts at rest while its
 * quasi-static speed is c_D / (c_D + c_S) v). */
double model_ripple_amplitude(double bumper_ratio, double pad_ratio);

/* A two-mass robot (m_D 4 kg, m_L 6 kg, c_T 500 N/mm, d_T 100 N s/m) at 0.3 m/s on a fixed PFMD (Kelvin-Voigt
 * pad 100 N/mm, 200 N s/m, bumper 0.2 kg, spring 25 N/mm). */
void model_two_mass(phys_model *m);

/* Turns m's pad into a Hunt-Crossley pad (n 1.5, c_D 1.5e6 N/m^1.5, d_D 1e6 N s/m^2.5). */
void model_hunt_crossley(phys_model *m);

/* Mechanical energy [J] (kinetic + elastic) of positions x [m] and velocities v [m/s], indexed as
 * phys_state's, from the documented laws (not physics/ code). */
double model_mechanical_energy(const phys_model *m, const double *x, const double *v);

/* Largest load [N] of a trace, at time *at [s] (at may be NULL); a fine reference trace's is its peak. */
double model_trace_max(const phys_trace *trace, double *at);

/* RMS [N] of run - reference over the reference's samples in [t_from, t_to] (the run interpolated
 * linearly), with their number in *count (not NULL). */
double model_rms_difference(const phys_trace *run, const phys_trace *reference, double t_from, double t_to,
                            size_t *count);

/* Frequencies [rad/s] of a rigid robot m_L on pad c_D, bumper m_B, spring c_S of a fixed PFMD, undamped:
 * the roots of m_L m_B w^4 - (c_D m_B + (c_D + c_S) m_L) w^2 + c_D c_S = 0. */
void model_rigid_modes(const phys_model *m, double *slow, double *fast);

/* The feature stop's cases: 0 two-mass fixed, 1 the same free 17 kg, 2 free 40 kg with 2 N friction (the
 * robot moves back), 3 the default model free 4.4 kg — each ends early (the first MODEL_STOP_BOUNDED) —
 * then 4 the default model with the stop drive and 5 with gravity, which end as the whole contact. */
#define MODEL_STOP_CASES 6
#define MODEL_STOP_BOUNDED 4
void model_stop_case(int i, phys_model *m);

/* Creates the one world a test program steps (building Bullet's configuration is costly); returns it, or
 * NULL after printing why to stderr. */
phys_world *model_world_create(void);
#endif
