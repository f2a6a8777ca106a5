/* explorer/commands/cmd_limits.c: `pfmd-explorer limits`, the ISO/TS 15066 body-area table and Annex A speeds.
 *
 * Annex A (A.6): v_max = F_max / sqrt(mu k), mu = (1/m_H + 1/m_R)^-1, m_R = M/2 + m_L, with the transient
 * force limit F_max (2 x Table A.2 for areas 4..29, none for 1..3) and k, m_H of Table A.3.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "explorer/cli/cli.h"
#include "explorer/study/cases.h"
#include "explorer/commands/commands.h"
#include "explorer/cli/units.h"
#include "explorer/io/json.h"
#include "physics/conversion.h"

#define PROG "pfmd-explorer limits"

typedef struct {
  int body_area;        /* 0: all */
  double robot_mass;    /* m_R [kg]; NAN: none */
  const char *robot;    /* robot name; NULL: none */
  double payload;       /* [kg] with --robot; NAN until given */
  const char *cases_dir;
  int json;
} limits_args;

enum { OPT_BODY_AREA = 256, OPT_ROBOT_MASS, OPT_ROBOT, OPT_PAYLOAD, OPT_CASES, OPT_JSON, OPT_HELP };

static const struct option long_options[] = {
    {"body-area", required_argument, NULL, OPT_BODY_AREA}, {"robot-mass", required_argument, NULL, OPT_ROBOT_MASS},
    {"robot", required_argument, NULL, OPT_ROBOT},         {"payload", required_argument, NULL, OPT_PAYLOAD},
    {"cases", required_argument, NULL, OPT_CASES},         {"json", no_argument, NULL, OPT_JSON},
    {"help", no_argument, NULL, OPT_HELP},                 {NULL, 0, NULL, 0},
};

static void print_help(void) {
  printf("Usage: " PROG " [--body-area ID] [--robot-mass M | --robot NAME --payload M] [--json]\n"
         "Prints the ISO/TS 15066 body areas (Table A.2 limits, Table A.3 spring constant and mass, the PFMD\n"
         "spring and pad that mimic each) and, with a robot, the Annex A permissible speed of a transient\n"
         "contact: v = F / sqrt(mu k), mu = (1/m_H + 1/m_R)^-1, F = 2 x the quasi-static force limit.\n\n"
         "  --body-area ID      one area (1..29); default all\n"
         "  --robot-mass M      the robot's effective mass m_R [kg]\n"
         "  --robot NAME        a robot of cases/robots.yaml: m_R = M/2 + payload (Annex A)\n"
         "  --payload M         payload with tool [kg], with --robot\n"
         "  --cases DIR         the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
         "  --json              print the table as JSON\n"
         "  --help              show this text\n"
         "Each option is given once; '--' ends the options.\n");
}


