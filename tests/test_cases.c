/* tests/test_cases.c: the data in cases/ and its loader (explorer/study/cases.c).
 *
 * Part 1 loads the real cases/ (PFMD_CASES_DIR, set by the build) and checks it against the facts of
 * design.md §5, typed in again here as an independent oracle. Part 2 writes malformed files into a
 * temporary directory and checks that each is rejected with FILE:LINE:COLUMN and the right message. */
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

#include "explorer/study/cases.h"
#include "explorer/study/robot_payload.h"
#include "explorer/study/scenario.h"

#ifndef PFMD_CASES_DIR
#error "PFMD_CASES_DIR must name the source tree's cases/ directory"
#endif

static cases_set real;           /* the real cases/, loaded once */
static char tmp_dir[256];        /* where the malformed files go */
static char msg[1024];

/* ---------------------------------------------------------------------------------------------- */
/* Set-up                                                                                          */

static int setup_real(void **state) {
  (void)state;
  memset(&real, 0, sizeof real);
  cases_status st = cases_load_all(PFMD_CASES_DIR, &real, msg, sizeof msg);
  if (st != CASES_OK) fprintf(stderr, "loading %s: %s\n", PFMD_CASES_DIR, msg);
  return st == CASES_OK ? 0 : -1;
}

static int teardown_real(void **state) {
  (void)state;
  cases_free(&real);
  return 0;
}

