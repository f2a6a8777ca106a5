/* physics/model.c: defaults, validation and closed-form helpers of the impact model. */
#include "physics/model.h"

#include "base/error.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

/* Fewest steps per period of the fastest mode an explicit step may take and still resolve it. */
#define PHYS_MIN_STEPS_PER_PERIOD 6.0

const char *phys_drive_caveat(phys_drive_mode drive) {
  if (drive != PHYS_DRIVE_STOP) return NULL;
  return "stop drive: the stop trips at the worst phase of the controller's cycle (one cycle after a steady "
         "threshold crossing), which a real test does not fix: a test trips up to one cycle earlier and then "
         "measures a lower peak force as a rule, so the model's permissible speeds lean to the safe side of a "
         "test's";
}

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
      .controller_cycle = 2e-3,    /* a 500 Hz safety controller (UR e-Series), cases/robots.yaml */
      .drive_force_limit = 400.0,  /* of the order of a UR10e's elbow torque over its lever arm */
      .pad_law = PHYS_PAD_KELVIN_VOIGT,
      .pad_stiffness = 100e3, /* illustrative: no public source gives c_D (design.md §5) */
      .pad_damping = 50.0,    /* illustrative */
      .pad_exponent = 1.5,
      .bumper_mass = 0.1,
      .spring_stiffness = 25e3,
      .free_mass = 0.0,
      .guide_friction = 0.0,
      .gravity = 0.0,
      .pad_table_count = 0,
      .pad_loss_factor = 0.0,
      .pad_loss_frequency = 10.0,
      .guide_static_friction = 0.0,
      .front_mass = 0.0,
      .coupling_stiffness = 0.0, /* rigid: today's carrier, one body */
      .coupling_damping = 0.0,
      .mount_mass = 0.0,
      .mount_stiffness = 0.0,    /* rigid: the spring on the ground */
      .mount_damping = 0.0,
  };
}

