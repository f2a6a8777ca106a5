/* explorer/io/trace_csv.c: CSV output of a phys_trace. */
#include "explorer/io/trace_csv.h"

#include "explorer/io/outfile.h"

#include <locale.h>
#include <stdio.h>

/* Writes the header and rows of the trace `data` to an open stream in the C locale (a '.' decimal point,
 * whatever the user's locale, so every reader can parse it). Returns 0, or -1 with errno set. */
static int write_rows(FILE *out, void *data, char *msg, size_t size) {
  (void)msg, (void)size;
  const phys_trace *trace = data;
  locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
  if (c_locale == (locale_t)0) return -1;
  locale_t previous = uselocale(c_locale);
  int rc = fprintf(out, "time_s,force_N\n") < 0 ? -1 : 0;
  /* 12 significant digits: exact enough for any use of a trace, short enough to read */
  for (size_t i = 0; rc == 0 && i < trace->n; i++)
    if (fprintf(out, "%.12g,%.12g\n", trace->time[i], trace->force[i]) < 0) rc = -1;
  uselocale(previous);
  freelocale(c_locale);
  return rc;
}

int explorer_write_trace_csv(const char *path, const phys_trace *trace, char *msg, size_t msg_size) {
  return outfile_write(path, write_rows, (void *)trace, msg, msg_size);
}
