/* explorer/commands/cmd_synth.c: `pfmd-explorer synth`, a synthetic drop-, impact- or compression-test trace with
 * known parameters, so that users can rehearse a fit and tests have data with a known truth.
 *
 *   pfmd-explorer synth --out FILE.csv (--speed V | --drop-height H | --drop-speed V | --compression E)
 *                       [--robot-mass M] [pad, spring, bumper options] [--device NAME] [--noise F|P%] ...
 *
 * Impact and drop tests run the physics scenario (phys_simulate) at a fine fixed step and record it as
 * the device would (sampling rate, range, noise: physics/device.h); the file is time_s,force_N
 * (explorer/io/trace_csv.h). A compression test writes displacement_m,force_N of the static force law.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <cjson/cJSON.h>

#include "explorer/cli/cli.h"
#include "explorer/study/cases.h"
#include "explorer/commands/commands.h"
#include "explorer/commands/model_options.h"
#include "explorer/study/fit_forward.h"
#include "explorer/io/outfile.h"
#include "explorer/io/trace_csv.h"
#include "explorer/cli/units.h"
#include "physics/device.h"
#include "physics/simulate.h"

#define PROG "pfmd-explorer synth"

/* The options of synth besides those it shares with fit (model_options.h). */
enum { OPT_OUT = 256, OPT_DEVICE, OPT_SAMPLE_RATE, OPT_RANGE, OPT_NOISE, OPT_SEED, OPT_DT, OPT_DURATION,
       OPT_TIME_SHIFT, OPT_MAX_DISP, OPT_POINTS, OPT_CASES, OPT_JSON, OPT_LEAD_IN, OPT_BASELINE_OFFSET,
       OPT_BASELINE_DRIFT, OPT_TAIL, OPT_HELP };

static const struct option own_options[] = {
    {"out", required_argument, NULL, OPT_OUT},
    {"device", required_argument, NULL, OPT_DEVICE},
    {"sample-rate", required_argument, NULL, OPT_SAMPLE_RATE},
    {"range", required_argument, NULL, OPT_RANGE},
    {"noise", required_argument, NULL, OPT_NOISE},
    {"seed", required_argument, NULL, OPT_SEED},
    {"dt", required_argument, NULL, OPT_DT},
    {"duration", required_argument, NULL, OPT_DURATION},
    {"time-shift", required_argument, NULL, OPT_TIME_SHIFT},
    {"max-displacement", required_argument, NULL, OPT_MAX_DISP},
    {"points", required_argument, NULL, OPT_POINTS},
    {"cases", required_argument, NULL, OPT_CASES},
    {"json", no_argument, NULL, OPT_JSON},
    {"lead-in", required_argument, NULL, OPT_LEAD_IN},
    {"baseline-offset", required_argument, NULL, OPT_BASELINE_OFFSET},
    {"baseline-drift", required_argument, NULL, OPT_BASELINE_DRIFT},
    {"tail", required_argument, NULL, OPT_TAIL},
    {"help", no_argument, NULL, OPT_HELP},
    {NULL, 0, NULL, 0},
};

/* The command line, interpreted. */
typedef struct {
  const char *out;
  mopt_test test;          /* kind, speed [m/s] at contact, drop height, element */
  int kind_given;
  phys_model model;
  phys_device device;
  const char *device_name;
  char device_label[64];
  double noise;            /* [N], or NAN when given in percent */
  double noise_percent;    /* of the peak force; NAN unless given */
  double dt;               /* [s]; 0 = automatic (fine) */
  double duration;         /* [s]; 0 = automatic */
  double time_shift;       /* [s] added to every written time */
  double lead_in;          /* [s] recorded before the contact (the run's approach time); 0: the default 1 ms */
  double baseline_offset;  /* [N] added to every written force (a load cell's zero error) */
  double baseline_drift;   /* [N/s] added times the time since the first sample (its drift) */
  double tail;             /* [s] impact tests: recorded after the run's end (separated: 0 N and noise) */
  double max_displacement; /* [m] compression tests */
  long points;
  const char *cases_dir;
  int json;
  const char *given_pad_stiffness, *given_pad_damping;
} synth_args;



