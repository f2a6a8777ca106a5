/* explorer/study/cases.c: loading cases/ (body areas, materials, devices, robots, studies) from YAML.
 *
 * Each file has a fixed schema, written as key tables for the schema reader (yaml_doc.h), which reports
 * every problem as FILE:LINE:COLUMN. The four case files go through one loader (case_file_load): each is
 * parsed into a zeroed set and moved into the real one only when valid. Values are converted to SI here,
 * once. */
#include "explorer/study/cases.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "explorer/study/yaml_doc.h"

#ifndef PFMD_CASES_DIR
#define PFMD_CASES_DIR "cases" /* the build sets the source tree's cases/; this is a last resort */
#endif

/* Unit factors from the files' units to SI. */
static const double N_PER_MM = 1e3;     /* N/mm -> N/m */
static const double N_PER_CM2 = 1e4;    /* N/cm2 -> Pa */
static const double MM = 1e-3;          /* mm -> m, mm/s -> m/s */
static const double DEG = 3.14159265358979323846 / 180.0; /* deg -> rad */

/* ------------------------------------------------------------------------------------------------ */
/* The one loader of a case file                                                                    */

/* A field of cases_set: where it is and how large. */
typedef struct {
  size_t offset;
  size_t size;
} case_file_slot;

/* The slot of cases_set field `field`. */
#define CASE_FILE_SLOT(field) {offsetof(cases_set, field), sizeof(((cases_set *)0)->field)}

/* Most slots a file fills besides its path. */
#define CASE_FILE_MAX_SLOTS 4

/* One kind of case file. */
typedef struct {
  cases_status (*parse)(ydoc *c, void *set); /* reads the open file into its slots of the zeroed cases_set */
  void (*release)(cases_set *set);           /* frees the file's slots and path in set and zeroes them */
  case_file_slot path;                       /* the char * slot for the file's path */
  case_file_slot slots[CASE_FILE_MAX_SLOTS]; /* the slots it fills; the unused ones are {0, 0} */
} case_file;

static cases_status case_file_set_path(char **slot, const char *path, char *msg, size_t size) {
  char *copy = strdup(path);
  if (!copy) return err_set(msg, size, CASES_ERR_NOMEM, "%s: out of memory", path);
  free(*slot);
  *slot = copy;
  return CASES_OK;
}

static void *slot_in(cases_set *set, case_file_slot slot) { return (char *)set + slot.offset; }

/* Moves `slot` from `from` into `to` (whose slot was released). */
static void move_slot(cases_set *to, cases_set *from, case_file_slot slot) {
  memcpy(slot_in(to, slot), slot_in(from, slot), slot.size);
}

static cases_status case_file_load(const char *path, const case_file *file, cases_set *set, char *msg,
                                   size_t msg_size) {
  cases_set fresh = {0};
  cases_status st = ydoc_parse_file(path, file->parse, &fresh, msg, msg_size);
  if (st == CASES_OK) st = case_file_set_path(slot_in(&fresh, file->path), path, msg, msg_size);
  if (st != CASES_OK) {
    file->release(&fresh);
    return st;
  }
  file->release(set);
  move_slot(set, &fresh, file->path);
  for (size_t i = 0; i < CASE_FILE_MAX_SLOTS && file->slots[i].size > 0; i++) move_slot(set, &fresh, file->slots[i]);
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* body_areas.yaml and materials.yaml                                                               */

/* ------------------------------------------------------------------------------------------------ */
/* body_areas.yaml                                                                                   */

static const ydoc_key BODY_FILE_KEYS[] = {{"regions", 1}, {"body_areas", 1}, {NULL, 0}};
static const ydoc_key REGION_KEYS[] = {{"name", 1}, {"spring_N_per_mm", 1}, {"effective_mass_kg", 1}, {NULL, 0}};
static const ydoc_key AREA_KEYS[] = {{"id", 1},      {"name", 1},    {"region", 1},
                                     {"pressure_N_per_cm2", 1},      {"force_N", 1},
                                     {"transient_factor", 1},        {"pfmd", 1},
                                     {NULL, 0}};
static const ydoc_key PFMD_KEYS[] = {{"spring_N_per_mm", 1}, {"pad", 1}, {"basis", 1}, {NULL, 0}};

/* Reads regions[i] (Table A.3) and rejects a repeated name. */
static cases_status parse_region(ydoc *c, const yaml_node_t *n, cases_set *set, size_t i) {
  cases_region *r = &set->regions[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a region", REGION_KEYS));
  r->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_text(c, n, "name", &r->name));
  YDOC_TRY(ydoc_get_number(c, n, "spring_N_per_mm", &YDOC_POSITIVE, &r->spring_stiffness));
  YDOC_TRY(ydoc_get_number(c, n, "effective_mass_kg", &YDOC_POSITIVE, &r->effective_mass));
  r->spring_stiffness *= N_PER_MM;
  for (size_t j = 0; j < i; j++)
    if (strcasecmp(set->regions[j].name, r->name) == 0)
      return ydoc_fail(c, ydoc_find(c, n, "name"), "duplicate region '%s' (first at line %d)", r->name,
                       set->regions[j].loc.line);
  return CASES_OK;
}

/* Resolves the area's `region` name among the file's regions. */
static cases_status get_region_ref(ydoc *c, const yaml_node_t *area, const cases_set *set,
                                   const cases_region **out) {
  const yaml_node_t *n = ydoc_find(c, area, "region");
  char *name = NULL, hint[96];
  YDOC_TRY(ydoc_text(c, n, "region", &name));
  ydoc_suggester s;
  ydoc_suggest_init(&s, name);
  *out = NULL;
  for (size_t j = 0; j < set->region_count && !*out; j++) {
    if (strcasecmp(set->regions[j].name, name) == 0) *out = &set->regions[j];
    ydoc_suggest_try(&s, set->regions[j].name);
  }
  cases_status st = CASES_OK;
  if (!*out) st = ydoc_fail(c, n, "unknown region '%s'%s", name, ydoc_suggestion(&s, hint, sizeof hint));
  free(name);
  return st;
}

/* Reads a body area's `pfmd:` mapping: spring, pad name (resolved later by cases_link) and basis. */
static cases_status parse_pfmd(ydoc *c, const yaml_node_t *n, cases_body_area *a) {
  YDOC_TRY(ydoc_check_mapping(c, n, "a PFMD set-up (pfmd)", PFMD_KEYS));
  YDOC_TRY(ydoc_get_number(c, n, "spring_N_per_mm", &YDOC_POSITIVE, &a->pfmd_spring));
  YDOC_TRY(ydoc_get_text(c, n, "pad", &a->pfmd_pad));
  YDOC_TRY(ydoc_get_text(c, n, "basis", &a->pfmd_basis));
  a->pfmd_spring *= N_PER_MM;
  a->pad_loc = ydoc_loc(ydoc_find(c, n, "pad"));
  return CASES_OK;
}

/* transient_factor: a factor >= 1, or `none` (stored as 0) where transient contact is not permitted. */
static cases_status get_transient(ydoc *c, const yaml_node_t *area, double *out) {
  static const ydoc_range AT_LEAST_ONE = {1.0, INFINITY, 0};
  int none = 0;
  YDOC_TRY(ydoc_number_or_word(c, ydoc_find(c, area, "transient_factor"), "transient_factor", "none",
                               &AT_LEAST_ONE, out, &none));
  if (none) *out = 0.0;
  return CASES_OK;
}

/* Rejects a body area whose id or name an earlier one has. */
static cases_status check_area_unique(ydoc *c, const yaml_node_t *n, const cases_set *set, size_t i) {
  const cases_body_area *a = &set->body_areas[i];
  for (size_t j = 0; j < i; j++) {
    if (set->body_areas[j].id == a->id)
      return ydoc_fail(c, ydoc_find(c, n, "id"), "duplicate body area id %d (first at line %d)", a->id,
                       set->body_areas[j].loc.line);
    if (strcasecmp(set->body_areas[j].name, a->name) == 0)
      return ydoc_fail(c, ydoc_find(c, n, "name"), "duplicate body area name '%s' (first at line %d)", a->name,
                       set->body_areas[j].loc.line);
  }
  return CASES_OK;
}

/* Reads body_areas[i] (Table A.2 and its PFMD set-up), converting to SI. */
static cases_status parse_area(ydoc *c, const yaml_node_t *n, cases_set *set, size_t i) {
  cases_body_area *a = &set->body_areas[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a body area", AREA_KEYS));
  a->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_int(c, n, "id", 1, 29, &a->id));
  YDOC_TRY(ydoc_get_text(c, n, "name", &a->name));
  YDOC_TRY(get_region_ref(c, n, set, &a->region));
  YDOC_TRY(ydoc_get_number(c, n, "pressure_N_per_cm2", &YDOC_POSITIVE, &a->pressure_limit));
  YDOC_TRY(ydoc_get_number(c, n, "force_N", &YDOC_POSITIVE, &a->force_limit));
  YDOC_TRY(get_transient(c, n, &a->transient_factor));
  YDOC_TRY(parse_pfmd(c, ydoc_find(c, n, "pfmd"), a));
  a->pressure_limit *= N_PER_CM2;
  return check_area_unique(c, n, set, i);
}

/* Reads body_areas.yaml: regions first, so that body areas can refer to them in any key order. */
static cases_status parse_body_file(ydoc *c, void *data) {
  cases_set *set = data;
  yaml_node_t *root = ydoc_root(c), *regions, *areas;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the body areas file", BODY_FILE_KEYS));
  regions = ydoc_find(c, root, "regions");
  areas = ydoc_find(c, root, "body_areas");
  YDOC_TRY(ydoc_need_list(c, regions, "regions"));
  YDOC_TRY(ydoc_need_list(c, areas, "body_areas"));
  YDOC_TRY(ydoc_alloc_list(c, regions, "regions", sizeof *set->regions, &mem, &set->region_count));
  set->regions = mem;
  for (size_t i = 0; i < set->region_count; i++) YDOC_TRY(parse_region(c, ydoc_list_item(c, regions, i), set, i));
  YDOC_TRY(ydoc_alloc_list(c, areas, "body_areas", sizeof *set->body_areas, &mem, &set->body_area_count));
  set->body_areas = mem;
  for (size_t i = 0; i < set->body_area_count; i++) YDOC_TRY(parse_area(c, ydoc_list_item(c, areas, i), set, i));
  return CASES_OK;
}

static void cases_free_body_areas(cases_set *set) {
  for (size_t i = 0; set->regions && i < set->region_count; i++) free(set->regions[i].name);
  for (size_t i = 0; set->body_areas && i < set->body_area_count; i++) {
    free(set->body_areas[i].name);
    free(set->body_areas[i].pfmd_pad);
    free(set->body_areas[i].pfmd_basis);
  }
  free(set->regions);
  free(set->body_areas);
  free(set->body_areas_path);
  set->regions = NULL, set->region_count = 0;
  set->body_areas = NULL, set->body_area_count = 0;
  set->body_areas_path = NULL;
}

static const case_file BODY_AREAS_FILE = {
    parse_body_file, cases_free_body_areas, CASE_FILE_SLOT(body_areas_path),
    {CASE_FILE_SLOT(regions), CASE_FILE_SLOT(region_count), CASE_FILE_SLOT(body_areas),
     CASE_FILE_SLOT(body_area_count)}};

cases_status cases_load_body_areas(const char *path, cases_set *set, char *msg, size_t msg_size) {
  return case_file_load(path, &BODY_AREAS_FILE, set, msg, msg_size);
}

/* ------------------------------------------------------------------------------------------------ */
/* materials.yaml                                                                                    */

static const ydoc_key MATERIAL_FILE_KEYS[] = {{"materials", 1}, {NULL, 0}};
static const ydoc_key MATERIAL_KEYS[] = {{"name", 1},    {"shore_A", 1},          {"shore_tolerance_A", 1},
                                         {"pad_law", 1}, {"stiffness_N_per_mm", 1}, {"damping_N_s_per_m", 1},
                                         {"illustrative", 1}, {NULL, 0}};

/* Pad laws a file may name. Hunt-Crossley needs its own stiffness unit (N/m^n) in the key: not yet. */
static const char *const PAD_LAWS[] = {"kelvin-voigt", NULL};

/* Reads materials[i], a pad material, and rejects a repeated name. */
static cases_status parse_material(ydoc *c, const yaml_node_t *n, cases_set *set, size_t i) {
  static const ydoc_range SHORE = {0.0, 100.0, 0};
  cases_material *m = &set->materials[i];
  int law = 0;
  YDOC_TRY(ydoc_check_mapping(c, n, "a material", MATERIAL_KEYS));
  m->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_text(c, n, "name", &m->name));
  YDOC_TRY(ydoc_get_number(c, n, "shore_A", &SHORE, &m->shore_a));
  YDOC_TRY(ydoc_get_number(c, n, "shore_tolerance_A", &YDOC_NON_NEGATIVE, &m->shore_a_tolerance));
  YDOC_TRY(ydoc_get_choice(c, n, "pad_law", PAD_LAWS, &law));
  YDOC_TRY(ydoc_get_number(c, n, "stiffness_N_per_mm", &YDOC_POSITIVE, &m->stiffness));
  YDOC_TRY(ydoc_get_number(c, n, "damping_N_s_per_m", &YDOC_NON_NEGATIVE, &m->damping));
  YDOC_TRY(ydoc_get_bool(c, n, "illustrative", &m->illustrative));
  m->pad_law = PHYS_PAD_KELVIN_VOIGT;
  m->stiffness *= N_PER_MM;
  for (size_t j = 0; j < i; j++)
    if (strcasecmp(set->materials[j].name, m->name) == 0)
      return ydoc_fail(c, ydoc_find(c, n, "name"), "duplicate material '%s' (first at line %d)", m->name,
                       set->materials[j].loc.line);
  return CASES_OK;
}

