/* tests/test_trust_sweep.c: issue 14's sweep items below the command line — chart file names that stay
 * apart when sanitising changes or cuts a name (and stay as they were for plain names), a plan whose charts
 * would share a file name refused before anything is drawn, progress lines on a non-terminal, and the
 * leftover temporary files of dead processes removed. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "explorer/cli/progress.h"
#include "explorer/io/outfile.h"
#include "explorer/report/charts.h"

/* One set-up built by hand: robot, payload [kg], device, body area, free mass [kg]. */
typedef struct {
  cases_robot robot;
  cases_payload payload;
  cases_device device;
  cases_body_area area;
  cases_combination comb;
} setup;

static void make_setup(setup *s, const char *robot, double payload, const char *device, int area, double free_mass) {
  memset(s, 0, sizeof *s);
  s->robot.name = (char *)robot;
  s->payload.mass = payload;
  s->device.name = (char *)device;
  s->area.id = area;
  s->comb = (cases_combination){NULL, &s->robot, &s->payload, &s->device, &s->area, free_mass, {{0}}, 0, 0};
}

static void force_speed_name(const char *robot, const char *device, char name[CHARTS_NAME_SIZE]) {
  setup s;
  make_setup(&s, robot, 10.2, device, 8, 15);
  charts_force_speed_name(&s.comb, name);
}

/* Plain names keep today's file names, so old links and reports still find them. */
static void test_plain_names_unchanged(void **state) {
  (void)state;
  char name[CHARTS_NAME_SIZE];
  force_speed_name("UR10e", "PRMS", name);
  assert_string_equal(name, "force_speed_UR10e_10.2kg_PRMS_area8_free15kg.png");
  setup s;
  make_setup(&s, "UR10e", 6.9, "KOLROBOT", 25, 0);
  charts_overview_name(&s.comb, name);
  assert_string_equal(name, "force_speed_UR10e_6.9kg_KOLROBOT_area25.png");
  charts_map_name(&s.comb, name);
  assert_string_equal(name, "conservativeness_UR10e_6.9kg_KOLROBOT_area25.png");
  /* 47 characters of letters, digits, '.', '-' and '_' stay as they are */
  const char *long_plain = "A23456789_123456789-123456789.123456789a1234567";
  assert_int_equal(strlen(long_plain), 47);
  force_speed_name("UR10e", long_plain, name);
  assert_non_null(strstr(name, long_plain));
}

/* "PRMS?" and "PRMS!" both became "PRMS_": one set-up's charts replaced the other's. */
static void test_replaced_characters_give_distinct_names(void **state) {
  (void)state;
  char a[CHARTS_NAME_SIZE], b[CHARTS_NAME_SIZE], plain[CHARTS_NAME_SIZE];
  force_speed_name("UR10e", "PRMS?", a);
  force_speed_name("UR10e", "PRMS!", b);
  force_speed_name("UR10e", "PRMS_", plain);
  assert_string_not_equal(a, b);
  assert_string_not_equal(a, plain);
  assert_non_null(strstr(a, "_PRMS_-"));
  assert_null(strpbrk(a, "?!/ "));
}

/* Names that differ only after their 47th character were cut to one name. */
static void test_long_names_give_distinct_names(void **state) {
  (void)state;
  char a[CHARTS_NAME_SIZE], b[CHARTS_NAME_SIZE], c[CHARTS_NAME_SIZE];
  const char *base = "Pressure_and_force_measurement_device_laboratory_no_";
  char one[80], two[80];
  snprintf(one, sizeof one, "%s1", base);
  snprintf(two, sizeof two, "%s2", base);
  force_speed_name("UR10e", one, a);
  force_speed_name("UR10e", two, b);
  assert_string_not_equal(a, b);
  /* the robot's name too, and the whole file name still fits */
  char robot[120];
  memset(robot, 'R', sizeof robot - 1);
  robot[sizeof robot - 1] = '\0';
  force_speed_name(robot, one, c);
  assert_true(strlen(c) < CHARTS_NAME_SIZE - 1);
  assert_non_null(strstr(c, ".png"));
}

/* Two set-ups whose names run together alike ("A" 1 kg "B_2kg_C" and "A_1kg_B" 2 kg "C") would share a
 * chart file: the plan is refused before any chart is drawn (nothing reaches the store or the folder). */
