/* explorer/study/cases.c: loading cases/ (body areas, materials, devices, robots, studies) from YAML.
 *
 * libyaml's document API loads a whole file into a node tree whose nodes carry their start marks, so every
 * check below can point at the exact value it rejects. Each file has a fixed schema, written as key tables
 * (key_spec); check_mapping() rejects unknown, duplicate and missing keys before any value is read, so the
 * readers after it may assume that required keys are present. Values are converted to SI here, once. */
#include "explorer/study/cases.h"

#include "base/error.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <yaml.h>

#ifndef PFMD_CASES_DIR
#define PFMD_CASES_DIR "cases" /* the build sets the source tree's cases/; this is a last resort */
#endif

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* Returns from the calling function when `expr` is not CASES_OK. */
#define TRY(expr)                         \
  do {                                    \
    cases_status try_status_ = (expr);    \
    if (try_status_ != CASES_OK) return try_status_; \
  } while (0)

/* Unit factors from the files' units to SI. */
static const double N_PER_MM = 1e3;     /* N/mm -> N/m */
static const double N_PER_CM2 = 1e4;    /* N/cm2 -> Pa */
static const double MM = 1e-3;          /* mm -> m, mm/s -> m/s */
static const double DEG = 3.14159265358979323846 / 180.0; /* deg -> rad */

/* Largest Levenshtein distance at which a misspelt name still gets a suggestion. */
#define SUGGEST_MAX_DISTANCE 3
/* Payloads closer than this [kg] are the same payload. */
#define PAYLOAD_MATCH_KG 1e-3
/* A payload's stated percentage may differ from mass / rated by this many percentage points. */
#define PERCENT_TOLERANCE 1.0

/* ------------------------------------------------------------------------------------------------ */
/* Messages                                                                                          */

/* Writes "path:line:column: text" into msg (may be NULL); returns CASES_ERR_INVALID. */
static cases_status vfail_at(char *msg, size_t size, const char *path, int line, int column,
                             const char *fmt, va_list ap) {
  char text[640];
  vsnprintf(text, sizeof text, fmt, ap);
  return err_set(msg, size, CASES_ERR_INVALID, "%s:%d:%d: %s", path ? path : "(cases)", line, column, text);
}

PRINTF_LIKE(5, 6)
static cases_status fail_loc(char *msg, size_t size, const char *path, cases_loc loc, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail_at(msg, size, path, loc.line, loc.column, fmt, ap);
  va_end(ap);
  return CASES_ERR_INVALID;
}

/* Case-insensitive Levenshtein distance; names longer than 63 characters count as far apart. */
static size_t edit_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b), row[64];
  if (la >= 64 || lb >= 64) return (size_t)-1;
  for (size_t j = 0; j <= lb; j++) row[j] = j;
  for (size_t i = 1; i <= la; i++) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      size_t up = row[j];
      size_t cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
      size_t best = diagonal + cost;
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diagonal = up;
    }
  }
  return row[lb];
}

/* Finds the nearest of a set of candidate names to a misspelt word, one candidate at a time. */
typedef struct {
  const char *word;
  const char *best; /* NULL when no candidate is near enough */
  size_t best_distance;
} suggester;

static void suggest_init(suggester *s, const char *word) {
  *s = (suggester){.word = word, .best = NULL, .best_distance = SUGGEST_MAX_DISTANCE + 1};
}

/* Keeps `candidate` when it is nearer than the best so far, within the limit and not a full rewrite. */
static void suggest_try(suggester *s, const char *candidate) {
  size_t d = edit_distance(s->word, candidate);
  if (d < s->best_distance && d < strlen(s->word)) {
    s->best = candidate;
    s->best_distance = d;
  }
}

/* "; did you mean 'x'?" for the best candidate, or "" when there is none. */
static const char *suggestion(const suggester *s, char *buf, size_t size) {
  if (!s->best) return "";
  snprintf(buf, size, "; did you mean '%s'?", s->best);
  return buf;
}

/* ------------------------------------------------------------------------------------------------ */
/* Documents                                                                                         */

/* One YAML file being read. */
typedef struct {
  const char *path;
  yaml_document_t doc;
  int loaded;        /* doc holds a document to delete */
  locale_t c_locale; /* strtod reads '.' as the decimal point whatever the user's locale */
  char *msg;
  size_t msg_size;
} doc_ctx;

static cases_loc loc_of(const yaml_node_t *node) {
  return (cases_loc){(int)node->start_mark.line + 1, (int)node->start_mark.column + 1};
}

/* Reports a problem with `node` at its start mark; returns CASES_ERR_INVALID. */
PRINTF_LIKE(3, 4)
static cases_status fail_node(doc_ctx *c, const yaml_node_t *node, const char *fmt, ...) {
  cases_loc loc = node ? loc_of(node) : (cases_loc){1, 1};
  va_list ap;
  va_start(ap, fmt);
  vfail_at(c->msg, c->msg_size, c->path, loc.line, loc.column, fmt, ap);
  va_end(ap);
  return CASES_ERR_INVALID;
}

static cases_status out_of_memory(doc_ctx *c) {
  return err_set(c->msg, c->msg_size, CASES_ERR_NOMEM, "%s: out of memory", c->path);
}

/* Line and column (1-based) of byte `offset` of a file: libyaml's reader errors give only the offset. */
static cases_loc offset_to_loc(const char *path, size_t offset) {
  cases_loc loc = {1, 1};
  FILE *f = fopen(path, "rb");
  if (!f) return loc;
  for (size_t i = 0; i < offset; i++) {
    int ch = fgetc(f);
    if (ch == EOF) break;
    if (ch == '\n') loc = (cases_loc){loc.line + 1, 1};
    else loc.column++;
  }
  fclose(f);
  return loc;
}

/* Reports libyaml's parse error as FILE:LINE:COLUMN. */
static cases_status parser_error(doc_ctx *c, const yaml_parser_t *p) {
  if (p->error == YAML_MEMORY_ERROR) return out_of_memory(c);
  cases_loc loc = {(int)p->problem_mark.line + 1, (int)p->problem_mark.column + 1};
  if (p->error == YAML_READER_ERROR) loc = offset_to_loc(c->path, p->problem_offset);
  const char *problem = p->problem ? p->problem : "unreadable input";
  return fail_loc(c->msg, c->msg_size, c->path, loc, "not valid YAML: %s%s%s%s", problem,
                  p->context ? " (" : "", p->context ? p->context : "", p->context ? ")" : "");
}

/* Rejects a second document in the stream: a file holds one mapping. */
static cases_status check_single_document(doc_ctx *c, yaml_parser_t *p) {
  yaml_document_t extra;
  if (!yaml_parser_load(p, &extra)) return parser_error(c, p);
  yaml_node_t *root = yaml_document_get_root_node(&extra);
  cases_status st = CASES_OK;
  if (root) st = fail_node(c, root, "a second YAML document; a cases file holds exactly one");
  yaml_document_delete(&extra);
  return st;
}

/* Parses the file's single document into c->doc. */
static cases_status load_document(doc_ctx *c, FILE *f) {
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return out_of_memory(c);
  yaml_parser_set_input_file(&parser, f);
  cases_status st = CASES_OK;
  if (!yaml_parser_load(&parser, &c->doc)) st = parser_error(c, &parser);
  else c->loaded = 1;
  if (st == CASES_OK && !yaml_document_get_root_node(&c->doc))
    st = fail_loc(c->msg, c->msg_size, c->path, (cases_loc){1, 1}, "empty file: expected a YAML mapping");
  if (st == CASES_OK) st = check_single_document(c, &parser);
  yaml_parser_delete(&parser);
  return st;
}

/* Opens and parses `path`; on success c->doc has a root node. Always pair with doc_close(). */
static cases_status doc_open(doc_ctx *c, const char *path, char *msg, size_t size) {
  *c = (doc_ctx){.path = path, .loaded = 0, .c_locale = (locale_t)0, .msg = msg, .msg_size = size};
  c->c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
  if (c->c_locale == (locale_t)0) return out_of_memory(c);
  FILE *f = fopen(path, "rb");
  if (!f) return err_set(msg, size, CASES_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
  cases_status st = load_document(c, f);
  fclose(f);
  return st;
}

/* Frees what doc_open() acquired; safe after a failed doc_open(). */
static void doc_close(doc_ctx *c) {
  if (c->loaded) yaml_document_delete(&c->doc);
  if (c->c_locale != (locale_t)0) freelocale(c->c_locale);
  c->loaded = 0;
  c->c_locale = (locale_t)0;
}

static yaml_node_t *doc_root(doc_ctx *c) { return yaml_document_get_root_node(&c->doc); }

/* ------------------------------------------------------------------------------------------------ */
/* Nodes: shapes, keys and scalar values                                                            */

static const char *scalar_text(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

static int is_plain_scalar(const yaml_node_t *n) {
  return n->type == YAML_SCALAR_NODE && n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
}

/* Describes a node for "expected X, not Y" messages. */
static const char *node_shape(const yaml_node_t *n, char *buf, size_t size) {
  if (n->type == YAML_SEQUENCE_NODE) return "a list";
  if (n->type == YAML_MAPPING_NODE) return "a mapping";
  if (n->data.scalar.length == 0) return "an empty value";
  if (!is_plain_scalar(n)) snprintf(buf, size, "the quoted text '%.40s'", scalar_text(n));
  else snprintf(buf, size, "'%.40s'", scalar_text(n));
  return buf;
}

/* The keys a mapping may hold; a table ends with {NULL, 0}. */
typedef struct {
  const char *key;
  int required;
} key_spec;

static int spec_has(const key_spec *spec, const char *key) {
  for (; spec->key; spec++)
    if (strcmp(spec->key, key) == 0) return 1;
  return 0;
}

/* The value of `key` in mapping `map`, or NULL when absent. */
static yaml_node_t *find_value(doc_ctx *c, const yaml_node_t *map, const char *key) {
  for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
    yaml_node_t *k = yaml_document_get_node(&c->doc, p->key);
    if (k && k->type == YAML_SCALAR_NODE && strcmp(scalar_text(k), key) == 0)
      return yaml_document_get_node(&c->doc, p->value);
  }
  return NULL;
}

/* Reports an unknown key, suggesting the nearest valid one or listing them all. */
static cases_status unknown_key(doc_ctx *c, const yaml_node_t *key, const char *what, const key_spec *spec) {
  suggester s;
  suggest_init(&s, scalar_text(key));
  for (const key_spec *k = spec; k->key; k++) suggest_try(&s, k->key);
  if (s.best) return fail_node(c, key, "unknown key '%s'; did you mean '%s'?", scalar_text(key), s.best);
  char valid[320] = "";
  for (const key_spec *k = spec; k->key; k++) {
    size_t used = strlen(valid);
    snprintf(valid + used, sizeof valid - used, "%s%s", used ? ", " : "", k->key);
  }
  return fail_node(c, key, "unknown key '%s' in %s (valid keys: %s)", scalar_text(key), what, valid);
}

/* Checks one key of a mapping: a known name, not repeated before. */
static cases_status check_key(doc_ctx *c, const yaml_node_t *map, const yaml_node_pair_t *pair,
                              const char *what, const key_spec *spec) {
  yaml_node_t *key = yaml_document_get_node(&c->doc, pair->key);
  if (key->type != YAML_SCALAR_NODE) return fail_node(c, key, "a key of %s must be a name", what);
  if (!spec_has(spec, scalar_text(key))) return unknown_key(c, key, what, spec);
  for (const yaml_node_pair_t *p = map->data.mapping.pairs.start; p < pair; p++) {
    yaml_node_t *earlier = yaml_document_get_node(&c->doc, p->key);
    if (earlier->type == YAML_SCALAR_NODE && strcmp(scalar_text(earlier), scalar_text(key)) == 0)
      return fail_node(c, key, "duplicate key '%s' in %s", scalar_text(key), what);
  }
  return CASES_OK;
}

/* Checks that `map` is a mapping whose keys are all in `spec`, once each, with every required key. */
static cases_status check_mapping(doc_ctx *c, const yaml_node_t *map, const char *what, const key_spec *spec) {
  char buf[64];
  if (map->type != YAML_MAPPING_NODE)
    return fail_node(c, map, "expected a mapping (key: value) for %s, not %s", what, node_shape(map, buf, sizeof buf));
  for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++)
    TRY(check_key(c, map, p, what, spec));
  for (const key_spec *k = spec; k->key; k++)
    if (k->required && !find_value(c, map, k->key))
      return fail_node(c, map, "missing key '%s' in %s", k->key, what);
  return CASES_OK;
}

