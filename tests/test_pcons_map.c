/* tests/test_pcons_map.c: the P(conservative) map of an uncertainty study (explorer/report/pcons_map.h) on a
 * plan built by hand, whose conversions follow from seed Eq. 2.1 by hand: one set-up, 3 samples (and a
 * Saltelli extra row that must not count), free masses 6 and 17 kg, speeds 200 and 400 mm/s. Each cell's
 * count is the hand count of the samples set conservative there; a cell no sample's conversion is known at
 * has no value (NAN, an empty CSV cell), never 0; p_conservative_map.csv says the same. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "explorer/report/pcons_map.h"

enum { SAMPLES = 3, ROWS = SAMPLES + 1, MASSES = 2, SPEEDS = 2, PER_ROW = 1 + MASSES };
enum { COMBS = ROWS * PER_ROW, POINTS = COMBS * SPEEDS };

static const double FREE_MASS[MASSES] = {6, 17}, SPEED[SPEEDS] = {0.2, 0.4};
/* The fixed PFMD's impact at every speed: peak 200 N, p = 2 N s and p_app = 1.5 N s, so m_R* = p / v and
 * the conversion F_conv = 200 sqrt(m_H / (m_H + m_R*)) (seed Eqs. 2.1, 2.2); the triangle's smaller m_R*
 * gives a larger F_conv, so the two conversions' counts differ. */
static const double FIXED_PEAK = 200, FIXED_P = 2, FIXED_P_APP = 1.5;

/* |a - b| <= tolerance (this cmocka has no assert_double_equal). */
static void assert_close(double a, double b, double tolerance) {
  if (!(fabs(a - b) <= tolerance)) fail_msg("%.17g is not %.17g", a, b);
}

/* Which sample (row 0..3; row 3 the Saltelli extra) is conservative at which cell, by hand: 1 yes, 0 no,
 * -1 the free impact unknown (no conversion). Cell (mass 1, speed 1) is unknown in every sample. */
static const int CONSERVATIVE[ROWS][MASSES][SPEEDS] = {
    {{1, 1}, {0, -1}},
    {{1, 0}, {-1, -1}},
    {{0, 0}, {1, -1}},
    {{0, 0}, {0, 0}}, /* not one of samples 1..n: would lower every share were it counted */
};

static double converted(double m_h, double v, double p) { return FIXED_PEAK * sqrt(m_h / (m_h + p / v)); }

/* The free peak of sample r at cell (j, i): 5 N below the conversion with p where it is conservative there,
 * 5 N above where not. */
static double free_peak(size_t r, size_t j, size_t i) {
  double conv = converted(FREE_MASS[j], SPEED[i], FIXED_P);
  return CONSERVATIVE[r][j][i] == 1 ? conv - 5 : conv + 5;
}

typedef struct {
  cases_uncertainty design;
  cases_campaign campaign;
  cases_robot robot;
  cases_payload payload;
  cases_device device;
  cases_body_area area;
  cases_combination combs[COMBS];
  size_t fixed_comb[COMBS], first_point[COMBS], point_count[COMBS];
  sweep_point points[POINTS];
  sweep_plan plan;
} fixture;

/* Point i of comb c at speed k with a known impact (peak, p) or none. */
static void set_point(fixture *x, size_t c, size_t k, size_t fixed_point, int known, double peak) {
  sweep_point *pt = &x->points[c * SPEEDS + k];
  memset(pt, 0, sizeof *pt);
  pt->comb = c, pt->speed = SPEED[k], pt->fixed_point = fixed_point, pt->done = known;
  pt->impact.peak_force_N = peak;
  pt->impact.momentum_Ns = FIXED_P;
  pt->impact.momentum_triangle_Ns = FIXED_P_APP;
}

static void build(fixture *x) {
  memset(x, 0, sizeof *x);
  x->design.samples = SAMPLES, x->design.rows = ROWS, x->design.sobol = 1;
  x->campaign.uncertainty = &x->design;
  x->robot.name = "R", x->payload.mass = 1, x->device.name = "D", x->area.id = 8, x->area.name = "sternum";
  for (size_t r = 0; r < ROWS; r++)
    for (size_t m = 0; m < PER_ROW; m++) {
      size_t c = r * PER_ROW + m, fixed = r * PER_ROW;
      x->combs[c] = (cases_combination){&x->campaign, &x->robot, &x->payload, &x->device, &x->area,
                                        m ? FREE_MASS[m - 1] : 0, {{0}}, 0, r + 1};
      x->fixed_comb[c] = fixed, x->first_point[c] = c * SPEEDS, x->point_count[c] = SPEEDS;
      for (size_t k = 0; k < SPEEDS; k++) {
        if (m == 0) {
          set_point(x, c, k, c * SPEEDS + k, 1, FIXED_PEAK);
          continue;
        }
        set_point(x, c, k, fixed * SPEEDS + k, CONSERVATIVE[r][m - 1][k] >= 0, free_peak(r, m - 1, k));
      }
    }
  x->plan = (sweep_plan){.combs = x->combs, .comb_count = COMBS, .fixed_comb = x->fixed_comb,
                         .first_point = x->first_point, .point_count = x->point_count, .points = x->points,
                         .point_count_total = POINTS};
}

