/* physics/simulate.h: one impact, from contact to separation (or, with PHYS_STOP_FEATURES_CERTAIN, to
 * the point where its features are certain), and what it returns. */
#ifndef PHYS_SIMULATE_H
#define PHYS_SIMULATE_H

#include "physics/device.h"
#include "physics/model.h"
#include "physics/trace.h"
#include "physics/world.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Warnings of a run, as bits of phys_result.warnings. A warning never aborts a run or a sweep. */
enum {
  PHYS_WARN_DIVERGED = 1u << 0,      /* the state became non-finite or the energy grew: results invalid  */
  PHYS_WARN_SATURATED = 1u << 1,     /* the device clipped readings at its range                        */
  PHYS_WARN_NO_SEPARATION = 1u << 2, /* the robot stayed in contact (e.g. the stop drive clamps)        */
  PHYS_WARN_TIME_LIMIT = 1u << 3,    /* the run hit max_duration before it ended by itself             */
  PHYS_WARN_NO_CONTACT = 1u << 4,    /* the load cell never saw force                                   */
  PHYS_WARN_PAD_TABLE = 1u << 5      /* a tabulated pad was compressed past its last point (extrapolated) */
};
#define PHYS_WARN_COUNT 6

/* What one run returns. Zero-initialise before the first run; reuse across runs to keep the storage. */
typedef struct {
  phys_trace load_cell;          /* F_I = c_S x spring compression at every step [N]                   */
  phys_trace_features features;  /* of load_cell                                                        */
  phys_trace recorded;           /* load_cell as the device records it (empty without a device)        */
  phys_trace_features recorded_features; /* of recorded (zeros without a device)                        */
  double energy_error;   /* |E - E_in| / E_in at the end of the run, E = kinetic + elastic + dissipated,
                            E_in = initial kinetic energy + work of the drive [-]                       */
  double max_pad_compression;    /* [m] */
  double dt;                     /* [s] the step used */
  long steps;                    /* Bullet steps taken (the approach before contact takes none)          */
  double end_time;               /* [s] time of the trace's last sample                                 */
  double trip_time;              /* [s] drive STOP: when the stop tripped (the worst phase of the
                                    controller's cycle, stop_phase.h); NAN when it did not (or the drive
                                    is passive)                                                           */
  unsigned warnings;             /* PHYS_WARN_* bits */
} phys_result;

/* Runs one impact of `model` in `world` and fills *result. With a device (may be NULL) the load-cell
 * trace is also recorded as that device would. Returns PHYS_OK (check result->warnings) or an error with
 * a message for invalid input or an engine failure. */
phys_status phys_simulate(phys_world *world, const phys_model *model, const phys_options *options,
                          const phys_device *device, phys_result *result, char *msg, size_t msg_size);

/* Frees the storage of *result (not the struct); NULL is allowed. */
void phys_result_free(phys_result *result);

/* Short name of one warning bit ("diverged", "saturated", "no_separation", "time_limit", "no_contact",
 * "pad_beyond_table"), or NULL for an unknown bit. */
const char *phys_warning_name(unsigned bit);

#ifdef __cplusplus
}
#endif

#endif