/* Reads materials.yaml. */
static cases_status parse_material_file(ydoc *c, void *data) {
  cases_set *set = data;
  yaml_node_t *root = ydoc_root(c), *seq;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the materials file", MATERIAL_FILE_KEYS));
  seq = ydoc_find(c, root, "materials");
  YDOC_TRY(ydoc_alloc_list(c, seq, "materials", sizeof *set->materials, &mem, &set->material_count));
  set->materials = mem;
  for (size_t i = 0; i < set->material_count; i++) YDOC_TRY(parse_material(c, ydoc_list_item(c, seq, i), set, i));
  return CASES_OK;
}

static void cases_free_materials(cases_set *set) {
  for (size_t i = 0; set->materials && i < set->material_count; i++) free(set->materials[i].name);
  free(set->materials);
  free(set->materials_path);
  set->materials = NULL, set->material_count = 0;
  set->materials_path = NULL;
  /* The body areas' links pointed into the freed array: cases_link() must run again. */
  for (size_t i = 0; i < set->body_area_count; i++) set->body_areas[i].pfmd_material = NULL;
}

static const case_file MATERIALS_FILE = {parse_material_file, cases_free_materials, CASE_FILE_SLOT(materials_path),
                                         {CASE_FILE_SLOT(materials), CASE_FILE_SLOT(material_count)}};

cases_status cases_load_materials(const char *path, cases_set *set, char *msg, size_t msg_size) {
  return case_file_load(path, &MATERIALS_FILE, set, msg, msg_size);
}

/* ------------------------------------------------------------------------------------------------ */
/* Look-ups                                                                                          */

const cases_body_area *cases_find_body_area(const cases_set *set, int id) {
  for (size_t i = 0; i < set->body_area_count; i++)
    if (set->body_areas[i].id == id) return &set->body_areas[i];
  return NULL;
}

const cases_body_area *cases_find_body_area_by_name(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->body_area_count; i++)
    if (strcasecmp(set->body_areas[i].name, name) == 0) return &set->body_areas[i];
  return NULL;
}

const cases_region *cases_find_region(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->region_count; i++)
    if (strcasecmp(set->regions[i].name, name) == 0) return &set->regions[i];
  return NULL;
}

const cases_material *cases_find_material(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->material_count; i++)
    if (strcasecmp(set->materials[i].name, name) == 0) return &set->materials[i];
  return NULL;
}

double cases_transient_force_limit(const cases_body_area *area) {
  return area->transient_factor * area->force_limit;
}

/* ------------------------------------------------------------------------------------------------ */
/* Linking across files                                                                              */

