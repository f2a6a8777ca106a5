# cases/studies/seed_section7.yaml: the seed's summary example, Section 7 and Figure 10, as a study.
#
# Seed §7: a UR10e "with 10 kg payload" collides with the sternum (ISO/TS 15066 area 8: 25 N/mm spring +
# SH70 pad, body_areas.yaml), force limit 280 N (2 x 140 N, transient); moveable PFMD of m_H = 17.1 kg.
# Published permissible speeds: fixed PFMD 340 mm/s; free PFMD 553 mm/s (+62 %); converted with p
# (Eq. 2.2) 544 mm/s (+60 %); converted with the triangle p_app (Eq. 6.8) 535 mm/s.
#
# Payload: 10.2 kg, the test plan's 102 % (seed Table 3), the payload the seed's UR10e experiments used.
# Device: KOLROBOT, whose carrier masses (6, 12, 17, 22 kg, devices.yaml) include the 17 kg class; the
# study sets the free mass to the seed's 17.1 kg.
# Drive: stop, as the experiments ran: the robot's force-monitoring safety stop at the UR10e's 100 N
# threshold (seed Table 3; robots.yaml `stop_drive:`, its 8 ms reaction and 17.5 m/s^2 braking calibrated
# within their plausible bands against this study and the test plan at once). The free PFMD is the seed's
# set-up (§4) with structure (devices.yaml: a 1 kg front on 180 N/mm, the fixed PFMD's 20 kg mount on
# 2000 N/mm). With them: fixed 335.1 mm/s (-1.5 %), free 565.6 (+2.3 %), converted 537.5 (-1.2 %); the
# triangle 501.8 (-6.2 %) stays out of reach (calibration Finding 2). The seed's simplified model (`drive:
# passive`, rigid carrier) gives 341.5 / 556.2 / 554.8 / 515.4 mm/s (cases/calibration/README.md).
# Trace: device. The seed's numbers are measured; the study analyses the trace as the KOLROBOT records
# it (10 kHz, 0...1000 N, no saturation below 650 mm/s here). Against the simulation's trace it moves the
# permissible speeds by less than 0.5 %.
# Reproduced figures and tolerances: cases/calibration/README.md; pinned by tests/cli_seed.sh.

name: seed_section7
description: Seed §7 / Fig. 10 - UR10e 10.2 kg on the sternum (8), fixed and free 17.1 kg

options:
  dt_s: auto
  drive: stop               # the experiments' safety stop, see above
  onset_fraction: 0.01
  trace: device             # as the KOLROBOT records it (the seed's numbers are measured)
  output: output/seed_section7

campaigns:
  - robot: UR10e
    payloads_kg: [10.2]
    devices: [KOLROBOT]
    body_areas: [8]
    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}
    free_masses_kg: [17.1]   # seed §7: m_H = 17.1 kg

published:                   # what this study reproduces: report.html, "seed vs pfmd-explorer"
  source: seed §7, Fig. 10 (measured)
  tolerances: {speed_percent: 3}                     # issue 9
  speeds:
    - {method: fixed, speed_mm_s: 340}
    - {method: free, free_mass_kg: 17.1, speed_mm_s: 553}
    - {method: converted, free_mass_kg: 17.1, speed_mm_s: 544}
    - method: converted_triangle
      free_mass_kg: 17.1
      speed_mm_s: 535
      note: >-
        the model's fixed trace rises more like a sine than a line (p_app / p 0.86 here with the stop drive,
        0.78 passive); the seed's numbers imply 0.95, a nearly linear rise no plausible pad or stop gives
        (calibration Finding 2)
