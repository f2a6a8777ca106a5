/* physics/robot_mass.h: the apparent mass of a serial robot arm at a contact point (Khatib's operational-space
 * inertia), for the two-mass robot of the impact model (design.md §3, seed Section 3).
 *
 * For a unit direction u at the contact point, with the joint-space mass matrix M and the translational
 * Jacobian J of that point (v = J q'), the mass the robot shows along u is
 *
 *   m(u) = 1 / (u^T J M^-1 J^T u)          (Khatib 1995; Lambda^-1 = J M^-1 J^T is the 3x3 "mobility")
 *
 *   m_L = m(u) with M   = the links and the payload (the link side of the two-mass model)
 *   m_R = m(u) with M+  = M + diag(reflected rotor inertias) (links, payload and drives)
 *   m_D = m_R - m_L    (the drive side, seed Eq. 3.1)
 *
 * M^-1 and J come from Bullet (btMultiBody, Featherstone's articulated-body algorithm) in world_bullet.cpp;
 * the rest (rotor inertias, the projection, singularity checks) is plain C in robot_mass.c.
 *
 * Frames. An arm is a chain of joints from a fixed base. Joint i has a fixed joint frame in the frame of the
 * link before it (the base for the first joint); it turns about (revolute) or slides along (prismatic) that
 * frame's z axis through its origin, and link i's frame is the joint frame so moved (URDF's convention). Link
 * i's centre of mass and inertia are given in link i's frame. Standard Denavit-Hartenberg parameters are
 * converted to this form by phys_arm_from_dh(), URDF joints with arbitrary axes by phys_arm_from_axes().
 * All quantities are SI; rotations are row-major 3x3 matrices whose columns are the child frame's axes in
 * the parent frame.
 *
 * Singular poses. Where J loses rank, u^T Lambda^-1 u -> 0 along some direction and the apparent mass grows
 * without bound. phys_arm_apparent_mass() flags poses and directions close to that (warning bits) and
 * reports INFINITY, never a huge finite number or NaN, where the mobility along u is numerically zero.
 */
#ifndef PHYS_ROBOT_MASS_H
#define PHYS_ROBOT_MASS_H

#include <stddef.h>

#include "physics/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most joints of an arm. */
#define PHYS_ARM_MAX_JOINTS 8

/* How a joint moves its link. */
typedef enum {
  PHYS_JOINT_REVOLUTE = 0,  /* turns about the joint frame's z axis; position in rad */
  PHYS_JOINT_PRISMATIC = 1  /* slides along the joint frame's z axis; position in m */
} phys_joint_kind;

/* A rigid transform of a child frame in a parent frame. */
typedef struct {
  double rotation[9]; /* row-major; column j is the child's j-th axis in the parent frame */
  double origin[3];   /* [m] the child's origin in the parent frame */
} phys_frame;

/* One joint of an arm and the link it moves. */
typedef struct {
  phys_joint_kind kind;
  phys_frame joint;     /* the joint frame in the previous link's frame (the base for joint 0) */
  double mass;          /* [kg] of the link, > 0 */
  double com[3];        /* [m] centre of mass in the link frame */
  double inertia[6];    /* [kg m^2] inertia tensor about the centre of mass in link axes: xx, yy, zz, xy, xz,
                           yz (tensor entries as in URDF, so xy = -integral of x y dm) */
  double rotor_inertia; /* reflected drive inertia felt at the joint (gear ratio^2 x rotor), >= 0:
                           [kg m^2] for a revolute joint, [kg] for a prismatic one */
} phys_arm_joint;

/* A serial arm on a fixed base. Build with phys_arm_from_dh() or fill by hand, then phys_arm_check(). */
typedef struct {
  int joint_count;                           /* 1 ... PHYS_ARM_MAX_JOINTS */
  phys_arm_joint joints[PHYS_ARM_MAX_JOINTS];
  phys_frame flange;                         /* the tool flange in the last link's frame */
} phys_arm;

/* One joint in standard Denavit-Hartenberg form: link i's DH frame is the previous one times
 * Rz(theta) Tz(d) Tx(a) Rx(alpha), where a revolute joint adds its position to theta and a prismatic one
 * to d. Centre of mass and inertia are in DH frame i (at the link's far end), as Universal Robots publish
 * them. */
typedef struct {
  phys_joint_kind kind;
  double d, a, alpha, theta; /* [m], [m], [rad], [rad]; theta is the offset at joint position 0 */
  double mass;               /* [kg] */
  double com[3];             /* [m] in DH frame i */
  double inertia[6];         /* [kg m^2] about the centre of mass, DH frame i axes: xx, yy, zz, xy, xz, yz */
  double rotor_inertia;      /* as in phys_arm_joint */
} phys_dh_joint;