static int setup_tmp(void **state) {
  snprintf(tmp_dir, sizeof tmp_dir, "%s/pfmd_cases_XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  if (!mkdtemp(tmp_dir)) return -1;
  return setup_real(state);
}

static const char *const TMP_FILES[] = {"body_areas.yaml", "materials.yaml", "devices.yaml", "robots.yaml",
                                        "study.yaml", NULL};

static int teardown_tmp(void **state) {
  char path[512];
  for (int i = 0; TMP_FILES[i]; i++) {
    snprintf(path, sizeof path, "%s/%s", tmp_dir, TMP_FILES[i]);
    unlink(path);
  }
  rmdir(tmp_dir);
  return teardown_real(state);
}

static void assert_near(double actual, double expected, double tolerance) {
  if (fabs(actual - expected) > tolerance)
    fail_msg("expected %.12g, got %.12g (tolerance %g)", expected, actual, tolerance);
}

/* ---------------------------------------------------------------------------------------------- */
/* Part 1: the real cases/                                                                         */

/* ISO/TS 15066 Table A.2 (design.md §5): id, quasi-static pressure [N/cm2], force [N]. */
static const struct {
  int id;
  double pressure, force;
} TABLE_A2[29] = {{1, 130, 130},  {2, 110, 130},  {3, 110, 65},   {4, 140, 150},  {5, 210, 150},  {6, 160, 210},
                  {7, 210, 210},  {8, 120, 140},  {9, 170, 140},  {10, 140, 110}, {11, 210, 180}, {12, 190, 150},
                  {13, 220, 150}, {14, 190, 160}, {15, 180, 160}, {16, 180, 160}, {17, 300, 140}, {18, 270, 140},
                  {19, 280, 140}, {20, 220, 140}, {21, 200, 140}, {22, 260, 140}, {23, 260, 140}, {24, 200, 140},
                  {25, 190, 140}, {26, 250, 220}, {27, 220, 220}, {28, 220, 130}, {29, 210, 130}};

static void test_body_areas_table_a2(void **state) {
  (void)state;
  assert_int_equal(real.body_area_count, 29);
  for (int i = 0; i < 29; i++) {
    const cases_body_area *a = cases_find_body_area(&real, TABLE_A2[i].id);
    assert_non_null(a);
    assert_near(a->pressure_limit, TABLE_A2[i].pressure * 1e4, 1e-6); /* N/cm2 -> Pa */
    assert_near(a->force_limit, TABLE_A2[i].force, 1e-12);
    /* Transient contact: not permitted for 1-3, twice the quasi-static limit for 4-29. */
    assert_near(a->transient_factor, a->id <= 3 ? 0.0 : 2.0, 0.0);
  }
  const cases_body_area *sternum = cases_find_body_area(&real, 8);
  assert_string_equal(sternum->name, "sternum");
  assert_near(sternum->force_limit, 140.0, 0.0);
  assert_near(sternum->pressure_limit, 120e4, 1e-6);
  assert_near(cases_transient_force_limit(sternum), 280.0, 1e-12); /* the seed's §7 limit */
  assert_near(cases_transient_force_limit(cases_find_body_area(&real, 1)), 0.0, 0.0);
  assert_null(cases_find_body_area(&real, 30));
}

/* ISO/TS 15066 Table A.3 (design.md §5): region, K [N/mm], m_H [kg]. */
static const struct {
  const char *region;
  double k, mass;
} TABLE_A3[12] = {{"skull and forehead", 150, 4.4}, {"face", 75, 4.4},        {"neck", 50, 1.2},
                  {"back and shoulders", 35, 40},   {"chest", 25, 40},        {"abdomen", 10, 40},
                  {"pelvis", 25, 40},               {"upper arms and elbow joints", 30, 3},
                  {"lower arms and wrist joints", 40, 2}, {"hands and fingers", 75, 0.6},
                  {"thighs and knees", 50, 75},     {"lower legs", 60, 75}};

static void test_regions_table_a3(void **state) {
  (void)state;
  assert_int_equal(real.region_count, 12);
  for (int i = 0; i < 12; i++) {
    const cases_region *r = cases_find_region(&real, TABLE_A3[i].region);
    assert_non_null(r);
    assert_near(r->spring_stiffness, TABLE_A3[i].k * 1e3, 1e-9); /* N/mm -> N/m */
    assert_near(r->effective_mass, TABLE_A3[i].mass, 1e-12);
  }
  const cases_body_area *sternum = cases_find_body_area(&real, 8);
  assert_string_equal(sternum->region->name, "chest");
  assert_near(sternum->region->spring_stiffness, 25e3, 1e-9);
  assert_near(sternum->region->effective_mass, 40.0, 0.0);
  assert_string_equal(cases_find_body_area(&real, 25)->region->name, "hands and fingers");
}

static void assert_pfmd(int id, double spring_N_per_mm, const char *pad) {
  const cases_body_area *a = cases_find_body_area(&real, id);
  assert_non_null(a);
  assert_near(a->pfmd_spring, spring_N_per_mm * 1e3, 1e-9);
  assert_string_equal(a->pfmd_pad, pad);
  assert_non_null(a->pfmd_material);
  assert_string_equal(a->pfmd_material->name, pad);
}

/* The practice set of spring/pad pairs (design.md §5). */
static const struct {
  double spring;
  const char *pad;
} PRACTICE[8] = {{10, "SH10"}, {25, "SH70"}, {30, "SH30"}, {35, "SH30"},
                 {40, "SH70"}, {50, "SH30"}, {60, "SH30"}, {75, "SH70"}};

static void test_pfmd_combinations(void **state) {
  (void)state;
  /* The seed's three (seed Table 3). */
  assert_pfmd(10, 10, "SH10");
  assert_pfmd(8, 25, "SH70");
  assert_pfmd(25, 75, "SH70");
  /* Every other area: the practice spring nearest the region's K, with its pad. */
  for (size_t i = 0; i < real.body_area_count; i++) {
    const cases_body_area *a = &real.body_areas[i];
    int best = 0;
    for (int j = 1; j < 8; j++)
      if (fabs(PRACTICE[j].spring * 1e3 - a->region->spring_stiffness) <
          fabs(PRACTICE[best].spring * 1e3 - a->region->spring_stiffness))
        best = j;
    assert_pfmd(a->id, PRACTICE[best].spring, PRACTICE[best].pad);
  }
}

static void test_materials(void **state) {
  (void)state;
  static const struct {
    const char *name;
    double shore, tolerance;
  } expected[3] = {{"SH10", 10, 7}, {"SH30", 30, 5}, {"SH70", 70, 5}};
  assert_int_equal(real.material_count, 7); /* and the progressive SH70-HC, SH10-HC, SH70-TAB, SH10-TAB */
  double previous_stiffness = 0;
  for (int i = 0; i < 3; i++) {
    const cases_material *m = cases_find_material(&real, expected[i].name);
    assert_non_null(m);
    assert_near(m->shore_a, expected[i].shore, 0.0);
    assert_near(m->shore_a_tolerance, expected[i].tolerance, 0.0);
    assert_int_equal(m->pad_law, PHYS_PAD_KELVIN_VOIGT);
    assert_int_equal(m->illustrative, 1); /* no public source gives c_D, d_D */
    assert_true(m->stiffness > previous_stiffness); /* a harder pad is stiffer */
    assert_true(m->damping > 0);
    previous_stiffness = m->stiffness;
  }
  assert_non_null(cases_find_material(&real, "sh70"));
}

/* The progressive pads in SI: Hunt-Crossley's c = F(1 mm) / (1 mm)^n and d_D = alpha c; the table in m. */
static void test_progressive_materials(void **state) {
  (void)state;
  const cases_material *hc = cases_find_material(&real, "SH70-HC"), *tab = cases_find_material(&real, "SH10-TAB");
  assert_non_null(hc);
  assert_non_null(tab);
  assert_int_equal(hc->pad_law, PHYS_PAD_HUNT_CROSSLEY);
  assert_near(hc->exponent, 1.5, 0.0);
  assert_near(hc->stiffness * pow(1e-3, 1.5), 1652, 1e-9);
  assert_near(hc->damping / hc->stiffness, 0.47, 1e-12);
  assert_int_equal(tab->pad_law, PHYS_PAD_TABULATED);
  assert_int_equal(tab->table_count, 10);
  assert_near(tab->table_compression[9], 9e-3, 1e-15);
  assert_near(tab->table_force[9], 1667, 0.0);
  assert_near(tab->loss_factor, 0.15, 0.0);
  phys_model m;
  phys_model_default(&m);
  cases_material_apply(tab, &m);
  assert_int_equal(m.pad_law, PHYS_PAD_TABULATED);
  assert_near(phys_pad_force(&m, 1e-3, 0), 90.8, 1e-9);
  phys_options o;
  phys_options_default(&o);
  assert_int_equal(phys_model_check(&m, &o, NULL, 0), PHYS_OK);
}

static void test_devices(void **state) {
  (void)state;
  const cases_device *kol = cases_find_device(&real, "KOLROBOT");
  const cases_device *prms = cases_find_device(&real, "prms");
  assert_non_null(kol);
  assert_non_null(prms);
  assert_string_equal(kol->maker, "IFA");
  assert_string_equal(prms->maker, "PILZ");
  assert_near(kol->sample_rate, 10e3, 0.0);
  assert_near(prms->sample_rate, 2e3, 0.0);
  assert_near(kol->range_min, 0.0, 0.0);
  assert_near(kol->range_max, 1000.0, 0.0);
  assert_near(prms->range_max, 500.0, 0.0);
  static const double kol_masses[4] = {6, 12, 17, 22}, prms_masses[4] = {4, 10, 15, 20};
  assert_int_equal(kol->free_mass_count, 4);
  assert_int_equal(prms->free_mass_count, 4);
  for (int i = 0; i < 4; i++) {
    assert_near(kol->free_masses[i], kol_masses[i], 0.0);
    assert_near(prms->free_masses[i], prms_masses[i], 0.0);
  }
  /* the seed's set-up (§4) as calibrated in issue 16 (devices.yaml): 2 N static, 0.5 N sliding friction, a 1 kg
   * front on 180 N/mm, a 20 kg mount on 2000 N/mm, the same for both PFMDs */
  assert_near(kol->guide_friction, 0.5, 0.0);
  assert_near(kol->guide_static_friction, 2.0, 0.0);
  for (int i = 0; i < 2; i++) {
    const cases_device *dv = i ? prms : kol;
    assert_near(dv->front_mass, 1.0, 0.0);
    assert_near(dv->coupling_stiffness, 180e3, 1e-9);
    assert_near(dv->mount_mass, 20.0, 0.0);
    assert_near(dv->mount_stiffness, 2000e3, 1e-6);
  }
  assert_near(kol->bumper_mass, 0.1, 1e-15);
  assert_string_equal(real.impactor.shape, "cylinder");
  assert_near(real.impactor.diameter, 0.050, 1e-15);
}

static void test_robots(void **state) {
  (void)state;
  assert_int_equal(real.robot_count, 4); /* UR3e, UR10e, M0607 and the Panda example from its URDF */
  const cases_robot *ur3e = cases_find_robot(&real, "ur3e");
  const cases_robot *ur10e = cases_find_robot(&real, "UR10e");
  const cases_robot *doosan = cases_find_robot(&real, "doosan m0607");
  assert_non_null(ur3e);
  assert_non_null(ur10e);
  assert_non_null(doosan);
  assert_ptr_equal(doosan, cases_find_robot(&real, "M0607"));
  /* Seed Table 3. */
  assert_near(ur3e->force_threshold, 50, 0.0);
  assert_near(ur10e->force_threshold, 100, 0.0);
  assert_near(doosan->force_threshold, 50, 0.0);
  assert_near(ur3e->speed_max, 0.450, 1e-12);
  assert_near(ur10e->speed_max, 0.650, 1e-12);
  assert_near(doosan->speed_min, 0.050, 1e-12);
  assert_int_equal(ur10e->payload_count, 3);
  assert_non_null(cases_find_payload(ur10e, 6.9));
  assert_null(cases_find_payload(ur10e, 7.0));
  assert_near(cases_find_payload(ur10e, 10.2)->percent_of_rated, 102, 0.0);
  assert_near(cases_find_payload(ur3e, 2.1)->percent_of_rated, 70, 0.0);
  assert_near(cases_find_payload(doosan, 0.6)->percent_of_rated, 10, 0.0);
  /* Seed Table 2, degrees -> radians. */
  assert_near(ur3e->joint_configuration[3], 247.0 * M_PI / 180.0, 1e-12);
  assert_near(ur10e->joint_configuration[4], 90.0 * M_PI / 180.0, 1e-12);
  assert_near(doosan->joint_configuration[1], -45.0 * M_PI / 180.0, 1e-12);
  /* Every payload's m_L holds the payload; c_T in the calibrated band (cases/calibration/README.md, 50...500 N/mm). */
  for (size_t r = 0; r < real.robot_count; r++)
    for (size_t p = 0; p < real.robots[r].payload_count; p++) {
      const cases_payload *pl = &real.robots[r].payloads[p];
      assert_true(pl->link_mass > pl->mass);
      assert_true(pl->joint_stiffness >= 5e4 && pl->joint_stiffness <= 5e5);
    }
}

static void test_robot_kinematics(void **state) {
  (void)state;
  const cases_robot *ur3e = cases_find_robot(&real, "UR3e");
  const cases_robot *ur10e = cases_find_robot(&real, "UR10e");
  const cases_robot *doosan = cases_find_robot(&real, "M0607");
  assert_true(ur3e->kinematics.has_dh);
  assert_near(ur3e->kinematics.dh_d[0], 0.15185, 1e-15);
  assert_near(ur3e->kinematics.dh_a[1], -0.24355, 1e-15);
  assert_near(ur10e->kinematics.dh_a[2], -0.57155, 1e-15);
  assert_near(ur10e->kinematics.dh_alpha[4], -M_PI / 2, 1e-12);
  assert_near(ur10e->kinematics.link_masses[1], 13.051, 1e-12);
  /* Doosan: link masses of the M0609 stand-in only; their sum is the Annex A moving mass. */
  assert_true(doosan->has_kinematics);
  assert_false(doosan->kinematics.has_dh);
  assert_string_equal(doosan->kinematics.model, "M0609");
  double sum = 0;
  for (int i = 0; i < CASES_JOINTS; i++) sum += doosan->kinematics.link_masses[i];
  assert_near(sum, doosan->moving_mass, 0.05);
  /* M of Annex A is the moving mass: the sum of the link masses (the fixed base does not move) */
  double sum3 = 0, sum10 = 0;
  for (int j = 0; j < CASES_JOINTS; j++) sum3 += ur3e->kinematics.link_masses[j], sum10 += ur10e->kinematics.link_masses[j];
  assert_near(ur3e->moving_mass, sum3, 0.005);
  assert_near(ur10e->moving_mass, sum10, 0.005);
  assert_near(ur10e->moving_mass, 29.10, 0.005);
}

static void test_seed_study(void **state) {
  (void)state;
  const cases_study *s = cases_find_study(&real, "seed_test_plan");
  assert_non_null(s);
  size_t fixed = 0, free_count = 0;
  assert_int_equal(cases_study_count(s, &fixed, &free_count), 120);
  assert_int_equal(fixed, 24);
  assert_int_equal(free_count, 96);
  cases_combination *list = NULL;
  size_t n = 0;
  assert_int_equal(cases_study_expand(s, &list, &n), CASES_OK);
  assert_int_equal(n, 120);
  size_t n_fixed = 0;
  for (size_t i = 0; i < n; i++) n_fixed += list[i].free_mass == 0.0;
  assert_int_equal(n_fixed, 24);
  /* File order: UR3e first, fixed before its free masses. */
  assert_string_equal(list[0].robot->name, "UR3e");
  assert_int_equal(list[0].body_area->id, 10);
  assert_near(list[0].free_mass, 0.0, 0.0);
  assert_near(list[1].free_mass, 6.0, 0.0);
  free(list);
  assert_int_equal(cases_campaign_speed_count(&s->campaigns[0]), 9);  /* 50...450 mm/s */
  assert_int_equal(cases_campaign_speed_count(&s->campaigns[1]), 13); /* 50...650 mm/s */
  assert_near(cases_campaign_speed(&s->campaigns[1], 12), 0.650, 1e-12);
  assert_near(s->options.dt, 0.0, 0.0);
  /* the experiments ran with the robots' safety stop (seed Table 3; calibration README, issue 16) */
  assert_int_equal(s->options.drive, PHYS_DRIVE_STOP);
  assert_string_equal(s->options.output, "output/seed_test_plan");
  /* What it reproduces (seed §6.1, §6.2) and its companions (seed Fig. 2, §7), loaded from beside it. */
  assert_int_equal(s->published.accuracy_count, 2);
  assert_string_equal(s->published.accuracy[0].method, "converted");
  assert_near(s->published.accuracy[0].mean_dx_rel, 0.13, 1e-12);
  assert_near(s->published.accuracy[0].mean_dx_abs, 12, 1e-12);
  assert_near(s->published.accuracy[0].share_conservative, 0.90, 1e-12);
  assert_true(isnan(s->published.accuracy[1].share_conservative)); /* not published for p_app */
  assert_near(s->published.tol_share, 0.10, 1e-12);
  assert_true(isnan(s->published.tol_speed));
  assert_int_equal(s->companion_count, 2);
  const cases_study *fig2 = &s->companions[0], *s7 = &s->companions[1];
  assert_string_equal(fig2->name, "seed_fig2");
  assert_string_equal(s7->name, "seed_section7");
  assert_int_equal(fig2->published.speed_count, 4);
  assert_near(fig2->published.speeds[0].speed, 0.261, 1e-12); /* mm/s -> m/s */
  assert_near(fig2->published.speeds[1].gain, 0.76, 1e-12);    /* percent -> fraction */
  assert_near(fig2->published.speeds[1].free_mass, 18, 0);
  assert_near(fig2->published.speeds[3].faster_than, 18, 0);
  assert_near(fig2->published.tol_gain, 0.05, 1e-12);
  assert_string_equal(s7->published.speeds[3].method, "converted_triangle");
  assert_near(s7->published.speeds[3].speed, 0.535, 1e-12);
  assert_non_null(s7->published.speeds[3].note); /* each figure the calibration misses says why */
  assert_null(s7->published.speeds[0].note);
}

static void test_apply_combination(void **state) {
  (void)state;
  const cases_study *s = cases_find_study(&real, "seed_test_plan");
  cases_combination *list = NULL;
  size_t n = 0;
  assert_int_equal(cases_study_expand(s, &list, &n), CASES_OK);
  const cases_combination *free_run = &list[1]; /* UR3e 2.1 kg, KOLROBOT, abdomen, 6 kg carrier */
  phys_model m;
  phys_device d;
  scenario_model(free_run, 0.3, PHYS_DRIVE_PASSIVE, &m, &d);
  assert_near(m.link_mass, free_run->payload->link_mass, 0.0);
  assert_near(m.drive_mass, free_run->payload->drive_mass, 0.0);
  assert_near(m.spring_stiffness, 10e3, 1e-9);                  /* abdomen: 10 N/mm */
  assert_near(m.pad_stiffness, cases_find_material(&real, "SH10")->stiffness, 0.0);
  assert_near(m.free_mass, 6.0, 0.0);
  assert_near(m.guide_friction, 0.5, 0.0);        /* devices.yaml: sliding 0.5 N, static 2 N (issue 16) */
  assert_near(m.guide_static_friction, 2.0, 0.0);
  assert_near(m.front_mass, 1.0, 0.0);
  assert_near(m.force_threshold, 50.0, 0.0);
  phys_options o;
  phys_options_default(&o);
  if (phys_model_check(&m, &o, msg, sizeof msg) != PHYS_OK) fail_msg("%s", msg);
  assert_near(d.sample_rate, 10e3, 0.0); /* KOLROBOT records at 10 kHz */
  scenario_model(&list[0], 0.3, PHYS_DRIVE_PASSIVE, &m, &d); /* fixed */
  assert_near(m.free_mass, 0.0, 0.0);
  assert_near(m.guide_friction, 0.0, 0.0);
  free(list);
}

static void test_cases_dir(void **state) {
  (void)state;
  const char *saved = getenv("PFMD_CASES");
  char *copy = saved ? strdup(saved) : NULL;
  setenv("PFMD_CASES", "/from/env", 1);
  assert_string_equal(cases_dir("/explicit"), "/explicit");
  assert_string_equal(cases_dir(NULL), "/from/env");
  unsetenv("PFMD_CASES");
  assert_string_equal(cases_dir(""), PFMD_CASES_DIR);
  if (copy) setenv("PFMD_CASES", copy, 1);
  free(copy);
}

/* ---------------------------------------------------------------------------------------------- */
/* Part 2: malformed files                                                                         */

typedef cases_status (*loader)(const char *path, cases_set *set, char *msg, size_t size);

/* A study is loaded against the real set. */
static cases_status load_study_file(const char *path, cases_set *set, char *out, size_t size) {
  (void)set;
  cases_study study;
  cases_status st = cases_load_study(path, &real, &study, out, size);
  cases_study_free(&study);
  return st;
}

static void write_tmp(const char *name, const char *text, char *path, size_t size) {
  snprintf(path, size, "%s/%s", tmp_dir, name);
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  fputs(text, f);
  fclose(f);
}

/* Writes `text` to tmp/`name`, loads it, and expects CASES_ERR_INVALID with "path:line:column: " at the
 * start of the message and `fragment` in it. */
static void expect_error(loader load, const char *name, const char *text, int line, int column,
                         const char *fragment) {
  char path[512], prefix[600];
  write_tmp(name, text, path, sizeof path);
  cases_set set = {0};
  msg[0] = '\0';
  cases_status st = load(path, &set, msg, sizeof msg);
  cases_free(&set);
  if (st != CASES_ERR_INVALID) fail_msg("status %d for %s, message: %s", st, name, msg);
  snprintf(prefix, sizeof prefix, "%s:%d:%d: ", path, line, column);
  if (strncmp(msg, prefix, strlen(prefix)) != 0) fail_msg("expected '%s...', got '%s'", prefix, msg);
  if (!strstr(msg, fragment)) fail_msg("expected '%s' in '%s'", fragment, msg);
}

/* A valid body areas file, lines 1-10; the tests below change one thing in it. */
#define BODY_HEAD                                                  \
  "regions:\n"                                                     \
  "  - {name: chest, spring_N_per_mm: 25, effective_mass_kg: 40}\n" \
  "body_areas:\n"
#define BODY_AREA_8                      \
  "  - id: 8\n"                          \
  "    name: sternum\n"                  \
  "    region: chest\n"                  \
  "    pressure_N_per_cm2: 120\n"        \
  "    force_N: 140\n"                   \
  "    transient_factor: 2\n"            \
  "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n"

static void test_valid_template_loads(void **state) {
  (void)state;
  char path[512];
  write_tmp("body_areas.yaml", BODY_HEAD BODY_AREA_8, path, sizeof path);
  cases_set set = {0};
  assert_int_equal(cases_load_body_areas(path, &set, msg, sizeof msg), CASES_OK);
  assert_int_equal(set.body_area_count, 1);
  cases_free(&set);
}

static void test_unknown_key_suggests(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                         "    force_N: 140\n    transient_factor: 2\n"
                         "    pfmd: {sprng_N_per_mm: 25, pad: SH70, basis: test}\n",
               10, 12, "unknown key 'sprng_N_per_mm'; did you mean 'spring_N_per_mm'?");
  /* Far from every key: no guess, the valid keys instead. */
  expect_error(cases_load_body_areas, "body_areas.yaml", BODY_HEAD BODY_AREA_8 "colour: blue\n", 11, 1,
               "unknown key 'colour' in the body areas file (valid keys: regions, body_areas)");
}

