/* tests/reference/rk4.c: fixed-step RK4 of the impact model, the tests' independent oracle (see rk4.h). */
#include "tests/reference/rk4.h"

#include <math.h>
#include <string.h>

/* State vector: positions and velocities of drive, link, bumper, carrier, then the dissipated energy. */
enum { XD = 0, VD, XL, VL, XB, VB, XC, VC, XF, VF, DISS, NSTATE };

/* Phases of the controller's cycle the reference tells apart (a bin each, its centre checked): the worst
 * phase's trip to T / REF_PHASE_BINS (0.5 us at 2 ms). */
#define REF_PHASE_BINS 4000

typedef struct {
  const phys_model *m;
  int rigid;            /* drive_mass == 0: one robot body (the link) */
  int free_base;        /* free carrier */
  int stop;             /* drive STOP: the drive body (or the rigid body) has a torque-limited servo */
  int tracking;         /* drive STOP: the servo follows its profile (within its force limit) */
  int front;            /* the spring's base is a body of its own (front of a free PFMD, or a mount) */
  double front_mass, front_k, front_c; /* its mass and its coupling to the carrier (free) or ground (fixed) */
  double carrier_mass;  /* m_H - m_B (- m_F) */
  double friction;      /* [N], 0 when omitted */
  double friction_speed;
  double trip_time;     /* NaN until the threshold trips */
  unsigned char seen[REF_PHASE_BINS]; /* drive STOP with a cycle: the phases whose check has seen the threshold */
  int unseen;           /* how many have not */
  double lag_sign;      /* drive STOP, lagging: the sign of v - profile while it lags */
} ref_ctx;

void ref_options_default(ref_options *options) {
  options->dt = 1e-6;
  options->sample_interval = 1e-5;
  options->duration = 0.2;
  options->gap = 1e-3;
  options->friction_speed = 1e-4;
  options->stop_after_separation = 0.0;
  options->trip = REF_TRIP_PAD;
}

/* Speed of a velocity-prescribed stop drive at time t. */
static double stop_profile(const ref_ctx *c, double t) {
  const phys_model *m = c->m;
  if (isnan(c->trip_time)) return m->speed;
  double t_brake = c->trip_time + m->reaction_time;
  if (t <= t_brake) return m->speed;
  double v = m->speed - m->brake_deceleration * (t - t_brake);
  return v > 0.0 ? v : 0.0;
}

static double stop_profile_acceleration(const ref_ctx *c, double t) {
  const phys_model *m = c->m;
  if (isnan(c->trip_time)) return 0.0;
  double t_brake = c->trip_time + m->reaction_time;
  if (t <= t_brake) return 0.0;
  return m->speed - m->brake_deceleration * (t - t_brake) > 0.0 ? -m->brake_deceleration : 0.0;
}

/* Tabulated curve: the quasi-static force at d (linear between the points, along the last segment past
 * them) and its slope there. */
static double table_force(const phys_model *m, double d, double *slope) {
  int n = m->pad_table_count, i = 0;
  while (i + 2 < n && d > m->pad_table_compression[i + 1]) i++;
  const double *x = m->pad_table_compression, *f = m->pad_table_force;
  *slope = (f[i + 1] - f[i]) / (x[i + 1] - x[i]);
  return f[i] + *slope * (d - x[i]);
}

/* Pad force by the documented law, zero unless the pad is compressed, never negative. Also returns the
 * elastic (rate-independent) part of the law in *elastic. */
static double pad_law(const phys_model *m, double d, double rate, double *elastic) {
  if (d <= 0.0) {
    *elastic = 0.0;
    return 0.0;
  }
  double f;
  if (m->pad_law == PHYS_PAD_TABULATED) {
    double slope;
    *elastic = table_force(m, d, &slope);
    f = *elastic + m->pad_loss_factor / (2.0 * M_PI * m->pad_loss_frequency) * slope * rate;
  } else if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY) {
    double dn = pow(d, m->pad_exponent);
    *elastic = m->pad_stiffness * dn;
    f = dn * (m->pad_stiffness + m->pad_damping * rate);
  } else {
    *elastic = m->pad_stiffness * d;
    f = m->pad_stiffness * d + m->pad_damping * rate;
  }
  return f > 0.0 ? f : 0.0;
}