/* Allowed interval of a number: [lo, hi], or (lo, hi] when lo_open; hi may be INFINITY. */
typedef struct {
  double lo, hi;
  int lo_open;
} range;

static const range POSITIVE = {0.0, INFINITY, 1};
static const range NON_NEGATIVE = {0.0, INFINITY, 0};
static const range ANY_FINITE = {-INFINITY, INFINITY, 0};
static const range ANGLE_DEG = {-360.0, 360.0, 0};
static const range ANGLE_RAD = {-2.0 * 3.14159265358979323846, 2.0 * 3.14159265358979323846, 0};

/* 1 when v is finite and inside r. */
static int in_range(double v, const range *r) {
  return isfinite(v) && (r->lo_open ? v > r->lo : v >= r->lo) && v <= r->hi;
}

/* Reports v outside r for `key`, saying the allowed interval. */
static cases_status fail_range(doc_ctx *c, const yaml_node_t *n, const char *key, const range *r, double v) {
  if (isinf(r->hi))
    return fail_node(c, n, "'%s' must be %s %g (got %g)", key, r->lo_open ? ">" : ">=", r->lo, v);
  return fail_node(c, n, "'%s' must lie in %c%g, %g] (got %g)", key, r->lo_open ? '(' : '[', r->lo, r->hi, v);
}

/* Parses a plain scalar as a finite decimal number in the C locale; returns 1 on success. */
static int scalar_number(doc_ctx *c, const yaml_node_t *n, double *out) {
  if (!is_plain_scalar(n) || n->data.scalar.length == 0) return 0;
  const char *text = scalar_text(n);
  /* Only decimal notation: strtod would also take hex, "inf" and "nan". */
  if (strspn(text, "0123456789+-.eE") != strlen(text)) return 0;
  locale_t previous = uselocale(c->c_locale);
  char *end = NULL;
  double v = strtod(text, &end);
  uselocale(previous);
  if (end == text || *end != '\0' || !isfinite(v)) return 0;
  *out = v;
  return 1;
}

/* Reads node `n` (the value of `key`) as a number in range `r`. */
static cases_status node_number(doc_ctx *c, const yaml_node_t *n, const char *key, const range *r, double *out) {
  char buf[80];
  double v;
  if (!scalar_number(c, n, &v))
    return fail_node(c, n, "expected a number for '%s', not %s", key, node_shape(n, buf, sizeof buf));
  if (!in_range(v, r)) return fail_range(c, n, key, r, v);
  *out = v;
  return CASES_OK;
}

/* Reads node `n` as a whole number in [lo, hi]. */
static cases_status node_int(doc_ctx *c, const yaml_node_t *n, const char *key, int lo, int hi, int *out) {
  char buf[80];
  double v;
  if (!scalar_number(c, n, &v) || v != floor(v) || strpbrk(scalar_text(n), ".eE"))
    return fail_node(c, n, "expected a whole number for '%s', not %s", key, node_shape(n, buf, sizeof buf));
  if (v < lo || v > hi) return fail_node(c, n, "'%s' must lie in [%d, %d] (got %g)", key, lo, hi, v);
  *out = (int)v;
  return CASES_OK;
}

/* Reads node `n` as non-empty text into a new string *out. */
static cases_status node_text(doc_ctx *c, const yaml_node_t *n, const char *key, char **out) {
  char buf[80];
  if (n->type != YAML_SCALAR_NODE || n->data.scalar.length == 0)
    return fail_node(c, n, "expected text for '%s', not %s", key, node_shape(n, buf, sizeof buf));
  free(*out);
  *out = strdup(scalar_text(n));
  return *out ? CASES_OK : out_of_memory(c);
}

/* Reads node `n` as one of `choices` (NULL-terminated, case-insensitive) into *index. */
static cases_status node_choice(doc_ctx *c, const yaml_node_t *n, const char *key, const char *const *choices,
                                int *index) {
  char buf[80], hint[96];
  if (n->type != YAML_SCALAR_NODE)
    return fail_node(c, n, "expected a name for '%s', not %s", key, node_shape(n, buf, sizeof buf));
  suggester s;
  suggest_init(&s, scalar_text(n));
  for (int i = 0; choices[i]; i++) {
    if (strcasecmp(choices[i], scalar_text(n)) == 0) {
      *index = i;
      return CASES_OK;
    }
    suggest_try(&s, choices[i]);
  }
  if (s.best) return fail_node(c, n, "unknown %s '%s'%s", key, scalar_text(n), suggestion(&s, hint, sizeof hint));
  char allowed[160] = "";
  for (int i = 0; choices[i]; i++) {
    size_t used = strlen(allowed);
    snprintf(allowed + used, sizeof allowed - used, "%s%s", i ? ", " : "", choices[i]);
  }
  return fail_node(c, n, "unknown %s '%s' (allowed: %s)", key, scalar_text(n), allowed);
}

/* Reads node `n` as true or false. */
static cases_status node_bool(doc_ctx *c, const yaml_node_t *n, const char *key, int *out) {
  static const char *const words[] = {"false", "true", NULL};
  char buf[80];
  if (!is_plain_scalar(n))
    return fail_node(c, n, "expected true or false for '%s', not %s", key, node_shape(n, buf, sizeof buf));
  for (int i = 0; words[i]; i++) {
    if (strcasecmp(words[i], scalar_text(n)) == 0) {
      *out = i;
      return CASES_OK;
    }
  }
  return fail_node(c, n, "expected true or false for '%s', not %s", key, node_shape(n, buf, sizeof buf));
}

/* Reads node `n` as a number in `r`, or as the plain word `word` (then *is_word = 1, *out untouched). */
static cases_status node_number_or_word(doc_ctx *c, const yaml_node_t *n, const char *key, const char *word,
                                        const range *r, double *out, int *is_word) {
  char buf[80];
  double v;
  *is_word = is_plain_scalar(n) && strcasecmp(scalar_text(n), word) == 0;
  if (*is_word) return CASES_OK;
  if (!scalar_number(c, n, &v))
    return fail_node(c, n, "expected a number or %s for '%s', not %s", word, key, node_shape(n, buf, sizeof buf));
  if (!in_range(v, r)) return fail_range(c, n, key, r, v);
  *out = v;
  return CASES_OK;
}

/* The getters below read the value of `key` in `map`; an absent (optional) key leaves *out untouched. */

static cases_status get_number(doc_ctx *c, const yaml_node_t *map, const char *key, const range *r, double *out) {
  const yaml_node_t *n = find_value(c, map, key);
  return n ? node_number(c, n, key, r, out) : CASES_OK;
}

static cases_status get_int(doc_ctx *c, const yaml_node_t *map, const char *key, int lo, int hi, int *out) {
  const yaml_node_t *n = find_value(c, map, key);
  return n ? node_int(c, n, key, lo, hi, out) : CASES_OK;
}

static cases_status get_text(doc_ctx *c, const yaml_node_t *map, const char *key, char **out) {
  const yaml_node_t *n = find_value(c, map, key);
  return n ? node_text(c, n, key, out) : CASES_OK;
}

static cases_status get_bool(doc_ctx *c, const yaml_node_t *map, const char *key, int *out) {
  const yaml_node_t *n = find_value(c, map, key);
  return n ? node_bool(c, n, key, out) : CASES_OK;
}

static cases_status get_choice(doc_ctx *c, const yaml_node_t *map, const char *key, const char *const *choices,
                               int *index) {
  const yaml_node_t *n = find_value(c, map, key);
  return n ? node_choice(c, n, key, choices, index) : CASES_OK;
}

/* Checks that `n` (the value of `key`) is a list. */
static cases_status need_list(doc_ctx *c, const yaml_node_t *n, const char *key) {
  char buf[80];
  if (n->type == YAML_SEQUENCE_NODE) return CASES_OK;
  return fail_node(c, n, "expected a list for '%s' (such as [a, b] or '- ' lines), not %s", key,
                   node_shape(n, buf, sizeof buf));
}

static size_t list_length(const yaml_node_t *seq) {
  return (size_t)(seq->data.sequence.items.top - seq->data.sequence.items.start);
}

static yaml_node_t *list_item(doc_ctx *c, const yaml_node_t *seq, size_t i) {
  return yaml_document_get_node(&c->doc, seq->data.sequence.items.start[i]);
}

/* Allocates n zeroed items of `size` bytes into *out (NULL when n is 0). */
static cases_status alloc_items(doc_ctx *c, size_t n, size_t size, void **out) {
  *out = NULL;
  if (n == 0) return CASES_OK;
  *out = calloc(n, size);
  return *out ? CASES_OK : out_of_memory(c);
}

/* Reads list `key` of numbers in `r` into a new array *out of *count items (absent: untouched). */
static cases_status get_number_list(doc_ctx *c, const yaml_node_t *map, const char *key, const range *r,
                                    double **out, size_t *count) {
  const yaml_node_t *seq = find_value(c, map, key);
  if (!seq) return CASES_OK;
  TRY(need_list(c, seq, key));
  void *mem;
  TRY(alloc_items(c, list_length(seq), sizeof(double), &mem));
  free(*out);
  *out = mem;
  *count = list_length(seq);
  for (size_t i = 0; i < *count; i++) TRY(node_number(c, list_item(c, seq, i), key, r, &(*out)[i]));
  return CASES_OK;
}

/* Reads list `key` of exactly `count` numbers in `r`, each times `scale`, into out[]. */
static cases_status get_number_array(doc_ctx *c, const yaml_node_t *map, const char *key, const range *r,
                                     double scale, double *out, size_t count) {
  const yaml_node_t *seq = find_value(c, map, key);
  if (!seq) return CASES_OK;
  TRY(need_list(c, seq, key));
  if (list_length(seq) != count)
    return fail_node(c, seq, "expected %zu values for '%s', got %zu", count, key, list_length(seq));
  for (size_t i = 0; i < count; i++) {
    TRY(node_number(c, list_item(c, seq, i), key, r, &out[i]));
    out[i] *= scale;
  }
  return CASES_OK;
}

/* Reads list `key` of texts into a new array *out of *count strings (absent: untouched). */
static cases_status get_text_list(doc_ctx *c, const yaml_node_t *map, const char *key, char ***out,
                                  size_t *count) {
  const yaml_node_t *seq = find_value(c, map, key);
  if (!seq) return CASES_OK;
  TRY(need_list(c, seq, key));
  void *mem;
  TRY(alloc_items(c, list_length(seq), sizeof(char *), &mem));
  *out = mem;
  *count = list_length(seq);
  for (size_t i = 0; i < *count; i++) TRY(node_text(c, list_item(c, seq, i), key, &(*out)[i]));
  return CASES_OK;
}

/* Checks that `n` holds at least one item. */
static cases_status need_items(doc_ctx *c, const yaml_node_t *n, const char *key) {
  if (list_length(n) > 0) return CASES_OK;
  return fail_node(c, n, "'%s' must list at least one item", key);
}

/* ------------------------------------------------------------------------------------------------ */
/* Freeing                                                                                           */

static void free_regions(cases_region *r, size_t n) {
  for (size_t i = 0; r && i < n; i++) free(r[i].name);
  free(r);
}

static void free_body_areas(cases_body_area *a, size_t n) {
  for (size_t i = 0; a && i < n; i++) {
    free(a[i].name);
    free(a[i].pfmd_pad);
    free(a[i].pfmd_basis);
  }
  free(a);
}

static void free_materials(cases_material *m, size_t n) {
  for (size_t i = 0; m && i < n; i++) free(m[i].name);
  free(m);
}

static void free_devices(cases_device *d, size_t n) {
  for (size_t i = 0; d && i < n; i++) {
    free(d[i].name);
    free(d[i].maker);
    free(d[i].free_masses);
    free(d[i].bumper_mass_basis);
  }
  free(d);
}

static void free_robot(cases_robot *r) {
  free(r->name);
  for (size_t i = 0; r->aliases && i < r->alias_count; i++) free(r->aliases[i]);
  free(r->aliases);
  free(r->maker);
  free(r->moving_mass_basis);
  for (size_t i = 0; r->payloads && i < r->payload_count; i++) free(r->payloads[i].basis);
  free(r->payloads);
  free(r->kinematics.model);
  free(r->kinematics.source);
  free(r->kinematics.mass_properties_source);
  free(r->kinematics.rotor_inertia_basis);
  free(r->kinematics.tool_offset_basis);
}

