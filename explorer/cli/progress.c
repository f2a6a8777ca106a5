/* explorer/cli/progress.c: the progress bar of long runs. */
#include "explorer/cli/progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

double progress_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void draw(const progress *b) {
  double elapsed = progress_now() - b->start;
  double rate = elapsed > 0 ? (double)b->done / elapsed : 0;
  double eta = rate > 0 ? (double)(b->total - b->done) / rate : 0;
  int width = 30, filled = b->total ? (int)(width * b->done / b->total) : width;
  fprintf(stderr, "\r  %-18s [%.*s%*s] %zu/%zu  %.0f/s  ETA %.0f s ", b->what, filled,
          "##############################", width - filled, "", b->done, b->total, rate, eta);
  fflush(stderr);
}

void progress_start(progress *b, const char *what, size_t total, int enabled) {
  *b = (progress){.what = what, .total = total, .on = enabled && total > 0 && isatty(fileno(stderr))};
  b->start = b->last = progress_now();
  if (b->on) draw(b);
}

void progress_step(progress *b, size_t n) {
  b->done += n;
  if (!b->on) return;
  double t = progress_now();
  if (t - b->last < 0.1 && b->done < b->total) return;
  b->last = t;
  draw(b);
}

void progress_end(progress *b) {
  if (!b->on) return;
  draw(b);
  fputc('\n', stderr);
}
