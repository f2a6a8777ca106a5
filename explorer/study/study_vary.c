/* explorer/study/study_vary.c: a study's `vary:` - model parameters as grid dimensions (study_vary.h). */
#include "explorer/study/study_vary.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/cli/units.h"
#include "explorer/study/model_params.h"

/* The names a `vary:` mapping may hold, in the table's order, as a key table for ydoc_check_mapping. */
typedef struct {
  char names[MOPT_COUNT][48];
  int ids[MOPT_COUNT];
  ydoc_key keys[MOPT_COUNT + 1];
  size_t count;
} vary_names;

static void list_names(vary_names *v) {
  v->count = 0;
  for (int id = 0; id < MOPT_COUNT; id++) {
    char name[48];
    mopt_study_name((mopt_id)id, name, sizeof name);
    if (mopt_study_find(name) != id) continue;
    snprintf(v->names[v->count], sizeof v->names[0], "%s", name);
    v->ids[v->count] = id;
    v->keys[v->count] = (ydoc_key){v->names[v->count], 0};
    v->count++;
  }
  v->keys[v->count] = (ydoc_key){NULL, 0};
}

/* Reads one value (a number in the option's bare unit, or a number with a unit) of parameter id. */
static cases_status read_value(ydoc *c, const units_system *sys, const yaml_node_t *n, const char *name, int id,
                               double *out) {
  char buf[80], why[256];
  if (n->type != YAML_SCALAR_NODE)
    return ydoc_fail(c, n, "vary: %s: expected a value such as '%s', not %s", name,
                     mopt_options[id].bare_unit[0] == '1' ? "1.5" : "900 N/mm", ydoc_shape(n, buf, sizeof buf));
  if (mopt_study_read(sys, (mopt_id)id, ydoc_scalar(n), 0, out, why, sizeof why) != 0)
    return ydoc_fail(c, n, "vary: %s: %s", name, why);
  return CASES_OK;
}

/* Reads the list (or single value) of parameter id into *v. */
static cases_status read_values(ydoc *c, const units_system *sys, const yaml_node_t *n, const char *name, int id,
                                cases_vary *v) {
  int list = n->type == YAML_SEQUENCE_NODE;
  size_t count = list ? ydoc_list_length(n) : 1;
  if (count == 0) return ydoc_fail(c, n, "vary: %s: give at least one value", name);
  v->parameter = id;
  v->loc = ydoc_loc(n);
  if (units_convert(sys, 1.0, mopt_options[id].si_unit, mopt_options[id].bare_unit, &v->shown_per_si, NULL, 0) != UNITS_OK)
    v->shown_per_si = 1; /* shown in SI, as stored */
  v->values = calloc(count, sizeof *v->values);
  if (!v->values) return ydoc_no_memory(c);
  v->count = count;
  for (size_t i = 0; i < count; i++) {
    const yaml_node_t *item = list ? ydoc_list_item(c, n, i) : n;
    YDOC_TRY(read_value(c, sys, item, name, id, &v->values[i]));
    for (size_t j = 0; j < i; j++)
      if (v->values[j] == v->values[i]) return ydoc_fail(c, item, "vary: %s: %s is listed twice", name, ydoc_scalar(item));
  }
  return CASES_OK;
}

cases_status study_vary_parse(ydoc *c, const yaml_node_t *map, cases_vary *vary, size_t *count) {
  vary_names names;
  list_names(&names);
  *count = 0;
  YDOC_TRY(ydoc_check_mapping(c, map, "vary", names.keys));
  char why[256];
  units_system *sys = units_create(why, sizeof why);
  if (!sys) return ydoc_fail(c, map, "vary: cannot read units: %s", why);
  cases_status st = CASES_OK;
  for (size_t i = 0; st == CASES_OK && i < names.count; i++) {
    const yaml_node_t *n = ydoc_find(c, map, names.names[i]);
    if (!n) continue;
    if (*count == CASES_MAX_VARY) {
      st = ydoc_fail(c, n, "vary: at most %d parameters", CASES_MAX_VARY);
      break;
    }
    st = read_values(c, sys, n, names.names[i], names.ids[i], &vary[(*count)++]);
  }
  units_free(sys);
  return st;
}

void study_vary_free(cases_vary *vary, size_t count) {
  for (size_t i = 0; i < count; i++) {
    free(vary[i].values);
    vary[i].values = NULL;
  }
}

/* ---- what a parameter needs --------------------------------------------------------------------- */

