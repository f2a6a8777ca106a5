/* explorer/commands/cmd_simulate.c: `pfmd-explorer simulate`, one impact from the command line.
 *
 * Options are collected first and interpreted afterwards in a fixed order, so their order on the command
 * line does not matter (--pad-stiffness may come before --pad-model, which changes its unit). An option
 * that would have no effect (--guide-friction on a fixed PFMD) is an error rather than silently ignored.
 */
#include <getopt.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <cjson/cJSON.h>

#include "explorer/cli/cli.h"
#include "explorer/study/cases.h"
#include "explorer/study/robot_payload.h"
#include "explorer/report/charts.h"
#include "explorer/commands/commands.h"
#include "explorer/commands/model_options.h"
#include "explorer/io/trace_csv.h"
#include "explorer/cli/units.h"
#include "explorer/io/json.h"
#include "physics/device.h"
#include "physics/model.h"
#include "physics/simulate.h"
#include "physics/world.h"

#define PROG "pfmd-explorer simulate"
#define HINT "see '" PROG " --help'"

/* The options, in the order --help lists them and values are applied. */
enum {
  O_ROBOT, O_PAYLOAD, O_BODY_AREA, O_PAD, O_CASES, O_ROBOT_MASS, O_DRIVE_MASS, O_LINK_MASS, O_JOINT_STIFFNESS, O_JOINT_DAMPING, O_SPEED,
  O_DRIVE, O_FORCE_THRESHOLD, O_CONTROLLER_CYCLE, O_REACTION_TIME, O_BRAKE_DECELERATION, O_DRIVE_FORCE_LIMIT,
  O_SPRING, O_PAD_MODEL, O_PAD_STIFFNESS, O_PAD_DAMPING, O_PAD_EXPONENT, O_BUMPER_MASS, O_FREE_MASS,
  O_GUIDE_FRICTION, O_GUIDE_STATIC_FRICTION, O_FRONT_MASS, O_COUPLING_STIFFNESS, O_COUPLING_DAMPING,
  O_MOUNT_MASS, O_MOUNT_STIFFNESS, O_MOUNT_DAMPING,
  O_DEVICE, O_NOISE, O_SEED,
  O_DT, O_MAX_DURATION, O_TRACE, O_CHART, O_JSON, O_HELP,
  O_COUNT
};

typedef enum { KIND_MODEL, KIND_QUANTITY, KIND_CHOICE, KIND_INTEGER, KIND_PATH, KIND_FLAG } option_kind;
typedef enum { IN_NONE, IN_OPTIONS, IN_DEVICE } value_home;

/* One command-line option: a model option of the shared table (model_options.h: name, units, rule and
 * field), or one of simulate's own. */
typedef struct {
  option_kind kind;        /* KIND_MODEL: the shared table's option `model` */
  mopt_id model;
  mopt_option own;         /* the others: the name; a quantity's units, rule and offset in `home` */
  value_home home;
  const char *group;       /* heading in --help */
  const char *meta;        /* the value's name in --help */
  const char *default_text; /* shown instead of the computed default (NULL: computed) */
  const char *help;
} sim_option;

#define MODEL(id) KIND_MODEL, id, {.name = NULL}, IN_NONE
#define OWN(k, n) k, 0, {.name = n}, IN_NONE
#define OWN_QUANTITY(n, si, bare, r, where, type, field) \
  KIND_QUANTITY, 0, {.name = n, .si_unit = si, .bare_unit = bare, .rule = r, .offset = offsetof(type, field)}, where

