/* explorer/commands/convert_checks.h: what `pfmd-explorer convert` checks in a measured trace before it trusts
 * its numbers — the unit of a time or force column the file does not name, inferred only when the data leave
 * no doubt, and the warnings for what no PFMD measurement shows.
 *
 * One set of ranges serves both (a PFMD measurement of an impact):
 *   sampling interval  1 us ... 10 ms        (1 MHz ... 100 Hz)
 *   contact duration   1 ms ... 5 s          (t0 to the fall below the onset threshold)
 *   apparent mass m_R* 0.5 kg ... 500 kg
 *   peak force         1 % ... 100 % of the device's range (the widest of cases/devices.yaml without --device)
 * Time: a unit is inferred when exactly one of s, ms, us, ns puts both the median sampling interval and the
 * contact duration in their ranges. Force: when exactly one of N, daN, kN puts the peak in its range.
 */
#ifndef EXPLORER_CONVERT_CHECKS_H
#define EXPLORER_CONVERT_CHECKS_H

#include <stddef.h>

#include "physics/conversion.h"
#include "physics/trace.h"

#define CONVCK_INTERVAL_MIN 1e-6 /* [s] */
#define CONVCK_INTERVAL_MAX 1e-2 /* [s] */
#define CONVCK_CONTACT_MIN 1e-3  /* [s] */
#define CONVCK_CONTACT_MAX 5.0   /* [s] */
#define CONVCK_MASS_MIN 0.5      /* [kg] */
#define CONVCK_MASS_MAX 500.0    /* [kg] */
#define CONVCK_PEAK_FLOOR 0.01   /* a peak below this fraction of the range measures no impact */

/* The measuring range the peak is checked against. */
typedef struct {
  double min, max;  /* [N] */
  char name[96];    /* "KOLROBOT", or "the widest of cases/devices.yaml (KOLROBOT)" */
} convck_range;

/* Room for the warnings of one trace, each one line of words. */
#define CONVCK_WARNINGS 8
#define CONVCK_WARNING_SIZE 320

/* Infers the unit of the time column (labelled `label`) of `raw`, a trace read with its times as seconds, whose
 * analysis is *f (in the same seconds). Returns 0 with *unit ("s", "ms", "us" or "ns") and the reason in
 * basis, or 2 with err (CLI_ERR_SIZE bytes) "PATH: the time column ... give --time-unit". */
int convck_infer_time(const phys_trace *raw, const phys_trace_features *f, const char *path, const char *label,
                      const char **unit, char *basis, size_t basis_size, char *err);

/* The same for the force column, from the peak of *f (read as newtons) against *range: "N", "daN" or "kN",
 * or 2 with err naming --force-unit. */
int convck_infer_force(const phys_trace_features *f, const convck_range *range, const char *path, const char *label,
                       const char **unit, char *basis, size_t basis_size, char *err);

/* Writes the plausibility warnings of a read trace (SI) into out (at most max): an apparent mass, a contact
 * duration or a peak (against *range) outside the ranges above, a single-sample spike above twice both its
 * neighbours. Returns how many. */
size_t convck_warnings(const phys_trace *trace, const phys_trace_features *f, const phys_conversion *c,
                       const convck_range *range, char out[][CONVCK_WARNING_SIZE], size_t max);

#endif