static void test_missing_key(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                         "    transient_factor: 2\n    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               4, 5, "missing key 'force_N' in a body area");
}

static void test_wrong_type(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                         "    force_N: high\n    transient_factor: 2\n"
                         "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               8, 14, "expected a number for 'force_N', not 'high'");
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                         "    force_N: \"140\"\n    transient_factor: 2\n"
                         "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               8, 14, "not the quoted text '140'");
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8.5\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                         "    force_N: 140\n    transient_factor: 2\n"
                         "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               4, 9, "expected a whole number for 'id'");
  expect_error(cases_load_body_areas, "body_areas.yaml", "regions: chest\nbody_areas: []\n", 1, 10,
               "expected a list for 'regions'");
}

static void test_out_of_range(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 30\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                         "    force_N: 140\n    transient_factor: 2\n"
                         "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               4, 9, "'id' must lie in [1, 29] (got 30)");
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 0\n"
                         "    force_N: 140\n    transient_factor: 2\n"
                         "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               7, 25, "'pressure_N_per_cm2' must be > 0 (got 0)");
}

static void test_negative_mass(void **state) {
  (void)state;
  expect_error(cases_load_devices, "devices.yaml",
               "impactor: {shape: cylinder, diameter_mm: 50}\n"
               "devices:\n"
               "  - name: KOLROBOT\n"
               "    maker: IFA\n"
               "    range_min_N: 0\n"
               "    range_max_N: 1000\n"
               "    sample_rate_Hz: 10000\n"
               "    free_masses_kg: [6, 12]\n"
               "    bumper_mass_kg: -0.1\n"
               "    bumper_mass_basis: assumed\n"
               "    guide_friction_N: 2\n",
               9, 21, "'bumper_mass_kg' must be > 0 (got -0.1)");
  expect_error(cases_load_body_areas, "body_areas.yaml",
               "regions:\n  - {name: chest, spring_N_per_mm: 25, effective_mass_kg: -40}\n"
               "body_areas: []\n", 2, 59, "'effective_mass_kg' must be > 0 (got -40)");
}