cases_status cases_link(cases_set *set, char *msg, size_t msg_size) {
  char hint[96];
  for (size_t i = 0; i < set->body_area_count; i++) {
    cases_body_area *a = &set->body_areas[i];
    a->pfmd_material = cases_find_material(set, a->pfmd_pad);
    if (a->pfmd_material) continue;
    ydoc_suggester s;
    ydoc_suggest_init(&s, a->pfmd_pad);
    for (size_t j = 0; j < set->material_count; j++) ydoc_suggest_try(&s, set->materials[j].name);
    return ydoc_fail_at(msg, msg_size, set->body_areas_path, a->pad_loc, "unknown pad material '%s'%s",
                        a->pfmd_pad, s.best ? ydoc_suggestion(&s, hint, sizeof hint) : " (not in the materials file)");
  }
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* devices.yaml                                                                                     */

static const ydoc_key DEVICE_FILE_KEYS[] = {{"impactor", 1}, {"devices", 1}, {NULL, 0}};
static const ydoc_key IMPACTOR_KEYS[] = {{"shape", 1}, {"diameter_mm", 1}, {NULL, 0}};
static const ydoc_key DEVICE_KEYS[] = {{"name", 1},           {"maker", 1},          {"range_min_N", 1},
                                       {"range_max_N", 1},    {"sample_rate_Hz", 1}, {"free_masses_kg", 1},
                                       {"bumper_mass_kg", 1}, {"bumper_mass_basis", 1},
                                       {"guide_friction_N", 1}, {"noise_std_N", 0},  {NULL, 0}};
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
  for (size_t i = 0; i < dev->free_mass_count; i++)
    if (dev->free_masses[i] <= dev->bumper_mass)
      return ydoc_fail(c, ydoc_list_item(c, masses, i), "free mass %g kg must exceed the bumper mass %g kg",
                       dev->free_masses[i], dev->bumper_mass);
  return CASES_OK;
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
  YDOC_TRY(check_device(c, n, dev));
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

static void cases_free_devices(cases_set *set) {
  for (size_t i = 0; set->devices && i < set->device_count; i++) {
    free(set->devices[i].name);
    free(set->devices[i].maker);
    free(set->devices[i].free_masses);
    free(set->devices[i].bumper_mass_basis);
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

const cases_device *cases_find_device(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->device_count; i++)
    if (strcasecmp(set->devices[i].name, name) == 0) return &set->devices[i];
  return NULL;
}

/* ------------------------------------------------------------------------------------------------ */
/* robots.yaml                                                                                      */

/* Payloads closer than this [kg] are the same payload. */
#define PAYLOAD_MATCH_KG 1e-3
/* A payload's stated percentage may differ from mass / rated by this many percentage points. */
#define PERCENT_TOLERANCE 1.0

static const ydoc_range ANGLE_DEG = {-360.0, 360.0, 0};
static const ydoc_range ANGLE_RAD = {-2.0 * 3.14159265358979323846, 2.0 * 3.14159265358979323846, 0};

/* ------------------------------------------------------------------------------------------------ */
/* The schema                                                                                       */

static const ydoc_key ROBOT_FILE_KEYS[] = {{"robots", 1}, {NULL, 0}};
static const ydoc_key ROBOT_KEYS[] = {{"name", 1},
                                      {"aliases", 0},
                                      {"maker", 1},
                                      {"rated_payload_kg", 1},
                                      {"force_threshold_N", 1},
                                      {"speed_min_mm_s", 1},
                                      {"speed_max_mm_s", 1},
                                      {"joint_configuration_deg", 1},
                                      {"moving_mass_kg", 1},
                                      {"moving_mass_basis", 1},
                                      {"payloads", 1},
                                      {"kinematics", 0},
                                      {NULL, 0}};
static const ydoc_key PAYLOAD_KEYS[] = {{"mass_kg", 1},      {"percent_of_rated_payload", 1},
                                        {"link_mass_kg", 1}, {"drive_mass_kg", 1},
                                        {"joint_stiffness_N_per_mm", 1}, {"basis", 1},
                                        {NULL, 0}};
static const ydoc_key KINEMATICS_KEYS[] = {{"model", 1},
                                           {"source", 1},
                                           {"dh_d_m", 0},
                                           {"dh_a_m", 0},
                                           {"dh_alpha_deg", 0},
                                           {"dh_theta_offset_deg", 0},
                                           {"urdf_joint_xyz_m", 0},
                                           {"urdf_joint_rpy_rad", 0},
                                           {"link_masses_kg", 1},
                                           {"centres_of_mass_m", 0},
                                           {"inertias_kg_m2", 0},
                                           {"mass_properties_source", 0},
                                           {"rotor_inertias_kg_m2", 0},
                                           {"rotor_inertia_basis", 0},
                                           {"tool_offset_m", 0},
                                           {"tool_offset_basis", 0},
                                           {NULL, 0}};

/* ------------------------------------------------------------------------------------------------ */
/* Payloads                                                                                         */

/* Checks what relates a payload to its robot: m_L holds the payload, the percentage matches the mass. */
static cases_status check_payload(ydoc *c, const yaml_node_t *n, const cases_robot *r, const cases_payload *p) {
  if (p->link_mass <= p->mass)
    return ydoc_fail(c, ydoc_find(c, n, "link_mass_kg"),
                     "'link_mass_kg' (m_L, %g kg) includes the payload and must exceed mass_kg (%g kg)",
                     p->link_mass, p->mass);
  double percent = 100.0 * p->mass / r->rated_payload;
  if (fabs(percent - p->percent_of_rated) > PERCENT_TOLERANCE)
    return ydoc_fail(c, ydoc_find(c, n, "percent_of_rated_payload"),
                     "'percent_of_rated_payload' is %g %% but %g kg of the rated %g kg is %.1f %%",
                     p->percent_of_rated, p->mass, r->rated_payload, percent);
  return CASES_OK;
}

/* Reads payloads[i] of robot r (after its rated payload) and rejects a repeated mass. */
static cases_status parse_payload(ydoc *c, const yaml_node_t *n, cases_robot *r, size_t i) {
  cases_payload *p = &r->payloads[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a payload", PAYLOAD_KEYS));
  p->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_number(c, n, "mass_kg", &YDOC_NON_NEGATIVE, &p->mass));
  YDOC_TRY(ydoc_get_number(c, n, "percent_of_rated_payload", &YDOC_NON_NEGATIVE, &p->percent_of_rated));
  YDOC_TRY(ydoc_get_number(c, n, "link_mass_kg", &YDOC_POSITIVE, &p->link_mass));
  YDOC_TRY(ydoc_get_number(c, n, "drive_mass_kg", &YDOC_NON_NEGATIVE, &p->drive_mass));
  YDOC_TRY(ydoc_get_number(c, n, "joint_stiffness_N_per_mm", &YDOC_POSITIVE, &p->joint_stiffness));
  YDOC_TRY(ydoc_get_text(c, n, "basis", &p->basis));
  p->joint_stiffness *= N_PER_MM;
  YDOC_TRY(check_payload(c, n, r, p));
  for (size_t j = 0; j < i; j++)
    if (fabs(r->payloads[j].mass - p->mass) < PAYLOAD_MATCH_KG)
      return ydoc_fail(c, ydoc_find(c, n, "mass_kg"), "duplicate payload %g kg (first at line %d)", p->mass,
                       r->payloads[j].loc.line);
  return CASES_OK;
}

/* Reads a robot's non-empty payload list. */
static cases_status parse_payloads(ydoc *c, const yaml_node_t *seq, cases_robot *r) {
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, "payloads", sizeof *r->payloads, &mem, &r->payload_count));
  r->payloads = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "payloads"));
  for (size_t i = 0; i < r->payload_count; i++) YDOC_TRY(parse_payload(c, ydoc_list_item(c, seq, i), r, i));
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Kinematics                                                                                       */

