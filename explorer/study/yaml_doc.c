/* explorer/study/yaml_doc.c: a YAML file read against a schema (yaml_doc.h).
 *
 * libyaml's reader errors give only a byte offset: offset_to_loc() turns it into a line and column, so
 * that every message has the same FILE:LINE:COLUMN form. */
#include "explorer/study/yaml_doc.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Deepest nesting of lists and mappings a file may have (the case files need five levels). */
#define YDOC_MAX_DEPTH 64

/* Largest Levenshtein distance at which a misspelt name still gets a suggestion. */
#define SUGGEST_MAX_DISTANCE 3

/* ------------------------------------------------------------------------------------------------ */
/* Messages                                                                                          */

/* Writes "path:line:column: text" into msg (may be NULL); returns CASES_ERR_INVALID. */
static cases_status vfail_at(char *msg, size_t size, const char *path, int line, int column,
                             const char *fmt, va_list ap) {
  char text[640];
  vsnprintf(text, sizeof text, fmt, ap);
  return err_set(msg, size, CASES_ERR_INVALID, "%s:%d:%d: %s", path ? path : "(cases)", line, column, text);
}

cases_status ydoc_fail_at(char *msg, size_t size, const char *path, cases_loc loc, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfail_at(msg, size, path, loc.line, loc.column, fmt, ap);
  va_end(ap);
  return CASES_ERR_INVALID;
}

cases_loc ydoc_loc(const yaml_node_t *node) {
  return (cases_loc){(int)node->start_mark.line + 1, (int)node->start_mark.column + 1};
}

/* Reports a problem with `node` at its start mark; returns CASES_ERR_INVALID. */
cases_status ydoc_fail(ydoc *c, const yaml_node_t *node, const char *fmt, ...) {
  cases_loc loc = node ? ydoc_loc(node) : (cases_loc){1, 1};
  va_list ap;
  va_start(ap, fmt);
  vfail_at(c->msg, c->msg_size, c->path, loc.line, loc.column, fmt, ap);
  va_end(ap);
  return CASES_ERR_INVALID;
}

cases_status ydoc_no_memory(ydoc *c) {
  return err_set(c->msg, c->msg_size, CASES_ERR_NOMEM, "%s: out of memory", c->path);
}

/* ------------------------------------------------------------------------------------------------ */
/* Suggestions                                                                                       */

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

void ydoc_suggest_init(ydoc_suggester *s, const char *word) {
  *s = (ydoc_suggester){.word = word, .best = NULL, .best_distance = SUGGEST_MAX_DISTANCE + 1};
}

/* Keeps `candidate` when it is nearer than the best so far, within the limit and not a full rewrite. */
void ydoc_suggest_try(ydoc_suggester *s, const char *candidate) {
  size_t d = edit_distance(s->word, candidate);
  if (d < s->best_distance && d < strlen(s->word)) {
    s->best = candidate;
    s->best_distance = d;
  }
}

/* "; did you mean 'x'?" for the best candidate, or "" when there is none. */
const char *ydoc_suggestion(const ydoc_suggester *s, char *buf, size_t size) {
  if (!s->best) return "";
  snprintf(buf, size, "; did you mean '%s'?", s->best);
  return buf;
}

/* ------------------------------------------------------------------------------------------------ */
/* Documents                                                                                         */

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
static cases_status parser_error(ydoc *c, const yaml_parser_t *p) {
  if (p->error == YAML_MEMORY_ERROR) return ydoc_no_memory(c);
  cases_loc loc = {(int)p->problem_mark.line + 1, (int)p->problem_mark.column + 1};
  if (p->error == YAML_READER_ERROR) loc = offset_to_loc(c->path, p->problem_offset);
  const char *problem = p->problem ? p->problem : "unreadable input";
  return ydoc_fail_at(c->msg, c->msg_size, c->path, loc, "not valid YAML: %s%s%s%s", problem,
                  p->context ? " (" : "", p->context ? p->context : "", p->context ? ")" : "");
}

/* Rejects a second document in the stream: a file holds one mapping. */
static cases_status check_single_document(ydoc *c, yaml_parser_t *p) {
  yaml_document_t extra;
  if (!yaml_parser_load(p, &extra)) return parser_error(c, p);
  yaml_node_t *root = yaml_document_get_root_node(&extra);
  cases_status st = CASES_OK;
  if (root) st = ydoc_fail(c, root, "a second YAML document; a cases file holds exactly one");
  yaml_document_delete(&extra);
  return st;
}

