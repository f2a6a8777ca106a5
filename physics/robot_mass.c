/* physics/robot_mass.c: arms from DH parameters, their checks, and Khatib's apparent mass from Bullet's
 * inverse mass matrix and Jacobian (robot_mass.h). Plain C: the Bullet part is in world_bullet.cpp. */
#include "physics/robot_mass.h"

#include "base/error.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Rotations may deviate from orthonormal by this much (hand-filled frames, rounded angles). */
#define ROTATION_TOLERANCE 1e-6
/* An inertia tensor's eigenvalues may lie this far below 0 (relative to its trace) and still count as
 * positive semi-definite; the triangle inequality gets the same slack. */
#define INERTIA_TOLERANCE 1e-9
/* Sweeps of the cyclic Jacobi eigenvalue method (a 3x3 matrix converges in a handful). */
#define JACOBI_SWEEPS 60

#define N_MAX PHYS_ARM_MAX_JOINTS

/* ------------------------------------------------------------------------------------------------ */
/* 3x3 matrices (row-major) and frames                                                               */

static void mat3_mul(const double a[9], const double b[9], double out[9]) {
  double r[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  memcpy(out, r, sizeof r);
}

static void mat3_vec(const double a[9], const double v[3], double out[3]) {
  double r[3];
  for (int i = 0; i < 3; i++) r[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
  memcpy(out, r, sizeof r);
}

static void mat3_transpose(const double a[9], double out[9]) {
  double r[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) r[3 * i + j] = a[3 * j + i];
  memcpy(out, r, sizeof r);
}

static double mat3_det(const double a[9]) {
  return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
}

static void rot_x(double angle, double r[9]) {
  double c = cos(angle), s = sin(angle);
  const double m[9] = {1, 0, 0, 0, c, -s, 0, s, c};
  memcpy(r, m, sizeof m);
}

static void rot_y(double angle, double r[9]) {
  double c = cos(angle), s = sin(angle);
  const double m[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
  memcpy(r, m, sizeof m);
}

static void rot_z(double angle, double r[9]) {
  double c = cos(angle), s = sin(angle);
  const double m[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  memcpy(r, m, sizeof m);
}

static int all_finite(const double *v, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

void phys_frame_identity(phys_frame *f) {
  *f = (phys_frame){.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1}, .origin = {0, 0, 0}};
}

void phys_frame_compose(const phys_frame *a, const phys_frame *b, phys_frame *out) {
  phys_frame r;
  mat3_mul(a->rotation, b->rotation, r.rotation);
  mat3_vec(a->rotation, b->origin, r.origin);
  for (int i = 0; i < 3; i++) r.origin[i] += a->origin[i];
  *out = r;
}

void phys_frame_from_xyz_rpy(const double xyz[3], const double rpy[3], phys_frame *f) {
  double rx[9], ry[9], rz[9];
  rot_x(rpy[0], rx);
  rot_y(rpy[1], ry);
  rot_z(rpy[2], rz);
  mat3_mul(rz, ry, f->rotation);
  mat3_mul(f->rotation, rx, f->rotation);
  memcpy(f->origin, xyz, 3 * sizeof xyz[0]);
}

/* Symmetric 3x3 tensor from (xx, yy, zz, xy, xz, yz), and back. */
static void tensor_to_mat3(const double t[6], double m[9]) {
  const double r[9] = {t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2]};
  memcpy(m, r, sizeof r);
}

static void mat3_to_tensor(const double m[9], double t[6]) {
  t[0] = m[0];
  t[1] = m[4];
  t[2] = m[8];
  t[3] = 0.5 * (m[1] + m[3]);
  t[4] = 0.5 * (m[2] + m[6]);
  t[5] = 0.5 * (m[5] + m[7]);
}

/* Eigenvalues (descending) and eigenvectors (columns of vectors, row-major) of the symmetric 3x3 matrix a,
 * by cyclic Jacobi rotations. */
static void sym3_eigen(const double a_in[9], double values[3], double vectors[9]) {
  double a[9];
  memcpy(a, a_in, sizeof a);
  double v[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int sweep = 0; sweep < JACOBI_SWEEPS; sweep++) {
    double off = fabs(a[1]) + fabs(a[2]) + fabs(a[5]);
    double scale = fabs(a[0]) + fabs(a[4]) + fabs(a[8]);
    if (off <= 1e-300 || off <= 1e-17 * scale) break;
    for (int p = 0; p < 2; p++)
      for (int q = p + 1; q < 3; q++) {
        double apq = a[3 * p + q];
        if (apq == 0.0) continue;
        double theta = (a[3 * q + q] - a[3 * p + p]) / (2.0 * apq);
        double t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
        double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; k++) { /* a = a J (columns p, q) */
          double akp = a[3 * k + p], akq = a[3 * k + q];
          a[3 * k + p] = c * akp - s * akq;
          a[3 * k + q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; k++) { /* a = J^T a (rows p, q) */
          double apk = a[3 * p + k], aqk = a[3 * q + k];
          a[3 * p + k] = c * apk - s * aqk;
          a[3 * q + k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; k++) { /* v = v J */
          double vkp = v[3 * k + p], vkq = v[3 * k + q];
          v[3 * k + p] = c * vkp - s * vkq;
          v[3 * k + q] = s * vkp + c * vkq;
        }
      }
  }
  int order[3] = {0, 1, 2};
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      if (a[4 * order[j]] > a[4 * order[i]]) {
        int t = order[i];
        order[i] = order[j];
        order[j] = t;
      }
  for (int k = 0; k < 3; k++) {
    values[k] = a[4 * order[k]];
    for (int i = 0; i < 3; i++) vectors[3 * i + k] = v[3 * i + order[k]];
  }
}

/* ------------------------------------------------------------------------------------------------ */
/* Arms                                                                                              */

phys_status phys_arm_from_dh(const phys_dh_joint *dh, int count, phys_arm *arm, char *msg, size_t size) {
  if (!dh || !arm || count < 1 || count > N_MAX)
    return err_set(msg, size, PHYS_ERR_INVALID, "an arm has 1 to %d joints, not %d", N_MAX, count);
  memset(arm, 0, sizeof *arm);
  arm->joint_count = count;
  phys_frame post_previous; /* Tz(d) Tx(a) Rx(alpha) of the joint before: where this joint's frame starts */
  phys_frame_identity(&post_previous);
  for (int i = 0; i < count; i++) {
    const phys_dh_joint *d = &dh[i];
    phys_arm_joint *j = &arm->joints[i];
    phys_frame pre, post;
    phys_frame_identity(&pre);
    rot_z(d->theta, pre.rotation);
    phys_frame_compose(&post_previous, &pre, &j->joint);
    /* DH frame i = link frame i * post: the centre of mass and inertia move from DH frame i to the link
     * frame, which the joint turns or slides. */
    rot_x(d->alpha, post.rotation);
    post.origin[0] = d->a;
    post.origin[1] = 0.0;
    post.origin[2] = d->d;
    j->kind = d->kind;
    j->mass = d->mass;
    mat3_vec(post.rotation, d->com, j->com);
    for (int k = 0; k < 3; k++) j->com[k] += post.origin[k];
    double inertia[9], rt[9];
    tensor_to_mat3(d->inertia, inertia);
    mat3_transpose(post.rotation, rt);
    mat3_mul(post.rotation, inertia, inertia);
    mat3_mul(inertia, rt, inertia);
    mat3_to_tensor(inertia, j->inertia);
    j->rotor_inertia = d->rotor_inertia;
    post_previous = post;
  }
  arm->flange = post_previous;
  return PHYS_OK;
}

/* m R t R^T with R the rotation: the tensor t (xx, yy, zz, xy, xz, yz) in child axes, expressed in parent axes. */
static void tensor_rotate(const double rotation[9], const double t[6], double out[6]) {
  double m[9], rt[9];
  tensor_to_mat3(t, m);
  mat3_transpose(rotation, rt);
  mat3_mul(rotation, m, m);
  mat3_mul(m, rt, m);
  mat3_to_tensor(m, out);
}

/* The inertia m (|d|^2 E - d d^T) of a point mass m at d, added to t (parallel-axis theorem). */
static void tensor_add_point(double t[6], double m, const double d[3]) {
  double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  t[0] += m * (dd - d[0] * d[0]);
  t[1] += m * (dd - d[1] * d[1]);
  t[2] += m * (dd - d[2] * d[2]);
  t[3] -= m * d[0] * d[1];
  t[4] -= m * d[0] * d[2];
  t[5] -= m * d[1] * d[2];
}

void phys_rigid_body_add(phys_rigid_body *sum, const phys_rigid_body *part, const phys_frame *where) {
  if (!(part->mass > 0)) return;
  double com[3], inertia[6];
  mat3_vec(where->rotation, part->com, com);
  for (int k = 0; k < 3; k++) com[k] += where->origin[k];
  tensor_rotate(where->rotation, part->inertia, inertia);
  double mass = sum->mass + part->mass, joint_com[3], d_sum[3], d_part[3];
  for (int k = 0; k < 3; k++) {
    joint_com[k] = (sum->mass * sum->com[k] + part->mass * com[k]) / mass;
    d_sum[k] = sum->com[k] - joint_com[k];
    d_part[k] = com[k] - joint_com[k];
  }
  tensor_add_point(sum->inertia, sum->mass, d_sum);
  tensor_add_point(inertia, part->mass, d_part);
  for (int k = 0; k < 6; k++) sum->inertia[k] += inertia[k];
  memcpy(sum->com, joint_com, sizeof joint_com);
  sum->mass = mass;
}

/* A rotation r with r e_z = a (a unit): the identity for a = e_z, exactly. Rodrigues' formula from e_z for
 * a_z >= 0, else from -e_z after a half turn about x, so 1 + cos never nears 0. */
static void rotation_z_to(const double a[3], double r[9]) {
  double from = a[2] >= 0 ? 1.0 : -1.0;     /* rotate (0, 0, from) onto a */
  double v[3] = {-from * a[1], from * a[0], 0}; /* (0, 0, from) x a */
  double c = from * a[2], f = 1.0 / (1.0 + c);
  const double m[9] = {1 - f * v[1] * v[1], f * v[0] * v[1], v[1],
                       f * v[0] * v[1], 1 - f * v[0] * v[0], -v[0],
                       -v[1], v[0], 1 - f * (v[0] * v[0] + v[1] * v[1])};
  memcpy(r, m, sizeof m);
  if (from < 0) { /* r = r * Rx(pi): columns y and z change sign */
    for (int i = 0; i < 3; i++) r[3 * i + 1] = -r[3 * i + 1], r[3 * i + 2] = -r[3 * i + 2];
  }
}

/* The frame f expressed in axes turned by `unfold` (R^T f: rotation and origin). */
static void frame_unfold(const double unfold[9], const phys_frame *f, phys_frame *out) {
  phys_frame turn = {.origin = {0, 0, 0}};
  mat3_transpose(unfold, turn.rotation);
  phys_frame_compose(&turn, f, out);
}

phys_status phys_arm_from_axes(const phys_axis_joint *joints, int count, const phys_frame *flange, phys_arm *arm,
                               char *msg, size_t size) {
  if (!joints || !flange || !arm || count < 1 || count > N_MAX)
    return err_set(msg, size, PHYS_ERR_INVALID, "an arm has 1 to %d joints, not %d", N_MAX, count);
  memset(arm, 0, sizeof *arm);
  arm->joint_count = count;
  double unfold[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}; /* the previous link's frame in the arm is its own times this */
  for (int i = 0; i < count; i++) {
    const phys_axis_joint *in = &joints[i];
    phys_arm_joint *j = &arm->joints[i];
    double norm = sqrt(in->axis[0] * in->axis[0] + in->axis[1] * in->axis[1] + in->axis[2] * in->axis[2]);
    if (!all_finite(in->axis, 3) || !(norm > 0) || !isfinite(norm))
      return err_set(msg, size, PHYS_ERR_INVALID, "joint %d: the axis must be a finite vector other than 0", i + 1);
    double a[3] = {in->axis[0] / norm, in->axis[1] / norm, in->axis[2] / norm}, fold[9];
    rotation_z_to(a, fold);
    phys_frame folded = {.origin = {0, 0, 0}};
    memcpy(folded.rotation, fold, sizeof fold);
    frame_unfold(unfold, &in->origin, &j->joint);
    phys_frame_compose(&j->joint, &folded, &j->joint);
    /* the link in the arm's frame = its URDF frame times fold: quantities turn by fold^T */
    double back[9];
    mat3_transpose(fold, back);
    j->kind = in->kind;
    j->mass = in->link.mass;
    mat3_vec(back, in->link.com, j->com);
    tensor_rotate(back, in->link.inertia, j->inertia);
    j->rotor_inertia = in->rotor_inertia;
    memcpy(unfold, fold, sizeof fold);
  }
  frame_unfold(unfold, flange, &arm->flange);
  return PHYS_OK;
}

/* 1 when f's rotation is a proper rotation (orthonormal within the tolerance, determinant +1) and all of f
 * is finite. */
static int frame_ok(const phys_frame *f) {
  if (!all_finite(f->rotation, 9) || !all_finite(f->origin, 3)) return 0;
  double rt[9], p[9];
  mat3_transpose(f->rotation, rt);
  mat3_mul(rt, f->rotation, p);
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      if (fabs(p[3 * i + k] - (i == k)) > ROTATION_TOLERANCE) return 0;
  return mat3_det(f->rotation) > 0;
}

int phys_inertia_is_physical(const double t[6]) {
  if (!t || !all_finite(t, 6)) return 0;
  double m[9], values[3], vectors[9];
  tensor_to_mat3(t, m);
  sym3_eigen(m, values, vectors);
  double trace = values[0] + values[1] + values[2], slack = INERTIA_TOLERANCE * (trace > 0 ? trace : 0);
  if (values[2] < -slack) return 0;
  return values[1] + values[2] >= values[0] - slack;
}

phys_status phys_arm_check(const phys_arm *arm, char *msg, size_t size) {
  if (!arm) return err_set(msg, size, PHYS_ERR_INVALID, "no arm");
  if (arm->joint_count < 1 || arm->joint_count > N_MAX)
    return err_set(msg, size, PHYS_ERR_INVALID, "an arm has 1 to %d joints, not %d", N_MAX, arm->joint_count);
  for (int i = 0; i < arm->joint_count; i++) {
    const phys_arm_joint *j = &arm->joints[i];
    int n = i + 1;
    if (j->kind != PHYS_JOINT_REVOLUTE && j->kind != PHYS_JOINT_PRISMATIC)
      return err_set(msg, size, PHYS_ERR_INVALID, "joint %d: unknown kind %d", n, (int)j->kind);
    if (!frame_ok(&j->joint))
      return err_set(msg, size, PHYS_ERR_INVALID, "joint %d: the joint frame is not a finite proper rotation", n);
    if (!(isfinite(j->mass) && j->mass > 0))
      return err_set(msg, size, PHYS_ERR_INVALID, "joint %d: the link mass must be positive (got %g kg)", n, j->mass);
    if (!all_finite(j->com, 3))
      return err_set(msg, size, PHYS_ERR_INVALID, "joint %d: the centre of mass is not finite", n);
    if (!phys_inertia_is_physical(j->inertia))
      return err_set(msg, size, PHYS_ERR_INVALID,
                  "joint %d: the inertia tensor is not a rigid body's (it must be positive semi-definite and "
                  "its principal moments obey the triangle inequality)", n);
    if (!(isfinite(j->rotor_inertia) && j->rotor_inertia >= 0))
      return err_set(msg, size, PHYS_ERR_INVALID, "joint %d: the rotor inertia must be >= 0 (got %g)", n,
                  j->rotor_inertia);
  }
  if (!frame_ok(&arm->flange))
    return err_set(msg, size, PHYS_ERR_INVALID, "the flange frame is not a finite proper rotation");
  return PHYS_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Symmetric positive definite n x n matrices                                                        */

/* Cholesky factor L (lower, row-major) of the symmetric a; returns 0 when a is not positive definite. */
static int cholesky(const double *a, int n, double *l) {
  memset(l, 0, (size_t)(n * n) * sizeof *l);
  for (int j = 0; j < n; j++) {
    double d = a[j * n + j];
    for (int k = 0; k < j; k++) d -= l[j * n + k] * l[j * n + k];
    if (!(d > 0) || !isfinite(d)) return 0;
    l[j * n + j] = sqrt(d);
    for (int i = j + 1; i < n; i++) {
      double s = a[i * n + j];
      for (int k = 0; k < j; k++) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / l[j * n + j];
    }
  }
  return 1;
}

/* Inverse of the symmetric positive definite a into inv (symmetrised); returns 0 when a is not. */
static int spd_inverse(const double *a, int n, double *inv) {
  double l[N_MAX * N_MAX], col[N_MAX];
  if (!cholesky(a, n, l)) return 0;
  for (int c = 0; c < n; c++) {
    for (int i = 0; i < n; i++) { /* forward: L y = e_c */
      double s = (i == c);
      for (int k = 0; k < i; k++) s -= l[i * n + k] * col[k];
      col[i] = s / l[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) { /* back: L^T x = y */
      double s = col[i];
      for (int k = i + 1; k < n; k++) s -= l[k * n + i] * col[k];
      col[i] = s / l[i * n + i];
    }
    for (int i = 0; i < n; i++) inv[i * n + c] = col[i];
  }
  for (int i = 0; i < n; i++)
    for (int k = i + 1; k < n; k++) inv[i * n + k] = inv[k * n + i] = 0.5 * (inv[i * n + k] + inv[k * n + i]);
  return 1;
}

/* The 3x3 mobility J A J^T for the n x n a and the 3 x n j. */
static void mobility(const double *j, const double *a, int n, double out[9]) {
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) {
      double s = 0;
      for (int p = 0; p < n; p++)
        for (int q = 0; q < n; q++) s += j[r * n + p] * a[p * n + q] * j[c * n + q];
      out[3 * r + c] = s;
    }
  for (int r = 0; r < 3; r++)
    for (int c = r + 1; c < 3; c++) out[3 * r + c] = out[3 * c + r] = 0.5 * (out[3 * r + c] + out[3 * c + r]);
}

static double quadratic(const double a[9], const double u[3]) {
  double au[3];
  mat3_vec(a, u, au);
  return u[0] * au[0] + u[1] * au[1] + u[2] * au[2];
}

/* ------------------------------------------------------------------------------------------------ */
/* Apparent mass                                                                                     */

void phys_mass_query_default(phys_mass_query *q) {
  *q = (phys_mass_query){.payload_mass = 0.0,
                         .offset = {0, 0, 0},
                         .direction = {0, 0, -1},
                         .use_rotors = 1,
                         .singular_ratio = 1e-2,
                         .unbounded_ratio = 1e-10};
}

const char *phys_mass_warning_name(int warning) {
  switch (warning) {
    case PHYS_MASS_WARN_POSE_SINGULAR: return "pose_singular";
    case PHYS_MASS_WARN_DIRECTION_HEAVY: return "direction_heavy";
    case PHYS_MASS_WARN_UNBOUNDED: return "unbounded";
    default: return "unknown";
  }
}

static phys_status check_query(const phys_mass_query *q, double u[3], char *msg, size_t size) {
  if (!(isfinite(q->payload_mass) && q->payload_mass >= 0))
    return err_set(msg, size, PHYS_ERR_INVALID, "the payload must be >= 0 kg (got %g)", q->payload_mass);
  if (!all_finite(q->offset, 3)) return err_set(msg, size, PHYS_ERR_INVALID, "the contact offset is not finite");
  double norm = sqrt(q->direction[0] * q->direction[0] + q->direction[1] * q->direction[1] +
                     q->direction[2] * q->direction[2]);
  if (!all_finite(q->direction, 3) || !(norm > 0) || !isfinite(norm))
    return err_set(msg, size, PHYS_ERR_INVALID, "the direction must be a finite vector other than 0");
  for (int i = 0; i < 3; i++) u[i] = q->direction[i] / norm;
  if (!(q->unbounded_ratio > 0 && q->unbounded_ratio <= q->singular_ratio && q->singular_ratio < 1))
    return err_set(msg, size, PHYS_ERR_INVALID, "need 0 < unbounded_ratio (%g) <= singular_ratio (%g) < 1",
                q->unbounded_ratio, q->singular_ratio);
  return PHYS_OK;
}

/* Checks the arm and q, then gets M^-1 (links and payload), J and the points from Bullet. */
static phys_status dynamics(const phys_arm *arm, const double *q, double payload, const double offset[3],
                            double *inverse_mass, double *jacobian, double point[3], double tool_axis[3], char *msg,
                            size_t size) {
  phys_status st = phys_arm_check(arm, msg, size);
  if (st != PHYS_OK) return st;
  if (!q || !all_finite(q, arm->joint_count))
    return err_set(msg, size, PHYS_ERR_INVALID, "the joint positions are not finite");
  st = phys_arm_bullet_dynamics(arm, q, payload, offset, inverse_mass, jacobian, point, tool_axis, msg, size);
  if (st != PHYS_OK) return st;
  int n = arm->joint_count;
  if (!all_finite(inverse_mass, n * n) || !all_finite(jacobian, 3 * n) || !all_finite(point, 3))
    return err_set(msg, size, PHYS_ERR_ENGINE, "Bullet returned a non-finite mass matrix or Jacobian");
  return PHYS_OK;
}

phys_status phys_arm_mass_matrix(const phys_arm *arm, const double *q, double payload_mass, const double offset[3],
                                 double *mass_matrix, char *msg, size_t size) {
  double inverse[N_MAX * N_MAX], jacobian[3 * N_MAX], point[3];
  if (!(isfinite(payload_mass) && payload_mass >= 0) || !offset || !all_finite(offset, 3) || !mass_matrix)
    return err_set(msg, size, PHYS_ERR_INVALID, "the payload must be >= 0 kg at a finite offset");
  phys_status st = dynamics(arm, q, payload_mass, offset, inverse, jacobian, point, NULL, msg, size);
  if (st != PHYS_OK) return st;
  if (!spd_inverse(inverse, arm->joint_count, mass_matrix))
    return err_set(msg, size, PHYS_ERR_INVALID, "the inverse mass matrix is not positive definite");
  return PHYS_OK;
}

/* Fills the principal masses and directions from the mobility's eigen-decomposition (lambda descending). */
static void principal(const double values[3], const double vectors[9], double unbounded, phys_mass_result *r) {
  memcpy(r->principal_directions, vectors, sizeof r->principal_directions);
  for (int k = 0; k < 3; k++)
    r->principal_masses[k] = values[0] > 0 && values[k] > unbounded * values[0] ? 1.0 / values[k] : INFINITY;
}

phys_status phys_arm_apparent_mass(const phys_arm *arm, const double *q, const phys_mass_query *query,
                                   phys_mass_result *r, char *msg, size_t size) {
  double u[3];
  if (!arm || !q || !query || !r) return err_set(msg, size, PHYS_ERR_INVALID, "phys_arm_apparent_mass: missing argument");
  memset(r, 0, sizeof *r);
  phys_status st = check_query(query, u, msg, size);
  if (st != PHYS_OK) return st;
  double inverse[N_MAX * N_MAX], inverse_plus[N_MAX * N_MAX], plus[N_MAX * N_MAX];
  st = dynamics(arm, q, query->payload_mass, query->offset, inverse, r->jacobian, r->contact_point, r->tool_axis,
                msg, size);
  if (st != PHYS_OK) return st;
  int n = arm->joint_count;
  r->joint_count = n;
  memcpy(r->direction, u, sizeof u);
  for (int i = 0; i < n; i++)
    for (int k = i + 1; k < n; k++)
      inverse[i * n + k] = inverse[k * n + i] = 0.5 * (inverse[i * n + k] + inverse[k * n + i]);
  if (!spd_inverse(inverse, n, r->mass_matrix))
    return err_set(msg, size, PHYS_ERR_INVALID, "the mass matrix is not positive definite (does every joint move mass?)");
  /* M+ = M + diag(reflected rotor inertias): the rotors turn with their joints (gyroscopic coupling with the
   * carrying links neglected, as usual for high gear ratios). */
  memcpy(plus, r->mass_matrix, (size_t)(n * n) * sizeof plus[0]);
  for (int i = 0; query->use_rotors && i < n; i++) plus[i * n + i] += arm->joints[i].rotor_inertia;
  if (!spd_inverse(plus, n, inverse_plus))
    return err_set(msg, size, PHYS_ERR_INVALID, "the mass matrix with rotors is not positive definite");

  double links[9], all[9], values[3], vectors[9];
  mobility(r->jacobian, inverse, n, links);
  mobility(r->jacobian, inverse_plus, n, all);
  sym3_eigen(all, values, vectors);
  r->rank = n < 3 ? n : 3;
  principal(values, vectors, query->unbounded_ratio, r);
  double s_links = quadratic(links, u), s_all = quadratic(all, u);
  if (values[0] > 0 && values[r->rank - 1] < query->singular_ratio * values[0])
    r->warnings |= PHYS_MASS_WARN_POSE_SINGULAR;
  /* M+ >= M, so s_links >= s_all: the test on s_all covers both. */
  if (!(values[0] > 0) || !(s_all > query->unbounded_ratio * values[0]) || !(s_links > 0)) {
    r->warnings |= PHYS_MASS_WARN_UNBOUNDED;
    r->apparent_mass = r->link_mass = r->drive_mass = INFINITY;
    return PHYS_OK;
  }
  if (s_all < query->singular_ratio * values[0]) r->warnings |= PHYS_MASS_WARN_DIRECTION_HEAVY;
  r->link_mass = 1.0 / s_links;
  r->apparent_mass = 1.0 / s_all;
  r->drive_mass = r->apparent_mass - r->link_mass;
  if (fabs(r->drive_mass) <= 1e-12 * r->apparent_mass) r->drive_mass = 0.0; /* rounding when there are no rotors */
  return PHYS_OK;
}
