/* explorer/commands/cmd_fit.c: `pfmd-explorer fit`, PFMD pad and spring parameters from measured traces.
 *
 *   pfmd-explorer fit TRACE (--speed V | --drop-height H | --drop-speed V | --compression ELEMENT)
 *                     [TRACE ... ...] --robot-mass M --fit NAME,NAME,... [options]
 *
 * Each trace takes the test option that follows it (as `convert` takes --speed). Impact and drop tests
 * are time traces compared with the physics scenario (explorer/study/fit_forward.h) at their sample times;
 * compression tests are force over displacement. fit/ (Ceres) estimates the parameters named by --fit;
 * the others stay at the values the same options as `simulate` give them.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/commands.h"
#include "explorer/commands/fit_args.h"
#include "explorer/commands/fit_build.h"
#include "explorer/commands/fit_chart.h"
#include "explorer/commands/fit_gate.h"
#include "explorer/commands/fit_material.h"
#include "explorer/commands/fit_report.h"
#include "explorer/commands/model_options.h"
#include "explorer/io/yaml_out.h"
#include "explorer/study/cases.h"

#define PROG FITCMD_PROG

/* Most warnings one fit prints. */
#define FITCMD_MAX_WARNINGS 32

/* The options of fit besides those it shares with synth (model_options.h). */
enum { OPT_TIME_OFFSET = 256, OPT_DEVICE, OPT_BODY_AREA, OPT_MATERIAL, OPT_FIT, OPT_BOUND, OPT_LOSS, OPT_LOSS_SCALE,
       OPT_DT, OPT_NO_EXTRAPOLATION, OPT_DIFFERENCE, OPT_RELATIVE_STEP, OPT_MAX_ITERATIONS, OPT_TIME_COLUMN,
       OPT_FORCE_COLUMN, OPT_CASES, OPT_MATERIAL_OUT, OPT_MATERIAL_NAME, OPT_SHORE, OPT_SHORE_TOL, OPT_JSON,
       OPT_NOISE, OPT_CHART, OPT_HELP };

static const struct option own_options[] = {
    {"time-offset", required_argument, NULL, OPT_TIME_OFFSET},
    {"device", required_argument, NULL, OPT_DEVICE},
    {"body-area", required_argument, NULL, OPT_BODY_AREA},
    {"material", required_argument, NULL, OPT_MATERIAL},
    {"fit", required_argument, NULL, OPT_FIT},
    {"bound", required_argument, NULL, OPT_BOUND},
    {"loss", required_argument, NULL, OPT_LOSS},
    {"loss-scale", required_argument, NULL, OPT_LOSS_SCALE},
    {"dt", required_argument, NULL, OPT_DT},
    {"no-extrapolation", no_argument, NULL, OPT_NO_EXTRAPOLATION},
    {"difference", required_argument, NULL, OPT_DIFFERENCE},
    {"relative-step", required_argument, NULL, OPT_RELATIVE_STEP},
    {"max-iterations", required_argument, NULL, OPT_MAX_ITERATIONS},
    {"time-column", required_argument, NULL, OPT_TIME_COLUMN},
    {"force-column", required_argument, NULL, OPT_FORCE_COLUMN},
    {"cases", required_argument, NULL, OPT_CASES},
    {"material-out", required_argument, NULL, OPT_MATERIAL_OUT},
    {"material-name", required_argument, NULL, OPT_MATERIAL_NAME},
    {"shore-a", required_argument, NULL, OPT_SHORE},
    {"shore-tolerance", required_argument, NULL, OPT_SHORE_TOL},
    {"json", no_argument, NULL, OPT_JSON},
    {"noise", required_argument, NULL, OPT_NOISE},
    {"chart", required_argument, NULL, OPT_CHART},
    {"help", no_argument, NULL, OPT_HELP},
    {NULL, 0, NULL, 0},
};

/* The options that may be given more than once: the per-trace ones (once per trace and once before the
 * first, checked as they are read) and --bound. */
static const int repeatable[] = {MOPT_CODE(MOPT_SPEED),       MOPT_CODE(MOPT_DROP_HEIGHT), MOPT_CODE(MOPT_DROP_SPEED),
                                 MOPT_CODE(MOPT_COMPRESSION), MOPT_CODE(MOPT_ROBOT_MASS),  OPT_TIME_OFFSET,
                                 OPT_NOISE,                   OPT_BOUND,                   0};

