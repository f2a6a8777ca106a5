/* explorer/commands/cmd_mass.c: `pfmd-explorer mass`, a robot's apparent mass at the contact point.
 *
 * Khatib's operational-space inertia (physics/robot_mass.h) from the robot's kinematics and mass
 * properties in cases/robots.yaml: m_R with the reflected rotor inertias, m_L without them (links and
 * payload), m_D = m_R - m_L, beside ISO/TS 15066 Annex A's M/2 + m_L (M: the robot's moving mass, m_L: the
 * payload). Lists on the command line ("-90,-120,-126,67,90,0deg") share the unit written after the last
 * value; a value may carry its own.
 */
#include <ctype.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <cjson/cJSON.h>

#include "explorer/cli/cli.h"
#include "explorer/study/cases.h"
#include "explorer/study/robot_payload.h"
#include "explorer/commands/commands.h"
#include "explorer/cli/units.h"
#include "explorer/io/json.h"
#include "explorer/io/urdf.h"
#include "physics/conversion.h"
#include "physics/robot_mass.h"

#define PROG "pfmd-explorer mass"
#define HINT "see '" PROG " --help'"
#define ITEM_SIZE 64
#define RAD_TO_DEG (180.0 / 3.14159265358979323846)

typedef struct {
  const char *robot;
  const char *urdf;      /* --urdf FILE: a robot of its own, with --base and --tool */
  const char *base;
  const char *tool;
  const char *joints;    /* text of --joints; NULL: the robot's Table 2 configuration */
  const char *payload;   /* text of --payload */
  const char *direction; /* text of --direction; NULL or "tool": the tool axis at the pose */
  const char *offset;    /* text of --offset; NULL: the robot's tool_offset_m, else the flange */
  const char *cases_dir;
  int json;
} mass_args;

/* What the command computes with, after reading the options against the robot. */
typedef struct {
  const cases_robot *robot;    /* the robot of --robot; NULL with --urdf */
  const urdf_robot *urdf;      /* the robot of --urdf; NULL with --robot */
  const char *name;            /* the robot's name */
  const char *model;           /* the kinematic model's name (a stand-in's may differ) */
  double rated_payload;        /* [kg]; 0: not known (--urdf) */
  double moving_mass;          /* M [kg] of ISO/TS 15066 Annex A */
  const char *rotor_basis;     /* where the rotor inertias come from; NULL: none given */
  phys_arm arm;
  int joint_count;
  double joints[PHYS_ARM_MAX_JOINTS]; /* [rad], [m] for a prismatic joint */
  double payload;              /* [kg] */
  double offset[3];            /* [m] flange frame */
  const char *offset_basis;    /* the robot file's basis of the default offset; NULL when given or none */
  int tool_direction;          /* 1: the direction is the tool axis at the pose */
  double direction[3];         /* the given direction (tool_direction 0) */
} mass_setup;

enum {
  OPT_ROBOT = 256, OPT_JOINTS, OPT_PAYLOAD, OPT_DIRECTION, OPT_OFFSET, OPT_CASES, OPT_URDF, OPT_BASE, OPT_TOOL,
  OPT_JSON, OPT_HELP
};

static const struct option long_options[] = {
    {"robot", required_argument, NULL, OPT_ROBOT},         {"joints", required_argument, NULL, OPT_JOINTS},
    {"payload", required_argument, NULL, OPT_PAYLOAD},     {"direction", required_argument, NULL, OPT_DIRECTION},
    {"offset", required_argument, NULL, OPT_OFFSET},       {"cases", required_argument, NULL, OPT_CASES},
    {"urdf", required_argument, NULL, OPT_URDF},           {"base", required_argument, NULL, OPT_BASE},
    {"tool", required_argument, NULL, OPT_TOOL},           {"json", no_argument, NULL, OPT_JSON},
    {"help", no_argument, NULL, OPT_HELP},                 {NULL, 0, NULL, 0},
};

/* What each warning bit means for the user, in bit order (robot_mass.h). */
static const char *const warning_meanings[PHYS_MASS_WARN_COUNT] = {
    "the pose is near a singularity: along its heaviest principal direction the apparent mass is 100 times "
    "the lightest or more, and grows without bound as the pose approaches the singularity",
    "the direction is close to the pose's singular direction: the apparent mass along it is 100 times the "
    "lightest principal mass or more and grows without bound nearer the singularity",
    "the arm cannot move the contact point along this direction at this pose: the apparent mass along it is "
    "unbounded (reported as such, not as a number)",
};

