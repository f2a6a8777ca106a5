/* explorer/commands/model_options.h: the options of the physics scenario that simulate, synth and fit share,
 * read from argv with getopt_long; the table and the reading of a value are explorer/study/model_params.h.
 *
 * Each option is a parameter of the one table there (its getopt_long code MOPT_CODE(id)); fit and synth
 * collect the ones they share in order and hand each to their own apply function.
 */
#ifndef EXPLORER_MODEL_OPTIONS_H
#define EXPLORER_MODEL_OPTIONS_H

#include <getopt.h>
#include <stddef.h>

#include "explorer/cli/units.h"
#include "explorer/study/model_params.h"

/* The getopt_long code of option id. */
#define MOPT_CODE(id) (0x1000 + (int)(id))

/* The option whose getopt_long code is `code`, or -1. */
int mopt_of_code(int code);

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

#endif
