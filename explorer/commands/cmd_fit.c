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
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include <cjson/cJSON.h>

#include "explorer/cli/cli.h"
#include "base/version.h"
#include "explorer/study/cases.h"
#include "explorer/commands/commands.h"
#include "explorer/commands/model_options.h"
#include "explorer/study/fit_forward.h"
#include "explorer/io/outfile.h"
#include "explorer/io/trace_read.h"
#include "explorer/cli/units.h"
#include "explorer/io/json.h"
#include "fit/fit.h"
#include "physics/simulate.h"

#define PROG "pfmd-explorer fit"
#define ERR_SIZE CLI_ERR_SIZE
#define MAX_TRACES 256

/* One trace of the command line. */
typedef struct {
  const char *path;
  mopt_test test;      /* its test: kind, speed [m/s] at contact, drop height, element */
  int kind_given;
  double offset;       /* [s] time offset tau (measured time = model time + tau); NAN: automatic */
  phys_trace data;     /* time [s] or displacement [m], force [N] */
  double model_peak;   /* [N] of the model at the initial values (plausibility and offset) */
} fit_item;

/* The command line, interpreted. */
typedef struct {
  fit_item items[MAX_TRACES];
  size_t count;
  phys_model model;                       /* initial values of fitted, values of fixed parameters */
  const char *given_pad_stiffness, *given_pad_damping;
  int fitted[FORWARD_PARAM_COUNT];
  int fit_offsets;
  int any_fitted;
  double lower[FORWARD_PARAM_COUNT], upper[FORWARD_PARAM_COUNT]; /* NAN: default */
  const char *bound_text[16];
  size_t bound_count;
  fit_options options;
  double dt;                              /* [s] fixed step of the forward model; 0: automatic */
  int extrapolate;
  trace_read_options read;
  const char *cases_dir, *device_name, *material_name, *material_out;
  int body_area;
  double shore_a, shore_tolerance;        /* NAN until given or taken from --material */
  int json;
} fit_args;

/* The options of fit besides those it shares with synth (model_options.h). */
enum { OPT_TIME_OFFSET = 256, OPT_DEVICE, OPT_BODY_AREA, OPT_MATERIAL, OPT_FIT, OPT_BOUND, OPT_LOSS, OPT_LOSS_SCALE,
       OPT_DT, OPT_NO_EXTRAPOLATION, OPT_DIFFERENCE, OPT_RELATIVE_STEP, OPT_MAX_ITERATIONS, OPT_TIME_COLUMN,
       OPT_FORCE_COLUMN, OPT_CASES, OPT_MATERIAL_OUT, OPT_MATERIAL_NAME, OPT_SHORE, OPT_SHORE_TOL, OPT_JSON,
       OPT_HELP };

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
    {"help", no_argument, NULL, OPT_HELP},
    {NULL, 0, NULL, 0},
};

static void print_help(void) {
  printf(
      "Usage: " PROG " TRACE TEST [TRACE TEST ...] --fit NAME,... [options]\n"
      "Identifies PFMD parameters from measured traces: each trace is compared with the physics scenario\n"
      "(the one 'simulate' runs) at its sample times, and Ceres adjusts the parameters named by --fit.\n"
      "Several traces are fitted jointly; each takes the TEST option after it:\n"
      "  --speed V               impact test on the fixed PFMD at V [mm/s] (horizontal: no gravity)\n"
      "  --drop-height H         drop test from H [mm] (arrives at sqrt(2 g H); gravity acts throughout)\n"
      "  --drop-speed V          drop test with the measured impact speed V [mm/s]\n"
      "  --compression ELEMENT   quasi-static compression test of pad, spring or stack: a CSV with a\n"
      "                          displacement column (m, mm or um) and a force column (N, kN, daN)\n"
      "  --time-offset T         the trace's time offset [s] (measured = model time + T; the model's\n"
      "                          contact is at 1 ms): fixed value, or the start when time_offset is fitted\n"
      "                          (default: 0 fixed; fitted: aligned at half the peak on the rising edge)\n\n"
      "What is fitted:\n"
      "  --fit LIST              comma-separated among pad_stiffness, pad_damping, spring, bumper_mass,\n"
      "                          pad_exponent, time_offset (one offset per time trace)\n"
      "  --bound NAME=LO:HI      bounds in the option's units (either may be empty: pad_damping=0:500)\n"
      "  --loss huber|cauchy     robust loss, bending at --loss-scale F [N] (default: least squares)\n"
      "Scenario (start values of fitted parameters, values of the others; units as in 'simulate'):\n"
      "  --robot-mass M          the moving mass: robot apparent mass or drop impactor [kg] (required\n"
      "                          for impact and drop tests; --impactor-mass is the same)\n"
      "  --pad-model LAW         kelvin-voigt (default) or hunt-crossley\n"
      "  --pad-stiffness C       c_D [N/mm]; hunt-crossley: bare N/m^n\n"
      "  --pad-damping D         d_D [N s/m]; hunt-crossley: bare N s/m^(n+1)\n"
      "  --pad-exponent N        n of hunt-crossley [-]\n"
      "  --spring C              c_S [N/mm]\n"
      "  --bumper-mass M         m_B [kg]\n"
      "  --material NAME         start from a pad of cases/materials.yaml (SH10, SH30, SH70)\n"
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
      "  --material-out FILE     write the fitted pad as a cases/materials.yaml file, with its origin\n"
      "  --material-name NAME    its name (default: --material's, else 'fitted')\n"
      "  --shore-a X, --shore-tolerance X    its nominal hardness [Shore A] (default: --material's)\n"
      "  --cases DIR             the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
      "  --json                  print the results as JSON: parameters maps each fitted parameter to\n"
      "                          {value, std_error} in SI units\n"
      "  --help                  show this text\n"
      "Standard errors assume independent residuals of equal variance (the RMS of the fit); a warning\n"
      "names parameters the traces cannot tell apart (rank-deficient Jacobian, |correlation| > 0.95).\n"
      "Exit status: 0 success (warnings are printed), 1 runtime failure, 2 bad input.\n");
}



