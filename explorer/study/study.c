/* explorer/study/study.c: a study file (cases/studies/ *.yaml) - its options, its campaigns with every
 * name resolved in the case files, its `published:` (study_published.c) and its companion studies. */
#include "explorer/study/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "explorer/study/case_file.h"
#include "explorer/study/cases_body.h"
#include "explorer/study/cases_device.h"
#include "explorer/study/cases_robot.h"
#include "explorer/study/robot_payload.h"
#include "explorer/study/study_published.h"
#include "explorer/study/study_uncertainty.h"
#include "explorer/study/study_vary.h"

static const ydoc_key STUDY_KEYS[] = {{"name", 1},      {"description", 0}, {"options", 0}, {"campaigns", 1},
                                      {"published", 0}, {"companions", 0},  {"vary", 0},
                                      {"materials", 0}, {"robots", 0},      {"uncertainty", 0},
                                      {NULL, 0}};
static const ydoc_key OPTION_KEYS[] = {{"dt_s", 0},   {"drive", 0},  {"onset_fraction", 0},
                                        {"trace", 0},  {"run_until", 0}, {"output", 0}, {NULL, 0}};
static const ydoc_key CAMPAIGN_KEYS[] = {{"robot", 1},  {"payloads_kg", 1}, {"devices", 1},
                                         {"body_areas", 1}, {"speeds", 1},  {"fixed", 0},
                                         {"free", 0},   {"free_masses_kg", 0}, {"masses", 0},
                                         {"vary", 0},   {"pad", 0},    {NULL, 0}};
static const ydoc_key SPEED_KEYS[] = {{"from_mm_s", 1}, {"to_mm_s", 1}, {"step_mm_s", 1}, {NULL, 0}};
/* In the order of phys_drive_mode. */
static const char *const DRIVE_MODES[] = {"passive", "stop", NULL};
static const char *const TRACE_KINDS[] = {"simulation", "device", NULL};
/* How long each impact runs: cases_study_options.whole_contact 0, 1. */
static const char *const RUN_UNTIL[] = {"features", "separation", NULL};
/* Where a campaign's m_L and m_D come from: the payload table of robots.yaml, or the robot's kinematics. */
static const char *const MASS_SOURCES[] = {"table", "kinematics", NULL};

/* A study being read, the set it refers to, and whether it is read as another study's companion. */
typedef struct {
  cases_study *study;
  const cases_set *set;
  int as_companion; /* 1: it may have no companions (checked before they are read: no recursion) */
  cases_vary vary[CASES_MAX_VARY]; /* the study's own `vary:`, for every campaign */
  size_t vary_count;
} study_data;

static cases_status load_study(const char *path, const cases_set *set, int as_companion, cases_study *study,
                               char *msg, size_t msg_size);

/* ------------------------------------------------------------------------------------------------ */
/* Options                                                                                          */

/* Reads a study's options over the defaults already in *o. */
static cases_status parse_options(ydoc *c, const yaml_node_t *n, cases_study_options *o) {
  static const ydoc_range ONSET = {0.0, 0.5, 0};
  int automatic = 0, drive = 0;
  YDOC_TRY(ydoc_check_mapping(c, n, "the options", OPTION_KEYS));
  const yaml_node_t *dt = ydoc_find(c, n, "dt_s");
  if (dt) YDOC_TRY(ydoc_number_or_word(c, dt, "dt_s", "auto", &YDOC_POSITIVE, &o->dt, &automatic));
  if (automatic) o->dt = 0.0;
  YDOC_TRY(ydoc_get_choice(c, n, "drive", DRIVE_MODES, &drive));
  if (ydoc_find(c, n, "drive")) o->drive = (phys_drive_mode)drive;
  YDOC_TRY(ydoc_get_number(c, n, "onset_fraction", &ONSET, &o->onset_fraction));
  int trace = 0;
  YDOC_TRY(ydoc_get_choice(c, n, "trace", TRACE_KINDS, &trace));
  if (ydoc_find(c, n, "trace")) o->device_trace = trace == 1;
  int until = 0;
  YDOC_TRY(ydoc_get_choice(c, n, "run_until", RUN_UNTIL, &until));
  if (ydoc_find(c, n, "run_until")) o->whole_contact = until == 1;
  return ydoc_get_text(c, n, "output", &o->output);
}