static void print_help(void) {
  printf(
      "Usage: " PROG " TRACE TEST [TRACE TEST ...] --fit NAME,... [options]\n"
      "Identifies PFMD parameters from measured traces: each trace is compared with the physics scenario\n"
      "(the one 'simulate' runs) at its sample times, and Ceres adjusts the parameters named by --fit.\n"
      "Several traces are fitted jointly. Per-trace options (the TEST, --robot-mass, --time-offset, --noise)\n"
      "apply to the trace before them; given before the first trace they are every trace's default\n"
      "('fit --robot-mass 6.5kg a.csv --speed 200 b.csv --drop-height 30mm --robot-mass 2kg ...'); each\n"
      "once per trace. The TEST options:\n"
      "  --speed V               impact test on the fixed PFMD at V [mm/s] (horizontal: no gravity)\n"
      "  --drop-height H         drop test from H [mm] (arrives at sqrt(2 g H); gravity acts throughout)\n"
      "  --drop-speed V          drop test with the measured impact speed V [mm/s]\n"
      "  --compression ELEMENT   quasi-static compression test of pad, spring or stack: a CSV with a\n"
      "                          displacement column (m, mm or um) and a force column (N, kN, daN)\n"
      "Per trace (after it), or every trace's default (before the first):\n"
      "  --robot-mass M          the moving mass of an impact or drop test: the robot's apparent mass or\n"
      "                          the drop impactor [kg], a rigid body (--impactor-mass is the same)\n"
      "  --time-offset T         fix the trace's time offset at T [s] (measured = model time + T; the\n"
      "                          model's contact is at 1 ms). Default: each time trace's offset is fitted,\n"
      "                          started at its onset (first rise through max(4 noise, 2 %% of the peak)\n"
      "                          above its baseline) less the model's onset\n"
      "  --noise F               the trace's noise (standard deviation) [N]; default: estimated from the\n"
      "                          samples outside the contact (1.4826 MAD), else from second differences.\n"
      "                          Residuals are weighted by 1 / noise\n"
      "Baseline: by default each time trace's baseline (the load cell's zero offset and drift) comes from\n"
      "the medians of its samples before the contact and, for impact tests, after it (the drift only when\n"
      "significant); it is added to the model and reported. --fit baseline_offset,baseline_drift fits them.\n\n"
      "What is fitted:\n"
      "  --fit LIST              comma-separated among pad_stiffness, pad_damping, spring, bumper_mass,\n"
      "                          pad_exponent, baseline_offset, baseline_drift (one of each per time\n"
      "                          trace); time offsets are fitted anyway (time_offset is accepted). A\n"
      "                          hunt-crossley pad is fitted as materials.yaml gives it, F = F1 (d / 1 mm)^n\n"
      "                          (1 + alpha d'): pad_stiffness is F1, the force at 1 mm [N] (force_at_1mm),\n"
      "                          pad_damping alpha [s/m] (damping_factor), so that F1 and n correlate only as\n"
      "                          the traces make them, not through the unit of c_D [N/m^n]\n"
      "  --bound NAME=LO:HI      bounds in the option's units (either may be empty: pad_damping=0:500;\n"
      "                          hunt-crossley: force_at_1mm in N, damping_factor in s/m)\n"
      "  --loss huber|cauchy     robust loss, bending at --loss-scale F [N] (default: least squares)\n"
      "Scenario (start values of fitted parameters, values of the others; units as in 'simulate'):\n"

      "  --pad-model LAW         kelvin-voigt (default) or hunt-crossley\n"
      "  --pad-stiffness C       c_D [N/mm]; hunt-crossley: bare N/m^n\n"
      "  --pad-damping D         d_D [N s/m]; hunt-crossley: bare N s/m^(n+1)\n"
      "  --pad-exponent N        n of hunt-crossley [-]\n"
      "  --spring C              c_S [N/mm]\n"
      "  --bumper-mass M         m_B [kg]\n"
      "  --material NAME         start from a pad of cases/materials.yaml (SH10, SH70, SH70-HC, ...: its law\n"
      "                          and values; a tabulated curve has nothing to fit)\n"
      "  --body-area ID          start from a body area's PFMD spring and pad (cases/body_areas.yaml)\n"
      "  --device NAME           the PFMD of cases/devices.yaml: its bumper mass\n"
      "Solver:\n"
      "  --dt STEP               the forward model's fixed step [s] (default: from the stiffest mode;\n"
      "                          never the automatic step, which jumps with the parameters)\n"
      "  --no-extrapolation      one run per evaluation instead of two (dt, dt/2) and their Richardson\n"
      "                          extrapolation; faster, but the step's error then biases the damping\n"
      "  --difference forward|central   Jacobian while iterating (default forward; the solution's is central)\n"
      "  --relative-step H       its step relative to each parameter (default 1e-6)\n"
      "  --max-iterations N      (default 100)\n"
      "Input and output:\n"
      "  --time-column C, --force-column C   columns of the trace files (see 'convert --help')\n"
      "  --material-out FILE     write the fitted pad as a cases/materials.yaml file (one complete entry a\n"
      "                          study or 'simulate --pad' loads), with its origin in comments\n"
      "  --material-name NAME    its name, any text (default: --material's, else 'fitted')\n"
      "  --shore-a X, --shore-tolerance X    its nominal hardness [Shore A] (default: --material's)\n"
      "  --cases DIR             the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
      "  --json                  print the results as JSON: parameters maps each fitted parameter to\n"
      "                          {value, std_error} in SI units\n"
      "  --chart FILE.png        draw each trace measured against the fitted model, the residual below,\n"
      "                          onset and time offset marked, R^2 per trace\n"
      "  --help                  show this text\n"
      "Each option is given once, except the TEST options and the other per-trace ones (once per trace)\n"
      "and --bound;\n"
      "'--' ends the options (a trace named -x.csv).\n"
      "Standard errors come from the weighted problem at steps re-chosen at the solution (each parameter's\n"
      "standard error), scaled by the reduced chi-square; they assume independent residuals. A warning\n"
      "names parameters the traces cannot tell apart (rank-deficient Jacobian, |correlation| > 0.95).\n"
      "Quality gate: R^2 per trace and overall, Durbin-Watson and the largest systematic residual (moving\n"
      "average) per trace. A trace with R^2 below 0.98, or Durbin-Watson below 1 with a systematic\n"
      "residual above 2 %% of its peak, is not described by the model: the fit says so, writes no\n"
      "--material-out, and exits with status 3.\n"
      "Exit status: 0 success (warnings are printed), 1 runtime failure, 2 bad input, 3 the model does\n"
      "not describe the traces (results printed with the warning).\n");
}