/* SI and bare unit of parameter i on the command line and in reports (NULL: a bare SI number). */
static void param_units(int i, phys_pad_law law, const char **si, const char **bare) {
  int hc = law == PHYS_PAD_HUNT_CROSSLEY;
  *si = *bare = NULL;
  switch (i) {
    case FORWARD_PAD_STIFFNESS: if (!hc) *si = "N/m", *bare = "N/mm"; break;
    case FORWARD_PAD_DAMPING: if (!hc) *si = "N s/m", *bare = "N s/m"; break;
    case FORWARD_SPRING: *si = "N/m", *bare = "N/mm"; break;
    case FORWARD_BUMPER_MASS: *si = "kg", *bare = "kg"; break;
    default: break;
  }
}

/* Factor from SI to the unit a report shows parameter i in, and that unit. */
static double shown_factor(int i, phys_pad_law law, const char **unit) {
  const char *si, *bare;
  param_units(i, law, &si, &bare);
  if (!si) {
    *unit = forward_param_unit(i, law);
    if (strcmp(*unit, "1") == 0) *unit = "";
    return 1;
  }
  *unit = bare;
  return strcmp(bare, "N/mm") == 0 ? 1e-3 : 1;
}

/* A test option: it describes the last trace, which must not have one yet. Returns 0 or 2. */
static int read_test(const units_system *sys, mopt_id id, const char *arg, fit_args *a, char *err) {
  const char *option = mopt_options[id].name;
  if (a->count == 0) return cli_fail(err, "--%s: comes after the trace it describes", option);
  fit_item *it = &a->items[a->count - 1];
  if (it->kind_given)
    return cli_fail(err, "--%s: trace '%s' has its test already; put each after its trace", option, it->path);
  it->kind_given = 1;
  return mopt_parse_test(sys, id, arg, MOPT_FIT, &it->test, err);
}

/* An option fit shares with synth: the test of the last trace, or a value of the PFMD. Returns 0 or 2. */
static int apply_shared(const units_system *sys, mopt_id id, const char *arg, fit_args *a, char *err) {
  if (mopt_is_test(id)) return read_test(sys, id, arg, a, err);
  if (id == MOPT_PAD_STIFFNESS) a->given_pad_stiffness = arg; /* read once the pad law is known */
  else if (id == MOPT_PAD_DAMPING) a->given_pad_damping = arg;
  else return mopt_parse(sys, id, arg, MOPT_FIT, &a->model, err);
  return 0;
}

/* --fit LIST */
static int parse_fit_list(const char *text, fit_args *a, char *err) {
  char buf[512];
  snprintf(buf, sizeof buf, "%s", text);
  for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    while (*tok == ' ') tok++;
    if (strcmp(tok, "time_offset") == 0 || strcmp(tok, "time_offsets") == 0) {
      a->fit_offsets = 1;
      continue;
    }
    int i = forward_param_index(tok);
    if (i < 0)
      return cli_fail(err, "--fit: unknown parameter '%s' (pad_stiffness, pad_damping, spring, bumper_mass, "
                  "pad_exponent, time_offset)", tok);
    a->fitted[i] = 1;
  }
  a->any_fitted = 1;
  return 0;
}

static int apply_option(const units_system *sys, int code, const char *arg, fit_args *a, char *err) {
  if (mopt_of_code(code) >= 0) return apply_shared(sys, (mopt_id)mopt_of_code(code), arg, a, err);
  switch (code) {
    case 1:
      if (a->count == MAX_TRACES) return cli_fail(err, "at most %d traces at once", MAX_TRACES);
      a->items[a->count++] = (fit_item){.path = arg, .test = mopt_test_default(), .offset = NAN};
      return 0;
    case OPT_TIME_OFFSET: {
      if (a->count == 0) return cli_fail(err, "--time-offset: comes after the trace it describes");
      char why[256];
      if (units_parse(sys, arg, "s", "s", &a->items[a->count - 1].offset, why, sizeof why) != UNITS_OK)
        return cli_fail(err, "--time-offset: %s", why);
      return 0;
    }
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
    case OPT_SHORE: return mopt_bare_number("shore-a", arg, MOPT_FIT, &a->shore_a, err);
    case OPT_SHORE_TOL: return mopt_bare_number("shore-tolerance", arg, MOPT_FIT, &a->shore_tolerance, err);
    case OPT_JSON: a->json = 1; return 0;
    case OPT_HELP: print_help(); return -1;
    default: return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", arg ? arg : "?");
  }
}

static char material_out_name[128];

