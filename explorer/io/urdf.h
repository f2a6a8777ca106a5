/* explorer/io/urdf.h: a robot arm from its URDF (the ROS robot description), read with libxml2.
 *
 * What is read: the <robot>'s <link>s with their <inertial> (origin xyz/rpy, mass, the six entries of the
 * inertia tensor about the centre of mass in the inertial frame's axes) and its <joint>s (type, parent,
 * child, origin xyz/rpy, axis, limit lower/upper). <visual>, <collision>, <material>, <gazebo>,
 * <transmission> and the like are ignored. Values are URDF's SI numbers (m, rad, kg, kg m^2): a number
 * with a unit ("0.1m", "90deg") or a xacro expression ("${pi/2}") is an error.
 *
 * What is built: the chain of movable joints (revolute, continuous, prismatic) from base_link down to
 * tool_link as a phys_arm (physics/robot_mass.h). Link k of the arm is every link that moves rigidly with
 * joint k: the child of joint k and all links hanging from it through fixed joints, merged (masses, centres
 * of mass and inertias combined by the parallel-axis theorem), and also links hanging from it through
 * movable joints that are not on the chain (gripper fingers, say), which are held at position 0 ("locked")
 * and counted in urdf_robot.locked_joints. The base link and everything fixed to it, above it or beside it
 * is the fixed base. Each joint's axis is folded into its frame (phys_arm_from_axes), exactly. The flange of
 * the arm is tool_link's frame.
 *
 * A link without <inertial> is a massless frame (tool0, flange); a link with one must give a positive mass
 * and a rigid body's inertia tensor. Errors, each one line "FILE:LINE: problem" (LINE 0 when no element is
 * at fault): not XML or not a <robot>; a link or joint without a name or with a name used twice; an
 * <inertial> without <mass> or <inertia>, a mass <= 0, a tensor that is not positive semi-definite or breaks
 * the triangle inequality; a malformed number; a joint whose parent or child is no link, a link with two
 * parent joints or joints in a loop (a closed chain: URDF describes trees); floating and planar joints (on
 * the chain or moving with it) and <mimic> joints on the chain (not supported, and said so); a base or tool
 * link that does not exist, a tool link not below the base, no movable joint between them, more than
 * PHYS_ARM_MAX_JOINTS; a moving link of no mass; a file over options.max_bytes.
 */
#ifndef EXPLORER_URDF_H
#define EXPLORER_URDF_H

#include <stddef.h>

#include "physics/robot_mass.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status of a read; 0 is success. The command line exits 2 on every error but URDF_ERR_NOMEM. */
typedef enum {
  URDF_OK = 0,
  URDF_ERR_OPEN = 1,        /* the file cannot be opened or read, or is larger than options.max_bytes */
  URDF_ERR_XML = 2,         /* not well-formed XML, or its root is not <robot>                      */
  URDF_ERR_INVALID = 3,     /* an element or value the format does not allow (see above)            */
  URDF_ERR_UNSUPPORTED = 4, /* valid URDF this reader does not support: floating, planar, mimic      */
  URDF_ERR_CHAIN = 5,       /* no chain from base to tool: missing link, closed chain, not below     */
  URDF_ERR_NOMEM = 6        /* an allocation failed                                                  */
} urdf_status;

/* The default of options.max_bytes: far above any robot description (meshes are separate files). */
#define URDF_MAX_BYTES ((size_t)32 << 20)
/* Most links and most joints a file may have. */
#define URDF_MAX_ELEMENTS 10000
/* Longest name kept in urdf_robot (longer ones are cut). */
#define URDF_NAME_SIZE 96

/* Which chain to read. Fill with urdf_options_default(), then name the links. */
typedef struct {
  const char *base_link; /* the fixed base (required) */
  const char *tool_link; /* the tool flange: the arm's flange frame (required) */
  size_t max_bytes;      /* 0: URDF_MAX_BYTES */
} urdf_options;

/* A movable joint of the chain. */
typedef struct {
  char name[URDF_NAME_SIZE];
  phys_joint_kind kind;  /* revolute (also continuous) or prismatic */
  int limited;           /* 1: lower and upper bound the position (revolute, prismatic with <limit>) */
  double lower, upper;   /* [rad] or [m]; -INFINITY, INFINITY when not limited */
} urdf_joint;

/* What a read built. */
typedef struct {
  char name[URDF_NAME_SIZE];                /* the <robot name> */
  phys_arm arm;                             /* rotor inertias 0 (no URDF holds them) */
  urdf_joint joints[PHYS_ARM_MAX_JOINTS];   /* arm.joint_count of them, base to tool */
  int link_count;                           /* <link>s in the file */
  int merged_links;                         /* links merged into a moving link through fixed joints */
  int locked_joints;                        /* movable joints off the chain, held at position 0 */
  double moving_mass;                       /* [kg] of the moving links (the arm's links, no payload) */
} urdf_robot;

/* The defaults: no link names, URDF_MAX_BYTES. */
urdf_options urdf_options_default(void);

/* Reads the URDF file `path` and builds the chain options names into *robot. Returns URDF_OK, or a status
 * with one line "PATH:LINE: problem" in msg (may be NULL) and *robot zeroed. No other pointer may be NULL. */
urdf_status urdf_read_file(const char *path, const urdf_options *options, urdf_robot *robot, char *msg,
                           size_t msg_size);

/* As urdf_read_file, from `size` bytes in memory; `name` is the file name the messages give. */
urdf_status urdf_read_memory(const char *data, size_t size, const char *name, const urdf_options *options,
                             urdf_robot *robot, char *msg, size_t msg_size);

/* The index of the first of the arm's joint positions q [rad or m] outside its joint's limits (with a
 * tolerance of 1e-9), or -1 when all are within. Neither pointer may be NULL. */
int urdf_outside_limits(const urdf_robot *robot, const double *q);

#ifdef __cplusplus
}
#endif

#endif