static void free_robots(cases_robot *r, size_t n) {
  for (size_t i = 0; r && i < n; i++) free_robot(&r[i]);
  free(r);
}

static void free_campaign(cases_campaign *cp) {
  free((void *)cp->payloads);
  free((void *)cp->devices);
  free((void *)cp->body_areas);
  free(cp->free_masses);
}

void cases_study_free(cases_study *study) {
  if (!study) return;
  free(study->path);
  free(study->name);
  free(study->description);
  free(study->options.output);
  for (size_t i = 0; study->campaigns && i < study->campaign_count; i++) free_campaign(&study->campaigns[i]);
  free(study->campaigns);
  cases_published *pub = &study->published;
  free(pub->source);
  for (size_t i = 0; pub->speeds && i < pub->speed_count; i++) free(pub->speeds[i].method), free(pub->speeds[i].note);
  free(pub->speeds);
  for (size_t i = 0; pub->accuracy && i < pub->accuracy_count; i++)
    free(pub->accuracy[i].method), free(pub->accuracy[i].note);
  free(pub->accuracy);
  for (size_t i = 0; study->companions && i < study->companion_count; i++) cases_study_free(&study->companions[i]);
  free(study->companions);
  memset(study, 0, sizeof *study);
}

void cases_free(cases_set *set) {
  if (!set) return;
  free(set->dir);
  free(set->body_areas_path);
  free(set->materials_path);
  free(set->devices_path);
  free(set->robots_path);
  free_regions(set->regions, set->region_count);
  free_body_areas(set->body_areas, set->body_area_count);
  free_materials(set->materials, set->material_count);
  free(set->impactor.shape);
  free_devices(set->devices, set->device_count);
  free_robots(set->robots, set->robot_count);
  for (size_t i = 0; set->studies && i < set->study_count; i++) cases_study_free(&set->studies[i]);
  free(set->studies);
  memset(set, 0, sizeof *set);
}

/* Replaces *slot by a copy of `path`. */
static cases_status set_path(char **slot, const char *path, char *msg, size_t size) {
  char *copy = strdup(path);
  if (!copy) return err_set(msg, size, CASES_ERR_NOMEM, "%s: out of memory", path);
  free(*slot);
  *slot = copy;
  return CASES_OK;
}

/* Opens `path`, runs `parse` on its document, and closes it. */
static cases_status parse_file(const char *path, cases_status (*parse)(doc_ctx *, void *), void *data, char *msg,
                               size_t size) {
  doc_ctx c;
  cases_status st = doc_open(&c, path, msg, size);
  if (st == CASES_OK) st = parse(&c, data);
  doc_close(&c);
  return st;
}

/* ------------------------------------------------------------------------------------------------ */
/* body_areas.yaml                                                                                   */

static const key_spec BODY_FILE_KEYS[] = {{"regions", 1}, {"body_areas", 1}, {NULL, 0}};
static const key_spec REGION_KEYS[] = {{"name", 1}, {"spring_N_per_mm", 1}, {"effective_mass_kg", 1}, {NULL, 0}};
static const key_spec AREA_KEYS[] = {{"id", 1},      {"name", 1},    {"region", 1},
                                     {"pressure_N_per_cm2", 1},      {"force_N", 1},
                                     {"transient_factor", 1},        {"pfmd", 1},
                                     {NULL, 0}};
static const key_spec PFMD_KEYS[] = {{"spring_N_per_mm", 1}, {"pad", 1}, {"basis", 1}, {NULL, 0}};

/* What body_areas.yaml holds, before it replaces the set's. */
typedef struct {
  cases_region *regions;
  size_t region_count;
  cases_body_area *areas;
  size_t area_count;
} body_data;

/* Reads regions[i] (Table A.3) and rejects a repeated name. */
static cases_status parse_region(doc_ctx *c, const yaml_node_t *n, body_data *d, size_t i) {
  cases_region *r = &d->regions[i];
  TRY(check_mapping(c, n, "a region", REGION_KEYS));
  r->loc = loc_of(n);
  TRY(get_text(c, n, "name", &r->name));
  TRY(get_number(c, n, "spring_N_per_mm", &POSITIVE, &r->spring_stiffness));
  TRY(get_number(c, n, "effective_mass_kg", &POSITIVE, &r->effective_mass));
  r->spring_stiffness *= N_PER_MM;
  for (size_t j = 0; j < i; j++)
    if (strcasecmp(d->regions[j].name, r->name) == 0)
      return fail_node(c, find_value(c, n, "name"), "duplicate region '%s' (first at line %d)", r->name,
                       d->regions[j].loc.line);
  return CASES_OK;
}

/* Resolves the area's `region` name among the file's regions. */
static cases_status get_region_ref(doc_ctx *c, const yaml_node_t *area, const body_data *d,
                                   const cases_region **out) {
  const yaml_node_t *n = find_value(c, area, "region");
  char *name = NULL, hint[96];
  TRY(node_text(c, n, "region", &name));
  suggester s;
  suggest_init(&s, name);
  *out = NULL;
  for (size_t j = 0; j < d->region_count && !*out; j++) {
    if (strcasecmp(d->regions[j].name, name) == 0) *out = &d->regions[j];
    suggest_try(&s, d->regions[j].name);
  }
  cases_status st = CASES_OK;
  if (!*out) st = fail_node(c, n, "unknown region '%s'%s", name, suggestion(&s, hint, sizeof hint));
  free(name);
  return st;
}

/* Reads a body area's `pfmd:` mapping: spring, pad name (resolved later by cases_link) and basis. */
static cases_status parse_pfmd(doc_ctx *c, const yaml_node_t *n, cases_body_area *a) {
  TRY(check_mapping(c, n, "a PFMD set-up (pfmd)", PFMD_KEYS));
  TRY(get_number(c, n, "spring_N_per_mm", &POSITIVE, &a->pfmd_spring));
  TRY(get_text(c, n, "pad", &a->pfmd_pad));
  TRY(get_text(c, n, "basis", &a->pfmd_basis));
  a->pfmd_spring *= N_PER_MM;
  a->pad_loc = loc_of(find_value(c, n, "pad"));
  return CASES_OK;
}

/* transient_factor: a factor >= 1, or `none` (stored as 0) where transient contact is not permitted. */
static cases_status get_transient(doc_ctx *c, const yaml_node_t *area, double *out) {
  static const range AT_LEAST_ONE = {1.0, INFINITY, 0};
  int none = 0;
  TRY(node_number_or_word(c, find_value(c, area, "transient_factor"), "transient_factor", "none", &AT_LEAST_ONE,
                          out, &none));
  if (none) *out = 0.0;
  return CASES_OK;
}

/* Rejects a body area whose id or name an earlier one has. */
static cases_status check_area_unique(doc_ctx *c, const yaml_node_t *n, const body_data *d, size_t i) {
  const cases_body_area *a = &d->areas[i];
  for (size_t j = 0; j < i; j++) {
    if (d->areas[j].id == a->id)
      return fail_node(c, find_value(c, n, "id"), "duplicate body area id %d (first at line %d)", a->id,
                       d->areas[j].loc.line);
    if (strcasecmp(d->areas[j].name, a->name) == 0)
      return fail_node(c, find_value(c, n, "name"), "duplicate body area name '%s' (first at line %d)", a->name,
                       d->areas[j].loc.line);
  }
  return CASES_OK;
}

/* Reads areas[i] (Table A.2 and its PFMD set-up), converting to SI. */
static cases_status parse_area(doc_ctx *c, const yaml_node_t *n, body_data *d, size_t i) {
  cases_body_area *a = &d->areas[i];
  TRY(check_mapping(c, n, "a body area", AREA_KEYS));
  a->loc = loc_of(n);
  TRY(get_int(c, n, "id", 1, 29, &a->id));
  TRY(get_text(c, n, "name", &a->name));
  TRY(get_region_ref(c, n, d, &a->region));
  TRY(get_number(c, n, "pressure_N_per_cm2", &POSITIVE, &a->pressure_limit));
  TRY(get_number(c, n, "force_N", &POSITIVE, &a->force_limit));
  TRY(get_transient(c, n, &a->transient_factor));
  TRY(parse_pfmd(c, find_value(c, n, "pfmd"), a));
  a->pressure_limit *= N_PER_CM2;
  return check_area_unique(c, n, d, i);
}

/* Reads body_areas.yaml: regions first, so that body areas can refer to them in any key order. */
static cases_status parse_body_file(doc_ctx *c, void *data) {
  body_data *d = data;
  yaml_node_t *root = doc_root(c), *regions, *areas;
  void *mem;
  TRY(check_mapping(c, root, "the body areas file", BODY_FILE_KEYS));
  regions = find_value(c, root, "regions");
  areas = find_value(c, root, "body_areas");
  TRY(need_list(c, regions, "regions"));
  TRY(need_list(c, areas, "body_areas"));
  TRY(alloc_items(c, list_length(regions), sizeof *d->regions, &mem));
  d->regions = mem;
  d->region_count = list_length(regions);
  for (size_t i = 0; i < d->region_count; i++) TRY(parse_region(c, list_item(c, regions, i), d, i));
  TRY(alloc_items(c, list_length(areas), sizeof *d->areas, &mem));
  d->areas = mem;
  d->area_count = list_length(areas);
  for (size_t i = 0; i < d->area_count; i++) TRY(parse_area(c, list_item(c, areas, i), d, i));
  return CASES_OK;
}