static void print_help(void) {
  printf("Usage: " PROG " --robot NAME --payload MASS [--joints LIST] [--direction X,Y,Z | tool]\n"
         "       [--offset X,Y,Z] [--cases DIR] [--json]\n"
         "       " PROG " --urdf FILE --base LINK --tool LINK --joints LIST [--payload MASS] [--direction ...]\n"
         "       [--offset X,Y,Z] [--json]\n"
         "Prints the robot's apparent mass at the contact point along the direction of motion, by Khatib's\n"
         "operational-space method m = 1 / (u^T J M^-1 J^T u) with the mass matrix M and the Jacobian J of\n"
         "Bullet's multibody model of the robot (cases/robots.yaml: DH or URDF joints, link masses, centres\n"
         "of mass, inertias):\n"
         "  m_R  links, payload and the joints' reflected rotor inertias (assumed values: see robots.yaml)\n"
         "  m_L  links and payload only (the link side of the two-mass model)\n"
         "  m_D  m_R - m_L, the drive side\n"
         "beside ISO/TS 15066 Annex A's M/2 + m_L (M: the robot's moving mass, m_L: the payload).\n"
         "With --robot it then prints the two-mass model `simulate --robot` and `sweep` use for this payload\n"
         "(m_L, m_D, c_T at robots.yaml's pose and contact offset): a payload pinned in robots.yaml keeps its\n"
         "values; any other one takes m_L from Khatib, m_D from Khatib with the rotor inertias x the robot's\n"
         "calibrated payload_model factor, c_T from the payload_model, and says so.\n\n"
         "  --robot NAME        a robot of cases/robots.yaml (UR3e, UR10e, M0607, Panda)\n"
         "  --urdf FILE         instead, a robot of your own from its URDF: the chain of joints from the link\n"
         "  --base LINK         --base (fixed) to the link --tool (the flange), links fixed to them merged;\n"
         "  --tool LINK         no rotor inertias (a URDF holds none: m_D = 0) and M = the moving links' mass\n"
         "  --payload MASS      payload with impactor [kg], a point mass at the contact point (--urdf: 0 kg)\n"
         "  --joints LIST       the joint positions [deg], e.g. -90,-120,-126,67,90,0deg or ...rad (a\n"
         "                      prismatic joint's as a length, 0.2m); default: the robot's impact\n"
         "                      configuration (seed Table 2); required with --urdf, within its limits\n"
         "  --direction X,Y,Z   the direction of motion at contact in the robot's base frame (normalised,\n"
         "                      its sign does not matter), or 'tool' for the tool (flange z) axis at the\n"
         "                      pose, the impactor's axis; default tool\n"
         "  --offset X,Y,Z      the contact point (and payload) in the flange frame [m], e.g. 0,0,50mm;\n"
         "                      default: the robot's tool_offset_m in robots.yaml, else the flange\n"
         "  --cases DIR         the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
         "  --json              print the result as JSON\n"
         "  --help              show this text\n\n"
         "A list's unit follows its last value and applies to every value without its own.\n"
         "Each option is given once; '--' ends the options.\n"
         "Exit status: 0 success (warnings are printed), 1 runtime failure, 2 bad option or value, or a\n"
         "robot without the kinematic data the computation needs.\n");
}


