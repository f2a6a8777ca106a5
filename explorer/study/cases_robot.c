/* explorer/study/cases_robot.c: robots.yaml - robots, their payloads with the two-mass parameters, and
 * their public kinematic data, from which cases_robot_arm() builds the arm physics/robot_mass.h takes. */
#include "explorer/study/cases_robot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "explorer/study/case_file.h"

/* Payloads closer than this [kg] are the same payload. */
#define PAYLOAD_MATCH_KG 1e-3
/* A payload's stated percentage may differ from mass / rated by this many percentage points. */
#define PERCENT_TOLERANCE 1.0

static const ydoc_range ANGLE_DEG = {-360.0, 360.0, 0};
static const ydoc_range ANGLE_RAD = {-2.0 * 3.14159265358979323846, 2.0 * 3.14159265358979323846, 0};

/* ------------------------------------------------------------------------------------------------ */
/* The schema                                                                                       */

static const ydoc_key ROBOT_FILE_KEYS[] = {{"robots", 1}, {NULL, 0}};
static const ydoc_key ROBOT_KEYS[] = {{"name", 1},
                                      {"aliases", 0},
                                      {"maker", 1},
                                      {"rated_payload_kg", 1},
                                      {"force_threshold_N", 1},
                                      {"speed_min_mm_s", 1},
                                      {"speed_max_mm_s", 1},
                                      {"joint_configuration_deg", 1},
                                      {"moving_mass_kg", 1},
                                      {"moving_mass_basis", 1},
                                      {"payloads", 1},
                                      {"kinematics", 0},
                                      {"stop_drive", 0},
                                      {"payload_model", 0},
                                      {NULL, 0}};
static const ydoc_key STOP_DRIVE_KEYS[] = {{"controller_cycle_ms", 1}, {"reaction_time_ms", 1},
                                          {"brake_deceleration_m_per_s2", 1}, {"drive_force_limit_N", 1},
                                          {"basis", 1}, {NULL, 0}};
static const ydoc_key PAYLOAD_KEYS[] = {{"mass_kg", 1},      {"percent_of_rated_payload", 1},
                                        {"link_mass_kg", 1}, {"drive_mass_kg", 1},
                                        {"joint_stiffness_N_per_mm", 1}, {"basis", 1},
                                        {NULL, 0}};
static const ydoc_key KINEMATICS_KEYS[] = {{"model", 1},
                                           {"source", 1},
                                           {"dh_d_m", 0},
                                           {"dh_a_m", 0},
                                           {"dh_alpha_deg", 0},
                                           {"dh_theta_offset_deg", 0},
                                           {"urdf_joint_xyz_m", 0},
                                           {"urdf_joint_rpy_rad", 0},
                                           {"link_masses_kg", 1},
                                           {"centres_of_mass_m", 0},
                                           {"inertias_kg_m2", 0},
                                           {"mass_properties_source", 0},
                                           {"rotor_inertias_kg_m2", 0},
                                           {"rotor_inertia_basis", 0},
                                           {"tool_offset_m", 0},
                                           {"tool_offset_basis", 0},
                                           {NULL, 0}};
/* A robot from a URDF file: the file gives joints, masses, centres of mass and inertias. */
static const ydoc_key URDF_KINEMATICS_KEYS[] = {{"model", 1},
                                                {"source", 1},
                                                {"urdf", 1},
                                                {"base_link", 1},
                                                {"tool_link", 1},
                                                {"rotor_inertias_kg_m2", 0},
                                                {"rotor_inertia_basis", 0},
                                                {"tool_offset_m", 0},
                                                {"tool_offset_basis", 0},
                                                {NULL, 0}};

/* ------------------------------------------------------------------------------------------------ */
/* Payloads                                                                                         */

