# cases/materials.yaml: PFMD damping pads (the soft layer on the bumper), by Shore A hardness.
#
# Sources (design.md §5):
# - Nominal hardness and tolerance (SH10 +-7, SH30 +-5, SH70 +-5 Shore A): a PFMD maker's manual.
# - Pad law: Kelvin-Voigt (F = c_D d + d_D d', unilateral: the pad only pushes), the project's default
#   (design.md §3). The loader accepts only `kelvin-voigt` for now.
#
# ILLUSTRATIVE VALUES: no public source gives the stiffness c_D or damping d_D of these pads, and none
# below is a measurement; all stay `illustrative: true`. Identifying real ones from drop- or impact-test
# traces is what `pfmd-explorer fit` is for; a fitted material replaces these and sets `illustrative: false`.
# - SH70: CALIBRATED against the seed's published results, not measured (cases/calibration/README.md):
#   c_D and d_D fitted together with the UR10e's two-mass parameters to the seed's Section 7 speeds
#   (UR10e 10.2 kg on the sternum, 25 N/mm + SH70; cases/calibration/calibrate.py, Nelder-Mead).
#   Plausibility: Gent's Shore-modulus relation gives E = 5.5 MPa for 70 Shore A; a 50 mm flat impactor
#   face (1963 mm^2) on a pad of thickness t gives c_D = E A / t = 914 N/mm for t = 12 mm, of the order
#   10^3 N/mm expected; a flat punch on a thick layer gives at least 2 a E / (1 - nu^2) = 370 N/mm.
#   The seed's figures hardly fix c_D above ~700 N/mm (it is 37x the 25 N/mm spring) and do not fix d_D
#   at all: any d_D from 30 to 400 N s/m moves the Section 7 speeds by less than 0.3 %. The fitted d_D
#   is kept; it is not identified.
# - SH10: SET BY THE SAME REASONING, no published target: SH70's c_D and d_D times E(10 Shore A) /
#   E(70 Shore A) = 0.41 MPa / 5.5 MPa = 0.0748 (Gent), i.e. the same pad geometry and loss factor.
# - SH30: PLACEHOLDER, chosen only to be plausible (between SH10 and SH70); no seed case uses it.

materials:
  - name: SH10
    shore_A: 10
    shore_tolerance_A: 7         # +-7 Shore A (maker's manual)
    pad_law: kelvin-voigt
    stiffness_N_per_mm: 68.3     # c_D, SH70's x 0.0748 (Gent), see above
    damping_N_s_per_m: 9.8       # d_D, SH70's x 0.0748, see above
    illustrative: true
  - name: SH30
    shore_A: 30
    shore_tolerance_A: 5         # +-5 Shore A (maker's manual)
    pad_law: kelvin-voigt
    stiffness_N_per_mm: 80       # c_D, placeholder
    damping_N_s_per_m: 80        # d_D, placeholder
    illustrative: true
  - name: SH70
    shore_A: 70
    shore_tolerance_A: 5         # +-5 Shore A (maker's manual)
    pad_law: kelvin-voigt
    stiffness_N_per_mm: 914      # c_D, calibrated, see above
    damping_N_s_per_m: 132       # d_D, calibrated (not identified), see above
    illustrative: true