static double pad_potential(const phys_model *m, double d) {
  if (d <= 0.0) return 0.0;
  if (m->pad_law == PHYS_PAD_TABULATED) { /* Simpson on each piece: exact for the piecewise linear curve */
    double e = 0.0, from = 0.0, slope;
    for (int i = 1; i <= m->pad_table_count && from < d; i++) {
      double to = i < m->pad_table_count - 1 ? fmin(d, m->pad_table_compression[i]) : d;
      double mid = 0.5 * (from + to);
      e += (to - from) / 6.0 * (table_force(m, from, &slope) + 4.0 * table_force(m, mid, &slope) +
                                table_force(m, to, &slope));
      from = to;
    }
    return e;
  }
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY)
    return m->pad_stiffness * pow(d, m->pad_exponent + 1.0) / (m->pad_exponent + 1.0);
  return 0.5 * m->pad_stiffness * d * d;
}

static double friction_force(const ref_ctx *c, double vc) {
  if (c->friction <= 0.0 || c->friction_speed <= 0.0) return 0.0;
  return c->friction * tanh(vc / c->friction_speed);
}

/* The servo's force on its body [N] when it follows the profile: what keeps the body's acceleration at
 * the profile's, against the force `load` [N] the body pushes on the rest of the robot or the pad. */
static double servo_force(const ref_ctx *c, double t, double mass, double load) {
  return mass * stop_profile_acceleration(c, t) + load;
}

/* Force [N] of the stop drive's servo on its body: the tracking force, or at its limit towards the
 * profile while it lags. */
static double drive_force(const ref_ctx *c, double t, double v, double mass, double load) {
  double limit = c->m->drive_force_limit;
  if (c->tracking) return fmax(-limit, fmin(limit, servo_force(c, t, mass, load)));
  return stop_profile(c, t) > v ? limit : -limit;
}

/* Right-hand side of the equations of motion. */
static void derivative(const ref_ctx *c, double t, const double *y, double *dy) {
  const phys_model *m = c->m;
  double xd = c->rigid ? y[XL] : y[XD];
  double vd = c->rigid ? y[VL] : y[VD];
  double fj = 0.0, jrate = 0.0;
  if (!c->rigid) {
    jrate = vd - y[VL];
    fj = m->joint_stiffness * (xd - y[XL]) + m->joint_damping * jrate; /* pushes the link forward */
  }
  double d = y[XL] - y[XB], drate = y[VL] - y[VB], fel;
  double fp = pad_law(m, d, drate, &fel);
  double base = c->front ? y[XF] : y[XC];
  double fs = m->spring_stiffness * (y[XB] - base);
  double ff = c->free_base ? friction_force(c, y[VC]) : 0.0;
  double rest_x = c->free_base ? y[XC] : 0.0, rest_v = c->free_base ? y[VC] : 0.0;
  double crate = c->front ? y[VF] - rest_v : 0.0;
  double fc = c->front ? c->front_k * (y[XF] - rest_x) + c->front_c * crate : 0.0; /* pulls the front back */

  memset(dy, 0, sizeof(double) * NSTATE);
  if (!c->rigid) {
    dy[XD] = y[VD];
    double motor = c->stop ? drive_force(c, t, y[VD], m->drive_mass, fj) : 0.0;
    dy[VD] = (motor - fj) / m->drive_mass;
  }
  dy[XL] = y[VL];
  double motor = (c->stop && c->rigid) ? drive_force(c, t, y[VL], m->link_mass, fp) : 0.0;
  dy[VL] = (fj - fp + motor) / m->link_mass;
  dy[XB] = y[VB];
  dy[VB] = (fp - fs) / m->bumper_mass;
  if (c->front) {
    dy[XF] = y[VF];
    dy[VF] = (fs - fc) / c->front_mass;
  }
  if (c->free_base) {
    dy[XC] = y[VC];
    dy[VC] = ((c->front ? fc : fs) - ff) / c->carrier_mass;
  }
  dy[DISS] = m->joint_damping * jrate * jrate * (c->rigid ? 0.0 : 1.0) + (fp - fel) * drate + ff * y[VC] +
             c->front_c * crate * crate;
}

/* The servo's mode for the next step: it lags once the tracking force exceeds its limit, and follows again
 * once the lagging body has come back to the profile's speed. */
static void update_servo(ref_ctx *c, double t, double *y) {
  const phys_model *m = c->m;
  int v_index = c->rigid ? VL : VD;
  double v = y[v_index], target = stop_profile(c, t);
  if (!c->tracking) {
    if ((v - target) * (c->lag_sign) <= 0.0) c->tracking = 1, y[v_index] = target;
    return;
  }
  double load;
  if (c->rigid) {
    double fel;
    load = pad_law(m, y[XL] - y[XB], y[VL] - y[VB], &fel);
  } else {
    load = m->joint_stiffness * (y[XD] - y[XL]) + m->joint_damping * (y[VD] - y[VL]);
  }
  double need = servo_force(c, t, c->rigid ? m->link_mass : m->drive_mass, load);
  if (fabs(need) > m->drive_force_limit) c->tracking = 0, c->lag_sign = need > 0 ? -1.0 : 1.0;
}

