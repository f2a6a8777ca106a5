/* vision/figure.c: the figure model of vision/figure.h: statuses and their messages, owned copies of
 * the caller's data, and freeing them. No drawing here (draw.h) and no public calls but the status text. */
#include "vision/figure.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *vis_status_text(vis_status status) {
  switch (status) {
    case VIS_OK: return "ok";
    case VIS_ERR_INVALID: return "invalid argument";
    case VIS_ERR_NO_DATA: return "no data";
    case VIS_ERR_LOG_DOMAIN: return "not positive on a log axis";
    case VIS_ERR_NOMEM: return "out of memory";
    case VIS_ERR_BACKEND: return "drawing failed";
  }
  return "unknown status";
}

vis_status vis_fail(vis_figure *fig, vis_status status, const char *fmt, ...) {
  if (fig) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(fig->message, sizeof fig->message, fmt, ap);
    va_end(ap);
  }
  return status;
}

vis_status vis_succeed(vis_figure *fig) {
  if (fig) fig->message[0] = '\0';
  return VIS_OK;
}

int vis_within(double v, double lo, double hi) { return isfinite(v) && v >= lo && v <= hi; }

char *vis_copy_text(const char *s, int *failed) {
  if (!s || !s[0]) return NULL;
  size_t n = strlen(s);
  if (n > 4000) n = 4000;
  char *p = malloc(n + 1);
  if (!p) {
    *failed = 1;
    return NULL;
  }
  memcpy(p, s, n);
  p[n] = '\0';
  return p;
}

double *vis_copy_doubles(const double *a, size_t n, int *failed) {
  if (!a || !n) return NULL;
  double *p = malloc(n * sizeof *p);
  if (!p) {
    *failed = 1;
    return NULL;
  }
  memcpy(p, a, n * sizeof *p);
  return p;
}

void vis_series_free(vis_series *s) {
  free(s->label);
  free(s->x);
  free(s->y);
  free(s->low);
  free(s->high);
  free(s->edges);
  free(s->counts);
  free(s->gx);
  free(s->gy);
  free(s->z);
  if (s->levels)
    for (size_t k = 0; k < s->level_count; k++) vis_contour_set_free(&s->levels[k]);
  free(s->levels);
  free(s->text);
}

void vis_axes_free(vis_axes *ax) {
  if (!ax) return;
  for (size_t k = 0; k < ax->series_count; k++) vis_series_free(&ax->series[k]);
  free(ax->series);
  free(ax->title);
  free(ax->label[0]);
  free(ax->label[1]);
  free(ax->given_ticks[0]);
  free(ax->given_ticks[1]);
  free(ax);
}