static void print_help(void) {
  printf(
      "Usage: " PROG " --out FILE.csv (--speed V | --drop-height H | --drop-speed V | --compression ELEMENT)\n"
      "       [options]\n"
      "Writes a synthetic test trace with known parameters: an impact (horizontal, at --speed) or a drop\n"
      "test (vertical, gravity acting throughout) on a fixed PFMD, recorded as a device records it, or a\n"
      "quasi-static compression test. Rehearse a fit with it: 'pfmd-explorer fit FILE.csv --speed V ...'.\n\n"
      "Test:\n"
      "  --speed V               impact test at V [mm/s]\n"
      "  --drop-height H         drop test from H [mm]: arrives at sqrt(2 g H), g = 9.80665 m/s^2\n"
      "  --drop-speed V          drop test arriving at V [mm/s]\n"
      "  --compression ELEMENT   compression test of pad, spring or stack (pad on spring in series)\n"
      "  --max-displacement D    compression: largest displacement [mm] (default 5 mm)\n"
      "  --points N              compression: number of points (default 200)\n"
      "Scenario (defaults: those of 'pfmd-explorer simulate'):\n"
      "  --robot-mass M          moving mass: robot apparent mass or drop impactor [kg] (--impactor-mass)\n"
      "  --pad-model LAW         kelvin-voigt (default) or hunt-crossley\n"
      "  --pad-stiffness C       c_D [N/mm]; hunt-crossley: bare N/m^n\n"
      "  --pad-damping D         d_D [N s/m]; hunt-crossley: bare N s/m^(n+1)\n"
      "  --pad-exponent N        n of hunt-crossley, in [1, 3]\n"
      "  --spring C              c_S [N/mm]\n"
      "  --bumper-mass M         m_B [kg]\n"
      "Recording:\n"
      "  --device NAME           a device of cases/devices.yaml (KOLROBOT, PRMS): rate, range, bumper mass\n"
      "  --sample-rate R         [Hz] (default 10000, or the device's)\n"
      "  --range F               measuring range [N]: readings above are clipped (default: the device's)\n"
      "  --noise F               Gaussian noise: a force [N] or a percentage of the peak force ('1%%')\n"
      "  --seed N                seed of the noise (default 1)\n"
      "  --time-shift T          added to every written time [s] (the model's contact is at 1 ms)\n"
      "  --lead-in T             record T [s] before the contact (default 1 ms; measured traces have ~10 ms)\n"
      "  --baseline-offset F     add F [N] to every force (a load cell's zero error)\n"
      "  --baseline-drift R      add R [N/s] times the time since the first sample (its drift)\n"
      "  --tail T                impact: record T [s] more after the robot separated (0 N and noise)\n"
      "Run:\n"
      "  --dt STEP               simulation step [s] (default: a fine fixed step, 500 per fastest period)\n"
      "  --duration T            longest run [s] (default 2 s impact, 0.3 s drop: it comes to rest)\n"
      "  --cases DIR             the cases/ folder (default: $PFMD_CASES, else the installed cases)\n"
      "  --out FILE.csv          where to write the trace (required)\n"
      "  --json                  print a summary as JSON\n"
      "  --help                  show this text\n"
      "Each option is given once; '--' ends the options.\n"
      "Exit status: 0 success, 1 runtime failure, 2 bad option or value.\n");
}

/* An option synth shares with fit: the test, or a value of the PFMD. Returns 0 or 2. */
static int apply_shared(const units_system *sys, mopt_id id, const char *arg, synth_args *a, char *err) {
  if (mopt_is_test(id)) {
    if (a->kind_given) return cli_fail(err, "give one of --speed, --drop-height, --drop-speed and --compression");
    a->kind_given = 1;
    return mopt_parse_test(sys, id, arg, MOPT_SYNTH, &a->test, err);
  }
  if (id == MOPT_PAD_STIFFNESS) a->given_pad_stiffness = arg; /* read once the pad law is known */
  else if (id == MOPT_PAD_DAMPING) a->given_pad_damping = arg;
  else if (mopt_parse(sys, id, arg, MOPT_SYNTH, &a->model, err)) return 2;
  else if (id == MOPT_PAD_EXPONENT && !(a->model.pad_exponent >= 1 && a->model.pad_exponent <= 3))
    return cli_fail(err, "--pad-exponent: must lie in [1, 3], not '%s'", arg);
  return 0;
}

