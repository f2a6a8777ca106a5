/* explorer/commands/fit_gate.h: the quality gate of `pfmd-explorer fit` — whether the model describes the
 * traces it was fitted to. A fit that does not (R^2 below FITCMD_MIN_R_SQUARED on a trace, or residuals
 * strongly autocorrelated with a systematic part above FITCMD_MAX_SYSTEMATIC of the peak) is reported in
 * words and the command exits with status 3: its estimates and standard errors describe a model that is
 * not the one that made the traces (a two-mass robot fitted as a rigid mass, a wrong mass or test). */
#ifndef EXPLORER_FIT_GATE_H
#define EXPLORER_FIT_GATE_H

#include <stddef.h>

#include "explorer/commands/fit_args.h"

/* A trace whose R^2 is below this is not described by the model. */
#define FITCMD_MIN_R_SQUARED 0.98
/* Durbin-Watson below this is strong autocorrelation (lag-1 correlation above 0.5) ... */
#define FITCMD_MIN_DURBIN_WATSON 1.0
/* ... and it fails the gate when the largest systematic residual exceeds this fraction of the peak. */
#define FITCMD_MAX_SYSTEMATIC 0.02

/* Why trace k fails the gate: 0 when it passes, else FITCMD_POOR_* bits. */
enum { FITCMD_POOR_R_SQUARED = 1, FITCMD_POOR_AUTOCORRELATED = 2 };
unsigned fitcmd_trace_poor(const fitcmd_run *run, size_t k);

/* 1 when some trace fails the gate (the command then exits with status 3). */
int fitcmd_fit_poor(const fitcmd_args *a, const fitcmd_run *run);

/* The quality warnings (one per failing trace, in words, and the consequence) into lines from `count` on,
 * at most max in all; returns the new count. */
size_t fitcmd_quality_warnings(const fitcmd_args *a, const fitcmd_run *run, char lines[][FITCMD_WARNING_SIZE], size_t count,
                               size_t max);

#endif
