/* explorer/commands/fit_chart.h: `fit --chart FILE.png`, a picture of the fit — for each trace (a column)
 * the measured force against the fitted model above, the residual below, the trace's onset and its
 * fitted time offset marked, R^2 and Durbin-Watson in the title; drawn by vision/ (chart.h). */
#ifndef EXPLORER_FIT_CHART_H
#define EXPLORER_FIT_CHART_H

#include "explorer/commands/fit_args.h"

/* Most traces one chart draws (a column each). */
#define FITCMD_CHART_MAX_TRACES 8

/* Draws the solved fit *run of *a into a->chart (written to a temporary name and renamed). Returns 0, or 1
 * (memory, drawing, file) with err (CLI_ERR_SIZE bytes). */
int fitcmd_write_chart(const fitcmd_args *a, fitcmd_run *run, char *err);

#endif
