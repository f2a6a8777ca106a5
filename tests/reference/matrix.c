/* tests/reference/matrix.c: the automatic step's test matrix (see matrix.h). */
#include "tests/reference/matrix.h"

#include <stdio.h>

typedef struct {
  const char *name;
  double drive, link, joint; /* [kg], [kg], [N/m] */
} robot;

typedef struct {
  const char *name;
  double spring, pad, damping; /* [N/m], [N/m], [N s/m] */
} pfmd;

typedef struct {
  const char *name;
  double free_mass, friction, speed; /* [kg], [N], [m/s] */
} base;

static const robot ROBOTS[] = {
    {"rigid 10 kg", 0, 10, 0}, {"rigid 60 kg", 0, 60, 0}, {"UR3e-like", 3.48, 4.86, 128e3}, {"UR10e-like", 12.93, 8.89, 246e3}};
static const pfmd PFMDS[] = {{"10 N/mm + SH10", 10e3, 68.3e3, 9.8},
                             {"25 N/mm + SH70", 25e3, 914e3, 132},
                             {"75 N/mm + SH70", 75e3, 914e3, 132},
                             {"30 N/mm + SH30", 30e3, 80e3, 80},
                             {"25 N/mm + default pad", 25e3, 100e3, 50}};
static const base BASES[] = {{"fixed", 0, 0, 0.3}, {"free 4.4 kg", 4.4, 0, 0.3}, {"free 17 kg, 2 N", 17, 2, 1.0}};
#define N_ROBOTS (int)(sizeof ROBOTS / sizeof *ROBOTS)
#define N_PFMDS (int)(sizeof PFMDS / sizeof *PFMDS)
#define N_BASES (int)(sizeof BASES / sizeof *BASES)
#define N_GRID (N_ROBOTS * N_PFMDS * N_BASES)

/* The light, soft, fast impacts and the Hunt-Crossley pads after the grid. */
static void extra_model(int k, phys_model *m, char *name, size_t size) {
  static const pfmd light[] = {{"10 N/mm + SH10", 10e3, 68.3e3, 9.8},
                               {"default PFMD", 25e3, 100e3, 50},
                               {"10 N/mm + default pad", 10e3, 100e3, 50}};
  if (k < 3) {
    m->link_mass = 2;
    m->free_mass = 1.5;
    m->speed = 1.5;
    m->spring_stiffness = light[k].spring;
    m->pad_stiffness = light[k].pad;
    m->pad_damping = light[k].damping;
    if (name) snprintf(name, size, "rigid 2 kg, %s, free 1.5 kg, 1.5 m/s", light[k].name);
    return;
  }
  m->drive_mass = 12.93, m->link_mass = 8.89, m->joint_stiffness = 246e3;
  m->pad_law = PHYS_PAD_HUNT_CROSSLEY;
  m->pad_exponent = 1.5;
  m->pad_stiffness = 1.5e6; /* N/m^1.5 */
  m->pad_damping = 1.0e6;   /* N s/m^2.5 */
  m->free_mass = k == 3 ? 0 : 10;
  if (name) snprintf(name, size, "UR10e-like, 25 N/mm + Hunt-Crossley, %s", k == 3 ? "fixed" : "free 10 kg");
}

void step_matrix_model(int i, phys_model *m, char *name, size_t size) {
  phys_model_default(m);
  if (i >= N_GRID) {
    extra_model(i - N_GRID, m, name, size);
    return;
  }
  const robot *r = &ROBOTS[i / (N_PFMDS * N_BASES)];
  const pfmd *p = &PFMDS[(i / N_BASES) % N_PFMDS];
  const base *b = &BASES[i % N_BASES];
  m->drive_mass = r->drive, m->link_mass = r->link, m->joint_stiffness = r->joint;
  m->spring_stiffness = p->spring, m->pad_stiffness = p->pad, m->pad_damping = p->damping;
  m->free_mass = b->free_mass, m->guide_friction = b->friction, m->speed = b->speed;
  if (name) snprintf(name, size, "%s, %s, %s, %g m/s", r->name, p->name, b->name, b->speed);
}
