/* physics/model.c: defaults, validation and closed-form helpers of the impact model. */
#include "physics/model.h"

#include "base/error.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

/* Fewest steps per period of the fastest mode an explicit step may take and still resolve it. */
#define PHYS_MIN_STEPS_PER_PERIOD 6.0

void phys_model_default(phys_model *m) {
  *m = (phys_model){
      .drive_mass = 0.0,
      .link_mass = 10.0,
      .joint_stiffness = 0.0,
      .joint_damping = 0.0,
      .speed = 0.3,
      .drive = PHYS_DRIVE_PASSIVE,
      .force_threshold = 100.0,
      .reaction_time = 0.01,
      .brake_deceleration = 10.0,
      .pad_law = PHYS_PAD_KELVIN_VOIGT,
      .pad_stiffness = 100e3, /* illustrative: no public source gives c_D (design.md §5) */
      .pad_damping = 50.0,    /* illustrative */
      .pad_exponent = 1.5,
      .bumper_mass = 0.1,
      .spring_stiffness = 25e3,
      .free_mass = 0.0,
      .guide_friction = 0.0,
      .gravity = 0.0,
  };
}

void phys_options_default(phys_options *o) {
  *o = (phys_options){
      .dt = 0.0,
      .steps_per_period = 10.0,
      .dt_max = 5e-4,
      .damping_fraction = 0.25,
      .approach_time = 1e-3,
      .max_duration = 2.0,
      .settle_time = 0.05,
      .onset_fraction = 0.01,
      .onset_force = 0.0,
      .solver_iterations = 10,
  };
}

/* 1 when x is finite and inside [lo, hi] (hi may be INFINITY), with lo excluded when open_lo. */
static int in_range(double x, double lo, double hi, int open_lo) {
  return isfinite(x) && (open_lo ? x > lo : x >= lo) && x <= hi;
}

#define REQUIRE(cond, ...)                       \
  do {                                           \
    if (!(cond)) return err_set(msg, size, PHYS_ERR_INVALID, __VA_ARGS__); \
  } while (0)

static phys_status check_model(const phys_model *m, char *msg, size_t size) {
  REQUIRE(in_range(m->link_mass, 0, INFINITY, 1), "link mass must be a positive number of kg (got %g)",
          m->link_mass);
  REQUIRE(in_range(m->drive_mass, 0, INFINITY, 0), "drive mass must be 0 (rigid robot) or positive (got %g kg)",
          m->drive_mass);
  if (m->drive_mass > 0)
    REQUIRE(in_range(m->joint_stiffness, 0, INFINITY, 1),
            "joint stiffness must be positive when a drive mass is given (got %g N/m)", m->joint_stiffness);
  REQUIRE(in_range(m->joint_damping, 0, INFINITY, 0), "joint damping must be >= 0 (got %g N s/m)",
          m->joint_damping);
  REQUIRE(in_range(m->speed, 0, 100, 1), "speed must be positive and below 100 m/s (got %g m/s)", m->speed);
  REQUIRE(m->pad_law == PHYS_PAD_KELVIN_VOIGT || m->pad_law == PHYS_PAD_HUNT_CROSSLEY, "unknown pad law");
  REQUIRE(in_range(m->pad_stiffness, 0, INFINITY, 1), "pad stiffness must be positive (got %g)", m->pad_stiffness);
  REQUIRE(in_range(m->pad_damping, 0, INFINITY, 0), "pad damping must be >= 0 (got %g)", m->pad_damping);
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY)
    REQUIRE(in_range(m->pad_exponent, 1, 3, 0), "Hunt-Crossley exponent must lie in [1, 3] (got %g)",
            m->pad_exponent);
  REQUIRE(in_range(m->bumper_mass, 0, INFINITY, 1), "bumper mass must be positive (got %g kg)", m->bumper_mass);
  REQUIRE(in_range(m->spring_stiffness, 0, INFINITY, 1), "spring stiffness must be positive (got %g N/m)",
          m->spring_stiffness);
  REQUIRE(m->free_mass == 0 || in_range(m->free_mass, m->bumper_mass, INFINITY, 1),
          "free mass must exceed the bumper mass %g kg, or be 0 for a fixed PFMD (got %g kg)", m->bumper_mass,
          m->free_mass);
  REQUIRE(in_range(m->guide_friction, 0, INFINITY, 0), "guide friction must be >= 0 (got %g N)", m->guide_friction);
  REQUIRE(in_range(m->gravity, 0, 1000, 0), "gravity must lie in [0, 1000] m/s^2 (got %g)", m->gravity);
  REQUIRE(m->drive == PHYS_DRIVE_PASSIVE || m->drive == PHYS_DRIVE_STOP, "unknown drive mode");
  if (m->drive == PHYS_DRIVE_STOP) {
    REQUIRE(in_range(m->force_threshold, 0, INFINITY, 1), "force threshold must be positive (got %g N)",
            m->force_threshold);
    REQUIRE(in_range(m->reaction_time, 0, 10, 0), "reaction time must lie in [0, 10] s (got %g s)",
            m->reaction_time);
    REQUIRE(in_range(m->brake_deceleration, 0, INFINITY, 1), "brake deceleration must be positive (got %g m/s^2)",
            m->brake_deceleration);
  }
  return PHYS_OK;
}