/* Fills the defaults of options a study leaves out (from phys_options_default, "output/<name>"). */
static cases_status default_options(ydoc *c, cases_study *s) {
  phys_options physics;
  phys_options_default(&physics);
  s->options = (cases_study_options){.dt = physics.dt, .drive = PHYS_DRIVE_PASSIVE,
                                     .onset_fraction = physics.onset_fraction, .output = NULL};
  size_t size = strlen("output/") + strlen(s->name) + 1;
  s->options.output = malloc(size);
  if (!s->options.output) return ydoc_no_memory(c);
  snprintf(s->options.output, size, "output/%s", s->name);
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Campaigns                                                                                        */

/* Resolves a campaign's robot name (or alias) in the study's own robots files, then the set, suggesting the
 * nearest on a miss. */
static cases_status resolve_robot(ydoc *c, const yaml_node_t *n, const study_data *d, const cases_robot **out) {
  const cases_set *set = d->set;
  char *name = NULL, hint[96];
  YDOC_TRY(ydoc_text(c, n, "robot", &name));
  *out = NULL;
  for (size_t i = 0; !*out && i < d->study->extra_count; i++) *out = cases_find_robot(&d->study->extras[i], name);
  if (!*out) *out = cases_find_robot(set, name);
  cases_status st = CASES_OK;
  if (!*out) {
    ydoc_suggester s;
    ydoc_suggest_init(&s, name);
    for (size_t e = 0; e < d->study->extra_count; e++)
      for (size_t i = 0; i < d->study->extras[e].robot_count; i++) ydoc_suggest_try(&s, d->study->extras[e].robots[i].name);
    for (size_t i = 0; i < set->robot_count; i++) ydoc_suggest_try(&s, set->robots[i].name);
    st = ydoc_fail(c, n, "unknown robot '%s'%s", name, ydoc_suggestion(&s, hint, sizeof hint));
  }
  free(name);
  return st;
}

/* Resolves payloads_kg against the campaign's robot (which must be resolved first): a payload pinned in
 * robots.yaml is the robot's own, any other one is computed from its payload model (robot_payload.h). */
static cases_status resolve_payloads(ydoc *c, const yaml_node_t *seq, cases_campaign *cp) {
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, "payloads_kg", sizeof *cp->payloads, &mem, &cp->payload_count));
  cp->payloads = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "payloads_kg"));
  cp->computed_payloads = calloc(cp->payload_count, sizeof *cp->computed_payloads);
  if (!cp->computed_payloads) return ydoc_no_memory(c);
  for (size_t i = 0; i < cp->payload_count; i++) {
    const yaml_node_t *n = ydoc_list_item(c, seq, i);
    double mass = 0;
    char why[512];
    YDOC_TRY(ydoc_number(c, n, "payloads_kg", &YDOC_NON_NEGATIVE, &mass));
    cases_payload *own = &cp->computed_payloads[i];
    cases_status st = cases_robot_two_mass(cp->robot, mass, own, why, sizeof why);
    if (st == CASES_ERR_NOMEM) return ydoc_no_memory(c);
    if (st != CASES_OK) return ydoc_fail(c, n, "%s", why);
    cp->payloads[i] = own->from_kinematics ? own : cases_find_payload(cp->robot, mass);
    for (size_t j = 0; j < i; j++)
      if (fabs(cp->payloads[j]->mass - mass) < 1e-3)
        return ydoc_fail(c, n, "payload %g kg is listed twice", mass);
  }
  return CASES_OK;
}

