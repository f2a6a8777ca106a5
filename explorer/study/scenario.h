/* explorer/study/scenario.h: one simulation of a study — a combination of cases/ at one speed — as the
 * physics model, solver options and device it runs with, and the identities that name its results in the
 * results store.
 *
 * Identity. A configuration's key is the SHA-256 (explorer/store/hash.h) of a canonical text of every
 * resolved parameter that determines its results, the list scenario_parameters gives: the two-mass
 * robot (m_L, m_D, c_T, d_T), the drive and its stop, the pad (law, c_D, d_D), the bumper, spring, free
 * mass and friction of the PFMD as loaded from the case files (kinematic masses included), the solver
 * options (step, onset), the recording device, which trace is analysed, and SCENARIO_PHYSICS_VERSION.
 * Numbers are written with %.17g, so two keys are equal exactly when every number is the same double. A
 * scenario's key is its configuration's key and its speed; the key of a configuration's permissible
 * speeds adds what the search compares with (the transient force limit, ISO/TS 15066 Annex A's K, M and
 * payload) and the speeds studied. The same parameters always give the same key; any change gives another,
 * so a stored result is never taken for one of other parameters. The readable part is the label.
 */
#ifndef EXPLORER_SCENARIO_H
#define EXPLORER_SCENARIO_H

#include <stddef.h>

#include "explorer/store/hash.h"
#include "explorer/store/store.h"
#include "explorer/study/cases.h"
#include "physics/device.h"
#include "physics/model.h"

/* The version of the physics a stored result was computed with, defined once: raise it with every change
 * to physics/ (model, integration, trace analysis, device recording), to the conversion or to the
 * permissible-speed search that changes a number, so that results of the old program are not reused. */
#define SCENARIO_PHYSICS_VERSION 2 /* 2: the speed search's linear-in-v shortcut; the stop's worst-phase trip */

/* A scenario, configuration or permissible-speed key: 64 hex digits and the NUL. */
#define SCENARIO_KEY_SIZE STORE_HASH_HEX_SIZE
/* A configuration's readable label, with its NUL. */
#define SCENARIO_LABEL_SIZE STORE_LABEL_SIZE

/* Everything a configuration's results depend on, resolved: what phys_simulate gets (the model's speed
 * is 0; each scenario sets its own) and which trace is analysed. */
typedef struct {
  phys_model model;
  phys_options options;
  phys_device device;
  int device_trace; /* 1: the trace as the device records it; 0: the trace at the simulation step */
  cases_override overrides[CASES_MAX_VARY]; /* the combination's `vary:` point (applied to model) */
  size_t override_count;
  const cases_uncertainty *uncertainty; /* a Monte Carlo sample's design (NULL: not a sample) */
  size_t sample;                        /* 0: not a sample; k + 1: row k */
} scenario_setup;

/* A varied parameter is named among a configuration's parameters with STORE_VARY_PREFIX and its column
 * ("vary:pad_stiffness_N_per_m"); only combinations of a `vary:` grid have such parameters. */

/* Fills *model and *device for `comb` at `speed` [m/s] (drive mode from `drive`): the payload's masses
 * and joint, the body area's spring and pad, the device's bumper, friction and recording. */
void scenario_model(const cases_combination *comb, double speed, phys_drive_mode drive, phys_model *model,
                    phys_device *device);

/* The pad material of comb: its campaign's `pad:`, else its body area's (NULL: none linked). */
const cases_material *scenario_pad(const cases_combination *comb);

/* Sets the parameters of comb's `vary:` point and draws its sample (if any) in *model; a static guide friction
 * below the sliding one follows it, and a fixed PFMD has none. scenario_model calls it, once per model: a
 * sample is drawn relative to the model's values. */
void scenario_apply_overrides(const cases_combination *comb, phys_model *model);

/* Writes comb's `vary:` point into out ("" without one) in SI: for a configuration's label as the store
 * keeps it "pad_stiffness 9e+05 N/m, spring 25000 N/m", for a file name (for_file)
 * "_pad_stiffness_N_per_m9e+05_spring_N_per_m25000". Titles use scenario_vary_title. */
void scenario_vary_text(const cases_combination *comb, int for_file, char *out, size_t size);

/* The `vary:` point of combination comb for a title, each value in its option's unit as a study gives it
 * ("pad_stiffness 3000 N/mm, guide_friction 2 N"), into out; "" without one. */
void scenario_vary_title(const cases_combination *comb, char *out, size_t size);

/* Fills *setup for `comb` under the study's options: scenario_model at speed 0, the solver's defaults
 * with the study's step and onset, the trace to analyse. (Kinematic masses are the plan's to set.) */
void scenario_setup_of(const cases_combination *comb, const cases_study_options *options, scenario_setup *setup);

/* m_L and m_D [kg] of combination c from its robot's kinematics (Khatib) at the robot's joint
 * configuration: the payload at the robot's tool offset, along the tool axis, rotor inertias on.
 * Returns 0, or -1 with one line in msg (no kinematics, or a singular pose). */
int scenario_kinematic_masses(const cases_combination *c, double *link_mass, double *drive_mass, char *msg,
                              size_t msg_size);

/* Writes the parameters that determine the results of `setup` into out, in their canonical order, names
 * with their units ("link_mass_kg"); returns how many (at most STORE_MAX_PARAMETERS). */
size_t scenario_parameters(const scenario_setup *setup, store_parameter out[STORE_MAX_PARAMETERS]);

/* Writes the identity of the configuration `setup` (its parameters and the physics version) into key. */
void scenario_config_key(const scenario_setup *setup, char key[SCENARIO_KEY_SIZE]);

/* Writes the identity of the scenario at `speed` [m/s] of configuration `config_key` into key. */
void scenario_key(const char *config_key, double speed, char key[SCENARIO_KEY_SIZE]);

/* Writes the identity of the permissible speeds of combination c (configuration `config_key`) into key:
 * the configuration, the body area's transient force limit, ISO/TS 15066 Annex A's K (Table A.3), the
 * robot's moving mass and payload, and the campaign's speeds. */
void scenario_speeds_key(const cases_combination *c, const char *config_key, char key[SCENARIO_KEY_SIZE]);

/* Writes the readable label of combination c: "UR10e|10.2 kg|KOLROBOT|area 8|free 17.1 kg". */
void scenario_label(const cases_combination *c, char label[SCENARIO_LABEL_SIZE]);

/* Fills *out, the store's row of configuration `config_key` of combination c with the parameters of
 * `setup`. */
void scenario_configuration(const cases_combination *c, const scenario_setup *setup, const char *config_key,
                            store_configuration *out);

#endif
