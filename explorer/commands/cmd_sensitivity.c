/* explorer/commands/cmd_sensitivity.c: `pfmd-explorer sensitivity`, the sensitivity maps of the conversion
 * (seed Eqs. 6.2, 6.4; Figs. 5 and 6). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/commands.h"
#include "explorer/io/outfile.h"
#include "explorer/report/charts.h"

#define PROG "pfmd-explorer sensitivity"

/* Reads "MIN,MAX" with units into range[2] (SI). Returns 0, or 2 with err. */
static int read_range(const units_system *sys, const char *option, const char *text, const char *si,
                      const char *bare, double range[2], char *err) {
  char buf[128], why[256];
  const char *comma = strchr(text, ',');
  snprintf(buf, sizeof buf, "%s", text);
  if (comma) buf[comma - text] = '\0';
  if (!comma || units_parse(sys, buf, si, bare, &range[0], why, sizeof why) != UNITS_OK ||
      units_parse(sys, comma + 1, si, bare, &range[1], why, sizeof why) != UNITS_OK || !(range[0] > 0) ||
      !(range[1] > range[0]))
    return cli_usage(err, option, "expected MIN,MAX with 0 < MIN < MAX (e.g. %s), not '%s'",
                     strcmp(si, "kg") == 0 ? "1kg,80kg" : strcmp(si, "m/s") == 0 ? "50mm/s,650mm/s" : "0.5,20",
                     text);
  return 0;
}

static void print_help(void) {
  printf("Usage: " PROG " [--human-mass MIN,MAX] [--apparent-mass MIN,MAX]\n"
         "                                 [--speed MIN,MAX] [--momentum MIN,MAX] [--output DIR]\n"
         "Draws the sensitivity of the conversion factor c and of m_R* = p / v (seed Eqs. 6.2, 6.4; Figs. 5, 6)\n"
         "into DIR/sensitivity_factor.png and DIR/sensitivity_apparent_mass.png (default output/sensitivity).\n"
         "Defaults: m_H 1..80 kg [kg], m_R* 1..60 kg [kg], v 50..650 mm/s [mm/s], p 0.5..20 N s [N s].\n");
}

/* The ranges and the output folder of the maps. */
typedef struct {
  double m_h[2], m_r[2], v[2], p[2]; /* [kg], [kg], [m/s], [N s] */
  const char *out;
  int help;
} sensitivity_args;

/* Reads argv into *a. Returns 0, or 2 with err. */
static int collect(const units_system *sys, int argc, char **argv, sensitivity_args *a, char *err) {
  static const struct option options[] = {{"human-mass", required_argument, NULL, 'h'},
                                          {"apparent-mass", required_argument, NULL, 'a'},
                                          {"speed", required_argument, NULL, 'v'},
                                          {"momentum", required_argument, NULL, 'p'},
                                          {"output", required_argument, NULL, 'o'},
                                          {"help", no_argument, NULL, '?' + 256},
                                          {NULL, 0, NULL, 0}};
  int code, rc = 0;
  opterr = 0;
  optind = 1;
  while (!rc && (code = getopt_long(argc, argv, ":", options, NULL)) != -1) {
    if (code == 'h') rc = read_range(sys, "human-mass", optarg, "kg", "kg", a->m_h, err);
    else if (code == 'a') rc = read_range(sys, "apparent-mass", optarg, "kg", "kg", a->m_r, err);
    else if (code == 'v') rc = read_range(sys, "speed", optarg, "m/s", "mm/s", a->v, err);
    else if (code == 'p') rc = read_range(sys, "momentum", optarg, "N s", "N s", a->p, err);
    else if (code == 'o') a->out = optarg;
    else if (code == '?' + 256) return a->help = 1, 0;
    else rc = cli_fail(err, "bad option '%s' (run with --help)", argv[optind - 1]);
  }
  if (!rc && optind < argc) rc = cli_fail(err, "unexpected argument '%s' (run with --help)", argv[optind]);
  return rc;
}

int cmd_sensitivity(int argc, char **argv) {
  sensitivity_args a = {{1, 80}, {1, 60}, {0.05, 0.65}, {0.5, 20}, "output/sensitivity", 0};
  char err[CLI_ERR_SIZE] = "";
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  int rc = collect(sys, argc, argv, &a, err);
  units_free(sys);
  if (!rc && a.help) {
    print_help();
    return 0;
  }
  if (!rc && (outfile_make_dirs(a.out) != 0 || charts_write_sensitivity(a.out, a.m_h, a.m_r, a.v, a.p, CHARTS_PNG,
                                                                         err, sizeof err) != 0)) {
    if (!err[0]) err_set(err, sizeof err, 1, "cannot create the output folder");
    rc = 1;
  }
  if (rc) {
    fprintf(stderr, PROG ": %s\n", err);
    return rc;
  }
  printf("wrote %s/sensitivity_factor.png and %s/sensitivity_apparent_mass.png\n", a.out, a.out);
  return 0;
}