static const sim_option sim_options[O_COUNT] = {
    [O_ROBOT] = {OWN(KIND_PATH, "robot"), "Cases", "NAME", "none",
                 "robot of cases/robots.yaml (UR3e, UR10e, M0607): m_D, m_L, c_T of --payload"},
    [O_PAYLOAD] = {KIND_QUANTITY, 0, {.name = "payload", .si_unit = "kg", .bare_unit = "kg", .rule = MOPT_NONNEGATIVE,
                                      .offset = MOPT_NO_FIELD},
                   IN_NONE, "Cases", "MASS", "none", "payload with impactor: pinned in cases/robots.yaml, else from the kinematics"},
    [O_BODY_AREA] = {OWN(KIND_INTEGER, "body-area"), "Cases", "ID", "none",
                     "ISO/TS 15066 body area 1..29: its PFMD spring and pad (cases/body_areas.yaml)"},
    [O_PAD] = {OWN(KIND_PATH, "pad"), "Cases", "NAME", "none",
               "pad of cases/materials.yaml (SH70, SH70-HC, SH10-TAB...), over --body-area's"},
    [O_CASES] = {OWN(KIND_PATH, "cases"), "Cases", "DIR", "$PFMD_CASES or built-in",
                 "the cases/ folder to read robots, body areas, materials and devices from"},
    [O_ROBOT_MASS] = {MODEL(MOPT_ROBOT_MASS), "Robot", "MASS", NULL,
                      "single rigid apparent mass m_R (link mass, no drive mass)"},
    [O_DRIVE_MASS] = {MODEL(MOPT_DRIVE_MASS), "Robot", "MASS", NULL, "drive-side mass m_D; > 0 makes a two-mass robot"},
    [O_LINK_MASS] = {MODEL(MOPT_LINK_MASS), "Robot", "MASS", NULL, "link-side mass m_L (arm, payload, impactor)"},
    [O_JOINT_STIFFNESS] = {MODEL(MOPT_JOINT_STIFFNESS), "Robot", "STIFF", "",
                           "c_T between drive and link; needed with --drive-mass"},
    [O_JOINT_DAMPING] = {MODEL(MOPT_JOINT_DAMPING), "Robot", "DAMP", NULL,
                         "d_T between drive and link (two-mass robot)"},
    [O_SPEED] = {MODEL(MOPT_SPEED), "Robot", "SPEED", NULL, "speed of the robot at first contact"},
    [O_DRIVE] = {MODEL(MOPT_DRIVE), "Drive", "MODE", "passive",
                 "passive (no motor force after contact) or stop (brakes once the force trips)"},
    [O_FORCE_THRESHOLD] = {MODEL(MOPT_FORCE_THRESHOLD), "Drive", "FORCE", NULL,
                           "contact force that trips the stop (--drive stop)"},
    [O_CONTROLLER_CYCLE] = {MODEL(MOPT_CONTROLLER_CYCLE), "Drive", "TIME", NULL,
                            "the force is checked once a cycle, at the worst phase; 0: continuously (--drive stop)"},
    [O_REACTION_TIME] = {MODEL(MOPT_REACTION_TIME), "Drive", "TIME", NULL,
                         "from trip to the start of braking (--drive stop)"},
    [O_BRAKE_DECELERATION] = {MODEL(MOPT_BRAKE_DECELERATION), "Drive", "ACC", NULL,
                              "the speed ramp while braking (--drive stop)"},
    [O_DRIVE_FORCE_LIMIT] = {MODEL(MOPT_DRIVE_FORCE_LIMIT), "Drive", "FORCE", NULL,
                             "the drives' largest force at the contact (torque limits; --drive stop)"},
    [O_SPRING] = {MODEL(MOPT_SPRING), "PFMD", "STIFF", NULL, "PFMD spring c_S under the bumper (10...75 N/mm in use)"},
    [O_PAD_MODEL] = {MODEL(MOPT_PAD_MODEL), "PFMD", "LAW", "kelvin-voigt",
                     "kelvin-voigt: c_D d + d_D d'; hunt-crossley: c_D d^n + d_D d^n d'"},
    [O_PAD_STIFFNESS] = {MODEL(MOPT_PAD_STIFFNESS), "PFMD", "STIFF", NULL,
                         "pad stiffness c_D (illustrative); hunt-crossley: bare N/m^n"},
    [O_PAD_DAMPING] = {MODEL(MOPT_PAD_DAMPING), "PFMD", "DAMP", NULL,
                       "pad damping d_D (illustrative); hunt-crossley: bare N s/m^(n+1)"},
    [O_PAD_EXPONENT] = {MODEL(MOPT_PAD_EXPONENT), "PFMD", "N", NULL, "exponent n of hunt-crossley, in [1, 3]"},
    [O_BUMPER_MASS] = {MODEL(MOPT_BUMPER_MASS), "PFMD", "MASS", NULL, "bumper mass m_B between pad and spring"},
    [O_FREE_MASS] = {MODEL(MOPT_FREE_MASS), "PFMD", "MASS", "", "m_H of the whole free PFMD (absent: a fixed PFMD)"},
    [O_GUIDE_FRICTION] = {MODEL(MOPT_GUIDE_FRICTION), "PFMD", "FORCE", NULL,
                          "Coulomb friction of the free PFMD on its guide (sliding)"},
    [O_GUIDE_STATIC_FRICTION] = {MODEL(MOPT_GUIDE_STATIC_FRICTION), "PFMD", "FORCE", "sliding",
                                 "to break the free PFMD away from rest (>= sliding)"},
    [O_FRONT_MASS] = {MODEL(MOPT_FRONT_MASS), "PFMD", "MASS", NULL,
                      "free: the part of m_H carrying the spring (with --coupling-stiffness)"},
    [O_COUPLING_STIFFNESS] = {MODEL(MOPT_COUPLING_STIFFNESS), "PFMD", "STIFF", "rigid",
                              "free: front to the rest (carrier, weights)"},
    [O_COUPLING_DAMPING] = {MODEL(MOPT_COUPLING_DAMPING), "PFMD", "DAMP", NULL, "free: damping of that coupling"},
    [O_MOUNT_MASS] = {MODEL(MOPT_MOUNT_MASS), "PFMD", "MASS", NULL,
                      "fixed: mass of the mount (with --mount-stiffness)"},
    [O_MOUNT_STIFFNESS] = {MODEL(MOPT_MOUNT_STIFFNESS), "PFMD", "STIFF", "rigid", "fixed: mount to the ground"},
    [O_MOUNT_DAMPING] = {MODEL(MOPT_MOUNT_DAMPING), "PFMD", "DAMP", NULL, "fixed: damping of the mount"},
    [O_DEVICE] = {OWN(KIND_CHOICE, "device"), "Recording", "NAME", "none",
                  "record as a device of cases/devices.yaml (KOLROBOT, PRMS); sets its bumper mass"},
    [O_NOISE] = {OWN_QUANTITY("noise", "N", "N", MOPT_NONNEGATIVE, IN_DEVICE, phys_device, noise_std), "Recording",
                 "FORCE", NULL, "std. deviation of the device's noise"},
    [O_SEED] = {OWN(KIND_INTEGER, "seed"), "Recording", "N", "1",
                "seed of the device noise (same seed, same recording)"},
    [O_DT] = {OWN_QUANTITY("dt", "s", "s", MOPT_POSITIVE, IN_OPTIONS, phys_options, dt), "Run", "STEP", "auto",
              "simulation step, or auto (from the stiffest mode)"},
    [O_MAX_DURATION] = {OWN_QUANTITY("max-duration", "s", "s", MOPT_POSITIVE, IN_OPTIONS, phys_options, max_duration),
                        "Run", "TIME", NULL, "a run stops here at the latest"},
    [O_TRACE] = {OWN(KIND_PATH, "trace"), "Output", "FILE.csv", "none",
                 "write time_s,force_N at every step (+ FILE_recorded.csv with --device)"},
    [O_CHART] = {OWN(KIND_PATH, "chart"), "Output", "FILE.png", "none",
                 "draw the load-cell trace with t0, t_max, p and p_app (FILE.svg: as SVG)"},
    [O_JSON] = {OWN(KIND_FLAG, "json"), "Output", NULL, NULL, "print the results as one JSON object"},
    [O_HELP] = {OWN(KIND_FLAG, "help"), "Output", NULL, NULL, "show this text"},
};

