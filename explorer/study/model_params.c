/* explorer/study/model_params.c: the one table of model parameters and the reading of their values
 * (model_params.h). */
#include "explorer/study/model_params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "base/error.h"
#include "explorer/cli/cli.h"

/* a quantity of phys_model; a quantity of the test; a choice among up to three values */
#define Q(name, si, bare, rule, field) \
  {name, MOPT_QUANTITY, si, bare, rule, offsetof(phys_model, field), {NULL}, {0}, NULL, NULL}
#define TEST_Q(name, si, bare) {name, MOPT_QUANTITY, si, bare, MOPT_POSITIVE, MOPT_NO_FIELD, {NULL}, {0}, NULL, NULL}
#define CHOICE(name, a, b, c, va, vb, vc, list) \
  {name, MOPT_CHOICE, NULL, NULL, MOPT_POSITIVE, MOPT_NO_FIELD, {a, b, c}, {va, vb, vc}, list, NULL}

const mopt_option mopt_options[MOPT_COUNT] = {
    [MOPT_ROBOT_MASS] = {"robot-mass", MOPT_QUANTITY, "kg", "kg", MOPT_POSITIVE, offsetof(phys_model, link_mass),
                         {NULL}, {0}, NULL, "impactor-mass"},
    [MOPT_DRIVE_MASS] = Q("drive-mass", "kg", "kg", MOPT_NONNEGATIVE, drive_mass),
    [MOPT_LINK_MASS] = Q("link-mass", "kg", "kg", MOPT_POSITIVE, link_mass),
    [MOPT_JOINT_STIFFNESS] = Q("joint-stiffness", "N/m", "N/mm", MOPT_POSITIVE, joint_stiffness),
    [MOPT_JOINT_DAMPING] = Q("joint-damping", "N s/m", "N s/m", MOPT_NONNEGATIVE, joint_damping),
    [MOPT_SPEED] = Q("speed", "m/s", "mm/s", MOPT_POSITIVE, speed),
    [MOPT_DRIVE] = CHOICE("drive", "passive", "stop", NULL, PHYS_DRIVE_PASSIVE, PHYS_DRIVE_STOP, 0, "passive or stop"),
    [MOPT_FORCE_THRESHOLD] = Q("force-threshold", "N", "N", MOPT_POSITIVE, force_threshold),
    [MOPT_REACTION_TIME] = Q("reaction-time", "s", "ms", MOPT_NONNEGATIVE, reaction_time),
    [MOPT_BRAKE_DECELERATION] = Q("brake-deceleration", "m/s^2", "m/s^2", MOPT_POSITIVE, brake_deceleration),
    [MOPT_SPRING] = Q("spring", "N/m", "N/mm", MOPT_POSITIVE, spring_stiffness),
    [MOPT_PAD_MODEL] = CHOICE("pad-model", "kelvin-voigt", "hunt-crossley", NULL, PHYS_PAD_KELVIN_VOIGT,
                              PHYS_PAD_HUNT_CROSSLEY, 0, "kelvin-voigt or hunt-crossley"),
    [MOPT_PAD_STIFFNESS] = Q("pad-stiffness", "N/m", "N/mm", MOPT_POSITIVE, pad_stiffness),
    [MOPT_PAD_DAMPING] = Q("pad-damping", "N s/m", "N s/m", MOPT_NONNEGATIVE, pad_damping),
    [MOPT_PAD_EXPONENT] = Q("pad-exponent", "1", "1", MOPT_POSITIVE, pad_exponent),
    [MOPT_BUMPER_MASS] = Q("bumper-mass", "kg", "kg", MOPT_POSITIVE, bumper_mass),
    [MOPT_FREE_MASS] = Q("free-mass", "kg", "kg", MOPT_POSITIVE, free_mass),
    [MOPT_GUIDE_FRICTION] = Q("guide-friction", "N", "N", MOPT_NONNEGATIVE, guide_friction),
    [MOPT_CONTROLLER_CYCLE] = Q("controller-cycle", "s", "ms", MOPT_NONNEGATIVE, controller_cycle),
    [MOPT_DRIVE_FORCE_LIMIT] = Q("drive-force-limit", "N", "N", MOPT_POSITIVE, drive_force_limit),
    [MOPT_GUIDE_STATIC_FRICTION] = Q("guide-static-friction", "N", "N", MOPT_NONNEGATIVE, guide_static_friction),
    [MOPT_FRONT_MASS] = Q("front-mass", "kg", "kg", MOPT_POSITIVE, front_mass),
    [MOPT_COUPLING_STIFFNESS] = Q("coupling-stiffness", "N/m", "N/mm", MOPT_POSITIVE, coupling_stiffness),
    [MOPT_COUPLING_DAMPING] = Q("coupling-damping", "N s/m", "N s/m", MOPT_NONNEGATIVE, coupling_damping),
    [MOPT_MOUNT_MASS] = Q("mount-mass", "kg", "kg", MOPT_POSITIVE, mount_mass),
    [MOPT_MOUNT_STIFFNESS] = Q("mount-stiffness", "N/m", "N/mm", MOPT_POSITIVE, mount_stiffness),
    [MOPT_MOUNT_DAMPING] = Q("mount-damping", "N s/m", "N s/m", MOPT_NONNEGATIVE, mount_damping),
    [MOPT_DROP_HEIGHT] = TEST_Q("drop-height", "m", "mm"),
    [MOPT_DROP_SPEED] = TEST_Q("drop-speed", "m/s", "mm/s"),
    [MOPT_COMPRESSION] = CHOICE("compression", "pad", "spring", "stack", FORWARD_ELEMENT_PAD, FORWARD_ELEMENT_SPRING,
                                FORWARD_ELEMENT_STACK, "pad, spring or stack"),
};