static void test_duplicate_id(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD BODY_AREA_8
               "  - id: 8\n    name: pectoral muscle\n    region: chest\n    pressure_N_per_cm2: 170\n"
               "    force_N: 140\n    transient_factor: 2\n"
               "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               11, 9, "duplicate body area id 8 (first at line 4)");
  expect_error(cases_load_body_areas, "body_areas.yaml",
               "regions:\n  - {name: chest, spring_N_per_mm: 25, effective_mass_kg: 40, name: x}\nbody_areas: []\n",
               2, 63, "duplicate key 'name' in a region");
}

#define MATERIAL_HEAD "materials:\n  - name: X\n    shore_A: 70\n    shore_tolerance_A: 5\n    illustrative: true\n"

static void test_pad_law_errors(void **state) {
  (void)state;
  expect_error(cases_load_materials, "materials.yaml",
               MATERIAL_HEAD "    pad_law: kelvin-voigt\n    stiffness_N_per_mm: 900\n    damping_N_s_per_m: 100\n"
                             "    exponent: 1.5\n", 9, 15, "'exponent' belongs to pad_law hunt-crossley, not kelvin-voigt");
  expect_error(cases_load_materials, "materials.yaml",
               MATERIAL_HEAD "    pad_law: hunt-crossley\n    force_at_1mm_N: 52\n    exponent: 1.5\n", 2, 5,
               "pad_law hunt-crossley needs 'damping_s_per_m'");
  expect_error(cases_load_materials, "materials.yaml",
               MATERIAL_HEAD "    pad_law: tabulated\n    compression_mm: [0, 1, 2]\n    force_N: [0, 90, 80]\n"
                             "    loss_factor: 0.1\n    loss_frequency_Hz: 10\n", 8, 22,
               "forces must increase with compression (80 N after 90 N)");
  expect_error(cases_load_materials, "materials.yaml",
               MATERIAL_HEAD "    pad_law: tabulated\n    compression_mm: [0, 1, 2]\n    force_N: [0, 90]\n"
                             "    loss_factor: 0.1\n    loss_frequency_Hz: 10\n", 8, 14,
               "'force_N' needs one force per compression");
  expect_error(cases_load_materials, "materials.yaml",
               MATERIAL_HEAD "    pad_law: tabulated\n    compression_mm: [1, 2]\n    force_N: [10, 90]\n"
                             "    loss_factor: 0.1\n    loss_frequency_Hz: 10\n", 7, 21,
               "the curve starts at 0 mm and 0 N");
}

