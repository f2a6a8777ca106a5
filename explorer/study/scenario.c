/* explorer/study/scenario.c: from cases/ to the physics of one simulation, and the identities of its
 * results (scenario.h). */
#include "explorer/study/scenario.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "explorer/study/model_params.h"
#include "explorer/study/robot_payload.h"
#include "explorer/study/study_uncertainty.h"

void scenario_model(const cases_combination *c, double speed, phys_drive_mode drive, phys_model *m,
                    phys_device *d) {
  phys_model_default(m);
  m->link_mass = c->payload->link_mass;
  m->drive_mass = c->payload->drive_mass;
  m->joint_stiffness = c->payload->joint_stiffness;
  m->speed = speed;
  m->drive = drive;
  m->force_threshold = c->robot->force_threshold;
  /* a passive model keeps the physics' stop defaults, so that its identity stays what it was */
  if (drive == PHYS_DRIVE_STOP) cases_robot_apply_stop(c->robot, m);
  m->spring_stiffness = c->body_area->pfmd_spring;
  const cases_material *pad = scenario_pad(c);
  if (pad) cases_material_apply(pad, m);
  cases_device_apply(c->device, m);
  m->free_mass = c->free_mass;
  scenario_apply_overrides(c, m);
  phys_device_default(d);
  d->sample_rate = c->device->sample_rate;
  d->range_max = c->device->range_max;
  d->noise_std = c->device->noise_std;
}

const cases_material *scenario_pad(const cases_combination *c) {
  return c->campaign && c->campaign->pad ? c->campaign->pad : c->body_area->pfmd_material;
}

void scenario_apply_overrides(const cases_combination *c, phys_model *m) {
  for (size_t i = 0; i < c->override_count; i++) mopt_set((mopt_id)c->overrides[i].parameter, c->overrides[i].value, m);
  /* a static friction below the sliding one would be meaningless: it follows a varied sliding friction */
  study_uncertainty_apply(c, m); /* a sample around the grid point's values */
  if (m->guide_static_friction < m->guide_friction) m->guide_static_friction = m->guide_friction;
  if (!(c->free_mass > 0)) m->guide_friction = m->guide_static_friction = 0; /* a fixed PFMD has no guide */
}

void scenario_vary_text(const cases_combination *c, int for_file, char *out, size_t size) {
  size_t n = 0;
  out[0] = '\0';
  for (size_t i = 0; i < c->override_count && n < size; i++) {
    mopt_id id = (mopt_id)c->overrides[i].parameter;
    char name[48];
    if (for_file) {
      mopt_column_name(id, name, sizeof name);
      char value[32], *w = value;
      snprintf(value, sizeof value, "%.6g", c->overrides[i].value);
      for (const char *r = value; *r; r++)
        if (*r != '+') *w++ = *r; /* "3e+06" -> "3e06": file-name safe */
      *w = '\0';
      n += (size_t)snprintf(out + n, size - n, "_%s%s", name, value);
    } else {
      mopt_study_name(id, name, sizeof name);
      const char *unit = mopt_options[id].si_unit;
      n += (size_t)snprintf(out + n, size - n, "%s%s %.6g%s%s", i ? ", " : "", name, c->overrides[i].value,
                            strcmp(unit, "1") ? " " : "", strcmp(unit, "1") ? unit : "");
    }
  }
}

void scenario_vary_title(const cases_combination *c, char *out, size_t size) {
  size_t n = 0;
  out[0] = '\0';
  for (size_t i = 0; i < c->override_count && n < size; i++) {
    mopt_id id = (mopt_id)c->overrides[i].parameter;
    double per_si = 1;
    const char *unit = mopt_options[id].si_unit;
    for (size_t k = 0; k < c->campaign->vary_count; k++)
      if (c->campaign->vary[k].parameter == (int)id && c->campaign->vary[k].shown_per_si != 1)
        per_si = c->campaign->vary[k].shown_per_si, unit = mopt_options[id].bare_unit;
    char name[48];
    mopt_study_name(id, name, sizeof name);
    int dimensionless = strcmp(unit, "1") == 0;
    n += (size_t)snprintf(out + n, size - n, "%s%s %.6g%s%s", i ? ", " : "", name, c->overrides[i].value * per_si,
                          dimensionless ? "" : " ", dimensionless ? "" : unit);
  }
}