static phys_status check_options(const phys_model *m, const phys_options *o, char *msg, size_t size) {
  REQUIRE(in_range(o->dt, 0, 1, 0), "time step must be 0 (automatic) or a positive number of seconds (got %g)",
          o->dt);
  REQUIRE(in_range(o->steps_per_period, PHYS_MIN_STEPS_PER_PERIOD, 1e6, 0),
          "steps per period must lie in [%g, 1e6] (got %g)", PHYS_MIN_STEPS_PER_PERIOD, o->steps_per_period);
  REQUIRE(in_range(o->dt_max, 0, 1, 1), "largest automatic step must be positive (got %g s)", o->dt_max);
  REQUIRE(in_range(o->damping_fraction, 0, 1, 1), "damping fraction must lie in (0, 1] (got %g)",
          o->damping_fraction);
  REQUIRE(in_range(o->approach_time, 0, 1, 0), "approach time must lie in [0, 1] s (got %g s)", o->approach_time);
  REQUIRE(in_range(o->max_duration, 0, 3600, 1), "maximum duration must lie in (0, 3600] s (got %g s)",
          o->max_duration);
  REQUIRE(in_range(o->settle_time, 0, 3600, 0), "settle time must be >= 0 (got %g s)", o->settle_time);
  REQUIRE(in_range(o->onset_fraction, 0, 0.5, 0), "onset fraction must lie in [0, 0.5] (got %g)",
          o->onset_fraction);
  REQUIRE(in_range(o->onset_force, 0, INFINITY, 0), "onset force must be >= 0 (got %g N)", o->onset_force);
  REQUIRE(o->solver_iterations >= 1 && o->solver_iterations <= 1000, "solver iterations must lie in [1, 1000]");
  double period = 2 * M_PI / phys_model_max_frequency(m);
  double dt = phys_model_step(m, o);
  REQUIRE(dt * PHYS_MIN_STEPS_PER_PERIOD <= period,
          "time step %g s cannot resolve the contact: its fastest mode has a period of %.3g ms, so the step "
          "must be at most %.3g s (or automatic)",
          dt, period * 1e3, period / PHYS_MIN_STEPS_PER_PERIOD);
  double rate = phys_model_max_damping_rate(m);
  REQUIRE(dt * rate <= 1.0,
          "time step %g s cannot resolve the damping: the fastest damper's time m/d is %.3g ms, so the step "
          "must be at most %.3g s (or automatic)",
          dt, 1e3 / rate, 1.0 / rate);
  REQUIRE(dt * o->max_duration > 0 && o->max_duration / dt <= 1e8,
          "maximum duration %g s needs more than 1e8 steps of %g s", o->max_duration, dt);
  return PHYS_OK;
}