/* A fresh plan for each test (cmocka's state). */
static int setup(void **state) {
  fixture *x = calloc(1, sizeof *x);
  if (!x) return -1;
  build(x);
  *state = x;
  return 0;
}

static int teardown(void **state) {
  free(*state);
  return 0;
}

/* Every cell's counts and share against the hand count, for both conversions (with p as CONSERVATIVE says;
 * with p_app where the free peak is at most the triangle's conversion). */
static void test_counts_match_hand_count(void **state) {
  fixture *x = *state;
  pcmap_table t;
  char msg[256] = "";
  assert_int_equal(pcmap_compute(&x->plan, &t, msg, sizeof msg), 0);
  assert_int_equal(t.samples, SAMPLES);
  assert_int_equal(t.count, 1);
  const pcmap_setup *s = &t.setups[0];
  assert_ptr_equal(pcmap_find(&t, 0), s);
  assert_null(pcmap_find(&t, PER_ROW)); /* sample 2's fixed combination is no set-up of its own */
  assert_int_equal(s->masses, MASSES);
  assert_int_equal(s->speeds, SPEEDS);
  for (size_t j = 0; j < MASSES; j++)
    for (size_t i = 0; i < SPEEDS; i++) {
      size_t known = 0, yes_by[2] = {0, 0};
      for (size_t r = 0; r < SAMPLES; r++) {
        if (CONSERVATIVE[r][j][i] < 0) continue;
        known++;
        yes_by[0] += CONSERVATIVE[r][j][i] == 1;
        yes_by[1] += free_peak(r, j, i) <= converted(FREE_MASS[j], SPEED[i], FIXED_P_APP);
      }
      assert_close(s->speed_mm_s[i], 1e3 * SPEED[i], 1e-9);
      for (int m = 0; m < 2; m++) {
        size_t yes = yes_by[m];
        assert_int_equal(s->compared[m][j * SPEEDS + i], known);
        assert_int_equal(s->conservative[m][j * SPEEDS + i], yes);
        double share = pcmap_share(s, m, j, i);
        if (known == 0) {
          assert_true(isnan(share)); /* missing, not 0 */
        } else {
          assert_true(share >= 0 && share <= 1);
          assert_close(share, (double)yes / (double)known, 1e-15);
        }
      }
    }
  assert_close(pcmap_share(s, 0, 0, 0), 2.0 / 3.0, 1e-15);
  assert_close(pcmap_share(s, 0, 1, 0), 1.0 / 2.0, 1e-15);
  assert_close(pcmap_share(s, 1, 0, 0), 1.0, 1e-15); /* the triangle: conservative in every sample there */
  assert_close(pcmap_share(s, 1, 1, 0), 1.0, 1e-15);
  pcmap_free(&t);
}

/* p_conservative_map.csv: one row per cell and conversion, an empty share where no sample is known. */
static void test_csv(void **state) {
  fixture *x = *state;
  pcmap_table t;
  char msg[256] = "", dir[] = "/tmp/test_pcons_map.XXXXXX", path[300], line[512];
  assert_non_null(mkdtemp(dir));
  assert_int_equal(pcmap_compute(&x->plan, &t, msg, sizeof msg), 0);
  assert_int_equal(pcmap_write_csv(&x->plan, &t, dir, msg, sizeof msg), 0);
  snprintf(path, sizeof path, "%s/p_conservative_map.csv", dir);
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  assert_non_null(fgets(line, sizeof line, f));
  assert_string_equal(line, "robot,payload_kg,device,body_area,free_mass_kg,speed_mm_s,method,samples_compared,"
                            "samples_force_conservative,p_force_conservative\n");
  int rows = 0, found = 0;
  while (fgets(line, sizeof line, f)) {
    rows++;
    const char *two_thirds = "R,1,D,8,6,200,converted,3,2,0.666666666666666";
    if (strncmp(line, two_thirds, strlen(two_thirds)) == 0) found += 100;
    if (strcmp(line, "R,1,D,8,17,400,converted_triangle,0,0,\n") == 0) found++;
  }
  fclose(f);
  assert_int_equal(rows, MASSES * SPEEDS * 2);
  assert_int_equal(found, 101);
  unlink(path);
  rmdir(dir);
  pcmap_free(&t);
}

/* Not an uncertainty study: no set-up, no file. */
static void test_no_samples(void **state) {
  fixture *x = *state;
  for (size_t c = 0; c < COMBS; c++) x->combs[c].sample = 0;
  pcmap_table t;
  char msg[256] = "";
  assert_int_equal(pcmap_compute(&x->plan, &t, msg, sizeof msg), 0);
  assert_int_equal(t.samples, 0);
  assert_int_equal(t.count, 0);
  assert_int_equal(pcmap_write_csv(&x->plan, &t, "/nonexistent/pfmd", msg, sizeof msg), 0);
  pcmap_free(&t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_counts_match_hand_count, setup, teardown),
      cmocka_unit_test_setup_teardown(test_csv, setup, teardown),
      cmocka_unit_test_setup_teardown(test_no_samples, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