void phys_options_default(phys_options *o) {
  *o = (phys_options){
      .dt = 0.0,
      .accuracy = 1e-3,
      .dt_max = 2e-3,
      .approach_time = 1e-3,
      .max_duration = 2.0,
      .settle_time = 0.05,
      .onset_fraction = 0.01,
      .onset_force = 0.0,
      .solver_iterations = 1,
      .stop = PHYS_STOP_AFTER_CONTACT,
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

/* The tabulated curve: from (0, 0), compression and force strictly increasing; a loss factor at a frequency. */
static phys_status check_pad_table(const phys_model *m, char *msg, size_t size) {
  int n = m->pad_table_count;
  REQUIRE(n >= 2 && n <= PHYS_PAD_TABLE_MAX, "a tabulated pad needs 2 to %d points (got %d)", PHYS_PAD_TABLE_MAX, n);
  REQUIRE(m->pad_table_compression[0] == 0 && m->pad_table_force[0] == 0,
          "a tabulated pad curve starts at 0 mm, 0 N (got %g mm, %g N)", m->pad_table_compression[0] * 1e3,
          m->pad_table_force[0]);
  for (int i = 1; i < n; i++) {
    REQUIRE(in_range(m->pad_table_compression[i], m->pad_table_compression[i - 1], 1, 1),
            "the pad curve's compression must increase (point %d: %g mm)", i + 1, m->pad_table_compression[i] * 1e3);
    REQUIRE(in_range(m->pad_table_force[i], m->pad_table_force[i - 1], INFINITY, 1),
            "the pad curve's force must increase with compression (point %d: %g N)", i + 1, m->pad_table_force[i]);
  }
  REQUIRE(in_range(m->pad_loss_factor, 0, 10, 0), "pad loss factor must lie in [0, 10] (got %g)", m->pad_loss_factor);
  REQUIRE(in_range(m->pad_loss_frequency, 0, 1e6, 1), "pad loss frequency must be positive (got %g Hz)",
          m->pad_loss_frequency);
  return PHYS_OK;
}

static phys_status check_pad(const phys_model *m, char *msg, size_t size) {
  REQUIRE(m->pad_law == PHYS_PAD_KELVIN_VOIGT || m->pad_law == PHYS_PAD_HUNT_CROSSLEY ||
              m->pad_law == PHYS_PAD_TABULATED, "unknown pad law");
  if (m->pad_law == PHYS_PAD_TABULATED) return check_pad_table(m, msg, size);
  REQUIRE(in_range(m->pad_stiffness, 0, INFINITY, 1), "pad stiffness must be positive (got %g)", m->pad_stiffness);
  REQUIRE(in_range(m->pad_damping, 0, INFINITY, 0), "pad damping must be >= 0 (got %g)", m->pad_damping);
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY)
    REQUIRE(in_range(m->pad_exponent, 1, 3, 0), "Hunt-Crossley exponent must lie in [1, 3] (got %g)",
            m->pad_exponent);
  return PHYS_OK;
}

/* The PFMD: bumper, spring, free mass and guide, and the structure of its base. */
static phys_status check_pfmd(const phys_model *m, char *msg, size_t size) {
  REQUIRE(in_range(m->bumper_mass, 0, INFINITY, 1), "bumper mass must be positive (got %g kg)", m->bumper_mass);
  REQUIRE(in_range(m->spring_stiffness, 0, INFINITY, 1), "spring stiffness must be positive (got %g N/m)",
          m->spring_stiffness);
  REQUIRE(m->free_mass == 0 || in_range(m->free_mass, m->bumper_mass, INFINITY, 1),
          "free mass must exceed the bumper mass %g kg, or be 0 for a fixed PFMD (got %g kg)", m->bumper_mass,
          m->free_mass);
  REQUIRE(in_range(m->guide_friction, 0, INFINITY, 0), "guide friction must be >= 0 (got %g N)", m->guide_friction);
  REQUIRE(in_range(m->guide_static_friction, 0, INFINITY, 0), "static guide friction must be >= 0 (got %g N)",
          m->guide_static_friction);
  REQUIRE(in_range(m->coupling_stiffness, 0, INFINITY, 0) && in_range(m->coupling_damping, 0, INFINITY, 0) &&
              in_range(m->front_mass, 0, INFINITY, 0),
          "front mass, coupling stiffness and damping must be >= 0 (got %g kg, %g N/m, %g N s/m)", m->front_mass,
          m->coupling_stiffness, m->coupling_damping);
  REQUIRE(in_range(m->mount_stiffness, 0, INFINITY, 0) && in_range(m->mount_damping, 0, INFINITY, 0) &&
              in_range(m->mount_mass, 0, INFINITY, 0),
          "mount mass, stiffness and damping must be >= 0 (got %g kg, %g N/m, %g N s/m)", m->mount_mass,
          m->mount_stiffness, m->mount_damping);
  if (m->free_mass > 0 && m->coupling_stiffness > 0)
    REQUIRE(m->front_mass > 0 && m->bumper_mass + m->front_mass < m->free_mass,
            "a coupled free PFMD needs a front mass above 0 and below m_H - m_B = %g kg (got %g kg)",
            m->free_mass - m->bumper_mass, m->front_mass);
  if (m->free_mass == 0 && m->mount_stiffness > 0)
    REQUIRE(m->mount_mass > 0, "a compliant mount needs a positive mount mass (got %g kg)", m->mount_mass);
  return PHYS_OK;
}

static phys_status check_drive(const phys_model *m, char *msg, size_t size) {
  REQUIRE(m->drive == PHYS_DRIVE_PASSIVE || m->drive == PHYS_DRIVE_STOP, "unknown drive mode");
  if (m->drive != PHYS_DRIVE_STOP) return PHYS_OK;
  REQUIRE(in_range(m->force_threshold, 0, INFINITY, 1), "force threshold must be positive (got %g N)",
          m->force_threshold);
  REQUIRE(in_range(m->reaction_time, 0, 10, 0), "reaction time must lie in [0, 10] s (got %g s)", m->reaction_time);
  REQUIRE(in_range(m->brake_deceleration, 0, INFINITY, 1), "brake deceleration must be positive (got %g m/s^2)",
          m->brake_deceleration);
  REQUIRE(in_range(m->controller_cycle, 0, 1, 0), "controller cycle must lie in [0, 1] s (got %g s)",
          m->controller_cycle);
  REQUIRE(in_range(m->drive_force_limit, 0, 1e7, 1), "drive force limit must be positive and finite (got %g N)",
          m->drive_force_limit);
  return PHYS_OK;
}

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
  phys_status st = check_pad(m, msg, size);
  if (st == PHYS_OK) st = check_pfmd(m, msg, size);
  if (st != PHYS_OK) return st;
  REQUIRE(in_range(m->gravity, 0, 1000, 0), "gravity must lie in [0, 1000] m/s^2 (got %g)", m->gravity);
  return check_drive(m, msg, size);
}