static void test_unknown_reference(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml",
               BODY_HEAD "  - id: 8\n    name: sternum\n    region: chset\n    pressure_N_per_cm2: 120\n"
                         "    force_N: 140\n    transient_factor: 2\n"
                         "    pfmd: {spring_N_per_mm: 25, pad: SH70, basis: test}\n",
               6, 13, "unknown region 'chset'; did you mean 'chest'?");
}

static void test_not_yaml(void **state) {
  (void)state;
  expect_error(cases_load_body_areas, "body_areas.yaml", "regions: [unclosed\nbody_areas: {\n", 2, 11,
               "not valid YAML");
  expect_error(cases_load_materials, "materials.yaml", "materials:\n  - name: \x01\x02\n", 2, 11,
               "not valid YAML: control characters are not allowed");
  expect_error(cases_load_materials, "materials.yaml", "just some words\n", 1, 1,
               "expected a mapping (key: value) for the materials file, not 'just some words'");
  expect_error(cases_load_robots, "robots.yaml", "robots: []\n---\nrobots: []\n", 3, 1, "a second YAML document");
}

static void test_empty_file(void **state) {
  (void)state;
  expect_error(cases_load_robots, "robots.yaml", "", 1, 1, "empty file");
  expect_error(cases_load_robots, "robots.yaml", "# only a comment\n", 1, 1, "empty file");
}

