/* tests/store_fixture.h: what the results-store tests share (test_store.c, test_store_export.c,
 * test_store_trust.c; defined in store_fixture.c): a fresh temporary folder per test with the database path
 * in it, CHECK for a store call that must succeed (it reports the caller's `msg`), and makers of rows.
 * Include after <cmocka.h>. */
#ifndef TESTS_STORE_FIXTURE_H
#define TESTS_STORE_FIXTURE_H

#include <stdbool.h>

#include "explorer/store/store.h"

/* Per-test state: a fresh temporary folder and the database path in it. */
typedef struct {
  char dir[64];
  char db[128];
} fixture;

/* cmocka setup: makes /tmp/test_store.XXXXXX and the path of results.sqlite in it. */
int setup(void **state);
/* cmocka teardown: removes the folder and everything in it. */
int teardown(void **state);

/* A store call that must succeed; on failure the test fails with the call, its status and `msg`. */
#define CHECK(call)                                                                                     \
  do {                                                                                                  \
    store_status st_ = (call);                                                                          \
    if (st_ != STORE_OK) fail_msg("%s -> %s: %s", #call, store_status_name(st_), msg);                  \
  } while (0)

/* A scenario row, its configuration and the keys they are stored under (readable texts here; the sweep
 * hashes its parameters, explorer/study/scenario.c, but any text works). */
typedef struct {
  char key[512], config_key[STORE_KEY_TEXT_SIZE];
  store_configuration config;
  store_scenario_row row;
} test_scenario;

/* Opens (creating) the store at path; fails the test otherwise. */
store *open_store(const char *path);
/* Closes s; fails the test on an error. */
void close_store(store *s);
/* A configuration with one parameter (free_mass_kg), keyed `key`. */
void make_configuration(store_configuration *c, const char *key, const char *robot, double payload,
                        const char *device, int area, double free_mass);
/* A scenario of that set-up at `speed` [mm/s], keyed by readable texts. */
void make_scenario(test_scenario *t, const char *robot, double payload, const char *device, int area,
                   double free_mass, double speed);
/* A permissible speed of the configuration `config_key` (its search keyed the same), no flags. */
store_speed_row make_speed(const char *config_key, store_method method, double mm_s, const char *note);
/* What a run records, for the tests. */
store_run_info make_run_info(void);
/* An impact whose numbers derive from `seed`, so rows differ and can be checked. */
store_impact_row make_impact(double seed, const char *warnings);
/* Fails unless a and b are the same double (both NaN counts as the same). */
void assert_same_double(double a, double b);
/* Fails unless every field of the two impacts is the same. */
void assert_same_impact(const store_impact_row *a, const store_impact_row *b);
/* Stores one finished point (scenario + impact) in its own transaction, as the sweep does. */
void store_point(store *s, const test_scenario *t, const store_impact_row *impact);
/* The whole file as a NUL-terminated string (malloc'd), or NULL when it cannot be opened. */
char *read_file(const char *path);

#endif