/* Resolves one device name of a campaign. */
static cases_status resolve_device(ydoc *c, const yaml_node_t *n, const cases_set *set, const cases_device **out) {
  char *name = NULL, hint[96];
  YDOC_TRY(ydoc_text(c, n, "devices", &name));
  *out = cases_find_device(set, name);
  cases_status st = CASES_OK;
  if (!*out) {
    ydoc_suggester s;
    ydoc_suggest_init(&s, name);
    for (size_t i = 0; i < set->device_count; i++) ydoc_suggest_try(&s, set->devices[i].name);
    st = ydoc_fail(c, n, "unknown device '%s'%s", name, ydoc_suggestion(&s, hint, sizeof hint));
  }
  free(name);
  return st;
}

/* Resolves a campaign's device names; each at most once. */
static cases_status resolve_devices(ydoc *c, const yaml_node_t *seq, const cases_set *set, cases_campaign *cp) {
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, "devices", sizeof *cp->devices, &mem, &cp->device_count));
  cp->devices = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "devices"));
  for (size_t i = 0; i < cp->device_count; i++) {
    const yaml_node_t *n = ydoc_list_item(c, seq, i);
    YDOC_TRY(resolve_device(c, n, set, &cp->devices[i]));
    for (size_t j = 0; j < i; j++)
      if (cp->devices[j] == cp->devices[i])
        return ydoc_fail(c, n, "device %s is listed twice", cp->devices[i]->name);
  }
  return CASES_OK;
}

/* Resolves a campaign's body area IDs; each at most once. */
static cases_status resolve_body_areas(ydoc *c, const yaml_node_t *seq, const cases_set *set,
                                       cases_campaign *cp) {
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, "body_areas", sizeof *cp->body_areas, &mem, &cp->body_area_count));
  cp->body_areas = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "body_areas"));
  for (size_t i = 0; i < cp->body_area_count; i++) {
    const yaml_node_t *n = ydoc_list_item(c, seq, i);
    int id = 0;
    YDOC_TRY(ydoc_int(c, n, "body_areas", 1, 29, &id));
    cp->body_areas[i] = cases_find_body_area(set, id);
    if (!cp->body_areas[i]) return ydoc_fail(c, n, "body area %d is not in the body areas file", id);
    for (size_t j = 0; j < i; j++)
      if (cp->body_areas[j] == cp->body_areas[i]) return ydoc_fail(c, n, "body area %d is listed twice", id);
  }
  return CASES_OK;
}

/* Most speeds of one campaign: far more than any test plan, few enough to count and allocate. */
#define MAX_CAMPAIGN_SPEEDS 1000000

/* Reads a campaign's speed range (mm/s -> m/s). */
static cases_status parse_speeds(ydoc *c, const yaml_node_t *n, cases_campaign *cp) {
  static const ydoc_range SPEED_MM_S = {0.0, 1e5, 1}; /* below the physics' 100 m/s */
  YDOC_TRY(ydoc_check_mapping(c, n, "the speeds", SPEED_KEYS));
  YDOC_TRY(ydoc_get_number(c, n, "from_mm_s", &SPEED_MM_S, &cp->speed_from));
  YDOC_TRY(ydoc_get_number(c, n, "to_mm_s", &SPEED_MM_S, &cp->speed_to));
  YDOC_TRY(ydoc_get_number(c, n, "step_mm_s", &YDOC_POSITIVE, &cp->speed_step));
  if (cp->speed_to < cp->speed_from)
    return ydoc_fail(c, ydoc_find(c, n, "to_mm_s"), "'to_mm_s' (%g) must be >= from_mm_s (%g)", cp->speed_to,
                     cp->speed_from);
  double count = (cp->speed_to - cp->speed_from) / cp->speed_step + 1;
  if (!(count <= MAX_CAMPAIGN_SPEEDS))
    return ydoc_fail(c, ydoc_find(c, n, "step_mm_s"),
                     "'step_mm_s' (%g) gives %.3g speeds from %g to %g mm/s; at most %d per campaign",
                     cp->speed_step, count, cp->speed_from, cp->speed_to, MAX_CAMPAIGN_SPEEDS);
  cp->speed_from *= MM;
  cp->speed_to *= MM;
  cp->speed_step *= MM;
  return CASES_OK;
}

