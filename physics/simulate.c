/* physics/simulate.c: one impact run — drive logic, load-cell trace, energy balance, end of run. */
#include "physics/simulate.h"

#include <math.h>
#include <stdio.h>

#include "physics/stop_phase.h"

/* Energy bookkeeping of a run (design.md §3: kinetic + elastic + dissipated = energy put in). */
typedef struct {
  double input;        /* [J] initial kinetic energy + work of the drive so far */
  double dissipated;   /* [J] by joint and pad damping, guide friction, the pad's own recovery */
  double error;        /* relative error at the last booked step */
  double worst;        /* max relative error seen (a divergence check) */
  double mass[PHYS_NBODY]; /* [kg] of each body (0 for one the model does not have), fixed for the run */
  int front;           /* the spring's base is a body of its own (phys_model_has_front) */
  double coupling;     /* [N/m] its coupling's stiffness (0 without one) */
} energy_book;

/* Drive logic of the stop mode: trip (the worst phase of the controller's cycle), reaction, braking ramp,
 * hold at rest. */
typedef struct {
  double trip_time;    /* [s] NAN until the stop tripped */
  double last_time;    /* [s] and contact force [N] at the previous step, to interpolate the force between */
  double last_force;
  stop_phase phase;    /* with a controller cycle: the phases whose checks have not yet seen the threshold */
} stop_drive;

const char *phys_warning_name(unsigned bit) {
  switch (bit) {
    case PHYS_WARN_DIVERGED: return "diverged";
    case PHYS_WARN_SATURATED: return "saturated";
    case PHYS_WARN_NO_SEPARATION: return "no_separation";
    case PHYS_WARN_TIME_LIMIT: return "time_limit";
    case PHYS_WARN_NO_CONTACT: return "no_contact";
    case PHYS_WARN_PAD_TABLE: return "pad_beyond_table";
    default: return NULL;
  }
}

void phys_result_free(phys_result *r) {
  if (!r) return;
  phys_trace_free(&r->load_cell);
  phys_trace_free(&r->recorded);
}

static double pad_compression(const phys_state *s) { return s->position[PHYS_LINK] - s->position[PHYS_BUMPER]; }

/* Extension [m] of the front's coupling (or mount): x_front - x_rest, the rest the carrier or the ground. */
static double coupling_extension(const phys_model *m, const phys_state *s) {
  return s->position[PHYS_FRONT] - (m->free_mass > 0 ? s->position[PHYS_CARRIER] : 0.0);
}

/* The run's constants of the book: the bodies' masses and the front's coupling. */
static void book_bodies(const phys_model *m, energy_book *book) {
  double mass[PHYS_NBODY] = {m->drive_mass, m->link_mass, m->bumper_mass, phys_model_carrier_mass(m),
                             phys_model_front_mass(m)};
  for (int i = 0; i < PHYS_NBODY; i++) book->mass[i] = mass[i];
  double damping;
  book->front = phys_model_has_front(m);
  phys_model_front_coupling(m, &book->coupling, &damping);
}

/* Elastic energy [J] of the joint, PFMD spring, front coupling and pad at the positions of s. */
static double elastic_energy(const phys_model *m, const energy_book *book, const phys_state *s) {
  double e = phys_pad_energy(m, pad_compression(s));
  double spring = s->position[PHYS_BUMPER] - s->position[PHYS_FRONT];
  e += 0.5 * m->spring_stiffness * spring * spring;
  if (book->front) {
    double x = coupling_extension(m, s);
    e += 0.5 * book->coupling * x * x;
  }
  if (m->drive_mass > 0) {
    double joint = s->position[PHYS_LINK] - s->position[PHYS_DRIVE];
    e += 0.5 * m->joint_stiffness * joint * joint;
  }
  return e;
}

/* Kinetic energy [J] with each velocity the mean of the half-step velocities around the positions. */
static double kinetic_energy(const energy_book *book, const phys_state *a, const phys_state *b) {
  double e = 0;
  for (int i = 0; i < PHYS_NBODY; i++) {
    double v = 0.5 * (a->velocity[i] + b->velocity[i]);
    e += 0.5 * book->mass[i] * v * v;
  }
  return e;
}

/* Books the step from `pre` to `post`: the energy at pre's positions (Bullet's velocities are the
 * half-step velocities of a symplectic Euler step, so pre's and post's are averaged), then this step's
 * dissipation, computed from the same start-of-step forces Bullet applied. */