static int parse_noise(const units_system *sys, const char *text, synth_args *a, char *err) {
  size_t n = strlen(text);
  if (n > 1 && text[n - 1] == '%') {
    char *end;
    double x = strtod(text, &end);
    if (end != text + n - 1 || !(x >= 0 && x <= 100))
      return cli_fail(err, "--noise: expected a force such as 0.5N or a percentage such as 1%%, not '%s'", text);
    a->noise_percent = x;
    return 0;
  }
  return cli_quantity(sys, "noise", text, "N", "N", 1, &a->noise, err);
}

/* A quantity of either sign (a baseline) in `unit` into *out. Returns 0 or 2. */
static int signed_quantity(const units_system *sys, const char *option, const char *text, const char *unit, double *out,
                           char *err) {
  char why[256];
  if (units_parse(sys, text, unit, unit, out, why, sizeof why) != UNITS_OK) return cli_fail(err, "--%s: %s", option, why);
  if (!isfinite(*out)) return cli_fail(err, "--%s: must be finite, not '%s'", option, text);
  return 0;
}

/* One argument (mopt_apply_fn) into *args (synth_args); returns 0, 2 (bad usage) or -1 (help printed).
 * Model values that depend on the pad law are kept as text and read afterwards. */
static int apply_option(const units_system *sys, void *args, int code, const char *arg, char *err) {
  synth_args *a = args;
  if (mopt_of_code(code) >= 0) return apply_shared(sys, (mopt_id)mopt_of_code(code), arg, a, err);
  switch (code) {
    case 1: return cli_fail(err, "unexpected argument '%s' (the output file goes with --out)", arg);
    case OPT_OUT: a->out = arg; return 0;
    case OPT_DEVICE: a->device_name = arg; return 0;
    case OPT_SAMPLE_RATE: return cli_quantity(sys, "sample-rate", arg, "Hz", "Hz", 0, &a->device.sample_rate, err);
    case OPT_RANGE: return cli_quantity(sys, "range", arg, "N", "N", 0, &a->device.range_max, err);
    case OPT_NOISE: return parse_noise(sys, arg, a, err);
    case OPT_SEED: {
      char *end;
      unsigned long s = strtoul(arg, &end, 10);
      if (end == arg || *end != '\0') return cli_fail(err, "--seed: expected a whole number, not '%s'", arg);
      a->device.seed = s;
      return 0;
    }
    case OPT_DT: return cli_quantity(sys, "dt", arg, "s", "s", 0, &a->dt, err);
    case OPT_DURATION: return cli_quantity(sys, "duration", arg, "s", "s", 0, &a->duration, err);
    case OPT_TIME_SHIFT: {
      char why[256];
      if (units_parse(sys, arg, "s", "s", &a->time_shift, why, sizeof why) != UNITS_OK)
        return cli_fail(err, "--time-shift: %s", why);
      return 0;
    }
    case OPT_LEAD_IN: return cli_quantity(sys, "lead-in", arg, "s", "s", 0, &a->lead_in, err);
    case OPT_BASELINE_OFFSET: return signed_quantity(sys, "baseline-offset", arg, "N", &a->baseline_offset, err);
    case OPT_BASELINE_DRIFT: return signed_quantity(sys, "baseline-drift", arg, "N/s", &a->baseline_drift, err);
    case OPT_TAIL: return cli_quantity(sys, "tail", arg, "s", "s", 1, &a->tail, err);
    case OPT_MAX_DISP: return cli_quantity(sys, "max-displacement", arg, "m", "mm", 0, &a->max_displacement, err);
    case OPT_POINTS: {
      char *end;
      long n = strtol(arg, &end, 10);
      if (end == arg || *end != '\0' || n < 2 || n > 10000000)
        return cli_fail(err, "--points: expected a whole number from 2 to 1e7, not '%s'", arg);
      a->points = n;
      return 0;
    }
    case OPT_CASES: a->cases_dir = arg; return 0;
    case OPT_JSON: a->json = 1; return 0;
    case OPT_HELP: print_help(); return -1;
    default: return cli_fail(err, "unknown option '%s' (run '" PROG " --help')", arg ? arg : "?");
  }
}