/* Name, units, rule and field of the option at index. */
static const mopt_option *spec(int index) {
  const sim_option *o = &sim_options[index];
  return o->kind == KIND_MODEL ? &mopt_options[o->model] : &o->own;
}

/* The kind of the option at index, a model option's taken from the shared table. */
static option_kind kind_of(int index) {
  const sim_option *o = &sim_options[index];
  if (o->kind != KIND_MODEL) return o->kind;
  return mopt_options[o->model].kind == MOPT_QUANTITY ? KIND_QUANTITY : KIND_CHOICE;
}

/* The option texts as given (NULL when absent; "" for a flag). They point into argv. */
typedef struct {
  const char *given[O_COUNT];
} sim_args;

/* Everything one run needs, built from sim_args. */
typedef struct {
  phys_model model;
  phys_options options;
  phys_device device;
  const char *device_name; /* NULL: no device; else points to device_label */
  char device_label[64];
  const char *trace_path;  /* NULL: no trace file */
  const char *chart_path;  /* NULL: no chart */
  int json;
  int pad_material;        /* a pad material of cases/ set the pad (--body-area, --pad): law and coefficients */
  char masses_source[160]; /* with --robot: where m_L, m_D, c_T come from; "" otherwise */
  int above_rated;         /* with --robot: 1 when --payload exceeds the rated payload */
} sim_setup;

/* The value of a quantity option in its home struct (NULL for options without one). */
static double *option_slot(int index, sim_setup *s) {
  const sim_option *o = &sim_options[index];
  char *base = o->kind == KIND_MODEL ? (char *)&s->model
               : o->home == IN_OPTIONS ? (char *)&s->options
               : o->home == IN_DEVICE ? (char *)&s->device
                                      : NULL;
  return base && spec(index)->offset != MOPT_NO_FIELD ? (double *)(base + spec(index)->offset) : NULL;
}

/* Fills *s with the physics defaults, no device, no trace. */
static void setup_default(sim_setup *s) {
  memset(s, 0, sizeof *s);
  phys_model_default(&s->model);
  phys_options_default(&s->options);
  phys_device_default(&s->device);
}

/* ---- collecting the command line ---- */

/* Records the option at index with its value, catching a missing value swallowed from the next option
 * ("--speed --json") and a value given twice. Returns 0 or 2 with err filled. */
static int record_option(sim_args *args, int index, char **argv, const char *value, char *err) {
  if (kind_of(index) == KIND_FLAG) {
    args->given[index] = "";
    return 0;
  }
  if (cli_value_is_option(argv, optind, value))
    return cli_usage(err, spec(index)->name, "missing value (found the option '%s' instead)", value);
  return cli_once(&args->given[index], spec(index)->name, value, err);
}

/* Reads argv with getopt_long (long options only) into *args. Returns 0, or 2 with err filled. */
static int collect_args(int argc, char **argv, sim_args *args, char *err) {
  struct option longopts[O_COUNT + 1];
  for (int i = 0; i < O_COUNT; i++)
    longopts[i] = (struct option){spec(i)->name, kind_of(i) == KIND_FLAG ? no_argument : required_argument, NULL,
                                  256 + i};
  longopts[O_COUNT] = (struct option){NULL, 0, NULL, 0};
  memset(args, 0, sizeof *args);
  opterr = 0; /* we print our own one-line messages */
  optind = 1;
  int c;
  while ((c = getopt_long(argc, argv, ":", longopts, NULL)) != -1) {
    if (c == ':') return cli_usage(err, NULL, "%s: missing value", argv[optind - 1]);
    if (c == '?') {
      if (optopt >= 256) /* a flag given a value: getopt reports the flag's val */
        return cli_usage(err, spec(optopt - 256)->name, "takes no value (got '%s')", argv[optind - 1]);
      if (optopt) return cli_usage(err, NULL, "unknown option '-%c' (options are long: --name)", optopt);
      return cli_usage(err, NULL, "unknown or ambiguous option '%s'", argv[optind - 1]);
    }
    int rc = record_option(args, c - 256, argv, optarg, err);
    if (rc) return rc;
  }
  if (optind < argc) return cli_usage(err, NULL, "unexpected argument '%s'", argv[optind]);
  return 0;
}

/* ---- interpreting the values ---- */

/* Applies --drive and --pad-model, which the other values depend on. Returns 0 or 2. */
static int apply_choices(const units_system *sys, const sim_args *args, sim_setup *s, char *err) {
  if (args->given[O_DRIVE] && mopt_parse(sys, MOPT_DRIVE, args->given[O_DRIVE], MOPT_SIMULATE, &s->model, err))
    return 2;
  if (args->given[O_PAD_MODEL] &&
      mopt_parse(sys, MOPT_PAD_MODEL, args->given[O_PAD_MODEL], MOPT_SIMULATE, &s->model, err))
    return 2;
  return 0;
}

/* --device: the device's recording (rate, range, noise) and its PFMD's bumper and guide friction. */
static int apply_device(const cases_set *set, const sim_args *args, sim_setup *s, char *err) {
  const char *name = args->given[O_DEVICE];
  if (!name || strcasecmp(name, "none") == 0) return 0;
  const cases_device *d = cases_find_device(set, name);
  if (!d) return cli_usage(err, "device", "no device '%s' in %s (try KOLROBOT, PRMS or none)", name, set->devices_path);
  snprintf(s->device_label, sizeof s->device_label, "%s", d->name); /* the set is freed after loading */
  s->device_name = s->device_label;
  s->device.sample_rate = d->sample_rate;
  s->device.range_max = d->range_max;
  s->device.noise_std = d->noise_std;
  cases_device_apply(d, &s->model);
  return 0;
}

