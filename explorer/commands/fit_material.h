/* explorer/commands/fit_material.h: `pfmd-explorer fit --material-out FILE`, the fitted pad as a
 * cases/materials.yaml file. */
#ifndef EXPLORER_FIT_MATERIAL_H
#define EXPLORER_FIT_MATERIAL_H

#include "explorer/commands/fit_args.h"

/* Writes the fitted Kelvin-Voigt pad of *run as a materials.yaml file at a->material_out (atomically), its
 * origin (traces, scenario, every parameter) in comments. Returns 0, or 1 with err (CLI_ERR_SIZE bytes). */
int fitcmd_write_material(const fitcmd_args *a, const fitcmd_run *run, char *err);

#endif
