/* tests/test_robot_mass.c: the robot's apparent mass (physics/robot_mass.h, Bullet's btMultiBody in
 * physics/world_bullet.cpp) and the robot data it is built from (cases/robots.yaml via explorer/study/cases.c).
 *
 * Oracles, all independent of Bullet: the closed-form operational-space inertia of a planar two-link arm;
 * a single prismatic joint (the apparent mass is the moved mass, divided by cos^2 of the angle to the
 * axis); and, for the UR10e and the Doosan M0609 stand-in, the joint-space mass matrix and the contact
 * point's Jacobian summed over the links (M = sum m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i) from forward
 * kinematics written here again - for the UR10e straight from the DH table, so the DH conversion of
 * phys_arm_from_dh() is checked too. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "explorer/study/cases.h"
#include "physics/robot_mass.h"
#include "tests/mass_checks.h"

#ifndef PFMD_CASES_DIR
#error "PFMD_CASES_DIR must name the source tree's cases/ directory"
#endif

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define N 6

static cases_set robots; /* cases/robots.yaml, loaded once */
static char msg[1024];

static const double SEED_POSE_UR10E[N] = {-90 * DEG, -120 * DEG, -126 * DEG, 67 * DEG, 90 * DEG, 0 * DEG};

static int setup(void **state) {
  (void)state;
  memset(&robots, 0, sizeof robots);
  if (cases_load_robots(PFMD_CASES_DIR "/robots.yaml", &robots, msg, sizeof msg) != CASES_OK) {
    fprintf(stderr, "%s\n", msg);
    return -1;
  }
  return 0;
}

static int teardown(void **state) {
  (void)state;
  cases_free(&robots);
  return 0;
}

/* Direction k of n spread over the sphere (Fibonacci lattice). */
static void sphere_direction(int k, int n, double u[3]) {
  double z = 1.0 - (2.0 * k + 1.0) / n, r = sqrt(1.0 - z * z), phi = k * PI * (3.0 - sqrt(5.0));
  u[0] = r * cos(phi);
  u[1] = r * sin(phi);
  u[2] = z;
}

static const cases_robot *robot(const char *name) {
  const cases_robot *r = cases_find_robot(&robots, name);
  assert_non_null(r);
  return r;
}

static phys_arm robot_arm(const char *name) {
  phys_arm arm;
  if (cases_robot_arm(robot(name), &arm, msg, sizeof msg) != CASES_OK) fail_msg("%s", msg);
  return arm;
}

static phys_mass_result mass_at(const phys_arm *arm, const double *q, double payload, const double u[3]) {
  phys_mass_query query;
  phys_mass_query_default(&query);
  query.payload_mass = payload;
  memcpy(query.direction, u, sizeof query.direction);
  phys_mass_result r;
  if (phys_arm_apparent_mass(arm, q, &query, &r, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  return r;
}

/* ---------------------------------------------------------------------------------------------- */
/* Independent reference: forward kinematics and M = sum over links of Jv^T m Jv + Jw^T I Jw          */

/* 4x4 homogeneous transforms, row-major. */
static void t_mul(const double a[16], const double b[16], double out[16]) {
  double r[16];
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) {
      r[4 * i + j] = 0;
      for (int k = 0; k < 4; k++) r[4 * i + j] += a[4 * i + k] * b[4 * k + j];
    }
  memcpy(out, r, sizeof r);
}

/* Standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha). */
static void t_dh(double theta, double d, double a, double alpha, double t[16]) {
  double ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  const double m[16] = {ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1};
  memcpy(t, m, sizeof m);
}

static void t_point(const double t[16], const double p[3], double out[3]) {
  for (int i = 0; i < 3; i++) out[i] = t[4 * i] * p[0] + t[4 * i + 1] * p[1] + t[4 * i + 2] * p[2] + t[4 * i + 3];
}

/* What the reference needs per link and joint, all in the base frame. */
typedef struct {
  int n;
  int prismatic[N];
  double axis[N][3], origin[N][3];  /* joint k: its axis and a point on it */
  double mass[N], com[N][3];        /* link i: mass, world centre of mass */
  double rotation[N][16];           /* link i: the frame its inertia is given in (rotation part used) */
  double inertia[N][6];             /* link i: about the centre of mass, in that frame's axes */
  double point[3];                  /* the contact point */
} reference_arm;

/* Linear velocity Jacobian column k of a world point moved by links >= k. */
static void jv_column(const reference_arm *r, int k, const double p[3], double out[3]) {
  if (r->prismatic[k]) {
    memcpy(out, r->axis[k], 3 * sizeof out[0]);
    return;
  }
  double d[3] = {p[0] - r->origin[k][0], p[1] - r->origin[k][1], p[2] - r->origin[k][2]};
  const double *z = r->axis[k];
  out[0] = z[1] * d[2] - z[2] * d[1];
  out[1] = z[2] * d[0] - z[0] * d[2];
  out[2] = z[0] * d[1] - z[1] * d[0];
}

/* M (n x n) of links and a payload at r->point, and the point's Jacobian (3 x n). */
static void reference_dynamics(const reference_arm *r, double payload, double *m, double *jacobian) {
  int n = r->n;
  memset(m, 0, (size_t)(n * n) * sizeof *m);
  for (int i = 0; i < n; i++) {
    double jv[N][3], jw[N][3], iw[9];
    /* World inertia R I R^T. */
    const double *t = r->rotation[i], *c = r->inertia[i];
    double il[9] = {c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2]};
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        iw[3 * a + b] = 0;
        for (int p = 0; p < 3; p++)
          for (int q = 0; q < 3; q++) iw[3 * a + b] += t[4 * a + p] * il[3 * p + q] * t[4 * b + q];
      }
    for (int k = 0; k < n; k++) {
      if (k <= i) jv_column(r, k, r->com[i], jv[k]);
      else jv[k][0] = jv[k][1] = jv[k][2] = 0;
      for (int a = 0; a < 3; a++) jw[k][a] = (k <= i && !r->prismatic[k]) ? r->axis[k][a] : 0.0;
    }
    for (int p = 0; p < n; p++)
      for (int q = 0; q < n; q++) {
        double s = 0;
        for (int a = 0; a < 3; a++) {
          s += r->mass[i] * jv[p][a] * jv[q][a];
          for (int b = 0; b < 3; b++) s += jw[p][a] * iw[3 * a + b] * jw[q][b];
        }
        m[p * n + q] += s;
      }
  }
  for (int k = 0; k < n; k++) {
    double col[3];
    jv_column(r, k, r->point, col);
    for (int a = 0; a < 3; a++) jacobian[a * n + k] = col[a];
  }
  for (int p = 0; p < n; p++)
    for (int q = 0; q < n; q++)
      for (int a = 0; a < 3; a++) m[p * n + q] += payload * jacobian[a * n + p] * jacobian[a * n + q];
}