/* The settings a per-trace option goes into: the last trace's, or before the first trace the defaults. */
static fitcmd_settings *settings_of(fitcmd_args *a) { return a->count ? &a->items[a->count - 1].set : &a->defaults; }

/* Status 2 with err when per-trace option `option` is given again for the same trace (`given`), else 0. */
static int once_per_trace(int given, const char *option, const fitcmd_args *a, char *err) {
  if (!given) return 0;
  if (a->count == 0)
    return cli_fail(err, "--%s: given twice before the first trace (what comes before the first trace is the default "
                    "for every trace, given once)", option);
  return cli_fail(err, "--%s: given twice for trace '%s' (each trace takes it once, after the trace)", option,
                  a->items[a->count - 1].path);
}

/* A per-trace option fit shares with synth: the test or --robot-mass. Returns 0 or 2. */
static int read_trace_option(const units_system *sys, mopt_id id, const char *arg, fitcmd_args *a, char *err) {
  fitcmd_settings *set = settings_of(a);
  const char *option = mopt_options[id].name;
  if (id == MOPT_ROBOT_MASS) {
    if (once_per_trace(!isnan(set->mass), option, a, err)) return 2;
    phys_model m;
    phys_model_default(&m);
    if (mopt_parse(sys, id, arg, MOPT_FIT, &m, err)) return 2;
    set->mass = m.link_mass;
    return 0;
  }
  if (a->count == 0 && set->kind_given)
    return cli_fail(err, "--%s: a test before the first trace is already given (one serves every trace without "
                    "its own)", option);
  if (a->count > 0 && set->kind_given)
    return cli_fail(err, "--%s: trace '%s' has its test already; put each after its trace", option,
                    a->items[a->count - 1].path);
  set->kind_given = 1;
  return mopt_parse_test(sys, id, arg, MOPT_FIT, &set->test, err);
}