static void test_missing_file(void **state) {
  (void)state;
  cases_set set = {0};
  assert_int_equal(cases_load_robots("/nonexistent/robots.yaml", &set, msg, sizeof msg), CASES_ERR_IO);
  assert_non_null(strstr(msg, "/nonexistent/robots.yaml: cannot open"));
  assert_int_equal(cases_load_all("/nonexistent", &set, msg, sizeof msg), CASES_ERR_IO);
  assert_non_null(strstr(msg, "PFMD_CASES"));
  assert_int_equal(set.body_area_count, 0);
}

static void test_robot_checks(void **state) {
  (void)state;
  static const char head[] =
      "robots:\n"
      "  - name: UR3e\n"
      "    maker: Universal Robots\n"
      "    rated_payload_kg: 3\n"
      "    force_threshold_N: 50\n"
      "    speed_min_mm_s: 50\n"
      "    speed_max_mm_s: 450\n"
      "    joint_configuration_deg: [-90, -120, -126, 247, -90]\n"
      "    moving_mass_kg: 11.2\n"
      "    moving_mass_basis: test\n"
      "    payloads:\n"
      "      - {mass_kg: 2.1, percent_of_rated_payload: 70, link_mass_kg: -4, drive_mass_kg: 1.6,\n"
      "         joint_stiffness_N_per_mm: 2000, basis: test}\n";
  expect_error(cases_load_robots, "robots.yaml", head, 8, 30, "expected 6 values for 'joint_configuration_deg', got 5");
  expect_error(cases_load_robots, "robots.yaml",
               "robots:\n  - name: UR3e\n    maker: UR\n    rated_payload_kg: 3\n    force_threshold_N: 50\n"
               "    speed_min_mm_s: 50\n    speed_max_mm_s: 450\n"
               "    joint_configuration_deg: [-90, -120, -126, 247, -90, 0]\n"
               "    moving_mass_kg: 11.2\n    moving_mass_basis: test\n    payloads:\n"
               "      - {mass_kg: 2.1, percent_of_rated_payload: 70, link_mass_kg: -4, drive_mass_kg: 1.6,\n"
               "         joint_stiffness_N_per_mm: 2000, basis: test}\n",
               12, 68, "'link_mass_kg' must be > 0 (got -4)");
  expect_error(cases_load_robots, "robots.yaml",
               "robots:\n  - name: UR3e\n    maker: UR\n    rated_payload_kg: 3\n    force_threshold_N: 50\n"
               "    speed_min_mm_s: 50\n    speed_max_mm_s: 450\n"
               "    joint_configuration_deg: [-90, -120, -126, 247, -90, 0]\n"
               "    moving_mass_kg: 11.2\n    moving_mass_basis: test\n    payloads:\n"
               "      - {mass_kg: 2.1, percent_of_rated_payload: 50, link_mass_kg: 4, drive_mass_kg: 1.6,\n"
               "         joint_stiffness_N_per_mm: 2000, basis: test}\n",
               12, 50, "but 2.1 kg of the rated 3 kg is 70.0 %");
}

/* A study's first two lines; each test writes one campaign with one thing wrong. */
#define STUDY_HEAD "name: t\ncampaigns:\n"

/* Any payload (robot_payload.h): between two pinned UR10e payloads the kinematics with the calibrated
 * factor give the pinned masses back (m_D to the factor's rounding where it was calibrated, within the
 * spread of Khatib's m_D elsewhere; m_L within the spread of Khatib's arm share, 4.9-5.4 vs 5.29 kg), c_T
 * the calibrated one; a pinned payload keeps its values; negative payloads and robots without a payload
 * model are refused. */
