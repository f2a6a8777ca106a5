/* vision/contour.h: contour lines of a gridded field by marching squares, joined into polylines.
 * Internal to vision/ (used by series.c for vis_contour, by figure.c to free the lines, and by
 * tests/vision); plain C.
 *
 * The field is z[j * nx + i] = f(x[i], y[j]) on strictly increasing x (nx >= 2) and y (ny >= 2). Inside
 * each grid cell the crossing points are interpolated linearly along the cell edges; a saddle cell is
 * resolved by the mean of its four corners. Cells with a non-finite corner are left out (the line stops).
 */
#ifndef VIS_CONTOUR_H
#define VIS_CONTOUR_H

#include <stddef.h>

#include "vision/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One contour polyline in data coordinates: point k is (xy[2k], xy[2k+1]). */
typedef struct {
  double *xy;
  size_t count;  /* points */
  int closed;    /* 1: the last point joins the first (not repeated) */
} vis_contour_line;

/* All polylines of one level. */
typedef struct {
  double level;
  vis_contour_line *lines;
  size_t count;
} vis_contour_set;

/* Checks a grid: x, y finite and strictly increasing, nx, ny >= 2, z not NULL; 1 when usable. Writes why
 * not into msg (may be NULL). */
int vis_grid_check(const double *x, size_t nx, const double *y, size_t ny, const double *z, char *msg,
                   size_t msg_size);

/* Computes the contour of `level` into *out (which the caller frees with vis_contour_set_free). A level
 * that the field never crosses gives count 0 and VIS_OK. Returns VIS_OK, VIS_ERR_INVALID or VIS_ERR_NOMEM. */
vis_status vis_contour_compute(const double *x, size_t nx, const double *y, size_t ny, const double *z,
                               double level, vis_contour_set *out);

/* Frees the polylines of *set (set may be NULL) and zeroes it. */
void vis_contour_set_free(vis_contour_set *set);

#ifdef __cplusplus
}
#endif

#endif
