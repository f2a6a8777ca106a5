/* explorer/study/fit_forward.c: the physics scenario as fit/'s forward model (see fit_forward.h). */
#include "explorer/study/fit_forward.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "physics/simulate.h"
#include "physics/world.h"

/* One trace's test and its last run. */
typedef struct {
  forward_test test;
  double params[FORWARD_PARAM_COUNT]; /* of the kept run */
  int have_run;
  phys_result result;  /* the run at dt */
  phys_result half;    /* the run at dt / 2 (extrapolation) */
  phys_trace model;    /* what the model answers: the trace at dt, or (4 F(dt/2) - F(dt)) / 3 on dt's steps */
} forward_trace;

struct forward_model {
  phys_model base;
  phys_options options;  /* its approach time moved off the step grid (forward_contact_approach) */
  double approach_time;  /* [s] the approach time as given */
  int extrapolate;
  phys_world *world;
  forward_trace *traces;
  size_t count, capacity;
  long simulations;
};

static const char *const names[FORWARD_PARAM_COUNT] = {"pad_stiffness", "pad_damping", "spring", "bumper_mass",
                                                       "pad_exponent"};
/* A Hunt-Crossley pad's first two, as materials.yaml names them */
static const char *const hc_names[2] = {"force_at_1mm", "damping_factor"};

/* 1 mm [m]: a Hunt-Crossley pad's reference compression */
#define HC_REFERENCE 1e-3

const char *forward_param_name(int i) { return i >= 0 && i < FORWARD_PARAM_COUNT ? names[i] : NULL; }

const char *forward_param_label(int i, phys_pad_law law) {
  if (law == PHYS_PAD_HUNT_CROSSLEY && (i == FORWARD_PAD_STIFFNESS || i == FORWARD_PAD_DAMPING)) return hc_names[i];
  return forward_param_name(i);
}

const char *forward_param_unit(int i, phys_pad_law law) {
  int hc = law == PHYS_PAD_HUNT_CROSSLEY;
  switch (i) {
    case FORWARD_PAD_STIFFNESS: return hc ? "N" : "N/m";
    case FORWARD_PAD_DAMPING: return hc ? "s/m" : "N s/m";
    case FORWARD_SPRING: return "N/m";
    case FORWARD_BUMPER_MASS: return "kg";
    case FORWARD_PAD_EXPONENT: return "1";
    default: return "";
  }
}

int forward_param_index(const char *name) {
  for (int i = 0; name && i < FORWARD_PARAM_COUNT; i++)
    if (strcmp(names[i], name) == 0 || (i < 2 && strcmp(hc_names[i], name) == 0)) return i;
  return -1;
}

double forward_param_get(const phys_model *m, int i) {
  int hc = m->pad_law == PHYS_PAD_HUNT_CROSSLEY;
  switch (i) {
    case FORWARD_PAD_STIFFNESS: return hc ? m->pad_stiffness * pow(HC_REFERENCE, m->pad_exponent) : m->pad_stiffness;
    case FORWARD_PAD_DAMPING: return hc ? m->pad_damping / m->pad_stiffness : m->pad_damping;
    case FORWARD_SPRING: return m->spring_stiffness;
    case FORWARD_BUMPER_MASS: return m->bumper_mass;
    case FORWARD_PAD_EXPONENT: return m->pad_exponent;
    default: return NAN;
  }
}

void forward_params_set(phys_model *m, const double *params) {
  m->pad_exponent = params[FORWARD_PAD_EXPONENT];
  m->spring_stiffness = params[FORWARD_SPRING];
  m->bumper_mass = params[FORWARD_BUMPER_MASS];
  m->pad_stiffness = params[FORWARD_PAD_STIFFNESS];
  m->pad_damping = params[FORWARD_PAD_DAMPING];
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) { /* F1 = c_D (1 mm)^n, alpha = d_D / c_D */
    m->pad_stiffness = params[FORWARD_PAD_STIFFNESS] / pow(HC_REFERENCE, m->pad_exponent);
    m->pad_damping = params[FORWARD_PAD_DAMPING] * m->pad_stiffness;
  }
}

forward_model *forward_create(const phys_model *base, const phys_options *options, int extrapolate, char *msg,
                              size_t size) {
  if (!(options->dt > 0)) {
    if (msg && size) snprintf(msg, size, "the forward model of a fit needs a fixed time step (dt > 0)");
    return NULL;
  }
  forward_model *f = calloc(1, sizeof *f);
  if (!f) {
    if (msg && size) snprintf(msg, size, "out of memory");
    return NULL;
  }
  f->base = *base;
  f->options = *options;
  f->approach_time = options->approach_time;
  f->options.approach_time = forward_contact_approach(options);
  /* A run ends after separation once the load falls below onset_fraction x peak: at 0 that is the first
   * negative load, where the device reads 0 anyway, so where the run ends does not change the model
   * (with 1 % it would: a held 1 % of the peak, jumping by a step's change whenever the end moves). */
  f->options.onset_fraction = 0.0;
  f->options.onset_force = 0.0;
  f->extrapolate = extrapolate != 0;
  f->world = phys_world_create(msg, size);
  if (!f->world) {
    free(f);
    return NULL;
  }
  return f;
}