static phys_status check_options(const phys_model *m, const phys_options *o, char *msg, size_t size) {
  REQUIRE(in_range(o->dt, 0, 1, 0), "time step must be 0 (automatic) or a positive number of seconds (got %g)",
          o->dt);
  REQUIRE(in_range(o->accuracy, 1e-6, 0.1, 0), "accuracy must lie in [1e-6, 0.1] (got %g)", o->accuracy);
  REQUIRE(in_range(o->dt_max, 0, 1, 1), "largest automatic step must be positive (got %g s)", o->dt_max);
  REQUIRE(in_range(o->approach_time, 0, 1, 0), "approach time must lie in [0, 1] s (got %g s)", o->approach_time);
  REQUIRE(in_range(o->max_duration, 0, 3600, 1), "maximum duration must lie in (0, 3600] s (got %g s)",
          o->max_duration);
  REQUIRE(in_range(o->settle_time, 0, 3600, 0), "settle time must be >= 0 (got %g s)", o->settle_time);
  REQUIRE(in_range(o->onset_fraction, 0, 0.5, 0), "onset fraction must lie in [0, 0.5] (got %g)",
          o->onset_fraction);
  REQUIRE(in_range(o->onset_force, 0, INFINITY, 0), "onset force must be >= 0 (got %g N)", o->onset_force);
  REQUIRE(o->solver_iterations >= 1 && o->solver_iterations <= 1000, "solver iterations must lie in [1, 1000]");
  REQUIRE(o->stop == PHYS_STOP_AFTER_CONTACT || o->stop == PHYS_STOP_FEATURES_CERTAIN, "unknown stop rule");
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

int phys_model_has_front(const phys_model *m) {
  return m->free_mass > 0 ? m->coupling_stiffness > 0 : m->mount_stiffness > 0;
}

double phys_model_front_mass(const phys_model *m) {
  if (!phys_model_has_front(m)) return 0.0;
  return m->free_mass > 0 ? m->front_mass : m->mount_mass;
}

double phys_model_carrier_mass(const phys_model *m) {
  if (!(m->free_mass > 0)) return 0.0;
  return m->free_mass - m->bumper_mass - phys_model_front_mass(m);
}

void phys_model_front_coupling(const phys_model *m, double *stiffness, double *damping) {
  *stiffness = *damping = 0.0;
  if (!phys_model_has_front(m)) return;
  *stiffness = m->free_mass > 0 ? m->coupling_stiffness : m->mount_stiffness;
  *damping = m->free_mass > 0 ? m->coupling_damping : m->mount_damping;
}

/* ---- the tabulated pad curve ---- */

/* The segment [x_i, x_i+1] of the table that holds compression d (the last one past the table's end). */
static int table_segment(const phys_model *m, double d) {
  int i = 0, last = m->pad_table_count - 2;
  while (i < last && d > m->pad_table_compression[i + 1]) i++;
  return i;
}

/* Slope [N/m] of segment i. */
static double table_slope(const phys_model *m, int i) {
  return (m->pad_table_force[i + 1] - m->pad_table_force[i]) /
         (m->pad_table_compression[i + 1] - m->pad_table_compression[i]);
}

/* Area [J] under the curve from 0 to d (d >= 0). */
static double table_energy(const phys_model *m, double d) {
  int i = table_segment(m, d);
  double e = 0, s = d - m->pad_table_compression[i];
  for (int j = 0; j < i; j++)
    e += 0.5 * (m->pad_table_force[j] + m->pad_table_force[j + 1]) *
         (m->pad_table_compression[j + 1] - m->pad_table_compression[j]);
  return e + m->pad_table_force[i] * s + 0.5 * table_slope(m, i) * s * s;
}

/* Compression [m] at which the curve has stored energy e [J]. */
static double table_depth_of_energy(const phys_model *m, double e) {
  int i = 0, last = m->pad_table_count - 2;
  for (; i < last; i++) {
    double seg = 0.5 * (m->pad_table_force[i] + m->pad_table_force[i + 1]) *
                 (m->pad_table_compression[i + 1] - m->pad_table_compression[i]);
    if (e <= seg) break;
    e -= seg;
  }
  double f = m->pad_table_force[i], k = table_slope(m, i); /* f s + k s^2 / 2 = e */
  return m->pad_table_compression[i] + 2 * e / (f + sqrt(f * f + 2 * k * e));
}

/* The viscous damping per unit tangent stiffness [s] of a tabulated pad: eta / (2 pi f). */
static double table_damping_time(const phys_model *m) { return m->pad_loss_factor / (2 * M_PI * m->pad_loss_frequency); }

/* Compression [m] of a tabulated pad's curve at force f [N] (along the last segment past its end). */
static double table_depth_of_force(const phys_model *m, double f) {
  int i = 0, last = m->pad_table_count - 2;
  while (i < last && f > m->pad_table_force[i + 1]) i++;
  return m->pad_table_compression[i] + (f - m->pad_table_force[i]) / table_slope(m, i);
}

/* Compression [m] the Hunt-Crossley or tabulated pad is checked at: twice the smaller of the one that
 * would absorb the robot's whole kinetic energy E in the pad alone and the one at the force the PFMD
 * spring alone would reach, sqrt(2 E c_S) (in series the force is lower; a stop drive may push up to its
 * force limit). */
static double pad_reference_depth(const phys_model *m) {
  double n = m->pad_exponent;
  double energy = 0.5 * phys_model_robot_mass(m) * m->speed * m->speed;
  double force = sqrt(2 * energy * m->spring_stiffness);
  if (m->drive == PHYS_DRIVE_STOP) force = fmax(force, m->drive_force_limit);
  if (m->pad_law == PHYS_PAD_TABULATED)
    return 2.0 * fmin(table_depth_of_energy(m, energy), table_depth_of_force(m, force));
  return 2.0 * fmin(pow((n + 1) * energy / m->pad_stiffness, 1.0 / (n + 1)), pow(force / m->pad_stiffness, 1.0 / n));
}

/* Pad stiffness [N/m] the step must resolve: c_D itself, the Hunt-Crossley tangent stiffness at the
 * reference depth, or the table's steepest slope up to it. */
static double pad_reference_stiffness(const phys_model *m) {
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) return m->pad_stiffness;
  double depth = pad_reference_depth(m);
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) return m->pad_exponent * m->pad_stiffness * pow(depth, m->pad_exponent - 1);
  double k = 0;
  for (int i = 0; i <= table_segment(m, depth); i++) k = fmax(k, table_slope(m, i));
  return k;
}

