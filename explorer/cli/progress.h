/* explorer/cli/progress.h: a progress bar on stderr (done/total, rate, ETA), drawn only when asked and
 * stderr is a terminal, and at most ten times a second. */
#ifndef EXPLORER_PROGRESS_H
#define EXPLORER_PROGRESS_H

#include <stddef.h>

typedef struct {
  const char *what;   /* "impacts" */
  size_t total, done;
  int on;             /* drawing */
  double start, last; /* [s] monotonic clock */
} progress;

/* Starts a bar for `total` items; draws only when `enabled` and stderr is a terminal. */
void progress_start(progress *bar, const char *what, size_t total, int enabled);

/* Counts `n` more items done and redraws when due. */
void progress_step(progress *bar, size_t n);

/* Draws the final state and ends the line. */
void progress_end(progress *bar);

/* Seconds on the monotonic clock. */
double progress_now(void);

#endif
