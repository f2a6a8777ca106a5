/* explorer/study/model_params.h: the parameters of the physics scenario, ONE table: what simulate, synth
 * and fit read from their options (--spring, --pad-model, ...) and what a study's `vary:` and
 * `uncertainty:` name (spring, pad_stiffness: the option's name with underscores).
 *
 * The table gives each parameter that sets a phys_model value its long name, its kind, its units and
 * sign rule, and its field; with it the options fit and synth add to say which test a trace is
 * (--drop-height, --drop-speed, --compression; --speed is the model's). The functions read one such value
 * into a phys_model (or a test), so that a parameter means the same in every command and every study.
 * commands/model_options.h adds the getopt_long side.
 *
 * The three commands word a bad value differently, and their tests pin those words, so each call names
 * its command's dialect (mopt_dialect). Errors are one line in err (CLI_ERR_SIZE bytes) and status 2.
 */
#ifndef EXPLORER_MODEL_PARAMS_H
#define EXPLORER_MODEL_PARAMS_H

#include <stddef.h>

#include "explorer/cli/units.h"
#include "explorer/study/fit_forward.h"
#include "physics/model.h"

/* The options of the table. */
typedef enum {
  /* phys_model, in the order simulate's --help lists them */
  MOPT_ROBOT_MASS, MOPT_DRIVE_MASS, MOPT_LINK_MASS, MOPT_JOINT_STIFFNESS, MOPT_JOINT_DAMPING, MOPT_SPEED,
  MOPT_DRIVE, MOPT_FORCE_THRESHOLD, MOPT_REACTION_TIME, MOPT_BRAKE_DECELERATION, MOPT_SPRING, MOPT_PAD_MODEL,
  MOPT_PAD_STIFFNESS, MOPT_PAD_DAMPING, MOPT_PAD_EXPONENT, MOPT_BUMPER_MASS, MOPT_FREE_MASS,
  MOPT_GUIDE_FRICTION, MOPT_CONTROLLER_CYCLE, MOPT_DRIVE_FORCE_LIMIT, MOPT_GUIDE_STATIC_FRICTION,
  MOPT_FRONT_MASS, MOPT_COUPLING_STIFFNESS, MOPT_COUPLING_DAMPING, MOPT_MOUNT_MASS, MOPT_MOUNT_STIFFNESS,
  MOPT_MOUNT_DAMPING,
  /* the test of a trace in fit and synth (with MOPT_SPEED) */
  MOPT_DROP_HEIGHT, MOPT_DROP_SPEED, MOPT_COMPRESSION,
  MOPT_COUNT
} mopt_id;

typedef enum { MOPT_QUANTITY, MOPT_CHOICE } mopt_kind;

/* The values a quantity may take. */
typedef enum { MOPT_POSITIVE, MOPT_NONNEGATIVE } mopt_rule;

/* offset of an option without a double in phys_model (choices, the test options) */
#define MOPT_NO_FIELD ((size_t)-1)

/* One option. simulate's own quantities (--dt, --noise, ...) use this struct too, for their own structs. */
typedef struct {
  const char *name;        /* long option, without the leading "--" */
  mopt_kind kind;
  const char *si_unit;     /* quantity: unit of the stored value */
  const char *bare_unit;   /* quantity: unit of a bare number; "1": dimensionless */
  mopt_rule rule;          /* quantity */
  size_t offset;           /* quantity: offset of its double in phys_model, or MOPT_NO_FIELD */
  const char *choices[3];  /* choice: its values, compared without case (NULL after the last) */
  int values[3];           /* choice: the enum value each stands for */
  const char *choice_list; /* choice: the values for messages, "passive or stop" */
  const char *alias;       /* another name fit and synth accept, or NULL */
} mopt_option;

/* The table, indexed by mopt_id. */
extern const mopt_option mopt_options[MOPT_COUNT];

/* How a command words a bad value (the texts its tests check):
 *   MOPT_SIMULATE  "--spring: must be greater than zero, not '0'"; dimensionless values and Hunt-Crossley
 *                  coefficients are read by UDUNITS-2;
 *   MOPT_FIT       cli_quantity's words ("--spring: must be positive, not '0'"); dimensionless values and
 *                  Hunt-Crossley coefficients are bare numbers ("--pad-exponent: expected a bare SI number");
 *   MOPT_SYNTH     as MOPT_FIT, a bad bare number "with --pad-model hunt-crossley give a bare SI number". */