/* Pad damping [N s/m] the step must resolve, at the reference depth. */
static double pad_reference_damping(const phys_model *m) {
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) return m->pad_damping;
  if (m->pad_law == PHYS_PAD_TABULATED) return table_damping_time(m) * pad_reference_stiffness(m);
  return m->pad_damping * pow(pad_reference_depth(m), m->pad_exponent);
}

double phys_model_max_damping_rate(const phys_model *m) {
  double rate = pad_reference_damping(m) * (1 / m->link_mass + 1 / m->bumper_mass);
  if (m->drive_mass > 0) rate = fmax(rate, m->joint_damping * (1 / m->drive_mass + 1 / m->link_mass));
  if (phys_model_has_front(m)) {
    double k, d, carrier = phys_model_carrier_mass(m);
    phys_model_front_coupling(m, &k, &d);
    rate = fmax(rate, d * (1 / phys_model_front_mass(m) + (carrier > 0 ? 1 / carrier : 0)));
  }
  return rate;
}

/* The contact's moving bodies as a chain (drive, link, bumper, front, carrier, as the model has them):
 * body i joins body i + 1 through stiffness k[i]; the last joins the ground through k[n - 1] when the
 * PFMD is fixed (else k[n - 1] is 0). */
typedef struct {
  int n;
  double mass[PHYS_MAX_MODES];
  double k[PHYS_MAX_MODES];
  double c[PHYS_MAX_MODES];
  double speed[PHYS_MAX_MODES];
  int bumper, base; /* the spring's base body (front or carrier), -1 on a rigid fixed PFMD */
} body_chain;

