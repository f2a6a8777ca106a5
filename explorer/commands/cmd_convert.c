/* explorer/commands/cmd_convert.c: `pfmd-explorer convert`, fixed-PFMD traces to free-collision forces.
 *
 *   pfmd-explorer convert TRACE [--speed V] [TRACE --speed V ...] (--free-mass M | --body-area ID)
 *                         [--limit F] [options]
 *
 * Each trace takes the --speed that follows it; a --speed before the first trace serves every trace
 * that has none of its own. With traces at two or more speeds the force-speed lines (seed Fig. 10) give
 * the permissible speeds at the limit for the fixed and the converted forces.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/convert_checks.h"
#include "explorer/study/cases.h"
#include "explorer/report/charts.h"
#include "explorer/commands/commands.h"
#include "explorer/io/trace_read.h"
#include "explorer/cli/units.h"
#include "explorer/io/json.h"
#include "physics/conversion.h"
#include "physics/trace.h"

#define PROG "pfmd-explorer convert"
#define MAX_TRACES 256
#define BASIS_SIZE 256

/* Where the unit of a column came from. */
static const char *const unit_source_name[] = {"header", "option", "inferred"};
typedef enum { FROM_HEADER, FROM_OPTION, FROM_DATA } unit_source;

/* One trace of the command line and what became of it. */
typedef struct {
  const char *path;
  double speed;            /* [m/s]; NAN until given */
  phys_trace trace;
  phys_trace_features features;
  phys_conversion conversion;
  trace_read_info info;
  unit_source source[2];   /* of the time [0] and force [1] unit (info.time_unit, info.force_unit) */
  char basis[2][BASIS_SIZE]; /* how the unit was chosen, in words */
  char warnings[CONVCK_WARNINGS + 2][CONVCK_WARNING_SIZE];
  size_t warning_count;
} convert_item;

enum { OPT_SPEED = 256, OPT_FREE_MASS, OPT_BODY_AREA, OPT_LIMIT, OPT_TIME_COLUMN, OPT_FORCE_COLUMN, OPT_TIME_UNIT,
       OPT_FORCE_UNIT, OPT_DEVICE, OPT_ONSET, OPT_DMASS, OPT_DSPEED, OPT_DMOMENTUM, OPT_CASES, OPT_CHART, OPT_JSON,
       OPT_HELP, OPT_END };

typedef struct {
  convert_item items[MAX_TRACES];
  size_t count;
  double default_speed;    /* [m/s] a --speed before the first trace; NAN if none */
  double human_mass;       /* m_H [kg]; NAN until given or taken from the body area */
  double limit;            /* [N]; NAN: from the body area, or none */
  int body_area;           /* 0: none */
  const char *limit_note;  /* why there is no limit */
  phys_uncertainty uncertainty;
  phys_options options;    /* the onset rule */
  trace_read_options read;
  const char *unit[2];     /* --time-unit, --force-unit as the reader names them; NULL: not given */
  const char *device;      /* --device NAME; NULL: none */
  convck_range range;      /* the device's range, or the widest of cases/devices.yaml */
  const char *cases_dir;
  const char *chart;       /* --chart FILE.png or FILE.svg; NULL: none */
  const char *given[OPT_END - OPT_SPEED]; /* the value of each option given once */
  int json;
} convert_args;

static const struct option long_options[] = {
    {"speed", required_argument, NULL, OPT_SPEED},
    {"free-mass", required_argument, NULL, OPT_FREE_MASS},
    {"body-area", required_argument, NULL, OPT_BODY_AREA},
    {"limit", required_argument, NULL, OPT_LIMIT},
    {"time-column", required_argument, NULL, OPT_TIME_COLUMN},
    {"force-column", required_argument, NULL, OPT_FORCE_COLUMN},
    {"time-unit", required_argument, NULL, OPT_TIME_UNIT},
    {"force-unit", required_argument, NULL, OPT_FORCE_UNIT},
    {"device", required_argument, NULL, OPT_DEVICE},
    {"onset-fraction", required_argument, NULL, OPT_ONSET},
    {"mass-uncertainty", required_argument, NULL, OPT_DMASS},
    {"speed-uncertainty", required_argument, NULL, OPT_DSPEED},
    {"momentum-uncertainty", required_argument, NULL, OPT_DMOMENTUM},
    {"cases", required_argument, NULL, OPT_CASES},
    {"chart", required_argument, NULL, OPT_CHART},
    {"json", no_argument, NULL, OPT_JSON},
    {"help", no_argument, NULL, OPT_HELP},
    {NULL, 0, NULL, 0},
};