/* An option fit shares with synth: a per-trace one, or a value of the PFMD. Returns 0 or 2. */
static int apply_shared(const units_system *sys, mopt_id id, const char *arg, fitcmd_args *a, char *err) {
  if (mopt_is_test(id) || id == MOPT_ROBOT_MASS) return read_trace_option(sys, id, arg, a, err);
  if (id == MOPT_PAD_STIFFNESS) a->given_pad_stiffness = arg; /* read once the pad law is known */
  else if (id == MOPT_PAD_DAMPING) a->given_pad_damping = arg;
  else return mopt_parse(sys, id, arg, MOPT_FIT, &a->model, err);
  return 0;
}

/* --time-offset T and --noise F of the last trace (or the default). Returns 0 or 2. */
static int read_offset_or_noise(const units_system *sys, int noise, const char *arg, fitcmd_args *a, char *err) {
  fitcmd_settings *set = settings_of(a);
  const char *option = noise ? "noise" : "time-offset";
  if (once_per_trace(!isnan(noise ? set->noise : set->offset), option, a, err)) return 2;
  if (noise) return cli_quantity(sys, option, arg, "N", "N", 0, &set->noise, err);
  char why[256];
  if (units_parse(sys, arg, "s", "s", &set->offset, why, sizeof why) != UNITS_OK)
    return cli_fail(err, "--time-offset: %s", why);
  if (!isfinite(set->offset)) return cli_fail(err, "--time-offset: must be finite, not '%s'", arg);
  return 0;
}

/* Remembers a Hunt-Crossley name (force_at_1mm, damping_factor) given for parameter i, for the check once
 * the pad's law is known: for a Kelvin-Voigt pad it would silently mean c_D or d_D. */
static void note_hc_name(fitcmd_args *a, const char *name, int i) {
  if (strcmp(name, forward_param_name(i)) != 0) a->hc_name = forward_param_label(i, PHYS_PAD_HUNT_CROSSLEY);
}

/* --fit LIST */
static int parse_fit_list(const char *text, fitcmd_args *a, char *err) {
  char buf[512];
  snprintf(buf, sizeof buf, "%s", text);
  for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    while (*tok == ' ') tok++;
    if (strcmp(tok, "time_offset") == 0 || strcmp(tok, "time_offsets") == 0) continue; /* fitted by default */
    if (strcmp(tok, "baseline_offset") == 0 || strcmp(tok, "baseline_drift") == 0) {
      *(tok[9] == 'o' ? &a->fit_baseline_offset : &a->fit_baseline_drift) = 1;
      continue;
    }
    int i = forward_param_index(tok);
    if (i < 0)
      return cli_fail(err, "--fit: unknown parameter '%s' (pad_stiffness, pad_damping, spring, bumper_mass, "
                  "pad_exponent, time_offset, baseline_offset, baseline_drift)", tok);
    a->fitted[i] = 1;
    note_hc_name(a, tok, i);
  }
  a->any_fitted = 1;
  return 0;
}

/* --material-name: any UTF-8 text that fits (the file quotes it as YAML needs). Returns 0 or 2. */
static int material_name(const char *arg, fitcmd_args *a, char *err) {
  if (!arg[0]) return cli_fail(err, "--material-name: empty; give the material a name");
  if (strlen(arg) >= sizeof a->material_out_name)
    return cli_fail(err, "--material-name: longer than %zu bytes", sizeof a->material_out_name - 1);
  if (!yaml_out_text_ok(arg)) return cli_fail(err, "--material-name: not UTF-8 text");
  snprintf(a->material_out_name, sizeof a->material_out_name, "%s", arg);
  return 0;
}

/* Settings with nothing given. */
static fitcmd_settings settings_none(void) {
  return (fitcmd_settings){.test = mopt_test_default(), .mass = NAN, .offset = NAN, .noise = NAN};
}

/* One argument (mopt_apply_fn): a trace, or an option and its value into *args (fitcmd_args). Returns 0, 2,
 * or -1 (help printed). */
