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

/* One trace of the command line and what became of it. */
typedef struct {
  const char *path;
  double speed;            /* [m/s]; NAN until given */
  phys_trace trace;
  phys_trace_features features;
  phys_conversion conversion;
} convert_item;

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
  const char *cases_dir;
  const char *chart;       /* --chart FILE.png; NULL: none */
  int json;
} convert_args;

enum { OPT_SPEED = 256, OPT_FREE_MASS, OPT_BODY_AREA, OPT_LIMIT, OPT_TIME_COLUMN, OPT_FORCE_COLUMN,
       OPT_ONSET, OPT_DMASS, OPT_DSPEED, OPT_DMOMENTUM, OPT_CASES, OPT_CHART, OPT_JSON, OPT_HELP };

static const struct option long_options[] = {
    {"speed", required_argument, NULL, OPT_SPEED},
    {"free-mass", required_argument, NULL, OPT_FREE_MASS},
    {"body-area", required_argument, NULL, OPT_BODY_AREA},
    {"limit", required_argument, NULL, OPT_LIMIT},
    {"time-column", required_argument, NULL, OPT_TIME_COLUMN},
    {"force-column", required_argument, NULL, OPT_FORCE_COLUMN},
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
      "  --onset-fraction X      t0 threshold as a fraction of the peak (default 0.01; '2%%' works)\n"
      "  --mass-uncertainty M    uncertainty of m_H [kg] for the band (seed Eq. 6.3), default 0\n"
      "  --speed-uncertainty V   uncertainty of v [mm/s], default 0\n"
      "  --momentum-uncertainty P  uncertainty of p [N s], default 0\n"
      "  --cases DIR             the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
      "  --chart FILE.png        draw each trace with t0, t_max, p and p_app (FILE_2.png, ... for more)\n"
      "  --json                  print the results as JSON\n"
      "  --help                  show this text\n"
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

/* Handles one option of getopt_long; returns 0, 2 (bad usage) or -1 (help printed). */
static int apply_option(const units_system *sys, int code, const char *arg, convert_args *a, char *err) {
  convert_item *last = a->count ? &a->items[a->count - 1] : NULL;
  switch (code) {
    case 1:
      if (a->count == MAX_TRACES) return cli_fail(err, "at most %d traces at once", MAX_TRACES);
      a->items[a->count++] = (convert_item){.path = arg, .speed = NAN};
      return 0;
    case OPT_SPEED: {
      double v;
      if (cli_quantity(sys, "speed", arg, "m/s", "mm/s", 0, &v, err)) return 2;
      if (!last) a->default_speed = v;
      else if (isnan(last->speed)) last->speed = v;
      else return cli_fail(err, "--speed: trace '%s' has a speed already; put each --speed after its trace", last->path);
      return 0;
    }
    case OPT_FREE_MASS: return cli_quantity(sys, "free-mass", arg, "kg", "kg", 0, &a->human_mass, err);
    case OPT_BODY_AREA: return body_area_id(arg, &a->body_area, err);
    case OPT_LIMIT: return cli_quantity(sys, "limit", arg, "N", "N", 0, &a->limit, err);
    case OPT_TIME_COLUMN: a->read.time_column = arg; return 0;
    case OPT_FORCE_COLUMN: a->read.force_column = arg; return 0;
    case OPT_ONSET: return onset_fraction(arg, &a->options.onset_fraction, err);
    case OPT_DMASS: return cli_quantity(sys, "mass-uncertainty", arg, "kg", "kg", 1, &a->uncertainty.human_mass, err);
    case OPT_DSPEED: return cli_quantity(sys, "speed-uncertainty", arg, "m/s", "mm/s", 1, &a->uncertainty.speed, err);
    case OPT_DMOMENTUM:
      return cli_quantity(sys, "momentum-uncertainty", arg, "N s", "N s", 1, &a->uncertainty.momentum, err);
    case OPT_CASES: a->cases_dir = arg; return 0;
    case OPT_CHART: a->chart = arg; return 0;
    case OPT_JSON: a->json = 1; return 0;
    case OPT_HELP: print_help(); return -1;
    case ':': return cli_fail(err, "%s: missing value", optind > 0 ? "an option" : "option");
    default: return cli_fail(err, "unknown option '%s'", arg ? arg : "?");
  }
}

/* Collects argv in order ("-" mode of getopt_long keeps traces and their speeds in sequence). */
static int collect(const units_system *sys, int argc, char **argv, convert_args *a, char *err) {
  opterr = 0;
  optind = 1;
  int code;
  while ((code = getopt_long(argc, argv, "-:", long_options, NULL)) != -1) {
    const char *arg = optarg;
    if (code == '?') arg = argv[optind - 1];
    if (code == ':') return cli_fail(err, "%s: missing value", argv[optind - 1]);
    if (code >= OPT_SPEED && code != OPT_JSON && code != OPT_HELP && optarg && strncmp(optarg, "--", 2) == 0)
      return cli_fail(err, "%s: missing value (found '%s')", argv[optind - 2], optarg);
    int rc = apply_option(sys, code, arg, a, err);
    if (rc) return rc;
  }
  return 0;
}

/* m_H and the limit from the body area where the user did not give them. Returns 0, 1 or 2. */
static int apply_body_area(convert_args *a, char *err) {
  if (!a->body_area) return isnan(a->human_mass) ? cli_fail(err, "give --free-mass or --body-area (m_H is needed)") : 0;
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 64];
  if (cases_load_all(cases_dir(a->cases_dir), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  const cases_body_area *area = cases_find_body_area(&set, a->body_area);
  int rc = 0;
  if (!area) {
    rc = cli_fail(err, "--body-area: no body area %d in %s", a->body_area, set.body_areas_path);
  } else {
    if (isnan(a->human_mass)) a->human_mass = area->region->effective_mass;
    if (isnan(a->limit)) {
      a->limit = cases_transient_force_limit(area);
      if (!(a->limit > 0)) {
        a->limit = NAN;
        a->limit_note = "ISO/TS 15066 permits no transient contact with this body area";
      }
    }
  }
  cases_free(&set);
  return rc;
}

/* Reads, analyses and converts every trace. Returns 0, or 2 with err for a bad file. */
static int convert_all(convert_args *a, char *err) {
  for (size_t i = 0; i < a->count; i++) {
    convert_item *it = &a->items[i];
    if (isnan(it->speed)) it->speed = a->default_speed;
    if (isnan(it->speed)) return cli_fail(err, "%s: no --speed for this trace", it->path);
    char why[CLI_ERR_SIZE - 64];
    if (trace_read_file(it->path, &a->read, &it->trace, NULL, why, sizeof why) != TRACE_READ_OK)
      return cli_fail(err, "%s", why);
    if (phys_trace_analyse(&it->trace, &a->options, &it->features, why, sizeof why) != PHYS_OK)
      return cli_fail(err, "%s: %s", it->path, why);
    if (phys_convert(it->features.peak_force, it->features.momentum, it->features.momentum_triangle, it->speed,
                     a->human_mass, &a->uncertainty, &it->conversion, why, sizeof why) != PHYS_OK)
      return cli_fail(err, "%s: %s", it->path, why);
  }
  return 0;
}

/* Permissible speeds [m/s] of the fixed, converted and converted-triangle lines (NAN when undefined). */
static void permissible_speeds(const convert_args *a, double speeds[3]) {
  double v[MAX_TRACES], f[3][MAX_TRACES];
  for (size_t i = 0; i < a->count; i++) {
    v[i] = a->items[i].speed;
    f[0][i] = a->items[i].features.peak_force;
    f[1][i] = a->items[i].conversion.free_peak_force;
    f[2][i] = a->items[i].conversion.free_peak_force_triangle;
  }
  for (int k = 0; k < 3; k++) {
    phys_line line;
    speeds[k] = NAN;
    if (!isnan(a->limit) && phys_line_fit(v, f[k], a->count, &line, NULL, 0) == PHYS_OK)
      speeds[k] = phys_line_speed_at(&line, a->limit);
  }
}


static cJSON *item_json(const convert_args *a, const convert_item *it) {
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "trace", it->path);
  json_number(o, "speed_m_s", it->speed);
  json_number(o, "peak_force_N", it->features.peak_force);
  json_number(o, "contact_start_s", it->features.contact_start);
  json_number(o, "peak_time_s", it->features.peak_time);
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
  return o;
}

/* One trace: a flat object; several: {"traces": [...], limit, permissible speeds}. */
static int print_json(const convert_args *a, const double speeds[3]) {
  cJSON *root;
  if (a->count == 1) {
    root = item_json(a, &a->items[0]);
  } else {
    root = cJSON_CreateObject();
    cJSON *list = cJSON_AddArrayToObject(root, "traces");
    for (size_t i = 0; i < a->count; i++) cJSON_AddItemToArray(list, item_json(a, &a->items[i]));
    json_number(root, "human_mass_kg", a->human_mass);
    json_number(root, "limit_N", a->limit);
    json_number(root, "permissible_speed_fixed_mm_s", speeds[0] * 1e3);
    json_number(root, "permissible_speed_converted_mm_s", speeds[1] * 1e3);
    json_number(root, "permissible_speed_converted_triangle_mm_s", speeds[2] * 1e3);
  }
  char *text = cJSON_PrintUnformatted(root);
  int ok = text && printf("%s\n", text) > 0;
  free(text);
  cJSON_Delete(root);
  return ok ? 0 : 1;
}

static void print_item(const convert_item *it) {
  const phys_trace_features *f = &it->features;
  const phys_conversion *c = &it->conversion;
  printf("%s at %.6g mm/s\n", it->path, it->speed * 1e3);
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
}

static void print_table(const convert_args *a, const double speeds[3]) {
  printf("m_H = %.4g kg", a->human_mass);
  if (!isnan(a->limit)) printf(", force limit %.4g N", a->limit);
  else if (a->limit_note) printf(", no force limit: %s", a->limit_note);
  printf("\n\n");
  for (size_t i = 0; i < a->count; i++) print_item(&a->items[i]);
  if (a->count < 2 || isnan(a->limit)) return;
  const char *names[3] = {"fixed PFMD", "converted (p)", "converted (p_app)"};
  printf("\npermissible speed at %.4g N (force-speed lines through the %zu traces)\n", a->limit, a->count);
  for (int k = 0; k < 3; k++)
    if (isfinite(speeds[k])) printf("  %-20s %8.1f mm/s\n", names[k], speeds[k] * 1e3);
    else printf("  %-20s        - (the force does not grow with speed)\n", names[k]);
}

/* Draws trace i into the --chart file: FILE.png for the first, FILE_2.png, ... for the others. */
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
  if ((rc = apply_body_area(a, err))) return rc;
  if ((rc = convert_all(a, err))) return rc;
  if ((rc = write_charts(a, err))) return rc;
  double speeds[3];
  permissible_speeds(a, speeds);
  if (a->json) return print_json(a, speeds);
  print_table(a, speeds);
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