static void print_help(void) {
  printf(
      "Usage: " PROG " TRACE [--speed V] [TRACE --speed V ...] (--free-mass M | --body-area ID) [options]\n"
      "Converts impacts measured on a fixed PFMD into the peak force of a free collision (seed Eq. 2.1):\n"
      "  F_free = F_fixed sqrt(m_H / (m_H + m_R*)),  m_R* = p / v,  p = integral of F from t0 to t_max\n"
      "(the seed's Eq. 7.1 prints m_R* = v / p: a typo; p / v is right). p_app = (t_max - t0) F / 2 is the\n"
      "triangle approximation of Eq. 6.8. t0 is where the force, searched back from the peak, first falls\n"
      "below the onset fraction of the peak (a late t0 gives a smaller p: a conservative result).\n\n"
      "  TRACE                   CSV/TSV file with a time and a force column (units in the header)\n"
      "  --speed V               impact speed of the trace before it [mm/s]; before the first trace: all\n"
      "  --free-mass M           m_H, mass of the body part [kg]\n"
      "  --body-area ID          ISO/TS 15066 body area 1..29: m_H from Table A.3, the limit from Table A.2\n"
      "                          (transient = 2 x quasi-static); --free-mass and --limit override\n"
      "  --limit F               force limit [N] for the permissible speeds\n"
      "  --time-column C         time column by header name or 1-based index (when ambiguous)\n"
      "  --force-column C        force column likewise\n"
      "  --time-unit U           unit of a time column whose header names none: s, ms, us or ns\n"
      "  --force-unit U          unit of a force column whose header names none: N, daN or kN\n"
      "  --device NAME           the PFMD of cases/devices.yaml that measured (KOLROBOT, PRMS): its range\n"
      "  --onset-fraction X      t0 threshold as a fraction of the peak (default 0.01; '2%%' works)\n"
      "  --mass-uncertainty M    uncertainty of m_H [kg] for the band (seed Eq. 6.3), default 0\n"
      "  --speed-uncertainty V   uncertainty of v [mm/s], default 0\n"
      "  --momentum-uncertainty P  uncertainty of p [N s], default 0\n"
      "  --cases DIR             the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
      "  --chart FILE.png        draw each trace with t0, t_max, p and p_app (FILE_2.png, ... for more);\n"
      "                          FILE.svg: the same chart as SVG\n"
      "  --json                  print the results as JSON\n"
      "  --help                  show this text\n\n"
      "Units: a header's unit is used (an option contradicting it is an error). Where the file names none\n"
      "and no option gives it, the unit is inferred only when the data leave no doubt: the time unit when\n"
      "exactly one of s, ms, us, ns puts the median sampling interval at 1 us to 10 ms and the contact at\n"
      "1 ms to 5 s; the force unit when exactly one of N, daN, kN puts the peak at 1 %% to 100 %% of the\n"
      "device's range (without --device: the widest of cases/devices.yaml). Otherwise convert refuses and\n"
      "names the option to give. What was inferred is printed, and listed in the JSON's warnings.\n"
      "Warnings (printed, and in the JSON's warnings; the exit status stays 0): an apparent mass outside\n"
      "0.5 to 500 kg, a contact shorter than 1 ms or longer than 5 s, a single-sample spike above twice its\n"
      "neighbours, a peak at or above the device's range, a permissible speed outside the traces' speeds\n"
      "(extrapolated).\n"
      "Each option is given once, except --speed (one per trace). '--' ends the options: the arguments\n"
      "after it are traces (a file named -x.csv), which take the --speed given before the first trace.\n"
      "Exit status: 0 success, 1 runtime failure, 2 bad input (one line on stderr says which and why).\n");
}