typedef enum { MOPT_SIMULATE, MOPT_FIT, MOPT_SYNTH } mopt_dialect;

/* The test of a trace in fit and synth. */
typedef struct {
  forward_kind kind;
  forward_element element; /* compression tests */
  double speed;            /* [m/s] at first contact; NAN until given */
  double drop_height;      /* [m]; NAN unless --drop-height gave the speed */
} mopt_test;

/* An impact test, speed and drop height NAN. */
mopt_test mopt_test_default(void);

/* "impact", "drop" or "compression". */
const char *mopt_test_name(forward_kind kind);

/* The --compression value of an element: "pad", "spring" or "stack". */
const char *mopt_element_name(forward_element element);

/* 1 for the options that say which test a trace is: --speed, --drop-height, --drop-speed, --compression. */
int mopt_is_test(mopt_id id);

/* Reads `text` of option `option` as a bare, finite, non-negative number (strtod) into *out. Returns 0, or
 * 2 with err in the words of d. */
int mopt_bare_number(const char *option, const char *text, mopt_dialect d, double *out, char *err);

/* Reads the quantity of option *o (units, rule; o may be simulate's own) from `text` into *out [si_unit].
 * Returns 0, or 2 with err ("--speed: ...") in the words of d. */
int mopt_read(const units_system *sys, const mopt_option *o, const char *text, mopt_dialect d, double *out,
              char *err);

/* Reads option id (one with a field in phys_model, or --drive, --pad-model) from `text` into its field of
 * *m. Pad coefficients are read in the units of m->pad_law, so set the law first; --robot-mass also makes
 * the robot rigid (drive_mass 0). Returns 0, or 2 with err. */
int mopt_parse(const units_system *sys, mopt_id id, const char *text, mopt_dialect d, phys_model *m, char *err);

/* Reads a test option (mopt_is_test) from `text` into *t: its kind, and speed, drop height or element.
 * Returns 0, or 2 with err. */
int mopt_parse_test(const units_system *sys, mopt_id id, const char *text, mopt_dialect d, mopt_test *t,
                    char *err);

/* Writes the error "a Hunt-Crossley pad needs both coefficients" in the words of d; returns 2. */
int mopt_hunt_crossley_needs(mopt_dialect d, char *err);

/* fit and synth: reads the pad coefficients given as text (NULL: not given, keep *m's) in the units of
 * m->pad_law; a Hunt-Crossley pad needs both. Returns 0, or 2 with err. */
int mopt_apply_pad(const units_system *sys, mopt_dialect d, const char *stiffness, const char *damping,
                   phys_model *m, char *err);

/* ---- the parameters of a study (`vary:`, `uncertainty:`) ----------------------------------------- */

/* The parameter a study names `name` ("pad_stiffness": the option's name with underscores): a quantity
 * with a field in phys_model other than speed and free_mass (the study's own dimensions) and robot_mass
 * (link_mass and drive_mass say it); -1 when there is none. */
int mopt_study_find(const char *name);

/* The name of parameter id in a study ("pad_stiffness") into out. */
void mopt_study_name(mopt_id id, char *out, size_t size);

/* The column of parameter id in files, its study name with its SI unit ("pad_stiffness_N_per_m",
 * "pad_exponent") into out. */
void mopt_column_name(mopt_id id, char *out, size_t size);

/* Reads a study's value `text` of parameter id ("900 N/mm"; a bare number in the option's unit; a bare SI
 * number for a Hunt-Crossley coefficient when hunt_crossley) into *out [SI] with the option's sign rule.
 * Returns 0, or 2 with one line in why (size bytes) that names no option. */
int mopt_study_read(const units_system *sys, mopt_id id, const char *text, int hunt_crossley, double *out,
                    char *why, size_t size);

/* Sets parameter id of *m to value [SI]. */
void mopt_set(mopt_id id, double value, phys_model *m);

/* Parameter id of *m [SI]. */
double mopt_get(mopt_id id, const phys_model *m);

#endif
