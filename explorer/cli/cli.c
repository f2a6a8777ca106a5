/* explorer/cli/cli.c: usage errors and quantities of the commands. */
#include "explorer/cli/cli.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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

/* The kinds of quantity with a shared range (cli.h). */
static const struct {
  const char *si_unit;
  double max;
  const char *kind, *kinds;
} plausible_ranges[] = {
    {"m/s", CLI_SPEED_MAX, "speed", "speeds"},
    {"kg", CLI_MASS_MAX, "mass", "masses"},
};

int cli_plausible(const char *option, const char *si_unit, double value, const char *text, char *err) {
  for (size_t i = 0; i < sizeof plausible_ranges / sizeof plausible_ranges[0]; i++)
    if (si_unit && strcmp(si_unit, plausible_ranges[i].si_unit) == 0 && !(fabs(value) < plausible_ranges[i].max))
      return cli_usage(err, option, "'%s' is not a plausible %s: the commands take %s below %g %s", text,
                       plausible_ranges[i].kind, plausible_ranges[i].kinds, plausible_ranges[i].max, si_unit);
  return 0;
}

int cli_once(const char **slot, const char *option, const char *value, char *err) {
  if (*slot) return cli_usage(err, option, "given twice ('%s' and '%s'); give it once", *slot, value ? value : "");
  *slot = value ? value : "";
  return 0;
}

int cli_value_is_option(char **argv, int optind, const char *optarg) {
  return optarg && optind > 0 && argv[optind - 1] == optarg && strncmp(optarg, "--", 2) == 0;
}

const char *cli_refused_option(int argc, char **argv, int optind, int optopt) {
  if (optopt > 0 && optopt < 256 && optind < argc && argv[optind][0] == '-' && argv[optind][1] != '-' &&
      strchr(argv[optind] + 1, optopt))
    return argv[optind];
  return optind > 0 && optind - 1 < argc ? argv[optind - 1] : "?";
}

int cli_unknown_option(char *err, const char *prog, int argc, char **argv, int optind, int optopt) {
  const char *arg = cli_refused_option(argc, argv, optind, optopt);
  int file_like = arg[0] == '-' && arg[1] != '-' && strpbrk(arg, "./"); /* "-x.csv", not "-x" */
  const char *file_hint = file_like ? "a file whose name starts with '-' goes after '--'" : "";
  if (!prog)
    return cli_fail(err, "unknown option '%s'%s%s%s", arg, file_like ? " (" : "", file_hint, file_like ? ")" : "");
  return cli_fail(err, "unknown option '%s' (run '%s --help'%s%s)", arg, prog, file_like ? "; " : "", file_hint);
}

int cli_quantity(const units_system *sys, const char *option, const char *text, const char *si, const char *bare,
                 int zero_ok, double *out, char *err) {
  char why[256];
  if (units_parse(sys, text, si, bare, out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--%s: %s", option, why);
  if (!(*out > 0 || (zero_ok && *out == 0)))
    return cli_fail(err, "--%s: must be %s, not '%s'", option, zero_ok ? "zero or positive" : "positive", text);
  return cli_plausible(option, si, *out, text, err);
}