/* Reads the campaign's free-carrier options: fixed, free, and an optional list of free masses. */
static cases_status parse_runs(ydoc *c, const yaml_node_t *n, cases_campaign *cp) {
  cp->run_fixed = 1;
  cp->run_free = 1;
  YDOC_TRY(ydoc_get_bool(c, n, "fixed", &cp->run_fixed));
  YDOC_TRY(ydoc_get_bool(c, n, "free", &cp->run_free));
  if (!cp->run_fixed && !cp->run_free) return ydoc_fail(c, n, "the campaign runs nothing: fixed and free are false");
  const yaml_node_t *masses = ydoc_find(c, n, "free_masses_kg");
  if (!masses) return CASES_OK;
  YDOC_TRY(ydoc_get_number_list(c, n, "free_masses_kg", &YDOC_POSITIVE, &cp->free_masses, &cp->free_mass_count));
  YDOC_TRY(ydoc_need_items(c, masses, "free_masses_kg"));
  if (cp->free_mass_count > CASES_MAX_FREE_MASSES)
    return ydoc_fail(c, masses, "free_masses_kg: at most %d free masses (got %zu)", CASES_MAX_FREE_MASSES,
                     cp->free_mass_count);
  YDOC_TRY(ydoc_check_distinct(c, masses, "free_masses_kg", cp->free_masses, cp->free_mass_count));
  for (size_t d = 0; d < cp->device_count; d++)
    for (size_t i = 0; i < cp->free_mass_count; i++)
      if (cp->free_masses[i] <= cp->devices[d]->bumper_mass)
        return ydoc_fail(c, ydoc_list_item(c, masses, i), "free mass %g kg must exceed %s's bumper mass %g kg",
                         cp->free_masses[i], cp->devices[d]->name, cp->devices[d]->bumper_mass);
  return CASES_OK;
}

/* Resolves a campaign's `pad:` material in the study's own materials files, then the set. */
static cases_status resolve_pad(ydoc *c, const yaml_node_t *n, const study_data *d, cases_campaign *cp) {
  char *name = NULL, hint[96];
  YDOC_TRY(ydoc_text(c, n, "pad", &name));
  for (size_t i = 0; !cp->pad && i < d->study->extra_count; i++) cp->pad = cases_find_material(&d->study->extras[i], name);
  if (!cp->pad) cp->pad = cases_find_material(d->set, name);
  cases_status st = CASES_OK;
  if (!cp->pad) {
    ydoc_suggester s;
    ydoc_suggest_init(&s, name);
    for (size_t e = 0; e < d->study->extra_count; e++)
      for (size_t i = 0; i < d->study->extras[e].material_count; i++)
        ydoc_suggest_try(&s, d->study->extras[e].materials[i].name);
    for (size_t i = 0; i < d->set->material_count; i++) ydoc_suggest_try(&s, d->set->materials[i].name);
    st = ydoc_fail(c, n, "unknown pad material '%s' (neither in the study's materials: files nor in %s)%s", name,
                   d->set->materials_path ? d->set->materials_path : "materials.yaml",
                   ydoc_suggestion(&s, hint, sizeof hint));
  }
  free(name);
  return st;
}