static int collect(const units_system *sys, int argc, char **argv, fit_args *a, char *err) {
  struct option long_options[MOPT_BENCH_ENTRIES + sizeof own_options / sizeof own_options[0]];
  mopt_bench_getopt(own_options, long_options);
  opterr = 0;
  optind = 1;
  int code;
  while ((code = getopt_long(argc, argv, "-:", long_options, NULL)) != -1) {
    const char *arg = optarg;
    if (code == '?') return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", argv[optind - 1]);
    if (code == ':') return cli_fail(err, "%s: missing value", argv[optind - 1]);
    if (code >= OPT_TIME_OFFSET && code != OPT_JSON && code != OPT_HELP && code != OPT_NO_EXTRAPOLATION && optarg &&
        strncmp(optarg, "--", 2) == 0)
      return cli_fail(err, "%s: missing value (found '%s')", argv[optind - 2], optarg);
    if (code == OPT_MATERIAL_NAME) {
      snprintf(material_out_name, sizeof material_out_name, "%s", arg);
      continue;
    }
    int rc = apply_option(sys, code, arg, a, err);
    if (rc) return rc;
  }
  return 0;
}

/* ---- start values from cases/ and the pad options ---- */

static int apply_cases(fit_args *a, char *err) {
  if (!a->device_name && !a->body_area && !a->material_name) return 0;
  cases_set set = {0};
  char why[ERR_SIZE - 64];
  if (cases_load_all(cases_dir(a->cases_dir), &set, why, sizeof why) != CASES_OK) {
    snprintf(err, ERR_SIZE, "cases: %s", why);
    return 1;
  }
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
    else {
      a->model.pad_law = m->pad_law;
      a->model.pad_stiffness = m->stiffness;
      a->model.pad_damping = m->damping;
      if (isnan(a->shore_a)) a->shore_a = m->shore_a;
      if (isnan(a->shore_tolerance)) a->shore_tolerance = m->shore_a_tolerance;
      if (!material_out_name[0]) snprintf(material_out_name, sizeof material_out_name, "%s", m->name);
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
  param_units(i, law, &si, &bare);
  char why[256];
  if (!si) return mopt_bare_number("bound", text, MOPT_FIT, out, err);
  if (units_parse(sys, text, si, bare, out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--bound: %s", why);
  return 0;
}

static int apply_bounds(const units_system *sys, fit_args *a, char *err) {
  for (size_t b = 0; b < a->bound_count; b++) {
    char buf[256], *eq, *colon;
    snprintf(buf, sizeof buf, "%s", a->bound_text[b]);
    if (!(eq = strchr(buf, '=')) || !(colon = strchr(eq + 1, ':')))
      return cli_fail(err, "--bound: expected NAME=LO:HI such as pad_damping=0:500, not '%s'", a->bound_text[b]);
    *eq = *colon = '\0';
    int i = forward_param_index(buf);
    if (i < 0) return cli_fail(err, "--bound: unknown parameter '%s'", buf);
    if (bound_side(sys, i, a->model.pad_law, eq + 1, &a->lower[i], err) ||
        bound_side(sys, i, a->model.pad_law, colon + 1, &a->upper[i], err))
      return 2;
  }
  return 0;
}

/* ---- checking traces against the model at the start values ---- */

/* Peak, first rise through half the peak [s] and time above half the peak [s] of samples (t, f). */
static void pulse(const double *t, const double *f, size_t n, double *peak, size_t *peak_index, double *rise,
                  double *width) {
  *peak = -INFINITY;
  *peak_index = 0;
  for (size_t i = 0; i < n; i++)
    if (f[i] > *peak) *peak = f[i], *peak_index = i;
  *rise = *width = NAN;
  double half = 0.5 * *peak;
  size_t first = n, last = 0;
  for (size_t i = 0; i < n; i++)
    if (f[i] >= half) {
      if (first == n) first = i;
      last = i;
    }
  if (first == n) return;
  *rise = t[first];
  if (first > 0 && f[first] > f[first - 1])
    *rise = t[first - 1] + (half - f[first - 1]) / (f[first] - f[first - 1]) * (t[first] - t[first - 1]);
  *width = t[last] - t[first];
}

/* The model trace of time trace k at the start values on a 1e-5 s grid over [0, duration]. */
static int model_pulse(forward_model *fw, size_t k, const double *params, double duration, double *peak,
                       double *rise, double *width, char *err) {
  size_t n = (size_t)(duration / 1e-5) + 2;
  double *t = malloc(n * sizeof *t), *f = malloc(n * sizeof *f);
  int rc = 0;
  if (!t || !f) rc = (snprintf(err, ERR_SIZE, "out of memory"), 1);
  for (size_t i = 0; !rc && i < n; i++) t[i] = (double)i * 1e-5;
  char why[256] = "";
  if (!rc && forward_evaluate(fw, k, params, FORWARD_PARAM_COUNT, t, n, f, why, sizeof why) != 0)
    rc = cli_fail(err, "the model fails at the start values: %s", why);
  size_t index;
  if (!rc) pulse(t, f, n, peak, &index, rise, width);
  free(t);
  free(f);
  return rc;
}

/* A trace the fit cannot use (no contact, saturated, truncated, wrong units) is an error: 2 with err. */
static int check_time_trace(const fit_args *a, const fit_item *it, double model_peak, double model_width, char *err) {
  const phys_trace *d = &it->data;
  double peak, rise, width;
  size_t ip;
  pulse(d->time, d->force, d->n, &peak, &ip, &rise, &width);
  (void)a;
  if (!(peak > 1.0))
    return cli_fail(err, "%s: no contact: the largest force is %.3g N", it->path, peak);
  size_t flat = 0, run = 0;
  for (size_t i = 0; i < d->n; i++) {
    run = fabs(d->force[i] - peak) <= 1e-9 * peak ? run + 1 : 0;
    if (run > flat) flat = run;
  }
  if (flat >= 3)
    return cli_fail(err, "%s: saturated: %zu samples in a row read the maximum %.6g N (the device's range?); a clipped "
                "peak cannot be fitted", it->path, flat, peak);
  if (ip + 1 >= d->n || d->force[d->n - 1] >= 0.9 * peak)
    return cli_fail(err, "%s: truncated before the peak: the last sample (%.6g s) still reads %.3g N, %.0f %% of the "
                "largest force", it->path, d->time[d->n - 1], d->force[d->n - 1], 100 * d->force[d->n - 1] / peak);
  if (it->test.kind == FORWARD_IMPACT && d->force[d->n - 1] > 0.3 * peak)
    return cli_fail(err, "%s: truncated before the contact ended: the last sample reads %.3g N, %.0f %% of the peak",
                it->path, d->force[d->n - 1], 100 * d->force[d->n - 1] / peak);
  if (model_peak > 0 && (peak > 20 * model_peak || peak < 0.05 * model_peak))
    return cli_fail(err, "%s: its peak %.4g N is %.3g times the %.4g N the model gives at the start values: a wrong "
                "force unit (N, kN) in the header, or a wrong --speed or --robot-mass?", it->path, peak,
                peak / model_peak, model_peak);
  if (model_width > 0 && isfinite(width) && (width > 10 * model_width || width < 0.1 * model_width))
    return cli_fail(err, "%s: its contact lasts %.4g ms above half the peak where the model gives %.4g ms at the start "
                "values: a wrong time unit (s, ms) in the header?", it->path, width * 1e3, model_width * 1e3);
  return 0;
}

static int check_compression_trace(const fit_item *it, char *err) {
  double peak = -INFINITY;
  for (size_t i = 0; i < it->data.n; i++) peak = fmax(peak, it->data.force[i]);
  if (!(peak > 0)) return cli_fail(err, "%s: no force: the compression test never reads above 0 N", it->path);
  return 0;
}

/* ---- the fit ---- */

typedef struct {
  forward_model *forward;
  fit_problem *problem;
  fit_result result;
  double dt;
  double params[FORWARD_PARAM_COUNT]; /* start values */
} fit_run;

/* Default bounds of parameter i around its start value v. */
static void default_bounds(int i, double v, double *lo, double *hi) {
  switch (i) {
    case FORWARD_PAD_DAMPING: *lo = 0, *hi = fmax(1e3 * v, 1e6); break;
    case FORWARD_PAD_EXPONENT: *lo = 1, *hi = 3; break;
    default: *lo = 1e-3 * v, *hi = 1e3 * v; break;
  }
}

/* Reads the traces, checks them, builds forward model and problem. Returns 0, 1 or 2 with err. */
static int build(fit_args *a, fit_run *run, char *err) {
  int has_time = 0;
  for (size_t k = 0; k < a->count; k++) {
    fit_item *it = &a->items[k];
    if (!it->kind_given)
      return cli_fail(err, "%s: give its test after it: --speed, --drop-height, --drop-speed or --compression", it->path);
    char why[ERR_SIZE - 64];
    int compression = it->test.kind == FORWARD_COMPRESSION;
    trace_read_options read = a->read; /* the column options are for time traces */
    if (compression) read = trace_read_options_default(), read.axis = TRACE_READ_DISPLACEMENT;
    trace_read_status st = trace_read_file(it->path, &read, &it->data, NULL, why, sizeof why);
    if (st != TRACE_READ_OK) return err_set(err, ERR_SIZE, st == TRACE_READ_ERR_NOMEM ? 1 : 2, "%s", why);
    if (compression && !isnan(it->offset))
      return cli_fail(err, "%s: --time-offset: a compression test has no time axis", it->path);
    if (!compression && it->data.n < 3) return cli_fail(err, "%s: a trace needs at least 3 samples", it->path);
    has_time |= !compression;
  }
  if (!has_time && !(a->model.link_mass > 0)) a->model.link_mass = 1; /* unused by compression tests */
  if (has_time && !(a->model.link_mass > 0))
    return cli_fail(err, "give --robot-mass (the moving mass of the impact or drop tests)");
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) run->params[i] = forward_param_get(&a->model, i);
  if (a->fitted[FORWARD_PAD_EXPONENT] && a->model.pad_law != PHYS_PAD_HUNT_CROSSLEY)
    return cli_fail(err, "--fit: pad_exponent only applies with --pad-model hunt-crossley");
  /* the fixed step: the finest any trace's scenario asks for */
  phys_options o;
  phys_options_default(&o);
  double dt = a->dt;
  if (!(dt > 0)) {
    dt = forward_fit_step(&a->model, &o, a->extrapolate);
    for (size_t k = 0; k < a->count; k++) {
      phys_model m = a->model;
      if (a->items[k].test.kind == FORWARD_COMPRESSION) continue;
      m.speed = a->items[k].test.speed;
      dt = fmin(dt, forward_fit_step(&m, &o, a->extrapolate));
    }
  }
  o.dt = run->dt = dt;
  char why[ERR_SIZE - 64] = "";
  run->forward = forward_create(&a->model, &o, a->extrapolate, why, sizeof why);
  if (!run->forward) return snprintf(err, ERR_SIZE, "%s", why), 1;
  /* tests: durations cover the samples (and the offsets' bounds) */
  double span_max = 0;
  for (size_t k = 0; k < a->count; k++) {
    fit_item *it = &a->items[k];
    forward_test t = {.kind = it->test.kind, .speed = it->test.speed, .element = it->test.element};
    if (it->test.kind != FORWARD_COMPRESSION) {
      double span = it->data.time[it->data.n - 1] - it->data.time[0];
      span_max = fmax(span_max, span);
      t.duration = fmin(3600, fmax(it->data.time[it->data.n - 1], 0) + fmax(span, 0.05) + 0.01);
      phys_model m = a->model;
      m.speed = it->test.speed;
      m.gravity = it->test.kind == FORWARD_DROP ? FORWARD_GRAVITY : 0;
      phys_options oo = o;
      oo.max_duration = t.duration;
      if (phys_model_check(&m, &oo, why, sizeof why) != PHYS_OK) return cli_fail(err, "%s: %s", it->path, why);
    }
    if (forward_add_test(run->forward, &t)) return snprintf(err, ERR_SIZE, "out of memory"), 1;
  }
  (void)span_max;
  /* plausibility and start offsets, against the model at the start values */
  for (size_t k = 0; k < a->count; k++) {
    fit_item *it = &a->items[k];
    if (it->test.kind == FORWARD_COMPRESSION) {
      if (check_compression_trace(it, err)) return 2;
      continue;
    }
    double mpeak, mrise, mwidth, peak, rise, width;
    size_t ip;
    int rc = model_pulse(run->forward, k, run->params, fmin(10.0, fmax(0.2, it->data.time[it->data.n - 1] + 0.05)),
                         &mpeak, &mrise, &mwidth, err);
    if (rc) return rc;
    it->model_peak = mpeak;
    if ((rc = check_time_trace(a, it, mpeak, mwidth, err))) return rc;
    pulse(it->data.time, it->data.force, it->data.n, &peak, &ip, &rise, &width);
    if (isnan(it->offset)) it->offset = a->fit_offsets && isfinite(rise) && isfinite(mrise) ? rise - mrise : 0.0;
  }
  run->problem = fit_create(forward_evaluate, run->forward, why, sizeof why);
  if (!run->problem) return snprintf(err, ERR_SIZE, "%s", why), 1;
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    fit_parameter q;
    fit_parameter_default(&q);
    q.name = forward_param_name(i);
    q.unit = forward_param_unit(i, a->model.pad_law);
    q.value = run->params[i];
    q.fitted = a->fitted[i];
    default_bounds(i, q.value, &q.lower, &q.upper);
    if (!isnan(a->lower[i])) q.lower = a->lower[i];
    if (!isnan(a->upper[i])) q.upper = a->upper[i];
    if (!(q.lower < q.upper) || q.value < q.lower || q.value > q.upper)
      return cli_fail(err, "--bound: %s starts at %g %s, outside its bounds [%g, %g]", q.name, q.value, q.unit, q.lower,
                  q.upper);
    if (fit_add_parameter(run->problem, &q, why, sizeof why) != FIT_OK) return cli_fail(err, "%s", why);
  }
  for (size_t k = 0; k < a->count; k++) {
    fit_item *it = &a->items[k];
    fit_trace t;
    fit_trace_default(&t);
    t.kind = it->test.kind == FORWARD_COMPRESSION ? FIT_TRACE_DISPLACEMENT : FIT_TRACE_TIME;
    t.name = it->path;
    t.x = it->data.time;
    t.force = it->data.force;
    t.n = it->data.n;
    if (it->test.kind != FORWARD_COMPRESSION) {
      double span = it->data.time[it->data.n - 1] - it->data.time[0];
      t.offset = it->offset;
      t.fit_offset = a->fit_offsets;
      t.offset_lower = it->offset - fmax(0.02, 0.5 * span);
      t.offset_upper = it->offset + fmax(0.02, 0.5 * span);
    }
    if (fit_add_trace(run->problem, &t, why, sizeof why) != FIT_OK) return cli_fail(err, "%s", why);
  }
  if (fit_set_options(run->problem, &a->options, why, sizeof why) != FIT_OK) return cli_fail(err, "%s", why);
  return 0;
}

/* ---- reporting ---- */

/* Warnings about identifiability, one per line into lines (each up to 512 chars); returns their count. */
static size_t identifiability_warnings(const fit_result *r, const fit_options *o, char lines[][512], size_t max) {
  size_t count = 0;
  if (r->rank_deficient && count < max) {
    char names[400] = "";
    for (size_t v = 0; v < r->count; v++)
      if (!r->estimates[v].identifiable)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", names[0] ? ", " : "", r->estimates[v].name);
    snprintf(lines[count++], 512, "not identifiable: %s (the Jacobian is rank deficient, sigma_min/sigma_max = %.2g): "
             "these traces do not determine them; fix some or add traces that separate them", names,
             r->reciprocal_condition);
  }
  for (size_t a = 0; a < r->count; a++)
    for (size_t b = a + 1; b < r->count; b++) {
      double rho = r->correlation[a * r->count + b];
      if (fabs(rho) > o->correlation_limit && count < max)
        snprintf(lines[count++], 512, "%s and %s are correlated (%+.4f, |correlation| > %.2f): these traces pin down "
                 "a combination of them rather than each", r->estimates[a].name, r->estimates[b].name, rho,
                 o->correlation_limit);
    }
  if (r->stop == FIT_STOP_MAX_ITERATIONS && count < max)
    snprintf(lines[count++], 512, "the iteration limit was reached: the estimates may not have converged");
  for (size_t v = 0; v < r->count && count < max; v++)
    if (r->estimates[v].at_bound)
      snprintf(lines[count++], 512, "%s ended at its %s bound: its standard error does not account for the bound",
               r->estimates[v].name, r->estimates[v].at_bound < 0 ? "lower" : "upper");
  return count;
}

/* Name shown for estimate v: offsets name their trace. */
static void estimate_label(const fit_args *a, const fit_estimate *e, char *buf, size_t size) {
  if (e->trace_index >= 0) snprintf(buf, size, "time_offset (%s)", a->items[e->trace_index].path);
  else snprintf(buf, size, "%s", e->name);
}

static void print_table(const fit_args *a, const fit_run *run, char warn[][512], size_t nwarn) {
  const fit_result *r = &run->result;
  printf("Fit of %zu trace%s:", a->count, a->count == 1 ? "" : "s");
  for (size_t k = 0; k < a->count; k++) {
    const fit_item *it = &a->items[k];
    printf("%s %s (%s", k ? "," : "", it->path, mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) printf(" of the %s", mopt_element_name(it->test.element));
    else printf(" at %.6g mm/s", it->test.speed * 1e3);
    printf(", %zu samples)", it->data.n);
  }
  printf("\n\n  %-30s %14s %14s  %s\n", "parameter", "estimate", "std. error", "unit");
  for (size_t v = 0; v < r->count; v++) {
    const fit_estimate *e = &r->estimates[v];
    const char *unit = "ms";
    double f = 1e3;
    if (e->model_index >= 0) f = shown_factor(e->model_index, a->model.pad_law, &unit);
    char label[160];
    estimate_label(a, e, label, sizeof label);
    printf("  %-30s %14.6g", label, e->value * f);
    if (isfinite(e->std_error)) printf(" %14.4g", e->std_error * f);
    else printf(" %14s", "n/a");
    printf("  %s", unit);
    if (isfinite(e->std_error) && e->value != 0 && e->model_index >= 0)
      printf("  (%.3g %%)", 100 * e->std_error / fabs(e->value));
    printf("\n");
  }
  printf("\nCorrelation:\n  %-30s", "");
  for (size_t v = 0; v < r->count; v++) printf(" %9.9s", r->estimates[v].name);
  printf("\n");
  for (size_t u = 0; u < r->count; u++) {
    printf("  %-30s", r->estimates[u].name);
    for (size_t v = 0; v < r->count; v++) {
      double c = r->correlation[u * r->count + v];
      if (isfinite(c)) printf(" %9.4f", c);
      else printf(" %9s", "n/a");
    }
    printf("\n");
  }
  printf("\nRMS residual %.4g N, R^2 %.6f over %zu samples", r->rms, r->r_squared, r->samples);
  if (a->count > 1) {
    printf(" (");
    for (size_t k = 0; k < a->count; k++)
      printf("%s%s %.3g N / %.5f", k ? "; " : "", a->items[k].path, r->traces[k].rms, r->traces[k].r_squared);
    printf(")");
  }
  printf("\nCeres: %d iterations, stopped on %s: %s\n", r->iterations, fit_stop_name(r->stop), r->stop_message);
  printf("Forward model: %ld simulations (%ld evaluations), fixed step %.4g s%s; %.3g s\n",
         forward_simulations(run->forward), r->model_calls, run->dt,
         a->extrapolate ? ", Richardson-extrapolated from dt and dt/2" : "", r->seconds);
  for (size_t i = 0; i < nwarn; i++) printf("warning: %s\n", warn[i]);
  if (a->material_out) printf("Material written to %s\n", a->material_out);
}


static int print_json(const fit_args *a, const fit_run *run, char warn[][512], size_t nwarn) {
  const fit_result *r = &run->result;
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cJSON_AddObjectToObject(root, "parameters");
  cJSON *offsets = cJSON_AddArrayToObject(root, "time_offsets");
  for (size_t v = 0; v < r->count; v++) {
    const fit_estimate *e = &r->estimates[v];
    cJSON *o = cJSON_CreateObject();
    json_number(o, "value", e->value);
    json_number(o, "std_error", e->std_error);
    json_number(o, "initial", e->initial);
    cJSON_AddStringToObject(o, "unit", e->unit);
    cJSON_AddBoolToObject(o, "identifiable", e->identifiable);
    if (e->model_index >= 0) {
      cJSON_AddItemToObject(params, e->name, o);
    } else {
      cJSON_AddStringToObject(o, "trace", a->items[e->trace_index].path);
      cJSON_AddItemToArray(offsets, o);
    }
  }
  cJSON *corr = cJSON_AddObjectToObject(root, "correlation");
  cJSON *names = cJSON_AddArrayToObject(corr, "names");
  cJSON *matrix = cJSON_AddArrayToObject(corr, "matrix");
  for (size_t u = 0; u < r->count; u++) {
    cJSON_AddItemToArray(names, cJSON_CreateString(r->estimates[u].name));
    cJSON *row = cJSON_CreateArray();
    for (size_t v = 0; v < r->count; v++) {
      double c = r->correlation[u * r->count + v];
      cJSON_AddItemToArray(row, isfinite(c) ? cJSON_CreateNumber(c) : cJSON_CreateNull());
    }
    cJSON_AddItemToArray(matrix, row);
  }
  cJSON *fixed = cJSON_AddObjectToObject(root, "fixed");
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++)
    if (!a->fitted[i] && (i != FORWARD_PAD_EXPONENT || a->model.pad_law == PHYS_PAD_HUNT_CROSSLEY))
      json_number(fixed, forward_param_name(i), run->params[i]);
  json_number(fixed, "robot_mass", a->model.link_mass);
  json_number(root, "rms_N", r->rms);
  json_number(root, "r_squared", r->r_squared);
  json_number(root, "residual_std_N", r->residual_std);
  cJSON_AddNumberToObject(root, "samples", (double)r->samples);
  cJSON_AddNumberToObject(root, "iterations", r->iterations);
  cJSON_AddStringToObject(root, "termination", fit_stop_name(r->stop));
  cJSON_AddStringToObject(root, "termination_message", r->stop_message);
  cJSON_AddNumberToObject(root, "simulations", (double)forward_simulations(run->forward));
  cJSON_AddNumberToObject(root, "model_evaluations", (double)r->model_calls);
  json_number(root, "seconds", r->seconds);
  json_number(root, "dt_s", run->dt);
  cJSON_AddBoolToObject(root, "extrapolated", a->extrapolate);
  cJSON_AddBoolToObject(root, "identifiable", !r->rank_deficient && !r->correlated);
  json_number(root, "reciprocal_condition", r->reciprocal_condition);
  cJSON *not_id = cJSON_AddArrayToObject(root, "not_identifiable");
  for (size_t v = 0; v < r->count; v++) {
    int flagged = !r->estimates[v].identifiable;
    for (size_t u = 0; u < r->count && !flagged; u++)
      if (u != v && fabs(r->correlation[u * r->count + v]) > a->options.correlation_limit) flagged = 1;
    if (flagged) cJSON_AddItemToArray(not_id, cJSON_CreateString(r->estimates[v].name));
  }
  cJSON *w = cJSON_AddArrayToObject(root, "warnings");
  for (size_t i = 0; i < nwarn; i++) cJSON_AddItemToArray(w, cJSON_CreateString(warn[i]));
  cJSON *traces = cJSON_AddArrayToObject(root, "traces");
  for (size_t k = 0; k < a->count; k++) {
    const fit_item *it = &a->items[k];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", it->path);
    cJSON_AddStringToObject(o, "test", mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) cJSON_AddStringToObject(o, "element", mopt_element_name(it->test.element));
    else json_number(o, "speed_m_s", it->test.speed);
    if (!isnan(it->test.drop_height)) json_number(o, "drop_height_m", it->test.drop_height);
    cJSON_AddNumberToObject(o, "samples", (double)it->data.n);
    json_number(o, "rms_N", r->traces[k].rms);
    json_number(o, "r_squared", r->traces[k].r_squared);
    cJSON_AddItemToArray(traces, o);
  }
  if (a->material_out) cJSON_AddStringToObject(root, "material_file", a->material_out);
  char *text = cJSON_PrintUnformatted(root);
  cJSON_Delete(root);
  if (!text) return 1;
  printf("%s\n", text);
  cJSON_free(text);
  for (size_t i = 0; i < nwarn; i++) fprintf(stderr, PROG ": warning: %s\n", warn[i]);
  return 0;
}

