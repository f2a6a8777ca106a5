/* explorer/cli/progress.h: the progress of a long run's phase on stderr, when asked.
 *
 * On a terminal: a bar redrawn in place at most ten times a second ("seed_test_plan: impacts [###  ]
 * 300/1500  45/s  ETA 27 s"). Elsewhere (a log file, a pipe, CI): whole lines, one when the phase starts,
 * one every PROGRESS_LINE_INTERVAL seconds and one when it ends, each naming the study and the phase. Not
 * thread-safe: call progress_step under the caller's lock. */
#ifndef EXPLORER_PROGRESS_H
#define EXPLORER_PROGRESS_H

#include <stddef.h>

/* [s] between two progress lines when stderr is not a terminal. */
#define PROGRESS_LINE_INTERVAL 5.0

typedef struct {
  const char *study;  /* "seed_test_plan"; may be NULL */
  const char *what;   /* the phase: "impacts" */
  size_t total, done;
  int mode;           /* 0 silent, 1 a bar on a terminal, 2 lines */
  double start, last; /* [s] monotonic clock */
} progress;

/* Starts the progress of phase `what` of `study` (may be NULL) over `total` items; silent unless
 * `enabled` and total > 0. The strings must outlive the phase. */
void progress_start(progress *bar, const char *study, const char *what, size_t total, int enabled);

/* Counts `n` more items done and draws when due. */
void progress_step(progress *bar, size_t n);

/* Ends the phase: the final state (done of total, and the time taken). */
void progress_end(progress *bar);

/* Seconds on the monotonic clock. */
double progress_now(void);

#endif