/* --robot with --payload: the two-mass parameters of that payload and the robot's force threshold. */
static int apply_robot(const units_system *sys, const cases_set *set, const sim_args *args, sim_setup *s,
                       char *err) {
  const char *name = args->given[O_ROBOT];
  if (!name) return args->given[O_PAYLOAD] ? cli_usage(err, "payload", "goes with --robot") : 0;
  const cases_robot *r = cases_find_robot(set, name);
  if (!r) return cli_usage(err, "robot", "no robot '%s' in %s", name, set->robots_path);
  if (!args->given[O_PAYLOAD]) return cli_usage(err, "robot", "needs --payload (payload with impactor, kg)");
  double mass;
  char why[CLI_ERR_SIZE];
  if (units_parse(sys, args->given[O_PAYLOAD], "kg", "kg", &mass, why, sizeof why) != UNITS_OK)
    return cli_usage(err, "payload", "%s", why);
  cases_payload p;
  cases_status st = cases_robot_two_mass(r, mass, &p, why, sizeof why);
  if (st == CASES_ERR_NOMEM) return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  if (st != CASES_OK) return cli_usage(err, "payload", "%s", why);
  /* c_T may be overridden on the command line (m_L, m_D may not: check_relevance); the source says so */
  snprintf(s->masses_source, sizeof s->masses_source, "%s%s", p.from_kinematics ? "kinematics" : "pinned",
           args->given[O_JOINT_STIFFNESS] ? "; c_T from --joint-stiffness" : "");
  s->above_rated = p.above_rated;
  if (p.above_rated)
    fprintf(stderr, "pfmd-explorer simulate: warning: --payload %g kg exceeds %s's rated payload of %g kg (%.0f %%)\n",
            mass, r->name, r->rated_payload, p.percent_of_rated);
  cases_two_mass_free(&p);
  s->model.link_mass = p.link_mass;
  s->model.drive_mass = p.drive_mass;
  s->model.joint_stiffness = p.joint_stiffness;
  cases_robot_apply_stop(r, &s->model);
  return 0;
}

/* --body-area: the PFMD spring and pad material that mimic that body area. */
static int apply_body_area(const cases_set *set, const sim_args *args, sim_setup *s, char *err) {
  const char *text = args->given[O_BODY_AREA];
  if (!text) return 0;
  char *end;
  long id = strtol(text, &end, 10);
  const cases_body_area *a = (end != text && *end == '\0') ? cases_find_body_area(set, (int)id) : NULL;
  if (!a) return cli_usage(err, "body-area", "expected an ISO/TS 15066 body area ID 1..29, not '%s'", text);
  s->model.spring_stiffness = a->pfmd_spring;
  if (a->pfmd_material) cases_material_apply(a->pfmd_material, &s->model), s->pad_material = 1;
  return 0;
}

/* --pad: a pad material of cases/materials.yaml, whatever its law. */
static int apply_pad(const cases_set *set, const sim_args *args, sim_setup *s, char *err) {
  const char *name = args->given[O_PAD];
  if (!name) return 0;
  const cases_material *m = cases_find_material(set, name);
  if (!m) {
    char list[256] = "";
    for (size_t i = 0; i < set->material_count; i++)
      snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", set->materials[i].name);
    return cli_usage(err, "pad", "no material '%s' in %s (it has %s)", name, set->materials_path, list);
  }
  cases_material_apply(m, &s->model);
  s->pad_material = 1;
  return 0;
}

/* Takes robot, body area and device from cases/ when the command line names them; explicit options
 * applied afterwards override. Returns 0, 1 (cases unreadable) or 2. */