/* Reads list `key` of `rows` lists of `cols` numbers in `r`, each times `scale`, into out[rows * cols]. */
static cases_status get_number_rows(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r,
                                    double scale, size_t rows, size_t cols, double *out) {
  char buf[80];
  const yaml_node_t *seq = ydoc_find(c, map, key);
  if (!seq) return CASES_OK;
  YDOC_TRY(ydoc_need_list(c, seq, key));
  if (ydoc_list_length(seq) != rows)
    return ydoc_fail(c, seq, "expected %zu rows for '%s' (one per joint), got %zu", rows, key, ydoc_list_length(seq));
  for (size_t i = 0; i < rows; i++) {
    const yaml_node_t *row = ydoc_list_item(c, seq, i);
    if (row->type != YAML_SEQUENCE_NODE)
      return ydoc_fail(c, row, "expected a list of %zu numbers for joint %zu of '%s', not %s", cols, i + 1, key,
                       ydoc_shape(row, buf, sizeof buf));
    if (ydoc_list_length(row) != cols)
      return ydoc_fail(c, row, "expected %zu values for joint %zu of '%s', got %zu", cols, i + 1, key,
                       ydoc_list_length(row));
    for (size_t j = 0; j < cols; j++) {
      YDOC_TRY(ydoc_number(c, ydoc_list_item(c, row, j), key, r, &out[i * cols + j]));
      out[i * cols + j] *= scale;
    }
  }
  return CASES_OK;
}

/* Reads the joint description: DH parameters (all three arrays, optional theta offsets) or URDF joint
 * origins (both arrays), not both. */
static cases_status parse_joint_frames(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  static const char *const dh_keys[] = {"dh_d_m", "dh_a_m", "dh_alpha_deg", NULL};
  static const char *const urdf_keys[] = {"urdf_joint_xyz_m", "urdf_joint_rpy_rad", NULL};
  int dh = ydoc_count_keys(c, n, dh_keys), urdf = ydoc_count_keys(c, n, urdf_keys);
  if (dh != 0 && dh != 3) return ydoc_fail(c, n, "give dh_d_m, dh_a_m and dh_alpha_deg together, or none of them");
  if (urdf == 1) return ydoc_fail(c, n, "give urdf_joint_xyz_m and urdf_joint_rpy_rad together, or neither");
  if (dh && urdf)
    return ydoc_fail(c, ydoc_find(c, n, "urdf_joint_xyz_m"),
                     "give the joints either as DH parameters (dh_*) or as URDF origins (urdf_*), not both");
  const yaml_node_t *offset = ydoc_find(c, n, "dh_theta_offset_deg");
  if (offset && !dh)
    return ydoc_fail(c, offset, "'dh_theta_offset_deg' needs the DH parameters dh_d_m, dh_a_m, dh_alpha_deg");
  k->has_dh = dh == 3;
  k->has_urdf = urdf == 2;
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_d_m", &YDOC_ANY_FINITE, 1.0, k->dh_d, CASES_JOINTS));
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_a_m", &YDOC_ANY_FINITE, 1.0, k->dh_a, CASES_JOINTS));
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_alpha_deg", &ANGLE_DEG, DEG, k->dh_alpha, CASES_JOINTS));
  YDOC_TRY(ydoc_get_number_array(c, n, "dh_theta_offset_deg", &ANGLE_DEG, DEG, k->dh_theta_offset, CASES_JOINTS));
  YDOC_TRY(get_number_rows(c, n, "urdf_joint_xyz_m", &YDOC_ANY_FINITE, 1.0, CASES_JOINTS, 3, &k->urdf_xyz[0][0]));
  return get_number_rows(c, n, "urdf_joint_rpy_rad", &ANGLE_RAD, 1.0, CASES_JOINTS, 3, &k->urdf_rpy[0][0]);
}

/* Reads centres of mass and inertia tensors (with their source), which need a joint description to give
 * them a frame, and rejects a tensor no rigid body has. */
static cases_status parse_mass_properties(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  static const char *const keys[] = {"centres_of_mass_m", "inertias_kg_m2", "mass_properties_source", NULL};
  int given = ydoc_count_keys(c, n, keys);
  if (given == 0) return CASES_OK;
  if (given != 3)
    return ydoc_fail(c, n, "give centres_of_mass_m, inertias_kg_m2 and mass_properties_source together, or none");
  if (!k->has_dh && !k->has_urdf)
    return ydoc_fail(c, ydoc_find(c, n, "centres_of_mass_m"),
                     "centres of mass and inertias need the joints they are given in (dh_* or urdf_* keys)");
  k->has_mass_properties = 1;
  YDOC_TRY(get_number_rows(c, n, "centres_of_mass_m", &YDOC_ANY_FINITE, 1.0, CASES_JOINTS, 3,
                           &k->centres_of_mass[0][0]));
  YDOC_TRY(get_number_rows(c, n, "inertias_kg_m2", &YDOC_ANY_FINITE, 1.0, CASES_JOINTS, 6, &k->inertias[0][0]));
  const yaml_node_t *rows = ydoc_find(c, n, "inertias_kg_m2");
  for (size_t i = 0; i < CASES_JOINTS; i++)
    if (!phys_inertia_is_physical(k->inertias[i]))
      return ydoc_fail(c, ydoc_list_item(c, rows, i),
                       "inertia of link %zu is no rigid body's: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] must be positive "
                       "semi-definite with principal moments obeying the triangle inequality", i + 1);
  return ydoc_get_text(c, n, "mass_properties_source", &k->mass_properties_source);
}

/* Reads `values_key` with its required text `basis_key`: both or neither. Returns 1 in *given when there. */
static cases_status check_pair(ydoc *c, const yaml_node_t *n, const char *values_key, const char *basis_key,
                               int *given) {
  const yaml_node_t *values = ydoc_find(c, n, values_key), *basis = ydoc_find(c, n, basis_key);
  *given = values != NULL;
  if (values && !basis)
    return ydoc_fail(c, values, "'%s' needs '%s' saying where the values come from", values_key, basis_key);
  if (basis && !values) return ydoc_fail(c, basis, "'%s' goes with '%s'", basis_key, values_key);
  return CASES_OK;
}

/* Reads the public kinematic data: joints, link masses, and optionally the mass properties, the reflected
 * rotor inertias and the default contact point, each with where it comes from. */
static cases_status parse_kinematics(ydoc *c, const yaml_node_t *n, cases_kinematics *k) {
  YDOC_TRY(ydoc_check_mapping(c, n, "the kinematics", KINEMATICS_KEYS));
  YDOC_TRY(ydoc_get_text(c, n, "model", &k->model));
  YDOC_TRY(ydoc_get_text(c, n, "source", &k->source));
  YDOC_TRY(parse_joint_frames(c, n, k));
  YDOC_TRY(ydoc_get_number_array(c, n, "link_masses_kg", &YDOC_POSITIVE, 1.0, k->link_masses, CASES_JOINTS));
  YDOC_TRY(parse_mass_properties(c, n, k));
  YDOC_TRY(check_pair(c, n, "rotor_inertias_kg_m2", "rotor_inertia_basis", &k->has_rotor_inertias));
  YDOC_TRY(ydoc_get_number_array(c, n, "rotor_inertias_kg_m2", &YDOC_NON_NEGATIVE, 1.0, k->rotor_inertias,
                                 CASES_JOINTS));
  YDOC_TRY(ydoc_get_text(c, n, "rotor_inertia_basis", &k->rotor_inertia_basis));
  YDOC_TRY(check_pair(c, n, "tool_offset_m", "tool_offset_basis", &k->has_tool_offset));
  YDOC_TRY(ydoc_get_number_array(c, n, "tool_offset_m", &YDOC_ANY_FINITE, 1.0, k->tool_offset, 3));
  return ydoc_get_text(c, n, "tool_offset_basis", &k->tool_offset_basis);
}

/* ------------------------------------------------------------------------------------------------ */
/* Robots                                                                                           */

static int robot_has_name(const cases_robot *r, const char *name) {
  if (r->name && strcasecmp(r->name, name) == 0) return 1;
  for (size_t i = 0; r->aliases && i < r->alias_count; i++)
    if (strcasecmp(r->aliases[i], name) == 0) return 1;
  return 0;
}

/* Rejects a robot name or alias that an earlier robot already answers to. */
static cases_status check_robot_unique(ydoc *c, const yaml_node_t *n, const cases_set *set, size_t i) {
  const cases_robot *r = &set->robots[i];
  for (size_t j = 0; j < i; j++) {
    if (robot_has_name(&set->robots[j], r->name))
      return ydoc_fail(c, ydoc_find(c, n, "name"), "robot name '%s' is already used (line %d)", r->name,
                       set->robots[j].loc.line);
    for (size_t a = 0; a < r->alias_count; a++)
      if (robot_has_name(&set->robots[j], r->aliases[a]))
        return ydoc_fail(c, ydoc_find(c, n, "aliases"), "alias '%s' is already used (line %d)", r->aliases[a],
                         set->robots[j].loc.line);
  }
  return CASES_OK;
}

