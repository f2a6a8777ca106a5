/* explorer/study/cases.h: the data in cases/ - body areas (ISO/TS 15066), pad materials, PFMD devices, robots
 * and studies - read from YAML files (libyaml) into C structs.
 *
 * Files say the unit in every key (`force_N`, `spring_N_per_mm`, ...); the structs hold SI (N, Pa, N/m,
 * kg, m, m/s, rad, Hz, s), converted on loading. Every loader checks the schema: unknown keys (with the
 * nearest valid key as a suggestion), missing keys, wrong types and out-of-range values are reported as
 * one line "FILE:LINE:COLUMN: message" (1-based). No function here exits the process. */
#ifndef EXPLORER_CASES_H
#define EXPLORER_CASES_H

#include <stddef.h>

#include "explorer/study/cases_status.h"
#include "physics/model.h"
#include "physics/robot_mass.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Number of joints of every robot in cases/ (all are 6-axis arms). */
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

/* A PFMD damping pad. */
typedef struct cases_material {
  char *name;               /* "SH70" */
  double shore_a;           /* nominal hardness [Shore A] */
  double shore_a_tolerance; /* +- [Shore A] */
  phys_pad_law pad_law;     /* only Kelvin-Voigt in files for now */
  double stiffness;         /* c_D [N/m] */
  double damping;           /* d_D [N s/m] */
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
  double guide_friction;    /* [N] Coulomb friction of the free carrier on its guide */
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
  cases_loc loc;
} cases_payload;

/* Public kinematic data of a robot (or of a stand-in model). The joints are described either by standard
 * DH parameters (has_dh; centres of mass and inertias then in DH frame i, at the link's far end, as
 * Universal Robots publish them) or by URDF joint origins (has_urdf; each joint turns about the z axis of
 * its origin frame; centres of mass and inertias in the URDF link frames), never both. */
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
  double rotor_inertias[CASES_JOINTS]; /* [kg m^2] reflected (gear ratio^2 x rotor) at each joint */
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
  double joint_configuration[CASES_JOINTS]; /* [rad] at the impact position */
  double moving_mass;                       /* M [kg] for ISO/TS 15066 Annex A */
  char *moving_mass_basis;
  cases_payload *payloads;
  size_t payload_count;
  int has_kinematics;
  cases_kinematics kinematics;
  cases_loc loc;
} cases_robot;

/* One campaign of a study: one robot, its payloads x devices x body areas at a range of speeds. */
typedef struct {
  const cases_robot *robot;
  const cases_payload **payloads;
  size_t payload_count;
  const cases_device **devices;
  size_t device_count;
  const cases_body_area **body_areas;
  size_t body_area_count;
  double speed_from, speed_to, speed_step; /* [m/s] */
  int kinematic_masses;  /* 1 (`masses: kinematics`): m_L and m_D from the robot's kinematics at its joint
                            configuration (physics/robot_mass.h) instead of the payload table */
  int run_fixed;         /* 1: run each combination with the PFMD fixed (default) */
  int run_free;          /* 1: run each combination on the free carrier (default) */
  double *free_masses;   /* [kg] override of the devices' free masses; NULL: each device's own */
  size_t free_mass_count;
  cases_loc loc;
} cases_campaign;

/* Options of a study run. */
typedef struct {
  double dt;             /* [s] simulation step; 0 = automatic */
  phys_drive_mode drive; /* passive or stop */
  double onset_fraction; /* contact start t0 at this fraction of the peak force [-] */
  int device_trace;      /* 1: analyse the trace as the device records it (sampling, range, noise);
                            0: the trace at the simulation step (`trace: simulation`, the default) */
  char *output;          /* output directory */
} cases_study_options;

/* A published permissible speed a study reproduces (`published: speeds:`): exactly one of speed, gain
 * and faster_than is set. The study has one set-up (robot, payload, device, body area). */
typedef struct {
  char *method;          /* fixed, free, converted, converted_triangle or iso_annex_a */
  double free_mass;      /* [kg] the free mass of the figure; 0 for the fixed PFMD */
  double speed;          /* [m/s] the published speed; NAN: not this kind */
  double gain;           /* [-] published speed / fixed-PFMD speed - 1; NAN: not this kind */
  double faster_than;    /* [kg] the claim "faster than with this free mass" (a force curve below that
                            mass's); 0: not this kind */
  char *note;            /* why the reproduction differs, or a remark; may be NULL */
  cases_loc loc;
} cases_published_speed;

/* A published accuracy of the conversion over a study's free scenarios (`published: accuracy:`). */
typedef struct {
  char *method;              /* converted or converted_triangle */
  double mean_dx_rel;        /* [-] mean F_conv / F_free - 1 (seed Eq. 6.6); NAN: not published */
  double mean_dx_abs;        /* [N] mean F_conv - F_free (seed Eq. 6.7); NAN: not published */
  double share_conservative; /* [-] share with F_conv >= F_free; NAN: not published */
  char *note;                /* why the reproduction differs, or a remark; may be NULL */
} cases_published_accuracy;

/* What a study reproduces of a publication, and how close counts as reproduced (NAN: not judged). */
typedef struct {
  char *source;                    /* "seed §3, Figure 2"; NULL: the study reproduces nothing */
  cases_published_speed *speeds;
  size_t speed_count;
  cases_published_accuracy *accuracy;
  size_t accuracy_count;
  double tol_speed;                /* [-] relative deviation of a speed */
  double tol_gain;                 /* [-] deviation of a gain (0.05 = 5 percentage points) */
  double tol_share;                /* [-] deviation of the share conservative */
  double tol_mean_rel;             /* [-] deviation of a mean relative error */
  double tol_mean_abs;             /* [N] deviation of a mean absolute error */
} cases_published;

