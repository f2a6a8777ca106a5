/* tests/reference/peers.c: the peer benchmarks' cases and study (see peers.h). */
#include "tests/reference/peers.h"

void peer_case_get(char which, peer_case *c) {
  phys_model *m = &c->model;
  phys_model_default(m);
  m->drive_mass = 12.0;
  m->link_mass = 9.0;
  m->joint_stiffness = 300e3;
  m->joint_damping = 0.0;
  m->speed = 0.35;
  m->pad_law = PHYS_PAD_KELVIN_VOIGT;
  m->pad_stiffness = 120e3;
  m->pad_damping = 250.0;
  m->bumper_mass = 0.2;
  m->spring_stiffness = 25e3;
  m->guide_friction = 0.0;
  if (which == 'C') {
    c->name = "C";
    m->free_mass = 12.0;
    c->peak_force = 135.1689;
    c->peak_time = 29.993e-3;
    c->momentum = 2.60042;
  } else {
    c->name = "B";
    m->free_mass = 0.0;
    c->peak_force = 225.8627;
    c->peak_time = 50.722e-3;
    c->momentum = 7.37864;
  }
}

char peer_study_model(int i, phys_model *m) {
  peer_case c;
  peer_case_get(i & 1 ? 'C' : 'B', &c);
  *m = c.model;
  m->speed = PEER_STUDY_SPEED_MIN + (PEER_STUDY_SPEED_MAX - PEER_STUDY_SPEED_MIN) * i / (PEER_STUDY_IMPACTS - 1);
  return c.name[0];
}