/* The reference arm of DH joints at q with the contact at `offset` in DH frame n (the flange). */
static reference_arm reference_from_dh(const phys_dh_joint *dh, int n, const double *q, const double offset[3]) {
  reference_arm r;
  memset(&r, 0, sizeof r);
  r.n = n;
  double t[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < n; i++) {
    r.prismatic[i] = dh[i].kind == PHYS_JOINT_PRISMATIC;
    for (int a = 0; a < 3; a++) r.axis[i][a] = t[4 * a + 2], r.origin[i][a] = t[4 * a + 3];
    double step[16];
    t_dh(dh[i].theta + (r.prismatic[i] ? 0 : q[i]), dh[i].d + (r.prismatic[i] ? q[i] : 0), dh[i].a, dh[i].alpha, step);
    t_mul(t, step, t);
    r.mass[i] = dh[i].mass;
    t_point(t, dh[i].com, r.com[i]);
    memcpy(r.rotation[i], t, sizeof t);
    memcpy(r.inertia[i], dh[i].inertia, sizeof r.inertia[i]);
  }
  t_point(t, offset, r.point);
  return r;
}

/* The reference arm of a phys_arm (joint frames as given) at q, contact at `offset` in the flange frame. */
static reference_arm reference_from_chain(const phys_arm *arm, const double *q, const double offset[3]) {
  reference_arm r;
  memset(&r, 0, sizeof r);
  r.n = arm->joint_count;
  double t[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < r.n; i++) {
    const phys_arm_joint *j = &arm->joints[i];
    const double *R = j->joint.rotation, *o = j->joint.origin;
    double joint[16] = {R[0], R[1], R[2], o[0], R[3], R[4], R[5], o[1], R[6], R[7], R[8], o[2], 0, 0, 0, 1};
    t_mul(t, joint, t);
    r.prismatic[i] = j->kind == PHYS_JOINT_PRISMATIC;
    for (int a = 0; a < 3; a++) r.axis[i][a] = t[4 * a + 2], r.origin[i][a] = t[4 * a + 3];
    double c = cos(q[i]), s = sin(q[i]);
    double revolute[16] = {c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    double slide[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, q[i], 0, 0, 0, 1};
    t_mul(t, r.prismatic[i] ? slide : revolute, t);
    r.mass[i] = j->mass;
    t_point(t, j->com, r.com[i]);
    memcpy(r.rotation[i], t, sizeof t);
    memcpy(r.inertia[i], j->inertia, sizeof r.inertia[i]);
  }
  const double *R = arm->flange.rotation, *o = arm->flange.origin;
  double flange[16] = {R[0], R[1], R[2], o[0], R[3], R[4], R[5], o[1], R[6], R[7], R[8], o[2], 0, 0, 0, 1};
  t_mul(t, flange, t);
  t_point(t, offset, r.point);
  return r;
}

/* The robot file's DH joints of a robot (as cases_robot_arm reads them), independently of it. */
static void robot_dh(const cases_robot *robot, phys_dh_joint dh[N]) {
  const cases_kinematics *k = &robot->kinematics;
  assert_true(k->has_dh && k->has_mass_properties);
  for (int i = 0; i < N; i++) {
    dh[i] = (phys_dh_joint){.kind = PHYS_JOINT_REVOLUTE, .d = k->dh_d[i], .a = k->dh_a[i], .alpha = k->dh_alpha[i],
                            .theta = k->dh_theta_offset[i], .mass = k->link_masses[i]};
    memcpy(dh[i].com, k->centres_of_mass[i], sizeof dh[i].com);
    memcpy(dh[i].inertia, k->inertias[i], sizeof dh[i].inertia);
  }
}

/* Compares Bullet's M and J (through the public functions) with the reference at q. */
static void compare_with_reference(const phys_arm *arm, const reference_arm *ref, const double *q, double payload,
                                   const double offset[3]) {
  int n = arm->joint_count;
  double m_ref[N * N], j_ref[3 * N], m_bullet[N * N];
  reference_dynamics(ref, payload, m_ref, j_ref);
  if (phys_arm_mass_matrix(arm, q, payload, offset, m_bullet, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  double scale = 0;
  for (int i = 0; i < n * n; i++) scale = fmax(scale, fabs(m_ref[i]));
  for (int i = 0; i < n * n; i++)
    if (fabs(m_bullet[i] - m_ref[i]) > 1e-9 * scale)
      fail_msg("M[%d][%d]: Bullet %.15g, reference %.15g", i / n, i % n, m_bullet[i], m_ref[i]);
  phys_mass_query query;
  phys_mass_query_default(&query);
  query.payload_mass = payload;
  memcpy(query.offset, offset, sizeof query.offset);
  phys_mass_result r;
  if (phys_arm_apparent_mass(arm, q, &query, &r, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  for (int a = 0; a < 3; a++) assert_abs(r.contact_point[a], ref->point[a], 1e-12);
  for (int i = 0; i < 3 * n; i++)
    if (fabs(r.jacobian[i] - j_ref[i]) > 1e-12)
      fail_msg("J[%d][%d]: Bullet %.15g, reference %.15g", i / n, i % n, r.jacobian[i], j_ref[i]);
}

/* ---------------------------------------------------------------------------------------------- */
/* A planar two-link arm against its closed form                                                   */

typedef struct {
  double l1, l2, m1, m2, rotor1, rotor2;
} planar;

static const planar PLANAR = {0.7, 0.5, 4.0, 2.5, 0.3, 0.1};

/* Uniform rods along their DH x axes, centres of mass halfway, turning about z. */
static phys_arm planar_arm(const planar *p) {
  phys_dh_joint dh[2] = {
      {.kind = PHYS_JOINT_REVOLUTE, .a = p->l1, .mass = p->m1, .com = {-p->l1 / 2, 0, 0},
       .inertia = {0, p->m1 * p->l1 * p->l1 / 12, p->m1 * p->l1 * p->l1 / 12, 0, 0, 0}, .rotor_inertia = p->rotor1},
      {.kind = PHYS_JOINT_REVOLUTE, .a = p->l2, .mass = p->m2, .com = {-p->l2 / 2, 0, 0},
       .inertia = {0, p->m2 * p->l2 * p->l2 / 12, p->m2 * p->l2 * p->l2 / 12, 0, 0, 0}, .rotor_inertia = p->rotor2},
  };
  phys_arm arm;
  if (phys_arm_from_dh(dh, 2, &arm, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  return arm;
}

/* Closed-form 1 / (u^T J M^-1 J^T u) of the planar arm with a tip payload; rotors on the diagonal. */
static double planar_mass(const planar *p, double q1, double q2, double payload, int rotors, const double u[2]) {
  double c1 = p->l1 / 2, c2 = p->l2 / 2, i1 = p->m1 * p->l1 * p->l1 / 12, i2 = p->m2 * p->l2 * p->l2 / 12;
  double cq2 = cos(q2);
  double m11 = i1 + i2 + p->m1 * c1 * c1 + p->m2 * (p->l1 * p->l1 + c2 * c2 + 2 * p->l1 * c2 * cq2) +
               payload * (p->l1 * p->l1 + p->l2 * p->l2 + 2 * p->l1 * p->l2 * cq2);
  double m12 = i2 + p->m2 * (c2 * c2 + p->l1 * c2 * cq2) + payload * (p->l2 * p->l2 + p->l1 * p->l2 * cq2);
  double m22 = i2 + p->m2 * c2 * c2 + payload * p->l2 * p->l2;
  if (rotors) m11 += p->rotor1, m22 += p->rotor2;
  double det = m11 * m22 - m12 * m12, a11 = m22 / det, a12 = -m12 / det, a22 = m11 / det; /* M^-1 */
  double s1 = sin(q1), s12 = sin(q1 + q2), k1 = cos(q1), k12 = cos(q1 + q2);
  double j[2][2] = {{-p->l1 * s1 - p->l2 * s12, -p->l2 * s12}, {p->l1 * k1 + p->l2 * k12, p->l2 * k12}};
  double w[2] = {u[0] * j[0][0] + u[1] * j[1][0], u[0] * j[0][1] + u[1] * j[1][1]}; /* J^T u */
  return 1.0 / (a11 * w[0] * w[0] + 2 * a12 * w[0] * w[1] + a22 * w[1] * w[1]);
}

static void test_planar_two_link_closed_form(void **state) {
  (void)state;
  phys_arm arm = planar_arm(&PLANAR);
  unsigned long seed = 7;
  for (int k = 0; k < 40; k++) {
    double q[2] = {uniform(&seed, -PI, PI), uniform(&seed, 0.3, 2.8)}, angle = uniform(&seed, 0, 2 * PI);
    double payload = k % 2 ? 1.5 : 0.0;
    double u[3] = {cos(angle), sin(angle), 0};
    phys_mass_result r = mass_at(&arm, q, payload, u);
    assert_rel(r.link_mass, planar_mass(&PLANAR, q[0], q[1], payload, 0, u), 1e-10);
    assert_rel(r.apparent_mass, planar_mass(&PLANAR, q[0], q[1], payload, 1, u), 1e-10);
    assert_rel(r.drive_mass, r.apparent_mass - r.link_mass, 1e-12);
    assert_true(r.drive_mass > 0);
    assert_int_equal(r.rank, 2);
    /* Out of the plane the arm cannot move its tip: unbounded, never a number. */
    assert_true(isinf(r.principal_masses[2]));
    assert_false(r.warnings & (PHYS_MASS_WARN_UNBOUNDED | PHYS_MASS_WARN_DIRECTION_HEAVY));
  }
}

/* ---------------------------------------------------------------------------------------------- */
/* A single prismatic joint                                                                        */

static void test_prismatic_moved_mass(void **state) {
  (void)state;
  /* A slide along z tilted by alpha = 30 deg before it; the link is a 3 kg block. */
  phys_dh_joint dh = {.kind = PHYS_JOINT_PRISMATIC, .d = 0.2, .a = 0.1, .alpha = 30 * DEG, .theta = 10 * DEG,
                      .mass = 3.0, .com = {0.05, -0.02, 0.1}, .inertia = {0.02, 0.03, 0.04, 0.001, 0, 0.002},
                      .rotor_inertia = 0.4};
  phys_arm arm;
  assert_int_equal(phys_arm_from_dh(&dh, 1, &arm, msg, sizeof msg), PHYS_OK);
  double q = 0.15, axis[3] = {0, 0, 1}, slanted[3] = {sin(60 * DEG), 0, cos(60 * DEG)}, across[3] = {1, 0, 0};
  for (int p = 0; p < 2; p++) {
    double payload = p ? 1.2 : 0.0;
    phys_mass_result r = mass_at(&arm, &q, payload, axis);
    assert_rel(r.link_mass, 3.0 + payload, 1e-12);
    assert_rel(r.apparent_mass, 3.0 + payload + 0.4, 1e-12);
    assert_rel(r.drive_mass, 0.4, 1e-9);
    assert_int_equal(r.warnings, 0);
    assert_int_equal(r.rank, 1);
    /* 60 degrees off the axis: the mass divided by cos^2. */
    r = mass_at(&arm, &q, payload, slanted);
    assert_rel(r.link_mass, (3.0 + payload) / 0.25, 1e-12);
    /* Across the axis the slide cannot move: unbounded. */
    r = mass_at(&arm, &q, payload, across);
    assert_true(r.warnings & PHYS_MASS_WARN_UNBOUNDED);
    assert_true(isinf(r.apparent_mass) && isinf(r.link_mass) && isinf(r.drive_mass));
  }
}

/* ---------------------------------------------------------------------------------------------- */
/* UR10e (cases/robots.yaml)                                                                      */

static void test_ur10e_matches_reference(void **state) {
  (void)state;
  const cases_robot *ur10e = robot("UR10e");
  phys_arm arm = robot_arm("UR10e");
  phys_dh_joint dh[N];
  robot_dh(ur10e, dh);
  unsigned long seed = 11;
  for (int k = 0; k < 12; k++) {
    double q[N], offset[3] = {uniform(&seed, -0.05, 0.05), uniform(&seed, -0.05, 0.05), uniform(&seed, 0, 0.2)};
    for (int i = 0; i < N; i++) q[i] = k == 0 ? SEED_POSE_UR10E[i] : uniform(&seed, -PI, PI);
    double payload = k % 3 == 0 ? 0.0 : 6.9;
    reference_arm ref = reference_from_dh(dh, N, q, offset);
    compare_with_reference(&arm, &ref, q, payload, offset);
  }
  /* UR's zero pose: the flange at (a2 + a3, -(d4 + d6), d1 - d5), its axis along -y. */
  double zero[N] = {0}, u[3] = {0, 0, 1}, origin[3] = {0, 0, 0};
  phys_mass_query query;
  phys_mass_query_default(&query);
  memcpy(query.offset, origin, sizeof origin);
  memcpy(query.direction, u, sizeof u);
  phys_mass_result r;
  assert_int_equal(phys_arm_apparent_mass(&arm, zero, &query, &r, msg, sizeof msg), PHYS_OK);
  assert_abs(r.contact_point[0], -0.6127 - 0.57155, 1e-12);
  assert_abs(r.contact_point[1], -(0.17415 + 0.11655), 1e-12);
  assert_abs(r.contact_point[2], 0.1807 - 0.11985, 1e-12);
  assert_abs(r.tool_axis[1], -1.0, 1e-12);
}

static void test_m0609_matches_reference(void **state) {
  (void)state;
  phys_arm arm = robot_arm("M0607"); /* the M0609's URDF stands in */
  assert_false(robot("M0607")->kinematics.has_dh);
  assert_true(robot("M0607")->kinematics.has_urdf);
  unsigned long seed = 5;
  for (int k = 0; k < 8; k++) {
    double q[N], offset[3] = {0.01, -0.02, 0.08};
    for (int i = 0; i < N; i++) q[i] = k == 0 ? robot("M0607")->joint_configuration[i] : uniform(&seed, -PI, PI);
    reference_arm ref = reference_from_chain(&arm, q, offset);
    compare_with_reference(&arm, &ref, q, k % 2 ? 0.6 : 0.0, offset);
  }
  /* Upright at zero: the flange 0.1345 + 0.411 + 0.368 + 0.121 m above the base, 0.0062 m aside. */
  double zero[N] = {0}, u[3] = {1, 0, 0};
  phys_mass_result r = mass_at(&arm, zero, 0.0, u);
  assert_abs(r.contact_point[2], 0.1345 + 0.411 + 0.368 + 0.121, 2e-3); /* 1.571 is not quite pi/2 */
  assert_abs(r.tool_axis[2], 1.0, 1e-6);
}

static void test_sign_of_direction_does_not_matter(void **state) {
  (void)state;
  phys_arm arm = robot_arm("UR10e");
  unsigned long seed = 3;
  for (int k = 0; k < 30; k++) {
    double q[N], u[3], minus[3];
    for (int i = 0; i < N; i++) q[i] = uniform(&seed, -PI, PI);
    sphere_direction(k, 30, u);
    for (int a = 0; a < 3; a++) minus[a] = -u[a];
    phys_mass_result plus = mass_at(&arm, q, 6.9, u), neg = mass_at(&arm, q, 6.9, minus);
    if (plus.warnings & PHYS_MASS_WARN_UNBOUNDED) continue;
    assert_rel(neg.apparent_mass, plus.apparent_mass, 1e-12);
    assert_rel(neg.link_mass, plus.link_mass, 1e-12);
  }
}

static void test_payload_increases_mass_in_every_direction(void **state) {
  (void)state;
  phys_arm arm = robot_arm("UR10e");
  for (int k = 0; k < 60; k++) {
    double u[3];
    sphere_direction(k, 60, u);
    double previous_r = 0, previous_l = 0;
    const double payloads[] = {0.0, 3.6, 6.9, 10.2};
    for (int p = 0; p < 4; p++) {
      phys_mass_result r = mass_at(&arm, SEED_POSE_UR10E, payloads[p], u);
      assert_true(isfinite(r.apparent_mass) && isfinite(r.link_mass));
      if (r.apparent_mass <= previous_r || r.link_mass <= previous_l)
        fail_msg("direction %d: payload %g kg gives m_R %g, m_L %g, not above %g, %g", k, payloads[p], r.apparent_mass,
                 r.link_mass, previous_r, previous_l);
      previous_r = r.apparent_mass;
      previous_l = r.link_mass;
    }
  }
}

static void test_ur10e_seed_pose(void **state) {
  (void)state;
  const cases_robot *ur10e = robot("UR10e");
  phys_arm arm = robot_arm("UR10e");
  phys_mass_query query;
  phys_mass_query_default(&query);
  memcpy(query.offset, ur10e->kinematics.tool_offset, sizeof query.offset);
  for (size_t p = 0; p < ur10e->payload_count; p++) {
    query.payload_mass = ur10e->payloads[p].mass;
    phys_mass_result r;
    /* First along (0, 0, -1), then along the tool axis at the pose, the seed's horizontal impact. */
    for (int pass = 0; pass < 2; pass++) {
      assert_int_equal(phys_arm_apparent_mass(&arm, SEED_POSE_UR10E, &query, &r, msg, sizeof msg), PHYS_OK);
      assert_int_equal(r.warnings, 0);
      assert_true(isfinite(r.apparent_mass) && isfinite(r.link_mass) && isfinite(r.drive_mass));
      assert_true(r.link_mass > query.payload_mass);
      assert_true(r.link_mass < r.apparent_mass);
      assert_true(r.drive_mass > 0);
      /* Lighter than the whole moving robot plus payload. */
      assert_true(r.apparent_mass < ur10e->moving_mass + query.payload_mass);
      memcpy(query.direction, r.tool_axis, sizeof query.direction);
    }
    assert_abs(r.tool_axis[1], -1.0, 1e-3); /* the impactor points along -y, 1 degree off horizontal */
    /* Along each principal direction the mass is that principal mass, the lightest first. */
    for (int k = 0; k < 3; k++) {
      for (int a = 0; a < 3; a++) query.direction[a] = r.principal_directions[3 * a + k];
      phys_mass_result along;
      assert_int_equal(phys_arm_apparent_mass(&arm, SEED_POSE_UR10E, &query, &along, msg, sizeof msg), PHYS_OK);
      assert_rel(along.apparent_mass, r.principal_masses[k], 1e-9);
      if (k) assert_true(r.principal_masses[k] >= r.principal_masses[k - 1]);
    }
    query.direction[0] = 0, query.direction[1] = 0, query.direction[2] = -1;
  }
}

/* ---------------------------------------------------------------------------------------------- */
/* Singular poses                                                                                  */

static void test_singular_pose_is_warned(void **state) {
  (void)state;
  /* The planar arm stretched: its tip cannot move radially. */
  phys_arm planar2 = planar_arm(&PLANAR);
  double stretched[2] = {0.3, 0.0}, radial[3] = {cos(0.3), sin(0.3), 0}, tangential[3] = {-sin(0.3), cos(0.3), 0};
  phys_mass_result r = mass_at(&planar2, stretched, 1.0, radial);
  assert_true(r.warnings & PHYS_MASS_WARN_UNBOUNDED);
  assert_true(r.warnings & PHYS_MASS_WARN_POSE_SINGULAR);
  assert_true(isinf(r.apparent_mass) && isinf(r.link_mass) && isinf(r.drive_mass));
  r = mass_at(&planar2, stretched, 1.0, tangential);
  assert_true(r.warnings & PHYS_MASS_WARN_POSE_SINGULAR);
  assert_false(r.warnings & (PHYS_MASS_WARN_UNBOUNDED | PHYS_MASS_WARN_DIRECTION_HEAVY));
  assert_true(isfinite(r.apparent_mass));
  /* Nearly stretched: a finite but huge mass radially, flagged, growing as the pose nears the singularity. */
  double previous = 0;
  for (double bend = 1e-2; bend > 1e-5; bend /= 10) {
    double nearly[2] = {0.3, bend};
    r = mass_at(&planar2, nearly, 1.0, radial);
    assert_true(r.warnings & PHYS_MASS_WARN_POSE_SINGULAR);
    assert_true(r.warnings & (PHYS_MASS_WARN_DIRECTION_HEAVY | PHYS_MASS_WARN_UNBOUNDED));
    if (isfinite(r.apparent_mass)) {
      assert_true(r.apparent_mass > 100 * r.principal_masses[0]);
      assert_true(r.apparent_mass > previous);
      previous = r.apparent_mass;
    }
  }
  /* A bent pose is not flagged. */
  double bent[2] = {0.3, 1.2};
  assert_int_equal(mass_at(&planar2, bent, 1.0, radial).warnings, 0);

  /* The UR10e's first three joints with the elbow stretched: the wrist point cannot move along the arm. */
  const cases_robot *ur10e = robot("UR10e");
  phys_dh_joint dh[N];
  robot_dh(ur10e, dh);
  phys_arm arm3;
  assert_int_equal(phys_arm_from_dh(dh, 3, &arm3, msg, sizeof msg), PHYS_OK);
  double q3[3] = {0.4, -0.7, 0.0}, along[3] = {cos(0.4) * cos(-0.7), sin(0.4) * cos(-0.7), sin(-0.7)};
  r = mass_at(&arm3, q3, 2.0, along);
  assert_true(r.warnings & PHYS_MASS_WARN_POSE_SINGULAR);
  assert_true(r.warnings & (PHYS_MASS_WARN_UNBOUNDED | PHYS_MASS_WARN_DIRECTION_HEAVY));
  assert_false(isnan(r.apparent_mass));

  /* The whole UR10e upright with the wrist aligned: the flange cannot move along y at all. */
  phys_arm arm = robot_arm("UR10e");
  double upright[N] = {0, -90 * DEG, 0, -90 * DEG, 0, 0}, y[3] = {0, 1, 0};
  r = mass_at(&arm, upright, 6.9, y);
  assert_true(r.warnings & PHYS_MASS_WARN_UNBOUNDED);
  assert_true(isinf(r.apparent_mass));
  for (int k = 0; k < 3; k++) assert_false(isnan(r.principal_masses[k]));
}

/* ---------------------------------------------------------------------------------------------- */
/* Bad input                                                                                       */

static void test_bad_input_is_rejected(void **state) {
  (void)state;
  phys_arm arm = robot_arm("UR10e"), bad;
  phys_mass_query query;
  phys_mass_result r;
  phys_mass_query_default(&query);
  query.direction[2] = 0;
  assert_int_equal(phys_arm_apparent_mass(&arm, SEED_POSE_UR10E, &query, &r, msg, sizeof msg), PHYS_ERR_INVALID);
  assert_non_null(strstr(msg, "direction"));
  phys_mass_query_default(&query);
  query.payload_mass = -1;
  assert_int_equal(phys_arm_apparent_mass(&arm, SEED_POSE_UR10E, &query, &r, msg, sizeof msg), PHYS_ERR_INVALID);
  phys_mass_query_default(&query);
  double q_nan[N] = {0, NAN, 0, 0, 0, 0};
  assert_int_equal(phys_arm_apparent_mass(&arm, q_nan, &query, &r, msg, sizeof msg), PHYS_ERR_INVALID);

  bad = arm;
  bad.joints[2].mass = 0;
  assert_int_equal(phys_arm_check(&bad, msg, sizeof msg), PHYS_ERR_INVALID);
  assert_non_null(strstr(msg, "joint 3"));
  bad = arm;
  const double impossible[6] = {0.01, 0.01, 0.05, 0, 0, 0}; /* Izz > Ixx + Iyy */
  memcpy(bad.joints[1].inertia, impossible, sizeof impossible);
  assert_int_equal(phys_arm_check(&bad, msg, sizeof msg), PHYS_ERR_INVALID);
  assert_non_null(strstr(msg, "inertia"));
  bad = arm;
  bad.joints[0].joint.rotation[0] = 2;
  assert_int_equal(phys_arm_check(&bad, msg, sizeof msg), PHYS_ERR_INVALID);
  bad = arm;
  bad.joints[5].rotor_inertia = -0.1;
  assert_int_equal(phys_arm_check(&bad, msg, sizeof msg), PHYS_ERR_INVALID);
  bad = arm;
  bad.joint_count = 0;
  assert_int_equal(phys_arm_check(&bad, msg, sizeof msg), PHYS_ERR_INVALID);

  /* A robot without the data says what it lacks. */
  cases_robot lacking = *robot("UR10e");
  lacking.has_kinematics = 0;
  assert_int_equal(cases_robot_arm(&lacking, &bad, msg, sizeof msg), CASES_ERR_INVALID);
  assert_non_null(strstr(msg, "no kinematics"));
  lacking = *robot("UR10e");
  lacking.kinematics.has_dh = 0;
  assert_int_equal(cases_robot_arm(&lacking, &bad, msg, sizeof msg), CASES_ERR_INVALID);
  assert_non_null(strstr(msg, "no joint geometry"));
  lacking = *robot("UR10e");
  lacking.kinematics.has_mass_properties = 0;
  assert_int_equal(cases_robot_arm(&lacking, &bad, msg, sizeof msg), CASES_ERR_INVALID);
  assert_non_null(strstr(msg, "no centres of mass"));
}

/* ---------------------------------------------------------------------------------------------- */
/* The robot file's new keys: errors at FILE:LINE:COLUMN                                           */

#define ROBOT_HEAD                                                                                         \
  "robots:\n"                                                                                              \
  "  - name: R\n"                                                                                          \
  "    maker: M\n"                                                                                         \
  "    rated_payload_kg: 10\n"                                                                             \
  "    force_threshold_N: 100\n"                                                                           \
  "    speed_min_mm_s: 50\n"                                                                               \
  "    speed_max_mm_s: 650\n"                                                                              \
  "    joint_configuration_deg: [0, 0, 0, 0, 0, 0]\n"                                                     \
  "    moving_mass_kg: 29\n"                                                                               \
  "    moving_mass_basis: sum\n"                                                                           \
  "    payloads:\n"                                                                                        \
  "      - {mass_kg: 1, percent_of_rated_payload: 10, link_mass_kg: 5, drive_mass_kg: 1,\n"                 \
  "         joint_stiffness_N_per_mm: 100, basis: guess}\n"                                                \
  "    kinematics:\n"                                                                                      \
  "      model: R\n"                                                                                       \
  "      source: test\n"                                                                                   \
  "      dh_d_m: [0.1807, 0, 0, 0.17415, 0.11985, 0.11655]\n"                                             \
  "      dh_a_m: [0, -0.6127, -0.57155, 0, 0, 0]\n"                                                       \
  "      dh_alpha_deg: [90, 0, 0, 90, -90, 0]\n"                                                          \
  "      link_masses_kg: [7, 13, 4, 2, 2, 0.6]\n"
/* ROBOT_HEAD has 20 lines, COMS 1, TENSORS 7, SOURCE 1: what follows them starts on line 30. */
#define COMS "      centres_of_mass_m: [[0, 0, 0], [0.3, 0, 0.1], [0.2, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]\n"
#define TENSORS                                                                                            \
  "      inertias_kg_m2:\n"                                                                                \
  "        - [0.03, 0.03, 0.02, 0, 0, 0]\n"                                                                \
  "        - [0.03, 0.7, 0.7, 0, 0, 0]\n"                                                                  \
  "        - [0.01, 0.3, 0.3, 0, 0, 0]\n"                                                                  \
  "        - [0.003, 0.002, 0.003, 0, 0, 0]\n"                                                             \
  "        - [0.003, 0.002, 0.003, 0, 0, 0]\n"                                                             \
  "        - [0.0004, 0.0004, 0.0003, 0, 0, 0]\n"
#define SOURCE "      mass_properties_source: test\n"

static void expect_robot_error(const char *text, int line, int column, const char *message) {
  char dir[256], path[300], expected[512];
  snprintf(dir, sizeof dir, "%s/pfmd_mass_XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  assert_non_null(mkdtemp(dir));
  snprintf(path, sizeof path, "%s/robots.yaml", dir);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs(text, f);
  fclose(f);
  cases_set set = {0};
  cases_status st = cases_load_robots(path, &set, msg, sizeof msg);
  cases_free(&set);
  unlink(path);
  rmdir(dir);
  if (!message) {
    if (st != CASES_OK) fail_msg("expected the file to load, got: %s", msg);
    return;
  }
  assert_int_equal(st, CASES_ERR_INVALID);
  snprintf(expected, sizeof expected, "%s:%d:%d: ", path, line, column);
  if (strncmp(msg, expected, strlen(expected)) != 0 || !strstr(msg, message))
    fail_msg("expected '%s...%s', got '%s'", expected, message, msg);
}

static void test_robot_file_errors(void **state) {
  (void)state;
  expect_robot_error(ROBOT_HEAD COMS TENSORS SOURCE, 0, 0, NULL); /* the base case loads */
  expect_robot_error(ROBOT_HEAD COMS TENSORS SOURCE "      inertia_kg_m2: 1\n", 30, 7,
                     "unknown key 'inertia_kg_m2'; did you mean 'inertias_kg_m2'?");
  expect_robot_error(ROBOT_HEAD COMS TENSORS, 15, 7,
                     "give centres_of_mass_m, inertias_kg_m2 and mass_properties_source together");
  expect_robot_error(ROBOT_HEAD "      centres_of_mass_m: [[0, 0, 0], [0.3, 0, 0.1]]\n" TENSORS SOURCE, 21, 26,
                     "expected 6 rows for 'centres_of_mass_m' (one per joint), got 2");
  expect_robot_error(ROBOT_HEAD
                     "      centres_of_mass_m: [[0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]\n"
                     TENSORS SOURCE, 21, 27, "expected 3 values for joint 1 of 'centres_of_mass_m', got 2");
  expect_robot_error(ROBOT_HEAD COMS
                     "      inertias_kg_m2:\n"
                     "        - [0.03, 0.03, 0.02, 0, 0, 0]\n"
                     "        - [0.03, 0.03, 0.7, 0, 0, 0]\n"
                     "        - [0.01, 0.3, 0.3, 0, 0, 0]\n"
                     "        - [0.003, 0.002, 0.003, 0, 0, 0]\n"
                     "        - [0.003, 0.002, 0.003, 0, 0, 0]\n"
                     "        - [0.0004, 0.0004, 0.0003, 0, 0, 0]\n" SOURCE,
                     24, 11, "inertia of link 2 is no rigid body's");
  expect_robot_error(ROBOT_HEAD COMS TENSORS SOURCE "      rotor_inertias_kg_m2: [1, 1, 0.5, 0.1, 0.1, 0.1]\n", 30, 29,
                     "'rotor_inertias_kg_m2' needs 'rotor_inertia_basis'");
  expect_robot_error(ROBOT_HEAD COMS TENSORS SOURCE "      rotor_inertias_kg_m2: [1, 1, -0.5, 0.1, 0.1, 0.1]\n"
                     "      rotor_inertia_basis: assumed\n", 30, 36, "'rotor_inertias_kg_m2' must be >= 0");
  expect_robot_error(ROBOT_HEAD COMS TENSORS SOURCE "      tool_offset_basis: assumed\n", 30, 26,
                     "'tool_offset_basis' goes with 'tool_offset_m'");
  expect_robot_error(ROBOT_HEAD
                     "      urdf_joint_xyz_m: [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]\n"
                     "      urdf_joint_rpy_rad: [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]\n",
                     21, 25, "either as DH parameters (dh_*) or as URDF origins (urdf_*), not both");
  expect_robot_error(ROBOT_HEAD "      dh_theta_offset_deg: [0, 0, 0, 0, 0, 0]\n", 0, 0, NULL);
  expect_robot_error(ROBOT_HEAD "      dh_theta_offset_deg: [0, 0, 0, 0, 0, 400]\n", 21, 44,
                     "'dh_theta_offset_deg' must lie in [-360, 360]");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_planar_two_link_closed_form),
      cmocka_unit_test(test_prismatic_moved_mass),
      cmocka_unit_test(test_ur10e_matches_reference),
      cmocka_unit_test(test_m0609_matches_reference),
      cmocka_unit_test(test_sign_of_direction_does_not_matter),
      cmocka_unit_test(test_payload_increases_mass_in_every_direction),
      cmocka_unit_test(test_ur10e_seed_pose),
      cmocka_unit_test(test_singular_pose_is_warned),
      cmocka_unit_test(test_bad_input_is_rejected),
      cmocka_unit_test(test_robot_file_errors),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
