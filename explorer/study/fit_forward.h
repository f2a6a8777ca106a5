/* explorer/study/fit_forward.h: the forward model of `pfmd-explorer fit` — the physics scenario as the C
 * callback fit/ asks for (fit_model_fn), so that fitted values mean in `fit` what they mean in `sweep`.
 *
 * The model parameters fit/ sees are always the FORWARD_PARAM_COUNT quantities below, in this order,
 * named as the `simulate` options; each run is phys_simulate() of the base scenario with those values,
 * the trace's speed and (drop tests) gravity, at a FIXED time step, and the model force at a measured
 * time is the load-cell trace interpolated there (phys_trace_at), read as a device reads it (negative
 * forces read 0); after the run's end it is 0 (separated) or the last value (a drop test at rest at the
 * time limit). A fixed step matters: the automatic
 * step depends on the parameters and jumps with them, and a finite-difference Jacobian of a model that
 * jumps is noise. Compression tests are the static force law of the pad, the spring or both in series.
 */
#ifndef EXPLORER_FIT_FORWARD_H
#define EXPLORER_FIT_FORWARD_H

#include <stddef.h>

#include "physics/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Standard gravity [m/s^2] of drop tests. */
#define FORWARD_GRAVITY 9.80665

/* The model parameters, in the order fit/ gets them. A Hunt-Crossley pad F = c_D d^n + d_D d^n d' is
 * fitted as materials.yaml gives it, F = F1 (d / 1 mm)^n (1 + alpha d'): in c_D [N/m^n] and n, c_D would
 * move by a factor 1000 per unit of n at a fixed force near 1 mm, so the two would come out 0.999
 * correlated whatever the traces say; F1 and alpha mean the same at any n. */
enum {
  FORWARD_PAD_STIFFNESS = 0, /* c_D [N/m] (Kelvin-Voigt); F1 = c_D (1 mm)^n [N], the force at 1 mm (Hunt-Crossley) */
  FORWARD_PAD_DAMPING = 1,   /* d_D [N s/m] (Kelvin-Voigt); alpha = d_D / c_D [s/m] (Hunt-Crossley)               */
  FORWARD_SPRING = 2,        /* c_S [N/m]                                                                       */
  FORWARD_BUMPER_MASS = 3,   /* m_B [kg]                                                                        */
  FORWARD_PAD_EXPONENT = 4,  /* n of Hunt-Crossley [-]                                                          */
  FORWARD_PARAM_COUNT = 5
};

/* What a trace measured. */
typedef enum {
  FORWARD_IMPACT = 0,      /* horizontal impact at `speed`, no gravity                               */
  FORWARD_DROP = 1,        /* vertical drop arriving at `speed` (sqrt(2 g h)); gravity acts throughout */
  FORWARD_COMPRESSION = 2  /* quasi-static compression: force over displacement of `element`            */
} forward_kind;

/* The element a compression test loads. */
typedef enum {
  FORWARD_ELEMENT_PAD = 0,    /* the pad alone: F = c_D d (Kelvin-Voigt) or c_D d^n (Hunt-Crossley)   */
  FORWARD_ELEMENT_SPRING = 1, /* the PFMD spring alone: F = c_S d                                       */
  FORWARD_ELEMENT_STACK = 2   /* pad on spring in series: d = d_pad(F) + F / c_S                        */
} forward_element;

/* One trace's test. */
typedef struct {
  forward_kind kind;
  double speed;              /* [m/s] at first contact (impact and drop)                                */
  double duration;           /* [s] the run's max_duration: at least the last measured time (model time) */
  double mass;               /* [kg] this test's moving mass, a rigid body (robot or drop impactor); 0: the
                                base scenario's robot                                                   */
  forward_element element;   /* compression tests                                                       */
} forward_test;

typedef struct forward_model forward_model;

/* Name ("pad_stiffness", "pad_damping", "spring", "bumper_mass", "pad_exponent") of parameter i, or
 * NULL when i is out of range: what --fit and --bound take for any pad law. */
const char *forward_param_name(int i);

/* The name parameter i is reported by for pad law `law`: forward_param_name(), but "force_at_1mm" and
 * "damping_factor" for a Hunt-Crossley pad's first two; NULL when i is out of range. */