/* The sentence all three commands use when a Hunt-Crossley pad lacks a coefficient. */
#define HC_NEEDS "hunt-crossley needs --pad-stiffness [N/m^n] and --pad-damping [N s/m^(n+1)] as bare SI numbers"

mopt_test mopt_test_default(void) {
  return (mopt_test){.kind = FORWARD_IMPACT, .element = FORWARD_ELEMENT_PAD, .speed = NAN, .drop_height = NAN};
}

const char *mopt_test_name(forward_kind kind) {
  return kind == FORWARD_DROP ? "drop" : kind == FORWARD_COMPRESSION ? "compression" : "impact";
}

const char *mopt_element_name(forward_element element) {
  const mopt_option *o = &mopt_options[MOPT_COMPRESSION];
  for (int i = 0; i < 3; i++)
    if (o->values[i] == (int)element) return o->choices[i];
  return o->choices[0];
}

int mopt_is_test(mopt_id id) {
  return id == MOPT_SPEED || id == MOPT_DROP_HEIGHT || id == MOPT_DROP_SPEED || id == MOPT_COMPRESSION;
}

int mopt_bare_number(const char *option, const char *text, mopt_dialect d, double *out, char *err) {
  char *end;
  double x = strtod(text, &end);
  if (end == text || *end != '\0' || !isfinite(x) || x < 0)
    return cli_usage(err, option, "%s, not '%s'",
                     d == MOPT_SYNTH ? "with --pad-model hunt-crossley give a bare SI number"
                                     : "expected a bare SI number",
                     text);
  *out = x;
  return 0;
}

/* simulate's sign rule on *value read from text. Returns 0 or 2. */
static int check_rule(const mopt_option *o, const char *text, double value, char *err) {
  if (o->rule == MOPT_POSITIVE && !(value > 0))
    return cli_usage(err, o->name, "must be greater than zero, not '%s'", text);
  if (o->rule == MOPT_NONNEGATIVE && !(value >= 0))
    return cli_usage(err, o->name, "must not be negative, not '%s'", text);
  return 0;
}