cases_status cases_load_body_areas(const char *path, cases_set *set, char *msg, size_t msg_size) {
  body_data d = {0};
  cases_status st = parse_file(path, parse_body_file, &d, msg, msg_size);
  if (st == CASES_OK) st = set_path(&set->body_areas_path, path, msg, msg_size);
  if (st != CASES_OK) {
    free_regions(d.regions, d.region_count);
    free_body_areas(d.areas, d.area_count);
    return st;
  }
  free_regions(set->regions, set->region_count);
  free_body_areas(set->body_areas, set->body_area_count);
  set->regions = d.regions;
  set->region_count = d.region_count;
  set->body_areas = d.areas;
  set->body_area_count = d.area_count;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* materials.yaml                                                                                    */

static const key_spec MATERIAL_FILE_KEYS[] = {{"materials", 1}, {NULL, 0}};
static const key_spec MATERIAL_KEYS[] = {{"name", 1},    {"shore_A", 1},          {"shore_tolerance_A", 1},
                                         {"pad_law", 1}, {"stiffness_N_per_mm", 1}, {"damping_N_s_per_m", 1},
                                         {"illustrative", 1}, {NULL, 0}};

/* Pad laws a file may name. Hunt-Crossley needs its own stiffness unit (N/m^n) in the key: not yet. */
static const char *const PAD_LAWS[] = {"kelvin-voigt", NULL};

typedef struct {
  cases_material *items;
  size_t count;
} material_data;

/* Reads items[i], a pad material, and rejects a repeated name. */
static cases_status parse_material(doc_ctx *c, const yaml_node_t *n, material_data *d, size_t i) {
  static const range SHORE = {0.0, 100.0, 0};
  cases_material *m = &d->items[i];
  int law = 0;
  TRY(check_mapping(c, n, "a material", MATERIAL_KEYS));
  m->loc = loc_of(n);
  TRY(get_text(c, n, "name", &m->name));
  TRY(get_number(c, n, "shore_A", &SHORE, &m->shore_a));
  TRY(get_number(c, n, "shore_tolerance_A", &NON_NEGATIVE, &m->shore_a_tolerance));
  TRY(get_choice(c, n, "pad_law", PAD_LAWS, &law));
  TRY(get_number(c, n, "stiffness_N_per_mm", &POSITIVE, &m->stiffness));
  TRY(get_number(c, n, "damping_N_s_per_m", &NON_NEGATIVE, &m->damping));
  TRY(get_bool(c, n, "illustrative", &m->illustrative));
  m->pad_law = PHYS_PAD_KELVIN_VOIGT;
  m->stiffness *= N_PER_MM;
  for (size_t j = 0; j < i; j++)
    if (strcasecmp(d->items[j].name, m->name) == 0)
      return fail_node(c, find_value(c, n, "name"), "duplicate material '%s' (first at line %d)", m->name,
                       d->items[j].loc.line);
  return CASES_OK;
}

/* Reads materials.yaml. */
static cases_status parse_material_file(doc_ctx *c, void *data) {
  material_data *d = data;
  yaml_node_t *root = doc_root(c), *seq;
  void *mem;
  TRY(check_mapping(c, root, "the materials file", MATERIAL_FILE_KEYS));
  seq = find_value(c, root, "materials");
  TRY(need_list(c, seq, "materials"));
  TRY(alloc_items(c, list_length(seq), sizeof *d->items, &mem));
  d->items = mem;
  d->count = list_length(seq);
  for (size_t i = 0; i < d->count; i++) TRY(parse_material(c, list_item(c, seq, i), d, i));
  return CASES_OK;
}

cases_status cases_load_materials(const char *path, cases_set *set, char *msg, size_t msg_size) {
  material_data d = {0};
  cases_status st = parse_file(path, parse_material_file, &d, msg, msg_size);
  if (st == CASES_OK) st = set_path(&set->materials_path, path, msg, msg_size);
  if (st != CASES_OK) {
    free_materials(d.items, d.count);
    return st;
  }
  free_materials(set->materials, set->material_count);
  set->materials = d.items;
  set->material_count = d.count;
  /* The body areas' links pointed into the old array: cases_link() must run again. */
  for (size_t i = 0; i < set->body_area_count; i++) set->body_areas[i].pfmd_material = NULL;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* devices.yaml                                                                                      */

static const key_spec DEVICE_FILE_KEYS[] = {{"impactor", 1}, {"devices", 1}, {NULL, 0}};
static const key_spec IMPACTOR_KEYS[] = {{"shape", 1}, {"diameter_mm", 1}, {NULL, 0}};
static const key_spec DEVICE_KEYS[] = {{"name", 1},           {"maker", 1},          {"range_min_N", 1},
                                       {"range_max_N", 1},    {"sample_rate_Hz", 1}, {"free_masses_kg", 1},
                                       {"bumper_mass_kg", 1}, {"bumper_mass_basis", 1},
                                       {"guide_friction_N", 1}, {"noise_std_N", 0},  {NULL, 0}};
static const char *const IMPACTOR_SHAPES[] = {"cylinder", NULL};

typedef struct {
  cases_impactor impactor;
  cases_device *items;
  size_t count;
} device_data;

/* Reads the impactor mapping of devices.yaml. */
static cases_status parse_impactor(doc_ctx *c, const yaml_node_t *n, cases_impactor *imp) {
  int shape = 0;
  TRY(check_mapping(c, n, "the impactor", IMPACTOR_KEYS));
  TRY(get_choice(c, n, "shape", IMPACTOR_SHAPES, &shape));
  TRY(get_number(c, n, "diameter_mm", &POSITIVE, &imp->diameter));
  imp->diameter *= MM;
  imp->shape = strdup(IMPACTOR_SHAPES[shape]);
  return imp->shape ? CASES_OK : out_of_memory(c);
}

/* Checks what relates several of a device's values: range order, free masses above the bumper mass. */
static cases_status check_device(doc_ctx *c, const yaml_node_t *n, const cases_device *dev) {
  if (dev->range_max <= dev->range_min)
    return fail_node(c, find_value(c, n, "range_max_N"), "'range_max_N' (%g) must exceed range_min_N (%g)",
                     dev->range_max, dev->range_min);
  const yaml_node_t *masses = find_value(c, n, "free_masses_kg");
  for (size_t i = 0; i < dev->free_mass_count; i++)
    if (dev->free_masses[i] <= dev->bumper_mass)
      return fail_node(c, list_item(c, masses, i), "free mass %g kg must exceed the bumper mass %g kg",
                       dev->free_masses[i], dev->bumper_mass);
  return CASES_OK;
}

/* Reads items[i], a PFMD, and rejects a repeated name. */
static cases_status parse_device(doc_ctx *c, const yaml_node_t *n, device_data *d, size_t i) {
  cases_device *dev = &d->items[i];
  TRY(check_mapping(c, n, "a device", DEVICE_KEYS));
  dev->loc = loc_of(n);
  TRY(get_text(c, n, "name", &dev->name));
  TRY(get_text(c, n, "maker", &dev->maker));
  TRY(get_number(c, n, "range_min_N", &NON_NEGATIVE, &dev->range_min));
  TRY(get_number(c, n, "range_max_N", &POSITIVE, &dev->range_max));
  TRY(get_number(c, n, "sample_rate_Hz", &POSITIVE, &dev->sample_rate));
  TRY(get_number_list(c, n, "free_masses_kg", &POSITIVE, &dev->free_masses, &dev->free_mass_count));
  TRY(get_number(c, n, "bumper_mass_kg", &POSITIVE, &dev->bumper_mass));
  TRY(get_text(c, n, "bumper_mass_basis", &dev->bumper_mass_basis));
  TRY(get_number(c, n, "guide_friction_N", &NON_NEGATIVE, &dev->guide_friction));
  TRY(get_number(c, n, "noise_std_N", &NON_NEGATIVE, &dev->noise_std));
  TRY(check_device(c, n, dev));
  for (size_t j = 0; j < i; j++)
    if (strcasecmp(d->items[j].name, dev->name) == 0)
      return fail_node(c, find_value(c, n, "name"), "duplicate device '%s' (first at line %d)", dev->name,
                       d->items[j].loc.line);
  return CASES_OK;
}

/* Reads devices.yaml. */
static cases_status parse_device_file(doc_ctx *c, void *data) {
  device_data *d = data;
  yaml_node_t *root = doc_root(c), *seq;
  void *mem;
  TRY(check_mapping(c, root, "the devices file", DEVICE_FILE_KEYS));
  TRY(parse_impactor(c, find_value(c, root, "impactor"), &d->impactor));
  seq = find_value(c, root, "devices");
  TRY(need_list(c, seq, "devices"));
  TRY(alloc_items(c, list_length(seq), sizeof *d->items, &mem));
  d->items = mem;
  d->count = list_length(seq);
  for (size_t i = 0; i < d->count; i++) TRY(parse_device(c, list_item(c, seq, i), d, i));
  return CASES_OK;
}

cases_status cases_load_devices(const char *path, cases_set *set, char *msg, size_t msg_size) {
  device_data d = {0};
  cases_status st = parse_file(path, parse_device_file, &d, msg, msg_size);
  if (st == CASES_OK) st = set_path(&set->devices_path, path, msg, msg_size);
  if (st != CASES_OK) {
    free(d.impactor.shape);
    free_devices(d.items, d.count);
    return st;
  }
  free(set->impactor.shape);
  free_devices(set->devices, set->device_count);
  set->impactor = d.impactor;
  set->devices = d.items;
  set->device_count = d.count;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* robots.yaml                                                                                       */

static const key_spec ROBOT_FILE_KEYS[] = {{"robots", 1}, {NULL, 0}};
static const key_spec ROBOT_KEYS[] = {{"name", 1},
                                      {"aliases", 0},
                                      {"maker", 1},
                                      {"rated_payload_kg", 1},
                                      {"force_threshold_N", 1},
                                      {"speed_min_mm_s", 1},
                                      {"speed_max_mm_s", 1},
                                      {"joint_configuration_deg", 1},
                                      {"moving_mass_kg", 1},
                                      {"moving_mass_basis", 1},
                                      {"payloads", 1},
                                      {"kinematics", 0},
                                      {NULL, 0}};
static const key_spec PAYLOAD_KEYS[] = {{"mass_kg", 1},      {"percent_of_rated_payload", 1},
                                        {"link_mass_kg", 1}, {"drive_mass_kg", 1},
                                        {"joint_stiffness_N_per_mm", 1}, {"basis", 1},
                                        {NULL, 0}};
static const key_spec KINEMATICS_KEYS[] = {{"model", 1},
                                           {"source", 1},
                                           {"dh_d_m", 0},
                                           {"dh_a_m", 0},
                                           {"dh_alpha_deg", 0},
                                           {"dh_theta_offset_deg", 0},
                                           {"urdf_joint_xyz_m", 0},
                                           {"urdf_joint_rpy_rad", 0},
                                           {"link_masses_kg", 1},
                                           {"centres_of_mass_m", 0},
                                           {"inertias_kg_m2", 0},
                                           {"mass_properties_source", 0},
                                           {"rotor_inertias_kg_m2", 0},
                                           {"rotor_inertia_basis", 0},
                                           {"tool_offset_m", 0},
                                           {"tool_offset_basis", 0},
                                           {NULL, 0}};

typedef struct {
  cases_robot *items;
  size_t count;
} robot_data;

/* Checks what relates a payload to its robot: m_L holds the payload, the percentage matches the mass. */
static cases_status check_payload(doc_ctx *c, const yaml_node_t *n, const cases_robot *r, const cases_payload *p) {
  if (p->link_mass <= p->mass)
    return fail_node(c, find_value(c, n, "link_mass_kg"),
                     "'link_mass_kg' (m_L, %g kg) includes the payload and must exceed mass_kg (%g kg)",
                     p->link_mass, p->mass);
  double percent = 100.0 * p->mass / r->rated_payload;
  if (fabs(percent - p->percent_of_rated) > PERCENT_TOLERANCE)
    return fail_node(c, find_value(c, n, "percent_of_rated_payload"),
                     "'percent_of_rated_payload' is %g %% but %g kg of the rated %g kg is %.1f %%",
                     p->percent_of_rated, p->mass, r->rated_payload, percent);
  return CASES_OK;
}

/* Reads payloads[i] of robot r (after its rated payload) and rejects a repeated mass. */
static cases_status parse_payload(doc_ctx *c, const yaml_node_t *n, cases_robot *r, size_t i) {
  cases_payload *p = &r->payloads[i];
  TRY(check_mapping(c, n, "a payload", PAYLOAD_KEYS));
  p->loc = loc_of(n);
  TRY(get_number(c, n, "mass_kg", &NON_NEGATIVE, &p->mass));
  TRY(get_number(c, n, "percent_of_rated_payload", &NON_NEGATIVE, &p->percent_of_rated));
  TRY(get_number(c, n, "link_mass_kg", &POSITIVE, &p->link_mass));
  TRY(get_number(c, n, "drive_mass_kg", &NON_NEGATIVE, &p->drive_mass));
  TRY(get_number(c, n, "joint_stiffness_N_per_mm", &POSITIVE, &p->joint_stiffness));
  TRY(get_text(c, n, "basis", &p->basis));
  p->joint_stiffness *= N_PER_MM;
  TRY(check_payload(c, n, r, p));
  for (size_t j = 0; j < i; j++)
    if (fabs(r->payloads[j].mass - p->mass) < PAYLOAD_MATCH_KG)
      return fail_node(c, find_value(c, n, "mass_kg"), "duplicate payload %g kg (first at line %d)", p->mass,
                       r->payloads[j].loc.line);
  return CASES_OK;
}

/* Reads a robot's non-empty payload list. */
static cases_status parse_payloads(doc_ctx *c, const yaml_node_t *seq, cases_robot *r) {
  void *mem;
  TRY(need_list(c, seq, "payloads"));
  TRY(need_items(c, seq, "payloads"));
  TRY(alloc_items(c, list_length(seq), sizeof *r->payloads, &mem));
  r->payloads = mem;
  r->payload_count = list_length(seq);
  for (size_t i = 0; i < r->payload_count; i++) TRY(parse_payload(c, list_item(c, seq, i), r, i));
  return CASES_OK;
}

/* Number of the NULL-terminated `keys` that mapping n holds. */
static int count_keys(doc_ctx *c, const yaml_node_t *n, const char *const *keys) {
  int given = 0;
  for (; *keys; keys++) given += find_value(c, n, *keys) != NULL;
  return given;
}

/* Reads list `key` of `rows` lists of `cols` numbers in `r`, each times `scale`, into out[rows * cols]. */
static cases_status get_number_rows(doc_ctx *c, const yaml_node_t *map, const char *key, const range *r,
                                    double scale, size_t rows, size_t cols, double *out) {
  char buf[80];
  const yaml_node_t *seq = find_value(c, map, key);
  if (!seq) return CASES_OK;
  TRY(need_list(c, seq, key));
  if (list_length(seq) != rows)
    return fail_node(c, seq, "expected %zu rows for '%s' (one per joint), got %zu", rows, key, list_length(seq));
  for (size_t i = 0; i < rows; i++) {
    const yaml_node_t *row = list_item(c, seq, i);
    if (row->type != YAML_SEQUENCE_NODE)
      return fail_node(c, row, "expected a list of %zu numbers for joint %zu of '%s', not %s", cols, i + 1, key,
                       node_shape(row, buf, sizeof buf));
    if (list_length(row) != cols)
      return fail_node(c, row, "expected %zu values for joint %zu of '%s', got %zu", cols, i + 1, key,
                       list_length(row));
    for (size_t j = 0; j < cols; j++) {
      TRY(node_number(c, list_item(c, row, j), key, r, &out[i * cols + j]));
      out[i * cols + j] *= scale;
    }
  }
  return CASES_OK;
}

/* Reads the joint description: DH parameters (all three arrays, optional theta offsets) or URDF joint
 * origins (both arrays), not both. */
static cases_status parse_joint_frames(doc_ctx *c, const yaml_node_t *n, cases_kinematics *k) {
  static const char *const dh_keys[] = {"dh_d_m", "dh_a_m", "dh_alpha_deg", NULL};
  static const char *const urdf_keys[] = {"urdf_joint_xyz_m", "urdf_joint_rpy_rad", NULL};
  int dh = count_keys(c, n, dh_keys), urdf = count_keys(c, n, urdf_keys);
  if (dh != 0 && dh != 3) return fail_node(c, n, "give dh_d_m, dh_a_m and dh_alpha_deg together, or none of them");
  if (urdf == 1) return fail_node(c, n, "give urdf_joint_xyz_m and urdf_joint_rpy_rad together, or neither");
  if (dh && urdf)
    return fail_node(c, find_value(c, n, "urdf_joint_xyz_m"),
                     "give the joints either as DH parameters (dh_*) or as URDF origins (urdf_*), not both");
  const yaml_node_t *offset = find_value(c, n, "dh_theta_offset_deg");
  if (offset && !dh)
    return fail_node(c, offset, "'dh_theta_offset_deg' needs the DH parameters dh_d_m, dh_a_m, dh_alpha_deg");
  k->has_dh = dh == 3;
  k->has_urdf = urdf == 2;
  TRY(get_number_array(c, n, "dh_d_m", &ANY_FINITE, 1.0, k->dh_d, CASES_JOINTS));
  TRY(get_number_array(c, n, "dh_a_m", &ANY_FINITE, 1.0, k->dh_a, CASES_JOINTS));
  TRY(get_number_array(c, n, "dh_alpha_deg", &ANGLE_DEG, DEG, k->dh_alpha, CASES_JOINTS));
  TRY(get_number_array(c, n, "dh_theta_offset_deg", &ANGLE_DEG, DEG, k->dh_theta_offset, CASES_JOINTS));
  TRY(get_number_rows(c, n, "urdf_joint_xyz_m", &ANY_FINITE, 1.0, CASES_JOINTS, 3, &k->urdf_xyz[0][0]));
  return get_number_rows(c, n, "urdf_joint_rpy_rad", &ANGLE_RAD, 1.0, CASES_JOINTS, 3, &k->urdf_rpy[0][0]);
}

/* Reads centres of mass and inertia tensors (with their source), which need a joint description to give
 * them a frame, and rejects a tensor no rigid body has. */
static cases_status parse_mass_properties(doc_ctx *c, const yaml_node_t *n, cases_kinematics *k) {
  static const char *const keys[] = {"centres_of_mass_m", "inertias_kg_m2", "mass_properties_source", NULL};
  int given = count_keys(c, n, keys);
  if (given == 0) return CASES_OK;
  if (given != 3)
    return fail_node(c, n, "give centres_of_mass_m, inertias_kg_m2 and mass_properties_source together, or none");
  if (!k->has_dh && !k->has_urdf)
    return fail_node(c, find_value(c, n, "centres_of_mass_m"),
                     "centres of mass and inertias need the joints they are given in (dh_* or urdf_* keys)");
  k->has_mass_properties = 1;
  TRY(get_number_rows(c, n, "centres_of_mass_m", &ANY_FINITE, 1.0, CASES_JOINTS, 3, &k->centres_of_mass[0][0]));
  TRY(get_number_rows(c, n, "inertias_kg_m2", &ANY_FINITE, 1.0, CASES_JOINTS, 6, &k->inertias[0][0]));
  const yaml_node_t *rows = find_value(c, n, "inertias_kg_m2");
  for (size_t i = 0; i < CASES_JOINTS; i++)
    if (!phys_inertia_is_physical(k->inertias[i]))
      return fail_node(c, list_item(c, rows, i),
                       "inertia of link %zu is no rigid body's: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] must be positive "
                       "semi-definite with principal moments obeying the triangle inequality", i + 1);
  return get_text(c, n, "mass_properties_source", &k->mass_properties_source);
}

/* Reads `values_key` with its required text `basis_key`: both or neither. Returns 1 in *given when there. */
static cases_status check_pair(doc_ctx *c, const yaml_node_t *n, const char *values_key, const char *basis_key,
                               int *given) {
  const yaml_node_t *values = find_value(c, n, values_key), *basis = find_value(c, n, basis_key);
  *given = values != NULL;
  if (values && !basis)
    return fail_node(c, values, "'%s' needs '%s' saying where the values come from", values_key, basis_key);
  if (basis && !values) return fail_node(c, basis, "'%s' goes with '%s'", basis_key, values_key);
  return CASES_OK;
}

/* Reads the public kinematic data: joints, link masses, and optionally the mass properties, the reflected
 * rotor inertias and the default contact point, each with where it comes from. */
static cases_status parse_kinematics(doc_ctx *c, const yaml_node_t *n, cases_kinematics *k) {
  TRY(check_mapping(c, n, "the kinematics", KINEMATICS_KEYS));
  TRY(get_text(c, n, "model", &k->model));
  TRY(get_text(c, n, "source", &k->source));
  TRY(parse_joint_frames(c, n, k));
  TRY(get_number_array(c, n, "link_masses_kg", &POSITIVE, 1.0, k->link_masses, CASES_JOINTS));
  TRY(parse_mass_properties(c, n, k));
  TRY(check_pair(c, n, "rotor_inertias_kg_m2", "rotor_inertia_basis", &k->has_rotor_inertias));
  TRY(get_number_array(c, n, "rotor_inertias_kg_m2", &NON_NEGATIVE, 1.0, k->rotor_inertias, CASES_JOINTS));
  TRY(get_text(c, n, "rotor_inertia_basis", &k->rotor_inertia_basis));
  TRY(check_pair(c, n, "tool_offset_m", "tool_offset_basis", &k->has_tool_offset));
  TRY(get_number_array(c, n, "tool_offset_m", &ANY_FINITE, 1.0, k->tool_offset, 3));
  return get_text(c, n, "tool_offset_basis", &k->tool_offset_basis);
}

static int robot_has_name(const cases_robot *r, const char *name) {
  if (r->name && strcasecmp(r->name, name) == 0) return 1;
  for (size_t i = 0; r->aliases && i < r->alias_count; i++)
    if (strcasecmp(r->aliases[i], name) == 0) return 1;
  return 0;
}

/* Rejects a robot name or alias that an earlier robot already answers to. */
static cases_status check_robot_unique(doc_ctx *c, const yaml_node_t *n, const robot_data *d, size_t i) {
  const cases_robot *r = &d->items[i];
  for (size_t j = 0; j < i; j++) {
    if (robot_has_name(&d->items[j], r->name))
      return fail_node(c, find_value(c, n, "name"), "robot name '%s' is already used (line %d)", r->name,
                       d->items[j].loc.line);
    for (size_t a = 0; a < r->alias_count; a++)
      if (robot_has_name(&d->items[j], r->aliases[a]))
        return fail_node(c, find_value(c, n, "aliases"), "alias '%s' is already used (line %d)", r->aliases[a],
                         d->items[j].loc.line);
  }
  return CASES_OK;
}

/* Reads rated payload, force threshold and speed range (mm/s -> m/s). */
static cases_status parse_robot_limits(doc_ctx *c, const yaml_node_t *n, cases_robot *r) {
  TRY(get_number(c, n, "rated_payload_kg", &POSITIVE, &r->rated_payload));
  TRY(get_number(c, n, "force_threshold_N", &POSITIVE, &r->force_threshold));
  TRY(get_number(c, n, "speed_min_mm_s", &POSITIVE, &r->speed_min));
  TRY(get_number(c, n, "speed_max_mm_s", &POSITIVE, &r->speed_max));
  if (r->speed_max < r->speed_min)
    return fail_node(c, find_value(c, n, "speed_max_mm_s"), "'speed_max_mm_s' (%g) must be >= speed_min_mm_s (%g)",
                     r->speed_max, r->speed_min);
  r->speed_min *= MM;
  r->speed_max *= MM;
  return CASES_OK;
}

/* Reads items[i], a robot, and rejects a name or alias an earlier robot has. */
static cases_status parse_robot(doc_ctx *c, const yaml_node_t *n, robot_data *d, size_t i) {
  cases_robot *r = &d->items[i];
  TRY(check_mapping(c, n, "a robot", ROBOT_KEYS));
  r->loc = loc_of(n);
  TRY(get_text(c, n, "name", &r->name));
  TRY(get_text_list(c, n, "aliases", &r->aliases, &r->alias_count));
  TRY(get_text(c, n, "maker", &r->maker));
  TRY(parse_robot_limits(c, n, r));
  TRY(get_number_array(c, n, "joint_configuration_deg", &ANGLE_DEG, DEG, r->joint_configuration, CASES_JOINTS));
  TRY(get_number(c, n, "moving_mass_kg", &POSITIVE, &r->moving_mass));
  TRY(get_text(c, n, "moving_mass_basis", &r->moving_mass_basis));
  TRY(parse_payloads(c, find_value(c, n, "payloads"), r));
  const yaml_node_t *kin = find_value(c, n, "kinematics");
  r->has_kinematics = kin != NULL;
  if (kin) TRY(parse_kinematics(c, kin, &r->kinematics));
  return check_robot_unique(c, n, d, i);
}

/* Reads robots.yaml. */
static cases_status parse_robot_file(doc_ctx *c, void *data) {
  robot_data *d = data;
  yaml_node_t *root = doc_root(c), *seq;
  void *mem;
  TRY(check_mapping(c, root, "the robots file", ROBOT_FILE_KEYS));
  seq = find_value(c, root, "robots");
  TRY(need_list(c, seq, "robots"));
  TRY(alloc_items(c, list_length(seq), sizeof *d->items, &mem));
  d->items = mem;
  d->count = list_length(seq);
  for (size_t i = 0; i < d->count; i++) TRY(parse_robot(c, list_item(c, seq, i), d, i));
  return CASES_OK;
}

cases_status cases_load_robots(const char *path, cases_set *set, char *msg, size_t msg_size) {
  robot_data d = {0};
  cases_status st = parse_file(path, parse_robot_file, &d, msg, msg_size);
  if (st == CASES_OK) st = set_path(&set->robots_path, path, msg, msg_size);
  if (st != CASES_OK) {
    free_robots(d.items, d.count);
    return st;
  }
  free_robots(set->robots, set->robot_count);
  set->robots = d.items;
  set->robot_count = d.count;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Look-ups                                                                                          */

const cases_body_area *cases_find_body_area(const cases_set *set, int id) {
  for (size_t i = 0; i < set->body_area_count; i++)
    if (set->body_areas[i].id == id) return &set->body_areas[i];
  return NULL;
}

const cases_body_area *cases_find_body_area_by_name(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->body_area_count; i++)
    if (strcasecmp(set->body_areas[i].name, name) == 0) return &set->body_areas[i];
  return NULL;
}

const cases_region *cases_find_region(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->region_count; i++)
    if (strcasecmp(set->regions[i].name, name) == 0) return &set->regions[i];
  return NULL;
}

const cases_material *cases_find_material(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->material_count; i++)
    if (strcasecmp(set->materials[i].name, name) == 0) return &set->materials[i];
  return NULL;
}

const cases_device *cases_find_device(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->device_count; i++)
    if (strcasecmp(set->devices[i].name, name) == 0) return &set->devices[i];
  return NULL;
}

