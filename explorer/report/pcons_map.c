/* explorer/report/pcons_map.c: P(conservative) over speed x free mass from an uncertainty study's samples
 * (pcons_map.h). */
#include "explorer/report/pcons_map.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "explorer/report/uncertainty_report.h"
#include "explorer/store/method.h"
#include "explorer/study/layout.h"

/* Adds the conversions of the samples' combinations index[0..n) of free mass j of s to its counts. */
static void count_mass(const sweep_plan *p, pcmap_setup *s, size_t j, const size_t *index, size_t n) {
  const size_t first = p->first_point[s->free_comb[j]];
  for (size_t k = 0; k < n; k++) {
    size_t c = index[k];
    if (c == SWEEP_NONE) continue;
    for (size_t i = 0; i < s->speeds && i < p->point_count[c]; i++) {
      size_t pt = p->first_point[c] + i;
      store_conversion_row r;
      if (p->points[pt].speed != p->points[first + i].speed || sweep_plan_conversion(p, pt, &r) != 0) continue;
      const int known[2] = {store_conversion_conservative(r.dx_rel, r.dx_abs_N),
                            store_conversion_conservative(r.dx_rel_triangle, r.dx_abs_triangle_N)};
      for (int m = 0; m < 2; m++)
        if (known[m] >= 0) {
          s->compared[m][j * s->speeds + i]++;
          s->conservative[m][j * s->speeds + i] += (size_t)known[m];
        }
    }
  }
}

/* The set-up of sample-1 fixed combination f: its grid and counts (index: room for n). Returns 0, 1 when
 * it has no free mass (no map), or -1 out of memory. */
static int add_setup(const sweep_plan *p, size_t f, size_t n, size_t *index, pcmap_setup *s) {
  memset(s, 0, sizeof *s);
  s->fixed = f;
  s->masses = sweep_plan_free_of(p, f, s->free_comb);
  if (s->masses == 0) return 1;
  s->speeds = p->point_count[s->free_comb[0]];
  size_t cells = s->masses * s->speeds;
  s->speed_mm_s = malloc((s->speeds + 1) * sizeof *s->speed_mm_s);
  size_t *counts = calloc(4 * cells + 1, sizeof *counts);
  if (!s->speed_mm_s || !counts) return free(s->speed_mm_s), free(counts), -1;
  for (int m = 0; m < 2; m++) s->compared[m] = counts + 2 * m * cells, s->conservative[m] = counts + (2 * m + 1) * cells;
  for (size_t i = 0; i < s->speeds; i++) s->speed_mm_s[i] = p->points[p->first_point[s->free_comb[0]] + i].speed * 1e3;
  for (size_t j = 0; j < s->masses; j++) {
    uncrep_group_index(p, s->free_comb[j], n, index);
    count_mass(p, s, j, index, n);
  }
  return 0;
}

static void free_setup(pcmap_setup *s) {
  free(s->speed_mm_s);
  free(s->compared[0]); /* one block: compared[0] is its start */
}

int pcmap_compute(const sweep_plan *p, pcmap_table *t, char *msg, size_t size) {
  memset(t, 0, sizeof *t);
  size_t fixed = 0;
  for (size_t c = 0; c < p->comb_count; c++)
    if (p->combs[c].sample == 1 && p->combs[c].free_mass == 0) {
      fixed++;
      t->samples = p->combs[c].campaign->uncertainty->samples;
    }
  if (fixed == 0) return 0;
  t->setups = calloc(fixed, sizeof *t->setups);
  size_t *index = malloc(t->samples * sizeof *index);
  int rc = t->setups && index ? 0 : -1;
  for (size_t c = 0; rc == 0 && c < p->comb_count; c++) {
    if (p->combs[c].sample != 1 || p->combs[c].free_mass != 0) continue;
    rc = add_setup(p, c, t->samples, index, &t->setups[t->count]);
    if (rc == 0) t->count++;
    if (rc == 1) rc = 0; /* a fixed PFMD alone: nothing converted */
  }
  free(index);
  if (rc != 0) { /* a set-up that failed freed its own part */
    pcmap_free(t);
    return err_set(msg, size, -1, "out of memory mapping P(conservative)");
  }
  return 0;
}

void pcmap_free(pcmap_table *t) {
  if (!t) return;
  for (size_t k = 0; k < t->count; k++) free_setup(&t->setups[k]);
  free(t->setups);
  memset(t, 0, sizeof *t);
}

double pcmap_share(const pcmap_setup *s, int conversion, size_t mass, size_t speed) {
  size_t cell = mass * s->speeds + speed, n = s->compared[conversion][cell];
  return n ? (double)s->conservative[conversion][cell] / (double)n : NAN;
}

const pcmap_setup *pcmap_find(const pcmap_table *t, size_t fixed) {
  for (size_t k = 0; t && k < t->count; k++)
    if (t->setups[k].fixed == fixed) return &t->setups[k];
  return NULL;
}

static int write_csv(FILE *f, const sweep_plan *p, const void *table) {
  const pcmap_table *t = table;
  static const store_method METHODS[2] = {STORE_METHOD_CONVERTED, STORE_METHOD_CONVERTED_TRIANGLE};
  uncrep_setup_header(f, p);
  fputs(",speed_mm_s,method,samples_compared,samples_force_conservative,p_force_conservative\n", f);
  for (size_t k = 0; k < t->count; k++) {
    const pcmap_setup *s = &t->setups[k];
    for (size_t j = 0; j < s->masses; j++)
      for (size_t i = 0; i < s->speeds; i++)
        for (int m = 0; m < 2; m++) {
          uncrep_setup_cells(f, p, &p->combs[s->free_comb[j]]);
          fputc(',', f);
          uncrep_cell(f, s->speed_mm_s[i]);
          size_t cell = j * s->speeds + i;
          fprintf(f, ",%s,%zu,%zu,", store_method_name(METHODS[m]), s->compared[m][cell], s->conservative[m][cell]);
          uncrep_cell(f, pcmap_share(s, m, j, i)); /* empty when no sample is known */
          fputc('\n', f);
        }
  }
  return 0;
}

int pcmap_write_csv(const sweep_plan *p, const pcmap_table *t, const char *dir, char *msg, size_t size) {
  return t->samples ? uncrep_write_table(p, t, LAYOUT_P_CONSERVATIVE_CSV, write_csv, dir, msg, size) : 0;
}
