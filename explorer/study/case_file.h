/* explorer/study/case_file.h: what the readers of cases/ files share (internal to study/): the files'
 * unit factors, and the one loader of the four case files (body areas, materials, devices, robots).
 *
 * A case file fills some fields of a cases_set - its slots (arrays, their counts, the impactor) and the
 * slot that keeps its path. case_file_load() parses the file into a zeroed set; only when the whole file
 * is valid are the set's old slots released and the new ones moved in, so a failed load leaves the set as
 * it was. Statuses and messages as in yaml_doc.h. */
#ifndef EXPLORER_CASE_FILE_H
#define EXPLORER_CASE_FILE_H

#include <stddef.h>

#include "explorer/study/cases_types.h"
#include "explorer/study/yaml_doc.h"

/* Unit factors from the files' units to SI. */
static const double N_PER_MM = 1e3;                        /* N/mm -> N/m */
static const double N_PER_CM2 = 1e4;                       /* N/cm2 -> Pa */
static const double MM = 1e-3;                             /* mm -> m, mm/s -> m/s */
static const double DEG = 3.14159265358979323846 / 180.0; /* deg -> rad */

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

/* Reads `path` as a file of kind `file` into set, replacing (and releasing) the slots it fills and its
 * path. On failure set is unchanged. Returns a status with one line in msg (may be NULL). */
cases_status case_file_load(const char *path, const case_file *file, cases_set *set, char *msg, size_t msg_size);

/* Replaces *slot by a copy of `path` (freeing the old one). Returns CASES_OK or CASES_ERR_NOMEM. */
cases_status case_file_set_path(char **slot, const char *path, char *msg, size_t size);

#endif