const cases_robot *cases_find_robot(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->robot_count; i++)
    if (robot_has_name(&set->robots[i], name)) return &set->robots[i];
  return NULL;
}

/* The DH form of a robot's joints (all revolute), its mass properties and rotor inertias. */
static void dh_joints(const cases_kinematics *k, phys_dh_joint dh[CASES_JOINTS]) {
  for (int i = 0; i < CASES_JOINTS; i++) {
    dh[i] = (phys_dh_joint){.kind = PHYS_JOINT_REVOLUTE, .d = k->dh_d[i], .a = k->dh_a[i], .alpha = k->dh_alpha[i],
                            .theta = k->dh_theta_offset[i], .mass = k->link_masses[i],
                            .rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0};
    memcpy(dh[i].com, k->centres_of_mass[i], sizeof dh[i].com);
    memcpy(dh[i].inertia, k->inertias[i], sizeof dh[i].inertia);
  }
}

/* The arm of URDF joint origins (all revolute about their z axes), flange at the last link's frame. */
static void urdf_arm(const cases_kinematics *k, phys_arm *arm) {
  memset(arm, 0, sizeof *arm);
  arm->joint_count = CASES_JOINTS;
  phys_frame_identity(&arm->flange);
  for (int i = 0; i < CASES_JOINTS; i++) {
    phys_arm_joint *j = &arm->joints[i];
    j->kind = PHYS_JOINT_REVOLUTE;
    phys_frame_from_xyz_rpy(k->urdf_xyz[i], k->urdf_rpy[i], &j->joint);
    j->mass = k->link_masses[i];
    memcpy(j->com, k->centres_of_mass[i], sizeof j->com);
    memcpy(j->inertia, k->inertias[i], sizeof j->inertia);
    j->rotor_inertia = k->has_rotor_inertias ? k->rotor_inertias[i] : 0.0;
  }
}

