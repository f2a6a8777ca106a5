# cases/studies/test_plan_tolerances.yaml: the seed's test plan (seed_test_plan.yaml: UR3e, UR10e, M0607 on
# the KOLROBOT and PRMS, body areas 10, 8, 25, fixed and free) with the tolerances of its inputs as a Monte
# Carlo study (issue 17): how sure is each permissible speed, and how often is a conversion conservative?
#
# Each of the 200 samples draws every tolerance below (Latin hypercube, seed 1) and runs the whole plan as
# set-ups of its own; uncertainty.csv gives per set-up, free mass and method the speed's 5th, 50th and 95th
# percentiles and, for the two conversions, P(conservative): the share of samples whose converted speed is
# at most the same sample's free one. summary.json has the plan's overall P(conservative) per conversion.
#
# The tolerances:
# - pad hardness SH70 +-5 Shore A (maker's manual) through Gent's relation E [MPa] = 0.0981 (56 + 7.62336 S)
#   / (0.137505 (254 - 2.54 S)): E(65) / E(70) - 1 = -19.8 %, E(75) / E(70) - 1 = +27.8 %. The pad's c_D
#   scales with E (same geometry), so the band is a relative band of pad stiffness; `uniform_relative`
#   is symmetric, and 0.24 is the mean of the two half-widths (-24 % .. +24 %: a little wider below, a
#   little narrower above than Gent's). The same relative band is applied to SH10 on body area 10 (its
#   +-7 Shore A give -45 % / +52 % by Gent: this study understates that pad's spread).
# - sliding guide friction of the free carrier 0 to 5 N (calibration Findings 4: friction decides much of
#   the share conservative; the devices' calibrated 0.5 N lies inside); the static friction stays the
#   devices' 2 N, raised to the sliding one where a sample draws more (a guide breaks away at least at its
#   sliding friction: explorer/study/scenario.c); a fixed PFMD has no guide.
# - c_T, the joint stiffness, +-30 % (not identified: cases/robots.yaml);
# - m_D, the reflected drive mass, +-20 % (not identified: cases/robots.yaml).
#
# 200 samples x 120 set-ups x 9-13 speeds: 300 000 scenarios; tests/bench/bench_uncertainty.sh measures
# how long it takes (README, "Uncertainty").

name: test_plan_tolerances
description: Seed test plan with tolerances - SH70 +-5 Shore A (Gent), guide friction 0-5 N, c_T +-30 %, m_D +-20 %

options:
  dt_s: auto
  drive: stop        # as seed_test_plan.yaml: the experiments' safety stop, thresholds 50 / 100 N
  onset_fraction: 0.01
  trace: simulation
  output: output/test_plan_tolerances

uncertainty:
  samples: 200
  seed: 1
  parameters:
    pad_stiffness: {uniform_relative: 0.24}    # SH70 +-5 Shore A through Gent (see above)
    guide_friction: {uniform: [0 N, 5 N]}
    joint_stiffness: {uniform_relative: 0.3}   # c_T +-30 %
    drive_mass: {uniform_relative: 0.2}        # m_D +-20 %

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
