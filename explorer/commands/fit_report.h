/* explorer/commands/fit_report.h: the results of `pfmd-explorer fit` — the units parameters are shown in,
 * the identifiability warnings, the table and the JSON object on stdout. */
#ifndef EXPLORER_FIT_REPORT_H
#define EXPLORER_FIT_REPORT_H

#include <stddef.h>

#include "explorer/commands/fit_args.h"

/* SI and bare unit of model parameter i on the command line and in reports (*si NULL: a bare SI number). */
void fitcmd_param_units(int i, phys_pad_law law, const char **si, const char **bare);

/* Factor from SI to the unit reports show model parameter i in; that unit in *unit ("" for none). */
double fitcmd_shown_factor(int i, phys_pad_law law, const char **unit);

/* The warnings of the fit: the quality gate's (fit_gate.h), then derivatives that depend on the step,
 * identifiability (rank, correlation), the iteration limit and bounds, one per line in lines (at most
 * max); returns their count. */
size_t fitcmd_warnings(const fitcmd_args *a, const fitcmd_run *run, char lines[][FITCMD_WARNING_SIZE], size_t max);

/* Prints the results as a table on stdout, then the warnings. */
void fitcmd_print_table(const fitcmd_args *a, const fitcmd_run *run, char warn[][FITCMD_WARNING_SIZE],
                        size_t nwarn);

/* Prints the results as one JSON object on stdout, the warnings on stderr. Returns 0, or 1 when out of
 * memory. */
int fitcmd_print_json(const fitcmd_args *a, const fitcmd_run *run, char warn[][FITCMD_WARNING_SIZE], size_t nwarn);

#endif