/* Reads rated payload, force threshold and speed range (mm/s -> m/s). */
static cases_status parse_robot_limits(ydoc *c, const yaml_node_t *n, cases_robot *r) {
  YDOC_TRY(ydoc_get_number(c, n, "rated_payload_kg", &YDOC_POSITIVE, &r->rated_payload));
  YDOC_TRY(ydoc_get_number(c, n, "force_threshold_N", &YDOC_POSITIVE, &r->force_threshold));
  YDOC_TRY(ydoc_get_number(c, n, "speed_min_mm_s", &YDOC_POSITIVE, &r->speed_min));
  YDOC_TRY(ydoc_get_number(c, n, "speed_max_mm_s", &YDOC_POSITIVE, &r->speed_max));
  if (r->speed_max < r->speed_min)
    return ydoc_fail(c, ydoc_find(c, n, "speed_max_mm_s"), "'speed_max_mm_s' (%g) must be >= speed_min_mm_s (%g)",
                     r->speed_max, r->speed_min);
  r->speed_min *= MM;
  r->speed_max *= MM;
  return CASES_OK;
}

/* Reads robots[i], a robot, and rejects a name or alias an earlier robot has. */
static cases_status parse_robot(ydoc *c, const yaml_node_t *n, cases_set *set, size_t i) {
  cases_robot *r = &set->robots[i];
  YDOC_TRY(ydoc_check_mapping(c, n, "a robot", ROBOT_KEYS));
  r->loc = ydoc_loc(n);
  YDOC_TRY(ydoc_get_text(c, n, "name", &r->name));
  YDOC_TRY(ydoc_get_text_list(c, n, "aliases", &r->aliases, &r->alias_count));
  YDOC_TRY(ydoc_get_text(c, n, "maker", &r->maker));
  YDOC_TRY(parse_robot_limits(c, n, r));
  YDOC_TRY(ydoc_get_number_array(c, n, "joint_configuration_deg", &ANGLE_DEG, DEG, r->joint_configuration,
                                 CASES_JOINTS));
  YDOC_TRY(ydoc_get_number(c, n, "moving_mass_kg", &YDOC_POSITIVE, &r->moving_mass));
  YDOC_TRY(ydoc_get_text(c, n, "moving_mass_basis", &r->moving_mass_basis));
  YDOC_TRY(parse_payloads(c, ydoc_find(c, n, "payloads"), r));
  const yaml_node_t *kin = ydoc_find(c, n, "kinematics");
  r->has_kinematics = kin != NULL;
  if (kin) YDOC_TRY(parse_kinematics(c, kin, &r->kinematics));
  return check_robot_unique(c, n, set, i);
}

/* Reads robots.yaml. */
static cases_status parse_robot_file(ydoc *c, void *data) {
  cases_set *set = data;
  yaml_node_t *root = ydoc_root(c), *seq;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the robots file", ROBOT_FILE_KEYS));
  seq = ydoc_find(c, root, "robots");
  YDOC_TRY(ydoc_alloc_list(c, seq, "robots", sizeof *set->robots, &mem, &set->robot_count));
  set->robots = mem;
  for (size_t i = 0; i < set->robot_count; i++) YDOC_TRY(parse_robot(c, ydoc_list_item(c, seq, i), set, i));
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Freeing and loading                                                                              */

/* Frees what robot r holds. */
static void free_robot(cases_robot *r) {
  free(r->name);
  for (size_t i = 0; r->aliases && i < r->alias_count; i++) free(r->aliases[i]);
  free(r->aliases);
  free(r->maker);
  free(r->moving_mass_basis);
  for (size_t i = 0; r->payloads && i < r->payload_count; i++) free(r->payloads[i].basis);
  free(r->payloads);
  free(r->kinematics.model);
  free(r->kinematics.source);
  free(r->kinematics.mass_properties_source);
  free(r->kinematics.rotor_inertia_basis);
  free(r->kinematics.tool_offset_basis);
}

static void cases_free_robots(cases_set *set) {
  for (size_t i = 0; set->robots && i < set->robot_count; i++) free_robot(&set->robots[i]);
  free(set->robots);
  free(set->robots_path);
  set->robots = NULL, set->robot_count = 0;
  set->robots_path = NULL;
}

static const case_file ROBOTS_FILE = {parse_robot_file, cases_free_robots, CASE_FILE_SLOT(robots_path),
                                      {CASE_FILE_SLOT(robots), CASE_FILE_SLOT(robot_count)}};

cases_status cases_load_robots(const char *path, cases_set *set, char *msg, size_t msg_size) {
  return case_file_load(path, &ROBOTS_FILE, set, msg, msg_size);
}

/* ------------------------------------------------------------------------------------------------ */
/* Look-ups and the arm                                                                             */

const cases_robot *cases_find_robot(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->robot_count; i++)
    if (robot_has_name(&set->robots[i], name)) return &set->robots[i];
  return NULL;
}

/* The DH form of a robot's joints (all revolute), its mass properties and rotor inertias. */
static void dh_joints(const cases_kinematics *k, phys_dh_joint dh[CASES_JOINTS]) {
  for (int i = 0; i < CASES_JOINTS; i++) {
    dh[i] = (phys_dh_joint){.kind = PHYS_JOINT_REVOLUTE, .d = k->dh_d[i], .a = k->dh_a[i], .alpha = k->dh_alpha[i],
                            .theta = k->dh_theta_offset[i], .mass = k->link_masses[i],
                            .rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0};
    memcpy(dh[i].com, k->centres_of_mass[i], sizeof dh[i].com);
    memcpy(dh[i].inertia, k->inertias[i], sizeof dh[i].inertia);
  }
}

/* The arm of URDF joint origins (all revolute about their z axes), flange at the last link's frame. */
static void urdf_arm(const cases_kinematics *k, phys_arm *arm) {
  memset(arm, 0, sizeof *arm);
  arm->joint_count = CASES_JOINTS;
  phys_frame_identity(&arm->flange);
  for (int i = 0; i < CASES_JOINTS; i++) {
    phys_arm_joint *j = &arm->joints[i];
    j->kind = PHYS_JOINT_REVOLUTE;
    phys_frame_from_xyz_rpy(k->urdf_xyz[i], k->urdf_rpy[i], &j->joint);
    j->mass = k->link_masses[i];
    memcpy(j->com, k->centres_of_mass[i], sizeof j->com);
    memcpy(j->inertia, k->inertias[i], sizeof j->inertia);
    j->rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0;
  }
}

cases_status cases_robot_arm(const cases_robot *robot, phys_arm *arm, char *msg, size_t msg_size) {
  const cases_kinematics *k = &robot->kinematics;
  if (!robot->has_kinematics)
    return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s has no kinematics in the robots file", robot->name);
  if (!k->has_dh && !k->has_urdf)
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                   "robot %s has no joint geometry (neither DH parameters nor URDF joint origins) in the "
                   "robots file, only link masses", robot->name);
  if (!k->has_mass_properties)
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                   "robot %s has no centres of mass and inertias in the robots file", robot->name);
  if (k->has_dh) {
    phys_dh_joint dh[CASES_JOINTS];
    dh_joints(k, dh);
    if (phys_arm_from_dh(dh, CASES_JOINTS, arm, msg, msg_size) != PHYS_OK) return CASES_ERR_INVALID;
  } else {
    urdf_arm(k, arm);
  }
  char why[256];
  if (phys_arm_check(arm, why, sizeof why) != PHYS_OK)
    return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s: %s", robot->name, why);
  return CASES_OK;
}

const cases_payload *cases_find_payload(const cases_robot *robot, double mass) {
  for (size_t i = 0; i < robot->payload_count; i++)
    if (fabs(robot->payloads[i].mass - mass) < PAYLOAD_MATCH_KG) return &robot->payloads[i];
  return NULL;
}

/* ------------------------------------------------------------------------------------------------ */
/* The scenario families of a study                                                                 */

size_t cases_campaign_speed_count(const cases_campaign *cp) {
  if (!(cp->speed_step > 0) || cp->speed_to < cp->speed_from) return 0;
  /* The tolerance keeps `to` when (to - from) / step is a whole number up to rounding. */
  return (size_t)floor((cp->speed_to - cp->speed_from) / cp->speed_step + 1e-9) + 1;
}