cases_status cases_robot_arm(const cases_robot *robot, phys_arm *arm, char *msg, size_t msg_size) {
  const cases_kinematics *k = &robot->kinematics;
  if (!robot->has_kinematics)
    return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s has no kinematics in the robots file", robot->name);
  if (!k->has_dh && !k->has_urdf)
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                      "robot %s has no joint geometry (neither DH parameters nor URDF joint origins) in the "
                      "robots file, only link masses", robot->name);
  if (!k->has_mass_properties)
    return err_set(msg, msg_size, CASES_ERR_INVALID,
                      "robot %s has no centres of mass and inertias in the robots file", robot->name);
  if (k->has_dh) {
    phys_dh_joint dh[CASES_JOINTS];
    dh_joints(k, dh);
    if (phys_arm_from_dh(dh, CASES_JOINTS, arm, msg, msg_size) != PHYS_OK) return CASES_ERR_INVALID;
  } else {
    urdf_arm(k, arm);
  }
  char why[256];
  if (phys_arm_check(arm, why, sizeof why) != PHYS_OK)
    return err_set(msg, msg_size, CASES_ERR_INVALID, "robot %s: %s", robot->name, why);
  return CASES_OK;
}

const cases_payload *cases_find_payload(const cases_robot *robot, double mass) {
  for (size_t i = 0; i < robot->payload_count; i++)
    if (fabs(robot->payloads[i].mass - mass) < PAYLOAD_MATCH_KG) return &robot->payloads[i];
  return NULL;
}

const cases_study *cases_find_study(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->study_count; i++)
    if (strcasecmp(set->studies[i].name, name) == 0) return &set->studies[i];
  return NULL;
}

double cases_transient_force_limit(const cases_body_area *area) {
  return area->transient_factor * area->force_limit;
}

/* ------------------------------------------------------------------------------------------------ */
/* Linking across files                                                                              */

