/* explorer/io/yaml_out.h: writing a YAML document with libyaml's emitter, so that a text of the user's (a
 * material's name) is written as a string that reads back as the same string whatever it holds (": ", '#',
 * line breaks, quotes) instead of adding keys or comments.
 *
 * Calls build the document in order (mappings, sequences, scalars, as libyaml's events); the first error
 * sticks and yaml_out_end reports it, so a writer checks once at the end. Comments are not YAML events:
 * write them to the stream before yaml_out_begin.
 */
#ifndef EXPLORER_YAML_OUT_H
#define EXPLORER_YAML_OUT_H

#include <stddef.h>
#include <stdio.h>

/* A document being written (opaque). */
typedef struct yaml_out yaml_out;

/* Starts a YAML stream and document on fp, which stays the caller's; NULL when out of memory. */
yaml_out *yaml_out_begin(FILE *fp);

/* Starts a block mapping (keys and values follow as scalars or collections). */
void yaml_out_map_begin(yaml_out *y);

/* Ends the mapping begun last. */
void yaml_out_map_end(yaml_out *y);

/* Starts a block sequence. */
void yaml_out_seq_begin(yaml_out *y);

/* Ends the sequence begun last. */
void yaml_out_seq_end(yaml_out *y);

/* A plain scalar written as it is: a key, a number, a boolean, a word of the schema ("kelvin-voigt"). */
void yaml_out_plain(yaml_out *y, const char *text);

/* A number as a plain scalar, with 6 significant digits ("%.6g"). */
void yaml_out_number(yaml_out *y, double value);

/* Any UTF-8 text as a double-quoted string (escaped where YAML needs it), which always reads back as this
 * string. */
void yaml_out_string(yaml_out *y, const char *text);

/* Ends the document and the stream, flushes them to the file and frees y (NULL is allowed: out of memory).
 * Returns 0, or -1 with the first error in msg (msg may be NULL). */
int yaml_out_end(yaml_out *y, char *msg, size_t msg_size);

/* 1 when text can be written by yaml_out_string (valid UTF-8), else 0. */
int yaml_out_text_ok(const char *text);

#endif
