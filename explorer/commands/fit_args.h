/* explorer/commands/fit_args.h: `pfmd-explorer fit`'s command line as interpreted, and the fit run from it —
 * what cmd_fit.c (options), fit_build.c (the problem), fit_report.c and fit_material.c (the results) share.
 * Units are SI throughout. */
#ifndef EXPLORER_FIT_ARGS_H
#define EXPLORER_FIT_ARGS_H

#include <stddef.h>

#include "explorer/commands/fit_precontact.h"
#include "explorer/commands/model_options.h"
#include "explorer/io/trace_read.h"
#include "explorer/study/fit_forward.h"
#include "fit/fit.h"
#include "physics/trace.h"

#define FITCMD_PROG "pfmd-explorer fit"
#define FITCMD_MAX_TRACES 256

/* Bytes of one warning line. */
#define FITCMD_WARNING_SIZE 512

/* The settings of one trace: given after it, or before the first trace as every trace's default. */
typedef struct {
  mopt_test test;      /* its test: kind, speed [m/s] at contact, drop height, element */
  int kind_given;
  double mass;         /* [kg] --robot-mass: the moving mass of its impact or drop test; NAN: not given */
  double offset;       /* [s] --time-offset: tau fixed there (measured time = model time + tau); NAN: fitted */
  double noise;        /* [N] --noise: its noise standard deviation; NAN: estimated */
} fitcmd_settings;

/* One trace of the command line. */
typedef struct {
  const char *path;
  fitcmd_settings set; /* what its options said (the defaults filled in by fitcmd_build) */
  mopt_test test;      /* = set.test once filled */
  double offset;       /* [s] tau: the fixed value, or the start of the fitted one */
  int offset_fitted;   /* 1 unless --time-offset fixed it (time traces) */
  double model_onset;  /* [s] where the model at the start values rises through the same threshold */
  fitcmd_precontact pre; /* onset, baseline and noise of a time trace (compression: noise only) */
  double noise;        /* [N] the noise the trace is weighted by: --noise, else pre.noise */
  phys_trace data;     /* time [s] or displacement [m], force [N] */
  double model_peak;   /* [N] of the model at the initial values (plausibility and offset) */
} fitcmd_item;

/* The command line, interpreted. */
typedef struct {
  fitcmd_item items[FITCMD_MAX_TRACES];
  size_t count;
  fitcmd_settings defaults;               /* the per-trace options before the first trace */
  phys_model model;                       /* initial values of fitted, values of fixed parameters */
  const char *given_pad_stiffness, *given_pad_damping;
  int fitted[FORWARD_PARAM_COUNT];
  int fit_baseline_offset, fit_baseline_drift; /* --fit baseline_offset, baseline_drift (time traces) */
  int any_fitted;
  const char *hc_name; /* a Hunt-Crossley name given to --fit or --bound (force_at_1mm...), or NULL */
  double lower[FORWARD_PARAM_COUNT], upper[FORWARD_PARAM_COUNT]; /* NAN: default */
  const char *bound_text[16];
  size_t bound_count;
  fit_options options;
  double dt;                              /* [s] fixed step of the forward model; 0: automatic */
  int extrapolate;
  trace_read_options read;
  const char *cases_dir, *device_name, *material_name, *material_out;
  char material_out_name[128];            /* --material-name, else --material's; "" until known */
  int body_area;
  double shore_a, shore_tolerance;        /* NAN until given or taken from --material */
  int json;
  const char *chart;                      /* --chart FILE.png, or NULL */
} fitcmd_args;

/* The fit being run: forward model, problem, result (owned; freed by the command). */
typedef struct {
  forward_model *forward;
  fit_problem *problem;
  fit_result result;
  double dt;                              /* [s] the forward model's fixed step (at the end: the solution's) */
  int solves;                             /* fit_solve runs: 1, or more when the step was chosen again */
  int step_settled;                       /* 0: the step chosen at the last solution still differed */
  double params[FORWARD_PARAM_COUNT];     /* start values */
} fitcmd_run;

#endif