/* Checks what relates a payload to its robot: m_L holds the payload, the percentage matches the mass. */
static cases_status check_payload(ydoc *c, const yaml_node_t *n, const cases_robot *r, const cases_payload *p) {
  if (p->link_mass <= p->mass)
    return ydoc_fail(c, ydoc_find(c, n, "link_mass_kg"),
                     "'link_mass_kg' (m_L, %g kg) includes the payload and must exceed mass_kg (%g kg)",
                     p->link_mass, p->mass);
  double percent = 100.0 * p->mass / r->rated_payload;
  if (fabs(percent - p->percent_of_rated) > PERCENT_TOLERANCE)
    return ydoc_fail(c, ydoc_find(c, n, "percent_of_rated_payload"),
                     "'percent_of_rated_payload' is %g %% but %g kg of the rated %g kg is %.1f %%",
                     p->percent_of_rated, p->mass, r->rated_payload, percent);
  return CASES_OK;
}

/* Reads payloads[i] of robot r (after its rated payload) and rejects a repeated mass. */
static cases_status parse_payload(ydoc *c, const yaml_node_t *n, cases_robot *r, size_t i) {
  cases_payload *p = &r->payloads[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a payload", PAYLOAD_KEYS));
  p->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_number(c, n, "mass_kg", &YDOC_NON_NEGATIVE, &p->mass));
  YDOC_TRY(ydoc_get_number(c, n, "percent_of_rated_payload", &YDOC_NON_NEGATIVE, &p->percent_of_rated));
  YDOC_TRY(ydoc_get_number(c, n, "link_mass_kg", &YDOC_POSITIVE, &p->link_mass));
  YDOC_TRY(ydoc_get_number(c, n, "drive_mass_kg", &YDOC_NON_NEGATIVE, &p->drive_mass));
  YDOC_TRY(ydoc_get_number(c, n, "joint_stiffness_N_per_mm", &YDOC_POSITIVE, &p->joint_stiffness));
  YDOC_TRY(ydoc_get_text(c, n, "basis", &p->basis));
  p->joint_stiffness *= N_PER_MM;
  YDOC_TRY(check_payload(c, n, r, p));
  for (size_t j = 0; j < i; j++)
    if (fabs(r->payloads[j].mass - p->mass) < PAYLOAD_MATCH_KG)
      return ydoc_fail(c, ydoc_find(c, n, "mass_kg"), "duplicate payload %g kg (first at line %d)", p->mass,
                       r->payloads[j].loc.line);
  return CASES_OK;
}

/* Reads a robot's non-empty payload list. */
static cases_status parse_payloads(ydoc *c, const yaml_node_t *seq, cases_robot *r) {
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, "payloads", sizeof *r->payloads, &mem, &r->payload_count));
  r->payloads = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "payloads"));
  for (size_t i = 0; i < r->payload_count; i++) YDOC_TRY(parse_payload(c, ydoc_list_item(c, seq, i), r, i));
  return CASES_OK;
}

static const ydoc_key PAYLOAD_MODEL_KEYS[] = {{"rotor_inertia_factor", 1}, {"rotor_inertia_factor_basis", 1},
                                              {"joint_stiffness_N_per_mm", 1}, {"joint_stiffness_basis", 1},
                                              {NULL, 0}};

/* Reads the optional `payload_model:` (after the kinematics): how payloads not in the table get m_L, m_D
 * and c_T. It needs kinematics with mass properties (Khatib's apparent mass). */