phys_status phys_model_check(const phys_model *m, const phys_options *o, char *msg, size_t size) {
  phys_status s = check_model(m, msg, size);
  return s != PHYS_OK ? s : check_options(m, o, msg, size);
}

double phys_model_robot_mass(const phys_model *m) { return m->drive_mass + m->link_mass; }

/* Compression [m] the Hunt-Crossley pad is checked at: twice the one that would absorb the robot's whole
 * kinetic energy. */
static double pad_reference_depth(const phys_model *m) {
  double n = m->pad_exponent;
  double energy = 0.5 * phys_model_robot_mass(m) * m->speed * m->speed;
  return 2.0 * pow((n + 1) * energy / m->pad_stiffness, 1.0 / (n + 1));
}

/* Pad stiffness [N/m] the step must resolve: c_D itself, or the Hunt-Crossley tangent stiffness at the
 * reference depth. */
static double pad_reference_stiffness(const phys_model *m) {
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) return m->pad_stiffness;
  return m->pad_exponent * m->pad_stiffness * pow(pad_reference_depth(m), m->pad_exponent - 1);
}

double phys_model_max_damping_rate(const phys_model *m) {
  double pad = m->pad_damping;
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) pad *= pow(pad_reference_depth(m), m->pad_exponent);
  double rate = pad * (1 / m->link_mass + 1 / m->bumper_mass);
  if (m->drive_mass > 0) rate = fmax(rate, m->joint_damping * (1 / m->drive_mass + 1 / m->link_mass));
  return rate;
}

/* Gershgorin row bound of the symmetric M^-1/2 K M^-1/2 for the chain drive-link-bumper-carrier. */
double phys_model_max_frequency(const phys_model *m) {
  double mass[4] = {m->drive_mass, m->link_mass, m->bumper_mass, m->free_mass - m->bumper_mass};
  double k[3] = {m->drive_mass > 0 ? m->joint_stiffness : 0, pad_reference_stiffness(m), m->spring_stiffness};
  double bound = 0;
  for (int i = 0; i < 4; i++) {
    if (mass[i] <= 0 || (i == 3 && m->free_mass <= 0)) continue;
    double row = 0;
    if (i > 0) row += k[i - 1] / mass[i] + (mass[i - 1] > 0 ? k[i - 1] / sqrt(mass[i] * mass[i - 1]) : 0);
    if (i < 3) {
      double next = (i + 1 == 3 && m->free_mass <= 0) ? 0 : mass[i + 1]; /* a fixed base does not move */
      row += k[i] / mass[i] + (next > 0 ? k[i] / sqrt(mass[i] * next) : 0);
    }
    if (row > bound) bound = row;
  }
  return sqrt(bound);
}

double phys_model_step(const phys_model *m, const phys_options *o) {
  if (o->dt > 0) return o->dt;
  double dt = fmin(o->dt_max, 2 * M_PI / (phys_model_max_frequency(m) * o->steps_per_period));
  double rate = phys_model_max_damping_rate(m);
  return rate > 0 ? fmin(dt, o->damping_fraction / rate) : dt;
}

int phys_pad_coefficients(const phys_model *m, double d, double rate, double *stiffness, double *damping) {
  *stiffness = *damping = 0;
  if (!(d > 0)) return 0;
  double k = m->pad_stiffness, c = m->pad_damping;
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) {
    double dn = pow(d, m->pad_exponent);
    k *= dn / d; /* secant stiffness: k d = c_D d^n */
    c *= dn;
  }
  if (k * d + c * rate <= 0) return 0;
  *stiffness = k;
  *damping = c;
  return 1;
}

double phys_pad_force(const phys_model *m, double d, double rate) {
  double k, c;
  return phys_pad_coefficients(m, d, rate, &k, &c) ? k * d + c * rate : 0.0;
}

double phys_pad_energy(const phys_model *m, double d) {
  if (!(d > 0)) return 0.0;
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) return 0.5 * m->pad_stiffness * d * d;
  return m->pad_stiffness * pow(d, m->pad_exponent + 1) / (m->pad_exponent + 1);
}
