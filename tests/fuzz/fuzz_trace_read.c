/* tests/fuzz/fuzz_trace_read.c: libFuzzer harness for the trace reader (explorer/io/trace_read.h).
 *
 * Each input is a file's bytes, read by trace_read_stream through fmemopen: once with the defaults
 * (columns from the header), twice with the columns and units given as options (headerless files), once
 * with small limits on bytes and samples (the limit errors), and once as a compression test (displacement
 * and force columns named by the header). The reader's promises are checked, so a violation is a crash
 * the fuzzer reports:
 *   - success: at least two samples, every time (displacement) and force finite, times strictly
 *     increasing, the info consistent with the trace; the trace analysis (physics/trace.h) then runs on it
 *     and what it reports on success is finite where the header says it is;
 *   - success within the limits: no more samples than options.max_samples (nor bytes than max_bytes);
 *   - failure: the trace is empty and the message is one non-empty line "NAME:LINE: ...";
 *   - trace_read_unit_name of the input's first bytes is NULL or a unit the reader reports.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/io/trace_read.h"
#include "physics/trace.h"

#define CHECK(cond)                                                                  \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      fprintf(stderr, "fuzz_trace_read: %s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      abort();                                                                       \
    }                                                                                \
  } while (0)

static void read_once(const uint8_t *data, size_t size, const trace_read_options *options, phys_trace *trace) {
  /* fmemopen needs a writable buffer and rejects size 0 on some libcs: keep one spare byte. */
  char *buf = malloc(size + 1);
  if (!buf) return;
  if (size) memcpy(buf, data, size);
  buf[size] = '\0';
  FILE *in = fmemopen(buf, size ? size : 1, "r");
  if (!in) {
    free(buf);
    return;
  }
  if (size == 0) (void)fgetc(in); /* an empty stream: consume the spare byte */
  trace_read_info info;
  char msg[512];
  memset(msg, 'x', sizeof msg);
  trace_read_status st = trace_read_stream(in, "fuzz.csv", options, trace, &info, msg, sizeof msg);
  fclose(in);
  free(buf);
  if (st == TRACE_READ_OK) {
    CHECK(trace->n >= 2);
    if (options && options->max_samples) CHECK(trace->n <= options->max_samples);
    if (options && options->max_bytes) CHECK(size <= options->max_bytes);
    CHECK(info.samples == trace->n);
    CHECK(info.time_column >= 1 && info.force_column >= 1 && info.time_column != info.force_column);
    CHECK(info.time_unit && info.force_unit);
    CHECK(memchr(info.time_label, '\0', sizeof info.time_label));
    CHECK(memchr(info.force_label, '\0', sizeof info.force_label));
    for (size_t i = 0; i < trace->n; i++) {
      CHECK(isfinite(trace->time[i]) && isfinite(trace->force[i]));
      if (i) CHECK(trace->time[i] > trace->time[i - 1]);
    }
    phys_options po;
    phys_options_default(&po);
    phys_trace_features f;
    char amsg[256];
    if (phys_trace_analyse(trace, &po, &f, amsg, sizeof amsg) == PHYS_OK) {
      CHECK(isfinite(f.peak_force) && f.peak_force > 0);
      CHECK(isfinite(f.peak_time) && isfinite(f.contact_start));
      CHECK(!isnan(f.momentum) && !isnan(f.momentum_triangle));
    }
  } else {
    CHECK(trace->n == 0);
    size_t len = strnlen(msg, sizeof msg);
    CHECK(len > 0 && len < sizeof msg);
    CHECK(strchr(msg, '\n') == NULL && strchr(msg, '\r') == NULL);
    CHECK(strncmp(msg, "fuzz.csv:", 9) == 0);
  }
}

/* The unit-name lookup on the input's first bytes (up to a NUL or 15 bytes) as a time and as a force unit. */
static void unit_names(const uint8_t *data, size_t size) {
  static const char *const known[] = {"s", "ms", "us", "ns", "N", "kN", "daN"};
  char text[16];
  size_t n = size < sizeof text - 1 ? size : sizeof text - 1;
  memcpy(text, data, n);
  text[n] = '\0';
  for (int force = 0; force < 2; force++) {
    const char *u = trace_read_unit_name(text, force);
    int ok = u == NULL;
    for (size_t i = 0; u && i < sizeof known / sizeof known[0]; i++) ok |= strcmp(u, known[i]) == 0;
    CHECK(ok);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static phys_trace trace; /* reused, as a caller reading several files does */
  unit_names(data, size);
  read_once(data, size, NULL, &trace);
  trace_read_options o = trace_read_options_default();
  o.time_column = "1";
  o.force_column = "2";
  o.time_unit = "ms";
  o.force_unit = "kN";
  read_once(data, size, &o, &trace);
  o.time_column = "time";
  o.force_column = "3";
  o.time_unit = "us";
  o.force_unit = "daN";
  read_once(data, size, &o, &trace);
  o = trace_read_options_default();
  o.max_bytes = 200;
  o.max_samples = 4;
  read_once(data, size, &o, &trace);
  o = trace_read_options_default();
  o.axis = TRACE_READ_DISPLACEMENT;
  read_once(data, size, &o, &trace);
  return 0;
}
