/* tests/reference/peers.h: the cases the peer benchmarks (MuJoCo 2.2.2 and scipy, the same one-axis model in
 * other engines) run, with the values their fine-step RK4 of the exact equations gives, and their study.
 *
 * Case B: a two-mass robot (m_D 12 kg, m_L 9 kg, c_T 300 N/mm, no joint damping) at 0.35 m/s on a fixed
 * PFMD (m_B 0.2 kg, Kelvin-Voigt pad c_D 120 N/mm, d_D 250 N s/m, c_S 25 N/mm); case C: the same on a
 * free PFMD of m_H 12 kg (bumper included), no guide friction. The peers' p is the load-cell integral from
 * first contact to the peak.
 *
 * The study: PEER_STUDY_IMPACTS impacts, B for even and C for odd indices, speeds evenly from
 * PEER_STUDY_SPEED_MIN to PEER_STUDY_SPEED_MAX. The model is linear and positively homogeneous in v, so a
 * case's peak and p scale with v and its peak time does not move.
 */
#ifndef TESTS_REFERENCE_PEERS_H
#define TESTS_REFERENCE_PEERS_H

#include "physics/model.h"

/* A peer case and its reference values (speed in model.speed). */
typedef struct {
  const char *name;   /* "B" or "C" */
  phys_model model;
  double peak_force;  /* [N] */
  double peak_time;   /* [s] after first contact */
  double momentum;    /* [N s] load-cell integral from first contact to the peak */
} peer_case;

#define PEER_STUDY_IMPACTS 1500
#define PEER_STUDY_SPEED_MIN 0.05 /* [m/s] */
#define PEER_STUDY_SPEED_MAX 0.65 /* [m/s] */

/* Fills *c with case 'B' or 'C' (any other letter gives B). c must not be NULL. */
void peer_case_get(char which, peer_case *c);

/* The model of impact i (0 <= i < PEER_STUDY_IMPACTS) of the study into *m; returns its case letter. */
char peer_study_model(int i, phys_model *m);

#endif
