/* explorer/io/trace_read.c: force traces F(t), and compression tests F(x), from CSV/TSV files as PFMD software
 * and testing machines export them.
 *
 * The file is read line by line into one buffer of TRACE_READ_MAX_LINE bytes (longer lines, larger files and
 * more samples than the options allow are errors, so no input grows the memory without bound). Numbers are
 * parsed by strtod under a private C locale (uselocale), after a decimal comma has been replaced by a point
 * in a local copy, so neither the user's locale nor the file's decimal separator can change a value. The trace is filled as rows are
 * read and cleared again on any error, so a caller never sees part of a file.
 */
#include "explorer/io/trace_read.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"

/* ---------------------------------------------------------------- units ---- */

typedef enum { KIND_NONE = 0, KIND_TIME, KIND_FORCE, KIND_LENGTH, KIND_OTHER } unit_kind;

typedef struct {
  const char *spelling;  /* compared case-insensitively (ASCII letters only) */
  unit_kind kind;
  const char *canonical; /* the name reported in trace_read_info */
  double multiply;       /* value in SI = value * multiply / divide */
  double divide;
} unit_entry;

/* The supported units. "\xC2\xB5" is MICRO SIGN and "\xCE\xBC" GREEK SMALL LETTER MU in UTF-8, "\xB5" the
 * micro sign in Latin-1 / Windows-1252 (exports from older Windows software). */
static const unit_entry supported_units[] = {
    {"s", KIND_TIME, "s", 1, 1},          {"sec", KIND_TIME, "s", 1, 1},
    {"secs", KIND_TIME, "s", 1, 1},       {"second", KIND_TIME, "s", 1, 1},
    {"seconds", KIND_TIME, "s", 1, 1},    {"ms", KIND_TIME, "ms", 1, 1e3},
    {"msec", KIND_TIME, "ms", 1, 1e3},    {"millisecond", KIND_TIME, "ms", 1, 1e3},
    {"milliseconds", KIND_TIME, "ms", 1, 1e3},
    {"us", KIND_TIME, "us", 1, 1e6},      {"\xC2\xB5s", KIND_TIME, "us", 1, 1e6},
    {"\xCE\xBCs", KIND_TIME, "us", 1, 1e6}, {"\xB5s", KIND_TIME, "us", 1, 1e6},
    {"usec", KIND_TIME, "us", 1, 1e6},    {"microsecond", KIND_TIME, "us", 1, 1e6},
    {"microseconds", KIND_TIME, "us", 1, 1e6},
    {"ns", KIND_TIME, "ns", 1, 1e9},      {"nsec", KIND_TIME, "ns", 1, 1e9},
    {"nanosecond", KIND_TIME, "ns", 1, 1e9}, {"nanoseconds", KIND_TIME, "ns", 1, 1e9},
    {"n", KIND_FORCE, "N", 1, 1},         {"newton", KIND_FORCE, "N", 1, 1},
    {"newtons", KIND_FORCE, "N", 1, 1},   {"kn", KIND_FORCE, "kN", 1e3, 1},
    {"kilonewton", KIND_FORCE, "kN", 1e3, 1}, {"kilonewtons", KIND_FORCE, "kN", 1e3, 1},
    {"dan", KIND_FORCE, "daN", 10, 1},    {"decanewton", KIND_FORCE, "daN", 10, 1},
    {"decanewtons", KIND_FORCE, "daN", 10, 1},
    /* lengths multiply (1e-3, not 1/1e3), as the compression-test reader of `fit` always did */
    {"m", KIND_LENGTH, "m", 1, 1},        {"mm", KIND_LENGTH, "mm", 1e-3, 1},
    {"um", KIND_LENGTH, "um", 1e-6, 1},   {"\xC2\xB5m", KIND_LENGTH, "um", 1e-6, 1},
    {"\xCE\xBCm", KIND_LENGTH, "um", 1e-6, 1}, {"\xB5m", KIND_LENGTH, "um", 1e-6, 1},
};

/* Units that are recognisably units but not supported for a trace. In the loose unit forms (`force_lbf`,
 * `Time (min)`, `time/h`) they make the column's unit an error instead of part of its name. */
static const char *const other_units[] = {
    "min", "mins", "minute", "minutes", "h", "hr", "hrs", "hour", "hours", "ps", "fs", "ks",
    "lbf", "lb", "lbs", "kgf", "kp", "gf", "ozf", "kip", "kips", "mn", "millinewton", "millinewtons",
    "meganewton", "dyn", "kg", "g", "cm", "v", "mv", "hz", "khz", "%", "\302\260c",
    "n/mm", "n/m", "nm", "n*m", "n.m", "mm/s", "m/s",
};

