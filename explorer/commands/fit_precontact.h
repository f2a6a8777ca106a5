/* explorer/commands/fit_precontact.h: what a measured time trace says outside its contact — its onset, its
 * baseline (the reading offset and drift of the load cell) and its noise — from which `fit` aligns the
 * trace, subtracts or starts the baseline, and weights the residuals. The baseline samples are those
 * before the contact and, for an impact test (whose force returns to 0 once the robot separates), those
 * after it: the drift is then resolved over the whole trace instead of extrapolated from its start. */
#ifndef EXPLORER_FIT_PRECONTACT_H
#define EXPLORER_FIT_PRECONTACT_H

#include <stddef.h>

/* Fewest samples before the contact from which a baseline and the noise are estimated. */
#define FITCMD_PRECONTACT_MIN 20

/* A drift is taken into the default baseline only when it exceeds this many of its standard errors. */
#define FITCMD_DRIFT_SIGNIFICANCE 3.0

/* The smallest noise taken, as a fraction of the peak (a noise-free synthetic trace would weigh without
 * bound otherwise). */
#define FITCMD_NOISE_FLOOR 1e-4

/* What the samples before the contact give. */
typedef struct {
  size_t samples;          /* before the contact (those with x < end) */
  double end;              /* [s] where they end: ahead of the onset by the rise from 10 % to 50 % of the peak
                              (levels above the median of the samples before 50 %: a provisional baseline) */
  size_t samples_after;    /* after the contact (x > start_after; impact tests only, else 0) */
  double start_after;      /* [s] where they start: after the last fall through 10 % of the peak by the fall
                              from 50 % to 10 % */
  double baseline_offset;  /* [N] at the trace's first sample: the median before the contact (drift removed;
                              with too few samples there, the median after it); 0 with too few of both */
  double baseline_drift;   /* [N/s]; 0 unless significant (FITCMD_DRIFT_SIGNIFICANCE) */
  double drift_estimate;   /* [N/s] the medians' slope before to after the contact, significant or not (0
                              without samples after the contact) */
  double drift_std_error;  /* [N/s] its standard error (NAN without samples after the contact) */
  double noise;            /* [N] standard deviation of the noise: 1.4826 MAD of the baseline samples about
                              their line, or from the whole trace's second differences (below) when they
                              are too few or clipped at 0 (a fifth of them read exactly 0) */
  int noise_from_precontact; /* 1: from the baseline samples; 0: from second differences */
  int baseline_estimated;  /* 1: enough samples before or after the contact (FITCMD_PRECONTACT_MIN); else
                              baseline 0 */
  int clipped;             /* 1: a fifth of the baseline samples read exactly 0 (a device clipping at 0) */
  double onset;            /* [s] the first rise through threshold above the baseline (interpolated) */
  double threshold;        /* [N] that threshold above the baseline: max(4 noise, 2 % of the peak) */
  double peak;             /* [N] the largest force above the baseline */
} fitcmd_precontact;

/* The analysis of samples (t[i] [s] strictly increasing, f[i] [N]), n >= 3 into *out; `after`: use the
 * samples after the contact too (impact tests). Without enough baseline samples the baseline is 0 and the noise comes from the median absolute second
 * difference of the whole trace (robust to the pulse's curvature, which at kHz rates is far below noise).
 * Returns 0, or -1 when out of memory. */
int fitcmd_precontact_analyse(const double *t, const double *f, size_t n, int after, fitcmd_precontact *out);

/* The noise [N] of a force series f[0..n) from its median absolute second difference (n >= 3; 0 when
 * shorter): sigma = 1.4826 MAD / sqrt(6) for independent noise. Returns -1 when out of memory, else 0. */
int fitcmd_noise_from_differences(const double *f, size_t n, double *noise);

/* The first time t where f - baseline(t) rises through `threshold`, searching back from sample `from`
 * (interpolated between samples); t[0] when it starts above. baseline(t) = b + s (t - t[0]). */
double fitcmd_rise_time(const double *t, const double *f, size_t from, double b, double s, double threshold);

#endif
