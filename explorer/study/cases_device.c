/* explorer/study/cases_device.c: devices.yaml - the impactor and the PFMDs. */
#include "explorer/study/cases_device.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "explorer/study/case_file.h"

static const ydoc_key DEVICE_FILE_KEYS[] = {{"impactor", 1}, {"devices", 1}, {NULL, 0}};
static const ydoc_key IMPACTOR_KEYS[] = {{"shape", 1}, {"diameter_mm", 1}, {NULL, 0}};
static const ydoc_key DEVICE_KEYS[] = {{"name", 1},           {"maker", 1},          {"range_min_N", 1},
                                       {"range_max_N", 1},    {"sample_rate_Hz", 1}, {"free_masses_kg", 1},
                                       {"bumper_mass_kg", 1}, {"bumper_mass_basis", 1},
                                       {"guide_friction_N", 1}, {"noise_std_N", 0},
                                       {"guide_static_friction_N", 0}, {"structure", 0}, {NULL, 0}};
/* The PFMD's structure (physics/model.h): the free set-up's front and coupling, the fixed set-up's mount. */
static const ydoc_key STRUCTURE_KEYS[] = {{"front_mass_kg", 0},          {"coupling_stiffness_N_per_mm", 0},
                                          {"coupling_damping_N_s_per_m", 0}, {"mount_mass_kg", 0},
                                          {"mount_stiffness_N_per_mm", 0}, {"mount_damping_N_s_per_m", 0},
                                          {"basis", 1},                  {NULL, 0}};
static const char *const IMPACTOR_SHAPES[] = {"cylinder", NULL};

/* Reads the impactor mapping of devices.yaml. */
static cases_status parse_impactor(ydoc *c, const yaml_node_t *n, cases_impactor *imp) {
  int shape = 0;
  YDOC_TRY(ydoc_check_mapping(c, n, "the impactor", IMPACTOR_KEYS));
  YDOC_TRY(ydoc_get_choice(c, n, "shape", IMPACTOR_SHAPES, &shape));
  YDOC_TRY(ydoc_get_number(c, n, "diameter_mm", &YDOC_POSITIVE, &imp->diameter));
  imp->diameter *= MM;
  imp->shape = strdup(IMPACTOR_SHAPES[shape]);
  return imp->shape ? CASES_OK : ydoc_no_memory(c);
}

/* Checks what relates several of a device's values: range order, free masses above the bumper mass. */
static cases_status check_device(ydoc *c, const yaml_node_t *n, const cases_device *dev) {
  if (dev->range_max <= dev->range_min)
    return ydoc_fail(c, ydoc_find(c, n, "range_max_N"), "'range_max_N' (%g) must exceed range_min_N (%g)",
                     dev->range_max, dev->range_min);
  const yaml_node_t *masses = ydoc_find(c, n, "free_masses_kg");
  if (dev->free_mass_count > CASES_MAX_FREE_MASSES)
    return ydoc_fail(c, masses, "free_masses_kg: at most %d free masses (got %zu)", CASES_MAX_FREE_MASSES,
                     dev->free_mass_count);
  for (size_t i = 0; i < dev->free_mass_count; i++)
    if (dev->free_masses[i] <= dev->bumper_mass)
      return ydoc_fail(c, ydoc_list_item(c, masses, i), "free mass %g kg must exceed the bumper mass %g kg",
                       dev->free_masses[i], dev->bumper_mass);
  return ydoc_check_distinct(c, masses, "free_masses_kg", dev->free_masses, dev->free_mass_count);
}

/* Reads `structure:` (optional): a free set-up's front and coupling and a fixed set-up's mount, each with
 * its mass and stiffness together, and checks the front against the carrier masses. */
static cases_status parse_structure(ydoc *c, const yaml_node_t *n, cases_device *dev) {
  if (!n) return CASES_OK;
  static const char *const front[] = {"front_mass_kg", "coupling_stiffness_N_per_mm", NULL};
  static const char *const mount[] = {"mount_mass_kg", "mount_stiffness_N_per_mm", NULL};
  YDOC_TRY(ydoc_check_mapping(c, n, "a PFMD structure", STRUCTURE_KEYS));
  if (ydoc_count_keys(c, n, front) == 1) return ydoc_fail(c, n, "give front_mass_kg and coupling_stiffness_N_per_mm together");
  if (ydoc_count_keys(c, n, mount) == 1) return ydoc_fail(c, n, "give mount_mass_kg and mount_stiffness_N_per_mm together");
  YDOC_TRY(ydoc_get_number(c, n, "front_mass_kg", &YDOC_POSITIVE, &dev->front_mass));
  YDOC_TRY(ydoc_get_number(c, n, "coupling_stiffness_N_per_mm", &YDOC_POSITIVE, &dev->coupling_stiffness));
  YDOC_TRY(ydoc_get_number(c, n, "coupling_damping_N_s_per_m", &YDOC_NON_NEGATIVE, &dev->coupling_damping));
  YDOC_TRY(ydoc_get_number(c, n, "mount_mass_kg", &YDOC_POSITIVE, &dev->mount_mass));
  YDOC_TRY(ydoc_get_number(c, n, "mount_stiffness_N_per_mm", &YDOC_POSITIVE, &dev->mount_stiffness));
  YDOC_TRY(ydoc_get_number(c, n, "mount_damping_N_s_per_m", &YDOC_NON_NEGATIVE, &dev->mount_damping));
  dev->coupling_stiffness *= N_PER_MM;
  dev->mount_stiffness *= N_PER_MM;
  for (size_t i = 0; dev->front_mass > 0 && i < dev->free_mass_count; i++)
    if (dev->bumper_mass + dev->front_mass >= dev->free_masses[i])
      return ydoc_fail(c, ydoc_find(c, n, "front_mass_kg"), "front mass %g kg and bumper %g kg leave nothing of the "
                       "free mass %g kg for the carrier", dev->front_mass, dev->bumper_mass, dev->free_masses[i]);
  return ydoc_get_text(c, n, "basis", &dev->structure_basis);
}