static void test_any_payload(void **state) {
  (void)state;
  const cases_robot *ur10e = cases_find_robot(&real, "UR10e");
  cases_payload p;
  assert_int_equal(cases_robot_two_mass(ur10e, 5.0, &p, msg, sizeof msg), CASES_OK);
  assert_true(p.from_kinematics);
  assert_false(p.above_rated);
  assert_near(p.percent_of_rated, 50, 1e-9);
  double ml_lo = cases_find_payload(ur10e, 3.6)->link_mass, ml_hi = cases_find_payload(ur10e, 6.9)->link_mass;
  double interpolated = ml_lo + (5.0 - 3.6) / (6.9 - 3.6) * (ml_hi - ml_lo);
  assert_near(p.link_mass, interpolated, 0.4);
  assert_true(p.link_mass > ml_lo && p.link_mass < ml_hi);
  assert_near(p.drive_mass, 12.93, 0.03 * 12.93);
  assert_near(p.joint_stiffness, cases_find_payload(ur10e, 6.9)->joint_stiffness, 0.0);
  assert_non_null(strstr(p.basis, "payload_model"));
  cases_two_mass_free(&p);
  /* where each robot's factor was calibrated, its kinematic m_D is the pinned one */
  static const struct { const char *robot; double payload; } calibrated[] = {{"UR10e", 6.9}, {"UR3e", 2.1},
                                                                              {"M0607", 0.6}};
  for (size_t i = 0; i < sizeof calibrated / sizeof calibrated[0]; i++) {
    const cases_robot *r = cases_find_robot(&real, calibrated[i].robot);
    double ml = 0, md = 0;
    assert_int_equal(cases_robot_khatib(r, calibrated[i].payload, r->payload_model.rotor_inertia_factor, &ml, &md,
                                        msg, sizeof msg), CASES_OK);
    assert_near(md, cases_find_payload(r, calibrated[i].payload)->drive_mass, 0.01);
    /* m_L: Khatib's; the UR10e's pinned arm share (5.29 kg) was fitted, Khatib gives 5.26 kg at 6.9 kg */
    assert_near(ml, cases_find_payload(r, calibrated[i].payload)->link_mass, 0.05);
  }
  /* a pinned payload is the table's, flagged above the rated 10 kg */
  assert_int_equal(cases_robot_two_mass(ur10e, 10.2, &p, msg, sizeof msg), CASES_OK);
  assert_false(p.from_kinematics);
  assert_true(p.above_rated);
  assert_near(p.drive_mass, 12.93, 0.0);
  assert_near(p.link_mass, 15.49, 0.0);
  assert_int_equal(cases_robot_two_mass(ur10e, 12.5, &p, msg, sizeof msg), CASES_OK);
  assert_true(p.from_kinematics && p.above_rated);
  assert_true(p.link_mass > 12.5);
  cases_two_mass_free(&p);
  assert_int_equal(cases_robot_two_mass(ur10e, -0.5, &p, msg, sizeof msg), CASES_ERR_INVALID);
  assert_non_null(strstr(msg, "must be >= 0 kg"));
  cases_robot bare = *ur10e;
  bare.payload_model.given = 0;
  assert_int_equal(cases_robot_two_mass(&bare, 5.0, &p, msg, sizeof msg), CASES_ERR_INVALID);
  assert_non_null(strstr(msg, "pins only the payloads 3.6, 6.9, 10.2 kg and has no payload_model"));
}

static void test_study_errors(void **state) {
  (void)state;
  expect_error(load_study_file, "study.yaml",
               STUDY_HEAD "  - robot: UR5e\n    payloads_kg: [2.1]\n    devices: [KOLROBOT]\n"
                          "    body_areas: [10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\n",
               3, 12, "unknown robot 'UR5e'; did you mean 'UR3e'?");
  expect_error(load_study_file, "study.yaml",
               STUDY_HEAD "  - robot: UR10e\n    payloads_kg: [-1]\n    devices: [KOLROBOT]\n"
                          "    body_areas: [10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\n",
               4, 19, "'payloads_kg' must be >= 0 (got -1)");
  expect_error(load_study_file, "study.yaml",
               STUDY_HEAD "  - robot: UR10e\n    payloads_kg: [5, 5.0004]\n    devices: [KOLROBOT]\n"
                          "    body_areas: [10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\n",
               4, 22, "payload 5.0004 kg is listed twice");
  expect_error(load_study_file, "study.yaml",
               STUDY_HEAD "  - robot: UR10e\n    payloads_kg: [6.9]\n    devices: [KOLROBOT, PRMZ]\n"
                          "    body_areas: [10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\n",
               5, 25, "unknown device 'PRMZ'; did you mean 'PRMS'?");
  expect_error(load_study_file, "study.yaml",
               STUDY_HEAD "  - robot: UR10e\n    payloads_kg: [6.9]\n    devices: [PRMS]\n"
                          "    body_areas: [10, 10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\n",
               6, 22, "body area 10 is listed twice");
  expect_error(load_study_file, "study.yaml",
               STUDY_HEAD "  - robot: UR10e\n    payloads_kg: [6.9]\n    devices: [PRMS]\n"
                          "    body_areas: [10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\n"
                          "options: {drive: brake}\n",
               8, 18, "unknown drive 'brake' (allowed: passive, stop)");
}

/* A study of one set-up (UR10e 6.9 kg, KOLROBOT, area 25, its free 6, 12, 17, 22 kg), lines 1-7; `published:`
 * and `companions:` follow from line 8. NAMED_SETUP names it. */
#define NAMED_SETUP(name)                                                                          \
  "name: " name "\ncampaigns:\n  - robot: UR10e\n    payloads_kg: [6.9]\n    devices: [KOLROBOT]\n" \
  "    body_areas: [25]\n    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}\n"
#define ONE_SETUP NAMED_SETUP("t")

