/* explorer/cli/cli.h: what every command shares — usage errors and quantities with units. */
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

/* Reads option `option`'s quantity `text` ("300mm/s"; a bare number is in `bare`) in unit `si` into *out:
 * positive, or zero too when zero_ok. Returns 0, or 2 with err ("--speed: ..."). */
int cli_quantity(const units_system *sys, const char *option, const char *text, const char *si, const char *bare,
                 int zero_ok, double *out, char *err);

#endif