static int mass(const units_system *sys, const char *option, const char *text, double *out, char *err) {
  char why[256];
  if (units_parse(sys, text, "kg", "kg", out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--%s: %s", option, why);
  if (!(*out > 0) && !(strcmp(option, "payload") == 0 && *out == 0))
    return cli_fail(err, "--%s: must be positive, not '%s'", option, text);
  return cli_plausible(option, "kg", *out, text, err);
}

static int collect(const units_system *sys, int argc, char **argv, limits_args *a, char *err) {
  opterr = 0;
  optind = 1;
  int code;
  const char *given[OPT_HELP - OPT_BODY_AREA + 1] = {NULL};
  while ((code = getopt_long(argc, argv, ":", long_options, NULL)) != -1) {
    char *end;
    if (code == '?') return cli_unknown_option(err, PROG, argc, argv, optind, optopt);
    if (code >= OPT_BODY_AREA && code < OPT_JSON) { /* long_options lists them in the order of their codes */
      if (cli_value_is_option(argv, optind, optarg)) return cli_fail(err, "%s: missing value", argv[optind - 2]);
      if (cli_once(&given[code - OPT_BODY_AREA], long_options[code - OPT_BODY_AREA].name, optarg, err)) return 2;
    }
    switch (code) {
      case OPT_BODY_AREA:
        a->body_area = (int)strtol(optarg, &end, 10);
        if (end == optarg || *end || a->body_area < 1 || a->body_area > 29)
          return cli_fail(err, "--body-area: expected an ISO/TS 15066 body area ID 1..29, not '%s'", optarg);
        break;
      case OPT_ROBOT_MASS: if (mass(sys, "robot-mass", optarg, &a->robot_mass, err)) return 2; break;
      case OPT_ROBOT: a->robot = optarg; break;
      case OPT_PAYLOAD: if (mass(sys, "payload", optarg, &a->payload, err)) return 2; break;
      case OPT_CASES: a->cases_dir = optarg; break;
      case OPT_JSON: a->json = 1; break;
      case OPT_HELP: print_help(); return -1;
      default: return cli_fail(err, "%s: missing value", argv[optind - 1]); /* ':' */
    }
  }
  if (optind < argc) return cli_fail(err, "unexpected argument '%s'", argv[optind]);
  if (a->robot && !isnan(a->robot_mass)) return cli_fail(err, "--robot-mass and --robot exclude each other");
  if (a->robot && isnan(a->payload)) return cli_fail(err, "--robot needs --payload (payload with tool, kg)");
  if (!a->robot && !isnan(a->payload)) return cli_fail(err, "--payload goes with --robot");
  return 0;
}

/* The Annex A speed [m/s] for area with robot mass m_r, NAN when transient contact is not permitted. */
static double annex_a_speed(const cases_body_area *area, double m_r) {
  double limit = cases_transient_force_limit(area);
  if (!(limit > 0) || isnan(m_r)) return NAN;
  return phys_iso_speed_for_force(limit, area->region->spring_stiffness, area->region->effective_mass, m_r);
}


static cJSON *area_json(const cases_body_area *area, double m_r) {
  cJSON *o = cJSON_CreateObject();
  double transient = cases_transient_force_limit(area);
  cJSON_AddNumberToObject(o, "id", area->id);
  cJSON_AddStringToObject(o, "name", area->name);
  cJSON_AddStringToObject(o, "region", area->region->name);
  json_number(o, "pressure_limit_N_per_cm2", area->pressure_limit * 1e-4);
  json_number(o, "force_limit_N", area->force_limit);
  json_number(o, "transient_force_limit_N", transient > 0 ? transient : NAN);
  json_number(o, "spring_constant_N_per_mm", area->region->spring_stiffness * 1e-3);
  json_number(o, "effective_mass_kg", area->region->effective_mass);
  json_number(o, "pfmd_spring_N_per_mm", area->pfmd_spring * 1e-3);
  cJSON_AddStringToObject(o, "pfmd_pad", area->pfmd_pad);
  json_number(o, "energy_limit_J", transient > 0 ? phys_iso_energy_limit(transient, area->region->spring_stiffness) : NAN);
  json_number(o, "permissible_speed_mm_s", annex_a_speed(area, m_r) * 1e3);
  return o;
}

static int print_json(const cases_set *set, const limits_args *a, double m_r) {
  cJSON *root = cJSON_CreateObject();
  json_number(root, "robot_mass_kg", m_r);
  cJSON *list = cJSON_AddArrayToObject(root, "body_areas");
  for (size_t i = 0; i < set->body_area_count; i++)
    if (!a->body_area || set->body_areas[i].id == a->body_area)
      cJSON_AddItemToArray(list, area_json(&set->body_areas[i], m_r));
  char *text = cJSON_PrintUnformatted(root);
  int ok = text && printf("%s\n", text) > 0;
  free(text);
  cJSON_Delete(root);
  return ok ? 0 : 1;
}

static void print_table(const cases_set *set, const limits_args *a, double m_r) {
  if (!isnan(m_r)) printf("Annex A speeds for a robot mass m_R = %.4g kg\n\n", m_r);
  printf("%3s  %-34s %-18s %8s %7s %9s %7s %6s  %-12s %9s\n", "ID", "body area", "region", "p [N/cm2]", "F [N]",
         "F_tr [N]", "K[N/mm]", "m_H", "PFMD", isnan(m_r) ? "" : "v [mm/s]");
  for (size_t i = 0; i < set->body_area_count; i++) {
    const cases_body_area *b = &set->body_areas[i];
    if (a->body_area && b->id != a->body_area) continue;
    double transient = cases_transient_force_limit(b), v = annex_a_speed(b, m_r);
    char pfmd[32], tr[16], speed[16] = "";
    snprintf(pfmd, sizeof pfmd, "%g N/mm %s", b->pfmd_spring * 1e-3, b->pfmd_pad);
    if (transient > 0) snprintf(tr, sizeof tr, "%.0f", transient); else snprintf(tr, sizeof tr, "none");
    if (!isnan(m_r)) snprintf(speed, sizeof speed, isfinite(v) ? "%.0f" : "-", v * 1e3);
    printf("%3d  %-34s %-18s %8.0f %7.0f %9s %7.0f %6.1f  %-12s %9s\n", b->id, b->name, b->region->name,
           b->pressure_limit * 1e-4, b->force_limit, tr, b->region->spring_stiffness * 1e-3,
           b->region->effective_mass, pfmd, speed);
  }
  printf("\nSources: ISO/TS 15066:2016 Tables A.2, A.3 (via cases/body_areas.yaml). F_tr: transient limit,\n"
         "none where ISO/TS 15066 permits no transient contact.\n");
}

/* The robot mass of the command line: --robot-mass, or Annex A's M/2 + payload of --robot. */
static int robot_mass(const cases_set *set, const limits_args *a, double *m_r, char *err) {
  *m_r = a->robot_mass;
  if (!a->robot) return 0;
  const cases_robot *r = cases_find_robot(set, a->robot);
  if (!r) return cli_fail(err, "--robot: no robot '%s' in %s", a->robot, set->robots_path);
  *m_r = phys_iso_robot_mass(r->moving_mass, a->payload);
  return 0;
}

static int run(const units_system *sys, int argc, char **argv, char *err) {
  limits_args a = {.robot_mass = NAN, .payload = NAN};
  int rc = collect(sys, argc, argv, &a, err);
  if (rc) return rc;
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 16];
  if (cases_load_all(cases_dir(a.cases_dir), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  double m_r;
  rc = robot_mass(&set, &a, &m_r, err);
  if (!rc && a.body_area && !cases_find_body_area(&set, a.body_area))
    rc = cli_fail(err, "--body-area: no body area %d in %s", a.body_area, set.body_areas_path);
  if (!rc) {
    if (a.json) rc = print_json(&set, &a, m_r);
    else print_table(&set, &a, m_r);
  }
  cases_free(&set);
  return rc;
}

int cmd_limits(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  int rc = run(sys, argc, argv, err);
  if (rc > 0) fprintf(stderr, PROG ": %s\n", err);
  units_free(sys);
  return rc < 0 ? 0 : rc;
}