/* A rigid body's mass properties in some frame. */
typedef struct {
  double mass;       /* [kg], >= 0 */
  double com[3];     /* [m] centre of mass */
  double inertia[6]; /* [kg m^2] about the centre of mass in the frame's axes: xx, yy, zz, xy, xz, yz (URDF's
                        tensor entries) */
} phys_rigid_body;

/* One joint with an arbitrary axis, as a URDF gives it, and the link it moves. */
typedef struct {
  phys_joint_kind kind;
  phys_frame origin;     /* the joint frame in the previous link's frame (the base for joint 0) */
  double axis[3];        /* the axis in the joint frame it turns about or slides along (normalised here) */
  phys_rigid_body link;  /* the link in its own frame (the joint frame moved by the joint), mass > 0 */
  double rotor_inertia;  /* as in phys_arm_joint */
} phys_axis_joint;

/* Sets *frame to the identity. frame must not be NULL. */
void phys_frame_identity(phys_frame *frame);

/* *out = a * b: frame b (given in a's child frame) in a's parent frame. out may alias a or b. */
void phys_frame_compose(const phys_frame *a, const phys_frame *b, phys_frame *out);

/* Adds `part`, whose properties are given in frame `where` (a frame in sum's frame), to *sum: masses add,
 * the centre of mass is their weighted mean, and the inertia about it follows the parallel-axis theorem.
 * A part of mass 0 changes nothing. No pointer may be NULL. */
void phys_rigid_body_add(phys_rigid_body *sum, const phys_rigid_body *part, const phys_frame *where);

/* Sets *frame from a URDF origin: translation xyz [m] and fixed-axis roll, pitch, yaw [rad], i.e. the
 * rotation Rz(yaw) Ry(pitch) Rx(roll). No pointer may be NULL. */
void phys_frame_from_xyz_rpy(const double xyz[3], const double rpy[3], phys_frame *frame);

/* Builds *arm from `count` DH joints (the flange is DH frame `count`). Returns PHYS_OK, or
 * PHYS_ERR_INVALID with one line in msg (may be NULL) when count is out of range. */
phys_status phys_arm_from_dh(const phys_dh_joint *dh, int count, phys_arm *arm, char *msg, size_t msg_size);

/* Builds *arm from `count` joints with arbitrary axes (URDF form) and the flange in the last link's frame.
 * Each axis a is folded exactly into its joint frame: the joint frame becomes origin * R with R z = a, and
 * the link after it is expressed in axes turned by R (its centre of mass, inertia, the next joint's origin
 * or the flange), so the arm is the same body turning about its frame's z axis. Returns PHYS_OK, or
 * PHYS_ERR_INVALID with one line in msg (may be NULL) when count is out of range or an axis is zero or not
 * finite. */
phys_status phys_arm_from_axes(const phys_axis_joint *joints, int count, const phys_frame *flange, phys_arm *arm,
                               char *msg, size_t msg_size);

/* 1 when the tensor (xx, yy, zz, xy, xz, yz) [kg m^2] is a rigid body's inertia: finite, positive
 * semi-definite, and its principal moments obey the triangle inequality (up to rounding); else 0. */
int phys_inertia_is_physical(const double inertia[6]);

/* Checks an arm: joint count, kinds, finite values, proper rotations, positive masses, physical inertia
 * tensors (positive semi-definite, triangle inequality), rotor inertias >= 0. Returns PHYS_OK or
 * PHYS_ERR_INVALID with one line in msg (may be NULL) naming the joint and value. */
phys_status phys_arm_check(const phys_arm *arm, char *msg, size_t msg_size);

/* What to compute at a pose. Fill with phys_mass_query_default(), then set direction and payload. */
typedef struct {
  double payload_mass;     /* [kg] payload and impactor, a point mass at the contact point; >= 0 */
  double offset[3];        /* [m] the contact point (and the payload) in the flange frame */
  double direction[3];     /* the direction of motion at contact in the base frame; normalised here, its
                              sign does not matter; not zero */
  int use_rotors;          /* 1: m_R includes the joints' rotor inertias (default); 0: m_R = m_L */
  double singular_ratio;   /* warn when a mobility falls below this fraction of the largest one (a mass
                              that many times the lightest principal mass); default 1e-2 */
  double unbounded_ratio;  /* report INFINITY below this fraction (numerically no mobility); default 1e-10 */
} phys_mass_query;