const char *forward_param_label(int i, phys_pad_law law);

/* SI unit of parameter i for the pad law `law` ("N/m", "N s/m", "N", "s/m", ...); "" when out of range. */
const char *forward_param_unit(int i, phys_pad_law law);

/* The index of the parameter called `name` (forward_param_name or _label), or -1. */
int forward_param_index(const char *name);

/* The value of parameter i (in range) of *model, in its pad law's parametrisation. */
double forward_param_get(const phys_model *model, int i);

/* Sets all FORWARD_PARAM_COUNT parameters `params` into *model (its pad law's parametrisation). */
void forward_params_set(phys_model *model, const double *params);

/* Creates a forward model of scenario `base` (robot, pad law, PFMD; copied) run with `options` (copied;
 * options->dt must be > 0: a fixed step; its approach time becomes forward_contact_approach()). With
 * `extrapolate` every evaluation runs the scenario at dt and at dt / 2 and answers the Richardson
 * extrapolation (4 F(dt/2) - F(dt)) / 3: the step is second-order accurate (physics/world.h), so this
 * removes the error that a fit would otherwise turn into a biased damping. Returns NULL with a message (msg may be NULL) when out of
 * memory, the step is 0 or the physics world cannot be created. */
forward_model *forward_create(const phys_model *base, const phys_options *options, int extrapolate, char *msg,
                              size_t msg_size);

/* Frees a forward model; NULL is allowed. */
void forward_free(forward_model *model);

/* Adds trace number k (in the order fit/ gets them): returns 0, or -1 when out of memory. */
int forward_add_test(forward_model *model, const forward_test *test);

/* The fit_model_fn: `user` is a forward_model; params are the FORWARD_PARAM_COUNT values. The last run
 * of each trace is kept, so a call with the same parameters (a time-offset derivative) runs nothing. */
int forward_evaluate(void *user, size_t trace, const double *params, size_t n_params, const double *x, size_t n,
                     double *out, char *msg, size_t msg_size);

/* The fixed step [s] it runs at now. */
double forward_step(const forward_model *model);

/* The fixed step [s] for its time traces at parameters params (FORWARD_PARAM_COUNT values): the smallest
 * forward_fit_step() of their scenarios; FORWARD_STEP_MAX when there are none. */
double forward_choose_step(const forward_model *model, const double *params);

/* Runs at step dt [s] (> 0; else nothing changes) from now on: the kept runs are dropped. */
void forward_set_step(forward_model *model, double dt);

/* Number of physics simulations run so far. */
long forward_simulations(const forward_model *model);

/* The scenario of trace k with parameters params (FORWARD_PARAM_COUNT values) into *out. */
void forward_scenario(const forward_model *model, size_t k, const double *params, phys_model *out);

/* The static force [N] of a compression of `element` by displacement d [m] under *model (0 for d <= 0). */
double forward_compression_force(const phys_model *model, forward_element element, double d);

/* A fixed step [s] for fitting scenario *model run with *options: FORWARD_STEPS_* steps per period of
 * its fastest mode and a quarter (extrapolating; else 1/20) of its fastest damping time, at most
 * FORWARD_STEP_MAX,
 * shortened so that options->approach_time is a whole number of steps (contact on a step: between two
 * steps it would start up to a step late, a time shift that biases a fit). */
double forward_fit_step(const phys_model *model, const phys_options *options, int extrapolate);

/* Steps per period of the fastest mode (its Gershgorin bound) forward_fit_step() takes with and without
 * extrapolation, and its largest step [s]. */
#define FORWARD_STEPS_EXTRAPOLATED 20.0
#define FORWARD_STEPS_PLAIN 50.0
#define FORWARD_STEP_MAX 2e-4

/* The approach time to run `options` with so that contact falls just after the start of a step: when
 * options->approach_time is a whole number of steps, a millionth of a step less (else unchanged). Exactly
 * on a step, rounding decides whether the pad pushes in that step, and a KV pad's first push is d_D v:
 * a whole step's impulse would come and go with rounding. */
double forward_contact_approach(const phys_options *options);

#ifdef __cplusplus
}
#endif

#endif