static int apply_cases(const units_system *sys, const sim_args *args, sim_setup *s, char *err) {
  const char *const *g = args->given;
  if (!g[O_ROBOT] && !g[O_PAYLOAD] && !g[O_BODY_AREA] && !g[O_PAD] && !(g[O_DEVICE] && strcasecmp(g[O_DEVICE], "none")))
    return 0;
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 16];
  if (cases_load_all(cases_dir(g[O_CASES]), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  int rc = apply_robot(sys, &set, args, s, err);
  if (!rc) rc = apply_body_area(&set, args, s, err);
  if (!rc) rc = apply_pad(&set, args, s, err);
  if (!rc) rc = apply_device(&set, args, s, err);
  cases_free(&set);
  return rc;
}

/* Reads --seed, a non-negative decimal integer. Returns 0 or 2. */
static int parse_seed(const sim_args *args, sim_setup *s, char *err) {
  const char *text = args->given[O_SEED];
  if (!text) return 0;
  char *end = NULL;
  unsigned long long v = strtoull(text, &end, 10);
  if (text[0] < '0' || text[0] > '9' || *end != '\0' || v > 0xFFFFFFFFull)
    return cli_usage(err, "seed", "expected a whole number from 0 to 4294967295, not '%s'", text);
  s->device.seed = (unsigned long)v;
  return 0;
}

/* Applies every quantity option, --dt auto and --seed to *s. Returns 0 or 2. */
static int apply_quantities(const units_system *sys, const sim_args *args, sim_setup *s, char *err) {
  for (int i = 0; i < O_COUNT; i++) {
    if (kind_of(i) != KIND_QUANTITY || !args->given[i] || i == O_PAYLOAD) continue;
    if (i == O_DT && strcasecmp(args->given[i], "auto") == 0) {
      s->options.dt = 0; /* phys_model_step chooses */
      continue;
    }
    const sim_option *o = &sim_options[i];
    if (o->kind == KIND_MODEL) {
      if (mopt_parse(sys, o->model, args->given[i], MOPT_SIMULATE, &s->model, err)) return 2;
    } else if (mopt_read(sys, &o->own, args->given[i], MOPT_SIMULATE, option_slot(i, s), err)) {
      return 2;
    }
  }
  return parse_seed(args, s, err);
}

static int check_pfmd_relevance(const sim_args *args, const sim_setup *s, char *err);

/* Rejects options that would have no effect in this setup, and --robot-mass mixed with the two-mass
 * options. Returns 0 or 2. */
static int check_relevance(const sim_args *args, const sim_setup *s, char *err) {
  const char *const *g = args->given;
  if (g[O_ROBOT_MASS] && (g[O_DRIVE_MASS] || g[O_LINK_MASS]))
    return cli_usage(err, "robot-mass", "is the single rigid mass; do not combine it with --%s",
                       g[O_DRIVE_MASS] ? "drive-mass" : "link-mass");
  if (g[O_ROBOT] && (g[O_ROBOT_MASS] || g[O_LINK_MASS] || g[O_DRIVE_MASS]))
    return cli_usage(err, "robot", "takes m_L and m_D from cases/robots.yaml; to set masses yourself give "
                       "--link-mass, --drive-mass and --joint-stiffness instead of --robot");
  static const int joint[] = {O_JOINT_STIFFNESS, O_JOINT_DAMPING};
  for (int i = 0; i < 2; i++)
    if (g[joint[i]] && !(s->model.drive_mass > 0))
      return cli_usage(err, spec(joint[i])->name, "only applies to a two-mass robot: give --drive-mass");
  if (s->model.drive_mass > 0 && !g[O_JOINT_STIFFNESS] && !g[O_ROBOT])
    return cli_usage(err, "joint-stiffness", "needed with --drive-mass (the joint between drive and link)");
  static const int stop[] = {O_FORCE_THRESHOLD, O_CONTROLLER_CYCLE, O_REACTION_TIME, O_BRAKE_DECELERATION,
                             O_DRIVE_FORCE_LIMIT};
  for (int i = 0; i < 5; i++)
    if (g[stop[i]] && s->model.drive != PHYS_DRIVE_STOP)
      return cli_usage(err, spec(stop[i])->name, "only applies with --drive stop");
  if (g[O_PAD_EXPONENT] && s->model.pad_law != PHYS_PAD_HUNT_CROSSLEY)
    return cli_usage(err, "pad-exponent", "only applies with --pad-model hunt-crossley");
  if (s->model.pad_law == PHYS_PAD_TABULATED && (g[O_PAD_STIFFNESS] || g[O_PAD_DAMPING] || g[O_PAD_MODEL]))
    return cli_usage(err, g[O_PAD_MODEL] ? "pad-model" : g[O_PAD_STIFFNESS] ? "pad-stiffness" : "pad-damping",
                     "does not apply to a tabulated pad (its curve and loss factor come from cases/materials.yaml)");
  if (s->model.pad_law == PHYS_PAD_HUNT_CROSSLEY && !s->pad_material && (!g[O_PAD_STIFFNESS] || !g[O_PAD_DAMPING]))
    return mopt_hunt_crossley_needs(MOPT_SIMULATE, err);
  return check_pfmd_relevance(args, s, err);
}

/* The PFMD's options that only apply to a free (guide, coupling) or a fixed (mount) one. Returns 0 or 2. */
static int check_pfmd_relevance(const sim_args *args, const sim_setup *s, char *err) {
  const char *const *g = args->given;
  static const int free_only[] = {O_GUIDE_FRICTION, O_GUIDE_STATIC_FRICTION, O_FRONT_MASS, O_COUPLING_STIFFNESS,
                                  O_COUPLING_DAMPING};
  for (int i = 0; i < 5; i++)
    if (g[free_only[i]] && !g[O_FREE_MASS])
      return cli_usage(err, spec(free_only[i])->name, "only applies to a free PFMD: give --free-mass");
  static const int fixed_only[] = {O_MOUNT_MASS, O_MOUNT_STIFFNESS, O_MOUNT_DAMPING};
  for (int i = 0; i < 3; i++)
    if (g[fixed_only[i]] && g[O_FREE_MASS])
      return cli_usage(err, spec(fixed_only[i])->name, "only applies to a fixed PFMD (no --free-mass)");
  if ((g[O_FRONT_MASS] || g[O_COUPLING_DAMPING]) && !(s->model.coupling_stiffness > 0))
    return cli_usage(err, g[O_FRONT_MASS] ? "front-mass" : "coupling-damping",
                     "needs --coupling-stiffness (without it the front is part of a rigid carrier)");
  if ((g[O_MOUNT_MASS] || g[O_MOUNT_DAMPING]) && !(s->model.mount_stiffness > 0))
    return cli_usage(err, g[O_MOUNT_MASS] ? "mount-mass" : "mount-damping",
                     "needs --mount-stiffness (without it the PFMD stands on a rigid mount)");
  if (s->model.free_mass > 0 && !(s->model.free_mass > s->model.bumper_mass))
    return cli_usage(err, "free-mass", "must exceed the bumper mass (%g kg), which is part of the moving "
                       "PFMD; got '%s'", s->model.bumper_mass, g[O_FREE_MASS]);
  static const int dev[] = {O_NOISE, O_SEED};
  for (int i = 0; i < 2; i++)
    if (g[dev[i]] && !s->device_name)
      return cli_usage(err, spec(dev[i])->name, "only applies to a recording: give --device KOLROBOT "
                         "or PRMS");
  return 0;
}

/* The option a phys_model_check or phys_device_check message is about, from the quantity it starts with
 * ("time step 0.05 s cannot resolve ..."), or NULL. */
static const char *option_of_physics_message(const sim_args *args, const char *msg) {
  static const struct {
    const char *start;
    int option;
  } map[] = {
      {"link mass", O_LINK_MASS},          {"drive mass", O_DRIVE_MASS},
      {"joint stiffness", O_JOINT_STIFFNESS}, {"joint damping", O_JOINT_DAMPING},
      {"speed", O_SPEED},                  {"pad stiffness", O_PAD_STIFFNESS},
      {"pad damping", O_PAD_DAMPING},      {"Hunt-Crossley exponent", O_PAD_EXPONENT},
      {"bumper mass", O_BUMPER_MASS},      {"spring stiffness", O_SPRING},
      {"free mass", O_FREE_MASS},          {"guide friction", O_GUIDE_FRICTION},
      {"force threshold", O_FORCE_THRESHOLD}, {"reaction time", O_REACTION_TIME},
      {"brake deceleration", O_BRAKE_DECELERATION}, {"time step", O_DT},
      {"controller cycle", O_CONTROLLER_CYCLE}, {"drive force limit", O_DRIVE_FORCE_LIMIT},
      {"static guide friction", O_GUIDE_STATIC_FRICTION}, {"a coupled free PFMD", O_FRONT_MASS},
      {"front mass", O_FRONT_MASS}, {"a compliant mount", O_MOUNT_MASS}, {"mount mass", O_MOUNT_MASS},
      {"maximum duration", O_MAX_DURATION}, {"device noise", O_NOISE},
  };
  for (size_t i = 0; i < sizeof map / sizeof map[0]; i++) {
    if (strncmp(msg, map[i].start, strlen(map[i].start)) != 0) continue;
    int option = map[i].option;
    if (option == O_LINK_MASS && args->given[O_ROBOT_MASS]) option = O_ROBOT_MASS;
    return spec(option)->name;
  }
  return NULL;
}

/* Builds *s from the collected options and validates it with the physics checks. Returns 0 or 2. */
static int build_setup(const units_system *sys, const sim_args *args, sim_setup *s, char *err) {
  setup_default(s);
  int rc = apply_cases(sys, args, s, err);
  if (!rc) rc = apply_choices(sys, args, s, err);
  if (!rc) rc = apply_quantities(sys, args, s, err);
  if (!rc) rc = check_relevance(args, s, err);
  if (rc) return rc;
  s->trace_path = args->given[O_TRACE];
  s->chart_path = args->given[O_CHART];
  if (s->chart_path && s->chart_path[0] == '\0') return cli_usage(err, "chart", "empty file name");
  if (s->chart_path && !charts_path_format(s->chart_path))
    return cli_usage(err, "chart", "expected a file name ending in .png or .svg, not '%s'", s->chart_path);
  if (s->trace_path && s->trace_path[0] == '\0') return cli_usage(err, "trace", "empty file name");
  s->json = args->given[O_JSON] != NULL;
  char why[CLI_ERR_SIZE] = "";
  if (phys_model_check(&s->model, &s->options, why, sizeof why) != PHYS_OK ||
      (s->device_name && phys_device_check(&s->device, why, sizeof why) != PHYS_OK))
    return cli_usage(err, option_of_physics_message(args, why), "%s", why);
  return 0;
}

/* ---- running and reporting ---- */

/* Runs the impact of *s into *result. Returns 0, 2 for input the engine rejects, 1 for an engine or
 * memory failure, with err filled. */
static int run_simulation(const sim_setup *s, phys_result *result, char *err) {
  char why[CLI_ERR_SIZE - 64] = ""; /* leaves room for the prefix in err */
  phys_world *world = phys_world_create(why, sizeof why);
  if (!world)
    return err_set(err, CLI_ERR_SIZE, 1, "cannot create the physics world: %s", why);
  phys_status st = phys_simulate(world, &s->model, &s->options, s->device_name ? &s->device : NULL, result,
                                 why, sizeof why);
  phys_world_free(world);
  if (st == PHYS_OK) return 0;
  return err_set(err, CLI_ERR_SIZE, st == PHYS_ERR_INVALID ? 2 : 1, "simulation failed: %s",
                 why[0] ? why : "no reason given");
}

/* Path of the recorded trace beside `path`: FILE.csv -> FILE_recorded.csv (malloc'd; NULL when out of
 * memory). */
static char *recorded_trace_path(const char *path) {
  size_t n = strlen(path);
  if (n >= 4 && strcasecmp(path + n - 4, ".csv") == 0) n -= 4;
  char *out = malloc(n + sizeof "_recorded.csv");
  if (out) {
    memcpy(out, path, n);
    strcpy(out + n, "_recorded.csv");
  }
  return out;
}

/* Writes the step trace, and with a device the recorded trace, when --trace was given. Returns 0, or 1
 * with err filled. */
static int write_traces(const sim_setup *s, const phys_result *r, char *err) {
  if (!s->trace_path) return 0;
  if (explorer_write_trace_csv(s->trace_path, &r->load_cell, err, CLI_ERR_SIZE) != 0) return 1;
  if (!s->device_name) return 0;
  char *path = recorded_trace_path(s->trace_path);
  if (!path)
    return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  int rc = explorer_write_trace_csv(path, &r->recorded, err, CLI_ERR_SIZE) != 0;
  free(path);
  return rc;
}

/* Draws the load-cell trace when --chart was given. Returns 0, or 1 with err filled. */
static int write_chart(const sim_setup *s, const phys_result *r, char *err) {
  if (!s->chart_path) return 0;
  char title[160];
  snprintf(title, sizeof title, "Simulated impact at %g mm/s on a %s PFMD: load-cell force", s->model.speed * 1e3,
           s->model.free_mass > 0 ? "free" : "fixed");
  return charts_write_trace(s->chart_path, title, &r->load_cell, &r->features, err, CLI_ERR_SIZE) == 0 ? 0 : 1;
}

/* What each warning bit means for the user, in bit order (simulate.h). */
static const char *const warning_meanings[PHYS_WARN_COUNT] = {
    "the state became non-finite or the energy grew: the results are invalid",
    "the device clipped readings at its range: the sampled peak is too low",
    "the robot stayed in contact with the PFMD",
    "the run hit --max-duration before it ended by itself",
    "the load cell never saw a force",
    "the pad was compressed past its table's last point: its force there is extrapolated",
};

/* Prints one result row: label, value scaled by `scale` with its unit, or n/a when not finite. */
static void print_row(const char *label, double value, double scale, const char *unit) {
  if (isfinite(value))
    printf("  %-28s %.6g %s\n", label, value * scale, unit);
  else
    printf("  %-28s n/a\n", label);
}

/* The pad law's name for the scenario line. */
static const char *pad_law_name(phys_pad_law law) {
  return law == PHYS_PAD_HUNT_CROSSLEY ? "Hunt-Crossley" : law == PHYS_PAD_TABULATED ? "tabulated" : "Kelvin-Voigt";
}

/* Prints one line describing the scenario: robot, drive, PFMD, pad; a stop drive's and a structured
 * PFMD's parameters on a second line. */
static void print_scenario(const sim_setup *s) {
  const phys_model *m = &s->model;
  if (m->drive_mass > 0)
    printf("Robot: drive %g kg + link %g kg (joint %g N/mm)", m->drive_mass, m->link_mass,
           m->joint_stiffness * 1e-3);
  else
    printf("Robot: rigid %g kg", m->link_mass);
  printf(" at %g mm/s, drive %s. ", m->speed * 1e3, m->drive == PHYS_DRIVE_STOP ? "stop" : "passive");
  if (m->free_mass > 0)
    printf("PFMD: free, %g kg", m->free_mass);
  else
    printf("PFMD: fixed");
  printf(", spring %g N/mm, bumper %g kg, %s pad.\n", m->spring_stiffness * 1e-3, m->bumper_mass,
         pad_law_name(m->pad_law));
  if (m->drive == PHYS_DRIVE_STOP) {
    char cycle[48] = "continuously";
    if (m->controller_cycle > 0) snprintf(cycle, sizeof cycle, "every %g ms (worst phase)", m->controller_cycle * 1e3);
    printf("Stop: %g N checked %s, reaction %g ms, braking %g m/s^2, drive force limit %g N.\n", m->force_threshold,
           cycle, m->reaction_time * 1e3, m->brake_deceleration, m->drive_force_limit);
  }
  if (phys_model_has_front(m) && m->free_mass > 0)
    printf("Structure: front %g kg coupled through %g N/mm (%g N s/m) to the carrier's %g kg.\n", m->front_mass,
           m->coupling_stiffness * 1e-3, m->coupling_damping, phys_model_carrier_mass(m));
  else if (phys_model_has_front(m))
    printf("Structure: mount %g kg on %g N/mm (%g N s/m) to the ground.\n", m->mount_mass, m->mount_stiffness * 1e-3,
           m->mount_damping);
}

/* Prints the results as a table with units. */
static void print_table(const sim_setup *s, const phys_result *r) {
  const phys_trace_features *f = &r->features;
  print_scenario(s);
  if (s->masses_source[0])
    printf("m_L, m_D, c_T: %s%s\n", strncmp(s->masses_source, "pinned", 6) == 0
                                        ? "the payload's values pinned in cases/robots.yaml"
                                        : "from the robot's kinematics and payload_model in cases/robots.yaml (the "
                                          "payload is not pinned there; `pfmd-explorer mass` shows how)",
           strchr(s->masses_source, ';') ? "; c_T from --joint-stiffness instead" : "");
  printf("\n");
  print_row("peak force", f->peak_force, 1, "N");
  print_row("peak time", f->peak_time, 1e3, "ms");
  print_row("contact start t0", f->contact_start, 1e3, "ms");
  print_row("momentum p (t0 to peak)", f->momentum, 1, "N s");
  print_row("momentum p_app (triangle)", f->momentum_triangle, 1, "N s");
  print_row("contact duration", f->contact_duration, 1e3, "ms");
  print_row("energy error", r->energy_error, 100, "%");
  if (s->device_name) {
    char label[64];
    snprintf(label, sizeof label, "sampled peak force (%s)", s->device_name);
    print_row(label, r->recorded_features.peak_force, 1, "N");
  }
  printf("  %-28s %.6g s%s\n", "time step", r->dt, s->options.dt > 0 ? "" : " (auto)");
  printf("  %-28s %ld\n", "steps", r->steps);
  if (!r->warnings) printf("  %-28s none\n", "warnings");
  for (unsigned i = 0; i < PHYS_WARN_COUNT; i++)
    if (r->warnings & (1u << i))
      printf("  %-28s %s: %s\n", "warning", phys_warning_name(1u << i), warning_meanings[i]);
  if (s->trace_path) printf("\nTrace written to %s%s\n", s->trace_path, s->device_name ? " (and *_recorded.csv)" : "");
}


/* Prints the results as one JSON object on one line. Returns 0, or 1 with err filled when out of memory. */
static int print_json(const sim_setup *s, const phys_result *r, char *err) {
  const phys_trace_features *f = &r->features;
  cJSON *obj = cJSON_CreateObject();
  json_number(obj, "peak_force_N", f->peak_force);
  json_number(obj, "peak_time_s", f->peak_time);
  json_number(obj, "contact_start_s", f->contact_start);
  json_number(obj, "momentum_Ns", f->momentum);
  json_number(obj, "momentum_triangle_Ns", f->momentum_triangle);
  json_number(obj, "contact_duration_s", f->contact_duration);
  json_number(obj, "energy_error", r->energy_error);
  json_number(obj, "sampled_peak_force_N", s->device_name ? r->recorded_features.peak_force : NAN);
  cJSON *warnings = cJSON_AddArrayToObject(obj, "warnings");
  for (unsigned i = 0; i < PHYS_WARN_COUNT && warnings; i++)
    if (r->warnings & (1u << i)) cJSON_AddItemToArray(warnings, cJSON_CreateString(phys_warning_name(1u << i)));
  json_number(obj, "dt_s", r->dt);
  json_number(obj, "steps", (double)r->steps);
  json_number(obj, "stop_trip_time_s", r->trip_time);
  json_number(obj, "link_mass_kg", s->model.link_mass);
  json_number(obj, "drive_mass_kg", s->model.drive_mass);
  json_number(obj, "joint_stiffness_N_per_mm", s->model.joint_stiffness * 1e-3);
  if (s->masses_source[0]) {
    cJSON_AddStringToObject(obj, "masses_source", s->masses_source);
    cJSON_AddBoolToObject(obj, "payload_above_rated", s->above_rated);
  }
  char *text = obj ? cJSON_PrintUnformatted(obj) : NULL;
  cJSON_Delete(obj);
  if (!text)
    return err_set(err, CLI_ERR_SIZE, 1, "out of memory while formatting JSON");
  printf("%s\n", text);
  cJSON_free(text);
  return 0;
}

/* ---- help ---- */

/* Writes the default of the option at index, in its bare unit, into buf. */
static void format_default(const units_system *sys, int index, char *buf, size_t size) {
  const mopt_option *o = spec(index);
  buf[0] = '\0';
  if (sim_options[index].default_text) {
    snprintf(buf, size, "%s", sim_options[index].default_text);
    return;
  }
  if (kind_of(index) != KIND_QUANTITY) return;
  sim_setup s;
  setup_default(&s);
  double si = *option_slot(index, &s);
  double shown = si;
  if (units_convert(sys, si, o->si_unit, o->bare_unit, &shown, NULL, 0) != UNITS_OK) shown = si;
  if (strcmp(o->bare_unit, "1") == 0)
    snprintf(buf, size, "%g", shown);
  else
    snprintf(buf, size, "%g %s", shown, o->bare_unit);
}

/* Prints one option of --help: name, value, bare unit, text and default. */
static void print_option_help(const units_system *sys, int index) {
  const sim_option *o = &sim_options[index];
  const char *name = spec(index)->name;
  char left[64], def[64];
  if (kind_of(index) == KIND_FLAG)
    snprintf(left, sizeof left, "--%s", name);
  else if (kind_of(index) == KIND_QUANTITY)
    snprintf(left, sizeof left, "--%s %s [%s]", name, o->meta,
             strcmp(spec(index)->bare_unit, "1") ? spec(index)->bare_unit : "-");
  else
    snprintf(left, sizeof left, "--%s %s", name, o->meta);
  format_default(sys, index, def, sizeof def);
  printf("  %-34s %s", left, o->help);
  if (def[0] && strlen(o->help) + strlen(def) < 56)
    printf(" (default %s)\n", def);
  else if (def[0])
    printf("\n  %-34s (default %s)\n", "", def);
  else
    printf("\n");
}

/* Prints the help of `simulate`. */
static void print_help(const units_system *sys) {
  printf("Usage: " PROG " [options]\n"
         "Runs one impact of a robot on a PFMD (fixed, or free with --free-mass) and prints the peak force,\n"
         "contact start t0, momentum p and its triangle p_app, and the checks of the run.\n\n"
         "Every quantity takes a unit: --speed 300mm/s, --speed 0.3m/s, --speed 10in/s, --spring 25N/mm,\n"
         "--free-mass 17kg, --force-threshold 5lbf, --dt 1e-4s. A bare number is in the unit in [brackets].\n"
         "Write products with a space or a dot: 50N s/m, 50N.s/m.\n");
  const char *group = "";
  for (int i = 0; i < O_COUNT; i++) {
    if (strcmp(group, sim_options[i].group) != 0) {
      group = sim_options[i].group;
      printf("\n%s:\n", group);
    }
    print_option_help(sys, i);
  }
  printf("\nDefaults are illustrative (no public source gives the pad's c_D, d_D). Hunt-Crossley's units\n"
         "N/m^n have a fractional power that UDUNITS-2 cannot express: with --pad-model hunt-crossley give\n"
         "--pad-stiffness and --pad-damping, both as bare SI numbers.\n"
         "Each option is given once ('--speed 300 --speed 400' is an error); '--' ends the options.\n"
         "Exit status: 0 success (warnings are printed), 1 runtime failure, 2 bad option or value.\n");
}

/* ---- the command ---- */

/* Prints a usage error on one line and returns 2. */
static int report_usage(const char *err) {
  fprintf(stderr, PROG ": %s; " HINT "\n", err);
  return 2;
}

/* Runs the validated setup: simulate, write traces, print results. Returns the exit status. */
static int simulate_and_report(const sim_setup *s) {
  char err[CLI_ERR_SIZE] = "";
  phys_result result;
  memset(&result, 0, sizeof result);
  int rc = run_simulation(s, &result, err);
  if (!rc) rc = write_traces(s, &result, err);
  if (!rc) rc = write_chart(s, &result, err);
  if (!rc && s->json) {
    rc = print_json(s, &result, err);
    for (unsigned i = 0; !rc && i < PHYS_WARN_COUNT; i++)
      if (result.warnings & (1u << i))
        fprintf(stderr, PROG ": warning: %s: %s\n", phys_warning_name(1u << i), warning_meanings[i]);
  } else if (!rc) {
    print_table(s, &result);
  }
  phys_result_free(&result);
  if (!rc && (fflush(stdout) != 0 || ferror(stdout))) rc = err_set(err, sizeof err, 1, "cannot write the output");
  if (rc == 2) return report_usage(err);
  if (rc) fprintf(stderr, PROG ": %s\n", err);
  return rc;
}

int cmd_simulate(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  sim_args args;
  if (collect_args(argc, argv, &args, err)) return report_usage(err);
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  int rc = 0;
  sim_setup setup;
  if (args.given[O_HELP])
    print_help(sys);
  else if ((rc = build_setup(sys, &args, &setup, err)) != 0)
    report_usage(err);
  units_free(sys);
  return (rc || args.given[O_HELP]) ? rc : simulate_and_report(&setup);
}