/* Reads one campaign, resolving everything it names in the set, and its `vary:` over the study's. */
static cases_status parse_campaign(ydoc *c, const yaml_node_t *n, const study_data *d, cases_campaign *cp) {
  const cases_set *set = d->set;
  YDOC_TRY(ydoc_check_mapping(c, n, "a campaign", CAMPAIGN_KEYS));
  cp->loc = ydoc_loc(n);
  YDOC_TRY(resolve_robot(c, ydoc_find(c, n, "robot"), d, &cp->robot));
  YDOC_TRY(resolve_payloads(c, ydoc_find(c, n, "payloads_kg"), cp));
  YDOC_TRY(resolve_devices(c, ydoc_find(c, n, "devices"), set, cp));
  YDOC_TRY(resolve_body_areas(c, ydoc_find(c, n, "body_areas"), set, cp));
  YDOC_TRY(parse_speeds(c, ydoc_find(c, n, "speeds"), cp));
  YDOC_TRY(ydoc_get_choice(c, n, "masses", MASS_SOURCES, &cp->kinematic_masses));
  if (cp->kinematic_masses) {
    phys_arm arm;
    char why[256];
    if (cases_robot_arm(cp->robot, &arm, why, sizeof why) != CASES_OK)
      return ydoc_fail(c, ydoc_find(c, n, "masses"), "masses: kinematics needs %s", why);
  }
  YDOC_TRY(parse_runs(c, n, cp));
  const yaml_node_t *pad = ydoc_find(c, n, "pad");
  if (pad) YDOC_TRY(resolve_pad(c, pad, d, cp));
  const yaml_node_t *vary = ydoc_find(c, n, "vary");
  if (vary) YDOC_TRY(study_vary_parse(c, vary, cp->vary, &cp->vary_count));
  YDOC_TRY(study_vary_resolve(c, n, d->vary, d->vary_count, &d->study->options, cp));
  cp->uncertainty = d->study->uncertainty;
  return study_uncertainty_check(c, cp->uncertainty, &d->study->options, cp);
}

/* ------------------------------------------------------------------------------------------------ */
/* Companions                                                                                       */

/* Loads companion file `name` (beside the study, else in cases/studies) into *out; it may have no companions. */
static cases_status load_companion(ydoc *c, const yaml_node_t *n, const char *name, study_data *d,
                                   cases_study *out) {
  const char *slash = strrchr(c->path, '/');
  int dir_len = name[0] == '/' || !slash ? 0 : (int)(slash - c->path + 1);
  size_t size = (size_t)dir_len + strlen(name) + strlen("/studies/") + (d->set->dir ? strlen(d->set->dir) : 0) + 1;
  char *path = malloc(size), why[640];
  if (!path) return ydoc_no_memory(c);
  snprintf(path, size, "%.*s%s", dir_len, c->path, name);
  struct stat info;
  /* Not beside the study: one of cases/studies, as `sweep NAME` finds studies. */
  if (stat(path, &info) != 0 && d->set->dir && name[0] != '/') {
    snprintf(path, size, "%s/studies/%s", d->set->dir, name);
    if (stat(path, &info) != 0) {
      free(path);
      return ydoc_fail(c, n, "companion '%s': no such file beside the study nor in %s/studies", name, d->set->dir);
    }
  }
  if (stat(path, &info) == 0 && !S_ISREG(info.st_mode)) { /* a device or FIFO could block the loader */
    free(path);
    return ydoc_fail(c, n, "companion '%s' is not a regular file", name);
  }
  cases_status st = load_study(path, d->set, 1, out, why, sizeof why);
  free(path);
  if (st != CASES_OK) return ydoc_fail(c, n, "companion '%s': %s", name, why);
  if (strcasecmp(out->name, d->study->name) == 0) return ydoc_fail(c, n, "a study cannot be its own companion");
  return CASES_OK;
}

