/* explorer/study/layout.c: the output folder's layout (explorer/study/layout.h). */
#include "explorer/study/layout.h"

#include <stdio.h>

static const char *const FILE_NAMES[] = {"results.sqlite", "results.csv", "permissible_speeds.csv", "summary.json",
                                         "report.html", "results.lock", "uncertainty.csv",
                                         "sobol.csv", "p_conservative_map.csv"};

/* Writes "a/b" into out; 0, or -1 when it does not fit. */
static int join(const char *a, const char *b, char *out, size_t size) {
  int n = snprintf(out, size, "%s/%s", a, b);
  return n >= 0 && (size_t)n < size ? 0 : -1;
}

const char *layout_file_name(layout_file file) {
  return (unsigned)file < sizeof FILE_NAMES / sizeof FILE_NAMES[0] ? FILE_NAMES[file] : "?";
}

int layout_path(const char *dir, layout_file file, char *out, size_t size) {
  return join(dir, layout_file_name(file), out, size);
}

int layout_chart_path(const char *dir, const char *name, char *out, size_t size) {
  int n = snprintf(out, size, "%s/charts/%s", dir, name);
  return n >= 0 && (size_t)n < size ? 0 : -1;
}

int layout_companion_dir(const char *dir, const cases_study *companion, char *out, size_t size) {
  return join(dir, companion->name, out, size);
}