static void rk4_step(const ref_ctx *c, double t, double h, double *y) {
  double k1[NSTATE], k2[NSTATE], k3[NSTATE], k4[NSTATE], tmp[NSTATE];
  derivative(c, t, y, k1);
  for (int i = 0; i < NSTATE; i++) tmp[i] = y[i] + 0.5 * h * k1[i];
  derivative(c, t + 0.5 * h, tmp, k2);
  for (int i = 0; i < NSTATE; i++) tmp[i] = y[i] + 0.5 * h * k2[i];
  derivative(c, t + 0.5 * h, tmp, k3);
  for (int i = 0; i < NSTATE; i++) tmp[i] = y[i] + h * k3[i];
  derivative(c, t + h, tmp, k4);
  for (int i = 0; i < NSTATE; i++) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static double energy(const ref_ctx *c, const double *y) {
  const phys_model *m = c->m;
  double e = 0.5 * m->link_mass * y[VL] * y[VL] + 0.5 * m->bumper_mass * y[VB] * y[VB];
  if (!c->rigid) {
    double ej = y[XD] - y[XL];
    e += 0.5 * m->drive_mass * y[VD] * y[VD] + 0.5 * m->joint_stiffness * ej * ej;
  }
  if (c->free_base) e += 0.5 * c->carrier_mass * y[VC] * y[VC];
  if (c->front) {
    double ec = y[XF] - (c->free_base ? y[XC] : 0.0);
    e += 0.5 * c->front_mass * y[VF] * y[VF] + 0.5 * c->front_k * ec * ec;
  }
  double s = y[XB] - (c->front ? y[XF] : y[XC]);
  e += 0.5 * m->spring_stiffness * s * s + pad_potential(m, y[XL] - y[XB]) + y[DISS];
  return e;
}

/* The load cell: c_S times the spring's compression, against the front when there is one. */
static double load_cell_force(const ref_ctx *c, const double *y) {
  return c->m->spring_stiffness * (y[XB] - (c->front ? y[XF] : y[XC]));
}

static double trip_force(const ref_ctx *c, const ref_options *o, const double *y) {
  if (o->trip == REF_TRIP_LOAD_CELL) return load_cell_force(c, y);
  double fel;
  return pad_law(c->m, y[XL] - y[XB], y[VL] - y[VB], &fel);
}

/* The trip within (t_prev, t], the force interpolated between the step's ends: continuously without a
 * cycle; with one at the worst phase of the cycle (the phase is unknown): a check at phase x (times
 * contact + x + k T) has seen the threshold once one of its times fell where the force was at or above it,
 * and the stop trips when the last phase has - counted here on REF_PHASE_BINS phases, independently of
 * physics/stop_phase.c's exact intervals. */
static void check_trip(ref_ctx *c, const ref_options *o, double t_prev, double f_prev, double t, double f) {
  const phys_model *m = c->m;
  double thr = m->force_threshold, cycle = m->controller_cycle, contact = o->gap / m->speed;
  if (f < thr && f_prev < thr) return;
  double cross = f_prev == f ? t_prev : t_prev + (thr - f_prev) / (f - f_prev) * (t - t_prev);
  double a = f_prev >= thr ? t_prev : cross, b = f >= thr ? t : cross;
  if (!(cycle > 0.0)) {
    c->trip_time = a;
    return;
  }
  double width = cycle / REF_PHASE_BINS;
  for (long k = (long)floor((a - contact) / width - 0.5); ; k++) { /* bin centres contact + (k + 1/2) width */
    double at = contact + ((double)k + 0.5) * width;
    if (at > b) break;
    if (at < a) continue;
    long bin = k % REF_PHASE_BINS;
    if (bin < 0) bin += REF_PHASE_BINS;
    if (c->seen[bin]) continue;
    c->seen[bin] = 1;
    if (--c->unseen == 0) {
      c->trip_time = at;
      return;
    }
  }
}

static int record(const ref_ctx *c, const double *y, double t, phys_trace *load_cell,
                  phys_trace *carrier_velocity, phys_trace *pad_force) {
  double fel;
  if (phys_trace_push(load_cell, t, load_cell_force(c, y)) != PHYS_OK) return -1;
  if (carrier_velocity && phys_trace_push(carrier_velocity, t, y[VC]) != PHYS_OK) return -1;
  if (pad_force &&
      phys_trace_push(pad_force, t, pad_law(c->m, y[XL] - y[XB], y[VL] - y[VB], &fel)) != PHYS_OK)
    return -1;
  return 0;
}

int ref_rk4_simulate(const phys_model *model, const ref_options *o, phys_trace *load_cell,
                     phys_trace *carrier_velocity, phys_trace *pad_force, ref_result *result) {
  if (!model || !o || !load_cell) return -1;
  if (!(o->dt > 0.0) || !(o->sample_interval > 0.0) || !(o->duration > 0.0) || !(o->gap >= 0.0))
    return -1;
  if (!(model->link_mass > 0.0) || !(model->bumper_mass > 0.0) || !(model->spring_stiffness > 0.0) ||
      !(model->drive_mass >= 0.0))
    return -1;
  ref_ctx c = {0};
  c.m = model;
  c.rigid = model->drive_mass <= 0.0;
  c.free_base = model->free_mass > 0.0;
  c.stop = model->drive == PHYS_DRIVE_STOP;
  c.tracking = 1;
  c.lag_sign = 1.0;
  c.front = c.free_base ? model->coupling_stiffness > 0.0 : model->mount_stiffness > 0.0;
  c.front_mass = !c.front ? 0.0 : c.free_base ? model->front_mass : model->mount_mass;
  c.front_k = !c.front ? 0.0 : c.free_base ? model->coupling_stiffness : model->mount_stiffness;
  c.front_c = !c.front ? 0.0 : c.free_base ? model->coupling_damping : model->mount_damping;
  c.carrier_mass = model->free_mass - model->bumper_mass - (c.free_base ? c.front_mass : 0.0);
  c.friction = model->guide_friction;
  c.friction_speed = o->friction_speed;
  c.trip_time = NAN;
  c.unseen = REF_PHASE_BINS;
  if (c.free_base && !(c.carrier_mass > 0.0)) return -1;

  phys_trace_clear(load_cell);
  if (carrier_velocity) phys_trace_clear(carrier_velocity);
  if (pad_force) phys_trace_clear(pad_force);

  double y[NSTATE] = {0};
  y[XD] = -o->gap;
  y[VD] = model->speed;
  y[XL] = -o->gap;
  y[VL] = model->speed;
  const double e0 = 0.5 * (model->drive_mass + model->link_mass) * model->speed * model->speed;

  long nsub = (long)ceil(o->sample_interval / o->dt - 1e-9);
  if (nsub < 1) nsub = 1;
  const double h = o->sample_interval / (double)nsub;
  const long nsamples = (long)floor(o->duration / o->sample_interval + 1e-9);

  ref_result r;
  memset(&r, 0, sizeof r);
  r.contact_time = NAN;
  r.separation_time = NAN;
  r.trip_time = NAN;
  int in_contact = 0, peaked = 0;
  double prev_load = 0.0;

  if (record(&c, y, 0.0, load_cell, carrier_velocity, pad_force)) return -1;
  double t = 0.0;
  for (long k = 1; k <= nsamples; k++) {
    for (long j = 0; j < nsub; j++) {
      double t_prev = t;
      double f_prev = c.stop ? trip_force(&c, o, y) : 0.0;
      rk4_step(&c, t, h, y);
      r.steps++;
      t = ((double)(k - 1) * (double)nsub + (double)(j + 1)) * h;
      double d = y[XL] - y[XB];
      if (d > r.max_pad_compression) r.max_pad_compression = d;
      if (d > 0.0 && !in_contact && isnan(r.separation_time)) {
        in_contact = 1;
        if (isnan(r.contact_time)) r.contact_time = t;
      } else if (d <= 0.0 && in_contact) {
        in_contact = 0;
        if (isnan(r.separation_time)) r.separation_time = t;
      }
      if (c.stop && isnan(c.trip_time)) {
        check_trip(&c, o, t_prev, f_prev, t, trip_force(&c, o, y));
        r.trip_time = c.trip_time;
      }
      if (c.stop) update_servo(&c, t, y);
      if (!c.stop && e0 > 0.0) {
        double err = fabs(energy(&c, y) - e0) / e0;
        if (err > r.energy_error) r.energy_error = err;
      }
    }
    if (record(&c, y, t, load_cell, carrier_velocity, pad_force)) return -1;
    double load = load_cell_force(&c, y);
    if (load < prev_load) peaked = 1;
    prev_load = load;
    if (o->stop_after_separation > 0.0 && peaked && !isnan(r.separation_time) &&
        t >= r.separation_time + o->stop_after_separation)
      break;
  }
  r.end_time = t;
  r.dissipated = y[DISS];
  r.position[0] = c.rigid ? y[XL] : y[XD];
  r.velocity[0] = c.rigid ? y[VL] : y[VD];
  r.position[1] = y[XL];
  r.velocity[1] = y[VL];
  r.position[2] = y[XB];
  r.velocity[2] = y[VB];
  r.position[3] = y[XC];
  r.velocity[3] = y[VC];
  if (result) *result = r;
  return 0;
}
