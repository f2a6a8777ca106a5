/* explorer/study/cases_types.h: the data of the four case files - body areas (ISO/TS 15066), pad
 * materials, PFMD devices, robots - as C structs, and the set that holds them with the studies.
 *
 * Files say the unit in every key (`force_N`, `spring_N_per_mm`, ...); the structs hold SI (N, Pa, N/m,
 * kg, m, m/s, rad, Hz, s), converted on loading. Types only: cases_body.h, cases_device.h, cases_robot.h
 * and cases.h have the functions. */
#ifndef EXPLORER_CASES_TYPES_H
#define EXPLORER_CASES_TYPES_H

#include <stddef.h>

#include "explorer/io/urdf.h"
#include "explorer/study/cases_status.h"
#include "physics/model.h"
#include "physics/robot_mass.h"

/* Most free masses a device or a campaign lists (each one a free combination of every fixed one). */
#define CASES_MAX_FREE_MASSES 64

#ifdef __cplusplus
extern "C" {
#endif

/* Number of joints of a robot given by DH parameters or URDF joint origins in robots.yaml (6-axis arms); a
 * robot from a URDF file has the joints of its chain (cases_robot.joint_count, at most PHYS_ARM_MAX_JOINTS). */
#define CASES_JOINTS 6

/* A body region of ISO/TS 15066 Table A.3. */
typedef struct {
  char *name;              /* "chest" */
  double spring_stiffness; /* K [N/m], effective spring constant */
  double effective_mass;   /* m_H [kg], effective mass */
  cases_loc loc;
} cases_region;

struct cases_material;

/* A body area of ISO/TS 15066 Table A.2 with the PFMD set-up that mimics it. */
typedef struct {
  int id;                     /* 1..29 */
  char *name;                 /* "sternum" */
  const cases_region *region; /* its Table A.3 region (in the same set) */
  double pressure_limit;      /* quasi-static pressure limit [Pa] */
  double force_limit;         /* quasi-static force limit [N] */
  double transient_factor;    /* transient limit = factor x quasi-static; 0: transient contact not permitted */
  double pfmd_spring;         /* c_S [N/m], the PFMD spring for this area */
  char *pfmd_pad;             /* the pad's material name, e.g. "SH70" */
  const struct cases_material *pfmd_material; /* resolved by cases_link(); NULL before */
  char *pfmd_basis;           /* how the spring/pad was chosen ("seed Table 3", "nearest practice spring") */
  cases_loc loc;              /* of the entry */
  cases_loc pad_loc;          /* of the pad name, for cross-file errors */
} cases_body_area;

/* A PFMD damping pad: Kelvin-Voigt, Hunt-Crossley or a tabulated curve (physics/model.h's laws). */
typedef struct cases_material {
  char *name;               /* "SH70" */
  double shore_a;           /* nominal hardness [Shore A] */
  double shore_a_tolerance; /* +- [Shore A] */
  phys_pad_law pad_law;
  double stiffness;         /* c_D: [N/m] Kelvin-Voigt; [N/m^n] Hunt-Crossley (force_at_1mm_N / (1 mm)^n) */
  double damping;           /* d_D: [N s/m] Kelvin-Voigt; [N s/m^(n+1)] Hunt-Crossley (alpha c_D) */
  double exponent;          /* n [-], Hunt-Crossley */
  int table_count;          /* tabulated: points of the quasi-static curve */
  double table_compression[PHYS_PAD_TABLE_MAX]; /* [m] */
  double table_force[PHYS_PAD_TABLE_MAX];       /* [N] */
  double loss_factor;       /* eta [-], tabulated */
  double loss_frequency;    /* [Hz] the frequency eta holds at, tabulated */
  int illustrative;         /* 1: placeholder values, not identified from measurements */
  cases_loc loc;
} cases_material;

/* The impactor (tool simulant) the robot carries. */
typedef struct {
  char *shape;     /* "cylinder" */
  double diameter; /* [m] */
} cases_impactor;

/* A pressure and force measurement device (PFMD). */
typedef struct {
  char *name;               /* "KOLROBOT" */
  char *maker;              /* "IFA" */
  double range_min;         /* [N] */
  double range_max;         /* [N] readings above are clipped */
  double sample_rate;       /* [Hz] */
  double *free_masses;      /* [kg] total masses of the free carrier (m_H of free tests) */
  size_t free_mass_count;
  double bumper_mass;       /* m_B [kg] */
  char *bumper_mass_basis;  /* how m_B was chosen */
  double guide_friction;    /* [N] Coulomb friction of the free carrier on its guide (sliding) */
  double guide_static_friction; /* [N] to break it away; guide_friction unless the file gives it */
  double front_mass;        /* [kg] free set-up: front (housing, load cell) on the carrier; 0: rigid carrier */
  double coupling_stiffness; /* [N/m] front to carrier; 0 unless the file gives the structure */
  double coupling_damping;  /* [N s/m] */
  double mount_mass;        /* [kg] fixed set-up: the mount under the PFMD; 0: rigid */
  double mount_stiffness;   /* [N/m] mount to ground; 0 unless the file gives it */
  double mount_damping;     /* [N s/m] */
  char *structure_basis;    /* where the structure's values come from (NULL without one) */
  double noise_std;         /* [N] recording noise; 0 unless the file gives noise_std_N */
  cases_loc loc;
} cases_device;

/* One payload of a robot with the two-mass parameters at the contact point. */
typedef struct {
  double mass;            /* payload [kg] */
  double percent_of_rated; /* payload as % of the rated payload */
  double link_mass;       /* m_L [kg], link-side apparent mass incl. payload and impactor */
  double drive_mass;      /* m_D [kg], reflected drive inertia; 0 for a rigid robot */
  double joint_stiffness; /* c_T [N/m] */
  char *basis;            /* how m_L, m_D, c_T were chosen */
  int from_kinematics;    /* 0: pinned in robots.yaml's payload table; 1: computed (robot_payload.h) */
  int above_rated;        /* 1: mass exceeds the robot's rated payload */
  cases_loc loc;
} cases_payload;

/* How a robot's payloads that robots.yaml does not pin get their two-mass parameters (`payload_model:`,
 * explorer/study/robot_payload.h): m_L and m_D from Khatib's apparent mass at the joint configuration and
 * contact offset, m_D with the rotor inertias scaled by a calibrated factor, c_T as given. */
typedef struct {
  int given;                   /* 1 when the robot has a payload_model */
  double rotor_inertia_factor; /* [-] on rotor_inertias_kg_m2: makes Khatib's m_D the calibrated one */
  char *rotor_inertia_factor_basis;
  double joint_stiffness;      /* c_T [N/m] of every unpinned payload */
  char *joint_stiffness_basis;
} cases_payload_model;

/* Public kinematic data of a robot (or of a stand-in model). The joints are described either by standard
 * DH parameters (has_dh; centres of mass and inertias then in DH frame i, at the link's far end, as
 * Universal Robots publish them), by URDF joint origins (has_urdf; each joint turns about the z axis of
 * its origin frame; centres of mass and inertias in the URDF link frames), or by a URDF file (has_urdf_file:
 * the chain from base_link to tool_link, read when the robots file is loaded), only one of them. */
typedef struct {
  char *model;                        /* the robot the data belongs to ("M0609" for a stand-in) */
  char *source;                       /* where it comes from */
  int has_dh;                         /* 1 when the DH arrays below are given */
  double dh_d[CASES_JOINTS];          /* [m] */
  double dh_a[CASES_JOINTS];          /* [m] */
  double dh_alpha[CASES_JOINTS];      /* [rad] */
  double dh_theta_offset[CASES_JOINTS]; /* [rad] theta at joint position 0; 0 unless the file gives them */
  int has_urdf;                       /* 1 when the URDF joint origins below are given */
  double urdf_xyz[CASES_JOINTS][3];   /* [m] joint origin in the previous link's frame */
  double urdf_rpy[CASES_JOINTS][3];   /* [rad] its roll, pitch, yaw */
  double link_masses[CASES_JOINTS];   /* [kg] */
  int has_mass_properties;            /* 1 when centres of mass and inertias are given */
  double centres_of_mass[CASES_JOINTS][3]; /* [m] in the frame the joint description implies (above) */
  double inertias[CASES_JOINTS][6];   /* [kg m^2] about the centre of mass: xx, yy, zz, xy, xz, yz */
  char *mass_properties_source;       /* where centres of mass and inertias come from */
  int has_rotor_inertias;             /* 1 when reflected rotor inertias are given */
  int has_urdf_file;                  /* 1 when the robot comes from a URDF file (urdf_path) */
  char *urdf_path;                    /* the file as given, resolved against the robots file's folder */
  char *base_link, *tool_link;        /* the chain's ends in it */
  urdf_robot urdf;                    /* what the file holds: the arm (rotor inertias 0), joints, limits */
  double rotor_inertias[PHYS_ARM_MAX_JOINTS]; /* [kg m^2] reflected (gear ratio^2 x rotor) at each joint */
  char *rotor_inertia_basis;          /* how they were chosen (not public: assumed values say so) */
  int has_tool_offset;                /* 1 when a default contact point is given */
  double tool_offset[3];              /* [m] contact point and payload in the flange frame */
  char *tool_offset_basis;            /* how it was chosen */
} cases_kinematics;

/* A robot of the test plan. */
typedef struct {
  char *name;                               /* "UR10e" */
  char **aliases;                           /* other names it is found by (may be none) */
  size_t alias_count;
  char *maker;
  double rated_payload;                     /* [kg] */
  double force_threshold;                   /* [N] contact force that trips the safety stop */
  double speed_min, speed_max;              /* [m/s] speed range of the tests */
  int joint_count;                          /* CASES_JOINTS, or the joints of the URDF file's chain */
  double joint_configuration[PHYS_ARM_MAX_JOINTS]; /* [rad] at the impact position, joint_count of them */
  double moving_mass;                       /* M [kg] for ISO/TS 15066 Annex A */
  char *moving_mass_basis;
  cases_payload *payloads;
  size_t payload_count;
  cases_payload_model payload_model;        /* for payloads not in `payloads` */
  int has_kinematics;
  cases_kinematics kinematics;
  int has_stop_drive;                       /* 1 when the file gives the safety stop's drive (stop_drive:) */
  double controller_cycle;                  /* [s] the force monitoring's cycle */
  double reaction_time;                     /* [s] from the trip to the start of braking */
  double brake_deceleration;                /* [m/s^2] of the braking ramp */
  double drive_force_limit;                 /* [N] the drives' largest force at the contact point */
  char *stop_drive_basis;                   /* where these come from */
  cases_loc loc;
} cases_robot;

/* Everything in a cases/ directory. Zero-initialise before the first load; free with cases_free().
 * The structs point into each other (body area -> region, material; study -> robot, device, ...), so
 * replacing one part with a cases_load_*() call leaves studies loaded against the set pointing at freed
 * memory: reload them (cases_load_all() does everything in order). */
typedef struct {
  char *dir;                       /* the directory loaded by cases_load_all(); NULL otherwise */
  char *body_areas_path;           /* the files each part came from (for cross-file messages) */
  char *materials_path;
  char *devices_path;
  char *robots_path;
  cases_region *regions;
  size_t region_count;
  cases_body_area *body_areas;
  size_t body_area_count;
  cases_material *materials;
  size_t material_count;
  cases_impactor impactor;
  cases_device *devices;
  size_t device_count;
  cases_robot *robots;
  size_t robot_count;
  struct cases_study *studies;     /* cases/studies/ *.yaml, in file-name order (study_types.h) */
  size_t study_count;
} cases_set;

#ifdef __cplusplus
}
#endif

#endif