const char *study_vary_misfit(int id, const cases_campaign *cp, const cases_study_options *o, char *why, size_t size) {
  int stop = id == MOPT_CONTROLLER_CYCLE || id == MOPT_DRIVE_FORCE_LIMIT || id == MOPT_REACTION_TIME ||
             id == MOPT_BRAKE_DECELERATION || id == MOPT_FORCE_THRESHOLD;
  if (stop && o->drive != PHYS_DRIVE_STOP)
    return snprintf(why, size, "the study's drive is passive (options: drive: stop uses it)"), why;
  if (id == MOPT_GUIDE_FRICTION || id == MOPT_GUIDE_STATIC_FRICTION || id == MOPT_FRONT_MASS ||
      id == MOPT_COUPLING_STIFFNESS || id == MOPT_COUPLING_DAMPING) {
    size_t masses = 0;
    for (size_t d = 0; d < cp->device_count; d++) masses += cp->run_free ? cp->devices[d]->free_mass_count : 0;
    if (!cp->run_free || (masses == 0 && cp->free_mass_count == 0))
      return snprintf(why, size, "the campaign runs only a fixed PFMD, which has no guide nor carrier"), why;
  }
  for (size_t d = 0; d < cp->device_count; d++) {
    const cases_device *dev = cp->devices[d];
    int coupling = id == MOPT_FRONT_MASS || id == MOPT_COUPLING_STIFFNESS || id == MOPT_COUPLING_DAMPING;
    int mount = id == MOPT_MOUNT_MASS || id == MOPT_MOUNT_STIFFNESS || id == MOPT_MOUNT_DAMPING;
    if ((coupling && !(dev->front_mass > 0)) || (mount && !(dev->mount_mass > 0)))
      return snprintf(why, size, "device %s has no %s in devices.yaml", dev->name, coupling ? "front" : "mount"), why;
  }
  for (size_t a = 0; a < cp->body_area_count; a++) {
    const cases_material *m = cp->pad ? cp->pad : cp->body_areas[a]->pfmd_material;
    if (!m) continue;
    int pad = id == MOPT_PAD_STIFFNESS || id == MOPT_PAD_DAMPING;
    if ((pad && m->pad_law != PHYS_PAD_KELVIN_VOIGT) ||
        (id == MOPT_PAD_EXPONENT && m->pad_law != PHYS_PAD_HUNT_CROSSLEY))
      return snprintf(why, size, "body area %d's pad %s is %s", cp->body_areas[a]->id, m->name,
                      m->pad_law == PHYS_PAD_KELVIN_VOIGT ? "Kelvin-Voigt (it has no exponent)"
                      : m->pad_law == PHYS_PAD_HUNT_CROSSLEY
                          ? "Hunt-Crossley (its coefficients are not in N/m; vary a Kelvin-Voigt pad)"
                          : "a tabulated curve (its points, not a stiffness, give its force)"),
             why;
  }
  return NULL;
}

/* Copies v into *out (its own values). */
static cases_status copy_vary(ydoc *c, const cases_vary *v, cases_vary *out) {
  *out = *v;
  out->values = malloc(v->count * sizeof *v->values);
  if (!out->values) return ydoc_no_memory(c);
  memcpy(out->values, v->values, v->count * sizeof *v->values);
  return CASES_OK;
}

cases_status study_vary_resolve(ydoc *c, const yaml_node_t *node, const cases_vary *study, size_t study_count,
                                const cases_study_options *options, cases_campaign *cp) {
  cases_vary own[CASES_MAX_VARY];
  size_t own_count = cp->vary_count, n = 0;
  memcpy(own, cp->vary, sizeof own);
  cp->vary_count = 0;
  cases_status st = CASES_OK;
  for (int id = 0; st == CASES_OK && id < MOPT_COUNT; id++) { /* the table's order */
    const cases_vary *pick = NULL;
    for (size_t i = 0; i < own_count; i++) pick = own[i].parameter == id ? &own[i] : pick;
    for (size_t i = 0; !pick && i < study_count; i++) pick = study[i].parameter == id ? &study[i] : NULL;
    if (!pick) continue;
    if (n == CASES_MAX_VARY) st = ydoc_fail(c, node, "vary: at most %d parameters per campaign", CASES_MAX_VARY);
    else st = copy_vary(c, pick, &cp->vary[n]);
    if (st == CASES_OK) cp->vary_count = ++n;
    char why[256], name[48];
    const char *bad = st == CASES_OK ? study_vary_misfit(id, cp, options, why, sizeof why) : NULL;
    mopt_study_name((mopt_id)id, name, sizeof name);
    if (bad) st = ydoc_fail_at(c->msg, c->msg_size, c->path, pick->loc, "vary: %s makes no sense here: %s", name, bad);
  }
  study_vary_free(own, own_count);
  return st;
}

size_t study_vary_points(const cases_campaign *cp) {
  size_t n = 1;
  for (size_t i = 0; i < cp->vary_count; i++) n *= cp->vary[i].count;
  return n;
}

void study_vary_point(const cases_campaign *cp, size_t k, cases_combination *comb) {
  comb->override_count = cp->vary_count;
  for (size_t i = cp->vary_count; i-- > 0;) {
    const cases_vary *v = &cp->vary[i];
    comb->overrides[i] = (cases_override){v->parameter, v->values[k % v->count]};
    k /= v->count;
  }
}