static int apply_option(const units_system *sys, void *args, int code, const char *arg, char *err) {
  fitcmd_args *a = args;
  if (mopt_of_code(code) >= 0) return apply_shared(sys, (mopt_id)mopt_of_code(code), arg, a, err);
  switch (code) {
    case 1:
      if (a->count == FITCMD_MAX_TRACES) return cli_fail(err, "at most %d traces at once", FITCMD_MAX_TRACES);
      a->items[a->count++] = (fitcmd_item){.path = arg, .set = settings_none()};
      return 0;
    case OPT_TIME_OFFSET: return read_offset_or_noise(sys, 0, arg, a, err);
    case OPT_NOISE: return read_offset_or_noise(sys, 1, arg, a, err);
    case OPT_CHART: a->chart = arg; return 0;
    case OPT_DEVICE: a->device_name = arg; return 0;
    case OPT_BODY_AREA: {
      char *end;
      long id = strtol(arg, &end, 10);
      if (end == arg || *end != '\0' || id < 1 || id > 29)
        return cli_fail(err, "--body-area: expected an ISO/TS 15066 body area ID 1..29, not '%s'", arg);
      a->body_area = (int)id;
      return 0;
    }
    case OPT_MATERIAL: a->material_name = arg; return 0;
    case OPT_FIT: return parse_fit_list(arg, a, err);
    case OPT_BOUND:
      if (a->bound_count == sizeof a->bound_text / sizeof a->bound_text[0]) return cli_fail(err, "--bound: too many");
      a->bound_text[a->bound_count++] = arg;
      return 0;
    case OPT_LOSS:
      if (strcasecmp(arg, "huber") == 0) a->options.loss = FIT_LOSS_HUBER;
      else if (strcasecmp(arg, "cauchy") == 0) a->options.loss = FIT_LOSS_CAUCHY;
      else if (strcasecmp(arg, "none") == 0) a->options.loss = FIT_LOSS_NONE;
      else return cli_fail(err, "--loss: expected huber, cauchy or none, not '%s'", arg);
      return 0;
    case OPT_LOSS_SCALE: return cli_quantity(sys, "loss-scale", arg, "N", "N", 0, &a->options.loss_scale, err);
    case OPT_DT: return cli_quantity(sys, "dt", arg, "s", "s", 0, &a->dt, err);
    case OPT_NO_EXTRAPOLATION: a->extrapolate = 0; return 0;
    case OPT_DIFFERENCE:
      if (strcasecmp(arg, "forward") == 0) a->options.difference = FIT_DIFF_FORWARD;
      else if (strcasecmp(arg, "central") == 0) a->options.difference = FIT_DIFF_CENTRAL;
      else return cli_fail(err, "--difference: expected forward or central, not '%s'", arg);
      return 0;
    case OPT_RELATIVE_STEP: return mopt_bare_number("relative-step", arg, MOPT_FIT, &a->options.relative_step, err);
    case OPT_MAX_ITERATIONS: {
      char *end;
      long n = strtol(arg, &end, 10);
      if (end == arg || *end != '\0' || n < 1 || n > 100000)
        return cli_fail(err, "--max-iterations: expected a whole number from 1 to 100000, not '%s'", arg);
      a->options.max_iterations = (int)n;
      return 0;
    }
    case OPT_TIME_COLUMN: a->read.time_column = arg; return 0;
    case OPT_FORCE_COLUMN: a->read.force_column = arg; return 0;
    case OPT_CASES: a->cases_dir = arg; return 0;
    case OPT_MATERIAL_OUT: a->material_out = arg; return 0;
    case OPT_MATERIAL_NAME: return material_name(arg, a, err);
    case OPT_SHORE: return mopt_bare_number("shore-a", arg, MOPT_FIT, &a->shore_a, err);
    case OPT_SHORE_TOL: return mopt_bare_number("shore-tolerance", arg, MOPT_FIT, &a->shore_tolerance, err);
    case OPT_JSON: a->json = 1; return 0;
    case OPT_HELP: print_help(); return -1;
    default: return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", arg ? arg : "?");
  }
}

/* ---- start values from cases/ and the pad options ---- */