static void test_published_errors(void **state) {
  (void)state;
  char path[512];
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published: {source: s, speeds: [{method: free, speed_mm_s: 5}]}\n",
               8, 33, "'free_mass_kg' is needed for method free");
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published:\n  source: s\n  speeds:\n"
                         "    - {method: free, free_mass_kg: 18, speed_mm_s: 5, gain_percent: 7}\n",
               11, 7, "give exactly one of speed_mm_s, gain_percent, faster_than_free_mass_kg");
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published:\n  source: s\n  speeds:\n"
                         "    - {method: converted, free_mass_kg: 7, gain_percent: 60}\n",
               11, 7, "the study runs no free PFMD of 7 kg");
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published:\n  source: s\n  speeds:\n    - {method: fixed, gain_percent: 5}\n",
               11, 7, "the fixed PFMD's figure is a speed_mm_s");
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published:\n  source: s\n  speeds:\n    - {method: fixed, free_mass_kg: 6, speed_mm_s: 5}\n",
               11, 7, "the fixed PFMD has no free mass");
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published:\n  source: s\n  speeds:\n    - {method: fixd, speed_mm_s: 261}\n",
               11, 16, "unknown method 'fixd'; did you mean 'fixed'?");
  expect_error(load_study_file, "study.yaml",
               ONE_SETUP "published:\n  source: s\n  accuracy:\n    - {method: free, mean_dx_rel_percent: 13}\n",
               11, 16, "unknown method 'free'");
  expect_error(load_study_file, "study.yaml", ONE_SETUP "published: {source: s, tolerances: {speed: 3}}\n", 8, 37,
               "unknown key 'speed'");
  /* Published speeds need one set-up: the fixed PFMD they are compared with. */
  expect_error(load_study_file, "study.yaml",
               "name: t\ncampaigns:\n  - robot: UR10e\n    payloads_kg: [3.6, 6.9]\n    devices: [KOLROBOT]\n"
               "    body_areas: [25]\n    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}\n"
               "published: {source: s, speeds: [{method: fixed, speed_mm_s: 261}]}\n",
               8, 32, "this one has 2 set-ups");
  /* Companions: files beside the study, one level, distinct names. */
  write_tmp("comp.yaml", ONE_SETUP "published: {source: s, speeds: [{method: fixed, speed_mm_s: 261}]}\n", path,
            sizeof path);
  write_tmp("main.yaml", "name: main\ncampaigns:\n  - robot: UR3e\n    payloads_kg: [2.1]\n    devices: [KOLROBOT]\n"
            "    body_areas: [10]\n    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}\ncompanions: [comp.yaml]\n",
            path, sizeof path);
  cases_study study;
  assert_int_equal(cases_load_study(path, &real, &study, msg, sizeof msg), CASES_OK);
  assert_int_equal(study.companion_count, 1);
  assert_string_equal(study.companions[0].name, "t");
  assert_near(study.companions[0].published.speeds[0].speed, 0.261, 1e-12);
  cases_study_free(&study);
  expect_error(load_study_file, "study.yaml", ONE_SETUP "companions: [nowhere.yaml]\n", 8, 14,
               "companion 'nowhere.yaml': no such file beside the study nor in ");
  /* ...else in cases/studies, as `sweep NAME` finds studies */
  write_tmp("main.yaml", NAMED_SETUP("m") "companions: [seed_section7.yaml]\n", path, sizeof path);
  assert_int_equal(cases_load_study(path, &real, &study, msg, sizeof msg), CASES_OK);
  assert_string_equal(study.companions[0].name, "seed_section7");
  cases_study_free(&study);
  expect_error(load_study_file, "study.yaml", NAMED_SETUP("u") "companions: [comp.yaml, comp.yaml]\n", 8, 25,
               "two companions are named 't'");
  expect_error(load_study_file, "twice.yaml", ONE_SETUP "companions: [main.yaml]\n", 8, 14,
               "companion 'main.yaml': ");
  assert_non_null(strstr(msg, "main.yaml:8:13: a companion study has no companions of its own; one level only"));
  expect_error(load_study_file, "study.yaml", ONE_SETUP "companions: [/dev/stdin]\n", 8, 14,
               "companion '/dev/stdin' is not a regular file");
  /* A study that names itself is refused before it is read again (no endless recursion). */
  expect_error(load_study_file, "self.yaml", NAMED_SETUP("s") "companions: [self.yaml]\n", 8, 14,
               "companion 'self.yaml': ");
  assert_non_null(strstr(msg, "self.yaml:8:13: a companion study has no companions of its own"));
  expect_error(load_study_file, "study.yaml", ONE_SETUP "companions: [comp.yaml]\n", 8, 14,
               "a study cannot be its own companion");
}

static void test_unknown_pad_link(void **state) {
  (void)state;
  char path[512];
  write_tmp("body_areas.yaml",
            BODY_HEAD "  - id: 8\n    name: sternum\n    region: chest\n    pressure_N_per_cm2: 120\n"
                      "    force_N: 140\n    transient_factor: 2\n"
                      "    pfmd: {spring_N_per_mm: 25, pad: SH71, basis: test}\n",
            path, sizeof path);
  cases_set set = {0};
  assert_int_equal(cases_load_body_areas(path, &set, msg, sizeof msg), CASES_OK);
  set.materials = real.materials; /* borrowed: unhooked before cases_free */
  set.material_count = real.material_count;
  assert_int_equal(cases_link(&set, msg, sizeof msg), CASES_ERR_INVALID);
  set.materials = NULL;
  set.material_count = 0;
  cases_free(&set);
  char expected[600];
  snprintf(expected, sizeof expected, "%s:10:38: unknown pad material 'SH71'; did you mean 'SH70'?", path);
  assert_string_equal(msg, expected);
}

int main(void) {
  const struct CMUnitTest real_tests[] = {
      cmocka_unit_test(test_body_areas_table_a2), cmocka_unit_test(test_regions_table_a3),
      cmocka_unit_test(test_pfmd_combinations),   cmocka_unit_test(test_materials),
      cmocka_unit_test(test_progressive_materials),
      cmocka_unit_test(test_devices),             cmocka_unit_test(test_robots),
      cmocka_unit_test(test_robot_kinematics),    cmocka_unit_test(test_seed_study),
      cmocka_unit_test(test_apply_combination),   cmocka_unit_test(test_cases_dir),
      cmocka_unit_test(test_any_payload),
  };
  const struct CMUnitTest malformed_tests[] = {
      cmocka_unit_test(test_valid_template_loads), cmocka_unit_test(test_unknown_key_suggests),
      cmocka_unit_test(test_missing_key),          cmocka_unit_test(test_wrong_type),
      cmocka_unit_test(test_out_of_range),         cmocka_unit_test(test_negative_mass),
      cmocka_unit_test(test_duplicate_id),         cmocka_unit_test(test_unknown_reference),
      cmocka_unit_test(test_pad_law_errors),
      cmocka_unit_test(test_not_yaml),             cmocka_unit_test(test_empty_file),
      cmocka_unit_test(test_missing_file),         cmocka_unit_test(test_robot_checks),
      cmocka_unit_test(test_study_errors),         cmocka_unit_test(test_unknown_pad_link),
      cmocka_unit_test(test_published_errors),
  };
  int failures = cmocka_run_group_tests_name("cases: the real cases/", real_tests, setup_real, teardown_real);
  failures += cmocka_run_group_tests_name("cases: malformed files", malformed_tests, setup_tmp, teardown_tmp);
  return failures;
}
