/* explorer/store/method.c: the table of the permissible-speed methods (method.h). */
#include "explorer/store/method.h"

#include <stddef.h>
#include <string.h>

/* Only for the colour constants (macros): the store links nothing of vision/. The one palette of the
 * charts stays in vision/chart.h. */
#include "vision/chart.h"

/* The table, one ROW per method in store_method order: id (STORE_METHOD_<id>), name, plain text, HTML
 * title, chart label, colour, and CONVERSION or DIRECT. The arrays below are views of it, so a method is
 * written down once. The free PFMD's plain text has no "(simulated)": published figures name the
 * method, the report's table heads say where its numbers come from. */
#define METHOD_TABLE(ROW)                                                                                  \
  ROW(FIXED, "fixed", "fixed PFMD", "fixed PFMD", "fixed", VIS_COLOR_FIXED, DIRECT)                        \
  ROW(FREE, "free", "free PFMD", "free PFMD (simulated)", "free", VIS_COLOR_FREE, DIRECT)                  \
  ROW(CONVERTED, "converted", "converted (p)", "converted (p)", "conv. p", VIS_COLOR_CONVERTED, CONVERSION) \
  ROW(CONVERTED_TRIANGLE, "converted_triangle", "converted (p_app)", "converted (p<sub>app</sub>)",         \
      "conv. p_{app}", VIS_COLOR_CONVERTED_TRIANGLE, CONVERSION)                                          \
  ROW(ISO_ANNEX_A, "iso_annex_a", "ISO/TS 15066 Annex A", "ISO/TS 15066 Annex A", "ISO Annex A",           \
      VIS_COLOR_ISO, DIRECT)

#define IS_CONVERSION_CONVERSION true
#define IS_CONVERSION_DIRECT false
#define INFO_ROW(id, name, text, html, label, color, kind) \
  [STORE_METHOD_##id] = {name, text, html, label, color, IS_CONVERSION_##kind},
static const store_method_info METHODS[STORE_METHOD_COUNT] = {METHOD_TABLE(INFO_ROW)};

#define NAME_ROW(id, name, text, html, label, color, kind) [STORE_METHOD_##id] = name,
static const char *const NAMES[STORE_METHOD_COUNT + 1] = {METHOD_TABLE(NAME_ROW)[STORE_METHOD_COUNT] = NULL};

#define IF_CONVERSION_CONVERSION(name) name,
#define IF_CONVERSION_DIRECT(name)
#define CONVERSION_NAME_ROW(id, name, text, html, label, color, kind) IF_CONVERSION_##kind(name)
static const char *const CONVERSION_NAMES[] = {METHOD_TABLE(CONVERSION_NAME_ROW) NULL};

const store_method_info *store_method_info_of(store_method method) {
  return (unsigned)method < STORE_METHOD_COUNT ? &METHODS[method] : NULL;
}

const char *const *store_method_names(void) { return NAMES; }

const char *const *store_method_conversion_names(void) { return CONVERSION_NAMES; }

const char *store_method_name(store_method method) {
  return (unsigned)method < STORE_METHOD_COUNT ? NAMES[method] : NULL;
}

bool store_method_from_name(const char *name, store_method *method) {
  for (unsigned i = 0; name && i < STORE_METHOD_COUNT; i++)
    if (strcmp(name, NAMES[i]) == 0) {
      if (method) *method = (store_method)i;
      return true;
    }
  return false;
}