static cases_status parse_payload_model(ydoc *c, const yaml_node_t *n, cases_robot *r) {
  static const ydoc_range FACTOR = {0.0, 1000.0, 1};
  cases_payload_model *m = &r->payload_model;
  if (!n) return CASES_OK;
  YDOC_TRY(ydoc_check_mapping(c, n, "the payload model", PAYLOAD_MODEL_KEYS));
  if (!r->has_kinematics || !r->kinematics.has_mass_properties)
    return ydoc_fail(c, n, "'payload_model' computes m_L and m_D from the kinematics: the robot needs "
                           "'kinematics' with centres of mass and inertias");
  YDOC_TRY(ydoc_get_number(c, n, "rotor_inertia_factor", &FACTOR, &m->rotor_inertia_factor));
  YDOC_TRY(ydoc_get_text(c, n, "rotor_inertia_factor_basis", &m->rotor_inertia_factor_basis));
  YDOC_TRY(ydoc_get_number(c, n, "joint_stiffness_N_per_mm", &YDOC_POSITIVE, &m->joint_stiffness));
  YDOC_TRY(ydoc_get_text(c, n, "joint_stiffness_basis", &m->joint_stiffness_basis));
  m->joint_stiffness *= N_PER_MM;
  m->given = 1;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Kinematics                                                                                       */

/* Reads list `key` of `rows` lists of `cols` numbers in `r`, each times `scale`, into out[rows * cols]. */
static cases_status get_number_rows(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r,
                                    double scale, size_t rows, size_t cols, double *out) {
  char buf[80];
  const yaml_node_t *seq = ydoc_find(c, map, key);
  if (!seq) return CASES_OK;
  YDOC_TRY(ydoc_need_list(c, seq, key));
  if (ydoc_list_length(seq) != rows)
    return ydoc_fail(c, seq, "expected %zu rows for '%s' (one per joint), got %zu", rows, key, ydoc_list_length(seq));
  for (size_t i = 0; i < rows; i++) {
    const yaml_node_t *row = ydoc_list_item(c, seq, i);
    if (row->type != YAML_SEQUENCE_NODE)
      return ydoc_fail(c, row, "expected a list of %zu numbers for joint %zu of '%s', not %s", cols, i + 1, key,
                       ydoc_shape(row, buf, sizeof buf));
    if (ydoc_list_length(row) != cols)
      return ydoc_fail(c, row, "expected %zu values for joint %zu of '%s', got %zu", cols, i + 1, key,
                       ydoc_list_length(row));
    for (size_t j = 0; j < cols; j++) {
      YDOC_TRY(ydoc_number(c, ydoc_list_item(c, row, j), key, r, &out[i * cols + j]));
      out[i * cols + j] *= scale;
    }
  }
  return CASES_OK;
}

/* Reads the joint description: DH parameters (all three arrays, optional theta offsets) or URDF joint
 * origins (both arrays), not both. */
static cases_status parse_joint_frames(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  static const char *const dh_keys[] = {"dh_d_m", "dh_a_m", "dh_alpha_deg", NULL};
  static const char *const urdf_keys[] = {"urdf_joint_xyz_m", "urdf_joint_rpy_rad", NULL};
  int dh = ydoc_count_keys(c, n, dh_keys), urdf = ydoc_count_keys(c, n, urdf_keys);
  if (dh != 0 && dh != 3) return ydoc_fail(c, n, "give dh_d_m, dh_a_m and dh_alpha_deg together, or none of them");
  if (urdf == 1) return ydoc_fail(c, n, "give urdf_joint_xyz_m and urdf_joint_rpy_rad together, or neither");
  if (dh && urdf)
    return ydoc_fail(c, ydoc_find(c, n, "urdf_joint_xyz_m"),
                     "give the joints either as DH parameters (dh_*) or as URDF origins (urdf_*), not both");
  const yaml_node_t *offset = ydoc_find(c, n, "dh_theta_offset_deg");
  if (offset && !dh)
    return ydoc_fail(c, offset, "'dh_theta_offset_deg' needs the DH parameters dh_d_m, dh_a_m, dh_alpha_deg");
  k->has_dh = dh == 3;
  k->has_urdf = urdf == 2;
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_d_m", &YDOC_ANY_FINITE, 1.0, k->dh_d, CASES_JOINTS));
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_a_m", &YDOC_ANY_FINITE, 1.0, k->dh_a, CASES_JOINTS));
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_alpha_deg", &ANGLE_DEG, DEG, k->dh_alpha, CASES_JOINTS));
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_theta_offset_deg", &ANGLE_DEG, DEG, k->dh_theta_offset, CASES_JOINTS));
  YDOC_TRY(get_number_rows(c, n, "urdf_joint_xyz_m", &YDOC_ANY_FINITE, 1.0, CASES_JOINTS, 3, &k->urdf_xyz[0][0]));
  return get_number_rows(c, n, "urdf_joint_rpy_rad", &ANGLE_RAD, 1.0, CASES_JOINTS, 3, &k->urdf_rpy[0][0]);
}

/* Reads centres of mass and inertia tensors (with their source), which need a joint description to give
 * them a frame, and rejects a tensor no rigid body has. */
static cases_status parse_mass_properties(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  static const char *const keys[] = {"centres_of_mass_m", "inertias_kg_m2", "mass_properties_source", NULL};
  int given = ydoc_count_keys(c, n, keys);
  if (given == 0) return CASES_OK;
  if (given != 3)
    return ydoc_fail(c, n, "give centres_of_mass_m, inertias_kg_m2 and mass_properties_source together, or none");
  if (!k->has_dh && !k->has_urdf)
    return ydoc_fail(c, ydoc_find(c, n, "centres_of_mass_m"),
                     "centres of mass and inertias need the joints they are given in (dh_* or urdf_* keys)");
  k->has_mass_properties = 1;
  YDOC_TRY(get_number_rows(c, n, "centres_of_mass_m", &YDOC_ANY_FINITE, 1.0, CASES_JOINTS, 3,
                           &k->centres_of_mass[0][0]));
  YDOC_TRY(get_number_rows(c, n, "inertias_kg_m2", &YDOC_ANY_FINITE, 1.0, CASES_JOINTS, 6, &k->inertias[0][0]));
  const yaml_node_t *rows = ydoc_find(c, n, "inertias_kg_m2");
  for (size_t i = 0; i < CASES_JOINTS; i++)
    if (!phys_inertia_is_physical(k->inertias[i]))
      return ydoc_fail(c, ydoc_list_item(c, rows, i),
                       "inertia of link %zu is no rigid body's: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] must be positive "
                       "semi-definite with principal moments obeying the triangle inequality", i + 1);
  return ydoc_get_text(c, n, "mass_properties_source", &k->mass_properties_source);
}

/* Reads `values_key` with its required text `basis_key`: both or neither. Returns 1 in *given when there. */
static cases_status check_pair(ydoc *c, const yaml_node_t *n, const char *values_key, const char *basis_key,
                               int *given) {
  const yaml_node_t *values = ydoc_find(c, n, values_key), *basis = ydoc_find(c, n, basis_key);
  *given = values != NULL;
  if (values && !basis)
    return ydoc_fail(c, values, "'%s' needs '%s' saying where the values come from", values_key, basis_key);
  if (basis && !values) return ydoc_fail(c, basis, "'%s' goes with '%s'", basis_key, values_key);
  return CASES_OK;
}

/* Reads what no joint description holds, each with its basis: the reflected rotor inertias of `joints`
 * joints and the default contact point. */
static cases_status parse_drives_and_tool(ydoc *c, const yaml_node_t *n, cases_kinematics *k, int joints) {
  YDOC_TRY(check_pair(c, n, "rotor_inertias_kg_m2", "rotor_inertia_basis", &k->has_rotor_inertias));
  YDOC_TRY(ydoc_get_number_array(c, n, "rotor_inertias_kg_m2", &YDOC_NON_NEGATIVE, 1.0, k->rotor_inertias,
                                 (size_t)joints));
  YDOC_TRY(ydoc_get_text(c, n, "rotor_inertia_basis", &k->rotor_inertia_basis));
  YDOC_TRY(check_pair(c, n, "tool_offset_m", "tool_offset_basis", &k->has_tool_offset));
  YDOC_TRY(ydoc_get_number_array(c, n, "tool_offset_m", &YDOC_ANY_FINITE, 1.0, k->tool_offset, 3));
  return ydoc_get_text(c, n, "tool_offset_basis", &k->tool_offset_basis);
}

/* Reads a robot from a URDF file (`urdf:`, relative to the robots file's folder) and its chain from
 * base_link to tool_link; prismatic joints have no place in joint_configuration_deg and are refused. */
static cases_status parse_urdf_file(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  YDOC_TRY(ydoc_check_mapping(c, n, "the kinematics", URDF_KINEMATICS_KEYS));
  YDOC_TRY(ydoc_get_text(c, n, "model", &k->model));
  YDOC_TRY(ydoc_get_text(c, n, "source", &k->source));
  char *name = NULL;
  YDOC_TRY(ydoc_get_text(c, n, "urdf", &name));
  const char *slash = strrchr(c->path, '/');
  int dir = name[0] == '/' || !slash ? 0 : (int)(slash - c->path + 1);
  size_t size = (size_t)dir + strlen(name) + 1;
  k->urdf_path = malloc(size);
  if (k->urdf_path) snprintf(k->urdf_path, size, "%.*s%s", dir, c->path, name);
  free(name);
  if (!k->urdf_path) return ydoc_no_memory(c);
  YDOC_TRY(ydoc_get_text(c, n, "base_link", &k->base_link));
  YDOC_TRY(ydoc_get_text(c, n, "tool_link", &k->tool_link));
  urdf_options o = urdf_options_default();
  o.base_link = k->base_link;
  o.tool_link = k->tool_link;
  char why[512];
  urdf_status st = urdf_read_file(k->urdf_path, &o, &k->urdf, why, sizeof why);
  if (st == URDF_ERR_NOMEM) return ydoc_no_memory(c);
  if (st != URDF_OK) return ydoc_fail(c, ydoc_find(c, n, "urdf"), "urdf: %s", why);
  for (int i = 0; i < k->urdf.arm.joint_count; i++)
    if (k->urdf.joints[i].kind == PHYS_JOINT_PRISMATIC)
      return ydoc_fail(c, ydoc_find(c, n, "urdf"),
                       "urdf: joint '%s' is prismatic: robots.yaml gives joint positions in degrees, so only "
                       "revolute chains (use `pfmd-explorer mass --urdf` for others)", k->urdf.joints[i].name);
  k->has_urdf_file = k->has_mass_properties = 1;
  return parse_drives_and_tool(c, n, k, k->urdf.arm.joint_count);
}

/* Reads the public kinematic data: joints, link masses, and optionally the mass properties, the reflected
 * rotor inertias and the default contact point, each with where it comes from; or a URDF file. */
static cases_status parse_kinematics(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  if (n->type == YAML_MAPPING_NODE && ydoc_find(c, n, "urdf")) return parse_urdf_file(c, n, k);
  YDOC_TRY(ydoc_check_mapping(c, n, "the kinematics", KINEMATICS_KEYS));
  YDOC_TRY(ydoc_get_text(c, n, "model", &k->model));
  YDOC_TRY(ydoc_get_text(c, n, "source", &k->source));
  YDOC_TRY(parse_joint_frames(c, n, k));
  YDOC_TRY(ydoc_get_number_array(c, n, "link_masses_kg", &YDOC_POSITIVE, 1.0, k->link_masses, CASES_JOINTS));
  YDOC_TRY(parse_mass_properties(c, n, k));
  return parse_drives_and_tool(c, n, k, CASES_JOINTS);
}

/* ------------------------------------------------------------------------------------------------ */
/* Robots                                                                                           */

static int robot_has_name(const cases_robot *r, const char *name) {
  if (r->name && strcasecmp(r->name, name) == 0) return 1;
  for (size_t i = 0; r->aliases && i < r->alias_count; i++)
    if (strcasecmp(r->aliases[i], name) == 0) return 1;
  return 0;
}

/* Rejects a robot name or alias that an earlier robot already answers to. */
static cases_status check_robot_unique(ydoc *c, const yaml_node_t *n, const cases_set *set, size_t i) {
  const cases_robot *r = &set->robots[i];
  for (size_t j = 0; j < i; j++) {
    if (robot_has_name(&set->robots[j], r->name))
      return ydoc_fail(c, ydoc_find(c, n, "name"), "robot name '%s' is already used (line %d)", r->name,
                       set->robots[j].loc.line);
    for (size_t a = 0; a < r->alias_count; a++)
      if (robot_has_name(&set->robots[j], r->aliases[a]))
        return ydoc_fail(c, ydoc_find(c, n, "aliases"), "alias '%s' is already used (line %d)", r->aliases[a],
                         set->robots[j].loc.line);
  }
  return CASES_OK;
}

/* Reads rated payload, force threshold and speed range (mm/s -> m/s). */
static cases_status parse_robot_limits(ydoc *c, const yaml_node_t *n, cases_robot *r) {
  YDOC_TRY(ydoc_get_number(c, n, "rated_payload_kg", &YDOC_POSITIVE, &r->rated_payload));
  YDOC_TRY(ydoc_get_number(c, n, "force_threshold_N", &YDOC_POSITIVE, &r->force_threshold));
  YDOC_TRY(ydoc_get_number(c, n, "speed_min_mm_s", &YDOC_POSITIVE, &r->speed_min));
  YDOC_TRY(ydoc_get_number(c, n, "speed_max_mm_s", &YDOC_POSITIVE, &r->speed_max));
  if (r->speed_max < r->speed_min)
    return ydoc_fail(c, ydoc_find(c, n, "speed_max_mm_s"), "'speed_max_mm_s' (%g) must be >= speed_min_mm_s (%g)",
                     r->speed_max, r->speed_min);
  r->speed_min *= MM;
  r->speed_max *= MM;
  return CASES_OK;
}

/* Reads the joint configuration: one angle per joint (of the URDF file's chain, if any), within the URDF's
 * limits. */
static cases_status parse_joint_configuration(ydoc *c, const yaml_node_t *n, cases_robot *r) {
  const cases_kinematics *k = &r->kinematics;
  r->joint_count = k->has_urdf_file ? k->urdf.arm.joint_count : CASES_JOINTS;
  YDOC_TRY(ydoc_get_number_array(c, n, "joint_configuration_deg", &ANGLE_DEG, DEG, r->joint_configuration,
                                 (size_t)r->joint_count));
  int outside = k->has_urdf_file ? urdf_outside_limits(&k->urdf, r->joint_configuration) : -1;
  if (outside >= 0) {
    const urdf_joint *j = &k->urdf.joints[outside];
    return ydoc_fail(c, ydoc_find(c, n, "joint_configuration_deg"),
                     "joint %d ('%s') at %g deg is outside its URDF limits [%g, %g] deg", outside + 1, j->name,
                     r->joint_configuration[outside] / DEG, j->lower / DEG, j->upper / DEG);
  }
  return CASES_OK;
}

/* Reads the safety stop's drive (physics/model.h, PHYS_DRIVE_STOP): cycle, reaction, braking, force limit. */
static cases_status parse_stop_drive(ydoc *c, const yaml_node_t *n, cases_robot *r) {
  static const ydoc_range CYCLE_MS = {0.0, 1000.0, 0}, REACTION_MS = {0.0, 10000.0, 0};
  r->has_stop_drive = n != NULL;
  if (!n) return CASES_OK;
  YDOC_TRY(ydoc_check_mapping(c, n, "the stop drive (stop_drive)", STOP_DRIVE_KEYS));
  YDOC_TRY(ydoc_get_number(c, n, "controller_cycle_ms", &CYCLE_MS, &r->controller_cycle));
  YDOC_TRY(ydoc_get_number(c, n, "reaction_time_ms", &REACTION_MS, &r->reaction_time));
  YDOC_TRY(ydoc_get_number(c, n, "brake_deceleration_m_per_s2", &YDOC_POSITIVE, &r->brake_deceleration));
  YDOC_TRY(ydoc_get_number(c, n, "drive_force_limit_N", &YDOC_POSITIVE, &r->drive_force_limit));
  r->controller_cycle *= 1e-3;
  r->reaction_time *= 1e-3;
  return ydoc_get_text(c, n, "basis", &r->stop_drive_basis);
}

/* Reads robots[i], a robot, and rejects a name or alias an earlier robot has. */
static cases_status parse_robot(ydoc *c, const yaml_node_t *n, cases_set *set, size_t i) {
  cases_robot *r = &set->robots[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a robot", ROBOT_KEYS));
  r->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_text(c, n, "name", &r->name));
  YDOC_TRY(ydoc_get_text_list(c, n, "aliases", &r->aliases, &r->alias_count));
  YDOC_TRY(ydoc_get_text(c, n, "maker", &r->maker));
  YDOC_TRY(parse_robot_limits(c, n, r));
  const yaml_node_t *kin = ydoc_find(c, n, "kinematics");
  r->has_kinematics = kin != NULL;
  if (kin) YDOC_TRY(parse_kinematics(c, kin, &r->kinematics)); /* first: a URDF file sets the joint count */
  YDOC_TRY(parse_joint_configuration(c, n, r));
  YDOC_TRY(ydoc_get_number(c, n, "moving_mass_kg", &YDOC_POSITIVE, &r->moving_mass));
  YDOC_TRY(ydoc_get_text(c, n, "moving_mass_basis", &r->moving_mass_basis));
  YDOC_TRY(parse_payloads(c, ydoc_find(c, n, "payloads"), r));
  YDOC_TRY(parse_stop_drive(c, ydoc_find(c, n, "stop_drive"), r));
  YDOC_TRY(parse_payload_model(c, ydoc_find(c, n, "payload_model"), r));
  return check_robot_unique(c, n, set, i);
}

/* Reads robots.yaml. */
static cases_status parse_robot_file(ydoc *c, void *data) {
  cases_set *set = data;
  yaml_node_t *root = ydoc_root(c), *seq;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the robots file", ROBOT_FILE_KEYS));
  seq = ydoc_find(c, root, "robots");
  YDOC_TRY(ydoc_alloc_list(c, seq, "robots", sizeof *set->robots, &mem, &set->robot_count));
  set->robots = mem;
  for (size_t i = 0; i < set->robot_count; i++) YDOC_TRY(parse_robot(c, ydoc_list_item(c, seq, i), set, i));
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Freeing and loading                                                                              */

/* Frees what robot r holds. */
static void free_robot(cases_robot *r) {
  free(r->name);
  for (size_t i = 0; r->aliases && i < r->alias_count; i++) free(r->aliases[i]);
  free(r->aliases);
  free(r->maker);
  free(r->moving_mass_basis);
  for (size_t i = 0; r->payloads && i < r->payload_count; i++) free(r->payloads[i].basis);
  free(r->payloads);
  free(r->payload_model.rotor_inertia_factor_basis);
  free(r->payload_model.joint_stiffness_basis);
  free(r->kinematics.model);
  free(r->kinematics.source);
  free(r->kinematics.mass_properties_source);
  free(r->kinematics.rotor_inertia_basis);
  free(r->kinematics.tool_offset_basis);
  free(r->kinematics.urdf_path);
  free(r->kinematics.base_link);
  free(r->kinematics.tool_link);
  free(r->stop_drive_basis);
}

void cases_free_robots(cases_set *set) {
  for (size_t i = 0; set->robots && i < set->robot_count; i++) free_robot(&set->robots[i]);
  free(set->robots);
  free(set->robots_path);
  set->robots = NULL, set->robot_count = 0;
  set->robots_path = NULL;
}

static const case_file ROBOTS_FILE = {parse_robot_file, cases_free_robots, CASE_FILE_SLOT(robots_path),
                                      {CASE_FILE_SLOT(robots), CASE_FILE_SLOT(robot_count)}};

cases_status cases_load_robots(const char *path, cases_set *set, char *msg, size_t msg_size) {
  return case_file_load(path, &ROBOTS_FILE, set, msg, msg_size);
}

/* ------------------------------------------------------------------------------------------------ */
/* Look-ups and the arm                                                                             */

const cases_robot *cases_find_robot(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->robot_count; i++)
    if (robot_has_name(&set->robots[i], name)) return &set->robots[i];
  return NULL;
}

/* The DH form of a robot's joints (all revolute), its mass properties and rotor inertias. */
static void dh_joints(const cases_kinematics *k, phys_dh_joint dh[CASES_JOINTS]) {
  for (int i = 0; i < CASES_JOINTS; i++) {
    dh[i] = (phys_dh_joint){.kind = PHYS_JOINT_REVOLUTE, .d = k->dh_d[i], .a = k->dh_a[i], .alpha = k->dh_alpha[i],
                            .theta = k->dh_theta_offset[i], .mass = k->link_masses[i],
                            .rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0};
    memcpy(dh[i].com, k->centres_of_mass[i], sizeof dh[i].com);
    memcpy(dh[i].inertia, k->inertias[i], sizeof dh[i].inertia);
  }
}

/* The arm of URDF joint origins (all revolute about their z axes), flange at the last link's frame. */
static void urdf_arm(const cases_kinematics *k, phys_arm *arm) {
  memset(arm, 0, sizeof *arm);
  arm->joint_count = CASES_JOINTS;
  phys_frame_identity(&arm->flange);
  for (int i = 0; i < CASES_JOINTS; i++) {
    phys_arm_joint *j = &arm->joints[i];
    j->kind = PHYS_JOINT_REVOLUTE;
    phys_frame_from_xyz_rpy(k->urdf_xyz[i], k->urdf_rpy[i], &j->joint);
    j->mass = k->link_masses[i];
    memcpy(j->com, k->centres_of_mass[i], sizeof j->com);
    memcpy(j->inertia, k->inertias[i], sizeof j->inertia);
    j->rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0;
  }
}

cases_status cases_robot_arm(const cases_robot *robot, phys_arm *arm, char *msg, size_t msg_size) {
  const cases_kinematics *k = &robot->kinematics;
  if (!robot->has_kinematics)
    return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s has no kinematics in the robots file", robot->name);
  if (k->has_urdf_file) { /* the arm read with the file, and the drives the robots file adds */
    *arm = k->urdf.arm;
    for (int i = 0; i < arm->joint_count; i++)
      arm->joints[i].rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0;
    char why[256];
    if (phys_arm_check(arm, why, sizeof why) != PHYS_OK)
      return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s: %s", robot->name, why);
    return CASES_OK;
  }
  if (!k->has_dh && !k->has_urdf)
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                   "robot %s has no joint geometry (neither DH parameters nor URDF joint origins) in the "
                   "robots file, only link masses", robot->name);
  if (!k->has_mass_properties)
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                   "robot %s has no centres of mass and inertias in the robots file", robot->name);
  if (k->has_dh) {
    phys_dh_joint dh[CASES_JOINTS];
    dh_joints(k, dh);
    if (phys_arm_from_dh(dh, CASES_JOINTS, arm, msg, msg_size) != PHYS_OK) return CASES_ERR_INVALID;
  } else {
    urdf_arm(k, arm);
  }
  char why[256];
  if (phys_arm_check(arm, why, sizeof why) != PHYS_OK)
    return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s: %s", robot->name, why);
  return CASES_OK;
}

void cases_robot_apply_stop(const cases_robot *r, phys_model *m) {
  m->force_threshold = r->force_threshold;
  if (!r->has_stop_drive) return;
  m->controller_cycle = r->controller_cycle;
  m->reaction_time = r->reaction_time;
  m->brake_deceleration = r->brake_deceleration;
  m->drive_force_limit = r->drive_force_limit;
}

const cases_payload *cases_find_payload(const cases_robot *robot, double mass) {
  for (size_t i = 0; i < robot->payload_count; i++)
    if (fabs(robot->payloads[i].mass - mass) < PAYLOAD_MATCH_KG) return &robot->payloads[i];
  return NULL;
}