/* Reads the onset fraction: a number in [0, 0.5] or a percentage "2%". */
static int onset_fraction(const char *text, double *out, char *err) {
  char *end;
  double x = strtod(text, &end);
  if (end != text && *end == '%' && end[1] == '\0') x /= 100, end++;
  if (end == text || *end != '\0' || !(x >= 0 && x <= 0.5))
    return cli_fail(err, "--onset-fraction: expected a fraction in [0, 0.5] such as 0.01 or 1%%, not '%s'", text);
  *out = x;
  return 0;
}

static int body_area_id(const char *text, int *out, char *err) {
  char *end;
  long id = strtol(text, &end, 10);
  if (end == text || *end != '\0' || id < 1 || id > 29)
    return cli_fail(err, "--body-area: expected an ISO/TS 15066 body area ID 1..29, not '%s'", text);
  *out = (int)id;
  return 0;
}

/* --time-unit (force 0) or --force-unit (1): one the trace reader supports. */
static int unit_option(const char *text, int force, const char **out, char *err) {
  *out = trace_read_unit_name(text, force);
  if (!*out)
    return cli_usage(err, force ? "force-unit" : "time-unit", "expected %s, not '%s'",
                     force ? "N, daN or kN" : "s, ms, us or ns", text);
  return 0;
}

/* A trace (an operand), or --speed: of the trace before it, or of all before the first. Returns 0 or 2. */
static int trace_or_speed(const units_system *sys, int code, const char *arg, convert_args *a, char *err) {
  convert_item *last = a->count ? &a->items[a->count - 1] : NULL;
  if (code == 1) {
    if (a->count == MAX_TRACES) return cli_fail(err, "at most %d traces at once", MAX_TRACES);
    a->items[a->count++] = (convert_item){.path = arg, .speed = NAN};
    return 0;
  }
  double v;
  if (cli_quantity(sys, "speed", arg, "m/s", "mm/s", 0, &v, err)) return 2;
  if (!last && !isnan(a->default_speed))
    return cli_fail(err, "--speed: given twice before the first trace; one there serves every trace");
  if (!last) a->default_speed = v;
  else if (isnan(last->speed)) last->speed = v;
  else return cli_fail(err, "--speed: trace '%s' has a speed already; put each --speed after its trace", last->path);
  return 0;
}

/* Handles one option of getopt_long; returns 0, 2 (bad usage) or -1 (help printed). */
static int apply_option(const units_system *sys, int code, const char *arg, convert_args *a, char *err) {
  if (code == 1 || code == OPT_SPEED) return trace_or_speed(sys, code, arg, a, err);
  if (code > OPT_SPEED && code < OPT_END && code != OPT_JSON && code != OPT_HELP &&
      cli_once(&a->given[code - OPT_SPEED], long_options[code - OPT_SPEED].name, arg, err))
    return 2;
  switch (code) {
    case OPT_FREE_MASS: return cli_quantity(sys, "free-mass", arg, "kg", "kg", 0, &a->human_mass, err);
    case OPT_BODY_AREA: return body_area_id(arg, &a->body_area, err);
    case OPT_LIMIT: return cli_quantity(sys, "limit", arg, "N", "N", 0, &a->limit, err);
    case OPT_TIME_COLUMN: a->read.time_column = arg; return 0;
    case OPT_FORCE_COLUMN: a->read.force_column = arg; return 0;
    case OPT_TIME_UNIT: return unit_option(arg, 0, &a->unit[0], err);
    case OPT_FORCE_UNIT: return unit_option(arg, 1, &a->unit[1], err);
    case OPT_DEVICE: a->device = arg; return 0;
    case OPT_ONSET: return onset_fraction(arg, &a->options.onset_fraction, err);
    case OPT_DMASS: return cli_quantity(sys, "mass-uncertainty", arg, "kg", "kg", 1, &a->uncertainty.human_mass, err);
    case OPT_DSPEED: return cli_quantity(sys, "speed-uncertainty", arg, "m/s", "mm/s", 1, &a->uncertainty.speed, err);
    case OPT_DMOMENTUM:
      return cli_quantity(sys, "momentum-uncertainty", arg, "N s", "N s", 1, &a->uncertainty.momentum, err);
    case OPT_CASES: a->cases_dir = arg; return 0;
    case OPT_CHART:
      a->chart = arg;
      return charts_path_format(arg) ? 0 : cli_usage(err, "chart", "expected a file name ending in .png or .svg, not '%s'", arg);
    case OPT_JSON: a->json = 1; return 0;
    case OPT_HELP: print_help(); return -1;
    default: return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", arg ? arg : "?");
  }
}

