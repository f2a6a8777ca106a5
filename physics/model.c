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

/* The contact as a chain of moving bodies (drive, link, bumper, carrier as the model has them), its
 * stiffness and damping matrices scaled by M^-1/2 on both sides (the pad at its reference stiffness and
 * damping), and where the load cell and the robot's initial speed sit in it. */
typedef struct {
  int n;                                    /* moving bodies */
  double mass[PHYS_MAX_MODES];              /* [kg] */
  double k[PHYS_MAX_MODES][PHYS_MAX_MODES]; /* M^-1/2 K M^-1/2 [1/s^2] */
  double c[PHYS_MAX_MODES][PHYS_MAX_MODES]; /* M^-1/2 C M^-1/2 [1/s] */
  double speed[PHYS_MAX_MODES];             /* [m/s] at contact: the model's speed on the robot's bodies */
  int bumper, carrier;                      /* indices; carrier -1 on a fixed PFMD */
} chain;

static void build_chain(const phys_model *m, chain *ch) {
  *ch = (chain){.n = 0, .carrier = -1};
  double ke[PHYS_MAX_MODES] = {0}, ce[PHYS_MAX_MODES] = {0}; /* element e joins body e and e + 1 */
  double pad_damping = m->pad_damping;
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) pad_damping *= pow(pad_reference_depth(m), m->pad_exponent);
  if (m->drive_mass > 0) {
    ke[ch->n] = m->joint_stiffness, ce[ch->n] = m->joint_damping;
    ch->speed[ch->n] = m->speed, ch->mass[ch->n++] = m->drive_mass;
  }
  ke[ch->n] = pad_reference_stiffness(m), ce[ch->n] = pad_damping;
  ch->speed[ch->n] = m->speed, ch->mass[ch->n++] = m->link_mass;
  ke[ch->n] = m->spring_stiffness; /* to the carrier, or past the last body to the fixed base */
  ch->bumper = ch->n, ch->mass[ch->n++] = m->bumper_mass;
  if (m->free_mass > 0) ch->carrier = ch->n, ch->mass[ch->n++] = m->free_mass - m->bumper_mass;
  for (int i = 0; i <= ch->bumper; i++) {
    int j = i + 1; /* j == n: the fixed base */
    ch->k[i][i] += ke[i], ch->c[i][i] += ce[i];
    if (j < ch->n) {
      ch->k[j][j] += ke[i], ch->c[j][j] += ce[i];
      ch->k[i][j] -= ke[i], ch->k[j][i] -= ke[i], ch->c[i][j] -= ce[i], ch->c[j][i] -= ce[i];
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
  if (ch->carrier >= 0) shape -= v[ch->carrier][i] / sqrt(ch->mass[ch->carrier]);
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
