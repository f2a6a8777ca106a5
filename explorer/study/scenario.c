/* explorer/study/scenario.c: from cases/ to the physics model of one simulation. */
#include "explorer/study/scenario.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "physics/robot_mass.h"

void scenario_model(const cases_combination *c, double speed, phys_drive_mode drive, phys_model *m,
                    phys_device *d) {
  phys_model_default(m);
  m->link_mass = c->payload->link_mass;
  m->drive_mass = c->payload->drive_mass;
  m->joint_stiffness = c->payload->joint_stiffness;
  m->speed = speed;
  m->drive = drive;
  m->force_threshold = c->robot->force_threshold;
  m->spring_stiffness = c->body_area->pfmd_spring;
  if (c->body_area->pfmd_material) {
    m->pad_law = c->body_area->pfmd_material->pad_law;
    m->pad_stiffness = c->body_area->pfmd_material->stiffness;
    m->pad_damping = c->body_area->pfmd_material->damping;
  }
  m->bumper_mass = c->device->bumper_mass;
  m->free_mass = c->free_mass;
  m->guide_friction = c->free_mass > 0 ? c->device->guide_friction : 0;
  phys_device_default(d);
  d->sample_rate = c->device->sample_rate;
  d->range_max = c->device->range_max;
  d->noise_std = c->device->noise_std;
}

void scenario_config_key(const cases_combination *c, char key[SCENARIO_KEY_SIZE]) {
  snprintf(key, SCENARIO_KEY_SIZE, "%s|%.6g kg|%s|area %d|free %.6g kg", c->robot->name, c->payload->mass,
           c->device->name, c->body_area->id, c->free_mass);
}

void scenario_key(const cases_combination *c, double speed, char key[SCENARIO_KEY_SIZE]) {
  char config[SCENARIO_KEY_SIZE];
  scenario_config_key(c, config);
  snprintf(key, SCENARIO_KEY_SIZE, "%.120s|%.6f mm/s", config, speed * 1e3);
}

int scenario_kinematic_masses(const cases_combination *c, double *link_mass, double *drive_mass, char *msg,
                              size_t size) {
  const cases_kinematics *k = &c->robot->kinematics;
  phys_arm arm;
  if (cases_robot_arm(c->robot, &arm, msg, size) != CASES_OK) return -1;
  phys_mass_query q;
  phys_mass_query_default(&q);
  q.payload_mass = c->payload->mass;
  if (k->has_tool_offset) memcpy(q.offset, k->tool_offset, sizeof q.offset);
  phys_mass_result r;
  /* a first pass finds the tool axis at the pose: the impactor's axis, the direction of the impact */
  if (phys_arm_apparent_mass(&arm, c->robot->joint_configuration, &q, &r, msg, size) != PHYS_OK) return -1;
  memcpy(q.direction, r.tool_axis, sizeof q.direction);
  if (phys_arm_apparent_mass(&arm, c->robot->joint_configuration, &q, &r, msg, size) != PHYS_OK) return -1;
  if (r.warnings || !isfinite(r.apparent_mass) || !isfinite(r.link_mass)) {
    snprintf(msg, size, "%s: the apparent mass at its joint configuration is near a singular pose", c->robot->name);
    return -1;
  }
  *link_mass = r.link_mass;
  *drive_mass = r.drive_mass;
  return 0;
}
