/* explorer/io/yaml_out.c: YAML documents through libyaml's emitter (yaml_out.h). */
#include "explorer/io/yaml_out.h"

#include <stdlib.h>
#include <string.h>

#include <yaml.h>

#include "base/error.h"

struct yaml_out {
  yaml_emitter_t emitter;
  int failed;          /* a call failed: the rest are skipped */
  char problem[160];   /* what failed */
};

/* Emits *event (which the emitter then owns) unless an earlier call failed; remembers the first failure. */
static void emit(yaml_out *y, yaml_event_t *event, int made) {
  if (!y || y->failed) {
    if (made) yaml_event_delete(event);
    return;
  }
  if (!made) {
    y->failed = 1;
    snprintf(y->problem, sizeof y->problem, "the YAML emitter refused a value (not UTF-8?)");
  } else if (!yaml_emitter_emit(&y->emitter, event)) {
    y->failed = 1;
    snprintf(y->problem, sizeof y->problem, "%s", y->emitter.problem ? y->emitter.problem : "YAML emitter error");
  }
}

yaml_out *yaml_out_begin(FILE *fp) {
  yaml_out *y = calloc(1, sizeof *y);
  if (!y) return NULL;
  if (!yaml_emitter_initialize(&y->emitter)) {
    free(y);
    return NULL;
  }
  yaml_emitter_set_output_file(&y->emitter, fp);
  yaml_emitter_set_unicode(&y->emitter, 1); /* UTF-8 as it is, not \u escapes */
  yaml_emitter_set_width(&y->emitter, -1);  /* no folding of long strings */
  yaml_emitter_set_indent(&y->emitter, 2);
  yaml_event_t e;
  emit(y, &e, yaml_stream_start_event_initialize(&e, YAML_UTF8_ENCODING));
  emit(y, &e, yaml_document_start_event_initialize(&e, NULL, NULL, NULL, 1));
  return y;
}

void yaml_out_map_begin(yaml_out *y) {
  yaml_event_t e;
  emit(y, &e, yaml_mapping_start_event_initialize(&e, NULL, NULL, 1, YAML_BLOCK_MAPPING_STYLE));
}

void yaml_out_map_end(yaml_out *y) {
  yaml_event_t e;
  emit(y, &e, yaml_mapping_end_event_initialize(&e));
}

void yaml_out_seq_begin(yaml_out *y) {
  yaml_event_t e;
  emit(y, &e, yaml_sequence_start_event_initialize(&e, NULL, NULL, 1, YAML_BLOCK_SEQUENCE_STYLE));
}

void yaml_out_seq_end(yaml_out *y) {
  yaml_event_t e;
  emit(y, &e, yaml_sequence_end_event_initialize(&e));
}

/* A scalar in `style`. */
static void scalar(yaml_out *y, const char *text, yaml_scalar_style_t style) {
  yaml_event_t e;
  emit(y, &e,
       yaml_scalar_event_initialize(&e, NULL, NULL, (yaml_char_t *)text, (int)strlen(text), 1, 1, style));
}

void yaml_out_plain(yaml_out *y, const char *text) { scalar(y, text, YAML_PLAIN_SCALAR_STYLE); }

void yaml_out_number(yaml_out *y, double value) {
  char buf[32];
  snprintf(buf, sizeof buf, "%.6g", value);
  scalar(y, buf, YAML_PLAIN_SCALAR_STYLE);
}

void yaml_out_string(yaml_out *y, const char *text) { scalar(y, text, YAML_DOUBLE_QUOTED_SCALAR_STYLE); }

int yaml_out_end(yaml_out *y, char *msg, size_t msg_size) {
  if (!y) return err_set(msg, msg_size, -1, "out of memory");
  yaml_event_t e;
  emit(y, &e, yaml_document_end_event_initialize(&e, 1));
  emit(y, &e, yaml_stream_end_event_initialize(&e));
  if (!y->failed && !yaml_emitter_flush(&y->emitter)) {
    y->failed = 1;
    snprintf(y->problem, sizeof y->problem, "cannot write the YAML");
  }
  int failed = y->failed;
  if (failed) err_set(msg, msg_size, -1, "%s", y->problem);
  yaml_emitter_delete(&y->emitter);
  free(y);
  return failed ? -1 : 0;
}

int yaml_out_text_ok(const char *text) {
  yaml_event_t e;
  if (!yaml_scalar_event_initialize(&e, NULL, NULL, (yaml_char_t *)text, (int)strlen(text), 1, 1,
                                    YAML_DOUBLE_QUOTED_SCALAR_STYLE))
    return 0;
  yaml_event_delete(&e);
  return 1;
}
