/* explorer/study/robot_payload.c: m_L, m_D, c_T of any payload - the robot file's pinned values, or the
 * kinematics with the robot's calibrated payload model (robot_payload.h). */
#include "explorer/study/robot_payload.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/study/case_file.h"
#include "explorer/study/cases_robot.h"
#include "physics/robot_mass.h"

cases_status cases_robot_khatib(const cases_robot *robot, double payload_kg, double rotor_factor,
                                double *link_mass, double *drive_mass, char *msg, size_t msg_size) {
  const cases_kinematics *k = &robot->kinematics;
  phys_arm arm;
  if (cases_robot_arm(robot, &arm, msg, msg_size) != CASES_OK) return CASES_ERR_INVALID;
  for (int i = 0; i < arm.joint_count; i++) arm.joints[i].rotor_inertia *= rotor_factor;
  phys_mass_query q;
  phys_mass_query_default(&q);
  q.payload_mass = payload_kg;
  if (k->has_tool_offset) memcpy(q.offset, k->tool_offset, sizeof q.offset);
  phys_mass_result r;
  /* a first pass finds the tool axis at the pose: the impactor's axis, the direction of the impact */
  if (phys_arm_apparent_mass(&arm, robot->joint_configuration, &q, &r, msg, msg_size) != PHYS_OK)
    return CASES_ERR_INVALID;
  memcpy(q.direction, r.tool_axis, sizeof q.direction);
  if (phys_arm_apparent_mass(&arm, robot->joint_configuration, &q, &r, msg, msg_size) != PHYS_OK)
    return CASES_ERR_INVALID;
  if (r.warnings || !isfinite(r.apparent_mass) || !isfinite(r.link_mass))
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                   "%s: the apparent mass at its joint configuration is near a singular pose", robot->name);
  *link_mass = r.link_mass;
  *drive_mass = r.drive_mass;
  return CASES_OK;
}

/* The words of a computed payload's basis: where m_L, m_D and c_T come from. */
static char *computed_basis(const cases_robot *robot, double pure_drive_mass) {
  const cases_payload_model *m = &robot->payload_model;
  const char *fmt = "from the kinematics (robots.yaml payload_model; not pinned in the payload table): m_L = "
                    "Khatib's link-side apparent mass along the tool axis at the joint configuration with the "
                    "payload at the contact offset (`pfmd-explorer mass`); m_D = Khatib's drive side with the "
                    "rotor inertias x %g (%.3f kg with them as given): %s; c_T = %g N/mm: %s";
  int n = snprintf(NULL, 0, fmt, m->rotor_inertia_factor, pure_drive_mass, m->rotor_inertia_factor_basis,
                   m->joint_stiffness / N_PER_MM, m->joint_stiffness_basis);
  char *text = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (text)
    snprintf(text, (size_t)n + 1, fmt, m->rotor_inertia_factor, pure_drive_mass, m->rotor_inertia_factor_basis,
             m->joint_stiffness / N_PER_MM, m->joint_stiffness_basis);
  return text;
}

/* "3.6, 6.9, 10.2": the pinned payload masses, for messages. */
static const char *pinned_list(const cases_robot *r, char *buf, size_t size) {
  buf[0] = '\0';
  for (size_t i = 0; i < r->payload_count; i++) {
    size_t used = strlen(buf);
    snprintf(buf + used, size - used, "%s%g", i ? ", " : "", r->payloads[i].mass);
  }
  return buf;
}

cases_status cases_robot_two_mass(const cases_robot *robot, double payload_kg, cases_payload *out, char *msg,
                                  size_t msg_size) {
  memset(out, 0, sizeof *out);
  if (!(payload_kg >= 0) || !isfinite(payload_kg))
    return err_set(msg, msg_size, CASES_ERR_INVALID, "a payload must be >= 0 kg, not %g kg", payload_kg);
  const cases_payload *pinned = cases_find_payload(robot, payload_kg);
  if (pinned) {
    *out = *pinned;
  } else {
    const cases_payload_model *m = &robot->payload_model;
    char list[160];
    if (!m->given)
      return err_set(msg, msg_size, CASES_ERR_INVALID,
                     "robot %s pins only the payloads %s kg and has no payload_model in the robots file to "
                     "compute %g kg from its kinematics", robot->name, pinned_list(robot, list, sizeof list),
                     payload_kg);
    double link = 0, drive = 0, pure_link = 0, pure_drive = 0;
    if (cases_robot_khatib(robot, payload_kg, m->rotor_inertia_factor, &link, &drive, msg, msg_size) != CASES_OK ||
        cases_robot_khatib(robot, payload_kg, 1.0, &pure_link, &pure_drive, msg, msg_size) != CASES_OK)
      return CASES_ERR_INVALID;
    out->mass = payload_kg;
    out->percent_of_rated = 100.0 * payload_kg / robot->rated_payload;
    out->link_mass = link;
    out->drive_mass = drive;
    out->joint_stiffness = m->joint_stiffness;
    out->from_kinematics = 1;
    out->loc = robot->loc;
    out->basis = computed_basis(robot, pure_drive);
    if (!out->basis) return err_set(msg, msg_size, CASES_ERR_NOMEM, "out of memory");
  }
  out->above_rated = payload_kg > robot->rated_payload;
  return CASES_OK;
}

void cases_two_mass_free(cases_payload *p) {
  if (p->from_kinematics) free(p->basis);
  p->basis = NULL;
}
