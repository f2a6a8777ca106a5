/* explorer/study/scenario.h: one simulation of a study — a combination of cases/ at one speed — as the
 * physics model and device it runs with, and the key that identifies it in the results store. */
#ifndef EXPLORER_SCENARIO_H
#define EXPLORER_SCENARIO_H

#include <stddef.h>

#include "explorer/study/cases.h"
#include "physics/device.h"
#include "physics/model.h"

/* Longest scenario or configuration key, with its terminating NUL. */
#define SCENARIO_KEY_SIZE 192

/* Fills *model and *device for `comb` at `speed` [m/s] (drive mode from `drive`): the payload's masses
 * and joint, the body area's spring and pad, the device's bumper, friction and recording. */
void scenario_model(const cases_combination *comb, double speed, phys_drive_mode drive, phys_model *model,
                    phys_device *device);

/* m_L and m_D [kg] of combination c from its robot's kinematics (Khatib) at the robot's joint
 * configuration: the payload at the robot's tool offset, along the tool axis, rotor inertias on.
 * Returns 0, or -1 with one line in msg (no kinematics, or a singular pose). */
int scenario_kinematic_masses(const cases_combination *c, double *link_mass, double *drive_mass, char *msg,
                              size_t msg_size);

/* Writes the configuration key of `comb` (robot, payload, device, body area, free mass) into key. */
void scenario_config_key(const cases_combination *comb, char key[SCENARIO_KEY_SIZE]);

/* Writes the scenario key of `comb` at `speed` [m/s]: the configuration key and the speed in mm/s. The
 * speed is rounded to 1e-6 mm/s, so equal study speeds give equal keys. */
void scenario_key(const cases_combination *comb, double speed, char key[SCENARIO_KEY_SIZE]);

#endif