static void book_step(const phys_model *m, energy_book *book, const phys_state *pre, const phys_state *post) {
  double total = kinetic_energy(book, pre, post) + elastic_energy(m, book, pre) + book->dissipated;
  book->error = fabs(total - book->input) / book->input;
  if (book->error > book->worst) book->worst = book->error;
  double d = pad_compression(pre);
  if (post->pad_active)
    book->dissipated += post->pad_damping_force * (pad_compression(post) - d);
  else /* not pushing while still compressed: the pad recovers on its own, slower than the impactor leaves */
    book->dissipated += phys_pad_energy(m, d) - phys_pad_energy(m, pad_compression(post));
  if (m->drive_mass > 0) {
    double moved = (post->position[PHYS_LINK] - post->position[PHYS_DRIVE]) -
                   (pre->position[PHYS_LINK] - pre->position[PHYS_DRIVE]);
    book->dissipated += post->joint_damping_force * moved;
  }
  if (book->front)
    book->dissipated += post->coupling_damping_force * (coupling_extension(m, post) - coupling_extension(m, pre));
  book->dissipated -= post->friction_impulse * post->velocity[PHYS_CARRIER];
  book->input += post->drive_impulse * post->velocity[PHYS_DRIVE];
  /* gravity's work on the robot (a drop test): m g dx of drive and link; a rigid robot is its link */
  book->input += m->gravity * (m->drive_mass * (post->position[PHYS_DRIVE] - pre->position[PHYS_DRIVE]) +
                               m->link_mass * (post->position[PHYS_LINK] - pre->position[PHYS_LINK]));
}

/* Distance [m] the stop drive has travelled t seconds after contact: full speed, then from the start of
 * braking tb a constant deceleration to rest. */
static double stop_distance(const phys_model *m, double tb, double t) {
  double v = m->speed, a = m->brake_deceleration;
  if (isnan(tb) || t <= tb) return v * t;
  double braking = fmin(t - tb, v / a);
  return v * tb + v * braking - 0.5 * a * braking * braking;
}

/* The trip in the step (last step, t], the force linear between the two (`force` is the one at t): with a
 * controller cycle the worst phase's (physics/stop_phase.h: when the times at or above the threshold cover
 * the whole cycle), without one (continuous monitoring) where the force first reaches the threshold. */
static void check_trip(const phys_model *m, stop_drive *sd, double t, double force) {
  double a, b;
  if (!stop_phase_above(sd->last_time, sd->last_force, t, force, m->force_threshold, &a, &b)) return;
  sd->trip_time = m->controller_cycle > 0 ? stop_phase_cover(&sd->phase, a, b) : a;
}

/* The stop drive's target velocity for the step [t, t + dt]: the speed ramp's mean over the step, so that
 * an unsaturated drive follows the braking profile exactly at every step. `force` is the contact force at
 * t. */
static double stop_velocity(const phys_model *m, stop_drive *sd, double t, double dt, double force) {
  if (isnan(sd->trip_time)) check_trip(m, sd, t, force);
  sd->last_time = t;
  sd->last_force = force;
  double tb = sd->trip_time + m->reaction_time;
  return (stop_distance(m, tb, t + dt) - stop_distance(m, tb, t)) / dt;
}

/* Time [s] the stop drive comes to rest, NAN before the trip. */
static double stop_rest_time(const phys_model *m, const stop_drive *sd) {
  return sd->trip_time + m->reaction_time + m->speed / m->brake_deceleration;
}

static int state_finite(const phys_state *s) {
  for (int i = 0; i < PHYS_NBODY; i++)
    if (!isfinite(s->position[i]) || !isfinite(s->velocity[i])) return 0;
  return 1;
}

/* What a run tracks between its steps. */
typedef struct {
  energy_book book;
  stop_drive sd;
  double peak;           /* [N] largest load so far */
  double peak_time;      /* [s] world time of that sample */
  double after_peak;     /* [s] a feature stop also waits this long after the peak sample (a device's 2 samples) */
  double separated_at;   /* [s] world time the pad let go, NAN while in contact */
  double apart_long;     /* [s] apart this long after a contact, the bumper will not come back */
  double contact_force;  /* [N] pad force at the last state (the stop drive's trip) */
  int touched;           /* the pad has pushed */
  int bounded;           /* the feature stop's energy bound holds (passive drive, no gravity) */
} run_state;

/* Pushes the samples of the approach, which the world does not step: the robot flies freely at the
 * model's speed until contact (or, with gravity, meets the bumper at that speed), so the load cell reads 0
 * at every step of it. The samples sit on the step grid from t = 0, and contact is at o->approach_time. */
