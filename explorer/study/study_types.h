/* explorer/study/study_types.h: a study - what to run (campaigns over the case files, options) and what it
 * reproduces of a publication (`published:`) - and the scenario families it expands into, as C structs in
 * SI units. Types only: study.h, study_expand.h and cases.h have the functions. */
#ifndef EXPLORER_STUDY_TYPES_H
#define EXPLORER_STUDY_TYPES_H

#include <stddef.h>

#include "explorer/study/cases_types.h"
#include "physics/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most model parameters a study varies (`vary:`); each one is a configuration parameter of the store. */
#define CASES_MAX_VARY 6

/* One model parameter a study varies (`vary:`): its values, each a dimension of the grid. */
typedef struct {
  int parameter;  /* mopt_id (explorer/study/model_params.h) */
  double *values; /* [SI unit of the parameter], count of them, distinct */
  size_t count;
  cases_loc loc;  /* of its key */
  double shown_per_si; /* a value in the option's bare unit, as a study gives it: value x this ("N/mm" per "N/m") */
} cases_vary;

/* A model parameter set to one value in one combination (a point of the `vary:` grid). */
typedef struct {
  int parameter; /* mopt_id */
  double value;  /* [SI] */
} cases_override;

/* Most uncertain parameters of a study's `uncertainty:` block. */
#define CASES_MAX_UNCERTAIN 8

/* One uncertain model parameter: its distribution, absolute or relative to the scenario's own value. */
typedef struct {
  int parameter; /* mopt_id */
  int kind;      /* unc_kind (explorer/study/uncertainty.h): uniform, normal, lognormal */
  int relative;  /* 1: b is a fraction of the scenario's value (its `vary:` point's or the case files'),
                    a unused; 0: a, b absolute [SI] as unc_distribution */
  double a, b;
  cases_loc loc;
} cases_uncertain;

/* A study's `uncertainty:` block: Monte Carlo over tolerances. Sample k (< samples) is row k of the Latin
 * hypercube A; with sobol the design adds B (rows samples .. 2 samples - 1) and the AB_i of Saltelli
 * (rows (2 + i) samples + j), for Sobol' indices. */
typedef struct cases_uncertainty {
  size_t samples;        /* n; 0: the study has no uncertainty block */
  unsigned long seed;
  int sobol;             /* 1: run the Saltelli design too (n (d + 2) samples in all) */
  cases_uncertain parameters[CASES_MAX_UNCERTAIN];
  size_t count;          /* d */
  double *u;             /* design rows x d, values in (0, 1): the quantiles of each sample */
  size_t rows;           /* n, or n (d + 2) with sobol */
} cases_uncertainty;

/* One campaign of a study: one robot, its payloads x devices x body areas at a range of speeds. */
typedef struct {
  const cases_robot *robot;
  const cases_payload **payloads;  /* the robot's pinned payloads, or entries of computed_payloads */
  size_t payload_count;
  cases_payload *computed_payloads; /* payload_count slots; those not pinned in robots.yaml are computed
                                       from the robot's payload model (robot_payload.h) and owned here */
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
  const cases_material *pad; /* `pad:` the material of every body area's PFMD pad here; NULL: each area's */
  const cases_uncertainty *uncertainty; /* the study's; NULL: none */
  cases_vary vary[CASES_MAX_VARY]; /* the model parameters it varies (the study's `vary:` and its own),
                                      in the table's order; vary_count 0: none */
  size_t vary_count;
  cases_loc loc;
} cases_campaign;

/* Options of a study run. */
typedef struct {
  double dt;             /* [s] simulation step; 0 = automatic */
  phys_drive_mode drive; /* passive or stop */
  double onset_fraction; /* contact start t0 at this fraction of the peak force [-] */
  int device_trace;      /* 1: analyse the trace as the device records it (sampling, range, noise);
                            0: the trace at the simulation step (`trace: simulation`, the default) */
  int whole_contact;     /* 1: every impact runs until the PFMD lets go (`run_until: separation`), for the
                            contact duration; 0: until the peak, t0, p and p_app are certain (`run_until:
                            features`, the default: the rebound after the peak decides nothing a sweep
                            stores, and skipping it saves about 40 % of the steps) */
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
  cases_uncertainty *uncertainty; /* `uncertainty:` (malloc'd, so campaigns may point at it); NULL: none */
  cases_set *extras;     /* the study's own case files (`materials:`, `robots:`, relative to it), one set
                            each, searched before the cases/ set; its campaigns may point into them */
  size_t extra_count;
} cases_study;

/* One scenario family of an expanded study (it runs at every speed of its campaign). */
typedef struct {
  const cases_campaign *campaign;
  const cases_robot *robot;
  const cases_payload *payload;
  const cases_device *device;
  const cases_body_area *body_area;
  double free_mass; /* m_H [kg] of the free carrier; 0 for the fixed PFMD */
  cases_override overrides[CASES_MAX_VARY]; /* its point of the campaign's `vary:` grid */
  size_t override_count;                    /* 0: the case files' values as they are */
  size_t sample;    /* 0: not a sample; k + 1: row k of its campaign's uncertainty design */
} cases_combination;

#ifdef __cplusplus
}
#endif

#endif
