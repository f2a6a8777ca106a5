/* explorer/study/robot_payload.h: the two-mass parameters (m_L, m_D, c_T) of a robot carrying any payload -
 * the ONE definition `mass`, `simulate` and `sweep` use, so the three agree.
 *
 * A payload pinned in robots.yaml's `payloads:` table (within 1 g) takes the table's values. Any other
 * payload takes them from the robot's `payload_model:`: m_L = Khatib's link-side apparent mass along the
 * tool axis at the robot's joint configuration, the payload a point mass at the contact offset
 * (physics/robot_mass.h, what `pfmd-explorer mass` computes); m_D = Khatib's drive side m_R - m_L with the
 * reflected rotor inertias times the model's calibrated factor; c_T = the model's value. Negative payloads
 * are refused; payloads above the rated one are computed and flagged (above_rated). */
#ifndef EXPLORER_ROBOT_PAYLOAD_H
#define EXPLORER_ROBOT_PAYLOAD_H

#include <stddef.h>

#include "explorer/study/cases_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Khatib's m_L and m_D [kg] of `robot` carrying payload_kg at its joint configuration and contact offset,
 * along the tool axis, with the rotor inertias times rotor_factor (1: as robots.yaml gives them). Returns
 * CASES_OK, or CASES_ERR_INVALID with one line in msg (may be NULL): no kinematics, a singular pose. */
cases_status cases_robot_khatib(const cases_robot *robot, double payload_kg, double rotor_factor,
                                double *link_mass, double *drive_mass, char *msg, size_t msg_size);

/* Fills *out with the two-mass parameters of `robot` carrying payload_kg: the pinned payload's copy, or one
 * computed from the payload model (from_kinematics 1, basis a malloc'd text saying how: free it with
 * cases_two_mass_free). Returns CASES_OK; CASES_ERR_INVALID with one line in msg (may be NULL) for a
 * negative payload or an unpinned one on a robot without payload_model; CASES_ERR_NOMEM. */
cases_status cases_robot_two_mass(const cases_robot *robot, double payload_kg, cases_payload *out, char *msg,
                                  size_t msg_size);

/* Frees what cases_robot_two_mass allocated in *p (nothing for a pinned payload) and zeroes its basis. */
void cases_two_mass_free(cases_payload *p);

#ifdef __cplusplus
}
#endif

#endif
