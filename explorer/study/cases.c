/* explorer/study/cases.c: a whole cases/ directory - the four case files in order, their links, then every
 * study of studies/ - and freeing it. The files themselves are read by cases_body.c, cases_device.c,
 * cases_robot.c (through case_file.c) and study.c. */
#include "explorer/study/cases.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "explorer/study/case_file.h"

#ifndef PFMD_CASES_DIR
#define PFMD_CASES_DIR "cases" /* the build sets the source tree's cases/; this is a last resort */
#endif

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

/* A case file of a cases/ directory: its name, its loader, and what frees its part of a set. */
typedef struct {
  const char *name;
  cases_status (*load)(const char *path, cases_set *set, char *msg, size_t msg_size);
  void (*release)(cases_set *set);
} dir_file;

/* In the order they are loaded: body areas before the materials they are linked to. */
static const dir_file CASE_FILES[] = {
    {"body_areas.yaml", cases_load_body_areas, cases_free_body_areas},
    {"materials.yaml", cases_load_materials, cases_free_materials},
    {"devices.yaml", cases_load_devices, cases_free_devices},
    {"robots.yaml", cases_load_robots, cases_free_robots},
};
#define CASE_FILE_COUNT (sizeof CASE_FILES / sizeof CASE_FILES[0])

/* Loads dir/FILE into set. */
static cases_status load_part(const char *dir, const dir_file *file, cases_set *set, char *msg, size_t size) {
  char *path = path_join(dir, file->name);
  if (!path) return err_set(msg, size, CASES_ERR_NOMEM, "out of memory");
  cases_status st = file->load(path, set, msg, size);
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
  YDOC_TRY(case_file_set_path(&s->dir, dir, msg, size));
  for (size_t i = 0; i < CASE_FILE_COUNT; i++) YDOC_TRY(load_part(dir, &CASE_FILES[i], s, msg, size));
  YDOC_TRY(cases_link(s, msg, size));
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

void cases_free(cases_set *set) {
  if (!set) return;
  free(set->dir);
  for (size_t i = 0; i < CASE_FILE_COUNT; i++) CASE_FILES[i].release(set);
  for (size_t i = 0; set->studies && i < set->study_count; i++) cases_study_free(&set->studies[i]);
  free(set->studies);
  memset(set, 0, sizeof *set);
}

const cases_study *cases_find_study(const cases_set *set, const char *name) {
  for (size_t i = 0; name && i < set->study_count; i++)
    if (strcasecmp(set->studies[i].name, name) == 0) return &set->studies[i];
  return NULL;
}
