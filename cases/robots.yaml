# cases/robots.yaml: the three cobots of the seed's experiments.
#
# Sources:
# - Payloads (kg and % of the rated payload), force threshold of the safety stop, speed range:
#   seed Table 3. The rated payloads follow from it (2.1 kg = 70 % -> 3 kg; 3.6 kg = 36 % -> 10 kg;
#   0.6 kg = 10 % -> 6 kg) and agree with the makers' ratings (UR3e 3 kg, UR10e 10 kg, Doosan M06xx
#   6 kg). The loader checks that percent and mass agree to within 1 percentage point.
# - Joint configuration at the impact position (A1...A6, degrees): seed Table 2.
# - Kinematics (DH parameters, link masses): UR's published DH page and the UniversalRobots ROS 2
#   description (config/<robot>/*.yaml), alpha = [pi/2, 0, 0, pi/2, -pi/2, 0] (design.md §5).
#   Doosan publishes no M0607 model; its M0609 (DoosanRobotics/doosan-robot2,
#   dsr_description2/urdf/m0609.urdf) is the nearest public one and stands in for it: its joint origins,
#   link masses, centres of mass and inertias, as that URDF gives them.
# - Mass properties for the apparent mass (`pfmd-explorer mass`, physics/robot_mass.h). With DH joints
#   (dh_*), centres_of_mass_m and inertias_kg_m2 are in DH frame i, the frame at the far end of link i, as
#   UR's DH page gives them; with URDF joints (urdf_joint_xyz_m, urdf_joint_rpy_rad: each joint turns about
#   the z axis of its origin frame) they are in the URDF link frames. Inertias are tensors about the
#   centre of mass, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] in kg m^2 (URDF's sign convention).
# - ASSUMED, NOT PUBLIC: rotor_inertias_kg_m2, the reflected drive inertia (gear ratio^2 x rotor and wave
#   generator) at each joint, which makes m_D; and tool_offset_m, where payload and contact sit in the
#   flange frame. Each has a `*_basis` saying how it was chosen.
# - A robot of your own from its URDF (the Panda below): `kinematics:` names the file (`urdf:`, relative to
#   this file) and the chain's fixed and flange links (`base_link`, `tool_link`); the URDF gives the joints,
#   link masses, centres of mass and inertias (explorer/io/urdf.h), robots.yaml what no URDF holds: the
#   joint configuration (one angle per joint of the chain, within the URDF's limits), rotor inertias, the
#   contact offset and the two-mass parameters, each with its basis.
# - aliases: other names a robot is found by (`--robot "Doosan M0607"`); names match case-insensitively.
# - moving_mass_kg: M, the total moving mass of the robot for ISO/TS 15066 Annex A
#   (m_R = M/2 + m_L); see each robot's `moving_mass_basis`.
#
# - stop_drive: the force-monitoring safety stop as the model's `drive: stop` runs it (physics/model.h,
#   PHYS_DRIVE_STOP): the contact force is compared with force_threshold_N once every controller cycle, at
#   a phase a test does not fix, so the model trips at the worst one (physics/stop_phase.h: one cycle after
#   a steady crossing; a transient above the threshold shorter than a cycle trips nothing alone);
#   after the reaction time the speed controller ramps the speed down at the braking deceleration and then
#   holds still; the motors' force at the contact point never exceeds drive_force_limit_N, so the drive
#   lags the ramp (and gives way at rest) when the contact pushes harder. Each robot's `basis:` says where
#   the numbers come from; the reaction time and deceleration are calibrated within plausible bands
#   (given there) against the seed's measurements (cases/calibration/README.md, Recalibration).
#
# CALIBRATED: the two-mass parameters of each payload (link_mass_kg = m_L, the link-side apparent mass
# at the contact point incl. payload and impactor; drive_mass_kg = m_D, the reflected drive inertia;
# joint_stiffness_N_per_mm = c_T) are NOT published. The UR10e's are fitted to the seed's Section 7
# measurements with physical anchors (Khatib's apparent mass from the kinematics above, harmonic-drive
# joint stiffness); the UR3e's and M0607's follow the same reasoning with no published target. Each
# payload's `basis:` says how; cases/calibration/README.md gives the procedure and what it reproduces.
#
# ANY PAYLOAD: a study's payloads_kg and `--payload` take any mass >= 0. A payload pinned in `payloads:`
# uses its values; any other one is computed from the robot's `payload_model:` (explorer/study/robot_payload.h):
# m_L = Khatib's link-side apparent mass at the joint configuration and contact offset (with the payload),
# m_D = Khatib's drive side with the rotor inertias x rotor_inertia_factor (calibrated: the factor that makes
# the kinematic m_D equal a pinned one), c_T = joint_stiffness_N_per_mm; each with its basis.

