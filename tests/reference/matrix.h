/* tests/reference/matrix.h: the test matrix of the automatic step (issue 16) — impacts a study runs, each
 * to be simulated at the automatic step within 1e-3 of the fine-step RK4 reference in peak force and p.
 *
 * Robots: rigid 10 and 60 kg, and two-mass robots like the calibrated UR3e (m_D 3.48 kg, m_L 4.86 kg,
 * c_T 128 N/mm) and UR10e (12.93 kg, 8.89 kg, 246 N/mm) of cases/robots.yaml. PFMDs (spring + pad, bumper
 * 0.1 kg): 10 N/mm + SH10, 25 N/mm + SH70, 75 N/mm + SH70, 30 N/mm + SH30 (cases/materials.yaml), and the
 * physics default 25 N/mm + 100 N/mm, 50 N s/m. Bases: fixed at 0.3 m/s, free 4.4 kg at 0.3 m/s, free
 * 17 kg with 2 N guide friction at 1 m/s. Then the light, soft, fast impacts of issue 16 (rigid 2 kg on a
 * free 1.5 kg PFMD at 1.5 m/s: 10 N/mm + SH10, the default PFMD, 10 N/mm + the default pad) and two
 * Hunt-Crossley pads on the UR10e-like robot (fixed, free 10 kg).
 */
#ifndef TESTS_REFERENCE_MATRIX_H
#define TESTS_REFERENCE_MATRIX_H

#include <stddef.h>

#include "physics/model.h"

#define STEP_MATRIX_SIZE 65

/* Fills *m with impact i (0 <= i < STEP_MATRIX_SIZE) and names it in name (size bytes, may be NULL). */
void step_matrix_model(int i, phys_model *m, char *name, size_t size);

#endif
