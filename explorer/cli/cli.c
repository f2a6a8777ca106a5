/* explorer/cli/cli.c: usage errors and quantities of the commands. */
#include "explorer/cli/cli.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

int cli_fail(char *err, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  err_vset(err, CLI_ERR_SIZE, 2, fmt, ap);
  va_end(ap);
  return 2;
}

int cli_usage(char *err, const char *option, const char *fmt, ...) {
  int used = option ? snprintf(err, CLI_ERR_SIZE, "--%s: ", option) : 0;
  if (used < 0 || used >= CLI_ERR_SIZE) used = 0;
  va_list ap;
  va_start(ap, fmt);
  err_vset(err + used, CLI_ERR_SIZE - (size_t)used, 2, fmt, ap);
  va_end(ap);
  return 2;
}

int cli_quantity(const units_system *sys, const char *option, const char *text, const char *si, const char *bare,
                 int zero_ok, double *out, char *err) {
  char why[256];
  if (units_parse(sys, text, si, bare, out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--%s: %s", option, why);
  if (!(*out > 0 || (zero_ok && *out == 0)))
    return cli_fail(err, "--%s: must be %s, not '%s'", option, zero_ok ? "zero or positive" : "positive", text);
  return 0;
}