int mopt_read(const units_system *sys, const mopt_option *o, const char *text, mopt_dialect d, double *out,
              char *err) {
  if (d != MOPT_SIMULATE)
    return cli_quantity(sys, o->name, text, o->si_unit, o->bare_unit, o->rule == MOPT_NONNEGATIVE, out, err);
  char why[CLI_ERR_SIZE];
  if (units_parse(sys, text, o->si_unit, o->bare_unit, out, why, sizeof why) != UNITS_OK)
    return cli_usage(err, o->name, "%s", why);
  if (check_rule(o, text, *out, err)) return 2;
  return cli_plausible(o->name, o->si_unit, *out, text, err);
}

/* A Hunt-Crossley coefficient, whose unit N/m^n has a fractional power UDUNITS-2 cannot express (it reads
 * "N/m^1.5" as 5 N/m): a bare SI number. Returns 0 or 2. */
static int read_hunt_crossley(const units_system *sys, mopt_id id, const char *text, mopt_dialect d, double *out,
                              char *err) {
  const mopt_option *o = &mopt_options[id];
  if (d != MOPT_SIMULATE) return mopt_bare_number(o->name, text, d, out, err);
  char why[CLI_ERR_SIZE];
  if (units_parse(sys, text, "1", "1", out, why, sizeof why) != UNITS_OK)
    return cli_usage(err, o->name, "with --pad-model hunt-crossley give a bare number in %s (SI), not '%s'",
                     id == MOPT_PAD_STIFFNESS ? "N/m^n" : "N s/m^(n+1)", text);
  return check_rule(o, text, *out, err);
}

/* Reads the value of choice option *o into *value. Returns 0 or 2. */
static int read_choice(const mopt_option *o, const char *text, mopt_dialect d, int *value, char *err) {
  for (int i = 0; i < 3 && o->choices[i]; i++)
    if (strcasecmp(text, o->choices[i]) == 0) {
      *value = o->values[i];
      return 0;
    }
  if (d == MOPT_SIMULATE) return cli_usage(err, o->name, "unknown value '%s' (expected %s)", text, o->choice_list);
  return cli_usage(err, o->name, "expected %s, not '%s'", o->choice_list, text);
}

int mopt_parse(const units_system *sys, mopt_id id, const char *text, mopt_dialect d, phys_model *m, char *err) {
  const mopt_option *o = &mopt_options[id];
  int choice = 0;
  if (o->kind == MOPT_CHOICE) {
    if (read_choice(o, text, d, &choice, err)) return 2;
    if (id == MOPT_DRIVE) m->drive = (phys_drive_mode)choice;
    else if (id == MOPT_PAD_MODEL) m->pad_law = (phys_pad_law)choice;
    return 0;
  }
  double value = 0;
  int rc;
  if ((id == MOPT_PAD_STIFFNESS || id == MOPT_PAD_DAMPING) && m->pad_law == PHYS_PAD_HUNT_CROSSLEY)
    rc = read_hunt_crossley(sys, id, text, d, &value, err);
  else if (d != MOPT_SIMULATE && strcmp(o->si_unit, "1") == 0)
    rc = mopt_bare_number(o->name, text, d, &value, err);
  else
    rc = mopt_read(sys, o, text, d, &value, err);
  if (rc) return rc;
  *(double *)((char *)m + o->offset) = value;
  if (id == MOPT_ROBOT_MASS) m->drive_mass = 0; /* one rigid body: the whole apparent mass is the link's */
  return 0;
}

int mopt_parse_test(const units_system *sys, mopt_id id, const char *text, mopt_dialect d, mopt_test *t,
                    char *err) {
  const mopt_option *o = &mopt_options[id];
  int element = 0;
  switch (id) {
    case MOPT_SPEED:
      t->kind = FORWARD_IMPACT;
      return mopt_read(sys, o, text, d, &t->speed, err);
    case MOPT_DROP_HEIGHT:
      t->kind = FORWARD_DROP;
      if (mopt_read(sys, o, text, d, &t->drop_height, err)) return 2;
      t->speed = sqrt(2 * FORWARD_GRAVITY * t->drop_height);
      return 0;
    case MOPT_DROP_SPEED:
      t->kind = FORWARD_DROP;
      return mopt_read(sys, o, text, d, &t->speed, err);
    case MOPT_COMPRESSION:
      t->kind = FORWARD_COMPRESSION;
      if (read_choice(o, text, d, &element, err)) return 2;
      t->element = (forward_element)element;
      return 0;
    default:
      return cli_usage(err, o->name, "is not a test option");
  }
}