double cases_campaign_speed(const cases_campaign *cp, size_t i) {
  return cp->speed_from + (double)i * cp->speed_step;
}

static const double *cases_campaign_free_masses(const cases_campaign *cp, const cases_device *device, size_t *count) {
  *count = 0;
  if (!cp->run_free) return NULL;
  if (cp->free_masses) {
    *count = cp->free_mass_count;
    return cp->free_masses;
  }
  *count = device->free_mass_count;
  return device->free_masses;
}

size_t cases_study_count(const cases_study *study, size_t *fixed, size_t *free_count) {
  size_t n_fixed = 0, n_free = 0;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    size_t per_device = cp->payload_count * cp->body_area_count;
    for (size_t d = 0; d < cp->device_count; d++) {
      size_t masses = 0;
      cases_campaign_free_masses(cp, cp->devices[d], &masses);
      n_fixed += cp->run_fixed ? per_device : 0;
      n_free += per_device * masses;
    }
  }
  if (fixed) *fixed = n_fixed;
  if (free_count) *free_count = n_free;
  return n_fixed + n_free;
}

/* Appends the fixed and free combinations of one payload x device x body area at out[*n]. */
static void expand_one(const cases_campaign *cp, const cases_payload *p, const cases_device *dev,
                       const cases_body_area *area, cases_combination *out, size_t *n) {
  cases_combination base = {cp, cp->robot, p, dev, area, 0.0};
  size_t masses = 0;
  const double *mass = cases_campaign_free_masses(cp, dev, &masses);
  if (cp->run_fixed) out[(*n)++] = base;
  for (size_t m = 0; m < masses; m++) {
    out[*n] = base;
    out[(*n)++].free_mass = mass[m];
  }
}

cases_status cases_study_expand(const cases_study *study, cases_combination **out, size_t *count) {
  size_t total = cases_study_count(study, NULL, NULL), n = 0;
  *out = NULL;
  *count = 0;
  if (total == 0) return CASES_OK;
  cases_combination *list = malloc(total * sizeof *list);
  if (!list) return CASES_ERR_NOMEM;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    for (size_t p = 0; p < cp->payload_count; p++)
      for (size_t d = 0; d < cp->device_count; d++)
        for (size_t a = 0; a < cp->body_area_count; a++)
          expand_one(cp, cp->payloads[p], cp->devices[d], cp->body_areas[a], list, &n);
  }
  *out = list;
  *count = n;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* published: what a study reproduces                                                               */

static const ydoc_key PUBLISHED_KEYS[] = {{"source", 1}, {"tolerances", 0}, {"speeds", 0}, {"accuracy", 0}, {NULL, 0}};
static const ydoc_key TOLERANCE_KEYS[] = {{"speed_percent", 0},   {"gain_points", 0}, {"share_points", 0},
                                          {"mean_rel_points", 0}, {"mean_abs_N", 0},  {NULL, 0}};
static const ydoc_key PUBLISHED_SPEED_KEYS[] = {{"method", 1},       {"free_mass_kg", 0},
                                                {"speed_mm_s", 0},   {"gain_percent", 0},
                                                {"faster_than_free_mass_kg", 0}, {"note", 0},
                                                {NULL, 0}};
static const ydoc_key PUBLISHED_ACCURACY_KEYS[] = {{"method", 1},        {"mean_dx_rel_percent", 0},
                                                   {"mean_dx_abs_N", 0}, {"share_conservative_percent", 0},
                                                   {"note", 0},          {NULL, 0}};
/* The methods of a permissible speed, by their names in the results store (explorer/store/store.h). */
static const char *const SPEED_METHODS[] = {"fixed", "free", "converted", "converted_triangle", "iso_annex_a", NULL};
static const char *const CONVERSION_METHODS[] = {"converted", "converted_triangle", NULL};

/* Number of set-ups (robot, payload, device, body area) a study runs. */
static size_t setup_count(const cases_study *s) {
  size_t n = 0;
  for (size_t k = 0; k < s->campaign_count; k++)
    n += s->campaigns[k].payload_count * s->campaigns[k].device_count * s->campaigns[k].body_area_count;
  return n;
}

/* 1 when the study's campaigns run the free PFMD with `mass` [kg]. */
static int study_runs_free_mass(const cases_study *s, double mass) {
  for (size_t k = 0; k < s->campaign_count; k++)
    for (size_t d = 0; d < s->campaigns[k].device_count; d++) {
      size_t count = 0;
      const double *m = cases_campaign_free_masses(&s->campaigns[k], s->campaigns[k].devices[d], &count);
      for (size_t i = 0; i < count; i++)
        if (fabs(m[i] - mass) < 1e-9) return 1;
    }
  return 0;
}

/* Reads the tolerances (percent and points -> fractions); absent ones stay NAN, not judged. */
static cases_status parse_tolerances(ydoc *c, const yaml_node_t *n, cases_published *pub) {
  YDOC_TRY(ydoc_check_mapping(c, n, "the tolerances", TOLERANCE_KEYS));
  YDOC_TRY(ydoc_get_number(c, n, "speed_percent", &YDOC_NON_NEGATIVE, &pub->tol_speed));
  YDOC_TRY(ydoc_get_number(c, n, "gain_points", &YDOC_NON_NEGATIVE, &pub->tol_gain));
  YDOC_TRY(ydoc_get_number(c, n, "share_points", &YDOC_NON_NEGATIVE, &pub->tol_share));
  YDOC_TRY(ydoc_get_number(c, n, "mean_rel_points", &YDOC_NON_NEGATIVE, &pub->tol_mean_rel));
  YDOC_TRY(ydoc_get_number(c, n, "mean_abs_N", &YDOC_NON_NEGATIVE, &pub->tol_mean_abs));
  pub->tol_speed /= 100, pub->tol_gain /= 100, pub->tol_share /= 100, pub->tol_mean_rel /= 100;
  return CASES_OK;
}

/* Checks that a published speed names a free mass the study runs, and exactly one figure. */
static cases_status check_published_speed(ydoc *c, const yaml_node_t *n, const cases_study *s,
                                          const cases_published_speed *ps) {
  int fixed = strcmp(ps->method, "fixed") == 0;
  int kinds = !isnan(ps->speed) + !isnan(ps->gain) + (ps->faster_than > 0);
  if (kinds != 1) return ydoc_fail(c, n, "give exactly one of speed_mm_s, gain_percent, faster_than_free_mass_kg");
  if (fixed && ps->free_mass > 0) return ydoc_fail(c, n, "the fixed PFMD has no free mass; drop 'free_mass_kg'");
  if (fixed && isnan(ps->speed)) return ydoc_fail(c, n, "the fixed PFMD's figure is a speed_mm_s");
  if (!fixed && !(ps->free_mass > 0)) return ydoc_fail(c, n, "'free_mass_kg' is needed for method %s", ps->method);
  const double mass[2] = {ps->free_mass, ps->faster_than};
  for (int i = 0; i < 2; i++)
    if (mass[i] > 0 && !study_runs_free_mass(s, mass[i]))
      return ydoc_fail(c, n, "the study runs no free PFMD of %g kg (set free_masses_kg)", mass[i]);
  return CASES_OK;
}

/* Reads the required key `method`, one of `choices`, into a new string *out. */
static cases_status get_method(ydoc *c, const yaml_node_t *n, const char *const *choices, char **out) {
  int i = 0;
  YDOC_TRY(ydoc_get_choice(c, n, "method", choices, &i));
  *out = strdup(choices[i]);
  return *out ? CASES_OK : ydoc_no_memory(c);
}

/* Reads one published speed. */
static cases_status parse_published_speed(ydoc *c, const yaml_node_t *n, const cases_study *s,
                                          cases_published_speed *ps) {
  YDOC_TRY(ydoc_check_mapping(c, n, "a published speed", PUBLISHED_SPEED_KEYS));
  ps->loc = ydoc_loc(n);
  ps->speed = ps->gain = NAN;
  YDOC_TRY(get_method(c, n, SPEED_METHODS, &ps->method));
  YDOC_TRY(ydoc_get_number(c, n, "free_mass_kg", &YDOC_POSITIVE, &ps->free_mass));
  YDOC_TRY(ydoc_get_number(c, n, "speed_mm_s", &YDOC_POSITIVE, &ps->speed));
  YDOC_TRY(ydoc_get_number(c, n, "gain_percent", &YDOC_ANY_FINITE, &ps->gain));
  YDOC_TRY(ydoc_get_number(c, n, "faster_than_free_mass_kg", &YDOC_POSITIVE, &ps->faster_than));
  YDOC_TRY(ydoc_get_text(c, n, "note", &ps->note));
  ps->speed *= MM;
  ps->gain /= 100;
  return check_published_speed(c, n, s, ps);
}

