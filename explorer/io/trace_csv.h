/* explorer/io/trace_csv.h: writing a force trace as CSV (time_s,force_N), atomically. */
#ifndef EXPLORER_TRACE_CSV_H
#define EXPLORER_TRACE_CSV_H

#include <stddef.h>

#include "physics/trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes `trace` to `path` as CSV with the header "time_s,force_N" and one row per sample, through a
 * temporary file renamed into place (explorer/io/outfile.h), creating missing folders.
 * Returns 0 on success, or -1 with one line in msg (may be NULL) naming the file and the system's reason;
 * the temporary file is then removed. */
int explorer_write_trace_csv(const char *path, const phys_trace *trace, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif

#endif