/* Value and standard error [SI] of model parameter i: the estimate, or the fixed value (error NAN). */
static void value_of(const fit_run *run, int i, double *value, double *std_error, int *fitted) {
  *value = run->result.values[i];
  *std_error = NAN;
  *fitted = 0;
  for (size_t v = 0; v < run->result.count; v++)
    if (run->result.estimates[v].model_index == i) *std_error = run->result.estimates[v].std_error, *fitted = 1;
}

/* Writes the fitted pad as a materials.yaml file (cases/materials.yaml schema), its origin in comments. */
static int write_material(const fit_args *a, const fit_run *run, char *err) {
  outfile f;
  char why[ERR_SIZE - 64];
  if (outfile_open(&f, a->material_out, why, sizeof why) != 0) return snprintf(err, ERR_SIZE, "%s", why), 1;
  FILE *fp = f.fp;
  time_t now = time(NULL);
  char date[32];
  strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&now));
  fprintf(fp, "# Pad material identified by pfmd-explorer %s fit, %s.\n", PFMD_VERSION, date);
  fprintf(fp, "# Traces (fitted jointly):\n");
  for (size_t k = 0; k < a->count; k++) {
    const fit_item *it = &a->items[k];
    fprintf(fp, "#   %s: %s test", it->path, mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) fprintf(fp, " of the %s", mopt_element_name(it->test.element));
    else fprintf(fp, " at %.6g mm/s", it->test.speed * 1e3);
    if (!isnan(it->test.drop_height)) fprintf(fp, " (drop height %.6g mm)", it->test.drop_height * 1e3);
    fprintf(fp, ", %zu samples, RMS residual %.4g N\n", it->data.n, run->result.traces[k].rms);
  }
  fprintf(fp, "# Scenario: moving mass %g kg, Kelvin-Voigt pad, fixed PFMD; forward model phys_simulate at a\n"
              "# fixed step of %.4g s%s.\n", a->model.link_mass, run->dt,
          a->extrapolate ? " (Richardson-extrapolated from dt and dt/2)" : "");
  fprintf(fp, "# Parameters (fitted +- standard error, or fixed):\n");
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    if (i == FORWARD_PAD_EXPONENT) continue;
    double v, se;
    int fitted;
    value_of(run, i, &v, &se, &fitted);
    const char *unit;
    double fac = shown_factor(i, a->model.pad_law, &unit);
    if (fitted) fprintf(fp, "#   %-14s %.6g +- %.3g %s (fitted)\n", forward_param_name(i), v * fac, se * fac, unit);
    else fprintf(fp, "#   %-14s %.6g %s (fixed)\n", forward_param_name(i), v * fac, unit);
  }
  fprintf(fp, "# RMS residual %.4g N, R^2 %.6f; Ceres: %d iterations, %s.\n", run->result.rms,
          run->result.r_squared, run->result.iterations, fit_stop_name(run->result.stop));
  fprintf(fp, "# The spring and the bumper mass belong to the PFMD, not to the pad: only c_D and d_D are below.\n");
  double cd, cd_se, dd, dd_se;
  int f1, f2;
  value_of(run, FORWARD_PAD_STIFFNESS, &cd, &cd_se, &f1);
  value_of(run, FORWARD_PAD_DAMPING, &dd, &dd_se, &f2);
  fprintf(fp, "materials:\n");
  fprintf(fp, "  - name: %s\n", material_out_name[0] ? material_out_name : "fitted");
  fprintf(fp, "    shore_A: %.6g\n", a->shore_a);
  fprintf(fp, "    shore_tolerance_A: %.6g\n", a->shore_tolerance);
  fprintf(fp, "    pad_law: kelvin-voigt\n");
  fprintf(fp, "    stiffness_N_per_mm: %.6g\n", cd * 1e-3);
  fprintf(fp, "    damping_N_s_per_m: %.6g\n", dd);
  fprintf(fp, "    illustrative: false\n");
  if (outfile_commit(&f, why, sizeof why) != 0) return snprintf(err, ERR_SIZE, "%s", why), 1;
  return 0;
}