/* Reads one published accuracy (percent -> fractions); absent figures stay NAN. */
static cases_status parse_published_accuracy(ydoc *c, const yaml_node_t *n, cases_published_accuracy *pa) {
  static const ydoc_range PERCENT = {0.0, 100.0, 0};
  YDOC_TRY(ydoc_check_mapping(c, n, "a published accuracy", PUBLISHED_ACCURACY_KEYS));
  pa->mean_dx_rel = pa->mean_dx_abs = pa->share_conservative = NAN;
  YDOC_TRY(get_method(c, n, CONVERSION_METHODS, &pa->method));
  YDOC_TRY(ydoc_get_number(c, n, "mean_dx_rel_percent", &YDOC_ANY_FINITE, &pa->mean_dx_rel));
  YDOC_TRY(ydoc_get_number(c, n, "mean_dx_abs_N", &YDOC_ANY_FINITE, &pa->mean_dx_abs));
  YDOC_TRY(ydoc_get_number(c, n, "share_conservative_percent", &PERCENT, &pa->share_conservative));
  YDOC_TRY(ydoc_get_text(c, n, "note", &pa->note));
  pa->mean_dx_rel /= 100;
  pa->share_conservative /= 100;
  return CASES_OK;
}

/* Its speeds need a study of one set-up, whose fixed PFMD gives the gains' base. */
static cases_status study_published_parse(ydoc *c, const yaml_node_t *n, cases_study *s) {
  cases_published *pub = &s->published;
  void *mem;
  pub->tol_speed = pub->tol_gain = pub->tol_share = pub->tol_mean_rel = pub->tol_mean_abs = NAN;
  YDOC_TRY(ydoc_check_mapping(c, n, "published", PUBLISHED_KEYS));
  YDOC_TRY(ydoc_get_text(c, n, "source", &pub->source));
  const yaml_node_t *tol = ydoc_find(c, n, "tolerances"), *seq = ydoc_find(c, n, "speeds");
  if (tol) YDOC_TRY(parse_tolerances(c, tol, pub));
  if (seq) {
    YDOC_TRY(ydoc_need_list(c, seq, "speeds"));
    if (setup_count(s) != 1 || !s->campaigns[0].run_fixed)
      return ydoc_fail(c, seq, "published speeds need a study of one set-up (one robot, payload, device, "
                       "body area) with the fixed PFMD; this one has %zu set-ups", setup_count(s));
    YDOC_TRY(ydoc_alloc_list(c, seq, "speeds", sizeof *pub->speeds, &mem, &pub->speed_count));
    pub->speeds = mem;
    for (size_t i = 0; i < pub->speed_count; i++)
      YDOC_TRY(parse_published_speed(c, ydoc_list_item(c, seq, i), s, &pub->speeds[i]));
  }
  seq = ydoc_find(c, n, "accuracy");
  if (!seq) return CASES_OK;
  YDOC_TRY(ydoc_alloc_list(c, seq, "accuracy", sizeof *pub->accuracy, &mem, &pub->accuracy_count));
  pub->accuracy = mem;
  for (size_t i = 0; i < pub->accuracy_count; i++)
    YDOC_TRY(parse_published_accuracy(c, ydoc_list_item(c, seq, i), &pub->accuracy[i]));
  return CASES_OK;
}

static void study_published_free(cases_published *pub) {
  free(pub->source);
  for (size_t i = 0; pub->speeds && i < pub->speed_count; i++) free(pub->speeds[i].method), free(pub->speeds[i].note);
  free(pub->speeds);
  for (size_t i = 0; pub->accuracy && i < pub->accuracy_count; i++)
    free(pub->accuracy[i].method), free(pub->accuracy[i].note);
  free(pub->accuracy);
  memset(pub, 0, sizeof *pub);
}

/* ------------------------------------------------------------------------------------------------ */
/* Studies                                                                                          */

static const ydoc_key STUDY_KEYS[] = {{"name", 1},      {"description", 0}, {"options", 0}, {"campaigns", 1},
                                      {"published", 0}, {"companions", 0},  {NULL, 0}};
static const ydoc_key OPTION_KEYS[] = {{"dt_s", 0},   {"drive", 0},  {"onset_fraction", 0},
                                        {"trace", 0},  {"output", 0}, {NULL, 0}};
static const ydoc_key CAMPAIGN_KEYS[] = {{"robot", 1},  {"payloads_kg", 1}, {"devices", 1},
                                         {"body_areas", 1}, {"speeds", 1},  {"fixed", 0},
                                         {"free", 0},   {"free_masses_kg", 0}, {"masses", 0},
                                         {NULL, 0}};
static const ydoc_key SPEED_KEYS[] = {{"from_mm_s", 1}, {"to_mm_s", 1}, {"step_mm_s", 1}, {NULL, 0}};
/* In the order of phys_drive_mode. */
static const char *const DRIVE_MODES[] = {"passive", "stop", NULL};
static const char *const TRACE_KINDS[] = {"simulation", "device", NULL};
/* Where a campaign's m_L and m_D come from: the payload table of robots.yaml, or the robot's kinematics. */
static const char *const MASS_SOURCES[] = {"table", "kinematics", NULL};

/* A study being read, the set it refers to, and whether it is read as another study's companion. */
typedef struct {
  cases_study *study;
  const cases_set *set;
  int as_companion; /* 1: it may have no companions (checked before they are read: no recursion) */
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

/* Resolves a campaign's robot name (or alias) in the set, suggesting the nearest on a miss. */
static cases_status resolve_robot(ydoc *c, const yaml_node_t *n, const cases_set *set, const cases_robot **out) {
  char *name = NULL, hint[96];
  YDOC_TRY(ydoc_text(c, n, "robot", &name));
  *out = cases_find_robot(set, name);
  cases_status st = CASES_OK;
  if (!*out) {
    ydoc_suggester s;
    ydoc_suggest_init(&s, name);
    for (size_t i = 0; i < set->robot_count; i++) ydoc_suggest_try(&s, set->robots[i].name);
    st = ydoc_fail(c, n, "unknown robot '%s'%s", name, ydoc_suggestion(&s, hint, sizeof hint));
  }
  free(name);
  return st;
}

/* "3.6, 6.9, 10.2": a robot's payload masses, for messages. */
static const char *payload_list(const cases_robot *r, char *buf, size_t size) {
  buf[0] = '\0';
  for (size_t i = 0; i < r->payload_count; i++) {
    size_t used = strlen(buf);
    snprintf(buf + used, size - used, "%s%g", i ? ", " : "", r->payloads[i].mass);
  }
  return buf;
}

/* Resolves payloads_kg against the campaign's robot (which must be resolved first). */
static cases_status resolve_payloads(ydoc *c, const yaml_node_t *seq, cases_campaign *cp) {
  char buf[160];
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, "payloads_kg", sizeof *cp->payloads, &mem, &cp->payload_count));
  cp->payloads = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "payloads_kg"));
  for (size_t i = 0; i < cp->payload_count; i++) {
    const yaml_node_t *n = ydoc_list_item(c, seq, i);
    double mass = 0;
    YDOC_TRY(ydoc_number(c, n, "payloads_kg", &YDOC_NON_NEGATIVE, &mass));
    cp->payloads[i] = cases_find_payload(cp->robot, mass);
    if (!cp->payloads[i])
      return ydoc_fail(c, n, "robot %s has no payload %g kg (its payloads: %s kg)", cp->robot->name, mass,
                       payload_list(cp->robot, buf, sizeof buf));
    for (size_t j = 0; j < i; j++)
      if (cp->payloads[j] == cp->payloads[i]) return ydoc_fail(c, n, "payload %g kg is listed twice", mass);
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
  for (size_t d = 0; d < cp->device_count; d++)
    for (size_t i = 0; i < cp->free_mass_count; i++)
      if (cp->free_masses[i] <= cp->devices[d]->bumper_mass)
        return ydoc_fail(c, ydoc_list_item(c, masses, i), "free mass %g kg must exceed %s's bumper mass %g kg",
                         cp->free_masses[i], cp->devices[d]->name, cp->devices[d]->bumper_mass);
  return CASES_OK;
}

