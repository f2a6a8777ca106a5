/* tests/reference/fixture.h: the one Bullet world a physics test program steps (building Bullet's
 * configuration is costly), as cmocka group setup and teardown, and the relative error the tests print.
 * Included once by each such program, after cmocka.h; the definitions are static, one copy a program. */
#ifndef TESTS_REFERENCE_FIXTURE_H
#define TESTS_REFERENCE_FIXTURE_H

#include "physics/world.h"
#include "tests/reference/models.h"

static phys_world *world;

/* Creates the world; -1 (the group fails) when Bullet cannot. */
static int group_setup(void **state) {
  (void)state;
  world = model_world_create();
  return world ? 0 : -1;
}

/* Frees the world. */
static int group_teardown(void **state) {
  (void)state;
  phys_world_free(world);
  world = NULL;
  return 0;
}

/* measured / expected - 1. */
static double rel_err(double measured, double expected) { return measured / expected - 1.0; }

#endif