static int apply_cases(fitcmd_args *a, char *err) {
  if (!a->device_name && !a->body_area && !a->material_name) return 0;
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 64];
  if (cases_load_all(cases_dir(a->cases_dir), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  int rc = 0;
  if (a->body_area) {
    const cases_body_area *area = cases_find_body_area(&set, a->body_area);
    if (!area) rc = cli_fail(err, "--body-area: no body area %d in %s", a->body_area, set.body_areas_path);
    else {
      a->model.spring_stiffness = area->pfmd_spring;
      if (area->pfmd_material && !a->material_name) a->material_name = area->pfmd_material->name;
    }
  }
  if (!rc && a->material_name) {
    const cases_material *m = cases_find_material(&set, a->material_name);
    if (!m) rc = cli_fail(err, "--material: no pad material '%s' in %s", a->material_name, set.materials_path);
    else if (m->pad_law == PHYS_PAD_TABULATED)
      rc = cli_fail(err, "--material: '%s' is a tabulated curve, which has no parameters to fit; start from a "
                    "kelvin-voigt or hunt-crossley pad", m->name);
    else {
      cases_material_apply(m, &a->model); /* the law with its own parameters (a Hunt-Crossley exponent too) */
      if (isnan(a->shore_a)) a->shore_a = m->shore_a;
      if (isnan(a->shore_tolerance)) a->shore_tolerance = m->shore_a_tolerance;
      if (!a->material_out_name[0]) snprintf(a->material_out_name, sizeof a->material_out_name, "%s", m->name);
    }
  }
  if (!rc && a->device_name) {
    const cases_device *d = cases_find_device(&set, a->device_name);
    if (!d) rc = cli_fail(err, "--device: no device '%s' in %s (try KOLROBOT or PRMS)", a->device_name, set.devices_path);
    else if (a->model.bumper_mass == 0) a->model.bumper_mass = d->bumper_mass;
  }
  cases_free(&set);
  return rc;
}

/* One side of a --bound value: empty keeps the default. */
static int bound_side(const units_system *sys, int i, phys_pad_law law, const char *text, double *out, char *err) {
  if (!*text) return 0;
  const char *si, *bare;
  fitcmd_param_units(i, law, &si, &bare);
  char why[256];
  if (!si) return mopt_bare_number("bound", text, MOPT_FIT, out, err);
  if (units_parse(sys, text, si, bare, out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--bound: %s", why);
  return 0;
}

static int apply_bounds(const units_system *sys, fitcmd_args *a, char *err) {
  for (size_t b = 0; b < a->bound_count; b++) {
    char buf[256], *eq, *colon;
    snprintf(buf, sizeof buf, "%s", a->bound_text[b]);
    if (!(eq = strchr(buf, '=')) || !(colon = strchr(eq + 1, ':')))
      return cli_fail(err, "--bound: expected NAME=LO:HI such as pad_damping=0:500, not '%s'", a->bound_text[b]);
    *eq = *colon = '\0';
    int i = forward_param_index(buf);
    if (i < 0) return cli_fail(err, "--bound: unknown parameter '%s'", buf);
    note_hc_name(a, buf, i);
    if (bound_side(sys, i, a->model.pad_law, eq + 1, &a->lower[i], err) ||
        bound_side(sys, i, a->model.pad_law, colon + 1, &a->upper[i], err))
      return 2;
  }
  return 0;
}

static int run_fit(const units_system *sys, int argc, char **argv, fitcmd_args *a, fitcmd_run *run, char *err) {
  int rc = mopt_bench_collect(sys, argc, argv, own_options, PROG, repeatable, apply_option, a, err);
  if (rc) return rc;
  if (a->count == 0) return cli_fail(err, "no trace given (run '" PROG " --help')");
  if (!a->any_fitted) return cli_fail(err, "give --fit with the parameters to estimate, e.g. --fit pad_stiffness,pad_damping");
  if ((rc = apply_cases(a, err))) return rc;
  /* a --material brings its law with its own start values; --pad-stiffness and --pad-damping override them */
  int material_only = a->material_name && !a->given_pad_stiffness && !a->given_pad_damping;
  if (!material_only && (rc = mopt_apply_pad(sys, MOPT_FIT, a->given_pad_stiffness, a->given_pad_damping, &a->model, err)))
    return rc;
  if ((rc = apply_bounds(sys, a, err))) return rc;
  if (a->hc_name && a->model.pad_law != PHYS_PAD_HUNT_CROSSLEY)
    return cli_fail(err, "%s names a Hunt-Crossley pad's coefficient; this pad is Kelvin-Voigt: fit pad_stiffness "
                    "(c_D) and pad_damping (d_D), or give --pad-model hunt-crossley", a->hc_name);
  if (a->model.bumper_mass == 0) a->model.bumper_mass = 0.1;
  if (a->material_out) { /* a materials.yaml entry names its nominal hardness */
    if (isnan(a->shore_a))
      return cli_fail(err, "--material-out: give --shore-a (the materials schema needs the nominal hardness) or "
                  "--material NAME");
    if (!(a->shore_a >= 0 && a->shore_a <= 100)) return cli_fail(err, "--shore-a: must lie in [0, 100]");
    if (isnan(a->shore_tolerance)) a->shore_tolerance = 0;
  }
  if ((rc = fitcmd_build(a, run, err))) return rc;
  char why[CLI_ERR_SIZE - 64] = "";
  fit_status st = fitcmd_solve(run->forward, run->problem, !(a->dt > 0), &run->result, &run->solves,
                                &run->step_settled, why, sizeof why);
  run->dt = forward_step(run->forward);
  if (st != FIT_OK) return err_set(err, CLI_ERR_SIZE, st == FIT_ERR_INVALID || st == FIT_ERR_MODEL ? 2 : 1, "%s", why);
  if (run->result.stop == FIT_STOP_FAILURE) return err_set(err, CLI_ERR_SIZE, 1, "Ceres failed: %s", run->result.stop_message);
  int poor = fitcmd_fit_poor(a, run);
  if (a->chart && (rc = fitcmd_write_chart(a, run, err))) return rc;
  if (a->material_out && !poor && (rc = fitcmd_write_material(a, run, err))) return rc;
  char warn[FITCMD_MAX_WARNINGS][FITCMD_WARNING_SIZE];
  size_t nwarn = fitcmd_warnings(a, run, warn, FITCMD_MAX_WARNINGS - 2);
  if (a->chart && a->count > FITCMD_CHART_MAX_TRACES)
    snprintf(warn[nwarn++], FITCMD_WARNING_SIZE, "%s draws the first %d of the %zu traces (a column each would be "
             "too narrow to read); fit the others apart to see them", a->chart, FITCMD_CHART_MAX_TRACES, a->count);
  if (poor && a->material_out)
    snprintf(warn[nwarn++], FITCMD_WARNING_SIZE, "%s not written: a material from a fit that does not describe its "
             "traces would carry its errors into every study", a->material_out);
  if (a->json) {
    if (fitcmd_print_json(a, run, warn, nwarn)) return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  } else {
    fitcmd_print_table(a, run, warn, nwarn);
  }
  return poor ? 3 : 0;
}

int cmd_fit(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  fitcmd_args *a = calloc(1, sizeof *a);
  fitcmd_run run;
  memset(&run, 0, sizeof run);
  if (!a) {
    units_free(sys);
    fprintf(stderr, PROG ": out of memory\n");
    return 1;
  }
  phys_model_default(&a->model);
  a->model.link_mass = 0; /* required for impact and drop tests */
  a->model.bumper_mass = 0;
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) a->lower[i] = a->upper[i] = NAN;
  a->defaults = settings_none();
  a->shore_a = a->shore_tolerance = NAN;
  a->extrapolate = 1;
  fit_options_default(&a->options);
  a->read = trace_read_options_default();
  int rc = run_fit(sys, argc, argv, a, &run, err);
  if (rc > 0 && err[0]) fprintf(stderr, PROG ": %s\n", err); /* 3 (a poor fit) has said why in its warnings */
  fit_result_free(&run.result);
  fit_free(run.problem);
  forward_free(run.forward);
  for (size_t k = 0; k < a->count; k++) phys_trace_free(&a->items[k].data);
  free(a);
  units_free(sys);
  if (rc == 0 && (fflush(stdout) != 0 || ferror(stdout))) return 1;
  return rc < 0 ? 0 : rc;
}