cases_status cases_link(cases_set *set, char *msg, size_t msg_size) {
  char hint[96];
  for (size_t i = 0; i < set->body_area_count; i++) {
    cases_body_area *a = &set->body_areas[i];
    a->pfmd_material = cases_find_material(set, a->pfmd_pad);
    if (a->pfmd_material) continue;
    suggester s;
    suggest_init(&s, a->pfmd_pad);
    for (size_t j = 0; j < set->material_count; j++) suggest_try(&s, set->materials[j].name);
    return fail_loc(msg, msg_size, set->body_areas_path, a->pad_loc, "unknown pad material '%s'%s", a->pfmd_pad,
                    s.best ? suggestion(&s, hint, sizeof hint) : " (not in the materials file)");
  }
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Studies                                                                                           */

static const key_spec STUDY_KEYS[] = {{"name", 1},      {"description", 0}, {"options", 0}, {"campaigns", 1},
                                      {"published", 0}, {"companions", 0},  {NULL, 0}};
static const key_spec PUBLISHED_KEYS[] = {{"source", 1}, {"tolerances", 0}, {"speeds", 0}, {"accuracy", 0}, {NULL, 0}};
static const key_spec TOLERANCE_KEYS[] = {{"speed_percent", 0},   {"gain_points", 0}, {"share_points", 0},
                                          {"mean_rel_points", 0}, {"mean_abs_N", 0},  {NULL, 0}};
static const key_spec PUBLISHED_SPEED_KEYS[] = {{"method", 1},       {"free_mass_kg", 0},
                                                {"speed_mm_s", 0},   {"gain_percent", 0},
                                                {"faster_than_free_mass_kg", 0}, {"note", 0},
                                                {NULL, 0}};
static const key_spec PUBLISHED_ACCURACY_KEYS[] = {{"method", 1},        {"mean_dx_rel_percent", 0},
                                                   {"mean_dx_abs_N", 0}, {"share_conservative_percent", 0},
                                                   {"note", 0},          {NULL, 0}};
/* The methods of a permissible speed, by their names in the results store (explorer/store/store.h). */
static const char *const SPEED_METHODS[] = {"fixed", "free", "converted", "converted_triangle", "iso_annex_a", NULL};
static const char *const CONVERSION_METHODS[] = {"converted", "converted_triangle", NULL};
static const key_spec OPTION_KEYS[] = {{"dt_s", 0},   {"drive", 0},  {"onset_fraction", 0},
                                        {"trace", 0},  {"output", 0}, {NULL, 0}};
static const key_spec CAMPAIGN_KEYS[] = {{"robot", 1},  {"payloads_kg", 1}, {"devices", 1},
                                         {"body_areas", 1}, {"speeds", 1},  {"fixed", 0},
                                         {"free", 0},   {"free_masses_kg", 0}, {"masses", 0},
                                         {NULL, 0}};
static const key_spec SPEED_KEYS[] = {{"from_mm_s", 1}, {"to_mm_s", 1}, {"step_mm_s", 1}, {NULL, 0}};
/* In the order of phys_drive_mode. */
static const char *const DRIVE_MODES[] = {"passive", "stop", NULL};
static const char *const TRACE_KINDS[] = {"simulation", "device", NULL};
/* Where a campaign's m_L and m_D come from: the payload table of robots.yaml, or the robot's kinematics. */
static const char *const MASS_SOURCES[] = {"table", "kinematics", NULL};

/* A study being read, the set it refers to, and whether it is read as another study's companion. */
typedef struct {
  cases_study *study;
  const cases_set *set;
  int as_companion; /* 1: it may have no companions (checked before they are read: no recursion) */
} study_data;

static cases_status load_study(const char *path, const cases_set *set, int as_companion, cases_study *study,
                               char *msg, size_t msg_size);

/* Reads a study's options over the defaults already in *o. */
static cases_status parse_options(doc_ctx *c, const yaml_node_t *n, cases_study_options *o) {
  static const range ONSET = {0.0, 0.5, 0};
  int automatic = 0, drive = 0;
  TRY(check_mapping(c, n, "the options", OPTION_KEYS));
  const yaml_node_t *dt = find_value(c, n, "dt_s");
  if (dt) TRY(node_number_or_word(c, dt, "dt_s", "auto", &POSITIVE, &o->dt, &automatic));
  if (automatic) o->dt = 0.0;
  TRY(get_choice(c, n, "drive", DRIVE_MODES, &drive));
  if (find_value(c, n, "drive")) o->drive = (phys_drive_mode)drive;
  TRY(get_number(c, n, "onset_fraction", &ONSET, &o->onset_fraction));
  int trace = 0;
  TRY(get_choice(c, n, "trace", TRACE_KINDS, &trace));
  if (find_value(c, n, "trace")) o->device_trace = trace == 1;
  return get_text(c, n, "output", &o->output);
}

/* Fills the defaults of options a study leaves out (from phys_options_default, "output/<name>"). */
static cases_status default_options(doc_ctx *c, cases_study *s) {
  phys_options physics;
  phys_options_default(&physics);
  s->options = (cases_study_options){.dt = physics.dt, .drive = PHYS_DRIVE_PASSIVE,
                                     .onset_fraction = physics.onset_fraction, .output = NULL};
  size_t size = strlen("output/") + strlen(s->name) + 1;
  s->options.output = malloc(size);
  if (!s->options.output) return out_of_memory(c);
  snprintf(s->options.output, size, "output/%s", s->name);
  return CASES_OK;
}

/* Resolves a campaign's robot name (or alias) in the set, suggesting the nearest on a miss. */
static cases_status resolve_robot(doc_ctx *c, const yaml_node_t *n, const cases_set *set, const cases_robot **out) {
  char *name = NULL, hint[96];
  TRY(node_text(c, n, "robot", &name));
  *out = cases_find_robot(set, name);
  cases_status st = CASES_OK;
  if (!*out) {
    suggester s;
    suggest_init(&s, name);
    for (size_t i = 0; i < set->robot_count; i++) suggest_try(&s, set->robots[i].name);
    st = fail_node(c, n, "unknown robot '%s'%s", name, suggestion(&s, hint, sizeof hint));
  }
  free(name);
  return st;
}

/* "3.6, 6.9, 10.2": a robot's payload masses, for messages. */
static const char *payload_list(const cases_robot *r, char *buf, size_t size) {
  buf[0] = '\0';
  for (size_t i = 0; i < r->payload_count; i++) {
    size_t used = strlen(buf);
    snprintf(buf + used, size - used, "%s%g", i ? ", " : "", r->payloads[i].mass);
  }
  return buf;
}

/* Resolves payloads_kg against the campaign's robot (which must be resolved first). */
static cases_status resolve_payloads(doc_ctx *c, const yaml_node_t *seq, cases_campaign *cp) {
  char buf[160];
  void *mem;
  TRY(need_list(c, seq, "payloads_kg"));
  TRY(need_items(c, seq, "payloads_kg"));
  TRY(alloc_items(c, list_length(seq), sizeof *cp->payloads, &mem));
  cp->payloads = mem;
  cp->payload_count = list_length(seq);
  for (size_t i = 0; i < cp->payload_count; i++) {
    const yaml_node_t *n = list_item(c, seq, i);
    double mass = 0;
    TRY(node_number(c, n, "payloads_kg", &NON_NEGATIVE, &mass));
    cp->payloads[i] = cases_find_payload(cp->robot, mass);
    if (!cp->payloads[i])
      return fail_node(c, n, "robot %s has no payload %g kg (its payloads: %s kg)", cp->robot->name, mass,
                       payload_list(cp->robot, buf, sizeof buf));
    for (size_t j = 0; j < i; j++)
      if (cp->payloads[j] == cp->payloads[i]) return fail_node(c, n, "payload %g kg is listed twice", mass);
  }
  return CASES_OK;
}

/* Resolves one device name of a campaign. */
static cases_status resolve_device(doc_ctx *c, const yaml_node_t *n, const cases_set *set, const cases_device **out) {
  char *name = NULL, hint[96];
  TRY(node_text(c, n, "devices", &name));
  *out = cases_find_device(set, name);
  cases_status st = CASES_OK;
  if (!*out) {
    suggester s;
    suggest_init(&s, name);
    for (size_t i = 0; i < set->device_count; i++) suggest_try(&s, set->devices[i].name);
    st = fail_node(c, n, "unknown device '%s'%s", name, suggestion(&s, hint, sizeof hint));
  }
  free(name);
  return st;
}

/* Resolves a campaign's device names; each at most once. */
static cases_status resolve_devices(doc_ctx *c, const yaml_node_t *seq, const cases_set *set, cases_campaign *cp) {
  void *mem;
  TRY(need_list(c, seq, "devices"));
  TRY(need_items(c, seq, "devices"));
  TRY(alloc_items(c, list_length(seq), sizeof *cp->devices, &mem));
  cp->devices = mem;
  cp->device_count = list_length(seq);
  for (size_t i = 0; i < cp->device_count; i++) {
    const yaml_node_t *n = list_item(c, seq, i);
    TRY(resolve_device(c, n, set, &cp->devices[i]));
    for (size_t j = 0; j < i; j++)
      if (cp->devices[j] == cp->devices[i])
        return fail_node(c, n, "device %s is listed twice", cp->devices[i]->name);
  }
  return CASES_OK;
}

/* Resolves a campaign's body area IDs; each at most once. */
static cases_status resolve_body_areas(doc_ctx *c, const yaml_node_t *seq, const cases_set *set,
                                       cases_campaign *cp) {
  void *mem;
  TRY(need_list(c, seq, "body_areas"));
  TRY(need_items(c, seq, "body_areas"));
  TRY(alloc_items(c, list_length(seq), sizeof *cp->body_areas, &mem));
  cp->body_areas = mem;
  cp->body_area_count = list_length(seq);
  for (size_t i = 0; i < cp->body_area_count; i++) {
    const yaml_node_t *n = list_item(c, seq, i);
    int id = 0;
    TRY(node_int(c, n, "body_areas", 1, 29, &id));
    cp->body_areas[i] = cases_find_body_area(set, id);
    if (!cp->body_areas[i]) return fail_node(c, n, "body area %d is not in the body areas file", id);
    for (size_t j = 0; j < i; j++)
      if (cp->body_areas[j] == cp->body_areas[i]) return fail_node(c, n, "body area %d is listed twice", id);
  }
  return CASES_OK;
}

/* Most speeds of one campaign: far more than any test plan, few enough to count and allocate. */
#define MAX_CAMPAIGN_SPEEDS 1000000

/* Reads a campaign's speed range (mm/s -> m/s). */
static cases_status parse_speeds(doc_ctx *c, const yaml_node_t *n, cases_campaign *cp) {
  static const range SPEED_MM_S = {0.0, 1e5, 1}; /* below the physics' 100 m/s */
  TRY(check_mapping(c, n, "the speeds", SPEED_KEYS));
  TRY(get_number(c, n, "from_mm_s", &SPEED_MM_S, &cp->speed_from));
  TRY(get_number(c, n, "to_mm_s", &SPEED_MM_S, &cp->speed_to));
  TRY(get_number(c, n, "step_mm_s", &POSITIVE, &cp->speed_step));
  if (cp->speed_to < cp->speed_from)
    return fail_node(c, find_value(c, n, "to_mm_s"), "'to_mm_s' (%g) must be >= from_mm_s (%g)", cp->speed_to,
                     cp->speed_from);
  double count = (cp->speed_to - cp->speed_from) / cp->speed_step + 1;
  if (!(count <= MAX_CAMPAIGN_SPEEDS))
    return fail_node(c, find_value(c, n, "step_mm_s"),
                     "'step_mm_s' (%g) gives %.3g speeds from %g to %g mm/s; at most %d per campaign",
                     cp->speed_step, count, cp->speed_from, cp->speed_to, MAX_CAMPAIGN_SPEEDS);
  cp->speed_from *= MM;
  cp->speed_to *= MM;
  cp->speed_step *= MM;
  return CASES_OK;
}

/* Reads the campaign's free-carrier options: fixed, free, and an optional list of free masses. */
static cases_status parse_runs(doc_ctx *c, const yaml_node_t *n, cases_campaign *cp) {
  cp->run_fixed = 1;
  cp->run_free = 1;
  TRY(get_bool(c, n, "fixed", &cp->run_fixed));
  TRY(get_bool(c, n, "free", &cp->run_free));
  if (!cp->run_fixed && !cp->run_free) return fail_node(c, n, "the campaign runs nothing: fixed and free are false");
  const yaml_node_t *masses = find_value(c, n, "free_masses_kg");
  if (!masses) return CASES_OK;
  TRY(get_number_list(c, n, "free_masses_kg", &POSITIVE, &cp->free_masses, &cp->free_mass_count));
  TRY(need_items(c, masses, "free_masses_kg"));
  for (size_t d = 0; d < cp->device_count; d++)
    for (size_t i = 0; i < cp->free_mass_count; i++)
      if (cp->free_masses[i] <= cp->devices[d]->bumper_mass)
        return fail_node(c, list_item(c, masses, i), "free mass %g kg must exceed %s's bumper mass %g kg",
                         cp->free_masses[i], cp->devices[d]->name, cp->devices[d]->bumper_mass);
  return CASES_OK;
}

/* Reads one campaign, resolving everything it names in the set. */
static cases_status parse_campaign(doc_ctx *c, const yaml_node_t *n, const cases_set *set, cases_campaign *cp) {
  TRY(check_mapping(c, n, "a campaign", CAMPAIGN_KEYS));
  cp->loc = loc_of(n);
  TRY(resolve_robot(c, find_value(c, n, "robot"), set, &cp->robot));
  TRY(resolve_payloads(c, find_value(c, n, "payloads_kg"), cp));
  TRY(resolve_devices(c, find_value(c, n, "devices"), set, cp));
  TRY(resolve_body_areas(c, find_value(c, n, "body_areas"), set, cp));
  TRY(parse_speeds(c, find_value(c, n, "speeds"), cp));
  TRY(get_choice(c, n, "masses", MASS_SOURCES, &cp->kinematic_masses));
  if (cp->kinematic_masses) {
    phys_arm arm;
    char why[256];
    if (cases_robot_arm(cp->robot, &arm, why, sizeof why) != CASES_OK)
      return fail_node(c, find_value(c, n, "masses"), "masses: kinematics needs %s", why);
  }
  return parse_runs(c, n, cp);
}

/* ---- published: what a study reproduces ---- */

static const double *campaign_free_masses(const cases_campaign *cp, const cases_device *device, size_t *count);

/* Number of set-ups (robot, payload, device, body area) a study runs. */
static size_t setup_count(const cases_study *s) {
  size_t n = 0;
  for (size_t k = 0; k < s->campaign_count; k++)
    n += s->campaigns[k].payload_count * s->campaigns[k].device_count * s->campaigns[k].body_area_count;
  return n;
}

/* 1 when the study's campaigns run the free PFMD with `mass` [kg]. */
static int study_runs_free_mass(const cases_study *s, double mass) {
  for (size_t k = 0; k < s->campaign_count; k++)
    for (size_t d = 0; d < s->campaigns[k].device_count; d++) {
      size_t count = 0;
      const double *m = campaign_free_masses(&s->campaigns[k], s->campaigns[k].devices[d], &count);
      for (size_t i = 0; i < count; i++)
        if (fabs(m[i] - mass) < 1e-9) return 1;
    }
  return 0;
}

/* Reads the tolerances (percent and points -> fractions); absent ones stay NAN, not judged. */
static cases_status parse_tolerances(doc_ctx *c, const yaml_node_t *n, cases_published *pub) {
  TRY(check_mapping(c, n, "the tolerances", TOLERANCE_KEYS));
  TRY(get_number(c, n, "speed_percent", &NON_NEGATIVE, &pub->tol_speed));
  TRY(get_number(c, n, "gain_points", &NON_NEGATIVE, &pub->tol_gain));
  TRY(get_number(c, n, "share_points", &NON_NEGATIVE, &pub->tol_share));
  TRY(get_number(c, n, "mean_rel_points", &NON_NEGATIVE, &pub->tol_mean_rel));
  TRY(get_number(c, n, "mean_abs_N", &NON_NEGATIVE, &pub->tol_mean_abs));
  pub->tol_speed /= 100, pub->tol_gain /= 100, pub->tol_share /= 100, pub->tol_mean_rel /= 100;
  return CASES_OK;
}

/* Checks that a published speed names a free mass the study runs, and exactly one figure. */
static cases_status check_published_speed(doc_ctx *c, const yaml_node_t *n, const cases_study *s,
                                          const cases_published_speed *ps) {
  int fixed = strcmp(ps->method, "fixed") == 0;
  int kinds = !isnan(ps->speed) + !isnan(ps->gain) + (ps->faster_than > 0);
  if (kinds != 1) return fail_node(c, n, "give exactly one of speed_mm_s, gain_percent, faster_than_free_mass_kg");
  if (fixed && ps->free_mass > 0) return fail_node(c, n, "the fixed PFMD has no free mass; drop 'free_mass_kg'");
  if (fixed && isnan(ps->speed)) return fail_node(c, n, "the fixed PFMD's figure is a speed_mm_s");
  if (!fixed && !(ps->free_mass > 0)) return fail_node(c, n, "'free_mass_kg' is needed for method %s", ps->method);
  const double mass[2] = {ps->free_mass, ps->faster_than};
  for (int i = 0; i < 2; i++)
    if (mass[i] > 0 && !study_runs_free_mass(s, mass[i]))
      return fail_node(c, n, "the study runs no free PFMD of %g kg (set free_masses_kg)", mass[i]);
  return CASES_OK;
}

/* Reads the required key `method`, one of `choices`, into a new string *out. */
static cases_status get_method(doc_ctx *c, const yaml_node_t *n, const char *const *choices, char **out) {
  int i = 0;
  TRY(get_choice(c, n, "method", choices, &i));
  *out = strdup(choices[i]);
  return *out ? CASES_OK : out_of_memory(c);
}

/* Reads one published speed. */
static cases_status parse_published_speed(doc_ctx *c, const yaml_node_t *n, const cases_study *s,
                                          cases_published_speed *ps) {
  TRY(check_mapping(c, n, "a published speed", PUBLISHED_SPEED_KEYS));
  ps->loc = loc_of(n);
  ps->speed = ps->gain = NAN;
  TRY(get_method(c, n, SPEED_METHODS, &ps->method));
  TRY(get_number(c, n, "free_mass_kg", &POSITIVE, &ps->free_mass));
  TRY(get_number(c, n, "speed_mm_s", &POSITIVE, &ps->speed));
  TRY(get_number(c, n, "gain_percent", &ANY_FINITE, &ps->gain));
  TRY(get_number(c, n, "faster_than_free_mass_kg", &POSITIVE, &ps->faster_than));
  TRY(get_text(c, n, "note", &ps->note));
  ps->speed *= MM;
  ps->gain /= 100;
  return check_published_speed(c, n, s, ps);
}

/* Reads one published accuracy (percent -> fractions); absent figures stay NAN. */
static cases_status parse_published_accuracy(doc_ctx *c, const yaml_node_t *n, cases_published_accuracy *pa) {
  static const range PERCENT = {0.0, 100.0, 0};
  TRY(check_mapping(c, n, "a published accuracy", PUBLISHED_ACCURACY_KEYS));
  pa->mean_dx_rel = pa->mean_dx_abs = pa->share_conservative = NAN;
  TRY(get_method(c, n, CONVERSION_METHODS, &pa->method));
  TRY(get_number(c, n, "mean_dx_rel_percent", &ANY_FINITE, &pa->mean_dx_rel));
  TRY(get_number(c, n, "mean_dx_abs_N", &ANY_FINITE, &pa->mean_dx_abs));
  TRY(get_number(c, n, "share_conservative_percent", &PERCENT, &pa->share_conservative));
  TRY(get_text(c, n, "note", &pa->note));
  pa->mean_dx_rel /= 100;
  pa->share_conservative /= 100;
  return CASES_OK;
}

/* Reads `published:`; its speeds need a study of one set-up, whose fixed PFMD gives the gains' base. */
static cases_status parse_published(doc_ctx *c, const yaml_node_t *n, cases_study *s) {
  cases_published *pub = &s->published;
  void *mem;
  pub->tol_speed = pub->tol_gain = pub->tol_share = pub->tol_mean_rel = pub->tol_mean_abs = NAN;
  TRY(check_mapping(c, n, "published", PUBLISHED_KEYS));
  TRY(get_text(c, n, "source", &pub->source));
  const yaml_node_t *tol = find_value(c, n, "tolerances"), *seq = find_value(c, n, "speeds");
  if (tol) TRY(parse_tolerances(c, tol, pub));
  if (seq) {
    TRY(need_list(c, seq, "speeds"));
    if (setup_count(s) != 1 || !s->campaigns[0].run_fixed)
      return fail_node(c, seq, "published speeds need a study of one set-up (one robot, payload, device, "
                       "body area) with the fixed PFMD; this one has %zu set-ups", setup_count(s));
    TRY(alloc_items(c, list_length(seq), sizeof *pub->speeds, &mem));
    pub->speeds = mem;
    pub->speed_count = list_length(seq);
    for (size_t i = 0; i < pub->speed_count; i++)
      TRY(parse_published_speed(c, list_item(c, seq, i), s, &pub->speeds[i]));
  }
  seq = find_value(c, n, "accuracy");
  if (!seq) return CASES_OK;
  TRY(need_list(c, seq, "accuracy"));
  TRY(alloc_items(c, list_length(seq), sizeof *pub->accuracy, &mem));
  pub->accuracy = mem;
  pub->accuracy_count = list_length(seq);
  for (size_t i = 0; i < pub->accuracy_count; i++)
    TRY(parse_published_accuracy(c, list_item(c, seq, i), &pub->accuracy[i]));
  return CASES_OK;
}

/* Loads companion file `name` (beside the study, else in cases/studies) into *out; it may have no companions. */
static cases_status load_companion(doc_ctx *c, const yaml_node_t *n, const char *name, study_data *d,
                                   cases_study *out) {
  const char *slash = strrchr(c->path, '/');
  int dir_len = name[0] == '/' || !slash ? 0 : (int)(slash - c->path + 1);
  size_t size = (size_t)dir_len + strlen(name) + strlen("/studies/") + (d->set->dir ? strlen(d->set->dir) : 0) + 1;
  char *path = malloc(size), why[640];
  if (!path) return out_of_memory(c);
  snprintf(path, size, "%.*s%s", dir_len, c->path, name);
  struct stat info;
  /* Not beside the study: one of cases/studies, as `sweep NAME` finds studies. */
  if (stat(path, &info) != 0 && d->set->dir && name[0] != '/') {
    snprintf(path, size, "%s/studies/%s", d->set->dir, name);
    if (stat(path, &info) != 0) {
      free(path);
      return fail_node(c, n, "companion '%s': no such file beside the study nor in %s/studies", name, d->set->dir);
    }
  }
  if (stat(path, &info) == 0 && !S_ISREG(info.st_mode)) { /* a device or FIFO could block the loader */
    free(path);
    return fail_node(c, n, "companion '%s' is not a regular file", name);
  }
  cases_status st = load_study(path, d->set, 1, out, why, sizeof why);
  free(path);
  if (st != CASES_OK) return fail_node(c, n, "companion '%s': %s", name, why);
  if (strcasecmp(out->name, d->study->name) == 0) return fail_node(c, n, "a study cannot be its own companion");
  return CASES_OK;
}

/* Reads `companions:`, a list of study files; their names must differ (they name the output folders). */
static cases_status parse_companions(doc_ctx *c, const yaml_node_t *seq, study_data *d) {
  cases_study *s = d->study;
  void *mem;
  if (d->as_companion) return fail_node(c, seq, "a companion study has no companions of its own; one level only");
  TRY(need_list(c, seq, "companions"));
  TRY(alloc_items(c, list_length(seq), sizeof *s->companions, &mem));
  s->companions = mem;
  s->companion_count = list_length(seq);
  for (size_t i = 0; i < s->companion_count; i++) {
    const yaml_node_t *n = list_item(c, seq, i);
    char *name = NULL;
    TRY(node_text(c, n, "companions", &name));
    cases_status st = load_companion(c, n, name, d, &s->companions[i]);
    free(name);
    TRY(st);
    for (size_t j = 0; j < i; j++)
      if (strcasecmp(s->companions[j].name, s->companions[i].name) == 0)
        return fail_node(c, n, "two companions are named '%s'", s->companions[i].name);
  }
  return CASES_OK;
}

/* Reads a study file: name, options over their defaults, campaigns. */
static cases_status parse_study_file(doc_ctx *c, void *data) {
  study_data *d = data;
  cases_study *s = d->study;
  yaml_node_t *root = doc_root(c), *seq;
  void *mem;
  TRY(check_mapping(c, root, "the study file", STUDY_KEYS));
  TRY(get_text(c, root, "name", &s->name));
  TRY(get_text(c, root, "description", &s->description));
  TRY(default_options(c, s));
  const yaml_node_t *options = find_value(c, root, "options");
  if (options) TRY(parse_options(c, options, &s->options));
  seq = find_value(c, root, "campaigns");
  TRY(need_list(c, seq, "campaigns"));
  TRY(need_items(c, seq, "campaigns"));
  TRY(alloc_items(c, list_length(seq), sizeof *s->campaigns, &mem));
  s->campaigns = mem;
  s->campaign_count = list_length(seq);
  for (size_t i = 0; i < s->campaign_count; i++) TRY(parse_campaign(c, list_item(c, seq, i), d->set, &s->campaigns[i]));
  const yaml_node_t *published = find_value(c, root, "published");
  if (published) TRY(parse_published(c, published, s));
  const yaml_node_t *companions = find_value(c, root, "companions");
  return companions ? parse_companions(c, companions, d) : CASES_OK;
}

static cases_status load_study(const char *path, const cases_set *set, int as_companion, cases_study *study,
                               char *msg, size_t msg_size) {
  memset(study, 0, sizeof *study);
  study_data d = {study, set, as_companion};
  cases_status st = parse_file(path, parse_study_file, &d, msg, msg_size);
  if (st == CASES_OK) st = set_path(&study->path, path, msg, msg_size);
  if (st != CASES_OK) cases_study_free(study);
  return st;
}

cases_status cases_load_study(const char *path, const cases_set *set, cases_study *study, char *msg,
                              size_t msg_size) {
  return load_study(path, set, 0, study, msg, msg_size);
}

size_t cases_campaign_speed_count(const cases_campaign *cp) {
  if (!(cp->speed_step > 0) || cp->speed_to < cp->speed_from) return 0;
  /* The tolerance keeps `to` when (to - from) / step is a whole number up to rounding. */
  return (size_t)floor((cp->speed_to - cp->speed_from) / cp->speed_step + 1e-9) + 1;
}

double cases_campaign_speed(const cases_campaign *cp, size_t i) { return cp->speed_from + (double)i * cp->speed_step; }

/* The free masses a campaign runs on `device`: its override, or the device's own. */
static const double *campaign_free_masses(const cases_campaign *cp, const cases_device *device, size_t *count) {
  *count = 0;
  if (!cp->run_free) return NULL;
  if (cp->free_masses) {
    *count = cp->free_mass_count;
    return cp->free_masses;
  }
  *count = device->free_mass_count;
  return device->free_masses;
}

size_t cases_study_count(const cases_study *study, size_t *fixed, size_t *free_count) {
  size_t n_fixed = 0, n_free = 0;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    size_t per_device = cp->payload_count * cp->body_area_count;
    for (size_t d = 0; d < cp->device_count; d++) {
      size_t masses = 0;
      campaign_free_masses(cp, cp->devices[d], &masses);
      n_fixed += cp->run_fixed ? per_device : 0;
      n_free += per_device * masses;
    }
  }
  if (fixed) *fixed = n_fixed;
  if (free_count) *free_count = n_free;
  return n_fixed + n_free;
}

