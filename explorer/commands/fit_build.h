/* explorer/commands/fit_build.h: the fit problem of `pfmd-explorer fit` from its interpreted command line —
 * the traces read and checked against the model at the start values, the forward model at a fixed step,
 * the parameters with their bounds. */
#ifndef EXPLORER_FIT_BUILD_H
#define EXPLORER_FIT_BUILD_H

#include "explorer/commands/fit_args.h"

/* Reads the traces of *a into their data, checks them, sets the automatic time offsets, and builds
 * run->forward and run->problem (start values in run->params, the step in run->dt). Returns 0, 1 (memory,
 * engine) or 2 (bad input) with err (CLI_ERR_SIZE bytes). What it built stays in *run for the caller to
 * free, also on failure. */
int fitcmd_build(fitcmd_args *a, fitcmd_run *run, char *err);

#endif