void scenario_setup_of(const cases_combination *c, const cases_study_options *o, scenario_setup *s) {
  memset(s, 0, sizeof *s);
  scenario_model(c, 0.0, o->drive, &s->model, &s->device);
  phys_options_default(&s->options);
  s->options.dt = o->dt;
  s->options.onset_fraction = o->onset_fraction;
  s->options.stop = o->whole_contact ? PHYS_STOP_AFTER_CONTACT : PHYS_STOP_FEATURES_CERTAIN;
  s->device_trace = o->device_trace;
  memcpy(s->overrides, c->overrides, sizeof s->overrides);
  s->override_count = c->override_count;
  s->uncertainty = c->sample ? c->campaign->uncertainty : NULL;
  s->sample = c->sample;
}

/* ---- the parameters and the identities ---------------------------------------------------------- */

/* Appends a number parameter (none beyond STORE_MAX_PARAMETERS: the study loader keeps within it). */
static void number(store_parameter *out, size_t *n, const char *name, double value) {
  if (*n >= STORE_MAX_PARAMETERS) return;
  store_parameter *p = &out[(*n)++];
  snprintf(p->name, sizeof p->name, "%s", name);
  p->value = value;
  p->text[0] = '\0';
}

/* Appends a text parameter. */
static void text(store_parameter *out, size_t *n, const char *name, const char *value) {
  if (*n >= STORE_MAX_PARAMETERS) return;
  store_parameter *p = &out[(*n)++];
  snprintf(p->name, sizeof p->name, "%s", name);
  p->value = NAN;
  snprintf(p->text, sizeof p->text, "%s", value);
}

/* Appends a tabulated pad: its points, the SHA-256 (first 24 hex digits) of the whole curve, its last
 * point, and the loss factor with its frequency. */
static void pad_table_parameters(const phys_model *m, store_parameter *out, size_t *n) {
  store_hash h;
  char line[80], hex[STORE_HASH_HEX_SIZE], shown[25];
  store_hash_init(&h);
  for (int i = 0; i < m->pad_table_count; i++) {
    snprintf(line, sizeof line, "%.17g %.17g\n", m->pad_table_compression[i], m->pad_table_force[i]);
    store_hash_add_text(&h, line);
  }
  store_hash_hex(&h, hex);
  snprintf(shown, sizeof shown, "%.24s", hex);
  number(out, n, "pad_curve_points", m->pad_table_count);
  text(out, n, "pad_curve_sha256", shown);
  number(out, n, "pad_curve_last_compression_m", m->pad_table_compression[m->pad_table_count - 1]);
  number(out, n, "pad_curve_last_force_N", m->pad_table_force[m->pad_table_count - 1]);
  number(out, n, "pad_loss_factor", m->pad_loss_factor);
  number(out, n, "pad_loss_frequency_Hz", m->pad_loss_frequency);
}

/* The pad of a model: its law and that law's parameters. */
static void pad_parameters(const phys_model *m, store_parameter *out, size_t *n) {
  int hunt_crossley = m->pad_law == PHYS_PAD_HUNT_CROSSLEY;
  if (m->pad_law == PHYS_PAD_TABULATED) {
    text(out, n, "pad_law", "tabulated");
    pad_table_parameters(m, out, n);
    return;
  }
  text(out, n, "pad_law", hunt_crossley ? "hunt_crossley" : "kelvin_voigt");
  number(out, n, hunt_crossley ? "pad_stiffness_N_per_m^n" : "pad_stiffness_N_per_m", m->pad_stiffness);
  number(out, n, hunt_crossley ? "pad_damping_N_s_per_m^(n+1)" : "pad_damping_N_s_per_m", m->pad_damping);
  if (hunt_crossley) number(out, n, "pad_exponent", m->pad_exponent);
}

/* The mechanisms a model has only when asked for (issue 16), each named only then, so that the identities
 * of today's models stay what they were: the stop drive's cycle and force limit, the front (or mount) of
 * a structured PFMD, a static friction above the sliding one. */
static void mechanism_parameters(const phys_model *m, store_parameter *out, size_t *n) {
  if (m->drive == PHYS_DRIVE_STOP) {
    number(out, n, "controller_cycle_s", m->controller_cycle);
    number(out, n, "drive_force_limit_N", m->drive_force_limit);
  }
  if (phys_model_has_front(m)) {
    double k, d;
    phys_model_front_coupling(m, &k, &d);
    int free = m->free_mass > 0;
    number(out, n, free ? "front_mass_kg" : "mount_mass_kg", phys_model_front_mass(m));
    number(out, n, free ? "coupling_stiffness_N_per_m" : "mount_stiffness_N_per_m", k);
    number(out, n, free ? "coupling_damping_N_s_per_m" : "mount_damping_N_s_per_m", d);
  }
  if (m->free_mass > 0 && m->guide_static_friction > m->guide_friction)
    number(out, n, "guide_static_friction_N", m->guide_static_friction);
}