/* A study: what to run. Its pointers point into the cases_set it was loaded against. */
typedef struct cases_study {
  char *path;            /* the file it was read from */
  char *name;
  char *description;     /* may be NULL */
  cases_study_options options;
  cases_campaign *campaigns;
  size_t campaign_count;
  cases_published published;      /* published.source NULL: none */
  struct cases_study *companions; /* studies run with this one, into its output folder, whose results its
                                     report shows (`companions:`, files beside the study or in
                                     cases/studies); none of their own */
  size_t companion_count;
} cases_study;

/* One scenario family of an expanded study (it runs at every speed of its campaign). */
typedef struct {
  const cases_campaign *campaign;
  const cases_robot *robot;
  const cases_payload *payload;
  const cases_device *device;
  const cases_body_area *body_area;
  double free_mass; /* m_H [kg] of the free carrier; 0 for the fixed PFMD */
} cases_combination;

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
  cases_study *studies;            /* cases/studies/ *.yaml, in file-name order */
  size_t study_count;
} cases_set;

/* The cases/ directory to use: `explicit_dir` when not NULL or empty, else $PFMD_CASES when set and not
 * empty, else the compile-time PFMD_CASES_DIR (the source tree's cases/). Never NULL. */
const char *cases_dir(const char *explicit_dir);

/* Loads body_areas.yaml, materials.yaml, devices.yaml, robots.yaml and studies/ *.yaml from `dir` (NULL:
 * cases_dir(NULL)) into *set (zero-initialised or freed; emptied on failure) and links them. Returns
 * CASES_OK or an error with one line in msg (may be NULL). */
cases_status cases_load_all(const char *dir, cases_set *set, char *msg, size_t msg_size);

/* Loads the regions and body areas of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_body_areas(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Loads the pad materials of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_materials(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Loads the impactor and devices of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_devices(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Loads the robots of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_robots(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Resolves references between files (body area pads -> materials). Returns a status; msg may be NULL. */
cases_status cases_link(cases_set *set, char *msg, size_t msg_size);

/* Loads the study `path` into *study, resolving robots, payloads, devices and body areas in `set` (which
 * must outlive the study). Returns a status, msg may be NULL; on failure *study is empty. */
cases_status cases_load_study(const char *path, const cases_set *set, cases_study *study, char *msg,
                              size_t msg_size);

/* Frees everything a set holds and zeroes it; NULL is allowed. */
void cases_free(cases_set *set);

/* Frees everything a study holds and zeroes it; NULL is allowed. */
void cases_study_free(cases_study *study);

/* The body area with ISO/TS 15066 ID `id`, or NULL. */
const cases_body_area *cases_find_body_area(const cases_set *set, int id);

/* The body area named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_body_area *cases_find_body_area_by_name(const cases_set *set, const char *name);

/* The body region named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_region *cases_find_region(const cases_set *set, const char *name);

/* The pad material named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_material *cases_find_material(const cases_set *set, const char *name);

/* The device named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_device *cases_find_device(const cases_set *set, const char *name);

/* The robot named `name` or one of its aliases (case-insensitive), or NULL (also when name is NULL). */
const cases_robot *cases_find_robot(const cases_set *set, const char *name);

/* Builds the robot's arm (physics/robot_mass.h) from its kinematics, centres of mass, inertias and rotor
 * inertias (0 where the file gives none; see has_rotor_inertias). Returns CASES_OK, or CASES_ERR_INVALID
 * with one line in msg (may be NULL) saying what the robot lacks or which value the physics rejects.
 * Neither robot nor arm may be NULL. */
cases_status cases_robot_arm(const cases_robot *robot, phys_arm *arm, char *msg, size_t msg_size);

/* The robot's payload of `mass` [kg] (within 1 g), or NULL. */
const cases_payload *cases_find_payload(const cases_robot *robot, double mass);

/* The study named `name` (case-insensitive) among the set's studies, or NULL (also when name is NULL). */
const cases_study *cases_find_study(const cases_set *set, const char *name);

/* The transient force limit [N] of a body area: factor x quasi-static limit, or 0 when not permitted. */
double cases_transient_force_limit(const cases_body_area *area);

/* Number of speeds of a campaign: from, from + step, ... up to `to` (inclusive, up to rounding). */
size_t cases_campaign_speed_count(const cases_campaign *campaign);

/* The i-th speed [m/s] of a campaign (i < cases_campaign_speed_count()). */
double cases_campaign_speed(const cases_campaign *campaign, size_t i);

/* Counts a study's fixed and free combinations (either pointer may be NULL); returns their sum. */
size_t cases_study_count(const cases_study *study, size_t *fixed, size_t *free_count);

/* Expands a study into *out (malloc'd, caller frees; NULL when empty) and *count, in file order:
 * campaign, payload, device, body area, then fixed before each free mass. Returns CASES_OK or
 * CASES_ERR_NOMEM. Neither pointer may be NULL. */
cases_status cases_study_expand(const cases_study *study, cases_combination **out, size_t *count);

#ifdef __cplusplus
}
#endif

#endif
