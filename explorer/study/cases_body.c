/* explorer/study/cases_body.c: body_areas.yaml (ISO/TS 15066 Tables A.2 and A.3 with the PFMD set-up of
 * each body area) and materials.yaml (the pads), and the link between them. */
#include "explorer/study/cases_body.h"

#include <math.h>
#include <stdlib.h>
#include <strings.h>

#include "explorer/study/case_file.h"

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

void cases_free_body_areas(cases_set *set) {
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
static const ydoc_key MATERIAL_KEYS[] = {{"name", 1},           {"shore_A", 1},         {"shore_tolerance_A", 1},
                                         {"pad_law", 1},        {"illustrative", 1},    {"stiffness_N_per_mm", 0},
                                         {"damping_N_s_per_m", 0}, {"force_at_1mm_N", 0}, {"exponent", 0},
                                         {"damping_s_per_m", 0}, {"compression_mm", 0}, {"force_N", 0},
                                         {"loss_factor", 0},    {"loss_frequency_Hz", 0}, {NULL, 0}};

/* Pad laws a file may name, in the order of phys_pad_law, and the keys each takes (the others are refused). */
static const char *const PAD_LAWS[] = {"kelvin-voigt", "hunt-crossley", "tabulated", NULL};
static const char *const LAW_KEYS[3][5] = {
    {"stiffness_N_per_mm", "damping_N_s_per_m", NULL},
    {"force_at_1mm_N", "exponent", "damping_s_per_m", NULL},
    {"compression_mm", "force_N", "loss_factor", "loss_frequency_Hz", NULL}};

/* Refuses a key of another law, and asks for each key of the material's own. */
static cases_status check_law_keys(ydoc *c, const yaml_node_t *n, int law) {
  for (int other = 0; other < 3; other++)
    for (int k = 0; LAW_KEYS[other][k]; k++) {
      const yaml_node_t *key = ydoc_find(c, n, LAW_KEYS[other][k]);
      if (other != law && key)
        return ydoc_fail(c, key, "'%s' belongs to pad_law %s, not %s", LAW_KEYS[other][k], PAD_LAWS[other],
                         PAD_LAWS[law]);
      if (other == law && !key)
        return ydoc_fail(c, n, "pad_law %s needs '%s'", PAD_LAWS[law], LAW_KEYS[law][k]);
    }
  return CASES_OK;
}

/* Reads the tabulated curve: as many compressions as forces, from 0 mm and 0 N, both increasing. */
static cases_status parse_pad_table(ydoc *c, const yaml_node_t *n, cases_material *m) {
  static const ydoc_range LOSS = {0.0, 10.0, 0};
  double *x = NULL, *f = NULL;
  size_t nx = 0, nf = 0;
  cases_status st = ydoc_get_number_list(c, n, "compression_mm", &YDOC_NON_NEGATIVE, &x, &nx);
  if (st == CASES_OK) st = ydoc_get_number_list(c, n, "force_N", &YDOC_NON_NEGATIVE, &f, &nf);
  const yaml_node_t *fx = ydoc_find(c, n, "compression_mm"), *ff = ydoc_find(c, n, "force_N");
  if (st == CASES_OK && (nx != nf || nx < 2 || nx > PHYS_PAD_TABLE_MAX))
    st = ydoc_fail(c, ff, "'force_N' needs one force per compression, 2 to %d points (got %zu forces, %zu "
                   "compressions)", PHYS_PAD_TABLE_MAX, nf, nx);
  if (st == CASES_OK && (x[0] != 0 || f[0] != 0))
    st = ydoc_fail(c, fx, "the curve starts at 0 mm and 0 N (got %g mm, %g N)", x[0], f[0]);
  for (size_t i = 1; st == CASES_OK && i < nx; i++) {
    if (!(x[i] > x[i - 1]))
      st = ydoc_fail(c, ydoc_list_item(c, fx, i), "compressions must increase (%g mm after %g mm)", x[i], x[i - 1]);
    else if (!(f[i] > f[i - 1]))
      st = ydoc_fail(c, ydoc_list_item(c, ff, i), "forces must increase with compression (%g N after %g N): a pad "
                     "stiffens or stays linear, it does not give way", f[i], f[i - 1]);
  }
  for (size_t i = 0; st == CASES_OK && i < nx; i++)
    m->table_compression[i] = x[i] * MM, m->table_force[i] = f[i];
  m->table_count = (int)nx;
  free(x);
  free(f);
  if (st == CASES_OK) st = ydoc_get_number(c, n, "loss_factor", &LOSS, &m->loss_factor);
  if (st == CASES_OK) st = ydoc_get_number(c, n, "loss_frequency_Hz", &YDOC_POSITIVE, &m->loss_frequency);
  return st;
}

/* Reads the law's own keys into SI: c_D and d_D (Kelvin-Voigt), c, n, alpha (Hunt-Crossley), the curve. */
static cases_status parse_pad_law(ydoc *c, const yaml_node_t *n, cases_material *m) {
  static const ydoc_range EXPONENT = {1.0, 3.0, 0};
  if (m->pad_law == PHYS_PAD_TABULATED) return parse_pad_table(c, n, m);
  if (m->pad_law == PHYS_PAD_KELVIN_VOIGT) {
    YDOC_TRY(ydoc_get_number(c, n, "stiffness_N_per_mm", &YDOC_POSITIVE, &m->stiffness));
    YDOC_TRY(ydoc_get_number(c, n, "damping_N_s_per_m", &YDOC_NON_NEGATIVE, &m->damping));
    m->stiffness *= N_PER_MM;
    return CASES_OK;
  }
  double force_at_1mm = 0, alpha = 0; /* F = c (d / 1 mm)^n (1 + alpha d') */
  YDOC_TRY(ydoc_get_number(c, n, "force_at_1mm_N", &YDOC_POSITIVE, &force_at_1mm));
  YDOC_TRY(ydoc_get_number(c, n, "exponent", &EXPONENT, &m->exponent));
  YDOC_TRY(ydoc_get_number(c, n, "damping_s_per_m", &YDOC_NON_NEGATIVE, &alpha));
  m->stiffness = force_at_1mm / pow(MM, m->exponent);
  m->damping = alpha * m->stiffness;
  return CASES_OK;
}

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
  YDOC_TRY(check_law_keys(c, n, law));
  m->pad_law = (phys_pad_law)law;
  YDOC_TRY(parse_pad_law(c, n, m));
  YDOC_TRY(ydoc_get_bool(c, n, "illustrative", &m->illustrative));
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

void cases_free_materials(cases_set *set) {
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

void cases_material_apply(const cases_material *mat, phys_model *m) {
  m->pad_law = mat->pad_law;
  if (mat->pad_law == PHYS_PAD_TABULATED) {
    m->pad_table_count = mat->table_count;
    for (int i = 0; i < mat->table_count; i++)
      m->pad_table_compression[i] = mat->table_compression[i], m->pad_table_force[i] = mat->table_force[i];
    m->pad_loss_factor = mat->loss_factor;
    m->pad_loss_frequency = mat->loss_frequency;
    return;
  }
  m->pad_stiffness = mat->stiffness;
  m->pad_damping = mat->damping;
  if (mat->pad_law == PHYS_PAD_HUNT_CROSSLEY) m->pad_exponent = mat->exponent;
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
