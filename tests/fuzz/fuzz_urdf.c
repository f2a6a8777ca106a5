/* tests/fuzz/fuzz_urdf.c: libFuzzer harness for the URDF reader (explorer/io/urdf.h).
 *
 * Each input is a file's bytes, read by urdf_read_memory with the chain named several ways (the names the
 * seed corpus and the dictionary use: base_link/flange, b/t, panda_link0/panda_link8) and once with a small
 * byte limit. The reader's promises are checked, so a violation is a crash the fuzzer reports:
 *   - success: 1 to PHYS_ARM_MAX_JOINTS joints, an arm that passes phys_arm_check, a positive finite moving
 *     mass equal to the sum of the arm's link masses, limits with lower <= upper, counts >= 0; the apparent
 *     mass at joint position 0 is computed (Bullet) and is finite or reported unbounded;
 *   - failure: a known status, *robot zeroed, and one non-empty line "NAME:LINE: ...".
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/io/urdf.h"
#include "physics/robot_mass.h"

#define CHECK(cond)                                                                  \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      fprintf(stderr, "fuzz_urdf: %s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      abort();                                                                       \
    }                                                                                \
  } while (0)

#define NAME "fuzz.urdf"

static void check_robot(const urdf_robot *r) {
  int n = r->arm.joint_count;
  CHECK(n >= 1 && n <= PHYS_ARM_MAX_JOINTS);
  char why[256];
  CHECK(phys_arm_check(&r->arm, why, sizeof why) == PHYS_OK);
  double sum = 0;
  for (int i = 0; i < n; i++) {
    sum += r->arm.joints[i].mass;
    CHECK(r->joints[i].lower <= r->joints[i].upper);
    CHECK(r->joints[i].name[0] != '\0');
  }
  CHECK(isfinite(r->moving_mass) && r->moving_mass > 0);
  CHECK(fabs(sum - r->moving_mass) <= 1e-9 * r->moving_mass);
  CHECK(r->merged_links >= 0 && r->locked_joints >= 0 && r->link_count > n);
  double q[PHYS_ARM_MAX_JOINTS] = {0};
  phys_mass_query query;
  phys_mass_query_default(&query);
  phys_mass_result m;
  if (phys_arm_apparent_mass(&r->arm, q, &query, &m, why, sizeof why) == PHYS_OK)
    CHECK(isfinite(m.link_mass) || (m.warnings & PHYS_MASS_WARN_UNBOUNDED));
}

static void read_once(const uint8_t *data, size_t size, const char *base, const char *tool, size_t max_bytes) {
  urdf_options o = urdf_options_default();
  o.base_link = base;
  o.tool_link = tool;
  o.max_bytes = max_bytes;
  urdf_robot r;
  char msg[512];
  memset(msg, 'x', sizeof msg);
  urdf_status st = urdf_read_memory((const char *)data, size, NAME, &o, &r, msg, sizeof msg);
  CHECK(st >= URDF_OK && st <= URDF_ERR_NOMEM);
  if (st == URDF_OK) {
    check_robot(&r);
    return;
  }
  size_t len = strnlen(msg, sizeof msg);
  CHECK(len > 0 && len < sizeof msg && strchr(msg, '\n') == NULL);
  CHECK(strncmp(msg, NAME ":", strlen(NAME ":")) == 0);
  CHECK(r.arm.joint_count == 0 && r.moving_mass == 0);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  read_once(data, size, "base_link", "flange", 0);
  read_once(data, size, "b", "t", 0);
  read_once(data, size, "panda_link0", "panda_link8", 0);
  read_once(data, size, "b", "t", 256);
  return 0;
}
