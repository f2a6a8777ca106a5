/* explorer/commands/fit_gate.c: the quality gate of `pfmd-explorer fit` (fit_gate.h). */
#include "explorer/commands/fit_gate.h"

#include <math.h>
#include <stdio.h>

unsigned fitcmd_trace_poor(const fitcmd_run *run, size_t k) {
  const fit_trace_stats *s = &run->result.traces[k];
  unsigned why = 0;
  if (!(s->r_squared >= FITCMD_MIN_R_SQUARED)) why |= FITCMD_POOR_R_SQUARED;
  if (s->durbin_watson < FITCMD_MIN_DURBIN_WATSON && s->systematic > FITCMD_MAX_SYSTEMATIC * fabs(s->peak_measured))
    why |= FITCMD_POOR_AUTOCORRELATED;
  return why;
}

int fitcmd_fit_poor(const fitcmd_args *a, const fitcmd_run *run) {
  for (size_t k = 0; k < a->count; k++)
    if (fitcmd_trace_poor(run, k)) return 1;
  return 0;
}

/* The abscissa of trace k in words: "at 12.3 ms" or "at 2.1 mm". */
static void where(const fitcmd_item *it, double x, char *buf, size_t size) {
  snprintf(buf, size, "at %.4g %s", x * 1e3, it->test.kind == FORWARD_COMPRESSION ? "mm" : "ms");
}

size_t fitcmd_quality_warnings(const fitcmd_args *a, const fitcmd_run *run, char lines[][FITCMD_WARNING_SIZE], size_t count,
                               size_t max) {
  for (size_t k = 0; k < a->count && count < max; k++) {
    unsigned why = fitcmd_trace_poor(run, k);
    if (!why) continue;
    const fit_trace_stats *s = &run->result.traces[k];
    char at[48];
    where(&a->items[k], s->systematic_at, at, sizeof at);
    char *line = lines[count++];
    snprintf(line, FITCMD_WARNING_SIZE,
             "the model does not describe %s (R^2 %.4f%s, Durbin-Watson %.2f%s, largest systematic residual %.3g N = "
             "%.1f %% of the peak %s): its estimates and standard errors are not to be trusted; check the moving "
             "mass, the test and its speed, whether the robot is two masses, the pad law",
             a->items[k].path, s->r_squared, why & FITCMD_POOR_R_SQUARED ? " < 0.98" : "", s->durbin_watson,
             why & FITCMD_POOR_AUTOCORRELATED ? " < 1: the residuals follow a shape the model misses" : "",
             s->systematic, 100 * s->systematic / fabs(s->peak_measured), at);
  }
  return count;
}