/* Collects argv in order ("-" mode of getopt_long keeps traces and their speeds in sequence); the arguments
 * after "--" are traces. */
static int collect(const units_system *sys, int argc, char **argv, convert_args *a, char *err) {
  opterr = 0;
  optind = 1;
  int code;
  while ((code = getopt_long(argc, argv, "-:", long_options, NULL)) != -1) {
    const char *arg = optarg;
    if (code == '?') return cli_unknown_option(err, PROG, argc, argv, optind, optopt);
    if (code == ':') return cli_fail(err, "%s: missing value", argv[optind - 1]);
    if (code >= OPT_SPEED && cli_value_is_option(argv, optind, optarg))
      return cli_fail(err, "%s: missing value (found '%s')", argv[optind - 2], optarg);
    int rc = apply_option(sys, code, arg, a, err);
    if (rc) return rc;
  }
  for (int i = optind; i < argc; i++)
    if (trace_or_speed(sys, 1, argv[i], a, err)) return 2;
  return 0;
}

/* The range of --device, or the widest of the set's devices. Returns 0 or 2. */
static int device_range(const cases_set *set, convert_args *a, char *err) {
  const cases_device *d = a->device ? cases_find_device(set, a->device) : NULL;
  if (a->device && !d)
    return cli_fail(err, "--device: no device '%s' in %s (try KOLROBOT or PRMS)", a->device, set->devices_path);
  for (size_t i = 0; !a->device && i < set->device_count; i++)
    if (!d || set->devices[i].range_max > d->range_max) d = &set->devices[i];
  if (!d) return 0; /* no devices: the range is unknown (0), no peak is judged against it */
  a->range.min = a->device ? d->range_min : 0;
  a->range.max = d->range_max;
  snprintf(a->range.name, sizeof a->range.name, a->device ? "%s" : "the widest device of cases/devices.yaml (%s)",
           d->name);
  return 0;
}

/* m_H and the limit from the body area where the user did not give them. Returns 0 or 2. */
static int body_area(const cases_set *set, convert_args *a, char *err) {
  if (!a->body_area) return isnan(a->human_mass) ? cli_fail(err, "give --free-mass or --body-area (m_H is needed)") : 0;
  const cases_body_area *area = cases_find_body_area(set, a->body_area);
  if (!area) return cli_fail(err, "--body-area: no body area %d in %s", a->body_area, set->body_areas_path);
  if (isnan(a->human_mass)) a->human_mass = area->region->effective_mass;
  if (isnan(a->limit)) {
    a->limit = cases_transient_force_limit(area);
    if (!(a->limit > 0)) {
      a->limit = NAN;
      a->limit_note = "ISO/TS 15066 permits no transient contact with this body area";
    }
  }
  return 0;
}

