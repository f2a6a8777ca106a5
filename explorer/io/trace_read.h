/* explorer/io/trace_read.h: reading a force trace F(t) as PFMD software exports it (CSV or TSV), or a
 * compression test F(x) as a testing machine does.
 *
 * Accepted layout: one row per sample; cells separated by a comma, a semicolon or a tab (detected from
 * the first line that is not a comment: tab if it has one, else semicolon, else comma); with a semicolon
 * or tab delimiter a comma inside a number is a decimal comma ("12,5"); cells may be wrapped in double
 * quotes. A UTF-8 byte-order mark, CRLF line endings, blank lines (also lines of bare delimiters, as
 * spreadsheets write them) and comment lines starting with '#' or '//' are skipped. The first other
 * line is the header when any cell of it is not a number, else the file has no header.
 *
 * The header names the columns, with a unit in any of these forms: `time_s`, `t [ms]`, `Time (s)`,
 * `time/ms`, `Zeit in ms`, `F [kN]`, `Kraft [N]`, `force_kN`. Time units: s, ms, us (µs), ns; force
 * units: N, kN, daN (case-insensitive; "sec", "msec", "usec" too). A column is time-like when a word of
 * its name is t, time, zeit, temps, tiempo or tempo, force-like when a word is f, force, kraft, forza,
 * fuerza, load, fx, fy or fz (trailing digits ignored: F1, F2). Other columns are ignored. Exactly one
 * time-like and one force-like column must be found, unless the options pick them.
 *
 * A compression test (options.axis TRACE_READ_DISPLACEMENT) is read the same way, with a displacement in
 * place of the time: the header is required and names the columns; the displacement column is the first
 * whose name without its unit is displacement, deflection, compression, travel, stroke, position, weg, x, d
 * or s (case-insensitive: `displacement_mm`, `x [mm]`, `Weg in mm`, `compression (m)`), with a unit m, mm
 * or um (µm) that the header must give; the force column the first named as one of the force words above
 * (`force_N`, `F [kN]`, `load`). A column so named whose unit is of the wrong kind is passed over when a
 * later one fits. Other columns (a time among them) are ignored; the displacement must increase strictly.
 *
 * Every data row has as many cells as the header (without a header: as the first data row); a row with
 * fewer or more is an error at its line, so a cell is never silently dropped or shifted.
 *
 * Limits, so that no input (a device such as /dev/zero, a binary file, an endless pipe) can make the reader
 * use unbounded memory or time: a line holds at most TRACE_READ_MAX_LINE bytes, a file at most
 * options.max_bytes bytes and options.max_samples data rows.
 *
 * Errors are one line "FILE:LINE: problem" (LINE 0 when no line is at fault: the file cannot be opened
 * or read, or an option is invalid). Nothing partial: on any error the trace is left empty.
 */
#ifndef EXPLORER_TRACE_READ_H
#define EXPLORER_TRACE_READ_H

#include <stddef.h>
#include <stdio.h>

#include "physics/trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status of a read; 0 is success. The command line exits 2 on every error but TRACE_READ_ERR_NOMEM. */
typedef enum {
  TRACE_READ_OK = 0,
  TRACE_READ_ERR_OPEN = 1,           /* the file cannot be opened or read (line 0)                      */
  TRACE_READ_ERR_EMPTY = 2,          /* no header and no data: empty, or only blank and comment lines     */
  TRACE_READ_ERR_NO_DATA = 3,        /* a header but no data rows (reported at the header's line)         */
  TRACE_READ_ERR_ONE_SAMPLE = 4,     /* one data row only: a trace needs two samples                     */
  TRACE_READ_ERR_NOT_NUMBER = 5,     /* a time (displacement) or force cell is empty or not a number      */
  TRACE_READ_ERR_NOT_FINITE = 6,     /* such a cell is NaN, inf or out of the double range                 */
  TRACE_READ_ERR_TIME_ORDER = 7,     /* a time (displacement) smaller than the one before                  */
  TRACE_READ_ERR_DUPLICATE_TIME = 8, /* a time (displacement) equal to the one before                      */
  TRACE_READ_ERR_NO_COLUMNS = 9,     /* no header, and the options do not give both columns (a compression
                                        test always needs one)                                            */
  TRACE_READ_ERR_AMBIGUOUS = 10,     /* the header has no, or more than one, time-like or force-like column;
                                        no displacement or force column                                   */
  TRACE_READ_ERR_UNIT = 11,          /* the header gives a column an unknown unit, or a displacement none */
  TRACE_READ_ERR_COLUMN = 12,        /* a column option names no column, or is out of range               */
  TRACE_READ_ERR_MISSING_CELL = 13,  /* a data row has fewer cells than the header (or the first data row) */
  TRACE_READ_ERR_ENCODING = 14,      /* not UTF-8/ASCII text with LF or CRLF lines (UTF-16, NUL, bare CR) */
  TRACE_READ_ERR_OPTION = 15,        /* an option is invalid (unit not supported, column index 0, a column
                                        option with a compression test) (line 0)                          */
  TRACE_READ_ERR_NOMEM = 16,         /* an allocation failed                                               */
  TRACE_READ_ERR_LINE_TOO_LONG = 17, /* a line longer than TRACE_READ_MAX_LINE bytes                       */
  TRACE_READ_ERR_TOO_LARGE = 18,     /* more than options.max_bytes bytes or options.max_samples data rows  */
  TRACE_READ_ERR_EXTRA_CELL = 19     /* a data row with more cells than the header (or the first row)      */
} trace_read_status;

