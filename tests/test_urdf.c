/* tests/test_urdf.c: robots from their URDF (explorer/io/urdf.h, phys_arm_from_axes, robots.yaml's `urdf:`).
 *
 * Oracles: robots.yaml's UR10e built from its DH table (phys_arm_from_dh, itself checked against an
 * independent reference in test_robot_mass.c) against tests/urdf/ur10e.urdf and ur10e_split.urdf, written
 * from the same public data by tests/urdf/make_ur10e_urdf.py - the second with every joint axis off z, links
 * split in parts through fixed joints (and a locked prismatic finger), a rotated inertial frame - whose
 * Khatib masses must agree to 1e-9 at several poses and directions; the Panda's flange where Franka's DH
 * table puts it; closed forms for merging two point masses; and every bad URDF refused with one line. */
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

#include "explorer/io/urdf.h"
#include "explorer/study/cases.h"
#include "physics/robot_mass.h"
#include "tests/mass_checks.h"

#ifndef PFMD_SOURCE_DIR
#error "PFMD_SOURCE_DIR must name the source tree"
#endif

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static char msg[1024];

static urdf_robot read_urdf(const char *file, const char *base, const char *tool) {
  urdf_options o = urdf_options_default();
  o.base_link = base;
  o.tool_link = tool;
  urdf_robot r;
  char path[512];
  snprintf(path, sizeof path, "%s/%s", PFMD_SOURCE_DIR, file);
  if (urdf_read_file(path, &o, &r, msg, sizeof msg) != URDF_OK) fail_msg("%s", msg);
  return r;
}

static phys_arm dh_ur10e(void) {
  cases_set set = {0};
  if (cases_load_robots(PFMD_SOURCE_DIR "/cases/robots.yaml", &set, msg, sizeof msg) != CASES_OK) fail_msg("%s", msg);
  phys_arm arm;
  const cases_robot *r = cases_find_robot(&set, "UR10e");
  assert_non_null(r);
  if (cases_robot_arm(r, &arm, msg, sizeof msg) != CASES_OK) fail_msg("%s", msg);
  cases_free(&set);
  return arm;
}

