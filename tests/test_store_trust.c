/* tests/test_store_trust.c: what makes the results store's numbers trustworthy (issue 14): SHA-256, the
 * identity of a configuration (every parameter changes it, explorer/study/scenario.h), the plan of a run
 * (exports and summaries hold the latest run's scenarios only), the extrapolated and conservative marks,
 * the integrity and version checks on opening (and --fresh's replacement), and the folder lock. */
#include <errno.h>
#include <ftw.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>
#include <sqlite3.h>

#include "explorer/store/hash.h"
#include "explorer/store/store.h"
#include "store_fixture.h"
#include "explorer/study/scenario.h"

static char msg[1024];

/* Runs SQL on a file with plain SQLite. */
static void raw_exec(const char *path, const char *sql) {
  sqlite3 *db = NULL;
  assert_int_equal(sqlite3_open(path, &db), SQLITE_OK);
  char *error = NULL;
  if (sqlite3_exec(db, sql, NULL, NULL, &error) != SQLITE_OK) fail_msg("%s: %s", sql, error ? error : "?");
  assert_int_equal(sqlite3_close(db), SQLITE_OK);
}

/* ---- SHA-256 ------------------------------------------------------------------------------------ */

static void test_sha256_known_values(void **state) {
  fixture *f = *state;
  char hex[STORE_HASH_HEX_SIZE];
  store_hash_of("", 0, hex);
  assert_string_equal(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  store_hash_of("abc", 3, hex);
  assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const char *two_blocks = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  store_hash_of(two_blocks, strlen(two_blocks), hex);
  assert_string_equal(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  /* added in pieces, or from a file: the same */
  store_hash h;
  store_hash_init(&h);
  for (const char *p = two_blocks; *p; p += 7) store_hash_add(&h, p, strlen(p) < 7 ? strlen(p) : 7);
  store_hash_hex(&h, hex);
  assert_string_equal(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  char path[160];
  snprintf(path, sizeof path, "%s/abc.txt", f->dir);
  FILE *fp = fopen(path, "w");
  assert_non_null(fp);
  fputs("abc", fp);
  fclose(fp);
  store_hash_init(&h);
  assert_int_equal(store_hash_add_file(&h, path), 0);
  store_hash_hex(&h, hex);
  assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  store_hash_init(&h);
  assert_int_equal(store_hash_add_file(&h, "/nonexistent/file"), -1);
}

/* ---- the identity of a configuration ------------------------------------------------------------ */

/* A set-up with every parameter different from the others and from 0 (so a swap would show). */
static scenario_setup sample_setup(void) {
  scenario_setup s;
  memset(&s, 0, sizeof s);
  phys_model_default(&s.model);
  phys_options_default(&s.options);
  phys_device_default(&s.device);
  s.model.drive_mass = 3.5, s.model.link_mass = 9.25, s.model.free_mass = 17.1, s.model.guide_friction = 4;
  s.model.gravity = 0.5, s.model.force_threshold = 150, s.model.joint_damping = 20;
  s.options.onset_force = 0.25;
  s.device.noise_std = 0.125;
  return s;
}

static void assert_key_changes(const scenario_setup *s, const char *base, const char *what) {
  char key[SCENARIO_KEY_SIZE];
  scenario_config_key(s, key);
  if (strcmp(key, base) == 0) fail_msg("changing %s does not change the configuration's key", what);
}

/* Changes `what` by the smallest step and fails unless the key changes. */
static void assert_nudge_changes(const scenario_setup *s, double *field, const char *base, const char *what) {
  scenario_setup t = *s;
  double *x = (double *)((char *)&t + ((char *)field - (char *)s));
  *x = nextafter(*x, INFINITY);
  assert_key_changes(&t, base, what);
}

/* The mechanisms of issue 16 count once a model has them (and only then: an unused one leaves the key). */
static void test_mechanism_identities(const scenario_setup *s, const char *base) {
  char key[SCENARIO_KEY_SIZE];
  scenario_setup t = *s;
  t.model.controller_cycle *= 2, t.model.coupling_damping = 7, t.model.mount_mass = 3; /* unused: no change */
  scenario_config_key(&t, key);
  assert_string_equal(key, base);
  t = *s, t.model.drive = PHYS_DRIVE_STOP;
  scenario_config_key(&t, key);
  assert_nudge_changes(&t, &t.model.controller_cycle, key, "the controller cycle");
  assert_nudge_changes(&t, &t.model.drive_force_limit, key, "the drive force limit");
  t = *s, t.model.front_mass = 2, t.model.coupling_stiffness = 5e4, t.model.coupling_damping = 20;
  scenario_config_key(&t, key);
  assert_key_changes(&t, base, "a coupled front");
  assert_nudge_changes(&t, &t.model.front_mass, key, "the front mass");
  assert_nudge_changes(&t, &t.model.coupling_stiffness, key, "the coupling stiffness");
  assert_nudge_changes(&t, &t.model.coupling_damping, key, "the coupling damping");
  t = *s, t.model.guide_static_friction = 2 * t.model.guide_friction;
  assert_key_changes(&t, base, "a static friction above the sliding one");
  t = *s, t.model.free_mass = 0, t.model.mount_mass = 20, t.model.mount_stiffness = 2e6, t.model.mount_damping = 9;
  scenario_config_key(&t, key);
  assert_nudge_changes(&t, &t.model.mount_mass, key, "the mount mass");
  assert_nudge_changes(&t, &t.model.mount_stiffness, key, "the mount stiffness");
  assert_nudge_changes(&t, &t.model.mount_damping, key, "the mount damping");
  t = *s, t.model.pad_law = PHYS_PAD_TABULATED, t.model.pad_table_count = 3;
  t.model.pad_table_compression[1] = 1e-3, t.model.pad_table_compression[2] = 2e-3;
  t.model.pad_table_force[1] = 900, t.model.pad_table_force[2] = 2000, t.model.pad_loss_factor = 0.1;
  scenario_config_key(&t, key);
  assert_nudge_changes(&t, &t.model.pad_table_force[1], key, "a point of the pad curve");
  assert_nudge_changes(&t, &t.model.pad_table_compression[1], key, "a compression of the pad curve");
  assert_nudge_changes(&t, &t.model.pad_loss_factor, key, "the loss factor");
  assert_nudge_changes(&t, &t.model.pad_loss_frequency, key, "the loss frequency");
}

/* Every parameter that determines a result changes the key; the speed does not (it is the scenario's).
 * The size checks fail when physics/ grows a field: add it to scenario_parameters, then here. */
static void test_every_parameter_changes_the_identity(void **state) {
  (void)state;
  assert_int_equal(sizeof(phys_model), 496);
  assert_int_equal(sizeof(phys_options), 72);
  assert_int_equal(sizeof(phys_device), 32);
  scenario_setup s = sample_setup();
  char base[SCENARIO_KEY_SIZE], again[SCENARIO_KEY_SIZE];
  scenario_config_key(&s, base);
  scenario_config_key(&s, again);
  assert_string_equal(base, again);
  assert_int_equal(strlen(base), 64);
#define DOUBLE_FIELD(f) {#f, offsetof(scenario_setup, f)}
  static const struct {
    const char *name;
    size_t offset;
  } doubles[] = {DOUBLE_FIELD(model.drive_mass),       DOUBLE_FIELD(model.link_mass),
                 DOUBLE_FIELD(model.joint_stiffness),  DOUBLE_FIELD(model.joint_damping),
                 DOUBLE_FIELD(model.force_threshold),  DOUBLE_FIELD(model.reaction_time),
                 DOUBLE_FIELD(model.brake_deceleration), DOUBLE_FIELD(model.pad_stiffness),
                 DOUBLE_FIELD(model.pad_damping),      DOUBLE_FIELD(model.bumper_mass),
                 DOUBLE_FIELD(model.spring_stiffness), DOUBLE_FIELD(model.free_mass),
                 DOUBLE_FIELD(model.guide_friction),   DOUBLE_FIELD(model.gravity),
                 DOUBLE_FIELD(options.dt),             DOUBLE_FIELD(options.accuracy),
                 DOUBLE_FIELD(options.dt_max),
                 DOUBLE_FIELD(options.approach_time),  DOUBLE_FIELD(options.max_duration),
                 DOUBLE_FIELD(options.settle_time),    DOUBLE_FIELD(options.onset_fraction),
                 DOUBLE_FIELD(options.onset_force),    DOUBLE_FIELD(device.sample_rate),
                 DOUBLE_FIELD(device.range_max),       DOUBLE_FIELD(device.noise_std)};
  for (size_t i = 0; i < sizeof doubles / sizeof doubles[0]; i++) {
    scenario_setup t = s;
    double *x = (double *)((char *)&t + doubles[i].offset);
    *x = nextafter(*x, INFINITY); /* the smallest change there is */
    assert_key_changes(&t, base, doubles[i].name);
  }
  scenario_setup t = s;
  t.model.drive = PHYS_DRIVE_STOP;
  assert_key_changes(&t, base, "the drive");
  t = s, t.model.pad_law = PHYS_PAD_HUNT_CROSSLEY;
  assert_key_changes(&t, base, "the pad law");
  scenario_setup hc = t; /* Hunt-Crossley: its exponent counts too */
  char hc_key[SCENARIO_KEY_SIZE];
  scenario_config_key(&hc, hc_key);
  t.model.pad_exponent += 0.25;
  assert_key_changes(&t, hc_key, "the pad exponent");
  t = s, t.options.solver_iterations++;
  assert_key_changes(&t, base, "the solver iterations");
  t = s, t.options.stop = PHYS_STOP_FEATURES_CERTAIN;
  assert_key_changes(&t, base, "the stop rule");
  t = s, t.device.seed++;
  assert_key_changes(&t, base, "the noise seed");
  test_mechanism_identities(&s, base);
  t = s, t.device_trace = 1;
  assert_key_changes(&t, base, "the trace analysed");
  t = s, t.model.speed = 0.3;
  scenario_config_key(&t, again);
  assert_string_equal(again, base);
  /* a scenario: its configuration and its exact speed */
  char k1[SCENARIO_KEY_SIZE], k2[SCENARIO_KEY_SIZE];
  scenario_key(base, 0.1, k1);
  scenario_key(base, nextafter(0.1, 1), k2);
  assert_string_not_equal(k1, k2);
  scenario_key(hc_key, 0.1, k2);
  assert_string_not_equal(k1, k2);
  scenario_key(base, 0.1, k2);
  assert_string_equal(k1, k2);
}

/* The parameters recorded are the ones hashed, with their units, and the kinds of the texts. */
static void test_parameters_recorded(void **state) {
  (void)state;
  scenario_setup s = sample_setup();
  store_parameter p[STORE_MAX_PARAMETERS];
  size_t n = scenario_parameters(&s, p);
  assert_true(n > 25 && n <= STORE_MAX_PARAMETERS);
  int seen = 0;
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < i; j++) assert_string_not_equal(p[i].name, p[j].name);
    if (strcmp(p[i].name, "link_mass_kg") == 0) assert_true(p[i].value == 9.25), seen |= 1;
    if (strcmp(p[i].name, "pad_law") == 0) assert_string_equal(p[i].text, "kelvin_voigt"), seen |= 2;
    if (strcmp(p[i].name, "drive") == 0) assert_string_equal(p[i].text, "passive"), seen |= 4;
    if (strcmp(p[i].name, "spring_stiffness_N_per_m") == 0) assert_true(p[i].value == s.model.spring_stiffness), seen |= 8;
    if (strcmp(p[i].name, "trace") == 0) assert_string_equal(p[i].text, "simulation"), seen |= 16;
  }
  assert_int_equal(seen, 31);
}

/* The identity of a configuration's permissible speeds: its configuration, the limit, Annex A's inputs
 * and the speeds studied. */
static void test_speeds_identity(void **state) {
  (void)state;
  cases_region region = {.name = "chest", .spring_stiffness = 25e3, .effective_mass = 40};
  cases_body_area area = {.id = 8, .name = "sternum", .region = &region, .force_limit = 140, .transient_factor = 2};
  cases_robot robot = {.name = "UR10e", .moving_mass = 33.5};
  cases_payload payload = {.mass = 10.2};
  cases_device device = {.name = "KOLROBOT"};
  cases_campaign campaign = {.speed_from = 0.05, .speed_to = 0.9, .speed_step = 0.05};
  cases_combination c = {&campaign, &robot, &payload, &device, &area, 17.1, {{0}}, 0, 0};
  char base[SCENARIO_KEY_SIZE], key[SCENARIO_KEY_SIZE];
  scenario_speeds_key(&c, "configuration", base);
  scenario_speeds_key(&c, "other configuration", key);
  assert_string_not_equal(base, key);
  campaign.speed_to = 0.65;
  scenario_speeds_key(&c, "configuration", key);
  assert_string_not_equal(base, key); /* a narrower range is another search */
  campaign.speed_to = 0.9, area.force_limit = 130;
  scenario_speeds_key(&c, "configuration", key);
  assert_string_not_equal(base, key);
  area.force_limit = 140, robot.moving_mass = 30;
  scenario_speeds_key(&c, "configuration", key);
  assert_string_not_equal(base, key);
  robot.moving_mass = 33.5, region.spring_stiffness = 10e3;
  scenario_speeds_key(&c, "configuration", key);
  assert_string_not_equal(base, key);
  region.spring_stiffness = 25e3;
  scenario_speeds_key(&c, "configuration", key);
  assert_string_equal(base, key);
  char label[SCENARIO_LABEL_SIZE];
  scenario_label(&c, label);
  assert_string_equal(label, "UR10e|10.2 kg|KOLROBOT|area 8|free 17.1 kg");
}

/* ---- the plan of a run ---------------------------------------------------------------------------- */

static void put_config(store *s, const char *key, double free_mass) {
  store_configuration c;
  memset(&c, 0, sizeof c);
  snprintf(c.key, sizeof c.key, "%s", key);
  snprintf(c.label, sizeof c.label, "label %s", key);
  snprintf(c.robot, sizeof c.robot, "UR10e");
  snprintf(c.device, sizeof c.device, "KOLROBOT");
  c.payload_kg = 10.2, c.body_area = 8, c.free_mass_kg = free_mass;
  c.parameter_count = 2;
  snprintf(c.parameters[0].name, sizeof c.parameters[0].name, "link_mass_kg");
  c.parameters[0].value = 9.25;
  snprintf(c.parameters[1].name, sizeof c.parameters[1].name, "drive");
  snprintf(c.parameters[1].text, sizeof c.parameters[1].text, "stop");
  bool existed = true;
  CHECK(store_put_configuration(s, &c, &existed, msg, sizeof msg));
}

/* A fixed and a free scenario of configurations fixed/free `tag` at `speed`, their impacts and the
 * conversion (dx_abs = dx). */
static void put_pair(store *s, const char *tag, double speed, double dx) {
  char fixed_cfg[32], free_cfg[32], fixed_key[64], free_key[64];
  snprintf(fixed_cfg, sizeof fixed_cfg, "fixed-%s", tag);
  snprintf(free_cfg, sizeof free_cfg, "free-%s", tag);
  snprintf(fixed_key, sizeof fixed_key, "%s@%g", fixed_cfg, speed);
  snprintf(free_key, sizeof free_key, "%s@%g", free_cfg, speed);
  put_config(s, fixed_cfg, 0);
  put_config(s, free_cfg, 17.1);
  store_scenario_row a = {fixed_key, fixed_cfg, speed}, b = {free_key, free_cfg, speed};
  store_impact_row imp = {.peak_force_N = speed, .warnings = ""};
  CHECK(store_insert_scenario(s, &a, NULL, msg, sizeof msg));
  CHECK(store_insert_scenario(s, &b, NULL, msg, sizeof msg));
  CHECK(store_insert_impact(s, fixed_key, &imp, NULL, msg, sizeof msg));
  CHECK(store_insert_impact(s, free_key, &imp, NULL, msg, sizeof msg));
  store_conversion_row conv = {.dx_rel = dx / 100, .dx_abs_N = dx, .dx_rel_triangle = 0.1, .dx_abs_triangle_N = 10};
  CHECK(store_insert_conversion(s, free_key, fixed_key, &conv, NULL, msg, sizeof msg));
}

static void put_speed(store *s, const char *config, store_method m, double v, int extrapolated) {
  char speeds_key[40];
  snprintf(speeds_key, sizeof speeds_key, "speeds-%s", config);
  store_speed_row row = {.speeds_key = speeds_key, .config_key = config, .method = m, .permissible_speed_mm_s = v,
                         .extrapolated = extrapolated, .force_limit_N = 280, .speed_from_mm_s = 50,
                         .speed_to_mm_s = 900, .speed_step_mm_s = 50};
  CHECK(store_put_speed(s, &row, NULL, msg, sizeof msg));
}

static void start_run(store *s, const char *study) {
  store_run_info info = {.study_name = study, .study_path = "s.yaml", .study_hash = "sha256:1", .cases_dir = "cases",
                         .cases_hash = "sha256:2", .program_version = "test", .command_line = "sweep",
                         .physics_version = 1, .threads = 1};
  CHECK(store_run_start(s, &info, NULL, msg, sizeof msg));
}

static size_t lines_of(const char *text) {
  size_t n = 0;
  for (const char *p = text; *p; p++) n += *p == '\n';
  return n;
}

/* A wider study, then a narrower one into the same store: the exports, the summary, the flags and the
 * configurations are the narrower study's, while the wider one's rows stay for reuse. */
static void test_exports_hold_the_latest_plan_only(void **state) {
  fixture *f = *state;
  store *s = open_store(f->db);
  start_run(s, "wide");
  CHECK(store_begin(s, msg, sizeof msg));
  for (int k = 1; k <= 4; k++) put_pair(s, "5kg", 100.0 * k, -1.0); /* not conservative */
  for (int k = 1; k <= 4; k++) put_pair(s, "17kg", 100.0 * k, 2.0);
  put_speed(s, "free-5kg", STORE_METHOD_FREE, 800, 0);
  put_speed(s, "free-5kg", STORE_METHOD_CONVERTED, 810, 0);
  put_speed(s, "free-17kg", STORE_METHOD_FREE, 500, 0);
  CHECK(store_commit(s, msg, sizeof msg));
  store_summary sum;
  CHECK(store_summary_compute(s, NULL, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 8);
  assert_true(fabs(sum.momentum.share_conservative - 0.5) < 1e-12);

  start_run(s, "narrow"); /* only 17.1 kg, up to 200 mm/s */
  CHECK(store_begin(s, msg, sizeof msg));
  for (int k = 1; k <= 2; k++) put_pair(s, "17kg", 100.0 * k, 2.0); /* stored already: only joins the plan */
  CHECK(store_plan_speed(s, "speeds-free-17kg", STORE_METHOD_FREE, msg, sizeof msg));
  put_speed(s, "free-17kg", STORE_METHOD_CONVERTED, 520, 1);
  CHECK(store_commit(s, msg, sizeof msg));
  CHECK(store_summary_compute(s, NULL, &sum, msg, sizeof msg));
  assert_int_equal(sum.conversions, 2);
  assert_true(sum.momentum.share_conservative == 1);
  char results[160], speeds[160];
  snprintf(results, sizeof results, "%s/results.csv", f->dir);
  snprintf(speeds, sizeof speeds, "%s/permissible_speeds.csv", f->dir);
  CHECK(store_export_results_csv(s, results, msg, sizeof msg));
  char *text = read_file(results);
  assert_int_equal(lines_of(text), 1 + 4);
  free(text);
  CHECK(store_export_permissible_speeds_csv(s, speeds, msg, sizeof msg));
  text = read_file(speeds);
  assert_string_equal(text,
                      "robot,payload_kg,device,body_area,free_mass_kg,method,permissible_speed_mm_s,extrapolated,"
                      "conservative\n"
                      "UR10e,10.2,KOLROBOT,8,17.1,free,500,no,\n"
                      "UR10e,10.2,KOLROBOT,8,17.1,converted,520,yes,no\n");
  free(text);
  store_speed_flags flags[STORE_METHOD_COUNT];
  CHECK(store_speed_flags_count(s, flags, msg, sizeof msg));
  assert_int_equal(flags[STORE_METHOD_CONVERTED].count, 1);
  assert_int_equal(flags[STORE_METHOD_CONVERTED].extrapolated, 1);
  assert_int_equal(flags[STORE_METHOD_CONVERTED].not_conservative, 1);
  assert_int_equal(flags[STORE_METHOD_FREE].count, 1);
  assert_int_equal(flags[STORE_METHOD_FIXED].count, 0);
  store_configuration *list = NULL;
  size_t n = 0;
  CHECK(store_plan_configurations(s, &list, &n, msg, sizeof msg));
  assert_int_equal(n, 2);
  assert_string_equal(list[0].key, "fixed-17kg");
  assert_string_equal(list[1].key, "free-17kg");
  assert_int_equal(list[1].parameter_count, 2);
  assert_string_equal(list[1].parameters[0].name, "link_mass_kg");
  assert_true(list[1].parameters[0].value == 9.25);
  assert_string_equal(list[1].parameters[1].text, "stop");
  assert_true(isnan(list[1].parameters[1].value));
  free(list);
  store_speed_result r;
  bool found = false;
  CHECK(store_get_speed_result(s, "speeds-free-5kg", STORE_METHOD_CONVERTED, &r, &found, msg, sizeof msg));
  assert_true(found && r.speed_mm_s == 810 && r.conservative == 0 && r.extrapolated == 0); /* still stored */
  CHECK(store_get_speed_result(s, "speeds-free-17kg", STORE_METHOD_FREE, &r, &found, msg, sizeof msg));
  assert_true(found && r.conservative == -1);
  store_counts c;
  CHECK(store_count(s, &c, msg, sizeof msg));
  assert_int_equal(c.scenarios, 16);
  close_store(s);
}

/* ---- opening: integrity, versions, replacing ---------------------------------------------------- */

static void make_store_with_rows(const char *path) {
  store *s = open_store(path);
  start_run(s, "one");
  CHECK(store_begin(s, msg, sizeof msg));
  put_pair(s, "a", 100, 1);
  CHECK(store_commit(s, msg, sizeof msg));
  close_store(s);
}

/* The integer that `sql` reads from the file, with plain SQLite. */
static int64_t raw_int(const char *path, const char *sql) {
  sqlite3 *db = NULL;
  sqlite3_stmt *st = NULL;
  assert_int_equal(sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL), SQLITE_OK);
  assert_int_equal(sqlite3_prepare_v2(db, sql, -1, &st, NULL), SQLITE_OK);
  assert_int_equal(sqlite3_step(st), SQLITE_ROW);
  int64_t n = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return n;
}

static int64_t raw_count(const char *path, const char *table) {
  char sql[128];
  snprintf(sql, sizeof sql, "SELECT count(*) FROM %s", table);
  return raw_int(path, sql);
}

/* A row that refers to a missing one (foreign_key_check) is damage: refused for reading and resuming,
 * replaced with replace_unusable (--fresh). */
static void test_damaged_store_is_refused(void **state) {
  fixture *f = *state;
  make_store_with_rows(f->db);
  raw_exec(f->db, "PRAGMA foreign_keys = OFF; INSERT INTO impacts (scenario_id, warnings) VALUES (999, '');");
  store *s = (store *)1;
  assert_int_equal(store_open(f->db, &s, msg, sizeof msg), STORE_ERR_CORRUPT);
  assert_null(s);
  assert_non_null(strstr(msg, "damaged"));
  assert_non_null(strstr(msg, "impacts refers to a missing row of scenarios"));
  assert_non_null(strstr(msg, "--fresh"));
  assert_non_null(strstr(msg, f->db));
  assert_null(strchr(msg, '\n'));
  assert_int_equal(store_open_readonly(f->db, &s, msg, sizeof msg), STORE_ERR_CORRUPT);
  assert_int_equal(raw_count(f->db, "impacts"), 3); /* left as it was */
  store_options o;
  store_options_default(&o);
  o.replace_unusable = true;
  CHECK(store_open_options(f->db, &o, &s, msg, sizeof msg));
  store_counts c;
  CHECK(store_count(s, &c, msg, sizeof msg));
  assert_int_equal(c.impacts + c.scenarios + c.runs, 0);
  close_store(s);
  /* a row changed on disk, its index entry not (quick_check would miss it; integrity_check does not) */
  make_store_with_rows(f->db);
  FILE *fp = fopen(f->db, "r+b");
  assert_non_null(fp);
  static char bytes[1 << 20];
  size_t n = fread(bytes, 1, sizeof bytes, fp), at = 0;
  const char *key = "free-a@100";
  while (at + strlen(key) <= n && memcmp(bytes + at, key, strlen(key)) != 0) at++;
  assert_true(at + strlen(key) <= n);
  assert_int_equal(fseek(fp, (long)(at + strlen(key) - 1), SEEK_SET), 0);
  fputc('9', fp); /* "free-a@109" in one of its two copies */
  fclose(fp);
  assert_int_equal(store_open_readonly(f->db, &s, msg, sizeof msg), STORE_ERR_CORRUPT);
  assert_non_null(strstr(msg, "damaged"));
}

/* A store of schema version 1 is refused with what to do; --fresh replaces it; a newer one, a foreign
 * database and a file that is not a database are refused and never replaced. */
static void test_versions_and_replacing(void **state) {
  fixture *f = *state;
  make_store_with_rows(f->db);
  raw_exec(f->db, "PRAGMA user_version = 1");
  store *s = NULL;
  assert_int_equal(store_open(f->db, &s, msg, sizeof msg), STORE_ERR_VERSION);
  assert_non_null(strstr(msg, "version 1"));
  assert_non_null(strstr(msg, "older"));
  assert_non_null(strstr(msg, "--fresh"));
  store_options o;
  store_options_default(&o);
  o.replace_unusable = true;
  CHECK(store_open_options(f->db, &o, &s, msg, sizeof msg));
  close_store(s);
  assert_int_equal(raw_count(f->db, "runs"), 0);

  make_store_with_rows(f->db);
  raw_exec(f->db, "PRAGMA user_version = 99");
  s = (store *)1;
  assert_int_equal(store_open(f->db, &s, msg, sizeof msg), STORE_ERR_VERSION);
  assert_null(s);
  assert_non_null(strstr(msg, "99"));
  assert_non_null(strstr(msg, "newer"));
  assert_non_null(strstr(msg, f->db));
  assert_int_equal(store_open_readonly(f->db, &s, msg, sizeof msg), STORE_ERR_VERSION);
  assert_int_equal(store_open_options(f->db, &o, &s, msg, sizeof msg), STORE_ERR_VERSION);
  assert_int_equal(raw_count(f->db, "runs"), 1);

  /* an SQLite database of something else is refused and left as it was (not even switched to WAL) */
  char other[160];
  snprintf(other, sizeof other, "%s/other.sqlite", f->dir);
  raw_exec(other, "CREATE TABLE notes (text); INSERT INTO notes VALUES ('keep me');");
  assert_int_equal(store_open(other, &s, msg, sizeof msg), STORE_ERR_NOT_STORE);
  assert_non_null(strstr(msg, "not a pfmd-explorer results store"));
  assert_int_equal(store_open_options(other, &o, &s, msg, sizeof msg), STORE_ERR_NOT_STORE);
  assert_int_equal(raw_count(other, "notes"), 1);
  assert_int_equal(raw_int(other, "SELECT count(*) FROM sqlite_master"), 1);
  assert_int_equal(raw_int(other, "PRAGMA user_version"), 0);

  /* a text file is not a database, and is never replaced */
  char text[160];
  snprintf(text, sizeof text, "%s/notes.txt", f->dir);
  FILE *fp = fopen(text, "w");
  assert_non_null(fp);
  for (int i = 0; i < 200; i++) fputs("this is not a database\n", fp);
  fclose(fp);
  assert_int_equal(store_open(text, &s, msg, sizeof msg), STORE_ERR_NOT_STORE);
  assert_non_null(strstr(msg, "not an SQLite database"));
  assert_int_equal(store_open_options(text, &o, &s, msg, sizeof msg), STORE_ERR_NOT_STORE);
  struct stat info;
  assert_int_equal(stat(text, &info), 0);
  assert_int_equal(info.st_size, 200 * 23);
}

/* ---- the folder lock ------------------------------------------------------------------------------ */

static void test_lock_keeps_a_second_writer_out(void **state) {
  fixture *f = *state;
  char path[160];
  snprintf(path, sizeof path, "%s/results.lock", f->dir);
  store_lock *a = NULL, *b = NULL;
  CHECK(store_lock_take(path, &a, msg, sizeof msg));
  char expected[64];
  snprintf(expected, sizeof expected, "held by process %ld", (long)getpid());
  assert_int_equal(store_lock_take(path, &b, msg, sizeof msg), STORE_ERR_BUSY); /* another descriptor: refused */
  assert_null(b);
  assert_non_null(strstr(msg, expected));
  store_lock_release(a);
  CHECK(store_lock_take(path, &b, msg, sizeof msg));
  store_lock_release(b);

  /* held by a child; a kill -9 of the child releases it */
  int ready[2];
  assert_int_equal(pipe(ready), 0);
  fflush(NULL);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    store_lock *held = NULL;
    if (store_lock_take(path, &held, NULL, 0) != STORE_OK) _exit(3);
    if (write(ready[1], "x", 1) != 1) _exit(4);
    for (;;) pause();
  }
  char byte;
  assert_int_equal(read(ready[0], &byte, 1), 1);
  assert_int_equal(store_lock_take(path, &b, msg, sizeof msg), STORE_ERR_BUSY);
  snprintf(expected, sizeof expected, "held by process %ld", (long)pid);
  assert_non_null(strstr(msg, expected));
  kill(pid, SIGKILL);
  int status = 0;
  assert_int_equal(waitpid(pid, &status, 0), pid);
  CHECK(store_lock_take(path, &b, msg, sizeof msg));
  store_lock_release(b);
  close(ready[0]);
  close(ready[1]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_sha256_known_values, setup, teardown),
      cmocka_unit_test(test_every_parameter_changes_the_identity),
      cmocka_unit_test(test_parameters_recorded),
      cmocka_unit_test(test_speeds_identity),
      cmocka_unit_test_setup_teardown(test_exports_hold_the_latest_plan_only, setup, teardown),
      cmocka_unit_test_setup_teardown(test_damaged_store_is_refused, setup, teardown),
      cmocka_unit_test_setup_teardown(test_versions_and_replacing, setup, teardown),
      cmocka_unit_test_setup_teardown(test_lock_keeps_a_second_writer_out, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