static phys_status push_approach(const phys_options *o, double dt, phys_trace *trace) {
  for (long k = 0; (double)k * dt < o->approach_time * (1 - 1e-12) - 1e-9 * dt; k++)
    if (phys_trace_push(trace, (double)k * dt, 0.0) != PHYS_OK) return PHYS_ERR_NOMEM;
  return phys_trace_push(trace, o->approach_time, 0.0);
}

/* Upper bound [N] on every later load-cell force, from the energy that can still reach the PFMD spring,
 * or INFINITY when there is none. With the drive passive and no gravity the pad only pushes robot and PFMD
 * apart. Without guide friction the momentum is conserved, so the energy of the centre of mass,
 * (M + m_H) V_cm^2 / 2, is fixed and out of reach, and once the two separate (V_rel = V_R - V_P <= 0) they
 * keep doing so, faster: mu V_rel^2 / 2 can never come back either (on a fixed PFMD: M V_R^2 / 2 once the
 * robot moves back). With friction only the robot's own motion is out of reach, once it moves back. All the
 * rest, E_rest, only decreases (dampers and friction dissipate), and the spring's energy c_S s^2 / 2 <=
 * E_rest. The book's worst energy error is added to E_rest, so that the bound holds for the run's numbers. */
static double later_load_bound(const phys_model *m, const run_state *rs, const phys_state *pre,
                               const phys_state *post) {
  const double *mass = rs->book.mass;
  double v[PHYS_NBODY];
  for (int i = 0; i < PHYS_NBODY; i++) v[i] = 0.5 * (pre->velocity[i] + post->velocity[i]);
  double robot = phys_model_robot_mass(m), robot_v = (mass[PHYS_DRIVE] * v[PHYS_DRIVE] + mass[PHYS_LINK] * v[PHYS_LINK]) / robot;
  double pfmd_v = m->free_mass > 0 ? (mass[PHYS_BUMPER] * v[PHYS_BUMPER] + mass[PHYS_CARRIER] * v[PHYS_CARRIER] +
                                      mass[PHYS_FRONT] * v[PHYS_FRONT]) / m->free_mass : 0;
  double e = kinetic_energy(&rs->book, pre, post) + elastic_energy(m, &rs->book, pre) + rs->book.worst * rs->book.input;
  if (!rs->bounded) return INFINITY;
  if (m->free_mass > 0 && m->guide_friction == 0 && m->guide_static_friction == 0) {
    double total = robot + m->free_mass, mu = robot * m->free_mass / total, rel = robot_v - pfmd_v;
    double cm = (robot * robot_v + m->free_mass * pfmd_v) / total;
    e -= 0.5 * total * cm * cm;
    if (rel > 0) return INFINITY;
    e -= 0.5 * mu * rel * rel;
  } else {
    if (robot_v > 0) return INFINITY;
    e -= 0.5 * robot * robot_v * robot_v;
  }
  return sqrt(2 * m->spring_stiffness * fmax(e, 0.0));
}

/* 1 when the run is over after the step from pre to post (load: the load cell at post), with the
 * warnings it ends with. */
static int run_over(const phys_model *m, const phys_options *o, run_state *rs, const phys_state *pre,
                    const phys_state *post, double load, phys_result *r) {
  double d = pad_compression(post);
  if (post->pad_active || d > 0) rs->separated_at = NAN;
  else if (rs->touched && isnan(rs->separated_at)) rs->separated_at = post->time;
  if (!isnan(rs->separated_at) && (load < o->onset_fraction * rs->peak ||
                                   (post->time - rs->separated_at > rs->apart_long && load < 0.5 * rs->peak)))
    return 1;
  if (o->stop == PHYS_STOP_FEATURES_CERTAIN && rs->touched && load < rs->peak &&
      post->time - rs->peak_time >= rs->after_peak && later_load_bound(m, rs, pre, post) < rs->peak)
    return 1;
  if (post->time - stop_rest_time(m, &rs->sd) >= o->settle_time && load < rs->peak) {
    if (d > 0) r->warnings |= PHYS_WARN_NO_SEPARATION;
    return 1;
  }
  if (post->time >= o->max_duration) {
    r->warnings |= PHYS_WARN_TIME_LIMIT | (isnan(rs->separated_at) && rs->touched ? PHYS_WARN_NO_SEPARATION : 0);
    return 1;
  }
  return 0;
}