/* Checks, from libyaml's events, that no list or mapping lies more than YDOC_MAX_DEPTH inside others: the
 * check stops at the first one too deep, before any document is built (libyaml's loader took 38 s over a
 * file nested 100 000 deep). Reports a syntax error the way the loader would. */
static cases_status check_depth(ydoc *c, const unsigned char *text, size_t n) {
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return ydoc_no_memory(c);
  yaml_parser_set_input_string(&parser, text, n);
  cases_status st = CASES_OK;
  for (int depth = 0, end = 0; st == CASES_OK && !end;) {
    yaml_event_t e;
    if (!yaml_parser_parse(&parser, &e)) {
      st = parser_error(c, &parser);
      break;
    }
    if (e.type == YAML_SEQUENCE_START_EVENT || e.type == YAML_MAPPING_START_EVENT) depth++;
    if (e.type == YAML_SEQUENCE_END_EVENT || e.type == YAML_MAPPING_END_EVENT) depth--;
    if (depth > YDOC_MAX_DEPTH)
      st = ydoc_fail_at(c->msg, c->msg_size, c->path,
                        (cases_loc){(int)e.start_mark.line + 1, (int)e.start_mark.column + 1},
                        "lists and mappings nested more than %d deep; a cases or study file needs a few levels",
                        YDOC_MAX_DEPTH);
    end = e.type == YAML_STREAM_END_EVENT;
    yaml_event_delete(&e);
  }
  yaml_parser_delete(&parser);
  return st;
}

/* Parses the file's single document, text[0..n), into c->doc. */
static cases_status load_document(ydoc *c, const unsigned char *text, size_t n) {
  cases_status st = check_depth(c, text, n);
  if (st != CASES_OK) return st;
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return ydoc_no_memory(c);
  yaml_parser_set_input_string(&parser, text, n);
  if (!yaml_parser_load(&parser, &c->doc)) st = parser_error(c, &parser);
  else c->loaded = 1;
  if (st == CASES_OK && !yaml_document_get_root_node(&c->doc))
    st = ydoc_fail_at(c->msg, c->msg_size, c->path, (cases_loc){1, 1}, "empty file: expected a YAML mapping");
  if (st == CASES_OK) st = check_single_document(c, &parser);
  yaml_parser_delete(&parser);
  return st;
}

/* Reads all of f into a new buffer *text of *n bytes (one more, a NUL, allocated). Returns 0 or errno. */
static int read_all(FILE *f, unsigned char **text, size_t *n) {
  size_t cap = 1 << 16, used = 0;
  unsigned char *buf = malloc(cap);
  while (buf) {
    used += fread(buf + used, 1, cap - used - 1, f);
    if (used < cap - 1) break;
    unsigned char *bigger = cap < SIZE_MAX / 2 ? realloc(buf, cap * 2) : NULL;
    if (!bigger) free(buf);
    buf = bigger;
    cap *= 2;
  }
  if (!buf) return ENOMEM;
  if (ferror(f)) {
    free(buf);
    return errno ? errno : EIO;
  }
  buf[used] = '\0';
  *text = buf;
  *n = used;
  return 0;
}