static int collect(int argc, char **argv, mass_args *a, char *err) {
  opterr = 0;
  optind = 1;
  int code;
  const char *given[OPT_HELP - OPT_ROBOT + 1] = {NULL};
  while ((code = getopt_long(argc, argv, ":", long_options, NULL)) != -1) {
    if (code == '?') return cli_unknown_option(err, NULL, argc, argv, optind, optopt); /* HINT follows */
    if (code >= OPT_ROBOT && code < OPT_JSON) { /* long_options lists them in the order of their codes */
      if (cli_value_is_option(argv, optind, optarg)) return cli_fail(err, "%s: missing value", argv[optind - 2]);
      if (cli_once(&given[code - OPT_ROBOT], long_options[code - OPT_ROBOT].name, optarg, err)) return 2;
    }
    switch (code) {
      case OPT_ROBOT: a->robot = optarg; break;
      case OPT_JOINTS: a->joints = optarg; break;
      case OPT_PAYLOAD: a->payload = optarg; break;
      case OPT_DIRECTION: a->direction = optarg; break;
      case OPT_OFFSET: a->offset = optarg; break;
      case OPT_CASES: a->cases_dir = optarg; break;
      case OPT_URDF: a->urdf = optarg; break;
      case OPT_BASE: a->base = optarg; break;
      case OPT_TOOL: a->tool = optarg; break;
      case OPT_JSON: a->json = 1; break;
      case OPT_HELP: print_help(); return -1;
      default: return cli_fail(err, "%s: missing value", argv[optind - 1]); /* ':' */
    }
  }
  if (optind < argc) return cli_fail(err, "unexpected argument '%s'", argv[optind]);
  if (a->urdf) {
    if (a->robot) return cli_fail(err, "give --robot NAME or --urdf FILE, not both");
    if (!a->base || !a->tool)
      return cli_fail(err, "--urdf needs --base LINK and --tool LINK (the fixed link and the flange link)");
    if (!a->joints) return cli_fail(err, "--urdf needs --joints (a URDF holds no joint configuration)");
    return 0;
  }
  if (a->base || a->tool) return cli_fail(err, "--base and --tool go with --urdf FILE");
  if (!a->robot) return cli_fail(err, "--robot is required (a robot of cases/robots.yaml), or --urdf FILE");
  if (!a->payload) return cli_fail(err, "--payload is required (payload with impactor, kg)");
  return 0;
}

/* ---- lists with units ---- */

/* Copies item (leading and trailing blanks removed) into out; returns its unit part (after the number). */
static const char *trim_item(const char *item, size_t length, char *out) {
  while (length && isspace((unsigned char)*item)) item++, length--;
  while (length && isspace((unsigned char)item[length - 1])) length--;
  memcpy(out, item, length);
  out[length] = '\0';
  const char *unit = out + units_number_length(out);
  while (isspace((unsigned char)*unit)) unit++;
  return unit;
}

/* The quantity text of one list value: its number with its own unit, else the shared one (none: the bare
 * number). UDUNITS-2 spells the degree "degree" or "arcdeg", not "deg": "90deg" -> "90 degree". */
static void with_unit(const char *number_and_unit, const char *shared_unit, char *out, size_t size) {
  char text[ITEM_SIZE];
  size_t n = units_number_length(number_and_unit);
  const char *own = number_and_unit + n;
  while (isspace((unsigned char)*own)) own++;
  const char *unit = *own ? own : shared_unit;
  snprintf(text, sizeof text, "%.*s", (int)n, number_and_unit);
  if (strcmp(unit, "deg") == 0) unit = "degree";
  if (n == 0) snprintf(out, size, "%s", number_and_unit); /* not a number: units_parse says so */
  else snprintf(out, size, "%s%s%s", text, *unit ? " " : "", unit);
}

/* Reads `count` comma-separated quantities of option `option` into out[] (SI: si_unit; a value without
 * a unit takes the one after the last value, else bare_unit). `what` names a value for messages. Where
 * kinds (may be NULL) says a joint is prismatic, its value is a length [m] with its own unit or none. */
static int parse_joint_list(const units_system *sys, const char *option, const char *text, int count,
                            const phys_joint_kind *kinds, const char *si_unit, const char *bare_unit,
                            const char *what, const char *example, double *out, char *err) {
  char items[PHYS_ARM_MAX_JOINTS][ITEM_SIZE], shared[ITEM_SIZE] = "";
  const char *units[PHYS_ARM_MAX_JOINTS];
  int n = 0;
  for (const char *p = text;; n++) {
    const char *comma = strchr(p, ',');
    size_t length = comma ? (size_t)(comma - p) : strlen(p);
    if (n >= count || length >= ITEM_SIZE)
      return cli_fail(err, "--%s: expected %d comma-separated %s such as %s, not '%s'", option, count, what, example, text);
    units[n] = trim_item(p, length, items[n]);
    if (!items[n][0])
      return cli_fail(err, "--%s: an empty value in '%s' (expected %d %s such as %s)", option, text, count, what, example);
    if (!comma) break;
    p = comma + 1;
  }
  if (++n != count)
    return cli_fail(err, "--%s: expected %d comma-separated %s such as %s, got %d in '%s'", option, count, what, example, n,
                text);
  for (int i = n - 1; i >= 0; i--) /* the unit after the last value (of a revolute joint, with kinds) */
    if (!(kinds && kinds[i] == PHYS_JOINT_PRISMATIC)) {
      snprintf(shared, sizeof shared, "%s", units[i]);
      break;
    }
  for (int i = 0; i < n; i++) {
    char quantity[2 * ITEM_SIZE], why[256];
    int length = kinds && kinds[i] == PHYS_JOINT_PRISMATIC;
    with_unit(items[i], length ? "" : shared, quantity, sizeof quantity);
    if (units_parse(sys, quantity, length ? "m" : si_unit, length ? "m" : bare_unit, &out[i], why, sizeof why) !=
        UNITS_OK)
      return cli_fail(err, "--%s: value %d '%s' does not fit: expected %d %s such as %s", option, i + 1, quantity, count,
                  what, example);
  }
  return 0;
}