int mopt_hunt_crossley_needs(mopt_dialect d, char *err) {
  if (d == MOPT_SIMULATE) return cli_usage(err, "pad-model", HC_NEEDS " (the defaults are Kelvin-Voigt values)");
  return cli_fail(err, "--pad-model " HC_NEEDS "%s", d == MOPT_FIT ? " (start values)" : "");
}

int mopt_apply_pad(const units_system *sys, mopt_dialect d, const char *stiffness, const char *damping,
                   phys_model *m, char *err) {
  if (m->pad_law == PHYS_PAD_HUNT_CROSSLEY && (!stiffness || !damping)) return mopt_hunt_crossley_needs(d, err);
  if (stiffness && mopt_parse(sys, MOPT_PAD_STIFFNESS, stiffness, d, m, err)) return 2;
  if (damping && mopt_parse(sys, MOPT_PAD_DAMPING, damping, d, m, err)) return 2;
  return 0;
}

/* ---- the parameters of a study ------------------------------------------------------------------ */

int mopt_study_find(const char *name) {
  char want[48];
  for (int id = 0; id < MOPT_COUNT; id++) {
    const mopt_option *o = &mopt_options[id];
    if (o->kind != MOPT_QUANTITY || o->offset == MOPT_NO_FIELD || id == MOPT_SPEED || id == MOPT_FREE_MASS ||
        id == MOPT_ROBOT_MASS)
      continue;
    mopt_study_name((mopt_id)id, want, sizeof want);
    if (strcmp(want, name) == 0) return id;
  }
  return -1;
}

void mopt_study_name(mopt_id id, char *out, size_t size) {
  snprintf(out, size, "%s", mopt_options[id].name);
  for (char *p = out; *p; p++)
    if (*p == '-') *p = '_';
}

void mopt_column_name(mopt_id id, char *out, size_t size) {
  mopt_study_name(id, out, size);
  const char *unit = mopt_options[id].si_unit;
  if (strcmp(unit, "1") == 0) return;
  size_t n = strlen(out);
  if (n + 1 < size) out[n++] = '_';
  for (const char *u = unit; *u && n + 5 < size; u++) { /* "N s/m" -> "N_s_per_m", "m/s^2" -> "m_per_s2" */
    if (*u == ' ') out[n++] = '_';
    else if (*u == '/') n += (size_t)snprintf(out + n, size - n, "_per_");
    else if (*u != '^') out[n++] = *u;
  }
  out[n] = '\0';
}

int mopt_study_read(const units_system *sys, mopt_id id, const char *text, int hunt_crossley, double *out,
                    char *why, size_t size) {
  const mopt_option *o = &mopt_options[id];
  int coefficient = hunt_crossley && (id == MOPT_PAD_STIFFNESS || id == MOPT_PAD_DAMPING);
  const char *unit = coefficient ? "1" : o->si_unit, *bare = coefficient ? "1" : o->bare_unit;
  if (units_parse(sys, text, unit, bare, out, why, size) != UNITS_OK) {
    if (coefficient) snprintf(why, size, "a Hunt-Crossley coefficient is a bare SI number, not '%s'", text);
    return 2;
  }
  if (o->rule == MOPT_POSITIVE && !(*out > 0))
    return err_set(why, size, 2, "must be greater than zero, not '%s'", text);
  if (o->rule == MOPT_NONNEGATIVE && !(*out >= 0)) return err_set(why, size, 2, "must not be negative, not '%s'", text);
  return 0;
}

void mopt_set(mopt_id id, double value, phys_model *m) { *(double *)((char *)m + mopt_options[id].offset) = value; }

double mopt_get(mopt_id id, const phys_model *m) { return *(const double *)((const char *)m + mopt_options[id].offset); }