/* Opens and parses `path`; on success c->doc has a root node. Always pair with ydoc_close(). */
cases_status ydoc_open(ydoc *c, const char *path, char *msg, size_t size) {
  *c = (ydoc){.path = path, .loaded = 0, .c_locale = (locale_t)0, .msg = msg, .msg_size = size};
  c->c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
  if (c->c_locale == (locale_t)0) return ydoc_no_memory(c);
  FILE *f = fopen(path, "rb");
  if (!f) return err_set(msg, size, CASES_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
  unsigned char *text = NULL;
  size_t n = 0;
  int err = read_all(f, &text, &n);
  fclose(f);
  if (err == ENOMEM) return ydoc_no_memory(c);
  if (err) return err_set(msg, size, CASES_ERR_IO, "%s: cannot read: %s", path, strerror(err));
  cases_status st = load_document(c, text, n);
  free(text);
  return st;
}

/* Frees what ydoc_open() acquired; safe after a failed ydoc_open(). */
void ydoc_close(ydoc *c) {
  if (c->loaded) yaml_document_delete(&c->doc);
  if (c->c_locale != (locale_t)0) freelocale(c->c_locale);
  c->loaded = 0;
  c->c_locale = (locale_t)0;
}

yaml_node_t *ydoc_root(ydoc *c) { return yaml_document_get_root_node(&c->doc); }

/* ------------------------------------------------------------------------------------------------ */
/* Nodes and mappings                                                                                */

const char *ydoc_scalar(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

static int is_plain_scalar(const yaml_node_t *n) {
  return n->type == YAML_SCALAR_NODE && n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
}

/* Describes a node for "expected X, not Y" messages. */
const char *ydoc_shape(const yaml_node_t *n, char *buf, size_t size) {
  if (n->type == YAML_SEQUENCE_NODE) return "a list";
  if (n->type == YAML_MAPPING_NODE) return "a mapping";
  if (n->data.scalar.length == 0) return "an empty value";
  if (!is_plain_scalar(n)) snprintf(buf, size, "the quoted text '%.40s'", ydoc_scalar(n));
  else snprintf(buf, size, "'%.40s'", ydoc_scalar(n));
  return buf;
}

static int spec_has(const ydoc_key *spec, const char *key) {
  for (; spec->key; spec++)
    if (strcmp(spec->key, key) == 0) return 1;
  return 0;
}

/* The value of `key` in mapping `map`, or NULL when absent. */
yaml_node_t *ydoc_find(ydoc *c, const yaml_node_t *map, const char *key) {
  for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
    yaml_node_t *k = yaml_document_get_node(&c->doc, p->key);
    if (k && k->type == YAML_SCALAR_NODE && strcmp(ydoc_scalar(k), key) == 0)
      return yaml_document_get_node(&c->doc, p->value);
  }
  return NULL;
}

/* Reports an unknown key, suggesting the nearest valid one or listing them all. */
static cases_status unknown_key(ydoc *c, const yaml_node_t *key, const char *what, const ydoc_key *spec) {
  ydoc_suggester s;
  ydoc_suggest_init(&s, ydoc_scalar(key));
  for (const ydoc_key *k = spec; k->key; k++) ydoc_suggest_try(&s, k->key);
  if (s.best) return ydoc_fail(c, key, "unknown key '%s'; did you mean '%s'?", ydoc_scalar(key), s.best);
  char valid[320] = "";
  for (const ydoc_key *k = spec; k->key; k++) {
    size_t used = strlen(valid);
    snprintf(valid + used, sizeof valid - used, "%s%s", used ? ", " : "", k->key);
  }
  return ydoc_fail(c, key, "unknown key '%s' in %s (valid keys: %s)", ydoc_scalar(key), what, valid);
}

/* Checks one key of a mapping: a known name, not repeated before. */
static cases_status check_key(ydoc *c, const yaml_node_t *map, const yaml_node_pair_t *pair,
                              const char *what, const ydoc_key *spec) {
  yaml_node_t *key = yaml_document_get_node(&c->doc, pair->key);
  if (key->type != YAML_SCALAR_NODE) return ydoc_fail(c, key, "a key of %s must be a name", what);
  if (!spec_has(spec, ydoc_scalar(key))) return unknown_key(c, key, what, spec);
  for (const yaml_node_pair_t *p = map->data.mapping.pairs.start; p < pair; p++) {
    yaml_node_t *earlier = yaml_document_get_node(&c->doc, p->key);
    if (earlier->type == YAML_SCALAR_NODE && strcmp(ydoc_scalar(earlier), ydoc_scalar(key)) == 0)
      return ydoc_fail(c, key, "duplicate key '%s' in %s", ydoc_scalar(key), what);
  }
  return CASES_OK;
}

/* Checks that `map` is a mapping whose keys are all in `spec`, once each, with every required key. */
cases_status ydoc_check_mapping(ydoc *c, const yaml_node_t *map, const char *what, const ydoc_key *spec) {
  char buf[64];
  if (map->type != YAML_MAPPING_NODE)
    return ydoc_fail(c, map, "expected a mapping (key: value) for %s, not %s", what,
                     ydoc_shape(map, buf, sizeof buf));
  for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++)
    YDOC_TRY(check_key(c, map, p, what, spec));
  for (const ydoc_key *k = spec; k->key; k++)
    if (k->required && !ydoc_find(c, map, k->key))
      return ydoc_fail(c, map, "missing key '%s' in %s", k->key, what);
  return CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Values                                                                                            */

const ydoc_range YDOC_POSITIVE = {0.0, INFINITY, 1};
const ydoc_range YDOC_NON_NEGATIVE = {0.0, INFINITY, 0};
const ydoc_range YDOC_ANY_FINITE = {-INFINITY, INFINITY, 0};

/* 1 when v is finite and inside r. */
static int in_range(double v, const ydoc_range *r) {
  return isfinite(v) && (r->lo_open ? v > r->lo : v >= r->lo) && v <= r->hi;
}

/* Reports v outside r for `key`, saying the allowed interval. */
static cases_status fail_range(ydoc *c, const yaml_node_t *n, const char *key, const ydoc_range *r, double v) {
  if (isinf(r->hi))
    return ydoc_fail(c, n, "'%s' must be %s %g (got %g)", key, r->lo_open ? ">" : ">=", r->lo, v);
  return ydoc_fail(c, n, "'%s' must lie in %c%g, %g] (got %g)", key, r->lo_open ? '(' : '[', r->lo, r->hi, v);
}

/* Parses a plain scalar as a finite decimal number in the C locale; returns 1 on success. */
static int scalar_number(ydoc *c, const yaml_node_t *n, double *out) {
  if (!is_plain_scalar(n) || n->data.scalar.length == 0) return 0;
  const char *text = ydoc_scalar(n);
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
cases_status ydoc_number(ydoc *c, const yaml_node_t *n, const char *key, const ydoc_range *r, double *out) {
  char buf[80];
  double v;
  if (!scalar_number(c, n, &v))
    return ydoc_fail(c, n, "expected a number for '%s', not %s", key, ydoc_shape(n, buf, sizeof buf));
  if (!in_range(v, r)) return fail_range(c, n, key, r, v);
  *out = v;
  return CASES_OK;
}

/* Reads node `n` as a whole number in [lo, hi]. */
cases_status ydoc_int(ydoc *c, const yaml_node_t *n, const char *key, int lo, int hi, int *out) {
  char buf[80];
  double v;
  if (!scalar_number(c, n, &v) || v != floor(v) || strpbrk(ydoc_scalar(n), ".eE"))
    return ydoc_fail(c, n, "expected a whole number for '%s', not %s", key, ydoc_shape(n, buf, sizeof buf));
  if (v < lo || v > hi) return ydoc_fail(c, n, "'%s' must lie in [%d, %d] (got %g)", key, lo, hi, v);
  *out = (int)v;
  return CASES_OK;
}

/* Reads node `n` as non-empty text into a new string *out. */
cases_status ydoc_text(ydoc *c, const yaml_node_t *n, const char *key, char **out) {
  char buf[80];
  if (n->type != YAML_SCALAR_NODE || n->data.scalar.length == 0)
    return ydoc_fail(c, n, "expected text for '%s', not %s", key, ydoc_shape(n, buf, sizeof buf));
  free(*out);
  *out = strdup(ydoc_scalar(n));
  return *out ? CASES_OK : ydoc_no_memory(c);
}

/* Reads node `n` as one of `choices` (NULL-terminated, case-insensitive) into *index. */
cases_status ydoc_choice(ydoc *c, const yaml_node_t *n, const char *key, const char *const *choices,
                         int *index) {
  char buf[80], hint[96];
  if (n->type != YAML_SCALAR_NODE)
    return ydoc_fail(c, n, "expected a name for '%s', not %s", key, ydoc_shape(n, buf, sizeof buf));
  ydoc_suggester s;
  ydoc_suggest_init(&s, ydoc_scalar(n));
  for (int i = 0; choices[i]; i++) {
    if (strcasecmp(choices[i], ydoc_scalar(n)) == 0) {
      *index = i;
      return CASES_OK;
    }
    ydoc_suggest_try(&s, choices[i]);
  }
  if (s.best)
    return ydoc_fail(c, n, "unknown %s '%s'%s", key, ydoc_scalar(n), ydoc_suggestion(&s, hint, sizeof hint));
  char allowed[160] = "";
  for (int i = 0; choices[i]; i++) {
    size_t used = strlen(allowed);
    snprintf(allowed + used, sizeof allowed - used, "%s%s", i ? ", " : "", choices[i]);
  }
  return ydoc_fail(c, n, "unknown %s '%s' (allowed: %s)", key, ydoc_scalar(n), allowed);
}

/* Reads node `n` as true or false. */
cases_status ydoc_bool(ydoc *c, const yaml_node_t *n, const char *key, int *out) {
  static const char *const words[] = {"false", "true", NULL};
  char buf[80];
  if (!is_plain_scalar(n))
    return ydoc_fail(c, n, "expected true or false for '%s', not %s", key, ydoc_shape(n, buf, sizeof buf));
  for (int i = 0; words[i]; i++) {
    if (strcasecmp(words[i], ydoc_scalar(n)) == 0) {
      *out = i;
      return CASES_OK;
    }
  }
  return ydoc_fail(c, n, "expected true or false for '%s', not %s", key, ydoc_shape(n, buf, sizeof buf));
}

/* Reads node `n` as a number in `r`, or as the plain word `word` (then *is_word = 1, *out untouched). */
cases_status ydoc_number_or_word(ydoc *c, const yaml_node_t *n, const char *key, const char *word,
                                 const ydoc_range *r, double *out, int *is_word) {
  char buf[80];
  double v;
  *is_word = is_plain_scalar(n) && strcasecmp(ydoc_scalar(n), word) == 0;
  if (*is_word) return CASES_OK;
  if (!scalar_number(c, n, &v))
    return ydoc_fail(c, n, "expected a number or %s for '%s', not %s", word, key, ydoc_shape(n, buf, sizeof buf));
  if (!in_range(v, r)) return fail_range(c, n, key, r, v);
  *out = v;
  return CASES_OK;
}

/* The getters below read the value of `key` in `map`; an absent (optional) key leaves *out untouched. */

cases_status ydoc_get_number(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r, double *out) {
  const yaml_node_t *n = ydoc_find(c, map, key);
  return n ? ydoc_number(c, n, key, r, out) : CASES_OK;
}

cases_status ydoc_get_int(ydoc *c, const yaml_node_t *map, const char *key, int lo, int hi, int *out) {
  const yaml_node_t *n = ydoc_find(c, map, key);
  return n ? ydoc_int(c, n, key, lo, hi, out) : CASES_OK;
}

cases_status ydoc_get_text(ydoc *c, const yaml_node_t *map, const char *key, char **out) {
  const yaml_node_t *n = ydoc_find(c, map, key);
  return n ? ydoc_text(c, n, key, out) : CASES_OK;
}

cases_status ydoc_get_bool(ydoc *c, const yaml_node_t *map, const char *key, int *out) {
  const yaml_node_t *n = ydoc_find(c, map, key);
  return n ? ydoc_bool(c, n, key, out) : CASES_OK;
}

cases_status ydoc_get_choice(ydoc *c, const yaml_node_t *map, const char *key, const char *const *choices,
                             int *index) {
  const yaml_node_t *n = ydoc_find(c, map, key);
  return n ? ydoc_choice(c, n, key, choices, index) : CASES_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Lists                                                                                             */

/* Checks that `n` (the value of `key`) is a list. */
cases_status ydoc_need_list(ydoc *c, const yaml_node_t *n, const char *key) {
  char buf[80];
  if (n->type == YAML_SEQUENCE_NODE) return CASES_OK;
  return ydoc_fail(c, n, "expected a list for '%s' (such as [a, b] or '- ' lines), not %s", key,
                   ydoc_shape(n, buf, sizeof buf));
}

size_t ydoc_list_length(const yaml_node_t *seq) {
  return (size_t)(seq->data.sequence.items.top - seq->data.sequence.items.start);
}

yaml_node_t *ydoc_list_item(ydoc *c, const yaml_node_t *seq, size_t i) {
  return yaml_document_get_node(&c->doc, seq->data.sequence.items.start[i]);
}

cases_status ydoc_alloc_list(ydoc *c, const yaml_node_t *seq, const char *key, size_t size, void **items,
                             size_t *count) {
  YDOC_TRY(ydoc_need_list(c, seq, key));
  size_t n = ydoc_list_length(seq);
  void *mem = n > 0 ? calloc(n, size) : NULL;
  if (n > 0 && !mem) return ydoc_no_memory(c);
  *items = mem;
  *count = n;
  return CASES_OK;
}

/* Reads list `key` of numbers in `r` into a new array *out of *count items (absent: untouched). */
cases_status ydoc_get_number_list(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r,
                                  double **out, size_t *count) {
  const yaml_node_t *seq = ydoc_find(c, map, key);
  if (!seq) return CASES_OK;
  void *mem;
  size_t n;
  YDOC_TRY(ydoc_alloc_list(c, seq, key, sizeof(double), &mem, &n));
  free(*out);
  *out = mem;
  *count = n;
  for (size_t i = 0; i < *count; i++) YDOC_TRY(ydoc_number(c, ydoc_list_item(c, seq, i), key, r, &(*out)[i]));
  return CASES_OK;
}

/* Reads list `key` of exactly `count` numbers in `r`, each times `scale`, into out[]. */
cases_status ydoc_get_number_array(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r,
                                   double scale, double *out, size_t count) {
  const yaml_node_t *seq = ydoc_find(c, map, key);
  if (!seq) return CASES_OK;
  YDOC_TRY(ydoc_need_list(c, seq, key));
  if (ydoc_list_length(seq) != count)
    return ydoc_fail(c, seq, "expected %zu values for '%s', got %zu", count, key, ydoc_list_length(seq));
  for (size_t i = 0; i < count; i++) {
    YDOC_TRY(ydoc_number(c, ydoc_list_item(c, seq, i), key, r, &out[i]));
    out[i] *= scale;
  }
  return CASES_OK;
}

/* Reads list `key` of texts into a new array *out of *count strings (absent: untouched). */
cases_status ydoc_get_text_list(ydoc *c, const yaml_node_t *map, const char *key, char ***out,
                                size_t *count) {
  const yaml_node_t *seq = ydoc_find(c, map, key);
  if (!seq) return CASES_OK;
  void *mem;
  YDOC_TRY(ydoc_alloc_list(c, seq, key, sizeof(char *), &mem, count));
  *out = mem;
  for (size_t i = 0; i < *count; i++) YDOC_TRY(ydoc_text(c, ydoc_list_item(c, seq, i), key, &(*out)[i]));
  return CASES_OK;
}

/* A number and its item's index, to sort a list's numbers. */
typedef struct {
  double v;
  size_t i;
} indexed_number;

static int by_value(const void *a, const void *b) {
  double x = ((const indexed_number *)a)->v, y = ((const indexed_number *)b)->v;
  return (x > y) - (x < y);
}

/* 1 when a and b print alike with 6 significant digits or lie within 1e-6 of each other, relative. */
static int one_value(double a, double b) {
  char ta[32], tb[32];
  snprintf(ta, sizeof ta, "%.6g", a);
  snprintf(tb, sizeof tb, "%.6g", b);
  return strcmp(ta, tb) == 0 || fabs(a - b) <= 1e-6 * fmax(fabs(a), fabs(b));
}

cases_status ydoc_check_distinct(ydoc *c, const yaml_node_t *seq, const char *key, const double *values, size_t n) {
  if (n < 2) return CASES_OK;
  indexed_number *sorted = malloc(n * sizeof *sorted);
  if (!sorted) return ydoc_no_memory(c);
  for (size_t k = 0; k < n; k++) sorted[k] = (indexed_number){values[k], k};
  /* sorted, a pair of one value sits side by side; of all pairs the one whose later item comes first */
  qsort(sorted, n, sizeof *sorted, by_value);
  size_t first = n, later = n;
  for (size_t k = 1; k < n; k++) {
    size_t i = sorted[k - 1].i, j = sorted[k].i;
    size_t a = i < j ? i : j, b = i < j ? j : i;
    if (one_value(sorted[k - 1].v, sorted[k].v) && b < later) first = a, later = b;
  }
  free(sorted);
  if (later == n) return CASES_OK;
  cases_loc at = ydoc_loc(ydoc_list_item(c, seq, first));
  return ydoc_fail(c, ydoc_list_item(c, seq, later),
                   "'%s' lists %.15g and %.15g (line %d, column %d): they agree to 6 significant digits or within "
                   "1e-6, so the results store would take them for one; give each value once",
                   key, values[later], values[first], at.line, at.column);
}

/* Checks that `n` holds at least one item. */
cases_status ydoc_need_items(ydoc *c, const yaml_node_t *n, const char *key) {
  if (ydoc_list_length(n) > 0) return CASES_OK;
  return ydoc_fail(c, n, "'%s' must list at least one item", key);
}

/* ------------------------------------------------------------------------------------------------ */
/* Files                                                                                             */

/* Opens `path`, runs `parse` on its document, and closes it. */
cases_status ydoc_parse_file(const char *path, cases_status (*parse)(ydoc *, void *), void *data, char *msg,
                             size_t size) {
  ydoc c;
  cases_status st = ydoc_open(&c, path, msg, size);
  if (st == CASES_OK) st = parse(&c, data);
  ydoc_close(&c);
  return st;
}

/* Number of the NULL-terminated `keys` that mapping n holds. */
int ydoc_count_keys(ydoc *c, const yaml_node_t *n, const char *const *keys) {
  int given = 0;
  for (; *keys; keys++) given += ydoc_find(c, n, *keys) != NULL;
  return given;
}
