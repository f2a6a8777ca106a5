/* tests/reference/models.c: the physics tests' impacts and closed forms (see models.h). */
#include "tests/reference/models.h"

#include <math.h>
#include <stdio.h>

#include "physics/world.h"

void model_series(phys_model *m, double mass, double k, double free_mass, double v, double bumper_ratio,
                  double pad_ratio) {
  phys_model_default(m);
  m->drive_mass = 0.0;
  m->link_mass = mass;
  m->joint_damping = 0.0;
  m->speed = v;
  m->pad_law = PHYS_PAD_KELVIN_VOIGT;
  m->pad_stiffness = k * (1.0 + pad_ratio);
  m->pad_damping = 0.0;
  m->spring_stiffness = k * (1.0 + pad_ratio) / pad_ratio;
  double mu = free_mass > 0 ? mass * free_mass / (mass + free_mass) : mass;
  m->bumper_mass = bumper_ratio * mu;
  m->free_mass = free_mass;
  m->guide_friction = 0.0;
}

double model_ripple_amplitude(double bumper_ratio, double pad_ratio) {
  return sqrt(bumper_ratio * pad_ratio) / (1.0 + pad_ratio);
}

void model_two_mass(phys_model *m) {
  phys_model_default(m);
  m->drive_mass = 4.0;
  m->link_mass = 6.0;
  m->joint_stiffness = 5e5; /* 500 N/mm at the contact point */
  m->joint_damping = 100.0;
  m->speed = 0.3;
  m->pad_law = PHYS_PAD_KELVIN_VOIGT;
  m->pad_stiffness = 1e5;
  m->pad_damping = 200.0;
  m->bumper_mass = 0.2;
  m->spring_stiffness = 25e3;
  m->free_mass = 0.0;
  m->guide_friction = 0.0;
}

void model_hunt_crossley(phys_model *m) {
  m->pad_law = PHYS_PAD_HUNT_CROSSLEY;
  m->pad_exponent = 1.5;
  m->pad_stiffness = 1.5e6; /* N/m^1.5: a tangent stiffness of about 1e5 N/m at 2 mm */
  m->pad_damping = 1.0e6;   /* N s/m^2.5: d_D d' / c_D = 0.2 at 0.3 m/s */
}

double model_mechanical_energy(const phys_model *m, const double *x, const double *v) {
  double e = 0.5 * m->link_mass * v[PHYS_LINK] * v[PHYS_LINK] + 0.5 * m->bumper_mass * v[PHYS_BUMPER] * v[PHYS_BUMPER];
  if (m->drive_mass > 0) {
    double j = x[PHYS_LINK] - x[PHYS_DRIVE];
    e += 0.5 * m->drive_mass * v[PHYS_DRIVE] * v[PHYS_DRIVE] + 0.5 * m->joint_stiffness * j * j;
  }
  if (m->free_mass > 0) e += 0.5 * (m->free_mass - m->bumper_mass) * v[PHYS_CARRIER] * v[PHYS_CARRIER];
  double s = x[PHYS_BUMPER] - x[PHYS_CARRIER], d = x[PHYS_LINK] - x[PHYS_BUMPER];
  e += 0.5 * m->spring_stiffness * s * s;
  if (d > 0)
    e += m->pad_law == PHYS_PAD_HUNT_CROSSLEY ? m->pad_stiffness * pow(d, m->pad_exponent + 1) / (m->pad_exponent + 1)
                                              : 0.5 * m->pad_stiffness * d * d;
  return e;
}

double model_trace_max(const phys_trace *tr, double *at) {
  double best = -INFINITY;
  for (size_t i = 0; i < tr->n; i++)
    if (tr->force[i] > best) {
      best = tr->force[i];
      if (at) *at = tr->time[i];
    }
  return best;
}

double model_rms_difference(const phys_trace *run, const phys_trace *ref, double t_from, double t_to,
                            size_t *count) {
  double sum = 0;
  *count = 0;
  for (size_t i = 0; i < ref->n; i++) {
    if (ref->time[i] < t_from || ref->time[i] > t_to) continue;
    double diff = phys_trace_at(run, ref->time[i]) - ref->force[i];
    sum += diff * diff;
    (*count)++;
  }
  return sqrt(sum / (double)(*count ? *count : 1));
}

void model_rigid_modes(const phys_model *m, double *slow, double *fast) {
  double a = m->link_mass * m->bumper_mass;
  double b = m->pad_stiffness * m->bumper_mass + (m->pad_stiffness + m->spring_stiffness) * m->link_mass;
  double c = m->pad_stiffness * m->spring_stiffness, disc = sqrt(b * b - 4 * a * c);
  *slow = sqrt((b - disc) / (2 * a));
  *fast = sqrt((b + disc) / (2 * a));
}

void model_stop_case(int i, phys_model *m) {
  if (i <= 2) model_two_mass(m);
  else phys_model_default(m);
  if (i == 1) m->free_mass = 17; /* frictionless: the relative motion's energy is out of reach once apart */
  if (i == 2) m->free_mass = 40, m->guide_friction = 2; /* with friction: once the robot moves back */
  if (i == 3) m->free_mass = 4.4;
  if (i == 4) m->drive = PHYS_DRIVE_STOP;
  if (i == 5) m->gravity = 9.81;
}

phys_world *model_world_create(void) {
  char msg[256] = "";
  phys_world *w = phys_world_create(msg, sizeof msg);
  if (!w) fprintf(stderr, "phys_world_create: %s\n", msg);
  return w;
}