/* What convert takes from cases/: the body area's m_H and limit, the device's range. Returns 0, 1 or 2. */
static int apply_cases(convert_args *a, char *err) {
  if (!a->body_area && isnan(a->human_mass)) return cli_fail(err, "give --free-mass or --body-area (m_H is needed)");
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 64];
  if (cases_load_all(cases_dir(a->cases_dir), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  int rc = body_area(&set, a, err);
  if (!rc) rc = device_range(&set, a, err);
  cases_free(&set);
  return rc;
}

/* ---- one trace: its units, its analysis, its conversion, its warnings ---- */

/* Reads it->path with the units in `unit` (NULL: the reader's s and N), and analyses it. Returns 0, 1 or 2. */
static int read_trace(const convert_args *a, convert_item *it, const char *const unit[2], char *err) {
  trace_read_options read = a->read;
  read.time_unit = unit[0] ? unit[0] : "s";
  read.force_unit = unit[1] ? unit[1] : "N";
  char why[CLI_ERR_SIZE - 64];
  trace_read_status st = trace_read_file(it->path, &read, &it->trace, &it->info, why, sizeof why);
  if (st != TRACE_READ_OK) return err_set(err, CLI_ERR_SIZE, st == TRACE_READ_ERR_NOMEM ? 1 : 2, "%s", why);
  if (phys_trace_analyse(&it->trace, &a->options, &it->features, why, sizeof why) != PHYS_OK)
    return cli_fail(err, "%s: %s", it->path, why);
  return 0;
}

/* The source of each unit after a read with the options' units: the header, the option, or neither (the
 * data must tell). An option that contradicts the header is an error. Returns 0 or 2. */
static int unit_sources(const convert_args *a, convert_item *it, int unknown[2], char *err) {
  static const char *const option[2] = {"--time-unit", "--force-unit"};
  for (int w = 0; w < 2; w++) {
    const char *got = w ? it->info.force_unit : it->info.time_unit;
    const char *label = w ? it->info.force_label : it->info.time_label;
    int assumed = w ? it->info.force_unit_assumed : it->info.time_unit_assumed;
    unknown[w] = assumed && !a->unit[w];
    it->source[w] = !assumed ? FROM_HEADER : a->unit[w] ? FROM_OPTION : FROM_DATA;
    if (!assumed && a->unit[w] && strcmp(a->unit[w], got) != 0)
      return cli_fail(err, "%s: %s %s contradicts the header: column '%s' is in %s", it->path, option[w], a->unit[w],
                      label, got);
    snprintf(it->basis[w], BASIS_SIZE, "%s%s", !assumed ? "from the header" : a->unit[w] ? "given by " : "",
             assumed && a->unit[w] ? option[w] : "");
  }
  return 0;
}

/* Reads and checks one trace: units from the header, the options or the data, then p, m_R* and F_free, then
 * the warnings. Returns 0, 1 or 2. */
static int convert_item_run(convert_args *a, convert_item *it, char *err) {
  int unknown[2], rc = read_trace(a, it, a->unit, err);
  if (!rc) rc = unit_sources(a, it, unknown, err);
  if (rc) return rc;
  const char *unit[2] = {a->unit[0], a->unit[1]};
  if (unknown[0] && convck_infer_time(&it->trace, &it->features, it->path, it->info.time_label, &unit[0],
                                      it->basis[0], BASIS_SIZE, err))
    return 2;
  if (unknown[1] && convck_infer_force(&it->features, &a->range, it->path, it->info.force_label, &unit[1],
                                       it->basis[1], BASIS_SIZE, err))
    return 2;
  if ((unknown[0] && strcmp(unit[0], "s")) || (unknown[1] && strcmp(unit[1], "N"))) {
    if ((rc = read_trace(a, it, unit, err))) return rc;
  }
  for (int w = 0; w < 2; w++)
    if (unknown[w])
      snprintf(it->warnings[it->warning_count++], CONVCK_WARNING_SIZE, "the %s unit %s is inferred from the data "
               "(the file names none): give --%s-unit %s to be sure", w ? "force" : "time", unit[w],
               w ? "force" : "time", unit[w]);
  char why[CLI_ERR_SIZE - 64];
  if (phys_convert(it->features.peak_force, it->features.momentum, it->features.momentum_triangle, it->speed,
                   a->human_mass, &a->uncertainty, &it->conversion, why, sizeof why) != PHYS_OK)
    return cli_fail(err, "%s: %s", it->path, why);
  it->warning_count += convck_warnings(&it->trace, &it->features, &it->conversion, &a->range,
                                       it->warnings + it->warning_count, CONVCK_WARNINGS);
  return 0;
}

/* Reads, analyses and converts every trace. Returns 0, or 1 or 2 with err. */
static int convert_all(convert_args *a, char *err) {
  for (size_t i = 0; i < a->count; i++) {
    convert_item *it = &a->items[i];
    if (isnan(it->speed)) it->speed = a->default_speed;
    if (isnan(it->speed)) return cli_fail(err, "%s: no --speed for this trace", it->path);
    int rc = convert_item_run(a, it, err);
    if (rc) return rc;
  }
  return 0;
}

/* The permissible speeds of the fixed, converted and converted-triangle lines. */
static const char *const line_name[3] = {"fixed PFMD", "converted (p)", "converted (p_app)"};
static const char *const line_key[3] = {"fixed", "converted", "converted_triangle"};

typedef struct {
  double speed[3];         /* [m/s]; NAN when undefined */
  int extrapolated[3];     /* 1: outside the traces' speeds */
  double v_min, v_max;     /* [m/s] the traces' speeds */
  char warnings[3][CONVCK_WARNING_SIZE];
  size_t warning_count;
} convert_speeds;

/* The permissible speeds at the limit from force-speed lines, each marked extrapolated (in words too) when
 * it lies outside the traces' speeds. */
static void permissible_speeds(const convert_args *a, convert_speeds *out) {
  double v[MAX_TRACES], f[3][MAX_TRACES];
  memset(out, 0, sizeof *out);
  out->v_min = INFINITY, out->v_max = -INFINITY;
  for (size_t i = 0; i < a->count; i++) {
    v[i] = a->items[i].speed;
    out->v_min = fmin(out->v_min, v[i]), out->v_max = fmax(out->v_max, v[i]);
    f[0][i] = a->items[i].features.peak_force;
    f[1][i] = a->items[i].conversion.free_peak_force;
    f[2][i] = a->items[i].conversion.free_peak_force_triangle;
  }
  for (int k = 0; k < 3; k++) {
    phys_line line;
    double s = out->speed[k] = NAN;
    if (!isnan(a->limit) && phys_line_fit(v, f[k], a->count, &line, NULL, 0) == PHYS_OK)
      s = out->speed[k] = phys_line_speed_at(&line, a->limit);
    out->extrapolated[k] = isfinite(s) && (s > out->v_max * (1 + 1e-9) || s < out->v_min * (1 - 1e-9));
    if (out->extrapolated[k])
      snprintf(out->warnings[out->warning_count++], CONVCK_WARNING_SIZE,
               "the permissible speed %s %.1f mm/s is extrapolated %s the traces' speeds (%.6g to %.6g mm/s): "
               "measure at that speed to confirm it", line_name[k], s * 1e3, s > out->v_max ? "above" : "below",
               out->v_min * 1e3, out->v_max * 1e3);
  }
}

/* A list of warnings as a JSON array of strings. */
static void add_warnings(cJSON *o, const char (*w)[CONVCK_WARNING_SIZE], size_t n) {
  cJSON *list = cJSON_AddArrayToObject(o, "warnings");
  for (size_t i = 0; i < n; i++) cJSON_AddItemToArray(list, cJSON_CreateString(w[i]));
}

static cJSON *item_json(const convert_args *a, const convert_item *it) {
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "trace", it->path);
  json_number(o, "speed_m_s", it->speed);
  cJSON_AddStringToObject(o, "time_unit", it->info.time_unit);
  cJSON_AddStringToObject(o, "time_unit_source", unit_source_name[it->source[0]]);
  cJSON_AddStringToObject(o, "time_unit_basis", it->basis[0]);
  cJSON_AddStringToObject(o, "force_unit", it->info.force_unit);
  cJSON_AddStringToObject(o, "force_unit_source", unit_source_name[it->source[1]]);
  cJSON_AddStringToObject(o, "force_unit_basis", it->basis[1]);
  json_number(o, "peak_force_N", it->features.peak_force);
  json_number(o, "contact_start_s", it->features.contact_start);
  json_number(o, "peak_time_s", it->features.peak_time);
  json_number(o, "contact_duration_s", it->features.contact_duration);
  json_number(o, "momentum_Ns", it->features.momentum);
  json_number(o, "momentum_triangle_Ns", it->features.momentum_triangle);
  json_number(o, "apparent_mass_kg", it->conversion.apparent_mass);
  json_number(o, "apparent_mass_triangle_kg", it->conversion.apparent_mass_triangle);
  json_number(o, "factor", it->conversion.factor);
  json_number(o, "free_peak_force_N", it->conversion.free_peak_force);
  json_number(o, "free_peak_force_triangle_N", it->conversion.free_peak_force_triangle);
  json_number(o, "free_peak_force_low_N", it->conversion.free_peak_low);
  json_number(o, "free_peak_force_high_N", it->conversion.free_peak_high);
  json_number(o, "human_mass_kg", a->human_mass);
  json_number(o, "limit_N", a->limit);
  add_warnings(o, it->warnings, it->warning_count);
  return o;
}