static void chain_add(body_chain *ch, double mass, double k, double c, double speed) {
  ch->mass[ch->n] = mass, ch->k[ch->n] = k, ch->c[ch->n] = c, ch->speed[ch->n++] = speed;
}

static void body_chain_of(const phys_model *m, body_chain *ch) {
  *ch = (body_chain){.n = 0, .base = -1};
  if (m->drive_mass > 0) chain_add(ch, m->drive_mass, m->joint_stiffness, m->joint_damping, m->speed);
  chain_add(ch, m->link_mass, pad_reference_stiffness(m), pad_reference_damping(m), m->speed);
  ch->bumper = ch->n;
  chain_add(ch, m->bumper_mass, m->spring_stiffness, 0, 0);
  if (phys_model_has_front(m)) {
    double k, d;
    phys_model_front_coupling(m, &k, &d);
    ch->base = ch->n;
    chain_add(ch, phys_model_front_mass(m), k, d, 0);
  }
  if (m->free_mass > 0) {
    if (ch->base < 0) ch->base = ch->n;
    chain_add(ch, phys_model_carrier_mass(m), 0, 0, 0);
  }
}

/* Gershgorin row bound of the symmetric M^-1/2 K M^-1/2 of the chain. */
double phys_model_max_frequency(const phys_model *m) {
  body_chain ch;
  body_chain_of(m, &ch);
  double bound = 0;
  for (int i = 0; i < ch.n; i++) {
    double row = 0;
    if (i > 0) row += ch.k[i - 1] / ch.mass[i] + ch.k[i - 1] / sqrt(ch.mass[i] * ch.mass[i - 1]);
    row += ch.k[i] / ch.mass[i] + (i + 1 < ch.n ? ch.k[i] / sqrt(ch.mass[i] * ch.mass[i + 1]) : 0);
    if (row > bound) bound = row;
  }
  return sqrt(bound);
}

/* ---- the contact's modes and the automatic step ---- */

/* Cyclic Jacobi rotations: diagonalises the symmetric n x n matrix a (row-major, PHYS_MAX_MODES wide),
 * leaving its eigenvalues on the diagonal and the eigenvectors in the columns of v. */
static void jacobi_eigen(int n, double a[PHYS_MAX_MODES][PHYS_MAX_MODES], double v[PHYS_MAX_MODES][PHYS_MAX_MODES]) {
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) v[i][j] = i == j;
  for (int sweep = 0; sweep < 50; sweep++) {
    double off = 0, scale = 0;
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) *(i == j ? &scale : &off) += a[i][j] * a[i][j];
    if (off <= 1e-30 * scale) return;
    for (int p = 0; p < n; p++)
      for (int q = p + 1; q < n; q++) {
        if (a[p][q] == 0) continue;
        double theta = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
        double t = (theta >= 0 ? 1 : -1) / (fabs(theta) + sqrt(theta * theta + 1));
        double c = 1 / sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < n; k++) { /* a <- a J */
          double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < n; k++) { /* a <- J^T a */
          double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < n; k++) {
          double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
}

/* The contact's chain (body_chain_of), its stiffness and damping matrices scaled by M^-1/2 on both sides
 * (the pad at its reference stiffness and damping), and where the load cell and the robot's initial speed
 * sit in it. */
typedef struct {
  int n;                                    /* moving bodies */
  double mass[PHYS_MAX_MODES];              /* [kg] */
  double k[PHYS_MAX_MODES][PHYS_MAX_MODES]; /* M^-1/2 K M^-1/2 [1/s^2] */
  double c[PHYS_MAX_MODES][PHYS_MAX_MODES]; /* M^-1/2 C M^-1/2 [1/s] */
  double speed[PHYS_MAX_MODES];             /* [m/s] at contact: the model's speed on the robot's bodies */
  int bumper, base;                         /* indices; base -1 on a rigid fixed PFMD */
} chain;