void forward_free(forward_model *f) {
  if (!f) return;
  for (size_t k = 0; k < f->count; k++) {
    phys_result_free(&f->traces[k].result);
    phys_result_free(&f->traces[k].half);
    phys_trace_free(&f->traces[k].model);
  }
  free(f->traces);
  phys_world_free(f->world);
  free(f);
}

int forward_add_test(forward_model *f, const forward_test *test) {
  if (f->count == f->capacity) {
    size_t cap = f->capacity ? 2 * f->capacity : 4;
    forward_trace *grown = realloc(f->traces, cap * sizeof *grown);
    if (!grown) return -1;
    f->traces = grown;
    f->capacity = cap;
  }
  f->traces[f->count++] = (forward_trace){.test = *test};
  return 0;
}

long forward_simulations(const forward_model *f) { return f->simulations; }

double forward_step(const forward_model *f) { return f->options.dt; }

double forward_choose_step(const forward_model *f, const double *params) {
  phys_options o = f->options;
  o.approach_time = f->approach_time;
  double dt = FORWARD_STEP_MAX;
  for (size_t k = 0; k < f->count; k++) {
    if (f->traces[k].test.kind == FORWARD_COMPRESSION) continue;
    phys_model m;
    forward_scenario(f, k, params, &m);
    dt = fmin(dt, forward_fit_step(&m, &o, f->extrapolate));
  }
  return dt; /* each test's step is the approach time over a whole number, and so is the smallest */
}

void forward_set_step(forward_model *f, double dt) {
  if (!(dt > 0) || dt == f->options.dt) return;
  f->options.dt = dt;
  f->options.approach_time = f->approach_time;
  f->options.approach_time = forward_contact_approach(&f->options);
  for (size_t k = 0; k < f->count; k++) f->traces[k].have_run = 0; /* the kept runs are of the old step */
}

void forward_scenario(const forward_model *f, size_t k, const double *params, phys_model *out) {
  *out = f->base;
  forward_params_set(out, params);
  const forward_test *t = &f->traces[k].test;
  if (t->kind != FORWARD_COMPRESSION) out->speed = t->speed;
  if (t->mass > 0) out->link_mass = t->mass, out->drive_mass = 0;
  out->gravity = t->kind == FORWARD_DROP ? FORWARD_GRAVITY : 0.0;
}

/* Compression [m] of the pad under force F [N] (the inverse of its static law). */
static double pad_compression_at(const phys_model *m, double force) {
  if (!(force > 0)) return 0;
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) return pow(force / m->pad_stiffness, 1.0 / m->pad_exponent);
  return force / m->pad_stiffness;
}

double forward_compression_force(const phys_model *m, forward_element element, double d) {
  if (!(d > 0)) return 0;
  if (element == FORWARD_ELEMENT_SPRING) return m->spring_stiffness * d;
  if (element == FORWARD_ELEMENT_PAD) return phys_pad_force(m, d, 0.0);
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) /* springs in series */
    return d * m->pad_stiffness * m->spring_stiffness / (m->pad_stiffness + m->spring_stiffness);
  /* d = d_pad(F) + F / c_S is increasing in F: bracket and bisect, then polish with Newton */
  double lo = 0, hi = fmin(m->spring_stiffness * d, phys_pad_force(m, d, 0.0));
  for (int i = 0; i < 60; i++) {
    double mid = 0.5 * (lo + hi);
    if (pad_compression_at(m, mid) + mid / m->spring_stiffness > d) hi = mid;
    else lo = mid;
  }
  double F = 0.5 * (lo + hi);
  for (int i = 0; i < 3 && F > 0; i++) {
    double g = pad_compression_at(m, F) + F / m->spring_stiffness - d;
    double dg = pad_compression_at(m, F) / (m->pad_exponent * F) + 1 / m->spring_stiffness;
    F -= g / dg;
  }
  return F;
}

double forward_fit_step(const phys_model *m, const phys_options *o, int extrapolate) {
  double steps = extrapolate ? FORWARD_STEPS_EXTRAPOLATED : FORWARD_STEPS_PLAIN;
  double dt = fmin(FORWARD_STEP_MAX, 2 * M_PI / (phys_model_max_frequency(m) * steps));
  double rate = phys_model_max_damping_rate(m);
  if (rate > 0) dt = fmin(dt, (extrapolate ? 0.25 : 0.05) / rate);
  if (o->approach_time > 0) dt = o->approach_time / ceil(o->approach_time / dt - 1e-9);
  return dt;
}

