/* explorer/store/method.h: the five methods of finding a permissible speed (design.md §4), one table.
 *
 * Each method has its name (in files, the store and cases/), how the texts of a sweep call it, its
 * colour in every chart, and whether it converts the fixed PFMD's peak. The enum store_method and
 * store_method_name / store_method_from_name are in store.h; this is the rest of what a method is.
 * Everything returned is static and never NULL for a known method.
 */
#ifndef EXPLORER_STORE_METHOD_H
#define EXPLORER_STORE_METHOD_H

#include <stdbool.h>
#include <stdint.h>

#include "explorer/store/store.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One method. */
typedef struct {
  const char *name;        /* "converted_triangle": in files, the store and cases/ (store_method_name) */
  const char *text;        /* "converted (p_app)": plain text (the labels of published figures)          */
  const char *html_title;  /* "converted (p<sub>app</sub>)": report.html's table heads                  */
  const char *chart_label; /* "conv. p_{app}": in charts, in vision/'s markup                            */
  uint32_t color;          /* 0xRRGGBB, a vis_color: vision/chart.h's VIS_COLOR_* of the method          */
  bool conversion;         /* true for the methods that convert the fixed PFMD's peak                    */
} store_method_info;

/* The table's row of `method`, NULL for an unknown method. */
const store_method_info *store_method_info_of(store_method method);

/* The names of every method in store_method order, then NULL. */
const char *const *store_method_names(void);

/* The names of the conversion methods (`conversion` true) in store_method order, then NULL. */
const char *const *store_method_conversion_names(void);

#ifdef __cplusplus
}
#endif

#endif
