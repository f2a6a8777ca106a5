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

/* Most solves fitcmd_solve() makes. */
#define FITCMD_MAX_SOLVES 3

/* Solves problem p, whose forward model is `model` (fit_solve), and, with `restep`, chooses the fixed step
 * again at the solution (forward_choose_step) and, when it differs from the step the solution was found
 * with, solves again from that solution at the new step, up to FITCMD_MAX_SOLVES times. A step chosen from
 * the start values would make the answer depend on the start: a stiffer start takes a finer step, which
 * moves the estimates (a stiff pad's chatter) and their covariance. The result is the last solve's
 * (its standard errors from the Jacobian at the solution, at that step), with the first solve's start
 * values and initial cost and the iterations, model calls and seconds of all; the number of solves into
 * *solves and into *settled 1 when the step chosen at the last solution is the one it was found with, 0 when
 * FITCMD_MAX_SOLVES ran out first (both may be NULL). Returns fit_solve's status and message. */
fit_status fitcmd_solve(forward_model *model, fit_problem *p, int restep, fit_result *result, int *solves,
                        int *settled, char *msg, size_t msg_size);


#endif
