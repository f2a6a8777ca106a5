/* explorer/study/case_file.c: the one loader of the case files (case_file.h). */
#include "explorer/study/case_file.h"

#include <stdlib.h>
#include <string.h>

cases_status case_file_set_path(char **slot, const char *path, char *msg, size_t size) {
  char *copy = strdup(path);
  if (!copy) return err_set(msg, size, CASES_ERR_NOMEM, "%s: out of memory", path);
  free(*slot);
  *slot = copy;
  return CASES_OK;
}

static void *slot_in(cases_set *set, case_file_slot slot) { return (char *)set + slot.offset; }

/* Moves `slot` from `from` into `to` (whose slot was released). */
static void move_slot(cases_set *to, cases_set *from, case_file_slot slot) {
  memcpy(slot_in(to, slot), slot_in(from, slot), slot.size);
}

cases_status case_file_load(const char *path, const case_file *file, cases_set *set, char *msg, size_t msg_size) {
  cases_set fresh = {0};
  cases_status st = ydoc_parse_file(path, file->parse, &fresh, msg, msg_size);
  if (st == CASES_OK) st = case_file_set_path(slot_in(&fresh, file->path), path, msg, msg_size);
  if (st != CASES_OK) {
    file->release(&fresh);
    return st;
  }
  file->release(set);
  move_slot(set, &fresh, file->path);
  for (size_t i = 0; i < CASE_FILE_MAX_SLOTS && file->slots[i].size > 0; i++) move_slot(set, &fresh, file->slots[i]);
  return CASES_OK;
}