static void build_chain(const phys_model *m, chain *ch) {
  body_chain b;
  body_chain_of(m, &b);
  *ch = (chain){.n = b.n, .bumper = b.bumper, .base = b.base};
  for (int i = 0; i < b.n; i++) ch->mass[i] = b.mass[i], ch->speed[i] = b.speed[i];
  for (int i = 0; i < b.n; i++) {
    int j = i + 1; /* j == n: the ground (of a fixed PFMD; a free chain's last element is 0) */
    ch->k[i][i] += b.k[i], ch->c[i][i] += b.c[i];
    if (j < b.n) {
      ch->k[j][j] += b.k[i], ch->c[j][j] += b.c[i];
      ch->k[i][j] -= b.k[i], ch->k[j][i] -= b.k[i], ch->c[i][j] -= b.c[i], ch->c[j][i] -= b.c[i];
    }
  }
  for (int i = 0; i < ch->n; i++)
    for (int j = 0; j < ch->n; j++) {
      double s = 1 / sqrt(ch->mass[i] * ch->mass[j]);
      ch->k[i][j] *= s;
      ch->c[i][j] *= s;
    }
}

/* Amplitude [N] of mode i's load-cell force after contact, undamped: the mode is excited by the robot's
 * speed (modal velocity phi^T M^1/2 v) and reads c_S (x_B - x_C). */
static double mode_load(const phys_model *m, const chain *ch, double v[PHYS_MAX_MODES][PHYS_MAX_MODES], int i,
                        double omega) {
  double modal_speed = 0;
  for (int p = 0; p < ch->n; p++) modal_speed += v[p][i] * sqrt(ch->mass[p]) * ch->speed[p];
  double shape = v[ch->bumper][i] / sqrt(ch->mass[ch->bumper]);
  if (ch->base >= 0) shape -= v[ch->base][i] / sqrt(ch->mass[ch->base]);
  return fabs(m->spring_stiffness * shape * modal_speed / omega);
}

void phys_model_modes(const phys_model *m, phys_modes *modes) {
  chain ch;
  build_chain(m, &ch);
  double v[PHYS_MAX_MODES][PHYS_MAX_MODES];
  jacobi_eigen(ch.n, ch.k, v);
  double top = 0, load[PHYS_MAX_MODES];
  for (int i = 0; i < ch.n; i++) top = fmax(top, ch.k[i][i]);
  modes->count = 0;
  for (int i = 0; i < ch.n; i++) {
    if (!(ch.k[i][i] > 1e-12 * top)) continue; /* the free PFMD's rigid motion */
    double w = sqrt(ch.k[i][i]), decay = 0, f = mode_load(m, &ch, v, i, w);
    for (int p = 0; p < ch.n; p++)
      for (int q = 0; q < ch.n; q++) decay += 0.5 * v[p][i] * ch.c[p][q] * v[q][i];
    int at = modes->count++; /* insertion sort, slowest first */
    for (; at > 0 && modes->frequency[at - 1] > w; at--) {
      modes->frequency[at] = modes->frequency[at - 1];
      modes->decay[at] = modes->decay[at - 1];
      load[at] = load[at - 1];
    }
    modes->frequency[at] = w, modes->decay[at] = decay, load[at] = f;
  }
  for (int i = 0; i < modes->count; i++) modes->load_share[i] = load[0] > 0 ? load[i] / load[0] : 1.0;
}

int phys_model_extrapolates_damping(const phys_model *m, double dt) {
  double w = phys_model_max_frequency(m) * dt;
  return phys_model_max_damping_rate(m) * dt + 0.25 * w * w <= PHYS_EXTRAPOLATED_DAMPING_LIMIT;
}

/* Reduced mass [kg] of the impact: the robot against the PFMD (the robot alone on a fixed PFMD). */
static double impact_mass(const phys_model *m) {
  double robot = phys_model_robot_mass(m);
  return m->free_mass > 0 ? robot * m->free_mass / (robot + m->free_mass) : robot;
}