/* Reads one campaign, resolving everything it names in the set. */
static cases_status parse_campaign(ydoc *c, const yaml_node_t *n, const cases_set *set, cases_campaign *cp) {
  YDOC_TRY(ydoc_check_mapping(c, n, "a campaign", CAMPAIGN_KEYS));
  cp->loc = ydoc_loc(n);
  YDOC_TRY(resolve_robot(c, ydoc_find(c, n, "robot"), set, &cp->robot));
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
  return parse_runs(c, n, cp);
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
/* The study file                                                                                   */

/* Reads a study file: name, options over their defaults, campaigns. */
static cases_status parse_study_file(ydoc *c, void *data) {
  study_data *d = data;
  cases_study *s = d->study;
  yaml_node_t *root = ydoc_root(c), *seq;
  void *mem;
  YDOC_TRY(ydoc_check_mapping(c, root, "the study file", STUDY_KEYS));
  YDOC_TRY(ydoc_get_text(c, root, "name", &s->name));
  YDOC_TRY(ydoc_get_text(c, root, "description", &s->description));
  YDOC_TRY(default_options(c, s));
  const yaml_node_t *options = ydoc_find(c, root, "options");
  if (options) YDOC_TRY(parse_options(c, options, &s->options));
  seq = ydoc_find(c, root, "campaigns");
  YDOC_TRY(ydoc_alloc_list(c, seq, "campaigns", sizeof *s->campaigns, &mem, &s->campaign_count));
  s->campaigns = mem;
  YDOC_TRY(ydoc_need_items(c, seq, "campaigns"));
  for (size_t i = 0; i < s->campaign_count; i++)
    YDOC_TRY(parse_campaign(c, ydoc_list_item(c, seq, i), d->set, &s->campaigns[i]));
  const yaml_node_t *published = ydoc_find(c, root, "published");
  if (published) YDOC_TRY(study_published_parse(c, published, s));
  const yaml_node_t *companions = ydoc_find(c, root, "companions");
  return companions ? parse_companions(c, companions, d) : CASES_OK;
}

static cases_status load_study(const char *path, const cases_set *set, int as_companion, cases_study *study,
                               char *msg, size_t msg_size) {
  memset(study, 0, sizeof *study);
  study_data d = {study, set, as_companion};
  cases_status st = ydoc_parse_file(path, parse_study_file, &d, msg, msg_size);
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
  free((void *)cp->devices);
  free((void *)cp->body_areas);
  free(cp->free_masses);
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
  memset(study, 0, sizeof *study);
}

/* ------------------------------------------------------------------------------------------------ */
/* The cases/ directory                                                                             */

const char *cases_dir(const char *explicit_dir) {
  if (explicit_dir && *explicit_dir) return explicit_dir;
  const char *env = getenv("PFMD_CASES");
  if (env && *env) return env;
  return PFMD_CASES_DIR;
}

/* "dir/name" in a new string, or NULL when out of memory. */
static char *path_join(const char *dir, const char *name) {
  size_t size = strlen(dir) + strlen(name) + 2;
  char *path = malloc(size);
  if (path) snprintf(path, size, "%s/%s", dir, name);
  return path;
}

/* A case file of a cases/ directory: its name, its loader, and what frees its part of a set. */
typedef struct {
  const char *name;
  cases_status (*load)(const char *path, cases_set *set, char *msg, size_t msg_size);
  void (*release)(cases_set *set);
} dir_file;

/* In the order they are loaded: body areas before the materials they are linked to. */
static const dir_file CASE_FILES[] = {
    {"body_areas.yaml", cases_load_body_areas, cases_free_body_areas},
    {"materials.yaml", cases_load_materials, cases_free_materials},
    {"devices.yaml", cases_load_devices, cases_free_devices},
    {"robots.yaml", cases_load_robots, cases_free_robots},
};
#define CASE_FILE_COUNT (sizeof CASE_FILES / sizeof CASE_FILES[0])

/* Loads dir/FILE into set. */
static cases_status load_part(const char *dir, const dir_file *file, cases_set *set, char *msg, size_t size) {
  char *path = path_join(dir, file->name);
  if (!path) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  cases_status st = file->load(path, set, msg, size);
  free(path);
  return st;
}

/* scandir filter: study files end in .yaml or .yml and are not hidden. */
static int is_study_file(const struct dirent *e) {
  size_t n = strlen(e->d_name);
  if (e->d_name[0] == '.') return 0;
  return (n > 5 && strcmp(e->d_name + n - 5, ".yaml") == 0) || (n > 4 && strcmp(e->d_name + n - 4, ".yml") == 0);
}

/* Loads one study file into set->studies[i] and rejects a name an earlier study has. */
static cases_status load_study_at(const char *dir, const char *file, cases_set *set, size_t i, char *msg,
                                  size_t size) {
  char *path = path_join(dir, file);
  if (!path) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  cases_status st = cases_load_study(path, set, &set->studies[i], msg, size);
  for (size_t j = 0; st == CASES_OK && j < i; j++)
    if (strcasecmp(set->studies[j].name, set->studies[i].name) == 0)
      st = err_set(msg, size, CASES_ERR_INVALID, "%s: study name '%s' is already used by %s", path,
                   set->studies[i].name, set->studies[j].path);
  free(path);
  return st;
}

/* Loads dir/studies/ *.yaml in file-name order; a missing studies/ directory means no studies. */
static cases_status load_studies(const char *dir, cases_set *set, char *msg, size_t size) {
  char *studies = path_join(dir, "studies");
  if (!studies) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  struct dirent **names = NULL;
  int n = scandir(studies, &names, is_study_file, alphasort);
  cases_status st = CASES_OK;
  if (n < 0 && errno != ENOENT) st = err_set(msg, size, CASES_ERR_IO, "%s: %s", studies, strerror(errno));
  if (n > 0) {
    set->studies = calloc((size_t)n, sizeof *set->studies);
    if (!set->studies) st = err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
    else set->study_count = (size_t)n;
  }
  for (int i = 0; i < n; i++) {
    if (st == CASES_OK) st = load_study_at(studies, names[i]->d_name, set, (size_t)i, msg, size);
    free(names[i]);
  }
  free(names);
  free(studies);
  return st;
}

/* Loads everything from `dir` into the empty set `s`. */
static cases_status load_all_into(const char *dir, cases_set *s, char *msg, size_t size) {
  struct stat info;
  if (stat(dir, &info) != 0)
    return err_set(msg, size, CASES_ERR_IO, "%s: cannot open the cases directory: %s (pass one or set PFMD_CASES)",
                   dir, strerror(errno));
  if (!S_ISDIR(info.st_mode))
    return err_set(msg, size, CASES_ERR_IO, "%s: not a directory (pass the cases directory or set PFMD_CASES)", dir);
  YDOC_TRY(case_file_set_path(&s->dir, dir, msg, size));
  for (size_t i = 0; i < CASE_FILE_COUNT; i++) YDOC_TRY(load_part(dir, &CASE_FILES[i], s, msg, size));
  YDOC_TRY(cases_link(s, msg, size));
  return load_studies(dir, s, msg, size);
}

cases_status cases_load_all(const char *dir, cases_set *set, char *msg, size_t msg_size) {
  cases_set loaded = {0};
  cases_status st = load_all_into(dir ? dir : cases_dir(NULL), &loaded, msg, msg_size);
  cases_free(set);
  if (st == CASES_OK) *set = loaded;
  else cases_free(&loaded);
  return st;
}

void cases_free(cases_set *set) {
  if (!set) return;
  free(set->dir);
  for (size_t i = 0; i < CASE_FILE_COUNT; i++) CASE_FILES[i].release(set);
  for (size_t i = 0; set->studies && i < set->study_count; i++) cases_study_free(&set->studies[i]);
  free(set->studies);
  memset(set, 0, sizeof *set);
}

const cases_study *cases_find_study(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->study_count; i++)
    if (strcasecmp(set->studies[i].name, name) == 0) return &set->studies[i];
  return NULL;
}
