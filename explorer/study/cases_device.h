/* explorer/study/cases_device.h: the pressure and force measurement devices (PFMDs) and the impactor the
 * robot carries (devices.yaml). The loader checks the schema and reports one line "FILE:LINE:COLUMN:
 * message" (cases_status.h); no function here exits the process. */
#ifndef EXPLORER_CASES_DEVICE_H
#define EXPLORER_CASES_DEVICE_H

#include <stddef.h>

#include "explorer/study/cases_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loads the impactor and devices of `path` into set (replacing them). Returns a status; msg may be NULL. */
cases_status cases_load_devices(const char *path, cases_set *set, char *msg, size_t msg_size);

/* Frees the set's impactor, devices and their file's path, and zeroes them (cases_free() frees all). */
void cases_free_devices(cases_set *set);

/* The device named `name` (case-insensitive), or NULL (also when name is NULL). */
const cases_device *cases_find_device(const cases_set *set, const char *name);

/* Sets the PFMD parts of *model a device determines: bumper mass, guide friction (sliding and static) and
 * the structure (front and coupling, mount; zeros: rigid). Neither may be NULL. */
void cases_device_apply(const cases_device *device, phys_model *model);

#ifdef __cplusplus
}
#endif

#endif