/* Longest line [bytes, without its line ending] the reader accepts. */
#define TRACE_READ_MAX_LINE 65536
/* The defaults of options.max_bytes and options.max_samples: far above any PFMD export (10 s at 1 MHz). */
#define TRACE_READ_MAX_BYTES ((size_t)512 << 20)
#define TRACE_READ_MAX_SAMPLES ((size_t)10000000)

/* What the first column of a trace is. */
typedef enum {
  TRACE_READ_TIME = 0,        /* a force trace F(t): time [s]                                  */
  TRACE_READ_DISPLACEMENT = 1 /* a compression test F(x): displacement [m], in trace->time     */
} trace_read_axis;

/* How to read a trace. Fill with trace_read_options_default(), then set what differs. */
typedef struct {
  const char *time_column;  /* header name (whole cell "Time [ms]" or without its unit "Time") or a 1-based
                               index such as "1"; NULL: detect from the header                           */
  const char *force_column; /* the same for the force column                                            */
  const char *time_unit;    /* unit of a time column when the header gives none, or there is no header:
                               "s", "ms", "us", "ns"; NULL means "s"                                      */
  const char *force_unit;   /* the same for force: "N", "kN", "daN"; NULL means "N"                     */
  trace_read_axis axis;     /* TRACE_READ_TIME; with TRACE_READ_DISPLACEMENT the columns are found by
                               their names (time_column and force_column must be NULL; time_unit unused) */
  size_t max_bytes;         /* the file may hold at most this many bytes; 0: TRACE_READ_MAX_BYTES         */
  size_t max_samples;       /* and at most this many data rows; 0: TRACE_READ_MAX_SAMPLES                 */
} trace_read_options;

/* What a successful read found, for reports ("read 930 samples: 'Time [ms]' in ms, ..."). With a compression
 * test the time_ fields describe the displacement column (unit "m", "mm" or "um"). */
typedef struct {
  char delimiter;            /* ',', ';' or '\t'                                                         */
  int decimal_comma;         /* 1 when a number was written with a decimal comma                          */
  size_t header_line;        /* line of the header, 0 when the file has none                              */
  size_t time_column;        /* 1-based index of the time column                                          */
  size_t force_column;       /* 1-based index of the force column                                         */
  char time_label[64];       /* header cell of the time column, or "column N" without a header (cut)      */
  char force_label[64];      /* the same for the force column                                             */
  const char *time_unit;     /* unit the times were read in: "s", "ms", "us" or "ns"                      */
  const char *force_unit;    /* unit the forces were read in: "N", "kN" or "daN"                          */
  int time_unit_assumed;     /* 1 when the header gave no time unit and time_unit of the options was used */
  int force_unit_assumed;    /* the same for force                                                        */
  size_t samples;            /* data rows read (= trace->n)                                               */
} trace_read_info;

/* The name the reader reports ("ms", "kN") for a spelling of a time unit (force 0: "msec", "\xC2\xB5s") or a
 * force unit (force 1: "kn") it supports, or NULL. */
const char *trace_read_unit_name(const char *spelling, int force);

/* The defaults: a time trace, both columns detected, seconds and newtons where the header gives no unit. */
trace_read_options trace_read_options_default(void);

/* Reads the trace in file `path` into *trace (time [s] or displacement [m], force [N]), replacing what it
 * held. Returns TRACE_READ_OK, or an error status with one line "PATH:LINE: problem" in msg (may be NULL)
 * and *trace empty. options and info may be NULL (defaults; no report); trace must be a valid phys_trace
 * (zeroed or used before). */
trace_read_status trace_read_file(const char *path, const trace_read_options *options, phys_trace *trace,
                                  trace_read_info *info, char *msg, size_t msg_size);

/* As trace_read_file, from an open stream (e.g. stdin); `name` is the file name the messages give. The
 * stream is read to its end and not closed. */
trace_read_status trace_read_stream(FILE *stream, const char *name, const trace_read_options *options,
                                    phys_trace *trace, trace_read_info *info, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif

#endif
