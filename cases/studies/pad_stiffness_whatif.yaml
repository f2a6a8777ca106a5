# cases/studies/pad_stiffness_whatif.yaml: what-if over the pad - the seed test plan's UR10e at 10.2 kg on
# the KOLROBOT, sternum and hand (body areas 8, 25), with the PFMD's pad stiffness c_D at a third of, equal
# to, and three times SH70's calibrated 914 N/mm (materials.yaml), every other value from the case files.
#
# `vary:` makes any model parameter a dimension of the grid: the names are simulate's options with
# underscores (pad_stiffness, pad_damping, spring, bumper_mass, guide_friction, link_mass, drive_mass,
# joint_stiffness, ...), the values as on the command line (a bare number is in the option's unit, here
# N/mm). Each varied parameter is a column of results.csv and permissible_speeds.csv named with its SI
# unit (pad_stiffness_N_per_m), and a part of the charts' names and titles and of report.html's set-ups.
# A stiffer pad gives the fixed PFMD a higher peak force and so a lower permissible speed.

name: pad_stiffness_whatif
description: UR10e 10.2 kg on the KOLROBOT, body areas 8 and 25, pad stiffness 300, 914 and 3000 N/mm

options:
  output: output/pad_stiffness_whatif

vary:
  pad_stiffness: [300 N/mm, 914 N/mm, 3000 N/mm]

campaigns:
  - robot: UR10e
    payloads_kg: [10.2]
    devices: [KOLROBOT]
    body_areas: [8, 25]
    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}     # seed Table 3's UR10e range
