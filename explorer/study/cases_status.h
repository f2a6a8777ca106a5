/* explorer/study/cases_status.h: how the readers of cases/ report - a status code, and where in a file a
 * value was written. Every failure also writes one line into the caller's buffer (base/error.h). */
#ifndef EXPLORER_CASES_STATUS_H
#define EXPLORER_CASES_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* Status of the cases calls; 0 is success. */
typedef enum {
  CASES_OK = 0,
  CASES_ERR_INVALID = 1, /* a file is not valid YAML or breaks the schema; msg is FILE:LINE:COLUMN: ... */
  CASES_ERR_IO = 2,      /* a file or directory cannot be opened or read; msg names it and the reason */
  CASES_ERR_NOMEM = 3    /* an allocation failed */
} cases_status;

/* Where a value was written: 1-based line and column in its file. */
typedef struct {
  int line;
  int column;
} cases_loc;

#ifdef __cplusplus
}
#endif

#endif
