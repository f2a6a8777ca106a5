# cases/devices.yaml: the PFMDs of the seed's experiments and the impactor the robots carried.
#
# Sources:
# - Maker, force range and sampling rate: seed Table 1 (PRMS: PILZ, 0...500 N, 2 kHz;
#   KOLROBOT: IFA, 0...1000 N, 10 kHz).
# - Free-carrier masses (total mass of the freely moving PFMD, i.e. m_H of a free test):
#   seed Table 3 (KOLROBOT 6, 12, 17, 22 kg; PRMS 4, 10, 15, 20 kg).
# - Guide friction: seed §4, "static friction force was approximately 2 N" of the linear guides
#   carrying the free PFMD.
# - Static friction: guide_static_friction_N (optional) is the force that breaks the carrier away from
#   rest; without it the static friction is guide_friction_N, which also acts while it slides. The seed
#   gives one number, the static friction (about 2 N, band 1-3 N): guide_static_friction_N is 2 N; the
#   sliding friction guide_friction_N is calibrated within 0.2-2 N (low-friction guides slide below their
#   breakaway force; cases/calibration/README.md, Recalibration).
# - Structure (optional `structure:` mapping, physics/model.h; without it the carrier and the mount are
#   rigid, the seed's simplified model): a free set-up's front_mass_kg (the part of the free mass that
#   carries the spring: PFMD housing and load cell) with coupling_stiffness_N_per_mm and
#   coupling_damping_N_s_per_m to the rest (carrier plate and added weights); a fixed set-up's
#   mount_mass_kg on mount_stiffness_N_per_mm and mount_damping_N_s_per_m to the ground; each with
#   `basis:`. The seed's set-up (§4): the PFMD sat on a movable carrier with added weights on low-friction
#   linear guides, and a large industrial robot held the assembly of guides and PFMD; for the fixed tests
#   the carrier was connected to the system's ground plate. None of these stiffnesses is published.
#   Plausible bands (order-of-magnitude estimates, not measured): front 1-3 kg (housing, bumper and load
#   cell); coupling of a bolted PFMD on a carrier plate with clamped weights 20-200 N/mm (the issue's
#   +5.7 / +16.8 / +40.5 % at 200 / 50 / 20 N/mm for 2 kg on 15 kg), its damping 5-200 N s/m (structural
#   loss factor 0.02-0.2); mount: the guides and ground plate on the holding industrial robot, 10-40 kg on
#   1000-10000 N/mm (large robots' static stiffness at the flange, 1-10 N/um), damping 50-2000 N s/m.
#   CALIBRATED: both devices (a similar design, seed §4, on the same set-up) carry the structure below,
#   chosen within these bands against the seed's three targets at once (cases/calibration/README.md,
#   Recalibration; calibrate.py refit/scan); the seed's measured figures fix the coupling's stiffness and the
#   front mass only loosely, the mount hardly at all (its values are the middle of its band).
# - Impactor: seed §4, "a cylindrical impactor of 50 mm in diameter as a tool simulant".
# - Bumper mass m_B: ASSUMED. Neither device's bumper mass is published; 0.1 kg is a parameter
#   chosen here (the physics default), to be replaced by a measured value.

# The tool simulant mounted on the robot in all of the seed's tests.
impactor:
  shape: cylinder
  diameter_mm: 50

devices:
  - name: KOLROBOT
    maker: IFA
    range_min_N: 0
    range_max_N: 1000
    sample_rate_Hz: 10000
    free_masses_kg: [6, 12, 17, 22]
    bumper_mass_kg: 0.1
    bumper_mass_basis: assumed (not published; a parameter)
    guide_friction_N: 0.5
    guide_static_friction_N: 2
    structure:
      front_mass_kg: 1
      coupling_stiffness_N_per_mm: 180
      coupling_damping_N_s_per_m: 20
      mount_mass_kg: 20
      mount_stiffness_N_per_mm: 2000
      mount_damping_N_s_per_m: 200
      basis: >-
        calibrated within the plausible bands above against the seed's three targets at once
        (cases/calibration/README.md, Recalibration): the seed's free set-up (§4), the PFMD on a carrier
        with added weights on guides held by a large industrial robot; for the fixed tests the carrier
        connected to the ground plate. Front: the housing, bumper and load cell (band 1-3 kg); coupling
        20-200 N/mm, its damping 5-200 N s/m; mount 10-40 kg on 1000-10000 N/mm, 50-2000 N s/m (the
        mount: the middle of its band, the figures hardly fix it)
  - name: PRMS
    maker: PILZ
    range_min_N: 0
    range_max_N: 500
    sample_rate_Hz: 2000
    free_masses_kg: [4, 10, 15, 20]
    bumper_mass_kg: 0.1
    bumper_mass_basis: assumed (not published; a parameter)
    guide_friction_N: 0.5
    guide_static_friction_N: 2
    structure:
      front_mass_kg: 1
      coupling_stiffness_N_per_mm: 180
      coupling_damping_N_s_per_m: 20
      mount_mass_kg: 20
      mount_stiffness_N_per_mm: 2000
      mount_damping_N_s_per_m: 200
      basis: >-
        calibrated within the plausible bands above against the seed's three targets at once
        (cases/calibration/README.md, Recalibration): the seed's free set-up (§4), the PFMD on a carrier
        with added weights on guides held by a large industrial robot; for the fixed tests the carrier
        connected to the ground plate. Front: the housing, bumper and load cell (band 1-3 kg); coupling
        20-200 N/mm, its damping 5-200 N s/m; mount 10-40 kg on 1000-10000 N/mm, 50-2000 N s/m (the
        mount: the middle of its band, the figures hardly fix it)