/* The robot, its drive, the pad and the PFMD of a model (the speed is the scenario's, not here). */
static void model_parameters(const phys_model *m, store_parameter *out, size_t *n) {
  number(out, n, "link_mass_kg", m->link_mass);
  number(out, n, "drive_mass_kg", m->drive_mass);
  number(out, n, "joint_stiffness_N_per_m", m->joint_stiffness);
  number(out, n, "joint_damping_N_s_per_m", m->joint_damping);
  text(out, n, "drive", m->drive == PHYS_DRIVE_STOP ? "stop" : "passive");
  number(out, n, "force_threshold_N", m->force_threshold);
  number(out, n, "reaction_time_s", m->reaction_time);
  number(out, n, "brake_deceleration_m_per_s2", m->brake_deceleration);
  pad_parameters(m, out, n);
  number(out, n, "bumper_mass_kg", m->bumper_mass);
  number(out, n, "spring_stiffness_N_per_m", m->spring_stiffness);
  number(out, n, "free_mass_kg", m->free_mass);
  number(out, n, "guide_friction_N", m->guide_friction);
  number(out, n, "gravity_m_per_s2", m->gravity);
  mechanism_parameters(m, out, n);
}

size_t scenario_parameters(const scenario_setup *s, store_parameter out[STORE_MAX_PARAMETERS]) {
  const phys_options *o = &s->options;
  size_t n = 0;
  model_parameters(&s->model, out, &n);
  number(out, &n, "dt_s", o->dt); /* 0: chosen for `accuracy` from the contact's modes */
  number(out, &n, "accuracy", o->accuracy);
  number(out, &n, "dt_max_s", o->dt_max);
  number(out, &n, "approach_time_s", o->approach_time);
  number(out, &n, "max_duration_s", o->max_duration);
  number(out, &n, "settle_time_s", o->settle_time);
  number(out, &n, "onset_fraction", o->onset_fraction);
  number(out, &n, "onset_force_N", o->onset_force);
  number(out, &n, "solver_iterations", o->solver_iterations);
  text(out, &n, "stop_rule", o->stop == PHYS_STOP_FEATURES_CERTAIN ? "features_certain" : "after_contact");
  text(out, &n, "trace", s->device_trace ? "device" : "simulation");
  number(out, &n, "device_sample_rate_Hz", s->device.sample_rate);
  number(out, &n, "device_range_max_N", s->device.range_max);
  number(out, &n, "device_noise_std_N", s->device.noise_std);
  number(out, &n, "device_noise_seed", (double)s->device.seed);
  /* the grid point of a study's `vary:`, only when it has one (so that other identities stay), named
   * STORE_VARY_PREFIX + the column: the store's dimension the exports show */
  for (size_t i = 0; i < s->override_count; i++) {
    char name[STORE_PARAMETER_NAME_SIZE], column[40];
    mopt_column_name((mopt_id)s->overrides[i].parameter, column, sizeof column);
    snprintf(name, sizeof name, "%s%s", STORE_VARY_PREFIX, column);
    number(out, &n, name, s->overrides[i].value);
  }
  /* a Monte Carlo sample: its row of the design and the values drawn (two samples may draw equal ones) */
  if (s->sample) number(out, &n, STORE_SAMPLE_PREFIX "index", (double)(s->sample - 1));
  for (size_t i = 0; s->uncertainty && i < s->uncertainty->count; i++) {
    char name[STORE_PARAMETER_NAME_SIZE], column[40];
    mopt_id id = (mopt_id)s->uncertainty->parameters[i].parameter;
    mopt_column_name(id, column, sizeof column);
    snprintf(name, sizeof name, "%s%s", STORE_SAMPLE_PREFIX, column);
    number(out, &n, name, mopt_get(id, &s->model));
  }
  return n;
}

/* Adds "name=value\n" with the value in %.17g. */
static void hash_number(store_hash *h, const char *name, double value) {
  char line[STORE_PARAMETER_NAME_SIZE + 40];
  snprintf(line, sizeof line, "%s=%.17g\n", name, value);
  store_hash_add_text(h, line);
}