robots:
  - name: UR3e
    aliases: [Universal Robots UR3e]
    maker: Universal Robots
    rated_payload_kg: 3
    force_threshold_N: 50                           # seed Table 3
    speed_min_mm_s: 50                              # seed Table 3: 50...450 mm/s
    speed_max_mm_s: 450
    joint_configuration_deg: [-90, -120, -126, 247, -90, 0]   # seed Table 2
    moving_mass_kg: 8.80
    moving_mass_basis: >-
      sum of the six link masses below (design.md §5, UR's DH page); UR's published robot weight of
      11.2 kg also counts the fixed base, which does not move
    stop_drive:
      controller_cycle_ms: 2              # 500 Hz: the e-Series controller's real-time cycle
      reaction_time_ms: 8                # calibrated in its band, see basis
      brake_deceleration_m_per_s2: 17.5      # calibrated in its band, see basis
      drive_force_limit_N: 177            # elbow: 28 N m over 0.158 m, see basis
      basis: >-
        cycle: UR e-Series controllers run their control and safety loop at 500 Hz (RTDE, real-time
        interface). Reaction: 8 ms (after the worst phase's trip, one cycle after a steady crossing) and
        braking: 17.5 m/s^2 at the tool, calibrated within their plausible
        bands (reaction 2-250 ms: one to a few cycles of filtering of the force estimate, UR's CB3 manual
        gives 250 ms as the worst-case detection time of its TCP force limit; braking 2-20 m/s^2: a stop
        ramp of 0.1-0.3 s from the test speeds) against the seed's measured Section 7 and test plan with
        the seed's thresholds (Table 3), the same for every robot (cases/calibration/README.md,
        Recalibration). Force limit: the joint torque ratings (sizes 2, 2, 1, 0, 0, 0: 56, 56, 28, 12, 12,
        12 N m) over their lever arms along the impact direction at the Table 2 pose, scaled from the
        UR10e's (cases/calibration/README.md step 3) by the reach 0.457 / 1.184 m: 0.066, 0.046, 0.158,
        0.046 m; the elbow limits, 28 / 0.158 = 177 N (of order: the arms are scaled, not computed)
    payloads:
      - mass_kg: 2.1
        percent_of_rated_payload: 70                # seed Table 3
        link_mass_kg: 4.86                          # m_L, calibrated
        drive_mass_kg: 3.48                         # m_D, calibrated
        joint_stiffness_N_per_mm: 128               # c_T, calibrated
        basis: >-
          set by the UR10e's reasoning, no published target (cases/calibration/README.md): m_L = payload
          + 2.76 kg (Khatib link side, tool axis); m_D = 3.48 kg (Khatib with the rotor inertias x 5.4,
          the UR10e's calibrated factor); c_T = 0.52 x the UR10e's = 128 N/mm (harmonic-drive stiffness
          on the tool axis: about 73-135 vs 141-260 N/mm)
    payload_model:                                  # payloads not pinned above (robot_payload.h)
      rotor_inertia_factor: 5.39
      rotor_inertia_factor_basis: >-
        the factor on rotor_inertias_kg_m2 that makes Khatib's m_D at the pinned 2.1 kg payload equal its
        m_D of 3.48 kg (the UR10e's calibrated factor, 5.38, re-fitted to this robot's pinned value)
      joint_stiffness_N_per_mm: 128
      joint_stiffness_basis: the pinned payload's c_T (0.52 x the UR10e's calibrated 246 N/mm)
    kinematics:
      model: UR3e
      source: UR DH page and UniversalRobots ROS 2 description (config/ur3e/*.yaml)
      dh_d_m: [0.15185, 0, 0, 0.13105, 0.08535, 0.0921]
      dh_a_m: [0, -0.24355, -0.2132, 0, 0, 0]
      dh_alpha_deg: [90, 0, 0, 90, -90, 0]
      link_masses_kg: [1.98, 3.4445, 1.437, 0.871, 0.805, 0.261]
      # Centres of mass in DH frame i: UR's DH page ("center of mass"), as re-expressed in
      # UniversalRobots/Universal_Robots_ROS2_Description, config/ur3e/physical_parameters.yaml (release
      # 2.4.5; its comments give the mapping from the URDF link frames to UR's model values).
      centres_of_mass_m:
        - [0, -0.02, 0]
        - [0.13, 0, 0.1157]
        - [0.05, 0, 0.0238]
        - [0, 0, 0.01]
        - [0, 0, 0.01]
        - [0, 0, -0.02]
      # The same file's tensors ("generated using cylinder approximation"), turned from its cylinder
      # frames into DH frame i axes (axis of each cylinder: DH y for links 1, 4, 5; DH x for links 2, 3;
      # DH z for link 6).
      inertias_kg_m2:
        - [0.0080932, 0.005625, 0.0080932, 0, 0, 0]
        - [0.00961875, 0.0217285, 0.0217285, 0, 0, 0]
        - [0.00354375, 0.0065446, 0.0065446, 0, 0, 0]
        - [0.002085, 0.00225, 0.002085, 0, 0, 0]
        - [0.002085, 0.00225, 0.002085, 0, 0, 0]
        - [0.00013627, 0.00013627, 0.0001792, 0, 0, 0]
      mass_properties_source: >-
        centres of mass: UR's DH page via UniversalRobots/Universal_Robots_ROS2_Description
        config/ur3e/physical_parameters.yaml; inertias: that file's cylinder approximation (UR publishes
        no UR3e tensors), in DH frame axes
      rotor_inertias_kg_m2: [0.13, 0.13, 0.05, 0.02, 0.02, 0.02]   # ASSUMED
      rotor_inertia_basis: >-
        assumed, not public: order of magnitude of a frameless motor rotor of the joint's size (1/2 m r^2)
        times the gear ratio squared (101^2) for UR joint sizes 2, 2, 1, 0, 0, 0; to be calibrated
      tool_offset_m: [0, 0, 0.05]                                   # ASSUMED
      tool_offset_basis: >-
        assumed: payload and contact 50 mm out along the flange axis (the seed gives the impactor's
        diameter, 50 mm, not its length)

  - name: UR10e
    aliases: [Universal Robots UR10e]
    maker: Universal Robots
    rated_payload_kg: 10
    force_threshold_N: 100                          # seed Table 3
    speed_min_mm_s: 50                              # seed Table 3: 50...650 mm/s
    speed_max_mm_s: 650
    joint_configuration_deg: [-90, -120, -126, 67, 90, 0]     # seed Table 2
    moving_mass_kg: 29.10
    moving_mass_basis: >-
      sum of the six link masses below (design.md §5, UR's DH page); UR's published robot weight of
      33.5 kg also counts the fixed base, which does not move
    stop_drive:
      controller_cycle_ms: 2              # 500 Hz: the e-Series controller's real-time cycle
      reaction_time_ms: 8                # calibrated in its band, see basis
      brake_deceleration_m_per_s2: 17.5      # calibrated in its band, see basis
      drive_force_limit_N: 366            # elbow: 150 N m over 0.41 m, see basis
      basis: >-
        cycle: UR e-Series controllers run their control and safety loop at 500 Hz (RTDE, real-time
        interface). Reaction: 8 ms (after the worst phase's trip, one cycle after a steady crossing) and
        braking: 17.5 m/s^2 at the tool, calibrated within their plausible
        bands (reaction 2-250 ms: one to a few cycles of filtering of the force estimate, UR's CB3 manual
        gives 250 ms as the worst-case detection time of its TCP force limit; braking 2-20 m/s^2: a stop
        ramp of 0.1-0.3 s from the test speeds) against the seed's measured Section 7 and test plan with
        the seed's thresholds (Table 3), the same for every robot (cases/calibration/README.md,
        Recalibration). Force limit: the joint torque ratings (sizes 4, 4, 3, 2, 2, 2: 330, 330, 150, 56,
        56, 56 N m) over their lever arms along the impact direction at the Table 2 pose (0.17, 0.12, 0.41,
        0.12 m, cases/calibration/README.md step 3): the elbow limits, 150 / 0.41 = 366 N
    payloads:
      - mass_kg: 3.6
        percent_of_rated_payload: 36                # seed Table 3
        link_mass_kg: 8.89                          # m_L, calibrated
        drive_mass_kg: 12.93                        # m_D, calibrated
        joint_stiffness_N_per_mm: 246               # c_T, calibrated
        basis: >-
          calibrated (cases/calibration/README.md): m_L = payload + 5.29 kg arm share, the same for
          every payload (Khatib's link-side apparent mass along the tool axis at the Table 2 pose,
          `pfmd-explorer mass`: 4.9-5.4 kg); m_D = 12.93 kg for every payload (Khatib with robots.yaml's
          rotor inertias x 5.4: 12.8-13.3 kg); c_T = 246 N/mm (harmonic-drive joint stiffness on the
          tool axis: about 140-260 N/mm); a, m_D, c_T fitted with the SH70 pad to the seed's Section 7
          speeds (Nelder-Mead, calibrate.py); m_L + m_D <= 29.1 kg, the moving mass
      - mass_kg: 6.9
        percent_of_rated_payload: 69                # seed Table 3
        link_mass_kg: 12.19                         # m_L, calibrated
        drive_mass_kg: 12.93                        # m_D, calibrated
        joint_stiffness_N_per_mm: 246               # c_T, calibrated
        basis: >-
          calibrated (cases/calibration/README.md): m_L = payload + 5.29 kg arm share, the same for
          every payload (Khatib's link-side apparent mass along the tool axis at the Table 2 pose,
          `pfmd-explorer mass`: 4.9-5.4 kg); m_D = 12.93 kg for every payload (Khatib with robots.yaml's
          rotor inertias x 5.4: 12.8-13.3 kg); c_T = 246 N/mm (harmonic-drive joint stiffness on the
          tool axis: about 140-260 N/mm); a, m_D, c_T fitted with the SH70 pad to the seed's Section 7
          speeds (Nelder-Mead, calibrate.py); m_L + m_D <= 29.1 kg, the moving mass
      - mass_kg: 10.2
        percent_of_rated_payload: 102               # seed Table 3
        link_mass_kg: 15.49                         # m_L, calibrated
        drive_mass_kg: 12.93                        # m_D, calibrated
        joint_stiffness_N_per_mm: 246               # c_T, calibrated
        basis: >-
          calibrated (cases/calibration/README.md): m_L = payload + 5.29 kg arm share, the same for
          every payload (Khatib's link-side apparent mass along the tool axis at the Table 2 pose,
          `pfmd-explorer mass`: 4.9-5.4 kg); m_D = 12.93 kg for every payload (Khatib with robots.yaml's
          rotor inertias x 5.4: 12.8-13.3 kg); c_T = 246 N/mm (harmonic-drive joint stiffness on the
          tool axis: about 140-260 N/mm); a, m_D, c_T fitted with the SH70 pad to the seed's Section 7
          speeds (Nelder-Mead, calibrate.py); m_L + m_D <= 29.1 kg, the moving mass
    payload_model:                                  # payloads not pinned above (robot_payload.h)
      rotor_inertia_factor: 5.383
      rotor_inertia_factor_basis: >-
        calibrated: the factor on rotor_inertias_kg_m2 that makes Khatib's m_D at the pinned 6.9 kg payload
        equal the calibrated 12.93 kg (cases/calibration/README.md); it gives 13.26 kg at 3.6 kg and
        12.79 kg at 10.2 kg, where the table pins 12.93 kg (the old basis's x 5.4 rounded this)
      joint_stiffness_N_per_mm: 246
      joint_stiffness_basis: the calibrated c_T of the pinned payloads (the same for every payload)
    kinematics:
      model: UR10e
      source: UR DH page and UniversalRobots ROS 2 description (config/ur10e/*.yaml)
      dh_d_m: [0.1807, 0, 0, 0.17415, 0.11985, 0.11655]
      dh_a_m: [0, -0.6127, -0.57155, 0, 0, 0]
      dh_alpha_deg: [90, 0, 0, 90, -90, 0]
      link_masses_kg: [7.369, 13.051, 3.989, 2.1, 1.98, 0.615]
      # Centres of mass in DH frame i: UR's DH page ("center of mass"), as re-expressed in
      # UniversalRobots/Universal_Robots_ROS2_Description, config/ur10e/physical_parameters.yaml (release
      # 2.4.5; its comments give the mapping from the URDF link frames to UR's model values).
      centres_of_mass_m:
        - [0.021, 0, 0.027]
        - [0.38, 0, 0.158]
        - [0.24, 0, 0.068]
        - [0, 0.007, 0.018]
        - [0, 0.007, 0.018]
        - [0, 0, -0.026]
      # The same file's tensors (`tensor:`), whose inertial frames (`rotation:`) are the DH frame axes.
      # It gives wrist 2 the same tensor as wrist 1.
      inertias_kg_m2:
        - [0.03408, 0.03529, 0.02156, 0.00002, -0.00425, 0.00008]
        - [0.02814, 0.77068, 0.76943, 0.00005, -0.01561, 0.00002]
        - [0.01014, 0.30928, 0.30646, 0.00008, 0.00916, 0]
        - [0.00296, 0.00222, 0.00258, -0.00001, 0, -0.00024]
        - [0.00296, 0.00222, 0.00258, -0.00001, 0, -0.00024]
        - [0.00040, 0.00041, 0.00034, 0, 0, 0]
      mass_properties_source: >-
        UR's DH page via UniversalRobots/Universal_Robots_ROS2_Description
        config/ur10e/physical_parameters.yaml (centres of mass and tensors)
      rotor_inertias_kg_m2: [1.4, 1.4, 0.5, 0.13, 0.13, 0.13]     # ASSUMED
      rotor_inertia_basis: >-
        assumed, not public: order of magnitude of a frameless motor rotor of the joint's size (1/2 m r^2;
        size 4: 0.3 kg, 30 mm; size 3: 0.15 kg, 25 mm; size 2: 0.08 kg, 18 mm) times the gear ratio
        squared (101^2), joint sizes 4, 4, 3, 2, 2, 2 (MuJoCo Menagerie's ur10e.xml, whose own armature of
        0.1 kg m^2 on every joint is a simulation choice); to be calibrated
      tool_offset_m: [0, 0, 0.05]                                   # ASSUMED
      tool_offset_basis: >-
        assumed: payload and contact 50 mm out along the flange axis (the seed gives the impactor's
        diameter, 50 mm, not its length)

  - name: M0607
    aliases: [Doosan M0607]
    maker: Doosan Robotics
    rated_payload_kg: 6
    force_threshold_N: 50                           # seed Table 3
    speed_min_mm_s: 50                              # seed Table 3: 50...650 mm/s
    speed_max_mm_s: 650
    joint_configuration_deg: [0, -45, -90, 0, 45, 0]          # seed Table 2
    moving_mass_kg: 24.2
    moving_mass_basis: >-
      stand-in: sum of the link masses of the Doosan M0609 (24.2 kg), the nearest public model;
      Doosan publishes no M0607 data
    stop_drive:
      controller_cycle_ms: 1              # 1 kHz: Doosan's real-time control cycle
      reaction_time_ms: 8                # calibrated in its band, see basis
      brake_deceleration_m_per_s2: 17.5      # calibrated in its band, see basis
      drive_force_limit_N: 220            # ASSUMED, scaled from the UR10e, see basis
      basis: >-
        cycle: Doosan's controllers run real-time control at 1 kHz. Reaction and braking: as calibrated for
        the UR robots (8 ms, plausible 2-250 ms; 17.5 m/s^2, plausible 2-20 m/s^2; no M0607 target of its
        own). Force limit: no joint
        torque ratings of the M0607 are public here; the UR10e's 366 N scaled by payload x reach (torque
        demand, 6 kg x 0.9 m vs 10 kg x 1.3 m) over reach (lever arms): 366 x 0.415 / 0.69 = 220 N,
        uncertain by a factor 2
    payloads:
      - mass_kg: 0.6
        percent_of_rated_payload: 10                # seed Table 3
        link_mass_kg: 7.52                          # m_L, calibrated
        drive_mass_kg: 17.28                        # m_D, calibrated
        joint_stiffness_N_per_mm: 246               # c_T, calibrated
        basis: >-
          set by the UR10e's reasoning, no published target, M0609 stand-in data
          (cases/calibration/README.md): m_L = payload + 6.92 kg (Khatib link side, tool axis); m_D =
          17.28 kg = moving mass 24.2 kg - 6.92 kg, the bound (Khatib with the rotor inertias x 5.4
          gives 44 kg, more than the arm moves); c_T = the UR10e's 246 N/mm (joint torques about half,
          reach 0.9 vs 1.3 m; uncertain by a factor 2)
    payload_model:                                  # payloads not pinned above (robot_payload.h)
      rotor_inertia_factor: 1.933
      rotor_inertia_factor_basis: >-
        the factor on rotor_inertias_kg_m2 that makes Khatib's m_D at the pinned 0.6 kg payload equal its
        m_D of 17.28 kg (the moving-mass bound; M0609 stand-in data, no published target)
      joint_stiffness_N_per_mm: 246
      joint_stiffness_basis: the pinned payload's c_T (the UR10e's 246 N/mm; uncertain by a factor 2)
    kinematics:
      model: M0609
      source: >-
        stand-in for the unpublished M0607: DoosanRobotics/doosan-robot2,
        dsr_description2/urdf/m0609.urdf (joint origins, link masses, centres of mass, inertias)
      # The URDF's joint_1 ... joint_6 origins (each joint turns about its frame's z axis; the URDF rounds
      # pi/2 to 1.571). The joint positions of Table 2 are in the same convention (0: arm upright).
      urdf_joint_xyz_m:
        - [0, 0, 0.1345]
        - [0, 0.0062, 0]
        - [0.411, 0, 0]
        - [0, -0.368, 0]
        - [0, 0, 0]
        - [0, -0.121, 0]
      urdf_joint_rpy_rad:
        - [0, 0, 0]
        - [0, -1.571, -1.571]
        - [0, 0, 1.571]
        - [1.571, 0, 0]
        - [-1.571, 0, 0]
        - [1.571, 0, 0]
      link_masses_kg: [5.02, 8.04, 3.6, 3.57, 2.83, 1.16]
      # link_1 ... link_6 <inertial>: origin xyz (link frame) and inertia.
      centres_of_mass_m:
        - [7.2e-05, 0.036227, -0.003417]
        - [0.20447, 2.6e-05, 0.16005]
        - [-2.2e-05, -0.006867, 0.043445]
        - [4e-05, 0.097079, -0.10981]
        - [-6.8e-05, 0.003827, 0.031969]
        - [-3e-05, -4.5e-05, -0.0539]
      inertias_kg_m2:
        - [0.026195, 0.016899, 0.022944, 2.3904e-05, -1.3319e-05, -0.00071987]
        - [0.026743, 0.30084, 0.29898, -0.00019461, -0.00058734, -6.7892e-06]
        - [0.018342, 0.018239, 0.01326, 1.1302e-05, -4.5308e-06, -0.00099247]
        - [0.08035, 0.066005, 0.029763, -4.6119e-06, -8.1798e-06, -0.028996]
        - [0.014275, 0.012569, 0.0085318, 2.2026e-05, 3.3017e-06, 0.00045077]
        - [0.0080226, 0.0053992, 0.0053912, 1.371e-06, 6.3578e-06, 7.4676e-06]
      mass_properties_source: >-
        stand-in M0609: DoosanRobotics/doosan-robot2, dsr_description2/urdf/m0609.urdf (link <inertial>)
      rotor_inertias_kg_m2: [1.0, 1.0, 0.5, 0.13, 0.13, 0.13]     # ASSUMED
      rotor_inertia_basis: >-
        assumed, not public: chosen like the UR10e's for joints of similar torque (URDF effort limits
        163, 163, 96, 50, 50, 50 N m); to be calibrated
      tool_offset_m: [0, 0, 0.05]                                   # ASSUMED
      tool_offset_basis: >-
        assumed: payload and contact 50 mm out along the flange (link_6 z) axis

  # An example of a robot from its URDF, not of the seed's test plan: the test-plan values (force threshold,
  # speeds, payload) are examples chosen like the UR3e's, for a robot of its size.
  - name: Panda
    aliases: [Franka Emika Panda]
    maker: Franka Emika
    rated_payload_kg: 3                             # Franka's datasheet
    force_threshold_N: 50                           # EXAMPLE, as the UR3e's
    speed_min_mm_s: 50                              # EXAMPLE, as the UR3e's
    speed_max_mm_s: 450
    joint_configuration_deg: [0, -45, 0, -135, 0, 90, 45]    # Franka's "ready" pose, flange pointing down
    moving_mass_kg: 16.06
    moving_mass_basis: >-
      sum of the seven link masses of cases/robots/panda.urdf (Gaz et al. 2019, identified), the fixed base
      panda_link0 not counted
    payloads:
      - mass_kg: 1.0
        percent_of_rated_payload: 33                # EXAMPLE
        link_mass_kg: 4.33                          # m_L, Khatib
        drive_mass_kg: 0                            # m_D: no rotor inertias known
        joint_stiffness_N_per_mm: 128               # c_T, ASSUMED
        basis: >-
          example: m_L = 4.33 kg, Khatib's link-side apparent mass along the tool axis at the ready pose
          with the payload 50 mm out on the flange axis (`pfmd-explorer mass --robot Panda --payload 1`);
          m_D = 0 (a rigid robot: the Panda's reflected rotor inertias are not published, so the URDF robot
          has none); c_T assumed as the UR3e's 128 N/mm (without effect while m_D = 0)
    payload_model:                                  # payloads not pinned above (robot_payload.h)
      rotor_inertia_factor: 1
      rotor_inertia_factor_basis: >-
        no rotor inertias are known (the URDF holds none), so m_D = 0 whatever the factor
      joint_stiffness_N_per_mm: 128
      joint_stiffness_basis: assumed as the pinned payload's 128 N/mm (without effect while m_D = 0)
    kinematics:
      model: Panda
      source: >-
        cases/robots/panda.urdf: Franka's modified-DH table and the identified inertial parameters of
        Gaz et al., IEEE RA-L 4(4) 2019 (the file's comment gives the source)
      urdf: robots/panda.urdf
      base_link: panda_link0
      tool_link: panda_link8
      tool_offset_m: [0, 0, 0.05]                                   # ASSUMED
      tool_offset_basis: >-
        assumed: payload and contact 50 mm out along the flange axis (panda_link8 z), as for the UR robots