static phys_mass_result mass_at(const phys_arm *arm, const double *q, double payload, const double u[3]) {
  phys_mass_query query;
  phys_mass_query_default(&query);
  query.payload_mass = payload;
  query.offset[2] = 0.05;
  memcpy(query.direction, u, sizeof query.direction);
  phys_mass_result r;
  if (phys_arm_apparent_mass(arm, q, &query, &r, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  return r;
}

/* The URDF arm against the DH arm: m_R (the DH robot's rotor inertias copied), m_L, contact point and
 * tool axis at the seed pose and random poses, along the tool axis and directions over the sphere. */
static void compare_with_dh(const char *file) {
  phys_arm dh = dh_ur10e();
  urdf_robot urdf = read_urdf(file, "base_link", "flange");
  assert_int_equal(urdf.arm.joint_count, 6);
  assert_rel(urdf.moving_mass, 7.369 + 13.051 + 3.989 + 2.1 + 1.98 + 0.615, 1e-12);
  for (int i = 0; i < 6; i++) urdf.arm.joints[i].rotor_inertia = dh.joints[i].rotor_inertia;
  unsigned long seed = 21;
  for (int pose = 0; pose < 6; pose++) {
    double q[6] = {-90 * DEG, -120 * DEG, -126 * DEG, 67 * DEG, 90 * DEG, 0};
    for (int i = 0; pose > 0 && i < 6; i++) q[i] = uniform(&seed, -PI, PI);
    for (int k = 0; k < 8; k++) {
      double u[3] = {uniform(&seed, -1, 1), uniform(&seed, -1, 1), uniform(&seed, -1, 1)};
      if (k == 0) memcpy(u, mass_at(&dh, q, 0, u).tool_axis, sizeof u);
      double payload = k % 2 ? 3.6 : 0.0;
      phys_mass_result a = mass_at(&dh, q, payload, u), b = mass_at(&urdf.arm, q, payload, u);
      if (a.warnings & PHYS_MASS_WARN_UNBOUNDED) continue;
      assert_rel(b.apparent_mass, a.apparent_mass, 1e-9);
      assert_rel(b.link_mass, a.link_mass, 1e-9);
      for (int c = 0; c < 3; c++) {
        assert_abs(b.contact_point[c], a.contact_point[c], 1e-12);
        assert_abs(b.tool_axis[c], a.tool_axis[c], 1e-12);
        assert_rel(b.principal_masses[c], a.principal_masses[c], 1e-9);
      }
    }
  }
}

static void test_ur10e_urdf_matches_dh(void **state) {
  (void)state;
  compare_with_dh("tests/urdf/ur10e.urdf");
  urdf_robot r = read_urdf("tests/urdf/ur10e.urdf", "base_link", "flange");
  assert_int_equal(r.merged_links, 2); /* flange and tool0; base_link_inertia is part of the fixed base */
  assert_int_equal(r.locked_joints, 0);
  assert_string_equal(r.joints[3].name, "joint4");
  assert_true(r.joints[0].limited && r.joints[0].upper == 2 * PI);
}

static void test_split_urdf_with_axes_matches_dh(void **state) {
  (void)state;
  compare_with_dh("tests/urdf/ur10e_split.urdf");
  urdf_robot r = read_urdf("tests/urdf/ur10e_split.urdf", "base_link", "flange");
  assert_int_equal(r.merged_links, 4); /* three split parts and the flange */
  assert_int_equal(r.locked_joints, 2); /* the finger and its mimic */
  assert_false(r.joints[5].limited);    /* joint 6 is continuous */
  assert_int_equal(r.link_count, 13);
}

/* The Panda's flange at q = 0 where Franka's DH table puts it: x = a4 - a5 + a7... = 0.088 m,
 * z = 0.333 + 0.316 + 0.384 - 0.107 m, flange z axis down; its mass is Gaz et al.'s links' sum. */
static void test_panda_flange_and_limits(void **state) {
  (void)state;
  urdf_robot r = read_urdf("cases/robots/panda.urdf", "panda_link0", "panda_link8");
  assert_int_equal(r.arm.joint_count, 7);
  assert_rel(r.moving_mass, 4.970684 + 0.646926 + 3.228604 + 3.587895 + 1.225946 + 1.666555 + 0.735522, 1e-12);
  double q[7] = {0}, down[3] = {0, 0, -1};
  phys_mass_query query;
  phys_mass_query_default(&query);
  memcpy(query.direction, down, sizeof down);
  phys_mass_result m;
  if (phys_arm_apparent_mass(&r.arm, q, &query, &m, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  assert_abs(m.contact_point[0], 0.088, 1e-12);
  assert_abs(m.contact_point[1], 0.0, 1e-12);
  assert_abs(m.contact_point[2], 0.333 + 0.316 + 0.384 - 0.107, 1e-12);
  assert_abs(m.tool_axis[2], -1.0, 1e-12);
  assert_int_equal(urdf_outside_limits(&r, q), 3); /* joint 4 lies in [-3.0718, -0.0698] rad */
  double ready[7] = {0, -PI / 4, 0, -3 * PI / 4, 0, PI / 2, PI / 4};
  assert_int_equal(urdf_outside_limits(&r, ready), -1);
}

/* Merging: two point-like bodies of a link make its mass, their centre and the parallel-axis tensor. */
static void test_merge_closed_form(void **state) {
  (void)state;
  const char *text =
      "<robot name='two'><link name='b'/><link name='l'><inertial><origin xyz='1 0 0'/><mass value='2'/>"
      "<inertia ixx='0' iyy='0' izz='0' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<link name='p'><inertial><origin xyz='0 0 0' rpy='0 0 1.2'/><mass value='1'/>"
      "<inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='j' type='prismatic'><parent link='b'/><child link='l'/><axis xyz='0 0 -2'/></joint>"
      "<joint name='f' type='fixed'><parent link='l'/><child link='p'/><origin xyz='-2 0 0'/></joint></robot>";
  urdf_options o = urdf_options_default();
  o.base_link = "b";
  o.tool_link = "l";
  urdf_robot r;
  if (urdf_read_memory(text, strlen(text), "two", &o, &r, msg, sizeof msg) != URDF_OK) fail_msg("%s", msg);
  const phys_arm_joint *j = &r.arm.joints[0];
  /* masses 2 at x = 1 and 1 at x = -2: 3 kg at x = 0; Iyy = Izz = 2 * 1 + 1 * 4 + 0.1, Ixx = 0.1. The axis -z
   * folds by a half turn about x: y and z of the link change sign, x does not. */
  assert_rel(j->mass, 3.0, 1e-15);
  assert_abs(j->com[0], 0.0, 1e-15);
  assert_rel(j->inertia[0], 0.1, 1e-12);
  assert_rel(j->inertia[1], 6.1, 1e-12);
  assert_rel(j->inertia[2], 6.1, 1e-12);
  assert_int_equal(j->kind, PHYS_JOINT_PRISMATIC);
  assert_abs(j->joint.rotation[8], -1.0, 1e-15); /* the joint frame's z is the URDF axis, -z */
  double q[1] = {0}, u[3] = {0, 0, 1};
  assert_rel(mass_at(&r.arm, q, 0, u).link_mass, 3.0, 1e-12); /* a slide moves all of its mass */
}

/* ---------------------------------------------------------------------------------------------- */
/* Bad URDFs                                                                                        */

typedef struct {
  const char *text;
  urdf_status status;
  const char *message; /* a fragment of the one line */
} bad_urdf;

#define LINK_B "<link name='b'/>"
#define LINK_T "<link name='t'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
#define JOINT_BT "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><axis xyz='0 0 1'/></joint>"

static const bad_urdf BAD[] = {
    {"robot name='x'", URDF_ERR_XML, "not well-formed XML"},
    {"<robot><link name='b'>", URDF_ERR_XML, "not well-formed XML"},
    {"<model/>", URDF_ERR_XML, "the root element is <model>, not <robot>"},
    {"<robot/>", URDF_ERR_INVALID, "has no <link>"},
    {"<robot>" LINK_B "<link name='t'><inertial><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>" JOINT_BT "</robot>",
     URDF_ERR_INVALID, "link 't': <inertial> has no <mass>"},
    {"<robot>" LINK_B "<link name='t'><inertial><mass value='1'/></inertial></link>" JOINT_BT "</robot>", URDF_ERR_INVALID,
     "has no <inertia>"},
    {"<robot>" LINK_B "<link name='t'><inertial><mass value='-1'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>" JOINT_BT "</robot>",
     URDF_ERR_INVALID, "mass -1 kg must be > 0"},
    {"<robot>" LINK_B "<link name='t'><inertial><mass value='1'/><inertia ixx='-1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>" JOINT_BT "</robot>",
     URDF_ERR_INVALID, "not a rigid body's"},
    {"<robot>" LINK_B "<link name='t'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='2' ixz='0' iyz='0'/></inertial></link>" JOINT_BT "</robot>",
     URDF_ERR_INVALID, "positive semi-definite"},
    {"<robot>" LINK_B "<link name='t'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='3' ixy='0' ixz='0' iyz='0'/></inertial></link>" JOINT_BT "</robot>",
     URDF_ERR_INVALID, "triangle inequality"},
    {"<robot>" LINK_B "<link name='t'><inertial><mass value='1kg'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>" JOINT_BT "</robot>",
     URDF_ERR_INVALID, "without units"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><origin rpy='0 0 90deg'/></joint></robot>",
     URDF_ERR_INVALID, "a number with a unit"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><origin xyz='0 0 ${d1}'/></joint></robot>",
     URDF_ERR_INVALID, "a xacro expression"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><origin xyz='0 0'/></joint></robot>",
     URDF_ERR_INVALID, "must give 3 numbers, not 2"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><origin xyz='0 0 1.2.3'/></joint></robot>",
     URDF_ERR_INVALID, "not a number"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><origin xyz='0 0 1e999'/></joint></robot>",
     URDF_ERR_INVALID, "out of range"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><axis xyz='0 0 0'/></joint></robot>",
     URDF_ERR_INVALID, "the axis is the zero vector"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><limit lower='1' upper='-1'/></joint></robot>",
     URDF_ERR_INVALID, "limit lower 1 > upper -1"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='ball'><parent link='b'/><child link='t'/></joint></robot>", URDF_ERR_INVALID,
     "type 'ball' is not a URDF joint type"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='floating'><parent link='b'/><child link='t'/></joint></robot>",
     URDF_ERR_UNSUPPORTED, "floating joints are not supported"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='planar'><parent link='b'/><child link='t'/></joint></robot>",
     URDF_ERR_UNSUPPORTED, "planar joints are not supported"},
    {"<robot>" LINK_B LINK_T "<link name='c'/><joint name='k' type='revolute'><parent link='b'/><child link='c'/></joint>"
     "<joint name='j' type='revolute'><parent link='c'/><child link='t'/><mimic joint='k'/></joint></robot>",
     URDF_ERR_UNSUPPORTED, "<mimic> joints are not supported"},
    {"<robot>" LINK_B LINK_T "<joint name='j' type='revolute'><parent link='x'/><child link='t'/></joint></robot>", URDF_ERR_CHAIN,
     "parent link 'x' is not defined"},
    {"<robot>" LINK_B LINK_T "<link name='c'/>" JOINT_BT
     "<joint name='k' type='fixed'><parent link='c'/><child link='t'/></joint></robot>", URDF_ERR_CHAIN, "a closed chain"},
    {"<robot>" LINK_B LINK_T "<link name='c'/><joint name='j' type='revolute'><parent link='c'/><child link='t'/></joint>"
     "<joint name='k' type='fixed'><parent link='t'/><child link='c'/></joint></robot>", URDF_ERR_CHAIN, "form a loop"},
    {"<robot>" LINK_B LINK_T "<link name='c'/>" JOINT_BT "<joint name='k' type='fixed'><parent link='c'/><child link='b'/></joint></robot>",
     URDF_ERR_CHAIN, "tool link 'c' is not below base link 'b'"}, /* called with tool c below */
    {"<robot>" LINK_B LINK_T "<joint name='j' type='fixed'><parent link='b'/><child link='t'/></joint></robot>", URDF_ERR_CHAIN,
     "no movable joint between"},
    {"<robot>" LINK_B "<link name='t'/>" JOINT_BT "</robot>", URDF_ERR_INVALID, "moves no mass"},
    {"<robot>" LINK_B LINK_B LINK_T JOINT_BT "</robot>", URDF_ERR_INVALID, "link 'b' is defined twice"},
    {"<robot>" LINK_B LINK_T JOINT_BT JOINT_BT "</robot>", URDF_ERR_INVALID, "joint 'j' is defined twice"},
    {"<robot><link/>" LINK_T "</robot>", URDF_ERR_INVALID, "a <link> without a name"},
    {"<robot>" LINK_T "<link name='c'/></robot>", URDF_ERR_CHAIN, "no link 'b' (the base link)"},
};

static void test_bad_urdfs_are_refused(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof BAD / sizeof *BAD; i++) {
    urdf_options o = urdf_options_default();
    o.base_link = "b";
    o.tool_link = strstr(BAD[i].message, "tool link 'c'") ? "c" : "t";
    urdf_robot r;
    memset(msg, 'x', sizeof msg);
    urdf_status st = urdf_read_memory(BAD[i].text, strlen(BAD[i].text), "bad.urdf", &o, &r, msg, sizeof msg);
    if (st != BAD[i].status || !strstr(msg, BAD[i].message) || strncmp(msg, "bad.urdf:", 9) != 0 || strchr(msg, '\n'))
      fail_msg("case %zu: status %d (expected %d), message '%s' (expected '%s')", i, (int)st, (int)BAD[i].status, msg,
               BAD[i].message);
    assert_int_equal(r.arm.joint_count, 0);
  }
}

static void test_files_that_cannot_be_read(void **state) {
  (void)state;
  urdf_options o = urdf_options_default();
  o.base_link = "base_link";
  o.tool_link = "flange";
  urdf_robot r;
  assert_int_equal(urdf_read_file("/nonexistent/robot.urdf", &o, &r, msg, sizeof msg), URDF_ERR_OPEN);
  assert_non_null(strstr(msg, "/nonexistent/robot.urdf:0: cannot open"));
  assert_int_equal(urdf_read_file("/dev/zero", &o, &r, msg, sizeof msg), URDF_ERR_OPEN);
  assert_non_null(strstr(msg, "not a regular file"));
  o.max_bytes = 100;
  assert_int_equal(urdf_read_file(PFMD_SOURCE_DIR "/tests/urdf/ur10e.urdf", &o, &r, msg, sizeof msg), URDF_ERR_OPEN);
  assert_non_null(strstr(msg, "larger than 100 bytes"));
}

/* ---------------------------------------------------------------------------------------------- */
/* robots.yaml                                                                                      */

static void test_panda_in_robots_file(void **state) {
  (void)state;
  cases_set set = {0};
  if (cases_load_robots(PFMD_SOURCE_DIR "/cases/robots.yaml", &set, msg, sizeof msg) != CASES_OK) fail_msg("%s", msg);
  const cases_robot *panda = cases_find_robot(&set, "Franka Emika Panda");
  assert_non_null(panda);
  assert_int_equal(panda->joint_count, 7);
  assert_true(panda->kinematics.has_urdf_file);
  phys_arm arm;
  if (cases_robot_arm(panda, &arm, msg, sizeof msg) != CASES_OK) fail_msg("%s", msg);
  assert_int_equal(arm.joint_count, 7);
  /* the file's m_L is Khatib's along the tool axis at the ready pose, rounded to 10 g */
  phys_mass_query q;
  phys_mass_query_default(&q);
  q.payload_mass = panda->payloads[0].mass;
  memcpy(q.offset, panda->kinematics.tool_offset, sizeof q.offset);
  phys_mass_result r;
  if (phys_arm_apparent_mass(&arm, panda->joint_configuration, &q, &r, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  assert_abs(r.link_mass, panda->payloads[0].link_mass, 0.005);
  cases_free(&set);
}

static char folder[256]; /* a temporary folder with a copy of ur10e.urdf */

static int make_folder(void **state) {
  (void)state;
  snprintf(folder, sizeof folder, "/tmp/pfmd_test_urdf.XXXXXX");
  if (!mkdtemp(folder)) return -1;
  char path[512], buffer[4096];
  snprintf(path, sizeof path, "%s/ur10e.urdf", folder);
  FILE *in = fopen(PFMD_SOURCE_DIR "/tests/urdf/ur10e.urdf", "rb"), *out = fopen(path, "wb");
  size_t n;
  while (in && out && (n = fread(buffer, 1, sizeof buffer, in)) > 0) fwrite(buffer, 1, n, out);
  int ok = in && out;
  if (in) fclose(in);
  if (out && fclose(out) != 0) ok = 0;
  return ok ? 0 : -1;
}

static int remove_folder(void **state) {
  (void)state;
  char path[512];
  snprintf(path, sizeof path, "%s/ur10e.urdf", folder);
  remove(path);
  rmdir(folder);
  return 0;
}

/* Writes a robots file with a URDF robot beside the copy of ur10e.urdf and expects its error (NULL: none). */
static void expect_robots_error(const char *kinematics, const char *joints, const char *fragment) {
  char path[512];
  snprintf(path, sizeof path, "%s/robots.yaml", folder);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fprintf(f,
          "robots:\n  - name: R\n    maker: M\n    rated_payload_kg: 10\n    force_threshold_N: 100\n"
          "    speed_min_mm_s: 50\n    speed_max_mm_s: 500\n    joint_configuration_deg: %s\n"
          "    moving_mass_kg: 29.1\n    moving_mass_basis: b\n    payloads:\n      - mass_kg: 1\n"
          "        percent_of_rated_payload: 10\n        link_mass_kg: 6\n        drive_mass_kg: 1\n"
          "        joint_stiffness_N_per_mm: 100\n        basis: b\n    kinematics:\n      model: R\n      source: s\n%s",
          joints, kinematics);
  fclose(f);
  cases_set set = {0};
  cases_status st = cases_load_robots(path, &set, msg, sizeof msg);
  remove(path);
  if (!fragment) {
    if (st != CASES_OK) fail_msg("%s", msg);
    assert_int_equal(set.robots[0].joint_count, 6);
    cases_free(&set);
    return;
  }
  if (st != CASES_ERR_INVALID || !strstr(msg, fragment) || strchr(msg, '\n'))
    fail_msg("status %d, message '%s' (expected '%s')", (int)st, msg, fragment);
  cases_free(&set);
}

static void test_robots_file_urdf_errors(void **state) {
  (void)state;
  const char *ok = "      urdf: ur10e.urdf\n      base_link: base_link\n      tool_link: flange\n";
  expect_robots_error(ok, "[0, -90, 0, -90, 0, 0]", NULL); /* relative to the robots file */
  expect_robots_error(ok, "[0, -90, 0, -90, 0]", "expected 6 values for 'joint_configuration_deg'");
  expect_robots_error("      urdf: missing.urdf\n      base_link: base_link\n      tool_link: flange\n", "[0, 0, 0, 0, 0, 0]",
                      "urdf: ");
  expect_robots_error("      urdf: ur10e.urdf\n      base_link: base_link\n      tool_link: nowhere\n", "[0, 0, 0, 0, 0, 0]",
                      "no link 'nowhere' (the tool link)");
  expect_robots_error("      urdf: ur10e.urdf\n      base_link: base_link\n      tool_link: flange\n"
                      "      link_masses_kg: [1, 1, 1, 1, 1, 1]\n", "[0, 0, 0, 0, 0, 0]", "link_masses_kg");
  expect_robots_error("      urdf: ur10e.urdf\n      base_link: base_link\n      tool_link: flange\n"
                      "      rotor_inertias_kg_m2: [1, 1, 1, 1, 1, 1]\n", "[0, 0, 0, 0, 0, 0]", "rotor_inertia_basis");
  expect_robots_error(ok, "[0, 0, 0, 0, 0, 361]", "joint_configuration_deg");
  expect_robots_error("      urdf: " PFMD_SOURCE_DIR "/cases/robots/panda.urdf\n      base_link: panda_link0\n"
                      "      tool_link: panda_link8\n",
                      "[0, 0, 0, 0, 0, 90, 0]", "joint 4 ('panda_joint4') at 0 deg is outside its URDF limits");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ur10e_urdf_matches_dh),
      cmocka_unit_test(test_split_urdf_with_axes_matches_dh),
      cmocka_unit_test(test_panda_flange_and_limits),
      cmocka_unit_test(test_merge_closed_form),
      cmocka_unit_test(test_bad_urdfs_are_refused),
      cmocka_unit_test(test_files_that_cannot_be_read),
      cmocka_unit_test(test_panda_in_robots_file),
      cmocka_unit_test(test_robots_file_urdf_errors),
  };
  return cmocka_run_group_tests(tests, make_folder, remove_folder);
}
