# cases/studies/seed_test_plan.yaml: the seed's test plan (seed §4, Tables 1-3) as a study.
#
# Every campaign runs each combination of payload x device x body area with the PFMD fixed, and once
# for each free-carrier mass of the device (devices.yaml, seed Table 3), at every speed of `speeds`.
# Combinations: UR3e 1 payload x KOLROBOT + M0607 1 payload x KOLROBOT + UR10e 3 payloads x
# (KOLROBOT + PRMS) = 8 robot-payload-device combinations x 3 body areas = 24 fixed; x 4 free masses
# each = 96 free; 120 in all, the seed's count (§4).
# Body areas (ISO/TS 15066 IDs): 10 abdomen, 8 sternum, 25 back of the hand (seed Table 3); their
# spring and pad come from body_areas.yaml.

name: seed_test_plan
description: Seed test plan - three cobots, two PFMDs, three body areas, fixed and free (seed Tables 1-3)

options:
  dt_s: auto                # simulation step: chosen from the stiffest mode
  drive: stop               # the experiments' safety stop: thresholds 50 / 100 N (seed Table 3, robots.yaml)
  onset_fraction: 0.01      # contact start t0: first crossing of 1 % of the peak force
  trace: simulation         # analyse the trace at the simulation step; `device`: as the PFMD records it
  output: output/seed_test_plan

campaigns:
  - robot: UR3e
    payloads_kg: [2.1]
    devices: [KOLROBOT]
    body_areas: [10, 8, 25]
    speeds: {from_mm_s: 50, to_mm_s: 450, step_mm_s: 50}     # seed Table 3
  - robot: UR10e
    payloads_kg: [3.6, 6.9, 10.2]
    devices: [KOLROBOT, PRMS]
    body_areas: [10, 8, 25]
    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}     # seed Table 3
  - robot: M0607
    payloads_kg: [0.6]
    devices: [KOLROBOT]
    body_areas: [10, 8, 25]
    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}     # seed Table 3

published:                   # what this study reproduces: report.html, "seed vs pfmd-explorer"
  source: seed §6.1, §6.2, Figs. 7, 9 (measured, about 1000 points)
  tolerances: {share_points: 10, mean_rel_points: 5, mean_abs_N: 5}   # issue 9
  accuracy:
    - method: converted
      mean_dx_rel_percent: 13
      mean_dx_abs_N: 12
      share_conservative_percent: 90
      note: >-
        met with the mechanisms of the seed's set-up (the stop drive, the free body's structure, the guides'
        friction) calibrated within their plausible bands (calibration README, Recalibration)
    - method: converted_triangle
      mean_dx_rel_percent: 15
      mean_dx_abs_N: 13
      note: >-
        more conservative than p, as the seed says; its mean absolute error stays about 11 N above p's while
        the seed's is 1 N above: the model's fixed trace rises like a sine (p_app / p about 0.8, the seed's
        §7 implies 0.95), so p and p_app cannot both meet their absolute errors (calibration Finding 2)

# Run with this study, each into its own folder under this study's output, and shown in its report: the
# seed's Fig. 2 (a simulation) and its Section 7 example (Fig. 10), which the test plan does not contain.
companions: [seed_fig2.yaml, seed_section7.yaml]