/* Adds "name=text\n". */
static void hash_text(store_hash *h, const char *name, const char *value) {
  store_hash_add_text(h, name);
  store_hash_add_text(h, "=");
  store_hash_add_text(h, value);
  store_hash_add_text(h, "\n");
}

void scenario_config_key(const scenario_setup *s, char key[SCENARIO_KEY_SIZE]) {
  store_parameter p[STORE_MAX_PARAMETERS];
  size_t n = scenario_parameters(s, p);
  store_hash h;
  store_hash_init(&h);
  store_hash_add_text(&h, "pfmd-explorer configuration\n");
  hash_number(&h, "physics_version", SCENARIO_PHYSICS_VERSION);
  for (size_t i = 0; i < n; i++) {
    if (p[i].text[0]) hash_text(&h, p[i].name, p[i].text);
    else hash_number(&h, p[i].name, p[i].value);
  }
  store_hash_hex(&h, key);
}

void scenario_key(const char *config_key, double speed, char key[SCENARIO_KEY_SIZE]) {
  store_hash h;
  store_hash_init(&h);
  store_hash_add_text(&h, "pfmd-explorer scenario\n");
  hash_text(&h, "configuration", config_key);
  hash_number(&h, "speed_m_per_s", speed);
  store_hash_hex(&h, key);
}

void scenario_speeds_key(const cases_combination *c, const char *config_key, char key[SCENARIO_KEY_SIZE]) {
  const cases_campaign *cp = c->campaign;
  store_hash h;
  store_hash_init(&h);
  store_hash_add_text(&h, "pfmd-explorer permissible speeds\n");
  hash_text(&h, "configuration", config_key);
  hash_number(&h, "transient_force_limit_N", cases_transient_force_limit(c->body_area));
  hash_number(&h, "iso_spring_stiffness_N_per_m", c->body_area->region ? c->body_area->region->spring_stiffness : NAN);
  hash_number(&h, "iso_moving_mass_kg", c->robot->moving_mass);
  hash_number(&h, "payload_kg", c->payload->mass);
  hash_number(&h, "speed_from_m_per_s", cp->speed_from);
  hash_number(&h, "speed_to_m_per_s", cp->speed_to);
  hash_number(&h, "speed_step_m_per_s", cp->speed_step);
  store_hash_hex(&h, key);
}

void scenario_label(const cases_combination *c, char label[SCENARIO_LABEL_SIZE]) {
  int n = snprintf(label, SCENARIO_LABEL_SIZE, "%.60s|%.6g kg|%.60s|area %d|free %.6g kg", c->robot->name,
                   c->payload->mass, c->device->name, c->body_area->id, c->free_mass);
  if (c->override_count && n > 0 && n + 1 < SCENARIO_LABEL_SIZE) {
    label[n] = '|';
    scenario_vary_text(c, 0, label + n + 1, (size_t)(SCENARIO_LABEL_SIZE - n - 1));
    n += (int)strlen(label + n);
  }
  if (c->sample && n > 0 && n < SCENARIO_LABEL_SIZE)
    snprintf(label + n, (size_t)(SCENARIO_LABEL_SIZE - n), "|sample %zu", c->sample - 1);
}

void scenario_configuration(const cases_combination *c, const scenario_setup *s, const char *config_key,
                            store_configuration *out) {
  memset(out, 0, sizeof *out);
  snprintf(out->key, sizeof out->key, "%s", config_key);
  scenario_label(c, out->label);
  snprintf(out->robot, sizeof out->robot, "%s", c->robot->name);
  snprintf(out->device, sizeof out->device, "%s", c->device->name);
  out->payload_kg = c->payload->mass;
  out->body_area = c->body_area->id;
  out->free_mass_kg = c->free_mass;
  out->parameter_count = scenario_parameters(s, out->parameters);
}

/* ---- kinematic masses --------------------------------------------------------------------------- */

int scenario_kinematic_masses(const cases_combination *c, double *link_mass, double *drive_mass, char *msg,
                              size_t size) {
  /* `masses: kinematics`: Khatib with the rotor inertias as robots.yaml gives them */
  return cases_robot_khatib(c->robot, c->payload->mass, 1.0, link_mass, drive_mass, msg, size) == CASES_OK ? 0 : -1;
}