/* Reads devices[i], a PFMD, and rejects a repeated name. */
static cases_status parse_device(ydoc *c, const yaml_node_t *n, cases_set *set, size_t i) {
  cases_device *dev = &set->devices[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a device", DEVICE_KEYS));
  dev->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_text(c, n, "name", &dev->name));
  YDOC_TRY(ydoc_get_text(c, n, "maker", &dev->maker));
  YDOC_TRY(ydoc_get_number(c, n, "range_min_N", &YDOC_NON_NEGATIVE, &dev->range_min));
  YDOC_TRY(ydoc_get_number(c, n, "range_max_N", &YDOC_POSITIVE, &dev->range_max));
  YDOC_TRY(ydoc_get_number(c, n, "sample_rate_Hz", &YDOC_POSITIVE, &dev->sample_rate));
  YDOC_TRY(ydoc_get_number_list(c, n, "free_masses_kg", &YDOC_POSITIVE, &dev->free_masses, &dev->free_mass_count));
  YDOC_TRY(ydoc_get_number(c, n, "bumper_mass_kg", &YDOC_POSITIVE, &dev->bumper_mass));
  YDOC_TRY(ydoc_get_text(c, n, "bumper_mass_basis", &dev->bumper_mass_basis));
  YDOC_TRY(ydoc_get_number(c, n, "guide_friction_N", &YDOC_NON_NEGATIVE, &dev->guide_friction));
  YDOC_TRY(ydoc_get_number(c, n, "noise_std_N", &YDOC_NON_NEGATIVE, &dev->noise_std));
  dev->guide_static_friction = dev->guide_friction;
  YDOC_TRY(ydoc_get_number(c, n, "guide_static_friction_N", &YDOC_NON_NEGATIVE, &dev->guide_static_friction));
  if (dev->guide_static_friction < dev->guide_friction)
    return ydoc_fail(c, ydoc_find(c, n, "guide_static_friction_N"), "static friction %g N below the sliding "
                     "guide_friction_N %g N: a guide breaks away at least at its sliding friction",
                     dev->guide_static_friction, dev->guide_friction);
  YDOC_TRY(check_device(c, n, dev));
  YDOC_TRY(parse_structure(c, ydoc_find(c, n, "structure"), dev));
  for (size_t j = 0; j < i; j++)
    if (strcasecmp(set->devices[j].name, dev->name) == 0)
      return ydoc_fail(c, ydoc_find(c, n, "name"), "duplicate device '%s' (first at line %d)", dev->name,
                       set->devices[j].loc.line);
  return CASES_OK;
}

/* Reads devices.yaml. */
static cases_status parse_device_file(ydoc *c, void *data) {
  cases_set *set = data;
  yaml_node_t *root = ydoc_root(c), *seq;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the devices file", DEVICE_FILE_KEYS));
  YDOC_TRY(parse_impactor(c, ydoc_find(c, root, "impactor"), &set->impactor));
  seq = ydoc_find(c, root, "devices");
  YDOC_TRY(ydoc_alloc_list(c, seq, "devices", sizeof *set->devices, &mem, &set->device_count));
  set->devices = mem;
  for (size_t i = 0; i < set->device_count; i++) YDOC_TRY(parse_device(c, ydoc_list_item(c, seq, i), set, i));
  return CASES_OK;
}

void cases_free_devices(cases_set *set) {
  for (size_t i = 0; set->devices && i < set->device_count; i++) {
    free(set->devices[i].name);
    free(set->devices[i].maker);
    free(set->devices[i].free_masses);
    free(set->devices[i].bumper_mass_basis);
    free(set->devices[i].structure_basis);
  }
  free(set->devices);
  free(set->impactor.shape);
  free(set->devices_path);
  set->devices = NULL, set->device_count = 0;
  set->impactor = (cases_impactor){0};
  set->devices_path = NULL;
}

static const case_file DEVICES_FILE = {
    parse_device_file, cases_free_devices, CASE_FILE_SLOT(devices_path),
    {CASE_FILE_SLOT(impactor), CASE_FILE_SLOT(devices), CASE_FILE_SLOT(device_count)}};

cases_status cases_load_devices(const char *path, cases_set *set, char *msg, size_t msg_size) {
  return case_file_load(path, &DEVICES_FILE, set, msg, msg_size);
}

void cases_device_apply(const cases_device *d, phys_model *m) {
  m->bumper_mass = d->bumper_mass;
  m->guide_friction = d->guide_friction;
  m->guide_static_friction = d->guide_static_friction;
  m->front_mass = d->front_mass;
  m->coupling_stiffness = d->coupling_stiffness;
  m->coupling_damping = d->coupling_damping;
  m->mount_mass = d->mount_mass;
  m->mount_stiffness = d->mount_stiffness;
  m->mount_damping = d->mount_damping;
}

const cases_device *cases_find_device(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->device_count; i++)
    if (strcasecmp(set->devices[i].name, name) == 0) return &set->devices[i];
  return NULL;
}