/* Several traces: the permissible speeds, each with "..._extrapolated", and the traces' speed range. */
static void speeds_json(cJSON *root, const convert_speeds *sp) {
  char key[96];
  json_number(root, "trace_speed_min_mm_s", sp->v_min * 1e3);
  json_number(root, "trace_speed_max_mm_s", sp->v_max * 1e3);
  for (int k = 0; k < 3; k++) {
    snprintf(key, sizeof key, "permissible_speed_%s_mm_s", line_key[k]);
    json_number(root, key, sp->speed[k] * 1e3);
    snprintf(key, sizeof key, "permissible_speed_%s_extrapolated", line_key[k]);
    cJSON_AddBoolToObject(root, key, sp->extrapolated[k]);
  }
  add_warnings(root, sp->warnings, sp->warning_count);
}

/* One trace: a flat object; several: {"traces": [...], limit, permissible speeds, warnings}. Each warning
 * also goes to stderr. */
static int print_json(const convert_args *a, const convert_speeds *sp) {
  cJSON *root;
  if (a->count == 1) {
    root = item_json(a, &a->items[0]);
  } else {
    root = cJSON_CreateObject();
    cJSON *list = cJSON_AddArrayToObject(root, "traces");
    for (size_t i = 0; i < a->count; i++) cJSON_AddItemToArray(list, item_json(a, &a->items[i]));
    json_number(root, "human_mass_kg", a->human_mass);
    json_number(root, "limit_N", a->limit);
    speeds_json(root, sp);
  }
  char *text = cJSON_PrintUnformatted(root);
  int ok = text && printf("%s\n", text) > 0;
  free(text);
  cJSON_Delete(root);
  for (size_t i = 0; i < a->count; i++)
    for (size_t w = 0; w < a->items[i].warning_count; w++)
      fprintf(stderr, PROG ": warning: %s: %s\n", a->items[i].path, a->items[i].warnings[w]);
  for (size_t w = 0; a->count > 1 && w < sp->warning_count; w++)
    fprintf(stderr, PROG ": warning: %s\n", sp->warnings[w]);
  return ok ? 0 : 1;
}

