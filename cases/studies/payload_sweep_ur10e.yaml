# cases/studies/payload_sweep_ur10e.yaml: what-if over the payload - a UR10e carrying 0 to 12.5 kg in
# 0.5 kg steps (the rated 10 kg and beyond), on the KOLROBOT over the seed's three body areas.
#
# Payloads are numbers: the UR10e's pinned 3.6, 6.9 and 10.2 kg are not in this list, so every payload
# takes m_L and m_D from the robot's kinematics and c_T from its payload_model in robots.yaml (Khatib at
# the Table 2 pose, m_D with the rotor inertias x the calibrated 5.383; `pfmd-explorer mass --robot UR10e
# --payload 5` shows one). The sweep notes this, warns for the payloads above the rated 10 kg, and lists
# every payload's m_L, m_D, c_T and basis in summary.json (computed_payloads).

name: payload_sweep_ur10e
description: UR10e payload what-if - 0 to 12.5 kg in 0.5 kg steps, KOLROBOT, body areas 10, 8, 25

options:
  output: output/payload_sweep_ur10e

campaigns:
  - robot: UR10e
    payloads_kg: [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10,
                  10.5, 11, 11.5, 12, 12.5]
    devices: [KOLROBOT]
    body_areas: [10, 8, 25]
    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}     # seed Table 3's UR10e range