/* --device: its rate, range and bumper mass (explicit options given after override). */
static int apply_device(synth_args *a, const phys_device *given, double bumper_given, char *err) {
  if (!a->device_name) return 0;
  cases_set set = {0};
  char why[CLI_ERR_SIZE - 64];
  if (cases_load_all(cases_dir(a->cases_dir), &set, why, sizeof why) != CASES_OK)
    return err_set(err, CLI_ERR_SIZE, 1, "cases: %s", why);
  const cases_device *d = cases_find_device(&set, a->device_name);
  int rc = 0;
  if (!d) {
    rc = cli_fail(err, "--device: no device '%s' in %s (try KOLROBOT or PRMS)", a->device_name, set.devices_path);
  } else {
    snprintf(a->device_label, sizeof a->device_label, "%s", d->name);
    a->device_name = a->device_label;
    if (given->sample_rate == 0) a->device.sample_rate = d->sample_rate;
    if (given->range_max == 0) a->device.range_max = d->range_max;
    if (bumper_given == 0) a->model.bumper_mass = d->bumper_mass;
  }
  cases_free(&set);
  return rc;
}

/* One standard normal deviate (Box-Muller) from erand48. */
static double gaussian(unsigned short state[3]) {
  double u1 = erand48(state), u2 = erand48(state);
  if (u1 < 1e-300) u1 = 1e-300;
  return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

/* Writes a compression test: displacement_m,force_N. Returns 0, 1 (file) or 2 (values). */
static int write_compression(const synth_args *a, double *peak, size_t *count, char *err) {
  double dmax = a->max_displacement > 0 ? a->max_displacement : 5e-3;
  long n = a->points > 0 ? a->points : 200;
  unsigned short state[3] = {0x330E, (unsigned short)(a->device.seed & 0xFFFF),
                             (unsigned short)((a->device.seed >> 16) & 0xFFFF)};
  *peak = forward_compression_force(&a->model, a->test.element, dmax);
  double noise = isnan(a->noise_percent) ? a->noise : 0.01 * a->noise_percent * *peak;
  outfile f;
  char why[CLI_ERR_SIZE - 64];
  if (outfile_open(&f, a->out, why, sizeof why) != 0) return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  fprintf(f.fp, "displacement_m,force_N\n");
  for (long i = 0; i < n; i++) {
    double d = dmax * (double)(i + 1) / (double)n;
    double force = forward_compression_force(&a->model, a->test.element, d);
    if (noise > 0) force += noise * gaussian(state);
    fprintf(f.fp, "%.17g,%.17g\n", d, force);
  }
  if (outfile_commit(&f, why, sizeof why) != 0) return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  *count = (size_t)n;
  return 0;
}

/* Appends a->tail seconds of a separated load cell (0 N with the baseline and the device's noise, its own
 * seed, read as the device reads: below 0 as 0) to *trace at the device's rate. Returns 0 or -1 when out
 * of memory. */
static int record_tail(const synth_args *a, const phys_device *dev, phys_trace *trace) {
  unsigned short state[3] = {0x1234, (unsigned short)(dev->seed & 0xFFFF), (unsigned short)((dev->seed >> 16) ^ 0x5A5A)};
  double step = 1.0 / dev->sample_rate, last = trace->n ? trace->time[trace->n - 1] : 0;
  size_t count = (size_t)ceil(a->tail / step);
  for (size_t i = 1; i <= count; i++) {
    double t = last + (double)i * step, noise = dev->noise_std > 0 ? dev->noise_std * gaussian(state) : 0;
    double f = a->baseline_offset + a->baseline_drift * (t - trace->time[0]) + noise;
    if (phys_trace_push(trace, t, fmin(fmax(f, 0.0), dev->range_max)) != PHYS_OK) return -1;
  }
  return 0;
}

/* Runs and records an impact or drop test and writes it. Returns 0, 1 or 2. */
static int write_impact(synth_args *a, phys_result *r, char *err) {
  phys_options o;
  phys_options_default(&o);
  phys_model *m = &a->model;
  m->speed = a->test.speed;
  m->gravity = a->test.kind == FORWARD_DROP ? FORWARD_GRAVITY : 0.0;
  if (a->lead_in > 0) o.approach_time = a->lead_in;
  o.dt = a->dt > 0 ? a->dt : forward_fit_step(m, &o, 0) / 10;
  if (a->dt == 0) o.dt = o.approach_time / ceil(o.approach_time / o.dt - 1e-9);
  o.approach_time = forward_contact_approach(&o);
  /* run to the first negative load, as fit's forward model does: a run stopped at 1 % of the peak would
   * leave a step to the --tail's 0 N that no model has */
  o.onset_fraction = o.onset_force = 0;
  o.max_duration = a->duration > 0 ? a->duration : a->test.kind == FORWARD_DROP ? 0.3 : 2.0;
  char why[CLI_ERR_SIZE - 64] = "";
  if (phys_model_check(m, &o, why, sizeof why) != PHYS_OK) return cli_fail(err, "%s", why);
  phys_device dev = a->device;
  dev.noise_std = 0;
  phys_world *w = phys_world_create(why, sizeof why);
  if (!w) return err_set(err, CLI_ERR_SIZE, 1, "cannot create the physics world: %s", why);
  phys_status st = phys_simulate(w, m, &o, &dev, r, why, sizeof why);
  int baseline = a->baseline_offset != 0 || a->baseline_drift != 0;
  for (size_t i = 0; st == PHYS_OK && baseline && i < r->load_cell.n; i++) /* the load cell's, before the device */
    r->load_cell.force[i] += a->baseline_offset + a->baseline_drift * (r->load_cell.time[i] - r->load_cell.time[0]);
  if (st == PHYS_OK && (!isnan(a->noise_percent) || a->noise > 0 || baseline)) {
    /* the noise level may depend on the peak: record again with it */
    dev.noise_std = isnan(a->noise_percent) ? a->noise : 0.01 * a->noise_percent * r->features.peak_force;
    int saturated = 0;
    st = phys_device_record(&dev, &r->load_cell, &r->recorded, &saturated);
    if (saturated) r->warnings |= PHYS_WARN_SATURATED;
  }
  phys_world_free(w);
  if (st != PHYS_OK) return err_set(err, CLI_ERR_SIZE, st == PHYS_ERR_INVALID ? 2 : 1, "simulation failed: %s", why);
  if (a->tail > 0 && a->test.kind == FORWARD_IMPACT && record_tail(a, &dev, &r->recorded))
    return err_set(err, CLI_ERR_SIZE, 1, "out of memory");
  for (size_t i = 0; i < r->recorded.n; i++) r->recorded.time[i] += a->time_shift;
  if (explorer_write_trace_csv(a->out, &r->recorded, err, CLI_ERR_SIZE) != 0) return 1;
  a->dt = o.dt;
  return 0;
}

static void print_summary(const synth_args *a, const phys_result *r, double peak, size_t count) {
  const phys_model *m = &a->model;
  if (a->json) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", a->out);
    cJSON_AddStringToObject(o, "test", mopt_test_name(a->test.kind));
    if (a->test.kind != FORWARD_COMPRESSION) cJSON_AddNumberToObject(o, "speed_m_s", a->test.speed);
    cJSON_AddNumberToObject(o, "samples", (double)count);
    cJSON_AddNumberToObject(o, "peak_force_N", peak);
    cJSON_AddNumberToObject(o, "pad_stiffness", m->pad_stiffness);
    cJSON_AddNumberToObject(o, "pad_damping", m->pad_damping);
    cJSON_AddNumberToObject(o, "spring", m->spring_stiffness);
    cJSON_AddNumberToObject(o, "bumper_mass", m->bumper_mass);
    if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) cJSON_AddNumberToObject(o, "pad_exponent", m->pad_exponent);
    if (a->test.kind != FORWARD_COMPRESSION) cJSON_AddNumberToObject(o, "dt_s", a->dt);
    cJSON *warnings = cJSON_AddArrayToObject(o, "warnings");
    for (unsigned i = 0; r && i < PHYS_WARN_COUNT; i++)
      if (r->warnings & (1u << i)) cJSON_AddItemToArray(warnings, cJSON_CreateString(phys_warning_name(1u << i)));
    char *text = cJSON_PrintUnformatted(o);
    if (text) printf("%s\n", text);
    cJSON_free(text);
    cJSON_Delete(o);
    return;
  }
  printf("%s test written to %s: %zu samples, peak %.6g N\n", mopt_test_name(a->test.kind), a->out, count, peak);
  if (a->test.kind != FORWARD_COMPRESSION)
    printf("  speed at contact %.6g mm/s%s, moving mass %g kg, step %.3g s\n", a->test.speed * 1e3,
           a->test.kind == FORWARD_DROP ? " (gravity on)" : "", m->link_mass, a->dt);
  printf("  pad %s c_D %.6g %s, d_D %.6g %s", m->pad_law == PHYS_PAD_HUNT_CROSSLEY ? "hunt-crossley" : "kelvin-voigt",
         m->pad_law == PHYS_PAD_HUNT_CROSSLEY ? m->pad_stiffness : m->pad_stiffness * 1e-3,
         m->pad_law == PHYS_PAD_HUNT_CROSSLEY ? "N/m^n" : "N/mm", m->pad_damping,
         m->pad_law == PHYS_PAD_HUNT_CROSSLEY ? "N s/m^(n+1)" : "N s/m");
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) printf(", n %g", m->pad_exponent);
  printf("; spring %.6g N/mm; bumper %g kg\n", m->spring_stiffness * 1e-3, m->bumper_mass);
  /* a drop test at rest hits the time limit and never separates: that is expected, not a warning */
  unsigned expected = a->test.kind == FORWARD_DROP ? (PHYS_WARN_TIME_LIMIT | PHYS_WARN_NO_SEPARATION) : 0;
  for (unsigned i = 0; r && i < PHYS_WARN_COUNT; i++)
    if ((r->warnings & ~expected) & (1u << i)) fprintf(stderr, PROG ": warning: %s\n", phys_warning_name(1u << i));
}