/* Reads `companions:`, a list of study files; their names must differ (they name the output folders). */
static cases_status parse_companions(ydoc *c, const yaml_node_t *seq, study_data *d) {
  cases_study *s = d->study;
  void *mem;
  if (d->as_companion) return ydoc_fail(c, seq, "a companion study has no companions of its own; one level only");
  YDOC_TRY(ydoc_alloc_list(c, seq, "companions", sizeof *s->companions, &mem, &s->companion_count));
  s->companions = mem;
  for (size_t i = 0; i < s->companion_count; i++) {
    const yaml_node_t *n = ydoc_list_item(c, seq, i);
    char *name = NULL;
    YDOC_TRY(ydoc_text(c, n, "companions", &name));
    cases_status st = load_companion(c, n, name, d, &s->companions[i]);
    free(name);
    YDOC_TRY(st);
    for (size_t j = 0; j < i; j++)
      if (strcasecmp(s->companions[j].name, s->companions[i].name) == 0)
        return ydoc_fail(c, n, "two companions are named '%s'", s->companions[i].name);
  }
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* The study's own case files                                                                       */

/* Loads one file of `key` (materials or robots), relative to the study, into the set *out. */
static cases_status load_extra(ydoc *c, const yaml_node_t *n, const char *key, cases_set *out) {
  char *name = NULL, why[640];
  YDOC_TRY(ydoc_text(c, n, key, &name));
  const char *slash = strrchr(c->path, '/');
  int dir_len = name[0] == '/' || !slash ? 0 : (int)(slash - c->path + 1);
  size_t size = (size_t)dir_len + strlen(name) + 1;
  char *path = malloc(size);
  cases_status st = CASES_ERR_NOMEM;
  if (path) {
    snprintf(path, size, "%.*s%s", dir_len, c->path, name);
    st = key[0] == 'm' ? cases_load_materials(path, out, why, sizeof why) : cases_load_robots(path, out, why, sizeof why);
    if (st != CASES_OK) st = ydoc_fail(c, n, "%s: %s", key, why);
  }
  free(path);
  free(name);
  return st == CASES_ERR_NOMEM ? ydoc_no_memory(c) : st;
}

/* Reads `materials:` and `robots:` (each a file or a list of them) into s->extras, one set per file. */
static cases_status load_extras(ydoc *c, const yaml_node_t *root, cases_study *s) {
  static const char *const keys[] = {"materials", "robots"};
  const yaml_node_t *nodes[2] = {ydoc_find(c, root, "materials"), ydoc_find(c, root, "robots")};
  size_t total = 0;
  for (int k = 0; k < 2; k++)
    total += !nodes[k] ? 0 : nodes[k]->type == YAML_SEQUENCE_NODE ? ydoc_list_length(nodes[k]) : 1;
  if (total == 0) return CASES_OK;
  s->extras = calloc(total, sizeof *s->extras);
  if (!s->extras) return ydoc_no_memory(c);
  for (int k = 0; k < 2; k++) {
    if (!nodes[k]) continue;
    int list = nodes[k]->type == YAML_SEQUENCE_NODE;
    size_t n = list ? ydoc_list_length(nodes[k]) : 1;
    for (size_t i = 0; i < n; i++) {
      const yaml_node_t *item = list ? ydoc_list_item(c, nodes[k], i) : nodes[k];
      s->extra_count++;
      YDOC_TRY(load_extra(c, item, keys[k], &s->extras[s->extra_count - 1]));
    }
  }
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* The study file                                                                                   */

/* Checks that a study's name is a plain name: it names the study's output folder, and a companion's
 * folder inside its study's, so it must never lead out of it (".", "..", a path). */
static cases_status check_name(ydoc *c, const yaml_node_t *n, const char *name) {
  if (!name[0] || strcmp(name, ".") == 0 || strcmp(name, "..") == 0 || strpbrk(name, "/\\"))
    return ydoc_fail(c, n, "'name' must be a plain name (letters, digits, '_', '-', ...), not '%s': it names the "
                     "study's output folder", name);
  for (const char *p = name; *p; p++)
    if ((unsigned char)*p < 0x20 || *p == 0x7f)
      return ydoc_fail(c, n, "'name' must be a plain name, without control characters");
  return CASES_OK;
}

/* Reads a study file: name, options over their defaults, campaigns. */
static cases_status parse_study_file(ydoc *c, void *data) {
  study_data *d = data;
  cases_study *s = d->study;
  yaml_node_t *root = ydoc_root(c), *seq;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the study file", STUDY_KEYS));
  YDOC_TRY(ydoc_get_text(c, root, "name", &s->name));
  YDOC_TRY(check_name(c, ydoc_find(c, root, "name"), s->name));
  YDOC_TRY(ydoc_get_text(c, root, "description", &s->description));
  YDOC_TRY(default_options(c, s));
  const yaml_node_t *options = ydoc_find(c, root, "options");
  if (options) YDOC_TRY(parse_options(c, options, &s->options));
  YDOC_TRY(load_extras(c, root, s));
  const yaml_node_t *vary = ydoc_find(c, root, "vary");
  if (vary) YDOC_TRY(study_vary_parse(c, vary, d->vary, &d->vary_count));
  const yaml_node_t *uncertainty = ydoc_find(c, root, "uncertainty");
  if (uncertainty) YDOC_TRY(study_uncertainty_parse(c, uncertainty, &s->uncertainty));
  seq = ydoc_find(c, root, "campaigns");
  YDOC_TRY(ydoc_alloc_list(c, seq, "campaigns", sizeof *s->campaigns, &mem, &s->campaign_count));
  s->campaigns = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "campaigns"));
  for (size_t i = 0; i < s->campaign_count; i++)
    YDOC_TRY(parse_campaign(c, ydoc_list_item(c, seq, i), d, &s->campaigns[i]));
  const yaml_node_t *published = ydoc_find(c, root, "published");
  if (published) YDOC_TRY(study_published_parse(c, published, s));
  const yaml_node_t *companions = ydoc_find(c, root, "companions");
  return companions ? parse_companions(c, companions, d) : CASES_OK;
}