/* parse_joint_list for quantities of one kind. */
static int parse_list(const units_system *sys, const char *option, const char *text, int count, const char *si_unit,
                      const char *bare_unit, const char *what, const char *example, double *out, char *err) {
  return parse_joint_list(sys, option, text, count, NULL, si_unit, bare_unit, what, example, out, err);
}

/* ---- setup ---- */

static int read_payload(const units_system *sys, const char *text, double *out, char *err) {
  char why[256];
  if (units_parse(sys, text, "kg", "kg", out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--payload: %s", why);
  if (!(*out >= 0)) return cli_fail(err, "--payload: must be >= 0, not '%s'", text);
  return cli_plausible("payload", "kg", *out, text, err);
}

static int read_direction(const units_system *sys, const char *text, mass_setup *s, char *err) {
  s->tool_direction = !text || strcasecmp(text, "tool") == 0;
  if (s->tool_direction) return 0;
  if (parse_list(sys, "direction", text, 3, "1", "1", "numbers (a direction)", "0,0,-1 or tool", s->direction, err))
    return 2;
  if (s->direction[0] == 0 && s->direction[1] == 0 && s->direction[2] == 0)
    return cli_fail(err, "--direction: the zero vector has no direction (give e.g. 0,0,-1 or tool)");
  return 0;
}

/* The robot of --robot with its arm; a robot without the data says what it lacks (exit 2). */
static int read_robot(const cases_set *set, const char *name, mass_setup *s, char *err) {
  s->robot = cases_find_robot(set, name);
  if (!s->robot) return cli_fail(err, "--robot: no robot '%s' in %s", name, set->robots_path);
  char why[CLI_ERR_SIZE - 64];
  if (cases_robot_arm(s->robot, &s->arm, why, sizeof why) != CASES_OK)
    return cli_fail(err, "--robot %s: %s: its apparent mass cannot be computed", name, why);
  const cases_kinematics *k = &s->robot->kinematics;
  s->name = s->robot->name;
  s->model = k->model;
  s->rated_payload = s->robot->rated_payload;
  s->moving_mass = s->robot->moving_mass;
  s->rotor_basis = k->has_rotor_inertias ? k->rotor_inertia_basis : NULL;
  s->joint_count = s->robot->joint_count;
  memcpy(s->joints, s->robot->joint_configuration, sizeof s->joints);
  return 0;
}

/* The robot of --urdf (exit 2 for a file it cannot use; 1 when out of memory). */
static int read_urdf(const mass_args *a, urdf_robot *urdf, mass_setup *s, char *err) {
  urdf_options o = urdf_options_default();
  o.base_link = a->base;
  o.tool_link = a->tool;
  char why[CLI_ERR_SIZE - 16];
  urdf_status st = urdf_read_file(a->urdf, &o, urdf, why, sizeof why);
  if (st != URDF_OK) return err_set(err, CLI_ERR_SIZE, st == URDF_ERR_NOMEM ? 1 : 2, "--urdf: %s", why);
  s->urdf = urdf;
  s->name = urdf->name[0] ? urdf->name : a->urdf;
  s->model = s->name;
  s->moving_mass = urdf->moving_mass;
  s->arm = urdf->arm;
  s->joint_count = urdf->arm.joint_count;
  return 0;
}

/* Reads --joints against the arm's joints (and a URDF's limits). */
static int read_joints(const units_system *sys, const char *text, mass_setup *s, char *err) {
  phys_joint_kind kinds[PHYS_ARM_MAX_JOINTS];
  for (int i = 0; i < s->joint_count; i++) kinds[i] = s->arm.joints[i].kind;
  if (parse_joint_list(sys, "joints", text, s->joint_count, kinds, "rad", "arcdeg", "joint angles",
                       s->joint_count == 6 ? "-90,-120,-126,67,90,0deg" : "0,-45,0,-135,0,90,45deg", s->joints, err))
    return 2;
  int outside = s->urdf ? urdf_outside_limits(s->urdf, s->joints) : -1;
  if (outside < 0) return 0;
  const urdf_joint *j = &s->urdf->joints[outside];
  double scale = j->kind == PHYS_JOINT_PRISMATIC ? 1.0 : RAD_TO_DEG;
  const char *unit = j->kind == PHYS_JOINT_PRISMATIC ? "m" : "deg";
  return cli_fail(err, "--joints: joint %d ('%s') at %.6g %s is outside its URDF limits [%.6g, %.6g] %s", outside + 1,
                  j->name, s->joints[outside] * scale, unit, j->lower * scale, j->upper * scale, unit);
}

static int build_setup(const units_system *sys, const cases_set *set, const mass_args *a, urdf_robot *urdf,
                       mass_setup *s, char *err) {
  memset(s, 0, sizeof *s);
  if (a->payload && read_payload(sys, a->payload, &s->payload, err)) return 2;
  if (read_direction(sys, a->direction, s, err)) return 2;
  if (a->offset && parse_list(sys, "offset", a->offset, 3, "m", "m", "lengths", "0,0,50mm", s->offset, err)) return 2;
  int rc = a->urdf ? read_urdf(a, urdf, s, err) : read_robot(set, a->robot, s, err);
  if (rc) return rc;
  const cases_kinematics *k = s->robot ? &s->robot->kinematics : NULL;
  if (!a->offset && k && k->has_tool_offset) {
    memcpy(s->offset, k->tool_offset, sizeof s->offset);
    s->offset_basis = k->tool_offset_basis;
  }
  return a->joints ? read_joints(sys, a->joints, s, err) : 0;
}

/* Computes the masses; the direction 'tool' is the tool axis at the pose, from a first pass. */
static int compute(const mass_setup *s, phys_mass_result *r, char *err) {
  phys_mass_query q;
  phys_mass_query_default(&q);
  q.payload_mass = s->payload;
  memcpy(q.offset, s->offset, sizeof q.offset);
  if (!s->tool_direction) memcpy(q.direction, s->direction, sizeof q.direction);
  char why[CLI_ERR_SIZE - 32];
  phys_status st = phys_arm_apparent_mass(&s->arm, s->joints, &q, r, why, sizeof why);
  if (st == PHYS_OK && s->tool_direction) {
    memcpy(q.direction, r->tool_axis, sizeof q.direction);
    st = phys_arm_apparent_mass(&s->arm, s->joints, &q, r, why, sizeof why);
  }
  if (st == PHYS_OK) return 0;
  return err_set(err, CLI_ERR_SIZE, st == PHYS_ERR_INVALID ? 2 : 1, "%s", why);
}

/* ---- the two-mass model of simulate and sweep ---- */

/* m_L, m_D, c_T as `simulate --robot` and `sweep` take them for this payload (robot_payload.h), with
 * Khatib's values at the robot's pose and offset beside them. */
typedef struct {
  int available;                /* 0: the robot pins no such payload and has no payload_model (why) */
  char why[256];
  cases_payload used;           /* what simulate and sweep use */
  double khatib_link, khatib_drive; /* [kg] rotor inertias as given (factor 1) */
  double calibrated_drive;      /* [kg] rotor inertias x the payload model's factor; NAN without a model */
} mass_two_mass;

static int two_mass_of(const mass_setup *s, mass_two_mass *t, char *err) {
  memset(t, 0, sizeof *t);
  t->calibrated_drive = NAN;
  cases_status st = cases_robot_two_mass(s->robot, s->payload, &t->used, t->why, sizeof t->why);
  if (st == CASES_ERR_NOMEM) return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  t->available = st == CASES_OK;
  if (!t->available) return 0;
  const cases_payload_model *m = &s->robot->payload_model;
  if (cases_robot_khatib(s->robot, s->payload, 1.0, &t->khatib_link, &t->khatib_drive, t->why, sizeof t->why) ||
      (m->given && cases_robot_khatib(s->robot, s->payload, m->rotor_inertia_factor, &t->khatib_link,
                                      &t->calibrated_drive, t->why, sizeof t->why))) {
    cases_two_mass_free(&t->used);
    t->available = 0;
  }
  return 0;
}

static void json_two_mass(cJSON *o, const mass_setup *s, const mass_two_mass *t) {
  cJSON *tm = cJSON_AddObjectToObject(o, "two_mass");
  if (!t->available) {
    cJSON_AddStringToObject(tm, "unavailable", t->why);
    return;
  }
  cJSON_AddStringToObject(tm, "masses_source", t->used.from_kinematics ? "kinematics" : "pinned");
  json_number(tm, "link_mass_kg", t->used.link_mass);
  json_number(tm, "drive_mass_kg", t->used.drive_mass);
  json_number(tm, "joint_stiffness_N_per_mm", t->used.joint_stiffness * 1e-3);
  json_number(tm, "khatib_link_mass_kg", t->khatib_link);
  json_number(tm, "khatib_drive_mass_kg", t->khatib_drive);
  json_number(tm, "calibrated_drive_mass_kg", t->calibrated_drive);
  json_number(tm, "rotor_inertia_factor", s->robot->payload_model.given ? s->robot->payload_model.rotor_inertia_factor : NAN);
  cJSON_AddBoolToObject(tm, "payload_above_rated", t->used.above_rated);
  cJSON_AddStringToObject(tm, "basis", t->used.basis);
}

static void print_two_mass(const mass_setup *s, const mass_two_mass *t) {
  printf("\ntwo-mass model of `simulate --robot` and `sweep` (robots.yaml's pose and contact offset, tool axis):\n");
  if (!t->available) {
    printf("  not available: %s\n", t->why);
    return;
  }
  const cases_payload *p = &t->used;
  double factor = s->robot->payload_model.rotor_inertia_factor;
  if (p->from_kinematics) {
    printf("  %-4s %9.3f kg    from the kinematics: Khatib's link side\n", "m_L", p->link_mass);
    printf("  %-4s %9.3f kg    from the kinematics: Khatib's drive side with the rotor inertias x %g, the "
           "calibrated factor of robots.yaml's payload_model (%.3f kg with them as given)\n", "m_D", p->drive_mass,
           factor, t->khatib_drive);
    printf("  %-4s %9.4g N/mm  robots.yaml's payload_model\n", "c_T", p->joint_stiffness * 1e-3);
  } else {
    printf("  %-4s %9.3f kg    pinned in robots.yaml's payload table (Khatib: %.3f kg)\n", "m_L", p->link_mass,
           t->khatib_link);
    printf("  %-4s %9.3f kg    pinned (Khatib: %.3f kg with the rotor inertias as given", "m_D", p->drive_mass,
           t->khatib_drive);
    if (isfinite(t->calibrated_drive)) printf(", %.3f kg with them x %g, the calibrated factor", t->calibrated_drive, factor);
    printf(")\n  %-4s %9.4g N/mm  pinned\n", "c_T", p->joint_stiffness * 1e-3);
  }
  printf("  basis: %s\n", p->basis);
  if (p->above_rated)
    printf("  warning: the payload exceeds the rated %g kg (%.0f %%): the robot is not rated for it\n",
           s->robot->rated_payload, p->percent_of_rated);
}

/* ---- output ---- */


static void json_numbers(cJSON *o, const char *key, const double *x, int n, double scale) {
  cJSON *list = cJSON_AddArrayToObject(o, key);
  for (int i = 0; list && i < n; i++)
    cJSON_AddItemToArray(list, isfinite(x[i]) ? cJSON_CreateNumber(x[i] * scale) : cJSON_CreateNull());
}

/* The URDF's part of the JSON: the file's chain, its joints (positions in SI: rad or m), what was merged. */
static void json_urdf(cJSON *o, const mass_setup *s, const mass_args *a) {
  cJSON_AddStringToObject(o, "urdf", a->urdf);
  cJSON_AddStringToObject(o, "base_link", a->base);
  cJSON_AddStringToObject(o, "tool_link", a->tool);
  cJSON *names = cJSON_AddArrayToObject(o, "joint_names"), *kinds = cJSON_AddArrayToObject(o, "joint_kinds");
  for (int i = 0; names && kinds && i < s->joint_count; i++) {
    cJSON_AddItemToArray(names, cJSON_CreateString(s->urdf->joints[i].name));
    cJSON_AddItemToArray(kinds, cJSON_CreateString(s->arm.joints[i].kind == PHYS_JOINT_PRISMATIC ? "prismatic" : "revolute"));
  }
  json_numbers(o, "joints_si", s->joints, s->joint_count, 1.0);
  cJSON_AddNumberToObject(o, "merged_links", s->urdf->merged_links);
  cJSON_AddNumberToObject(o, "locked_joints", s->urdf->locked_joints);
}

static int print_json(const mass_setup *s, const mass_args *a, const phys_mass_result *r, double iso,
                      const mass_two_mass *t) {
  cJSON *o = cJSON_CreateObject();
  if (s->robot) json_two_mass(o, s, t);
  cJSON_AddStringToObject(o, "robot", s->name);
  cJSON_AddStringToObject(o, "kinematics_model", s->model);
  double degrees[PHYS_ARM_MAX_JOINTS];
  for (int i = 0; i < s->joint_count; i++)
    degrees[i] = s->arm.joints[i].kind == PHYS_JOINT_PRISMATIC ? NAN : s->joints[i] * RAD_TO_DEG;
  json_numbers(o, "joints_deg", degrees, s->joint_count, 1.0);
  if (s->urdf) json_urdf(o, s, a);
  json_number(o, "payload_kg", s->payload);
  json_numbers(o, "offset_m", s->offset, 3, 1.0);
  json_numbers(o, "contact_point_m", r->contact_point, 3, 1.0);
  json_numbers(o, "direction", r->direction, 3, 1.0);
  cJSON_AddBoolToObject(o, "direction_is_tool_axis", s->tool_direction);
  json_numbers(o, "tool_axis", r->tool_axis, 3, 1.0);
  json_number(o, "apparent_mass_kg", r->apparent_mass);
  json_number(o, "link_mass_kg", r->link_mass);
  json_number(o, "drive_mass_kg", r->drive_mass);
  cJSON_AddBoolToObject(o, "unbounded", (r->warnings & PHYS_MASS_WARN_UNBOUNDED) != 0);
  json_number(o, "iso_robot_mass_kg", iso);
  json_number(o, "moving_mass_kg", s->moving_mass);
  json_numbers(o, "principal_masses_kg", r->principal_masses, 3, 1.0);
  double rotors[PHYS_ARM_MAX_JOINTS];
  for (int i = 0; i < s->joint_count; i++) rotors[i] = s->arm.joints[i].rotor_inertia;
  json_numbers(o, "rotor_inertias_kg_m2", rotors, s->joint_count, 1.0);
  if (s->rotor_basis) cJSON_AddStringToObject(o, "rotor_inertia_basis", s->rotor_basis);
  else cJSON_AddNullToObject(o, "rotor_inertia_basis");
  cJSON *warnings = cJSON_AddArrayToObject(o, "warnings");
  for (int i = 0; warnings && i < PHYS_MASS_WARN_COUNT; i++)
    if (r->warnings & (1 << i)) cJSON_AddItemToArray(warnings, cJSON_CreateString(phys_mass_warning_name(1 << i)));
  char *text = cJSON_PrintUnformatted(o);
  int ok = text && printf("%s\n", text) > 0;
  free(text);
  cJSON_Delete(o);
  return ok ? 0 : 1;
}

static void print_vector(const char *label, const double v[3], const char *unit, const char *note) {
  printf("  %-22s (%.4g, %.4g, %.4g)%s%s%s\n", label, fabs(v[0]) < 5e-13 ? 0.0 : v[0], fabs(v[1]) < 5e-13 ? 0.0 : v[1],
         fabs(v[2]) < 5e-13 ? 0.0 : v[2], unit, note ? " " : "", note ? note : "");
}

static void print_mass(const char *symbol, const char *meaning, double m) {
  if (isfinite(m)) printf("  %-4s %-36s %9.3f kg\n", symbol, meaning, m);
  else printf("  %-4s %-36s %9s\n", symbol, meaning, "unbounded");
}

/* The robot's lines: its name, where its data come from, the joint positions. */
static void print_robot(const mass_setup *s, const mass_args *a) {
  printf("%s: apparent mass at the contact point, m = 1 / (u^T J M^-1 J^T u)\n", s->name);
  if (s->urdf)
    printf("  (URDF %s: %d joints from %s to %s; %d links merged through fixed joints, %d joints off the chain "
           "held at 0)\n", a->urdf, s->joint_count, a->base, a->tool, s->urdf->merged_links, s->urdf->locked_joints);
  else if (s->robot->kinematics.has_urdf_file)
    printf("  (from its URDF %s, %s to %s)\n", s->robot->kinematics.urdf_path, s->robot->kinematics.base_link,
           s->robot->kinematics.tool_link);
  else if (strcasecmp(s->model, s->name) != 0)
    printf("  (stand-in: the public data of the %s, see robots.yaml)\n", s->model);
  printf("  %-22s", "joints [deg]");
  for (int i = 0; i < s->joint_count; i++) {
    if (s->arm.joints[i].kind == PHYS_JOINT_PRISMATIC) printf("%s%.4g m", i ? ", " : " ", s->joints[i]);
    else printf("%s%.4g", i ? ", " : " ", s->joints[i] * RAD_TO_DEG);
  }
  if (s->rated_payload > 0)
    printf("\n  %-22s %.4g kg (%.0f %% of the rated %.4g kg), a point mass at the contact point\n", "payload",
           s->payload, 100.0 * s->payload / s->rated_payload, s->rated_payload);
  else
    printf("\n  %-22s %.4g kg, a point mass at the contact point\n", "payload", s->payload);
}

static void print_table(const mass_setup *s, const mass_args *a, const phys_mass_result *r, double iso) {
  print_robot(s, a);
  print_vector("contact offset", s->offset, " m in the flange frame",
               s->offset_basis ? "(robots.yaml, assumed)" : NULL);
  print_vector("contact point", r->contact_point, " m in the base frame", NULL);
  print_vector("direction u", r->direction, "", s->tool_direction ? "= the tool (flange z) axis at this pose" : NULL);
  printf("\n");
  print_mass("m_R", "links, payload, reflected rotors", r->apparent_mass);
  print_mass("m_L", "links and payload", r->link_mass);
  print_mass("m_D", "drive side, m_R - m_L", r->drive_mass);
  printf("  %-41s %9.3f kg  (ISO/TS 15066 Annex A: M = %.4g kg%s, m_L = the payload)\n", "M/2 + m_L", iso,
         s->moving_mass, s->urdf ? ", the URDF's moving links" : "");
  printf("\n  %-22s", "principal masses [kg]");
  for (int i = 0; i < 3; i++) {
    if (isfinite(r->principal_masses[i])) printf("%s%.4g", i ? ", " : " ", r->principal_masses[i]);
    else printf("%sunbounded", i ? ", " : " ");
  }
  printf(" (m_R along the principal directions, lightest first)\n  %-22s", "rotor inertias");
  for (int i = 0; i < s->joint_count; i++) printf("%s%.4g", i ? ", " : " ", s->arm.joints[i].rotor_inertia);
  printf(" kg m^2 %s\n", s->rotor_basis ? "(robots.yaml: assumed, not public)"
                         : s->urdf ? "(a URDF holds none: m_D = 0)" : "(none given: m_D = 0)");
  if (!r->warnings) printf("  %-22s none\n", "warnings");
  for (int i = 0; i < PHYS_MASS_WARN_COUNT; i++)
    if (r->warnings & (1 << i))
      printf("  %-22s %s: %s\n", "warning", phys_mass_warning_name(1 << i), warning_meanings[i]);
}

/* ---- the command ---- */

static int run(const units_system *sys, const mass_args *a, char *err) {
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 16];
  if (!a->urdf && cases_load_all(cases_dir(a->cases_dir), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  mass_setup s;
  phys_mass_result r;
  urdf_robot urdf;
  mass_two_mass t = {0};
  int rc = build_setup(sys, &set, a, &urdf, &s, err);
  if (!rc) rc = compute(&s, &r, err);
  if (!rc && s.robot) rc = two_mass_of(&s, &t, err);
  if (!rc) {
    double iso = phys_iso_robot_mass(s.moving_mass, s.payload);
    if (a->json) rc = print_json(&s, a, &r, iso, &t);
    else print_table(&s, a, &r, iso);
    if (!a->json && s.robot) print_two_mass(&s, &t);
    for (int i = 0; a->json && i < PHYS_MASS_WARN_COUNT; i++)
      if (r.warnings & (1 << i))
        fprintf(stderr, PROG ": warning: %s: %s\n", phys_mass_warning_name(1 << i), warning_meanings[i]);
    if (!rc && (fflush(stdout) != 0 || ferror(stdout))) rc = err_set(err, CLI_ERR_SIZE, 1, "cannot write the output");
  }
  if (t.available) cases_two_mass_free(&t.used);
  cases_free(&set);
  return rc;
}

int cmd_mass(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  mass_args a = {0};
  int rc = collect(argc, argv, &a, err);
  if (rc < 0) return 0;
  if (rc) {
    fprintf(stderr, PROG ": %s; " HINT "\n", err);
    return rc;
  }
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  rc = run(sys, &a, err);
  if (rc == 2) fprintf(stderr, PROG ": %s; " HINT "\n", err);
  else if (rc) fprintf(stderr, PROG ": %s\n", err);
  units_free(sys);
  return rc;
}