static void print_item(const convert_item *it) {
  const phys_trace_features *f = &it->features;
  const phys_conversion *c = &it->conversion;
  printf("%s at %.6g mm/s\n", it->path, it->speed * 1e3);
  printf("  time  '%s' in %s (%s)\n", it->info.time_label, it->info.time_unit, it->basis[0]);
  printf("  force '%s' in %s (%s)\n", it->info.force_label, it->info.force_unit, it->basis[1]);
  printf("  fixed peak force F_fixed      %10.4g N    at t_max %.6g ms\n", f->peak_force, f->peak_time * 1e3);
  printf("  contact start t0              %10.6g ms\n", f->contact_start * 1e3);
  printf("  momentum p / triangle p_app   %10.4g / %.4g N s\n", f->momentum, f->momentum_triangle);
  printf("  apparent robot mass m_R*      %10.4g kg   (triangle %.4g kg)\n", c->apparent_mass,
         c->apparent_mass_triangle);
  printf("  factor c                      %10.4f      (triangle %.4f)\n", c->factor, c->factor_triangle);
  printf("  free peak force F_free        %10.4g N    (triangle %.4g N)\n", c->free_peak_force,
         c->free_peak_force_triangle);
  if (c->delta_factor > 0)
    printf("  uncertainty band of F_free    %10.4g ... %.4g N\n", c->free_peak_low, c->free_peak_high);
  for (size_t w = 0; w < it->warning_count; w++) printf("  warning: %s\n", it->warnings[w]);
}