static int run(const units_system *sys, int argc, char **argv, synth_args *a, char *err) {
  phys_device given = {0};
  int rc = mopt_bench_collect(sys, argc, argv, own_options, PROG, NULL, apply_option, a, err);
  if (rc) return rc;
  given = a->device;
  if (!a->out || !a->out[0]) return cli_fail(err, "give --out FILE.csv");
  if (!a->kind_given) return cli_fail(err, "give the test: --speed, --drop-height, --drop-speed or --compression");
  if ((rc = mopt_apply_pad(sys, MOPT_SYNTH, a->given_pad_stiffness, a->given_pad_damping, &a->model, err)))
    return rc;
  double bumper_given = a->model.bumper_mass;
  if ((rc = apply_device(a, &given, bumper_given == 0 ? 0 : bumper_given, err))) return rc;
  if (a->device.sample_rate == 0) a->device.sample_rate = 10e3;
  if (a->device.range_max == 0) a->device.range_max = 1e9;
  if (a->model.bumper_mass == 0) a->model.bumper_mass = 0.1;
  phys_result r = {0};
  double peak = 0;
  size_t count = 0;
  if (a->test.kind == FORWARD_COMPRESSION) {
    rc = write_compression(a, &peak, &count, err);
  } else {
    rc = write_impact(a, &r, err);
    count = r.recorded.n;
    for (size_t i = 0; i < r.recorded.n; i++) peak = fmax(peak, r.recorded.force[i]);
  }
  if (!rc) print_summary(a, a->test.kind == FORWARD_COMPRESSION ? NULL : &r, peak, count);
  phys_result_free(&r);
  return rc;
}

int cmd_synth(int argc, char **argv) {
  char err[CLI_ERR_SIZE] = "";
  units_system *sys = units_create(err, sizeof err);
  if (!sys) {
    fprintf(stderr, PROG ": %s\n", err);
    return 1;
  }
  synth_args a;
  memset(&a, 0, sizeof a);
  phys_model_default(&a.model);
  a.model.bumper_mass = 0; /* 0 until given or taken from the device; then the physics default */
  phys_device_default(&a.device);
  a.device.sample_rate = 0;
  a.device.range_max = 0;
  a.test = mopt_test_default();
  a.noise_percent = NAN;
  int rc = run(sys, argc, argv, &a, err);
  if (rc > 0) fprintf(stderr, PROG ": %s\n", err);
  units_free(sys);
  if (rc == 0 && (fflush(stdout) != 0 || ferror(stdout))) return 1;
  return rc < 0 ? 0 : rc;
}