double forward_contact_approach(const phys_options *o) {
  if (!(o->dt > 0) || !(o->approach_time > 0)) return o->approach_time;
  double steps = round(o->approach_time / o->dt);
  if (fabs(steps * o->dt - o->approach_time) > 1e-9 * o->approach_time) return o->approach_time;
  return o->approach_time - 1e-6 * o->dt;
}

/* The force of run r at its step i as a device reads it (below 0 reads 0). Past its end: the last value
 * when the run hit its time limit (a drop test at rest), else 0 (runs end after separation at the first
 * negative load, so the device reads 0 there). */
static double run_value(const phys_result *r, size_t i) {
  const phys_trace *t = &r->load_cell;
  if (i < t->n) return fmax(0.0, t->force[i]);
  return (r->warnings & PHYS_WARN_TIME_LIMIT) ? fmax(0.0, t->force[t->n - 1]) : 0.0;
}

/* Builds t->model on the steps of the run at dt: that run's forces or, extrapolating, the Richardson
 * extrapolation (4 F(dt/2) - F(dt)) / 3 of a second-order step with the run at dt / 2 (measured: the
 * error falls 4-fold per halving of dt; the first-order 2 F(dt/2) - F(dt) leaves 5 times more), up to the
 * end of the longer run. Returns 0 or -1 when out of memory. */
static int combine(forward_trace *t, double dt, int extrapolate) {
  size_t n = t->result.load_cell.n;
  if (extrapolate && (t->half.load_cell.n + 1) / 2 > n) n = (t->half.load_cell.n + 1) / 2;
  phys_trace_clear(&t->model);
  for (size_t i = 0; i < n; i++) {
    double f = run_value(&t->result, i);
    if (extrapolate) f = fmax(0.0, (4 * run_value(&t->half, 2 * i) - f) / 3);
    if (phys_trace_push(&t->model, (double)i * dt, f) != PHYS_OK) return -1;
  }
  return 0;
}

/* Runs trace k's scenario unless its last run had these parameters. Returns 0 or 1 with msg. */
static int run(forward_model *f, size_t k, const double *params, char *msg, size_t size) {
  forward_trace *t = &f->traces[k];
  if (t->have_run && memcmp(t->params, params, sizeof t->params) == 0) return 0;
  t->have_run = 0;
  phys_model m;
  forward_scenario(f, k, params, &m);
  phys_options o = f->options;
  if (t->test.duration > 0) o.max_duration = t->test.duration;
  for (int pass = 0; pass < 1 + f->extrapolate; pass++) {
    phys_result *r = pass ? &t->half : &t->result;
    if (pass) o.dt *= 0.5;
    f->simulations++;
    char why[256] = "";
    if (phys_simulate(f->world, &m, &o, NULL, r, why, sizeof why) != PHYS_OK) {
      snprintf(msg, size, "simulation: %s", why);
      return 1;
    }
    if (r->warnings & PHYS_WARN_DIVERGED) {
      snprintf(msg, size, "the simulation diverged");
      return 1;
    }
  }
  if (combine(t, f->options.dt, f->extrapolate)) {
    snprintf(msg, size, "out of memory");
    return 1;
  }
  memcpy(t->params, params, sizeof t->params);
  t->have_run = 1;
  return 0;
}

int forward_evaluate(void *user, size_t k, const double *params, size_t n_params, const double *x, size_t n,
                     double *out, char *msg, size_t size) {
  forward_model *f = user;
  if (k >= f->count || n_params != FORWARD_PARAM_COUNT) {
    snprintf(msg, size, "forward model: trace %zu or %zu parameters not set up", k, n_params);
    return 1;
  }
  const forward_test *test = &f->traces[k].test;
  if (test->kind == FORWARD_COMPRESSION) {
    phys_model m;
    forward_scenario(f, k, params, &m);
    char why[256];
    if (phys_model_check(&m, &f->options, why, sizeof why) != PHYS_OK && strncmp(why, "time step", 9) != 0) {
      snprintf(msg, size, "%s", why);
      return 1;
    }
    for (size_t i = 0; i < n; i++) out[i] = forward_compression_force(&m, test->element, x[i]);
    return 0;
  }
  if (run(f, k, params, msg, size)) return 1;
  const phys_trace *trace = &f->traces[k].model;
  for (size_t i = 0; i < n; i++) out[i] = phys_trace_at(trace, x[i]);
  return 0;
}
