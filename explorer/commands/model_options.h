/* explorer/commands/model_options.h: the options of the physics scenario that simulate, synth and fit share.
 *
 * One table gives each option that sets a phys_model value (--spring, --pad-model, ...) its long name, its
 * kind, its units and sign rule, and its field; with it the options fit and synth add to say which test a
 * trace is (--drop-height, --drop-speed, --compression; --speed is the model's). The functions read one
 * such option into a phys_model (or a test), so that each option means the same in every command.
 *
 * The three commands word a bad value differently, and their tests pin those words, so each call names
 * its command's dialect (mopt_dialect). Errors are one line in err (CLI_ERR_SIZE bytes) and status 2.
 */
#ifndef EXPLORER_MODEL_OPTIONS_H
#define EXPLORER_MODEL_OPTIONS_H

#include <getopt.h>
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

/* The getopt_long code of option id. */
#define MOPT_CODE(id) (0x1000 + (int)(id))

/* The option whose getopt_long code is `code`, or -1. */
int mopt_of_code(int code);

/* 1 for the options that say which test a trace is: --speed, --drop-height, --drop-speed, --compression. */
int mopt_is_test(mopt_id id);

/* What a command does with one argument, into its `args`: `code` is the getopt_long code (MOPT_CODE(id) for
 * a shared option, 1 for an argument that is not an option), `arg` its value (NULL for a flag). Returns 0,
 * 2 with err, or -1 to stop reading (the help was printed). */
typedef int (*mopt_apply_fn)(const units_system *sys, void *args, int code, const char *arg, char *err);

/* fit and synth: reads argv in order with getopt_long over the options they share — the test and the PFMD
 * under test: speed, drop-height, drop-speed, compression, robot-mass (alias impactor-mass), pad-model,
 * pad-stiffness, pad-damping, pad-exponent, spring, bumper-mass — and their `own` (long options only, at
 * most 40, ended by a zero entry), handing each to apply(sys, args, ...); the arguments after "--" are
 * handed over as operands (code 1). An unknown option, a missing value, a value that is the next option
 * ("--speed --json"), and an option with a value given twice (unless its code is among the 0-terminated
 * `repeatable`, which may be NULL) are errors naming `prog`. Returns 0, 2 with err, or apply's -1. */
int mopt_bench_collect(const units_system *sys, int argc, char **argv, const struct option *own, const char *prog,
                       const int *repeatable, mopt_apply_fn apply, void *args, char *err);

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

#endif