/* Appends the fixed and free combinations of one payload x device x body area at out[*n]. */
static void expand_one(const cases_campaign *cp, const cases_payload *p, const cases_device *dev,
                       const cases_body_area *area, cases_combination *out, size_t *n) {
  cases_combination base = {cp, cp->robot, p, dev, area, 0.0};
  size_t masses = 0;
  const double *mass = campaign_free_masses(cp, dev, &masses);
  if (cp->run_fixed) out[(*n)++] = base;
  for (size_t m = 0; m < masses; m++) {
    out[*n] = base;
    out[(*n)++].free_mass = mass[m];
  }
}

cases_status cases_study_expand(const cases_study *study, cases_combination **out, size_t *count) {
  size_t total = cases_study_count(study, NULL, NULL), n = 0;
  *out = NULL;
  *count = 0;
  if (total == 0) return CASES_OK;
  cases_combination *list = malloc(total * sizeof *list);
  if (!list) return CASES_ERR_NOMEM;
  for (size_t k = 0; k < study->campaign_count; k++) {
    const cases_campaign *cp = &study->campaigns[k];
    for (size_t p = 0; p < cp->payload_count; p++)
      for (size_t d = 0; d < cp->device_count; d++)
        for (size_t a = 0; a < cp->body_area_count; a++)
          expand_one(cp, cp->payloads[p], cp->devices[d], cp->body_areas[a], list, &n);
  }
  *out = list;
  *count = n;
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* The cases/ directory                                                                              */

const char *cases_dir(const char *explicit_dir) {
  if (explicit_dir && *explicit_dir) return explicit_dir;
  const char *env = getenv("PFMD_CASES");
  if (env && *env) return env;
  return PFMD_CASES_DIR;
}

/* "dir/name" in a new string, or NULL when out of memory. */
static char *path_join(const char *dir, const char *name) {
  size_t size = strlen(dir) + strlen(name) + 2;
  char *path = malloc(size);
  if (path) snprintf(path, size, "%s/%s", dir, name);
  return path;
}

typedef cases_status (*part_loader)(const char *, cases_set *, char *, size_t);

/* Loads dir/name with `load`. */
static cases_status load_part(const char *dir, const char *name, part_loader load, cases_set *set, char *msg,
                              size_t size) {
  char *path = path_join(dir, name);
  if (!path) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  cases_status st = load(path, set, msg, size);
  free(path);
  return st;
}

/* scandir filter: study files end in .yaml or .yml and are not hidden. */
static int is_study_file(const struct dirent *e) {
  size_t n = strlen(e->d_name);
  if (e->d_name[0] == '.') return 0;
  return (n > 5 && strcmp(e->d_name + n - 5, ".yaml") == 0) || (n > 4 && strcmp(e->d_name + n - 4, ".yml") == 0);
}

/* Loads one study file into set->studies[i] and rejects a name an earlier study has. */
static cases_status load_study_at(const char *dir, const char *file, cases_set *set, size_t i, char *msg,
                                  size_t size) {
  char *path = path_join(dir, file);
  if (!path) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  cases_status st = cases_load_study(path, set, &set->studies[i], msg, size);
  for (size_t j = 0; st == CASES_OK && j < i; j++)
    if (strcasecmp(set->studies[j].name, set->studies[i].name) == 0)
      st = err_set(msg, size, CASES_ERR_INVALID, "%s: study name '%s' is already used by %s", path,
                      set->studies[i].name, set->studies[j].path);
  free(path);
  return st;
}

/* Loads dir/studies/ *.yaml in file-name order; a missing studies/ directory means no studies. */
static cases_status load_studies(const char *dir, cases_set *set, char *msg, size_t size) {
  char *studies = path_join(dir, "studies");
  if (!studies) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  struct dirent **names = NULL;
  int n = scandir(studies, &names, is_study_file, alphasort);
  cases_status st = CASES_OK;
  if (n < 0 && errno != ENOENT) st = err_set(msg, size, CASES_ERR_IO, "%s: %s", studies, strerror(errno));
  if (n > 0) {
    set->studies = calloc((size_t)n, sizeof *set->studies);
    if (!set->studies) st = err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
    else set->study_count = (size_t)n;
  }
  for (int i = 0; i < n; i++) {
    if (st == CASES_OK) st = load_study_at(studies, names[i]->d_name, set, (size_t)i, msg, size);
    free(names[i]);
  }
  free(names);
  free(studies);
  return st;
}

/* Loads everything from `dir` into the empty set `s`. */
static cases_status load_all_into(const char *dir, cases_set *s, char *msg, size_t size) {
  struct stat info;
  if (stat(dir, &info) != 0)
    return err_set(msg, size, CASES_ERR_IO, "%s: cannot open the cases directory: %s (pass one or set PFMD_CASES)",
                      dir, strerror(errno));
  if (!S_ISDIR(info.st_mode))
    return err_set(msg, size, CASES_ERR_IO, "%s: not a directory (pass the cases directory or set PFMD_CASES)", dir);
  TRY(set_path(&s->dir, dir, msg, size));
  TRY(load_part(dir, "body_areas.yaml", cases_load_body_areas, s, msg, size));
  TRY(load_part(dir, "materials.yaml", cases_load_materials, s, msg, size));
  TRY(load_part(dir, "devices.yaml", cases_load_devices, s, msg, size));
  TRY(load_part(dir, "robots.yaml", cases_load_robots, s, msg, size));
  TRY(cases_link(s, msg, size));
  return load_studies(dir, s, msg, size);
}

cases_status cases_load_all(const char *dir, cases_set *set, char *msg, size_t msg_size) {
  cases_set loaded = {0};
  cases_status st = load_all_into(dir ? dir : cases_dir(NULL), &loaded, msg, msg_size);
  cases_free(set);
  if (st == CASES_OK) *set = loaded;
  else cases_free(&loaded);
  return st;
}
