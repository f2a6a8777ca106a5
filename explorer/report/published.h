/* explorer/report/published.h: a study's stored results against the published figures it reproduces
 * (study `published:`, cases.h) - report.html's "seed vs pfmd-explorer" table and summary.json.
 *
 * Speeds are compared relatively (reproduced / published - 1); gains, mean relative errors and shares
 * in points (reproduced - published); mean absolute errors in N. A row is judged against the study's
 * tolerance of its kind; without a tolerance or a result it is not judged. */
#ifndef EXPLORER_PUBLISHED_H
#define EXPLORER_PUBLISHED_H

#include <stddef.h>

#include "explorer/study/cases.h"
#include "explorer/store/store.h"

/* What a row compares. */
typedef enum {
  PUBLISHED_SPEED,    /* a permissible speed [m/s] */
  PUBLISHED_GAIN,     /* a permissible speed over the fixed PFMD's, minus 1 [-] */
  PUBLISHED_FASTER,   /* the claim: faster with free_mass than with other_mass (published 1 = true) */
  PUBLISHED_MEAN_REL, /* mean Δx_rel of a conversion method [-] */
  PUBLISHED_MEAN_ABS, /* mean Δx_abs of a conversion method [N] */
  PUBLISHED_SHARE     /* share of conservative conversions [-] */
} published_kind;

/* Verdict of a row. */
typedef enum { PUBLISHED_NOT_JUDGED = -1, PUBLISHED_OUTSIDE = 0, PUBLISHED_WITHIN = 1 } published_verdict;

/* One published figure against its reproduction. */
typedef struct {
  const cases_study *study; /* whose figure it is */
  published_kind kind;
  const char *method;       /* the store's method name; points into the study */
  const char *note;         /* the study's remark on the figure (points into it), or NULL */
  double free_mass;         /* [kg] 0: the fixed PFMD, or a figure over every free scenario */
  double other_mass;        /* [kg] PUBLISHED_FASTER: the free mass compared with; else 0 */
  double published;         /* the published figure (unit of the kind; 1 for a claim) */
  double reproduced;        /* the same from the store (for a claim 1 or 0); NAN: no result */
  double speed;             /* [m/s] gains and claims: this method's speed; NAN otherwise */
  double base_speed;        /* [m/s] gains: the fixed PFMD's speed; claims: other_mass's; NAN otherwise */
  double deviation;         /* see the file comment; NAN without a result or for a claim */
  double tolerance;         /* of the deviation; NAN: not judged */
  published_verdict verdict;
} published_row;

/* Compares the results in `db` (NULL: none stored) with study->published into *rows (malloc'd, caller
 * frees; NULL when there are none) and *count. Returns 0, or -1 with one line in msg (store or memory). */
int published_compare(const cases_study *study, store *db, published_row **rows, size_t *count, char *msg,
                      size_t msg_size);

/* published_compare for the study (results in db) and then each of its companions (results in
 * dir/NAME/results.sqlite, none when that cannot be opened), in one list. */
int published_compare_all(const cases_study *study, store *db, const char *dir, published_row **rows,
                          size_t *count, char *msg, size_t msg_size);

/* The results store of `companion` beside its study's results in dir (layout_companion_dir), opened for
 * reading; NULL when it cannot be opened (not run yet). */
store *published_companion_store(const char *dir, const cases_study *companion);

/* A short name of the row's figure: "fixed PFMD speed", "gain, free 18 kg", ... (for tables). */
void published_row_label(const published_row *row, char *out, size_t size);

/* The unit of the row's published and reproduced values as tables show them ("mm/s", "%", "N", ""). */
const char *published_row_unit(const published_row *row);

/* The value v of the row's kind in its table unit (m/s -> mm/s, fractions -> percent). */
double published_row_display(const published_row *row, double v);

#endif