static cases_status load_study(const char *path, const cases_set *set, int as_companion, cases_study *study,
                               char *msg, size_t msg_size) {
  memset(study, 0, sizeof *study);
  study_data d = {study, set, as_companion, {{0}}, 0};
  cases_status st = ydoc_parse_file(path, parse_study_file, &d, msg, msg_size);
  study_vary_free(d.vary, d.vary_count);
  if (st == CASES_OK) st = case_file_set_path(&study->path, path, msg, msg_size);
  if (st != CASES_OK) cases_study_free(study);
  return st;
}

cases_status cases_load_study(const char *path, const cases_set *set, cases_study *study, char *msg,
                              size_t msg_size) {
  return load_study(path, set, 0, study, msg, msg_size);
}

/* ------------------------------------------------------------------------------------------------ */
/* Freeing                                                                                           */

static void free_campaign(cases_campaign *cp) {
  free((void *)cp->payloads);
  for (size_t i = 0; cp->computed_payloads && i < cp->payload_count; i++) cases_two_mass_free(&cp->computed_payloads[i]);
  free(cp->computed_payloads);
  free((void *)cp->devices);
  free((void *)cp->body_areas);
  free(cp->free_masses);
  study_vary_free(cp->vary, cp->vary_count);
}

void cases_study_free(cases_study *study) {
  if (!study) return;
  free(study->path);
  free(study->name);
  free(study->description);
  free(study->options.output);
  for (size_t i = 0; study->campaigns && i < study->campaign_count; i++) free_campaign(&study->campaigns[i]);
  free(study->campaigns);
  study_published_free(&study->published);
  for (size_t i = 0; study->companions && i < study->companion_count; i++) cases_study_free(&study->companions[i]);
  free(study->companions);
  for (size_t i = 0; study->extras && i < study->extra_count; i++) {
    cases_free_materials(&study->extras[i]);
    cases_free_robots(&study->extras[i]);
  }
  free(study->extras);
  study_uncertainty_free(study->uncertainty);
  memset(study, 0, sizeof *study);
}
