/* explorer/study/yaml_doc.h: one YAML file read against a schema (internal to study/; libyaml).
 *
 * libyaml's document API loads a whole file into a node tree whose nodes carry their start marks, so every
 * check can point at the exact value it rejects. A schema is written as key tables (ydoc_key):
 * ydoc_check_mapping() rejects unknown keys (suggesting the nearest valid one), duplicate and missing keys
 * before any value is read, so the readers after it may assume that required keys are present. The readers
 * take the key a value belongs to, for their messages, and check its type and range.
 *
 * Every failure is one line "FILE:LINE:COLUMN: message" (1-based) written with base/error.h's err_set into
 * the buffer given to ydoc_open() (may be NULL) and CASES_ERR_INVALID; a file that cannot be opened is
 * CASES_ERR_IO, a failed allocation CASES_ERR_NOMEM. Numbers are read in the C locale whatever the user's. */
#ifndef EXPLORER_YAML_DOC_H
#define EXPLORER_YAML_DOC_H

#include <locale.h>
#include <stddef.h>
#include <yaml.h>

#include "base/error.h"
#include "explorer/study/cases_status.h"

/* Returns from the calling function when `expr` is not CASES_OK. */
#define YDOC_TRY(expr)                                \
  do {                                                \
    cases_status try_status_ = (expr);                \
    if (try_status_ != CASES_OK) return try_status_;  \
  } while (0)

/* One YAML file being read. */
typedef struct {
  const char *path;
  yaml_document_t doc;
  int loaded;        /* doc holds a document to delete */
  locale_t c_locale; /* strtod reads '.' as the decimal point whatever the user's locale */
  char *msg;
  size_t msg_size;
} ydoc;

/* The keys a mapping may hold; a table ends with {NULL, 0}. */
typedef struct {
  const char *key;
  int required;
} ydoc_key;

/* Allowed interval of a number: [lo, hi], or (lo, hi] when lo_open; hi may be INFINITY. */
typedef struct {
  double lo, hi;
  int lo_open;
} ydoc_range;

extern const ydoc_range YDOC_POSITIVE;     /* (0, inf) */
extern const ydoc_range YDOC_NON_NEGATIVE; /* [0, inf) */
extern const ydoc_range YDOC_ANY_FINITE;   /* any finite number */

/* ---- Messages ---- */

/* Writes "path:line:column: text" into msg (may be NULL; path NULL: "(cases)"); returns CASES_ERR_INVALID. */
cases_status ydoc_fail_at(char *msg, size_t size, const char *path, cases_loc loc, const char *fmt, ...)
    ERR_PRINTF_LIKE(5, 6);

/* Reports a problem with `node` (NULL: line 1, column 1) at its start mark; returns CASES_ERR_INVALID. */
cases_status ydoc_fail(ydoc *c, const yaml_node_t *node, const char *fmt, ...) ERR_PRINTF_LIKE(3, 4);

/* Reports a failed allocation ("FILE: out of memory"); returns CASES_ERR_NOMEM. */
cases_status ydoc_no_memory(ydoc *c);

/* Finds the nearest of a set of candidate names to a misspelt word, one candidate at a time. */
typedef struct {
  const char *word;
  const char *best; /* NULL when no candidate is near enough */
  size_t best_distance;
} ydoc_suggester;

/* Starts a search for the candidate nearest to `word` (which must outlive s). */
void ydoc_suggest_init(ydoc_suggester *s, const char *word);

/* Keeps `candidate` when it is nearer than the best so far, within the limit and not a full rewrite. */
void ydoc_suggest_try(ydoc_suggester *s, const char *candidate);

/* "; did you mean 'x'?" for the best candidate (written into buf), or "" when there is none. */
const char *ydoc_suggestion(const ydoc_suggester *s, char *buf, size_t size);

/* ---- Documents ---- */

/* Opens and parses `path` (one document, not empty); msg (may be NULL) receives the messages of every
 * later call on c. Always pair with ydoc_close(). */
cases_status ydoc_open(ydoc *c, const char *path, char *msg, size_t size);

/* Frees what ydoc_open() acquired; safe after a failed ydoc_open(). */
void ydoc_close(ydoc *c);

/* Opens `path`, runs `parse` on it with `data`, and closes it. Returns the first failing status. */
cases_status ydoc_parse_file(const char *path, cases_status (*parse)(ydoc *c, void *data), void *data, char *msg,
                             size_t size);

/* The root node of an open document. */
yaml_node_t *ydoc_root(ydoc *c);

/* ---- Nodes and mappings ---- */

/* Where node n starts (1-based line and column). */
cases_loc ydoc_loc(const yaml_node_t *n);

