/* explorer/cli/cli.h: what every command shares — usage errors, quantities with units and their one
 * plausibility range, and the rules of a command line (an option given once, "--" ends the options). */
#ifndef EXPLORER_CLI_H
#define EXPLORER_CLI_H

#include "base/error.h"
#include "explorer/cli/units.h"

/* Size of a command's one-line error message. */
#define CLI_ERR_SIZE 768

/* Writes the formatted message into err (CLI_ERR_SIZE bytes); returns 2, the exit status of bad input. */
int cli_fail(char *err, const char *fmt, ...) ERR_PRINTF_LIKE(2, 3);

/* cli_fail with the message prefixed by "--option: " (option may be NULL: no prefix); returns 2. */
int cli_usage(char *err, const char *option, const char *fmt, ...) ERR_PRINTF_LIKE(3, 4);

/* The one plausibility range the commands share: a speed [m/s] or a mass [kg] not below these is refused, by
 * every command alike (physics/model.c refuses speeds above 100 m/s too, a study file speeds above 1e5 mm/s). */
#define CLI_SPEED_MAX 100.0
#define CLI_MASS_MAX 1e4

/* Checks value (in si_unit, read from `text` of option `option`) against the shared range of its kind (speeds
 * and masses; other units pass). Returns 0, or 2 with err ("--speed: '1e9m/s' is not a plausible speed: the
 * commands take speeds below 100 m/s"). */
int cli_plausible(const char *option, const char *si_unit, double value, const char *text, char *err);

/* Reads option `option`'s quantity `text` ("300mm/s"; a bare number is in `bare`) in unit `si` into *out:
 * positive, or zero too when zero_ok, and plausible (cli_plausible). Returns 0, or 2 with err ("--speed: ..."). */
int cli_quantity(const units_system *sys, const char *option, const char *text, const char *si, const char *bare,
                 int zero_ok, double *out, char *err);

/* Records that option `option` (without "--") was given `value`: in *slot, which must be NULL (the option
 * not given yet). A second value is an error (a repeated option used to keep the last one silently).
 * Returns 0, or 2 with err ("--speed: given twice ('300' and '200'); give it once"). */
int cli_once(const char **slot, const char *option, const char *value, char *err);

/* 1 when getopt_long took `optarg`, the value of the option before argv[optind], from an argument of its own
 * that is an option itself ("--speed --json": the value is missing), 0 when it was written "--speed=--x" or
 * is not an option. */
int cli_value_is_option(char **argv, int optind, const char *optarg);

/* After getopt_long returned '?': the argument it refused (a short option such as "-x.csv" is still at
 * argv[optind] while its letters are scanned). Never NULL. */
const char *cli_refused_option(int argc, char **argv, int optind, int optopt);

/* The error for that argument: "unknown option '-x.csv' (run 'PROG --help'; a file whose name starts with '-'
 * goes after '--')", the hint on files only for an argument with a '.' or '/'; prog NULL: no "run" hint (the
 * command adds its own). Returns 2. */
int cli_unknown_option(char *err, const char *prog, int argc, char **argv, int optind, int optopt);

#endif