static int run_fit(const units_system *sys, int argc, char **argv, fit_args *a, fit_run *run, char *err) {
  int rc = collect(sys, argc, argv, a, err);
  if (rc) return rc;
  if (a->count == 0) return cli_fail(err, "no trace given (run '" PROG " --help')");
  if (!a->any_fitted) return cli_fail(err, "give --fit with the parameters to estimate, e.g. --fit pad_stiffness,pad_damping");
  if ((rc = apply_cases(a, err))) return rc;
  if ((rc = mopt_apply_pad(sys, MOPT_FIT, a->given_pad_stiffness, a->given_pad_damping, &a->model, err))) return rc;
  if ((rc = apply_bounds(sys, a, err))) return rc;
  if (a->model.bumper_mass == 0) a->model.bumper_mass = 0.1;
  if (a->material_out) {
    if (a->model.pad_law != PHYS_PAD_KELVIN_VOIGT)
      return cli_fail(err, "--material-out: materials.yaml holds Kelvin-Voigt pads only; the Hunt-Crossley estimates "
                  "are in the report and --json");
    if (isnan(a->shore_a))
      return cli_fail(err, "--material-out: give --shore-a (the materials schema needs the nominal hardness) or "
                  "--material NAME");
    if (!(a->shore_a >= 0 && a->shore_a <= 100)) return cli_fail(err, "--shore-a: must lie in [0, 100]");
    if (isnan(a->shore_tolerance)) a->shore_tolerance = 0;
  }
  if ((rc = build(a, run, err))) return rc;
  char why[ERR_SIZE - 64] = "";
  fit_status st = fit_solve(run->problem, &run->result, why, sizeof why);
  if (st != FIT_OK) {
    snprintf(err, ERR_SIZE, "%s", why);
    return st == FIT_ERR_INVALID || st == FIT_ERR_MODEL ? 2 : 1;
  }
  if (run->result.stop == FIT_STOP_FAILURE) return snprintf(err, ERR_SIZE, "Ceres failed: %s", run->result.stop_message), 1;
  if (a->material_out && (rc = write_material(a, run, err))) return rc;
  char warn[16][512];
  size_t nwarn = identifiability_warnings(&run->result, &a->options, warn, 16);
  if (a->json) return print_json(a, run, warn, nwarn) ? (snprintf(err, ERR_SIZE, "out of memory"), 1) : 0;
  print_table(a, run, warn, nwarn);
  return 0;
}

int cmd_fit(int argc, char **argv) {
  char err[ERR_SIZE] = "";
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  fit_args *a = calloc(1, sizeof *a);
  fit_run run;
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
  a->shore_a = a->shore_tolerance = NAN;
  a->extrapolate = 1;
  fit_options_default(&a->options);
  a->read = trace_read_options_default();
  material_out_name[0] = '\0';
  int rc = run_fit(sys, argc, argv, a, &run, err);
  if (rc > 0) fprintf(stderr, PROG ": %s\n", err);
  fit_result_free(&run.result);
  fit_free(run.problem);
  forward_free(run.forward);
  for (size_t k = 0; k < a->count; k++) phys_trace_free(&a->items[k].data);
  free(a);
  units_free(sys);
  if (rc == 0 && (fflush(stdout) != 0 || ferror(stdout))) return 1;
  return rc < 0 ? 0 : rc;
}