/* The text of scalar node n. */
const char *ydoc_scalar(const yaml_node_t *n);

/* Describes a node for "expected X, not Y" messages ("a list", "'abc'", ...), using buf. */
const char *ydoc_shape(const yaml_node_t *n, char *buf, size_t size);

/* The value of `key` in mapping `map`, or NULL when absent. */
yaml_node_t *ydoc_find(ydoc *c, const yaml_node_t *map, const char *key);

/* Number of the NULL-terminated `keys` that mapping n holds. */
int ydoc_count_keys(ydoc *c, const yaml_node_t *n, const char *const *keys);

/* Checks that `map` is a mapping whose keys are all in `spec`, once each, with every required key; `what`
 * names it in messages ("a robot"). */
cases_status ydoc_check_mapping(ydoc *c, const yaml_node_t *map, const char *what, const ydoc_key *spec);

/* ---- Values: node n is the value of `key` (named in messages) ---- */

/* Reads n as a finite decimal number in range r. */
cases_status ydoc_number(ydoc *c, const yaml_node_t *n, const char *key, const ydoc_range *r, double *out);

/* Reads n as a whole number in [lo, hi]. */
cases_status ydoc_int(ydoc *c, const yaml_node_t *n, const char *key, int lo, int hi, int *out);

/* Reads n as non-empty text into a new string *out (replacing and freeing the old one). */
cases_status ydoc_text(ydoc *c, const yaml_node_t *n, const char *key, char **out);

/* Reads n as one of `choices` (NULL-terminated, case-insensitive) into *index. */
cases_status ydoc_choice(ydoc *c, const yaml_node_t *n, const char *key, const char *const *choices, int *index);

/* Reads n as true or false (1 or 0). */
cases_status ydoc_bool(ydoc *c, const yaml_node_t *n, const char *key, int *out);

/* Reads n as a number in r, or as the plain word `word` (then *is_word = 1 and *out is untouched). */
cases_status ydoc_number_or_word(ydoc *c, const yaml_node_t *n, const char *key, const char *word,
                                 const ydoc_range *r, double *out, int *is_word);

/* ---- Keys: the getters read the value of `key` in `map`; an absent (optional) key leaves *out untouched ---- */

cases_status ydoc_get_number(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r, double *out);
cases_status ydoc_get_int(ydoc *c, const yaml_node_t *map, const char *key, int lo, int hi, int *out);
cases_status ydoc_get_text(ydoc *c, const yaml_node_t *map, const char *key, char **out);
cases_status ydoc_get_bool(ydoc *c, const yaml_node_t *map, const char *key, int *out);
cases_status ydoc_get_choice(ydoc *c, const yaml_node_t *map, const char *key, const char *const *choices,
                             int *index);

/* Reads list `key` of numbers in r into a new array *out of *count items (the old *out is freed). */
cases_status ydoc_get_number_list(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r,
                                  double **out, size_t *count);

/* Reads list `key` of exactly `count` numbers in r, each times `scale`, into out[]. */
cases_status ydoc_get_number_array(ydoc *c, const yaml_node_t *map, const char *key, const ydoc_range *r,
                                   double scale, double *out, size_t count);

/* Reads list `key` of texts into a new array *out of *count strings. */
cases_status ydoc_get_text_list(ydoc *c, const yaml_node_t *map, const char *key, char ***out, size_t *count);

/* ---- Lists ---- */

/* Checks that no two of the numbers values[0..n), read from the items of list `seq` (the value of `key`),
 * are one value to the results store: equal in their first 6 significant digits (its keys print them so)
 * or within 1e-6 of each other, relative. Reports the later of the first such pair at its item. */
cases_status ydoc_check_distinct(ydoc *c, const yaml_node_t *seq, const char *key, const double *values, size_t n);

/* Checks that n (the value of `key`) is a list. */
cases_status ydoc_need_list(ydoc *c, const yaml_node_t *n, const char *key);

/* Checks that list n (the value of `key`) holds at least one item. */
cases_status ydoc_need_items(ydoc *c, const yaml_node_t *n, const char *key);

/* Number of items of list `seq`. */
size_t ydoc_list_length(const yaml_node_t *seq);

/* Item i (< ydoc_list_length) of list `seq`. */
yaml_node_t *ydoc_list_item(ydoc *c, const yaml_node_t *seq, size_t i);

/* Checks that seq (the value of `key`) is a list, and allocates one zeroed item of `size` bytes per entry
 * into *items (NULL when it is empty) and their number into *count (both untouched on failure). */
cases_status ydoc_alloc_list(ydoc *c, const yaml_node_t *seq, const char *key, size_t size, void **items,
                             size_t *count);

#endif