/* Warning bits of a phys_mass_result. */
enum {
  PHYS_MASS_WARN_POSE_SINGULAR = 1 << 0, /* the pose is near a singularity: along the heaviest principal
                                            direction the mass is 1/singular_ratio times the lightest or more */
  PHYS_MASS_WARN_DIRECTION_HEAVY = 1 << 1, /* along u the mass is 1/singular_ratio times the lightest
                                              principal mass or more, and grows without bound as the pose
                                              approaches the singularity */
  PHYS_MASS_WARN_UNBOUNDED = 1 << 2      /* the arm cannot move the contact point along u at this pose: the
                                            masses along u are reported as INFINITY */
};
#define PHYS_MASS_WARN_COUNT 3

/* The apparent masses at one pose. */
typedef struct {
  double apparent_mass;           /* m_R [kg] along u: links, payload, rotors (INFINITY: unbounded) */
  double link_mass;               /* m_L [kg] along u: links and payload only (INFINITY: unbounded) */
  double drive_mass;              /* m_D = m_R - m_L [kg] (INFINITY when unbounded) */
  double direction[3];            /* u, normalised */
  double contact_point[3];        /* [m] in the base frame */
  double tool_axis[3];            /* the flange's z axis in the base frame */
  double principal_masses[3];     /* [kg] of links, payload and rotors along the principal directions of
                                     Lambda^-1, lightest first; INFINITY where the mobility is numerically 0 */
  double principal_directions[9]; /* row-major; column k is the direction of principal_masses[k] */
  int rank;                       /* translational directions the arm can span: min(3, joints) */
  int warnings;                   /* PHYS_MASS_WARN_* bits */
  int joint_count;
  double mass_matrix[PHYS_ARM_MAX_JOINTS * PHYS_ARM_MAX_JOINTS]; /* M (links and payload), row-major */
  double jacobian[3 * PHYS_ARM_MAX_JOINTS];                      /* J of the contact point, row-major 3 x n */
} phys_mass_result;

/* Fills *query with the defaults: no payload, contact at the flange, direction (0, 0, -1), rotors on,
 * singular_ratio 1e-2, unbounded_ratio 1e-10. query must not be NULL. */
void phys_mass_query_default(phys_mass_query *query);

/* The apparent masses m_R, m_L, m_D of `arm` at joint positions q (arm->joint_count values, rad or m)
 * along query->direction, with principal masses and warnings, into *result. Returns PHYS_OK,
 * PHYS_ERR_INVALID (arm, q or query out of range; a mass matrix that is not positive definite) or
 * PHYS_ERR_ENGINE, with one line in msg (may be NULL). No pointer but msg may be NULL. */
phys_status phys_arm_apparent_mass(const phys_arm *arm, const double *q, const phys_mass_query *query,
                                   phys_mass_result *result, char *msg, size_t msg_size);

/* The joint-space mass matrix M of the links and a payload point mass [kg] at `offset` [m] in the flange
 * frame (no rotor inertias), row-major n x n into mass_matrix, from Bullet's M^-1. Returns a status as
 * phys_arm_apparent_mass(); msg may be NULL. */
phys_status phys_arm_mass_matrix(const phys_arm *arm, const double *q, double payload_mass, const double offset[3],
                                 double *mass_matrix, char *msg, size_t msg_size);

/* The warning's name for output ("pose_singular", "direction_heavy", "unbounded"), "unknown" for others. */
const char *phys_mass_warning_name(int warning);

/* --- Bullet (world_bullet.cpp) --------------------------------------------------------------------- */

/* At joint positions q, builds `arm` as a fixed-base btMultiBody with a payload point mass [kg] at `offset`
 * (flange frame) merged into the last link, and computes with Bullet: the inverse joint-space mass matrix
 * (links and payload, no rotors), row-major n x n into inverse_mass; the translational Jacobian of the
 * contact point (flange + offset), row-major 3 x n into jacobian; the contact point and the flange's z
 * axis in the base frame into point and tool_axis. tool_axis may be NULL. The arm must have passed
 * phys_arm_check(). Returns PHYS_OK, PHYS_ERR_NOMEM or PHYS_ERR_ENGINE with one line in msg (may be NULL). */
phys_status phys_arm_bullet_dynamics(const phys_arm *arm, const double *q, double payload_mass,
                                     const double offset[3], double *inverse_mass, double *jacobian,
                                     double point[3], double tool_axis[3], char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif

#endif