static char ascii_lower(char c) { return (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c; }

static int ascii_iequal(const char *a, const char *b) {
  for (; *a && *b; a++, b++)
    if (ascii_lower(*a) != ascii_lower(*b)) return 0;
  return *a == *b;
}

static int ascii_iprefix(const char *text, const char *prefix) {
  for (; *prefix; text++, prefix++)
    if (ascii_lower(*text) != ascii_lower(*prefix)) return 0;
  return 1;
}

static const unit_entry *unit_lookup(const char *text) {
  for (size_t i = 0; i < sizeof supported_units / sizeof supported_units[0]; i++)
    if (ascii_iequal(text, supported_units[i].spelling)) return &supported_units[i];
  return NULL;
}

/* Whether `text` reads as a unit, supported or not. */
static int unit_like(const char *text) {
  if (unit_lookup(text)) return 1;
  for (size_t i = 0; i < sizeof other_units / sizeof other_units[0]; i++)
    if (ascii_iequal(text, other_units[i])) return 1;
  return 0;
}

static const char *unit_choices(unit_kind kind) {
  return kind == KIND_TIME ? "s, ms, us or ns" : kind == KIND_LENGTH ? "m, mm or um" : "N, kN or daN";
}

/* ------------------------------------------------------------- messages ---- */

typedef struct {
  const char *name;
  char *msg;
  size_t msg_size;
} reporter;

#if defined(__GNUC__)
#define TRACE_READ_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define TRACE_READ_PRINTF(f, a)
#endif

/* Writes "NAME:LINE: problem" into the message (one line: any CR or LF becomes '?'); returns status. */
static trace_read_status fail(const reporter *rep, trace_read_status status, size_t line, const char *fmt,
                              ...) TRACE_READ_PRINTF(4, 5);
static trace_read_status fail(const reporter *rep, trace_read_status status, size_t line, const char *fmt,
                              ...) {
  if (!rep->msg || rep->msg_size == 0) return status;
  int n = snprintf(rep->msg, rep->msg_size, "%s:%zu: ", rep->name, line);
  for (char *p = rep->msg; *p; p++) /* the name, as given: one line */
    if (*p == '\n' || *p == '\r') *p = '?';
  if (n >= 0 && (size_t)n < rep->msg_size) {
    va_list ap;
    va_start(ap, fmt);
    err_vset(rep->msg + n, rep->msg_size - (size_t)n, status, fmt, ap);
    va_end(ap);
  }
  return status;
}

/* Copies text for a message: control characters as '?', cut after 40 bytes (at a character boundary)
 * with "...". buf has at least 48 bytes; returns buf. */
static const char *shown(const char *text, char *buf) {
  size_t n = 0, limit = 40;
  for (; n < limit && text[n]; n++) buf[n] = ((unsigned char)text[n] < 0x20 || text[n] == 0x7f) ? '?' : text[n];
  if (text[n]) {
    while (n > 0 && ((unsigned char)text[n] & 0xC0) == 0x80) n--; /* do not cut a UTF-8 sequence */
    memcpy(buf + n, "...", 4);
  } else {
    buf[n] = '\0';
  }
  return buf;
}

/* ---------------------------------------------------------------- cells ---- */

typedef struct {
  char *text; /* trimmed, unquoted, NUL-terminated (inside the line buffer) */
  int quoted; /* the cell was in double quotes */
} cell;

typedef struct {
  cell *v;
  size_t n, cap;
} cell_list;

static int is_blank(char c, char delim) { return c == ' ' || (c == '\t' && delim != '\t'); }

/* Splits line in place at delim (0: one cell) into cells, each trimmed of blanks and of one pair of
 * double quotes ("" inside quotes is one quote). Returns 0, or -1 when out of memory. */
static int split_cells(char *line, char delim, cell_list *cells) {
  cells->n = 0;
  char *r = line;
  for (;;) {
    char *start = r, *w = r;
    int quoted = 0;
    while (is_blank(*r, delim)) r++;
    if (*r == '"') {
      quoted = 1;
      r++;
      while (*r) {
        if (*r == '"') {
          if (r[1] == '"') {
            *w++ = '"';
            r += 2;
            continue;
          }
          r++;
          break;
        }
        *w++ = *r++;
      }
      while (*r && *r != delim) r++; /* blanks (or stray text) after the closing quote */
    } else {
      while (*r && *r != delim) *w++ = *r++;
      while (w > start && is_blank(w[-1], delim)) w--;
    }
    char end = *r;
    *w = '\0';
    if (cells->n == cells->cap) {
      size_t cap = cells->cap ? 2 * cells->cap : 16;
      cell *v = realloc(cells->v, cap * sizeof *v);
      if (!v) return -1;
      cells->v = v;
      cells->cap = cap;
    }
    cells->v[cells->n++] = (cell){start, quoted};
    if (!end || !delim) break;
    r++;
  }
  return 0;
}

/* -------------------------------------------------------------- numbers ---- */

typedef enum { NUM_OK = 0, NUM_EMPTY, NUM_BAD, NUM_NOT_FINITE } number_result;

/* Reads a decimal number (no unit, no thousands separator). A comma is a decimal point when
 * comma_decimal is set (*had_comma is then set to 1). strtod runs in the caller's C locale. */
static number_result parse_number(const char *text, int comma_decimal, double *value, int *had_comma) {
  char buf[128];
  size_t len = strlen(text);
  if (len == 0) return NUM_EMPTY;
  if (len >= sizeof buf) return NUM_BAD;
  int comma = 0, digits = 0;
  for (size_t i = 0; i <= len; i++) {
    char c = text[i];
    if (c == ',' && comma_decimal) c = '.', comma = 1;
    buf[i] = c;
  }
  const char *p = buf + (buf[0] == '+' || buf[0] == '-');
  if (ascii_iprefix(p, "nan") || ascii_iprefix(p, "inf")) return NUM_NOT_FINITE;
  const char *hash = strchr(p, '#'); /* Windows spellings: 1.#INF, 1.#IND, 1.#QNAN */
  if (hash && (ascii_iprefix(hash + 1, "inf") || ascii_iprefix(hash + 1, "ind") ||
               ascii_iprefix(hash + 1, "qnan") || ascii_iprefix(hash + 1, "snan")))
    return NUM_NOT_FINITE;
  for (size_t i = 0; i < len; i++) {
    char c = buf[i];
    if (c >= '0' && c <= '9') digits++;
    else if (!strchr("+-.eE", c)) return NUM_BAD;
  }
  if (!digits) return NUM_BAD;
  char *end;
  errno = 0;
  double v = strtod(buf, &end);
  if (end == buf || *end) return NUM_BAD;
  if ((errno == ERANGE && fabs(v) > 1) || !isfinite(v)) return NUM_NOT_FINITE;
  *value = v;
  if (comma) *had_comma = 1;
  return NUM_OK;
}

/* Whether a cell may belong to a data row: empty, a number, or a non-finite number. */
static int data_like(const cell *c, char delim) {
  double v;
  int had_comma = 0;
  number_result r = parse_number(c->text, delim != ',' || c->quoted, &v, &had_comma);
  return r == NUM_OK || r == NUM_EMPTY || r == NUM_NOT_FINITE;
}

/* -------------------------------------------------------- header columns ---- */

typedef struct {
  char name[128]; /* the cell without its unit */
  char unit[48];  /* the unit text; "" when the header gives none */
  int time_like;
  int force_like;
} column_desc;

static void copy_trimmed(char *dst, size_t size, const char *begin, const char *end) {
  while (begin < end && (*begin == ' ' || *begin == '\t')) begin++;
  while (end > begin && (end[-1] == ' ' || end[-1] == '\t')) end--;
  size_t n = (size_t)(end - begin);
  if (n >= size) n = size - 1;
  memcpy(dst, begin, n);
  dst[n] = '\0';
}

/* Finds the last case-insensitive occurrence of needle in text, or NULL. */
static const char *last_ifind(const char *text, const char *needle) {
  const char *found = NULL;
  for (const char *p = text; *p; p++)
    if (ascii_iprefix(p, needle)) found = p;
  return found;
}

static const char *const force_words[] = {"f", "force", "kraft", "forza", "fuerza", "load", "fx", "fy", "fz", NULL};

/* Names of a compression test's displacement column (compared whole, without case). */
static const char *const displacement_names[] = {"displacement", "deflection", "compression", "travel", "stroke",
                                                 "x", "d", "s", "weg", "position", NULL};

static int word_in(const char *word, const char *const *list) {
  for (; *list; list++)
    if (strcmp(word, *list) == 0) return 1;
  return 0;
}

/* Splits a header cell into name and unit and classifies the name. `t [ms]`, `F/kN`: the unit is what the
 * brackets hold or what follows the last slash; `Time (s)`, `Zeit in ms`, `force_kN`: what the
 * parentheses hold or what follows " in " or the last '_', when it reads as a unit (else it is part of
 * the name: `Force (filtered)`, `force_raw`; empty parentheses `Force ()` hold no unit). `loose`
 * (compression tests, as fit's own reader read them): failing those, the unit is what the first bracket
 * or parenthesis holds, anywhere in the cell (`Weg [mm] Kanal 1`, even unclosed). */
static void describe_column(const char *text, int loose, column_desc *d) {
  static const char *const time_words[] = {"t", "time", "zeit", "temps", "tiempo", "tempo", NULL};
  size_t len = strlen(text);
  const char *end = text + len, *name_end = end;
  d->unit[0] = '\0';
  const char *open;
  char candidate[48];
  if (len > 1 && text[len - 1] == ']' && (open = strrchr(text, '['))) {
    copy_trimmed(d->unit, sizeof d->unit, open + 1, end - 1);
    name_end = open;
  } else if (len > 1 && text[len - 1] == ')' && (open = strrchr(text, '('))) {
    copy_trimmed(candidate, sizeof candidate, open + 1, end - 1);
    if (!candidate[0] || unit_like(candidate)) strcpy(d->unit, candidate), name_end = open; /* "()": no unit */
  } else if ((open = strrchr(text, '/')) && open > text) {
    copy_trimmed(candidate, sizeof candidate, open + 1, end);
    if (unit_like(candidate)) strcpy(d->unit, candidate), name_end = open;
  } else if ((open = last_ifind(text, " in ")) && open > text) {
    copy_trimmed(candidate, sizeof candidate, open + 4, end);
    if (unit_like(candidate)) strcpy(d->unit, candidate), name_end = open;
  } else if ((open = strrchr(text, '_')) && open > text) {
    copy_trimmed(candidate, sizeof candidate, open + 1, end);
    if (unit_like(candidate)) strcpy(d->unit, candidate), name_end = open;
  }
  if (loose && name_end == end && (open = strpbrk(text, "[("))) {
    const char *close = strpbrk(open, "])");
    copy_trimmed(d->unit, sizeof d->unit, open + 1, close ? close : end);
    name_end = open;
  }
  copy_trimmed(d->name, sizeof d->name, text, name_end);
  /* Words: runs of ASCII letters and digits and of non-ASCII bytes, lower-cased, trailing digits cut. */
  d->time_like = d->force_like = 0;
  const char *p = d->name;
  while (*p) {
    char word[32] = "";
    size_t n = 0;
    while (*p && !((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
                   (unsigned char)*p >= 0x80))
      p++;
    while ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
           (unsigned char)*p >= 0x80) {
      if (n + 1 < sizeof word) word[n++] = ascii_lower(*p);
      p++;
    }
    while (n > 0 && word[n - 1] >= '0' && word[n - 1] <= '9') n--;
    word[n] = '\0';
    if (n == 0) continue;
    if (word_in(word, time_words)) d->time_like = 1;
    if (word_in(word, force_words)) d->force_like = 1;
  }
}

/* ---------------------------------------------------------------- reader ---- */

/* A parsed column option: unset, a 1-based index, or a name. */
typedef struct {
  const char *text; /* as given, NULL when unset */
  size_t index;     /* 1-based, 0 when a name */
} column_option;

typedef struct {
  reporter rep;
  int displacement;           /* TRACE_READ_DISPLACEMENT: column [0] is a displacement */
  const char *what[2];        /* "time" or "displacement", "force" */
  char delim;
  int has_header;
  size_t header_line;
  size_t col[2];              /* 0-based: [0] time or displacement, [1] force */
  const unit_entry *unit[2];  /* the units the columns are read in */
  int unit_assumed[2];
  char label[2][64];          /* header cell or "column N" */
  char where[2][96];          /* for messages: "column 'Time [ms]'" or "column 1" */
  int decimal_comma;
  size_t samples;
  double prev_time;           /* [s] or [m] */
  size_t prev_line;
  char prev_text[48];
  size_t first_line;          /* line of the first sample */
  size_t cells;               /* cells of the header, or of the first data row without one */
  size_t max_bytes, max_samples;
} reader;

static const char *const option_name[2] = {"--time-column", "--force-column"};

/* Lists the header cells for a message: "'a', 'b', 'c'" (cut after 8). buf has `size` bytes. */
static const char *list_columns(const cell_list *cells, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (size_t i = 0; i < cells->n && used + 1 < size; i++) {
    char s[48];
    int n = (i == 8) ? snprintf(buf + used, size - used, ", ...")
                     : snprintf(buf + used, size - used, "%s'%s'", i ? ", " : "", shown(cells->v[i].text, s));
    if (n < 0) break;
    used += (size_t)n;
    if (i == 8) break;
  }
  return buf;
}

/* Resolves a column option against the header (or, without a header, the first data row's cells) into a
 * 0-based index. Returns TRACE_READ_OK or an error. */
static trace_read_status resolve_option(reader *r, int which, const column_option *opt, const cell_list *cells,
                                        const column_desc *descs, size_t line, size_t *index) {
  char s[48], list[400];
  if (opt->index) {
    if (opt->index > cells->n)
      return fail(&r->rep, TRACE_READ_ERR_COLUMN, line, "%s %zu is out of range: the %s has %zu column%s",
                  option_name[which], opt->index, r->has_header ? "header" : "first row", cells->n,
                  cells->n == 1 ? "" : "s");
    *index = opt->index - 1;
    return TRACE_READ_OK;
  }
  if (!r->has_header)
    return fail(&r->rep, TRACE_READ_ERR_COLUMN, line,
                "%s '%s': the file has no header, so give the column's number (1, 2, ...)", option_name[which],
                shown(opt->text, s));
  /* the whole cell first ("Time [ms]"), then the name without its unit ("Time") */
  for (int pass = 0; pass < 2; pass++) {
    size_t found = 0, at = 0;
    for (size_t i = 0; i < cells->n; i++)
      if (ascii_iequal(pass == 0 ? cells->v[i].text : descs[i].name, opt->text)) found++, at = i;
    if (found == 1) {
      *index = at;
      return TRACE_READ_OK;
    }
    if (found > 1)
      return fail(&r->rep, TRACE_READ_ERR_COLUMN, line, "%zu columns are named '%s'; give %s the column's number",
                  found, shown(opt->text, s), option_name[which]);
  }
  return fail(&r->rep, TRACE_READ_ERR_COLUMN, line, "%s '%s': no such column in the header (columns: %s)",
              option_name[which], shown(opt->text, s), list_columns(cells, list, sizeof list));
}

/* Finds the one time-like (which 0) or force-like (which 1) column of the header, not `other`. */
static trace_read_status detect_column(reader *r, int which, const cell_list *cells, const column_desc *descs,
                                       size_t other, size_t *index) {
  size_t found = 0, first = 0, second = 0;
  for (size_t i = 0; i < cells->n; i++) {
    int like = which == 0 ? descs[i].time_like && !descs[i].force_like
                          : descs[i].force_like && !descs[i].time_like;
    if (!like || i == other) continue;
    if (found == 0) first = i;
    else if (found == 1) second = i;
    found++;
  }
  if (found == 1) {
    *index = first;
    return TRACE_READ_OK;
  }
  char s1[48], s2[48], list[400];
  if (found == 0)
    return fail(&r->rep, TRACE_READ_ERR_AMBIGUOUS, r->header_line,
                "no %s column recognised in the header (columns: %s); give it with %s NAME or NUMBER",
                r->what[which], list_columns(cells, list, sizeof list), option_name[which]);
  return fail(&r->rep, TRACE_READ_ERR_AMBIGUOUS, r->header_line,
              "ambiguous header: %zu %s columns ('%s', '%s'%s); choose one with %s NAME or NUMBER", found,
              r->what[which], shown(cells->v[first].text, s1), shown(cells->v[second].text, s2),
              found > 2 ? ", ..." : "", option_name[which]);
}

/* Displacement mode: the first column named (whole name, without its unit and case) as a displacement
 * (which 0) or a force (1) whose header gives a unit of that kind (or, for a force, none); failing that the
 * first so named, whose unit is then reported. Later ones are ignored, as the compression-test reader of
 * `fit` always did. */
static trace_read_status detect_named(reader *r, int which, const cell_list *cells, const column_desc *descs,
                                      size_t *index) {
  const char *const *names = which == 0 ? displacement_names : force_words;
  for (int pass = 0; pass < 2; pass++)
    for (size_t i = 0; i < cells->n; i++) {
      int named = 0;
      for (const char *const *n = names; *n && !named; n++) named = ascii_iequal(descs[i].name, *n);
      const unit_entry *u = unit_lookup(descs[i].unit);
      int unit_ok = which == 0 ? u && u->kind == KIND_LENGTH : !descs[i].unit[0] || (u && u->kind == KIND_FORCE);
      if (named && (unit_ok || pass == 1)) {
        *index = i;
        return TRACE_READ_OK;
      }
    }
  char list[400];
  return fail(&r->rep, TRACE_READ_ERR_AMBIGUOUS, r->header_line,
              "no %s column in the header (columns: %s); name it %s, as in %s", r->what[which],
              list_columns(cells, list, sizeof list),
              which == 0 ? "displacement, deflection, compression, travel, stroke, position, weg, x, d or s with its "
                           "unit"
                         : "force, F, kraft or load",
              which == 0 ? "displacement_mm" : "force_N");
}

/* Chooses the time and force columns and their units from the header (has_header) or from the options
 * alone (the first data row `cells`, at `line`). */
static trace_read_status setup_columns(reader *r, const column_option opt[2], const unit_entry *defaults[2],
                                       const cell_list *cells, size_t line) {
  trace_read_status st = TRACE_READ_OK;
  column_desc *descs = NULL;
  if (!r->has_header && r->displacement) {
    return fail(&r->rep, TRACE_READ_ERR_NO_COLUMNS, line,
                "no header naming the columns; a compression test needs one with a displacement and a force column "
                "(displacement_mm,force_N)");
  } else if (!r->has_header) {
    if (!opt[0].text || !opt[1].text)
      return fail(&r->rep, TRACE_READ_ERR_NO_COLUMNS, line,
                  "no header naming the columns; give --time-column and --force-column (e.g. --time-column 1 "
                  "--force-column 2)");
  } else {
    descs = malloc(cells->n * sizeof *descs);
    if (!descs) return fail(&r->rep, TRACE_READ_ERR_NOMEM, line, "out of memory");
    for (size_t i = 0; i < cells->n; i++) describe_column(cells->v[i].text, r->displacement, &descs[i]);
  }
  size_t none = SIZE_MAX;
  for (int w = 0; w < 2 && st == TRACE_READ_OK; w++)
    if (opt[w].text) st = resolve_option(r, w, &opt[w], cells, descs, line, &r->col[w]);
  for (int w = 0; w < 2 && st == TRACE_READ_OK; w++)
    if (!opt[w].text)
      st = r->displacement ? detect_named(r, w, cells, descs, &r->col[w])
                           : detect_column(r, w, cells, descs, opt[1 - w].text ? r->col[1 - w] : none, &r->col[w]);
  if (st == TRACE_READ_OK && r->col[0] == r->col[1])
    st = fail(&r->rep, TRACE_READ_ERR_COLUMN, line, "%s and force are the same column %zu; choose two", r->what[0],
              r->col[0] + 1);
  for (int w = 0; w < 2 && st == TRACE_READ_OK; w++) {
    size_t c = r->col[w];
    char s[48], u[48];
    if (r->has_header) {
      shown(cells->v[c].text, s);
      snprintf(r->label[w], sizeof r->label[w], "%s", s);
      snprintf(r->where[w], sizeof r->where[w], "column '%s'", s);
    } else {
      snprintf(r->label[w], sizeof r->label[w], "column %zu", c + 1);
      snprintf(r->where[w], sizeof r->where[w], "column %zu", c + 1);
    }
    if (r->has_header && descs[c].unit[0]) {
      const unit_entry *e = unit_lookup(descs[c].unit);
      unit_kind want = w == 1 ? KIND_FORCE : r->displacement ? KIND_LENGTH : KIND_TIME;
      if (!e || e->kind != want)
        st = fail(&r->rep, TRACE_READ_ERR_UNIT, line, "unknown %s unit '%s' in column '%s' (use %s)",
                  r->what[w], shown(descs[c].unit, u), s, unit_choices(want));
      r->unit[w] = e;
      r->unit_assumed[w] = 0;
    } else if (!defaults[w]) { /* a displacement: its unit is never assumed */
      st = fail(&r->rep, TRACE_READ_ERR_UNIT, line, "the displacement column '%s' has no unit; give it in the header "
                "as m, mm or um (displacement_mm, x [mm])", s);
    } else {
      r->unit[w] = defaults[w];
      r->unit_assumed[w] = 1;
    }
  }
  free(descs);
  return st;
}

/* Reads one number cell of the time (which 0) or force (1) column into *si. */
static trace_read_status read_cell(reader *r, int which, const cell *c, size_t line, double *si) {
  double v = 0;
  char s[48];
  switch (parse_number(c->text, r->delim != ',' || c->quoted, &v, &r->decimal_comma)) {
    case NUM_OK:
      break;
    case NUM_EMPTY:
      return fail(&r->rep, TRACE_READ_ERR_NOT_NUMBER, line, "empty cell in %s (%s)", r->where[which],
                  r->what[which]);
    case NUM_BAD:
      return fail(&r->rep, TRACE_READ_ERR_NOT_NUMBER, line, "not a number in %s (%s): '%s'", r->where[which],
                  r->what[which], shown(c->text, s));
    case NUM_NOT_FINITE:
      return fail(&r->rep, TRACE_READ_ERR_NOT_FINITE, line, "'%s' in %s (%s) is not a finite number",
                  shown(c->text, s), r->where[which], r->what[which]);
  }
  const unit_entry *u = r->unit[which];
  *si = v * u->multiply / u->divide;
  if (!isfinite(*si))
    return fail(&r->rep, TRACE_READ_ERR_NOT_FINITE, line, "'%s' in %s (%s) is out of range in %s",
                shown(c->text, s), r->where[which], r->what[which], which == 1 ? "N" : r->displacement ? "m" : "s");
  return TRACE_READ_OK;
}

/* Checks that a data row has as many cells as the header (or the first data row). */
static trace_read_status check_cell_count(const reader *r, const cell_list *cells, size_t line) {
  if (cells->n == r->cells) return TRACE_READ_OK;
  const char *d = r->delim == '\t' ? "tab" : r->delim == ';' ? "';'" : r->delim == ',' ? "','" : "none";
  const char *other = r->has_header ? "the header" : "the first row";
  if (cells->n > r->cells)
    return fail(&r->rep, TRACE_READ_ERR_EXTRA_CELL, line,
                "the row has %zu cells, %s %zu (delimiter %s); a cell too many would shift or hide a value: fix "
                "the row, or the delimiter and decimal separator of the export", cells->n, other, r->cells, d);
  size_t need = (r->col[0] > r->col[1] ? r->col[0] : r->col[1]) + 1;
  if (cells->n < need) {
    int w = r->col[0] >= cells->n ? 0 : 1;
    return fail(&r->rep, TRACE_READ_ERR_MISSING_CELL, line,
                "missing cell: the row has %zu cell%s, so no %s (%s) (delimiter %s)", cells->n,
                cells->n == 1 ? "" : "s", r->where[w], r->what[w], d);
  }
  return fail(&r->rep, TRACE_READ_ERR_MISSING_CELL, line, "missing cell: the row has %zu cell%s, %s %zu (delimiter %s)",
              cells->n, cells->n == 1 ? "" : "s", other, r->cells, d);
}

static trace_read_status read_row(reader *r, const cell_list *cells, size_t line, phys_trace *trace) {
  if (r->samples == 0 && !r->has_header) r->cells = cells->n;
  trace_read_status count = check_cell_count(r, cells, line);
  if (count != TRACE_READ_OK) return count;
  if (r->samples == r->max_samples)
    return fail(&r->rep, TRACE_READ_ERR_TOO_LARGE, line, "more than %zu samples; no PFMD export has that many (is "
                "this a trace?)", r->max_samples);
  double t, f;
  trace_read_status st = read_cell(r, 0, &cells->v[r->col[0]], line, &t);
  if (st == TRACE_READ_OK) st = read_cell(r, 1, &cells->v[r->col[1]], line, &f);
  if (st != TRACE_READ_OK) return st;
  const char *text = cells->v[r->col[0]].text;
  char s[48];
  if (r->samples > 0 && t == r->prev_time)
    return fail(&r->rep, TRACE_READ_ERR_DUPLICATE_TIME, line, "duplicate %s '%s' in %s (the same as on line %zu)",
                r->what[0], shown(text, s), r->where[0], r->prev_line);
  if (r->samples > 0 && t < r->prev_time)
    return fail(&r->rep, TRACE_READ_ERR_TIME_ORDER, line,
                "%s not increasing in %s: '%s' after '%s' on line %zu", r->what[0], r->where[0], shown(text, s),
                r->prev_text, r->prev_line);
  if (phys_trace_push(trace, t, f) != PHYS_OK) return fail(&r->rep, TRACE_READ_ERR_NOMEM, line, "out of memory");
  if (r->samples == 0) r->first_line = line;
  r->samples++;
  r->prev_time = t;
  r->prev_line = line;
  shown(text, r->prev_text);
  return TRACE_READ_OK;
}

/* Whether a line holds nothing but blanks and delimiters (a spreadsheet's empty row). */
static int empty_line(const char *s) {
  for (; *s; s++)
    if (!strchr(" \t,;", *s)) return 0;
  return 1;
}

/* The outcome of next_line. */
typedef enum { LINE_READ, LINE_END, LINE_TOO_LONG, LINE_FILE_TOO_LARGE } line_result;

/* Reads the next line of `in` into buf (TRACE_READ_MAX_LINE + 2 bytes), without its LF and NUL-terminated;
 * *len is its length (NUL bytes inside count; a CR before the LF too). Stops reading at a line longer than
 * TRACE_READ_MAX_LINE bytes before its line end (buf then holds its start) and when *total, the bytes read
 * so far, passes max_bytes. */
static line_result next_line(FILE *in, char *buf, size_t *len, size_t *total, size_t max_bytes) {
  size_t n = 0;
  int c;
  while ((c = getc_unlocked(in)) != EOF) {
    if (++*total > max_bytes) return LINE_FILE_TOO_LARGE;
    if (c == '\n') break;
    buf[n++] = (char)c;
    if (n > TRACE_READ_MAX_LINE && !(n == TRACE_READ_MAX_LINE + 1 && c == '\r')) break;
  }
  buf[n] = '\0';
  *len = n;
  if (n > TRACE_READ_MAX_LINE && !(n == TRACE_READ_MAX_LINE + 1 && buf[n - 1] == '\r' && c == '\n'))
    return LINE_TOO_LONG;
  return c == EOF && n == 0 ? LINE_END : LINE_READ;
}

/* Checks the encoding of line `lineno` (len bytes; CR LF already cut to its text) and returns where its text
 * starts (after a UTF-8 byte-order mark), or NULL with *st set. */
static char *line_text(reader *r, char *line, size_t len, size_t lineno, trace_read_status *st) {
  const unsigned char *u = (const unsigned char *)line;
  if (lineno == 1 && len >= 2 && ((u[0] == 0xFF && u[1] == 0xFE) || (u[0] == 0xFE && u[1] == 0xFF))) {
    *st = fail(&r->rep, TRACE_READ_ERR_ENCODING, lineno,
               "the file is UTF-16 text; export the trace as UTF-8 or ASCII CSV");
    return NULL;
  }
  if (memchr(line, '\0', len)) {
    *st = fail(&r->rep, TRACE_READ_ERR_ENCODING, lineno,
               "NUL byte in the line: not a text file (UTF-16?); export the trace as UTF-8 or ASCII CSV");
    return NULL;
  }
  while (len > 0 && line[len - 1] == '\r') line[--len] = '\0';
  if (strchr(line, '\r')) {
    *st = fail(&r->rep, TRACE_READ_ERR_ENCODING, lineno,
               "carriage return inside the line (old Mac CR-only line endings?); save the file with LF or CRLF line "
               "endings");
    return NULL;
  }
  return lineno == 1 && len >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF ? line + 3 : line;
}

/* The first line that is neither blank nor a comment: the delimiter, the header or the first data row, and
 * the columns. Returns 1 when `s` was the header (no data in it), 0 when it is a data row, -1 on error. */
static int first_line(reader *r, char *s, size_t lineno, const column_option opt[2], const unit_entry *defaults[2],
                      cell_list *cells, trace_read_status *st) {
  r->delim = strchr(s, '\t') ? '\t' : strchr(s, ';') ? ';' : strchr(s, ',') ? ',' : 0;
  if (!r->delim) {
    *st = fail(&r->rep, TRACE_READ_ERR_NO_COLUMNS, lineno,
               "one column only (no comma, semicolon or tab in the line); a trace needs a time and a force column");
    return -1;
  }
  if (split_cells(s, r->delim, cells) != 0) {
    *st = fail(&r->rep, TRACE_READ_ERR_NOMEM, lineno, "out of memory");
    return -1;
  }
  for (size_t i = 0; i < cells->n && !r->has_header; i++)
    if (!data_like(&cells->v[i], r->delim)) r->has_header = 1;
  if (r->has_header) r->header_line = lineno, r->cells = cells->n;
  *st = setup_columns(r, opt, defaults, cells, lineno);
  return *st != TRACE_READ_OK ? -1 : r->has_header;
}

/* The error of a line too long for the buffer, or of a file beyond its size limit. */
static trace_read_status limit_error(reader *r, line_result got, char *line, size_t len, size_t lineno) {
  trace_read_status st = TRACE_READ_OK;
  if (got == LINE_TOO_LONG && !line_text(r, line, len, lineno, &st)) return st; /* /dev/zero: NUL bytes */
  if (got == LINE_TOO_LONG)
    return fail(&r->rep, TRACE_READ_ERR_LINE_TOO_LONG, lineno, "line longer than %d bytes (is this a trace?)",
                TRACE_READ_MAX_LINE);
  return fail(&r->rep, TRACE_READ_ERR_TOO_LARGE, lineno, "file larger than %zu bytes; no PFMD export is that large",
              r->max_bytes);
}

/* The error, if any, once the stream has ended after `lineno` lines. */
static trace_read_status end_error(reader *r, FILE *in, int started, size_t lineno) {
  if (ferror(in)) return fail(&r->rep, TRACE_READ_ERR_OPEN, 0, "cannot read: %s", strerror(errno ? errno : EIO));
  if (!started)
    return fail(&r->rep, TRACE_READ_ERR_EMPTY, lineno,
                lineno ? "empty file: only blank or comment lines, no header and no data"
                       : "empty file: no header and no data");
  if (r->samples == 0) return fail(&r->rep, TRACE_READ_ERR_NO_DATA, r->header_line, "no data rows after the header");
  if (r->samples == 1)
    return fail(&r->rep, TRACE_READ_ERR_ONE_SAMPLE, r->first_line, "only one sample; a trace needs at least two");
  return TRACE_READ_OK;
}

static trace_read_status read_lines(reader *r, FILE *in, const column_option opt[2],
                                    const unit_entry *defaults[2], phys_trace *trace) {
  char *line = malloc(TRACE_READ_MAX_LINE + 2);
  if (!line) return fail(&r->rep, TRACE_READ_ERR_NOMEM, 0, "out of memory");
  size_t len = 0, lineno = 0, total = 0;
  cell_list cells = {0};
  trace_read_status st = TRACE_READ_OK;
  int started = 0;
  line_result got;
  errno = 0;
  while (st == TRACE_READ_OK && (got = next_line(in, line, &len, &total, r->max_bytes)) != LINE_END) {
    lineno++;
    if (got != LINE_READ) {
      st = limit_error(r, got, line, len, lineno);
      break;
    }
    char *s = line_text(r, line, len, lineno, &st);
    if (!s) break;
    if (empty_line(s)) continue;
    const char *p = s;
    while (*p == ' ' || *p == '\t') p++;
    if (*p == '#' || (p[0] == '/' && p[1] == '/')) continue;
    if (!started) {
      started = 1;
      int header = first_line(r, s, lineno, opt, defaults, &cells, &st);
      if (header) continue; /* the header, or an error */
    } else if (split_cells(s, r->delim, &cells) != 0) {
      st = fail(&r->rep, TRACE_READ_ERR_NOMEM, lineno, "out of memory");
      break;
    }
    st = read_row(r, &cells, lineno, trace);
  }
  if (st == TRACE_READ_OK) st = end_error(r, in, started, lineno);
  free(cells.v);
  free(line);
  return st;
}

/* ----------------------------------------------------------------- API ---- */

const char *trace_read_unit_name(const char *spelling, int force) {
  const unit_entry *u = spelling ? unit_lookup(spelling) : NULL;
  return u && u->kind == (force ? KIND_FORCE : KIND_TIME) ? u->canonical : NULL;
}

trace_read_options trace_read_options_default(void) {
  return (trace_read_options){.time_column = NULL, .force_column = NULL, .time_unit = "s", .force_unit = "N",
                              .axis = TRACE_READ_TIME, .max_bytes = TRACE_READ_MAX_BYTES,
                              .max_samples = TRACE_READ_MAX_SAMPLES};
}

/* Checks a column option: NULL, a 1-based number, or a non-empty name. */
static trace_read_status parse_column_option(const reporter *rep, int which, const char *text,
                                             column_option *opt) {
  *opt = (column_option){text, 0};
  if (!text) return TRACE_READ_OK;
  char s[48];
  const char *p = text;
  while (*p == ' ') p++;
  if (!*p) return fail(rep, TRACE_READ_ERR_OPTION, 0, "%s is empty; give a column name or number", option_name[which]);
  size_t n = 0;
  const char *q = p;
  for (; *q >= '0' && *q <= '9'; q++) {
    if (n > (SIZE_MAX - 9) / 10)
      return fail(rep, TRACE_READ_ERR_OPTION, 0, "%s '%s' is too large", option_name[which], shown(text, s));
    n = 10 * n + (size_t)(*q - '0');
  }
  while (*q == ' ') q++;
  if (q > p && !*q) {
    if (n == 0)
      return fail(rep, TRACE_READ_ERR_OPTION, 0, "%s 0: columns are numbered from 1", option_name[which]);
    opt->index = n;
  }
  return TRACE_READ_OK;
}

trace_read_status trace_read_stream(FILE *in, const char *name, const trace_read_options *options,
                                    phys_trace *trace, trace_read_info *info, char *msg, size_t msg_size) {
  trace_read_options o = options ? *options : trace_read_options_default();
  int displacement = o.axis == TRACE_READ_DISPLACEMENT;
  reader r = {.rep = {name ? name : "-", msg, msg_size},
              .displacement = displacement,
              .what = {displacement ? "displacement" : "time", "force"},
              .max_bytes = o.max_bytes ? o.max_bytes : TRACE_READ_MAX_BYTES,
              .max_samples = o.max_samples ? o.max_samples : TRACE_READ_MAX_SAMPLES};
  if (msg && msg_size) msg[0] = '\0';
  if (info) memset(info, 0, sizeof *info);
  phys_trace_clear(trace);
  if (displacement && (o.time_column || o.force_column))
    return fail(&r.rep, TRACE_READ_ERR_OPTION, 0, "--time-column and --force-column apply to time traces; the "
                "columns of a compression test are found by their names");
  const char *unit_text[2] = {o.time_unit ? o.time_unit : "s", o.force_unit ? o.force_unit : "N"};
  const unit_entry *defaults[2] = {NULL, NULL}; /* a displacement's unit comes from the header only */
  for (int w = displacement; w < 2; w++) {
    unit_kind want = w == 0 ? KIND_TIME : KIND_FORCE;
    defaults[w] = unit_lookup(unit_text[w]);
    if (!defaults[w] || defaults[w]->kind != want) {
      char s[48];
      return fail(&r.rep, TRACE_READ_ERR_OPTION, 0, "default %s unit '%s' is not supported (use %s)", r.what[w],
                  shown(unit_text[w], s), unit_choices(want));
    }
  }
  column_option opt[2];
  trace_read_status st = parse_column_option(&r.rep, 0, o.time_column, &opt[0]);
  if (st == TRACE_READ_OK) st = parse_column_option(&r.rep, 1, o.force_column, &opt[1]);
  if (st != TRACE_READ_OK) return st;

  locale_t c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
  if (c_locale == (locale_t)0) return fail(&r.rep, TRACE_READ_ERR_NOMEM, 0, "cannot create the C locale");
  locale_t previous = uselocale(c_locale);
  st = read_lines(&r, in, opt, defaults, trace);
  uselocale(previous);
  freelocale(c_locale);

  if (st != TRACE_READ_OK) {
    phys_trace_clear(trace);
    return st;
  }
  if (info) {
    info->delimiter = r.delim;
    info->decimal_comma = r.decimal_comma;
    info->header_line = r.header_line;
    for (int w = 0; w < 2; w++) {
      char *label = w == 0 ? info->time_label : info->force_label;
      snprintf(label, sizeof info->time_label, "%s", r.label[w]);
    }
    info->time_column = r.col[0] + 1;
    info->force_column = r.col[1] + 1;
    info->time_unit = r.unit[0]->canonical;
    info->force_unit = r.unit[1]->canonical;
    info->time_unit_assumed = r.unit_assumed[0];
    info->force_unit_assumed = r.unit_assumed[1];
    info->samples = r.samples;
  }
  return TRACE_READ_OK;
}

trace_read_status trace_read_file(const char *path, const trace_read_options *options, phys_trace *trace,
                                  trace_read_info *info, char *msg, size_t msg_size) {
  if (info) memset(info, 0, sizeof *info);
  phys_trace_clear(trace);
  FILE *in = fopen(path, "rb");
  if (!in) {
    reporter rep = {path, msg, msg_size};
    return fail(&rep, TRACE_READ_ERR_OPEN, 0, "cannot open: %s", strerror(errno));
  }
  trace_read_status st = trace_read_stream(in, path, options, trace, info, msg, msg_size);
  fclose(in);
  return st;
}
