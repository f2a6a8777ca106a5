# cases/materials.yaml: PFMD damping pads (the soft layer on the bumper), by Shore A hardness.
#
# Sources (design.md §5):
# - Nominal hardness and tolerance (SH10 +-7, SH30 +-5, SH70 +-5 Shore A): a PFMD maker's manual.
# - Pad laws (physics/model.h; all unilateral: the pad only pushes):
#   kelvin-voigt   F = c_D d + d_D d'                 stiffness_N_per_mm, damping_N_s_per_m
#   hunt-crossley  F = c (d / 1 mm)^n (1 + alpha d')  force_at_1mm_N (c), exponent (n), damping_s_per_m
#                  (alpha); in SI c_D = c / (1 mm)^n, d_D = alpha c_D (what `fit --material-out` writes)
#   tabulated      F = F_qs(d) + eta / (2 pi f) F_qs'(d) d': the quasi-static curve compression_mm /
#                  force_N (from 0, 0; both increasing; linear between the points and along the last
#                  segment past them, which a run reports as warning pad_beyond_table), loss_factor eta
#                  at loss_frequency_Hz f: at every compression a Kelvin-Voigt pad whose loss factor at f
#                  is eta (a linear table is exactly Kelvin-Voigt)
#   The body areas (body_areas.yaml) use the Kelvin-Voigt SH10/SH30/SH70, the calibrated defaults. The
#   progressive variants (SH70-HC, SH10-HC, SH70-TAB, SH10-TAB) are for studies and `simulate` to ask for;
#   whether a body area should use one is the recalibration's question (issue 16, item 5).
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

# Progressive variants: SH70 and SH10 from physical anchors, not fitted; illustrative.
# Anchors (the same for all four):
# - Young's modulus from Shore A by Gent's relation E [MPa] = 0.0981 (56 + 7.62336 S) / (0.137505 (254 -
#   2.54 S)): E(70) = 5.52 MPa, E(10) = 0.413 MPa. Plausible band from the hardness tolerances (+-5, +-7
#   Shore A): SH70 4.4-7.1 MPa, SH10 0.15-0.70 MPa.
# - The loaded area is the 50 mm impactor face (seed §4), A = 1963 mm^2, radius a = 25 mm.
# - Bonded-layer stiffening (Gent, "Engineering with Rubber", compression of bonded blocks): a layer of
#   thickness t bonded to the bumper, loaded over a disc, has the compression modulus E_c = E (1 + 2 k S^2)
#   with shape factor S = a / (2 t) and k = 0.53 for 70, about 0.93 for soft (<= 30) Shore A compounds
#   (values of order, recalled, not checked against the handbook here).
# - Layer thickness t = 17.95 mm: the one that makes this layer's small-compression stiffness
#   E_c A / t equal SH70's calibrated 914 N/mm (with k = 0: t = 12 mm, the file's earlier estimate). No
#   maker publishes it; plausible band 10-25 mm (PFMD pads are a few to a few tens of mm thick).
# - Progressive curve: as the layer thins (thickness t - d) its tangent stiffness is A E_c(S(d)) / (t - d)
#   with S(d) = a / (2 (t - d)); integrated: F(d) = A E (-ln(1 - d/t) + (k a^2 / 4) (1/(t-d)^2 - 1/t^2)).
#   Under a flat face the SH70 layer stays nearly linear up to the forces in use (its secant stiffness grows
#   from 914 to 1070 N/mm by 3 mm, 3.2 kN); SH10 stiffens 2.2x by half its thickness.
# - Loss factor 0.15 at 10 Hz: filled rubbers at room temperature show 0.05-0.3 from 1 to 100 Hz (Gent);
#   10 Hz is the order of the impacts' own frequencies (contact to peak 10-60 ms). As viscous damping at
#   10 Hz: SH70 about 2200 N s/m, 16x the calibrated d_D (which the seed's figures do not fix: calibration
#   README, d_D 30-400 N s/m moves the Section 7 speeds < 0.3 %).
# - Hunt-Crossley variants: n = 1.5, the Hertzian contact law (the contact area grows with the indentation:
#   a domed or uneven pad surface, or an impactor edge, rather than a flush flat face; the flat face gives
#   n close to 1 at these strains, as SH70-TAB shows); plausible n 1-2 (Hertz 1.5; 2-3 only for foams near
#   densification). c is set so that the pad has its Kelvin-Voigt sibling's secant stiffness at the force
#   of its body areas' transient limit (SH70: 280 N, sternum and back of the hand, d = 0.306 mm;
#   SH10: 220 N, abdomen, d = 3.22 mm): c = F_ref / (d_ref / 1 mm)^1.5. alpha gives the sibling's d_D
#   there: alpha = d_D / F_ref (SH70 0.47 s/m, SH10 0.045 s/m; Hunt and Crossley's alpha = 3 (1 - e) / (2 v)
#   gives 0.3-3 s/m for restitution e 0.4-0.8 at 0.2-0.5 m/s).
  - name: SH70-HC
    shore_A: 70
    shore_tolerance_A: 5         # +-5 Shore A (maker's manual)
    pad_law: hunt-crossley
    force_at_1mm_N: 1652         # c: 280 N / (0.3063 mm / 1 mm)^1.5, see above
    exponent: 1.5                # n: Hertzian contact, see above
    damping_s_per_m: 0.47        # alpha: 132 N s/m / 280 N, see above
    illustrative: true
  - name: SH10-HC
    shore_A: 10
    shore_tolerance_A: 7         # +-7 Shore A (maker's manual)
    pad_law: hunt-crossley
    force_at_1mm_N: 38.1         # c: 220 N / (3.221 mm / 1 mm)^1.5, see above
    exponent: 1.5                # n: Hertzian contact, see above
    damping_s_per_m: 0.045       # alpha: 9.8 N s/m / 220 N, see above
    illustrative: true
  - name: SH70-TAB
    shore_A: 70
    shore_tolerance_A: 5         # +-5 Shore A (maker's manual)
    pad_law: tabulated
    compression_mm: [0, 0.25, 0.5, 1, 1.5, 2, 3]               # bonded layer, E 5.52 MPa, t 17.95 mm, k 0.53
    force_N: [0, 231, 468, 960, 1477, 2022, 3212]              # F(d) above
    loss_factor: 0.15            # eta, see above
    loss_frequency_Hz: 10        # f, see above
    illustrative: true
  - name: SH10-TAB
    shore_A: 10
    shore_tolerance_A: 7         # +-7 Shore A (maker's manual)
    pad_law: tabulated
    compression_mm: [0, 0.5, 1, 2, 3, 4, 5, 6, 8, 9]           # bonded layer, E 0.413 MPa, t 17.95 mm, k 0.93
    force_N: [0, 44.1, 90.8, 193, 309, 444, 601, 788, 1301, 1667]   # F(d) above
    loss_factor: 0.15            # eta, see above
    loss_frequency_Hz: 10        # f, see above
    illustrative: true
