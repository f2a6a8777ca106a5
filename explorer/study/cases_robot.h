/* explorer/study/cases_robot.h: the robots of the test plan (robots.yaml): limits, payloads with the
 * two-mass parameters at the contact point, and public kinematic data. The loader checks the schema and
 * reports one line "FILE:LINE:COLUMN: message" (cases_status.h); no function here exits the process. */
#ifndef EXPLORER_CASES_ROBOT_H
#define EXPLORER_CASES_ROBOT_H

#include <stddef.h>

#include "explorer/study/cases_types.h"
#include "physics/robot_mass.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loads the robots of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_robots(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Frees the set's robots and their file's path, and zeroes them (cases_free() frees all). */
void cases_free_robots(cases_set *set);

/* The robot named `name` or one of its aliases (case-insensitive), or NULL (also when name is NULL). */
const cases_robot *cases_find_robot(const cases_set *set, const char *name);

/* Builds the robot's arm (physics/robot_mass.h) from its kinematics, centres of mass, inertias and rotor
 * inertias (0 where the file gives none; see has_rotor_inertias). Returns CASES_OK, or CASES_ERR_INVALID
 * with one line in msg (may be NULL) saying what the robot lacks or which value the physics rejects.
 * Neither robot nor arm may be NULL. */
cases_status cases_robot_arm(const cases_robot *robot, phys_arm *arm, char *msg, size_t msg_size);

/* The robot's payload of `mass` [kg] (within 1 g), or NULL. */
const cases_payload *cases_find_payload(const cases_robot *robot, double mass);

/* Sets the safety stop of *model from the robot: its force threshold and, when the file gives them, the
 * stop drive's cycle, reaction, braking and force limit (else the physics defaults stay). */
void cases_robot_apply_stop(const cases_robot *robot, phys_model *model);

#ifdef __cplusplus
}
#endif

#endif