static void test_colliding_names_refused(void **state) {
  (void)state;
  setup s[2];
  make_setup(&s[0], "A", 1, "B_2kg_C", 8, 15);
  make_setup(&s[1], "A_1kg_B", 2, "C", 8, 15);
  cases_combination combs[2] = {s[0].comb, s[1].comb};
  size_t fixed[2] = {SWEEP_NONE, SWEEP_NONE}, first[2] = {0, 0}, count[2] = {0, 0};
  sweep_plan plan = {.combs = combs, .comb_count = 2, .fixed_comb = fixed, .first_point = first, .point_count = count};
  charts_sweep_options o;
  charts_sweep_options_default(&o);
  char msg[512] = "";
  size_t written = 99;
  assert_int_equal(charts_write_sweep(&plan, NULL, "/nonexistent/pfmd", &o, &written, msg, sizeof msg), -1);
  assert_int_equal(written, 0);
  assert_non_null(strstr(msg, "force_speed_A_1kg_B_2kg_C_area8_free15kg.png"));
  assert_non_null(strstr(msg, "B_2kg_C"));
}

/* Reads what `run` wrote to stderr. */
static char *capture_stderr(void (*run)(void)) {
  char path[] = "/tmp/test_trust_sweep.XXXXXX";
  int fd = mkstemp(path), saved = dup(2);
  assert_true(fd >= 0 && saved >= 0);
  fflush(stderr);
  dup2(fd, 2);
  run();
  fflush(stderr);
  dup2(saved, 2);
  close(saved);
  static char text[4096];
  ssize_t n = pread(fd, text, sizeof text - 1, 0);
  text[n > 0 ? n : 0] = '\0';
  close(fd);
  unlink(path);
  return text;
}

static void three_charts(void) {
  progress bar;
  progress_start(&bar, "seed_fig2", "charts", 3, 1);
  progress_step(&bar, 3);
  progress_end(&bar);
}

static void three_charts_quiet(void) {
  progress bar;
  progress_start(&bar, "seed_fig2", "charts", 3, 0);
  progress_step(&bar, 3);
  progress_end(&bar);
}

/* Not a terminal (a file): whole lines naming the study and the phase, at its start and end. */
static void test_progress_lines_on_a_file(void **state) {
  (void)state;
  const char *text = capture_stderr(three_charts);
  assert_non_null(strstr(text, "seed_fig2: charts 0/3\n"));
  assert_non_null(strstr(text, "seed_fig2: charts 3/3 in "));
  assert_null(strchr(text, '\r'));
  assert_string_equal(capture_stderr(three_charts_quiet), "");
}

/* A dead process's NAME.tmp.PID goes; a running one's, and files of other names, stay. */
static void test_leftovers_of_dead_processes_removed(void **state) {
  (void)state;
  char dir[] = "/tmp/test_trust_sweep_dir.XXXXXX", path[4][128];
  assert_non_null(mkdtemp(dir));
  pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, NULL, 0); /* a PID now free */
  snprintf(path[0], sizeof path[0], "%s/a.png.tmp.%ld", dir, (long)child);
  snprintf(path[1], sizeof path[1], "%s/results.csv.tmp.%ld", dir, (long)getpid());
  snprintf(path[2], sizeof path[2], "%s/b.png.tmp.%ld", dir, (long)getppid());
  snprintf(path[3], sizeof path[3], "%s/notes.tmp.txt", dir);
  for (int i = 0; i < 4; i++) fclose(fopen(path[i], "w"));
  assert_int_equal(outfile_remove_leftovers(dir), 2);
  assert_int_equal(access(path[0], F_OK), -1);
  assert_int_equal(access(path[1], F_OK), -1); /* this process's own: a PID used again */
  assert_int_equal(access(path[2], F_OK), 0);  /* the parent runs */
  assert_int_equal(access(path[3], F_OK), 0);
  assert_int_equal(outfile_remove_leftovers("/nonexistent/pfmd"), 0);
  unlink(path[2]);
  unlink(path[3]);
  rmdir(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_plain_names_unchanged),
      cmocka_unit_test(test_replaced_characters_give_distinct_names),
      cmocka_unit_test(test_long_names_give_distinct_names),
      cmocka_unit_test(test_colliding_names_refused),
      cmocka_unit_test(test_progress_lines_on_a_file),
      cmocka_unit_test(test_leftovers_of_dead_processes_removed),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
