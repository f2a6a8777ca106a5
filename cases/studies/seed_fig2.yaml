# cases/studies/seed_fig2.yaml: the seed's model-based result, Figure 2 (seed §3), as a study.
#
# Seed §3: a simulation of the two-mass robot (m_D, c_T, m_L) on the PFMD for the back of the hand
# (ISO/TS 15066 area 25: 75 N/mm spring + SH70 pad, body_areas.yaml), UR10e "with a payload of 66 %",
# fixed PFMD and free PFMDs of 7 kg and 18 kg, force limit 280 N (2 x 140 N, transient). Published
# numbers: fixed-PFMD permissible speed 261 mm/s; free 18 kg: +76 %; conversion (Eq. 2.1): +74 %;
# the 7 kg free curve lies below the 18 kg one.
#
# Payload: 6.9 kg, the test plan's 69 % (seed Table 3), not 66 % (6.6 kg). The seed says its model's
# parameters were "precisely adjusted to the robot and PFMD that we later used in the experimental tests"
# (§3), whose middle payload is 6.9 kg (Table 3; the Annex calls it 7 kg); 66 % matches no payload of the
# test plan, and robots.yaml holds the two-mass parameters per tested payload. The 0.3 kg difference moves
# the permissible speeds by less than 1 % (cases/calibration/README.md).
#
# Drive: passive. Figure 2 comes from the seed's simulation model (Figure 1, top), which has no drive
# controller: after contact nothing pushes (the seed's simplified model).
# Device: KOLROBOT (0.1 kg bumper, as PRMS) with devices.yaml's structure (the seed's set-up, §4: its front
# and coupling, its mount); trace: simulation (the model's own trace, no sampling).
# Reproduced figures and tolerances: cases/calibration/README.md; pinned by tests/cli_seed.sh.

name: seed_fig2
description: Seed Fig. 2 - UR10e 6.9 kg on the back of the hand (25), fixed and free 7 / 18 kg (seed §3)

options:
  dt_s: auto
  drive: passive            # the seed's simulation model: no motor force after contact
  onset_fraction: 0.01
  trace: simulation
  output: output/seed_fig2

campaigns:
  - robot: UR10e
    payloads_kg: [6.9]
    devices: [KOLROBOT]
    body_areas: [25]
    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}
    free_masses_kg: [7, 18]  # seed Figure 2: free PFMDs of 7 kg and 18 kg

published:                   # what this study reproduces: report.html, "seed vs pfmd-explorer"
  source: seed §3, Fig. 2 (simulation)
  tolerances: {speed_percent: 3, gain_points: 5}     # issue 9
  speeds:
    - method: fixed
      speed_mm_s: 261
      note: >-
        Fig. 2 needs a heavier robot (m_R* 36.5 kg, against the measured §7's 26.7 kg with more payload)
        behind softer compliances (pad 151 N/mm, joint 102 N/mm: an SH70 layer 72 mm thick, rotor inertias
        x 8.4), and then misses §7 by up to 12.5 %; the cases follow the measured §7 (calibration Finding 1)
    - method: free
      free_mass_kg: 18
      gain_percent: 76
      note: >-
        within tolerance with the structured free body of devices.yaml (1 kg front on 180 N/mm), which lowers
        the free peak; the seed's rigid-carrier model of Fig. 2 had none, so this is no evidence for it
        (calibration Finding 1)
    - method: converted
      free_mass_kg: 18
      gain_percent: 74
      note: as the free gain (Finding 1); the conversion stays conservative, as in the seed
    - {method: free, free_mass_kg: 7, faster_than_free_mass_kg: 18}   # the 7 kg free curve below the 18 kg one