/* Steps from contact until the impact is over; returns PHYS_OK or an engine error. */
static phys_status run_steps(phys_world *w, const phys_model *m, const phys_options *o, double after_peak,
                             phys_result *r, char *msg, size_t size) {
  run_state rs = {
      .book = {.input = 0.5 * phys_model_robot_mass(m) * m->speed * m->speed},
      .sd = {.trip_time = NAN, .last_time = o->approach_time},
      .after_peak = after_peak,
      .separated_at = NAN,
      /* A light bumper can leave the pad and come back; apart for a whole bumper-on-spring period, it won't. */
      .apart_long = 2 * M_PI * sqrt(m->bumper_mass / m->spring_stiffness),
      .bounded = m->drive == PHYS_DRIVE_PASSIVE && m->gravity == 0,
  };
  if (m->controller_cycle > 0) stop_phase_init(&rs.sd.phase, m->controller_cycle, o->approach_time);
  book_bodies(m, &rs.book);
  phys_state pre, post;
  phys_world_state(w, &pre);
  if (push_approach(o, r->dt, &r->load_cell) != PHYS_OK) return PHYS_ERR_NOMEM;
  for (;;) {
    if (m->drive == PHYS_DRIVE_STOP)
      phys_world_set_drive_velocity(w, stop_velocity(m, &rs.sd, pre.time, r->dt, rs.contact_force));
    phys_status st = phys_world_step(w, &post, msg, size);
    if (st != PHYS_OK) return st;
    r->steps++;
    if (!state_finite(&post)) { r->warnings |= PHYS_WARN_DIVERGED; break; }
    book_step(m, &rs.book, &pre, &post);
    double load = m->spring_stiffness * (post.position[PHYS_BUMPER] - post.position[PHYS_FRONT]);
    if (phys_trace_push(&r->load_cell, post.time, load) != PHYS_OK) return PHYS_ERR_NOMEM;
    double d = pad_compression(&post);
    rs.contact_force = post.pad_force;
    if (d > r->max_pad_compression) r->max_pad_compression = d;
    if (load > rs.peak) rs.peak = load, rs.peak_time = post.time;
    if (post.pad_active) rs.touched = 1;
    if (rs.book.worst > 0.5) { r->warnings |= PHYS_WARN_DIVERGED; break; }
    if (run_over(m, o, &rs, &pre, &post, load, r)) break;
    pre = post;
  }
  r->energy_error = rs.book.error;
  r->end_time = post.time;
  r->trip_time = rs.sd.trip_time;
  if (r->max_pad_compression > phys_pad_table_end(m)) r->warnings |= PHYS_WARN_PAD_TABLE;
  return PHYS_OK;
}

/* Features of the step trace, and the device recording with its features. */
static phys_status analyse(const phys_options *o, const phys_device *dev, phys_result *r) {
  char why[128];
  if (phys_trace_analyse(&r->load_cell, o, &r->features, why, sizeof why) != PHYS_OK)
    r->warnings |= PHYS_WARN_NO_CONTACT;
  r->recorded_features = (phys_trace_features){NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
  if (!dev) return PHYS_OK;
  int saturated = 0;
  phys_status st = phys_device_record(dev, &r->load_cell, &r->recorded, &saturated);
  if (st != PHYS_OK) return st;
  if (saturated) r->warnings |= PHYS_WARN_SATURATED;
  phys_trace_analyse(&r->recorded, o, &r->recorded_features, why, sizeof why);
  /* A clipped top is flat: the peak parabola must not report more than the device can read. */
  if (r->recorded_features.peak_force > dev->range_max) r->recorded_features.peak_force = dev->range_max;
  return PHYS_OK;
}

phys_status phys_simulate(phys_world *w, const phys_model *m, const phys_options *o, const phys_device *dev,
                          phys_result *r, char *msg, size_t size) {
  phys_status st = phys_model_check(m, o, msg, size);
  if (st == PHYS_OK && dev) st = phys_device_check(dev, msg, size);
  if (st != PHYS_OK) return st;
  phys_trace_clear(&r->load_cell);
  phys_trace_clear(&r->recorded);
  r->dt = phys_model_step(m, o);
  r->steps = 0;
  r->warnings = 0;
  r->max_pad_compression = 0;
  r->energy_error = NAN;
  r->trip_time = NAN;
  /* the world starts at contact: the approach is free flight, its samples are pushed without stepping */
  st = phys_world_setup(w, m, r->dt, 0.0, o->approach_time, o->solver_iterations, msg, size);
  if (st == PHYS_OK) st = run_steps(w, m, o, dev ? 2.0 / dev->sample_rate : 0.0, r, msg, size);
  if (st == PHYS_OK) st = analyse(o, dev, r);
  return st;
}
