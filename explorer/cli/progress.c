/* explorer/cli/progress.c: the progress of long runs (a bar on a terminal, lines elsewhere). */
#include "explorer/cli/progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

enum { SILENT = 0, BAR = 1, LINES = 2 };

double progress_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Items per second so far and the seconds still to go at that rate (0 when unknown). */
static void rate_eta(const progress *b, double *rate, double *eta) {
  double elapsed = progress_now() - b->start;
  *rate = elapsed > 0 ? (double)b->done / elapsed : 0;
  *eta = *rate > 0 ? (double)(b->total - b->done) / *rate : 0;
}

static void draw_bar(const progress *b) {
  double rate, eta;
  rate_eta(b, &rate, &eta);
  int width = 30, filled = b->total ? (int)(width * b->done / b->total) : width;
  fprintf(stderr, "\r  %s%s%-18s [%.*s%*s] %zu/%zu  %.0f/s  ETA %.0f s ", b->study ? b->study : "",
          b->study ? ": " : "", b->what, filled, "##############################", width - filled, "", b->done,
          b->total, rate, eta);
  fflush(stderr);
}

/* One line: the start ("0/1500"), the state on the way, or the end ("1500/1500 in 12.3 s"). */
static void draw_line(const progress *b, int end) {
  double rate, eta;
  rate_eta(b, &rate, &eta);
  fprintf(stderr, "%s%s%s %zu/%zu", b->study ? b->study : "", b->study ? ": " : "", b->what, b->done, b->total);
  if (end) fprintf(stderr, "%s in %.1f s\n", b->done < b->total ? " (stopped)" : "", progress_now() - b->start);
  else if (b->done == 0) fprintf(stderr, "\n");
  else fprintf(stderr, " (%.0f %%), %.0f/s, ETA %.0f s\n", 100.0 * (double)b->done / (double)b->total, rate, eta);
  fflush(stderr);
}

void progress_start(progress *b, const char *study, const char *what, size_t total, int enabled) {
  *b = (progress){.study = study, .what = what, .total = total};
  if (enabled && total > 0) b->mode = isatty(fileno(stderr)) ? BAR : LINES;
  b->start = b->last = progress_now();
  if (b->mode == BAR) draw_bar(b);
  if (b->mode == LINES) draw_line(b, 0);
}

void progress_step(progress *b, size_t n) {
  b->done += n;
  if (b->mode == SILENT) return;
  double t = progress_now();
  if (b->mode == BAR && (t - b->last >= 0.1 || b->done >= b->total)) {
    b->last = t;
    draw_bar(b);
  } else if (b->mode == LINES && t - b->last >= PROGRESS_LINE_INTERVAL && b->done < b->total) {
    b->last = t;
    draw_line(b, 0);
  }
}

void progress_end(progress *b) {
  if (b->mode == BAR) {
    draw_bar(b);
    fputc('\n', stderr);
  } else if (b->mode == LINES) {
    draw_line(b, 1);
  }
  b->mode = SILENT;
}