/* The automatic step's error model. Its form follows the mechanisms; its constants (model.h,
 * PHYS_STEP_*) are calibrated against the fine-step RK4 reference over the test matrix of
 * tests/test_physics.c. For an error budget eps of the peak and of p:
 * - the slowest mode is the impact's hump: a symplectic Euler step overestimates its amplitude by
 *   (w h)^2 / 8, so h <= sqrt(8 eps) / w;
 * - at contact the bumper is brought up to speed within a few periods of the fastest mode w_f (a
 *   Kelvin-Voigt pad even jumps to d_D v): the error of that transient is a share m_B / mu of the
 *   impact's momentum times K_SPIKE (w_f h)^2;
 * - a faster mode w rides on the hump as a ripple of relative size r (its load share, decayed at its rate
 *   over the rise time pi / (2 w_slow)); the peak errs by K_RIPPLE r (w h)^2, and where the ripple's
 *   curvature r (w / w_slow)^2 shapes the top, the peak time drifts with the ripple's phase, which moves
 *   p by K_PHASE min(1, r (w / w_slow)^2) (w h)^2;
 * - the stop drive trips on the pad force, where the fastest mode still rings: its trip time, and with it
 *   the drive's travel and the clamping force, errs by K_TRIP (w_f h)^2;
 * - every mode gets at least PHYS_STEP_MODE_RESOLUTION steps per radian (also by the Gershgorin bound
 *   the check uses), and the dampers' extrapolation stays well inside its stable region: rate h +
 *   (w_max h)^2 / 4 <= PHYS_STEP_DAMPING_LIMIT. */
double phys_model_step(const phys_model *m, const phys_options *o) {
  if (o->dt > 0) return o->dt;
  phys_modes modes;
  phys_model_modes(m, &modes);
  double eps = PHYS_STEP_SAFETY * o->accuracy, slow = modes.frequency[0], rise = 0.5 * M_PI / slow;
  double fast = modes.frequency[modes.count - 1], bound = phys_model_max_frequency(m);
  double dt = fmin(o->dt_max, sqrt(8 * eps) / slow);
  dt = fmin(dt, fmin(sqrt(eps / (PHYS_STEP_K_SPIKE * m->bumper_mass / impact_mass(m))) / fast,
                     PHYS_STEP_MODE_RESOLUTION / bound));
  for (int i = 1; i < modes.count; i++) {
    double w = modes.frequency[i], r = modes.load_share[i] * exp(-modes.decay[i] * rise);
    double shaping = fmin(1.0, r * (w / slow) * (w / slow));
    dt = fmin(dt, PHYS_STEP_MODE_RESOLUTION / w);
    if (r > 0) dt = fmin(dt, sqrt(eps / (PHYS_STEP_K_RIPPLE * r)) / w);
    if (shaping > 0) dt = fmin(dt, sqrt(eps / (PHYS_STEP_K_PHASE * shaping)) / w);
  }
  /* the stop drive trips on the pad force, which carries the fastest mode undamped from contact on */
  if (m->drive == PHYS_DRIVE_STOP) dt = fmin(dt, sqrt(eps / PHYS_STEP_K_TRIP) / fast);
  /* the largest h with rate h + (w_max h)^2 / 4 <= PHYS_STEP_DAMPING_LIMIT */
  double a = phys_model_max_damping_rate(m), L = PHYS_STEP_DAMPING_LIMIT;
  return fmin(dt, 2 * L / (a + sqrt(a * a + bound * bound * L)));
}

int phys_pad_coefficients(const phys_model *m, double d, double rate, double *stiffness, double *damping) {
  *stiffness = *damping = 0;
  if (!(d > 0)) return 0;
  double k = m->pad_stiffness, c = m->pad_damping;
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) {
  } else if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) {
    double dn = pow(d, m->pad_exponent);
    k *= dn / d; /* secant stiffness: k d = c_D d^n */
    c *= dn;
  } else if (m->pad_law == PHYS_PAD_TABULATED) {
    int i = table_segment(m, d);
    double slope = table_slope(m, i);
    k = (m->pad_table_force[i] + slope * (d - m->pad_table_compression[i])) / d; /* secant: k d = F_qs(d) */
    c = table_damping_time(m) * slope;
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
  if (m->pad_law == PHYS_PAD_TABULATED) return table_energy(m, d);
  return m->pad_stiffness * pow(d, m->pad_exponent + 1) / (m->pad_exponent + 1);
}

double phys_pad_table_end(const phys_model *m) {
  return m->pad_law == PHYS_PAD_TABULATED && m->pad_table_count >= 2 ? m->pad_table_compression[m->pad_table_count - 1]
                                                                      : INFINITY;
}