static void print_table(const convert_args *a, const convert_speeds *sp) {
  printf("m_H = %.4g kg", a->human_mass);
  if (!isnan(a->limit)) printf(", force limit %.4g N", a->limit);
  else if (a->limit_note) printf(", no force limit: %s", a->limit_note);
  printf("\n\n");
  for (size_t i = 0; i < a->count; i++) print_item(&a->items[i]);
  if (a->count < 2 || isnan(a->limit)) return;
  printf("\npermissible speed at %.4g N (force-speed lines through the %zu traces at %.6g to %.6g mm/s)\n", a->limit,
         a->count, sp->v_min * 1e3, sp->v_max * 1e3);
  for (int k = 0; k < 3; k++)
    if (isfinite(sp->speed[k]))
      printf("  %-20s %8.1f mm/s%s\n", line_name[k], sp->speed[k] * 1e3,
             !sp->extrapolated[k] ? "" : sp->speed[k] > sp->v_max ? "  extrapolated: above the traces' speeds"
                                                                   : "  extrapolated: below the traces' speeds");
    else
      printf("  %-20s        - (the force does not grow with speed)\n", line_name[k]);
  for (size_t w = 0; w < sp->warning_count; w++) printf("  warning: %s\n", sp->warnings[w]);
}

/* Draws trace i into the --chart file: FILE.png (or .svg) for the first, FILE_2.png, ... for the others. */
static int write_charts(const convert_args *a, char *err) {
  for (size_t i = 0; a->chart && i < a->count; i++) {
    char path[1200], title[256];
    const char *dot = strrchr(a->chart, '.');
    int stem = dot ? (int)(dot - a->chart) : (int)strlen(a->chart);
    if (i == 0) snprintf(path, sizeof path, "%s", a->chart);
    else snprintf(path, sizeof path, "%.*s_%zu%s", stem, a->chart, i + 1, dot ? dot : ".png");
    const char *name = strrchr(a->items[i].path, '/');
    snprintf(title, sizeof title, "%.150s at %g mm/s (fixed PFMD)", name ? name + 1 : a->items[i].path,
             a->items[i].speed * 1e3);
    char why[CLI_ERR_SIZE - 32];
    if (charts_write_trace(path, title, &a->items[i].trace, &a->items[i].features, why, sizeof why) != 0)
      return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  }
  return 0;
}

static int run(convert_args *a, const units_system *sys, int argc, char **argv, char *err) {
  int rc = collect(sys, argc, argv, a, err);
  if (rc) return rc;
  if (a->count == 0) return cli_fail(err, "no trace given (run '" PROG " --help')");
  if ((rc = apply_cases(a, err))) return rc;
  if ((rc = convert_all(a, err))) return rc;
  if ((rc = write_charts(a, err))) return rc;
  convert_speeds speeds;
  permissible_speeds(a, &speeds);
  if (a->json) return print_json(a, &speeds);
  print_table(a, &speeds);
  return 0;
}

int cmd_convert(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  convert_args *a = calloc(1, sizeof *a);
  if (!a) {
    units_free(sys);
    fprintf(stderr, PROG ": out of memory\n");
    return 1;
  }
  a->default_speed = a->human_mass = a->limit = NAN;
  phys_options_default(&a->options);
  a->read = trace_read_options_default();
  int rc = run(a, sys, argc, argv, err);
  if (rc > 0) fprintf(stderr, PROG ": %s\n", err);
  for (size_t i = 0; i < a->count; i++) phys_trace_free(&a->items[i].trace);
  free(a);
  units_free(sys);
  return rc < 0 ? 0 : rc;
}
