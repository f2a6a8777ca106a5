/* explorer/sweep/sweep.c: running a study — grid of impacts, conversions, permissible speeds, exports. */
#include "explorer/sweep/sweep.h"
#include "explorer/sweep/sweep_internal.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "base/error.h"
#include "explorer/report/charts.h"
#include "explorer/io/outfile.h"
#include "explorer/report/report.h"
#include "explorer/cli/progress.h"
#include "explorer/study/layout.h"
#include "explorer/sweep/speed_search.h"
#include "explorer/store/hash.h"
#include "explorer/store/store.h"
#include "explorer/report/summary.h"
#include "explorer/study/sweep_plan.h"
#include "physics/conversion.h"
#include "physics/linearity.h"
#include "physics/simulate.h"

#define ERR SWEEP_ERR

void sweep_options_default(sweep_options *o) {
  *o = (sweep_options){.threads = 0, .commit_interval = 0.02, .program_version = "unknown"};
}

int sweep_stop_requested(const sweep_ctx *x) { return x->failed || (x->opt->stop && *x->opt->stop); }

void sweep_set_error(sweep_ctx *x, const char *fmt, const char *detail) {
  if (x->failed) return;
  x->failed = 1;
  snprintf(x->error, ERR, fmt, detail);
}

/* ---- one simulation ---- */

/* The warning names of a result, comma-separated. */
static void warning_names(unsigned bits, char *out, size_t size) {
  out[0] = '\0';
  for (unsigned b = 1; b < (1u << PHYS_WARN_COUNT); b <<= 1)
    if (bits & b) snprintf(out + strlen(out), size - strlen(out), "%s%s", out[0] ? "," : "", phys_warning_name(b));
}

/* The impact row of a result: the features of the analysed trace (the simulation's, or the device's
 * with `trace: device`), and the device's peak beside them. */
static store_impact_row impact_row(const phys_result *r, int device_trace) {
  const phys_trace_features *f = device_trace ? &r->recorded_features : &r->features;
  store_impact_row row = {
      .peak_force_N = f->peak_force,
      .peak_time_s = f->peak_time,
      .contact_start_s = f->contact_start,
      .momentum_Ns = f->momentum,
      .momentum_triangle_Ns = f->momentum_triangle,
      .contact_duration_s = f->contact_duration,
      .energy_error = r->energy_error,
      .sampled_peak_force_N = r->recorded_features.peak_force,
      .dt_s = r->dt,
      .steps = r->steps,
  };
  warning_names(r->warnings, row.warnings, sizeof row.warnings);
  return row;
}

/* Simulates combination c at speed v in world w into *r. Returns the physics status, with msg. */
static phys_status simulate(const sweep_ctx *x, phys_world *w, const cases_combination *c, double v,
                            phys_result *r, char *msg, size_t size) {
  size_t k = (size_t)(c - x->plan.combs);
  phys_model model;
  sweep_plan_model(&x->plan, k, v, &model);
  return phys_simulate(w, &model, &x->plan.setups[k].options, &x->plan.setups[k].device, r, msg, size);
}

/* The impact row of a scenario the physics rejects (e.g. a study's dt too coarse for its stiffness):
 * stored with the reason, so the sweep goes on and the report shows it. */
static store_impact_row rejected_row(const char *why) {
  store_impact_row row = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, "", NAN, 0};
  snprintf(row.warnings, sizeof row.warnings, "rejected: %.100s", why);
  return row;
}

/* ---- the grid: every scenario, one transaction each ---- */

/* Stores the impacts of the finished points x->pending[0..n) (their scenarios are stored with the plan)
 * in one transaction and marks them done. Returns 0 or -1 with x->error. */
static int flush_points(sweep_ctx *x) {
  char msg[ERR - 64] = "";
  int ok = x->pending_count == 0 || store_begin(x->db, msg, sizeof msg) == STORE_OK;
  for (size_t k = 0; ok && k < x->pending_count; k++) {
    size_t i = x->pending[k];
    ok = store_insert_impact(x->db, x->plan.points[i].key, &x->plan.points[i].impact, NULL, msg, sizeof msg) ==
         STORE_OK;
  }
  if (ok && x->pending_count) ok = store_commit(x->db, msg, sizeof msg) == STORE_OK;
  if (!ok) {
    store_rollback(x->db, NULL, 0);
    sweep_set_error(x, "results store: %s", msg);
    return -1;
  }
  for (size_t k = 0; k < x->pending_count; k++) x->plan.points[x->pending[k]].done = 1;
  x->computed += x->pending_count;
  x->pending_count = 0;
  x->last_commit = progress_now();
  return 0;
}

/* Marks the points the store holds already as done (resume). Returns the number of points to run. */
static size_t resume(sweep_ctx *x, size_t *todo) {
  store_key_set keys = {0};
  char msg[ERR - 64];
  if (store_load_done_keys(x->db, &keys, msg, sizeof msg) != STORE_OK) sweep_set_error(x, "results store: %s", msg);
  size_t n = 0;
  for (size_t i = 0; i < x->plan.point_count_total; i++) {
    sweep_point *pt = &x->plan.points[i];
    bool found = false;
    if (!x->failed && store_key_set_contains(&keys, pt->key) &&
        store_get_impact(x->db, pt->key, &pt->impact, &found, msg, sizeof msg) == STORE_OK && found)
      pt->done = 1;
    else
      todo[n++] = i;
  }
  store_key_set_free(&keys);
  return n;
}

void sweep_record_plan(sweep_ctx *x) {
  char msg[ERR - 64];
  int rc = sweep_plan_record(&x->plan, x->db, msg, sizeof msg);
#pragma omp critical(sweep_store)
  {
    if (rc != 0) sweep_set_error(x, "results store: %s", msg);
    x->recorded = rc == 0;
  }
}

phys_status sweep_simulate_point(const sweep_ctx *x, phys_world *w, phys_result *r, size_t i, store_impact_row *row,
                                 char *msg, size_t size) {
  const sweep_point *pt = &x->plan.points[i];
  phys_status st = simulate(x, w, &x->plan.combs[pt->comb], pt->speed, r, msg, size);
  if (st == PHYS_OK) *row = impact_row(r, x->study->options.device_trace);
  else if (st == PHYS_ERR_INVALID) *row = rejected_row(msg);
  return st;
}

void sweep_point_finished(sweep_ctx *x, size_t i, const store_impact_row *row, int rejected) {
  if (x->failed) return;
  x->plan.points[i].impact = *row;
  x->pending[x->pending_count++] = i;
  if (x->recorded && progress_now() - x->last_commit >= x->opt->commit_interval) flush_points(x);
  x->rejected += rejected != 0;
  x->simulations++;
  progress_step(&x->bar, 1);
}

/* The impacts of todo[0..n) on this process's threads, the plan recorded meanwhile by one of them. */
static void run_grid_here(sweep_ctx *x, const size_t *todo, size_t n) {
#pragma omp parallel num_threads(x->threads)
  {
    char msg[ERR - 64];
    phys_world *w = phys_world_create(msg, sizeof msg);
    phys_result r = {0};
    if (!w) {
#pragma omp critical(sweep_store)
      sweep_set_error(x, "cannot create a physics world: %s", msg);
    }
#pragma omp single nowait
    sweep_record_plan(x);
#pragma omp for schedule(dynamic, 1)
    for (long k = 0; k < (long)n; k++) {
      if (sweep_stop_requested(x) || !w) continue;
      store_impact_row row;
      phys_status st = sweep_simulate_point(x, w, &r, todo[k], &row, msg, sizeof msg);
#pragma omp critical(sweep_store)
      {
        if (st != PHYS_OK && st != PHYS_ERR_INVALID) sweep_set_error(x, "simulation failed: %s", msg);
        sweep_point_finished(x, todo[k], &row, st != PHYS_OK);
      }
    }
    phys_result_free(&r);
    phys_world_free(w);
  }
}

static void run_grid(sweep_ctx *x, const size_t *todo, size_t n) {
  progress_start(&x->bar, x->study->name, "impacts", n, x->opt->progress);
  if (x->opt->cluster) sweep_mpi_grid(x->opt->cluster, x, todo, n);
  else run_grid_here(x, todo, n);
  if (x->recorded) flush_points(x); /* what finished before a stop request or the end */
  progress_end(&x->bar);
}

/* ---- conversions of free scenarios (seed Eqs. 2.1, 6.6, 6.7) ---- */

/* Stores the conversions in one transaction; returns 0, or -1 with msg. */
static int store_conversions(sweep_ctx *x, char *msg, size_t size) {
  if (store_begin(x->db, msg, size) != STORE_OK) return -1;
  store_status st = STORE_OK;
  for (size_t i = 0; i < x->plan.point_count_total && st == STORE_OK; i++) {
    const sweep_point *pt = &x->plan.points[i];
    store_conversion_row row;
    if (sweep_plan_conversion(&x->plan, i, &row) != 0) continue;
    st = store_insert_conversion(x->db, pt->key, x->plan.points[pt->fixed_point].key, &row, NULL, msg, size);
  }
  if (st == STORE_OK && store_commit(x->db, msg, size) == STORE_OK) return 0;
  store_rollback(x->db, NULL, 0);
  return -1;
}

/* The conversions and results.csv, which need the impacts only: one thread writes them while the others
 * search the permissible speeds (the search reads the plan, not the store). */
void sweep_store_results(sweep_ctx *x, const char *dir) {
  char msg[ERR - 64];
  const char *fmt = "results store: %s";
  int rc = store_conversions(x, msg, sizeof msg);
  if (rc == 0) fmt = "%s", rc = summary_write_results(x->db, dir, msg, sizeof msg);
  if (rc != 0) {
#pragma omp critical(sweep_store)
    sweep_set_error(x, fmt, msg);
  }
}

/* ---- permissible speeds ---- */

const char *const sweep_speed_notes[] = {"ISO/TS 15066 permits no transient contact with this body area",
                                         "the force stays below the limit up to 5 m/s", "the root finding failed",
                                         NULL};

typedef struct {
  const sweep_ctx *x;
  phys_world *world;
  phys_result result;
  const cases_combination *sim;  /* the combination simulated: the fixed one for conversions */
  store_method method;
  double human_mass;             /* m_H of the conversions [kg] */
  long simulations;
} speed_eval;

static double eval_force(void *context, double v, int *ok) {
  speed_eval *e = context;
  e->simulations++;
  *ok = simulate(e->x, e->world, e->sim, v, &e->result, NULL, 0) == PHYS_OK;
  const phys_trace_features *f =
      e->x->study->options.device_trace ? &e->result.recorded_features : &e->result.features;
  if (!*ok || e->method == STORE_METHOD_FIXED || e->method == STORE_METHOD_FREE) return f->peak_force;
  phys_conversion c;
  *ok = phys_convert(f->peak_force, f->momentum, f->momentum_triangle, v, e->human_mass, NULL, &c, NULL, 0) ==
        PHYS_OK;
  return e->method == STORE_METHOD_CONVERTED ? c.free_peak_force : c.free_peak_force_triangle;
}

/* Annex A (A.6) with the body region's K, the free mass as m_H and m_R = M/2 + payload. */
static double iso_speed(const cases_combination *c, double limit) {
  double m_r = phys_iso_robot_mass(c->robot->moving_mass, c->payload->mass);
  return phys_iso_speed_for_force(limit, c->body_area->region->spring_stiffness, c->free_mass, m_r);
}

/* 1 when combination c's runs scale exactly with the speed (physics/linearity.h): one simulated point gives
 * its permissible speed. */
static int linear_in_speed(const sweep_ctx *x, size_t c) {
  const scenario_setup *s = &x->plan.setups[c];
  const phys_device *analysed = x->study->options.device_trace ? &s->device : NULL;
  return phys_model_is_linear_in_speed(&s->model, &s->options, analysed, NULL);
}

static void solve_task(speed_eval *e, speed_task *t) {
  const sweep_plan *p = &e->x->plan;
  const cases_combination *c = &p->combs[t->comb];
  double limit = cases_transient_force_limit(c->body_area);
  t->speed = NAN;
  t->note = NULL;
  t->solved = 1;
  if (!(limit > 0)) {
    t->note = sweep_speed_notes[0];
    return;
  }
  if (t->method == STORE_METHOD_ISO_ANNEX_A) {
    t->speed = iso_speed(c, limit);
    return;
  }
  size_t grid_comb = t->method == STORE_METHOD_FIXED || t->method == STORE_METHOD_FREE ? t->comb : p->fixed_comb[t->comb];
  size_t n = p->point_count[t->comb], first = p->first_point[t->comb], m = 0;
  double *vs = malloc(n * sizeof *vs), *fs = malloc(n * sizeof *fs);
  for (size_t k = 0; vs && fs && k < n; k++) {
    double f = sweep_plan_force(p, first + k, t->method);
    if (isfinite(f)) vs[m] = p->points[first + k].speed, fs[m++] = f;
  }
  e->sim = &p->combs[grid_comb];
  e->method = t->method;
  e->human_mass = c->free_mass;
  speed_search_options o;
  speed_search_options_default(&o);
  o.linear = linear_in_speed(e->x, grid_comb);
  double v;
  speed_search_status st = speed_search(eval_force, e, limit, vs, fs, m, &o, &v, NULL);
  if (st == SPEED_FOUND) t->speed = v;
  else t->note = sweep_speed_notes[st == SPEED_ABOVE_MAX ? 1 : 2];
  free(vs);
  free(fs);
}

void sweep_solve_task(const sweep_ctx *x, phys_world *w, phys_result *r, speed_task *t, long *simulations) {
  speed_eval e = {.x = x, .world = w, .result = *r};
  solve_task(&e, t);
  *r = e.result; /* its buffers, grown by the simulations, stay with the caller */
  *simulations += e.simulations;
}

/* The tasks: each combination's methods (sweep_plan_methods). */
static size_t list_tasks(const sweep_plan *p, speed_task *tasks) {
  size_t n = 0;
  for (size_t c = 0; c < p->comb_count; c++) {
    store_method methods[STORE_METHOD_COUNT];
    size_t count = sweep_plan_methods(p, c, methods);
    for (size_t m = 0; m < count; m++) tasks[n++] = (speed_task){c, methods[m], NAN, NULL, 0};
  }
  return n;
}

static void store_speed(sweep_ctx *x, const speed_task *t) {
  const sweep_plan *p = &x->plan;
  const cases_campaign *cp = p->combs[t->comb].campaign;
  char msg[ERR - 64];
  /* above the fastest speed studied: found by simulating beyond the study's speeds or in proportion (a model
   * linear in v); not Annex A's formula */
  int extrapolated = t->method == STORE_METHOD_ISO_ANNEX_A ? -1 : t->speed > sweep_plan_top_speed(p, t->comb);
  store_speed_row row = {.speeds_key = p->speeds_keys[t->comb],
                         .config_key = p->config_keys[t->comb],
                         .method = t->method,
                         .permissible_speed_mm_s = t->speed * 1e3,
                         .extrapolated = extrapolated,
                         .note = t->note,
                         .force_limit_N = cases_transient_force_limit(p->combs[t->comb].body_area),
                         .speed_from_mm_s = cp->speed_from * 1e3,
                         .speed_to_mm_s = cp->speed_to * 1e3,
                         .speed_step_mm_s = cp->speed_step * 1e3};
  if (store_put_speed(x->db, &row, NULL, msg, sizeof msg) != STORE_OK) sweep_set_error(x, "results store: %s", msg);
}

/* Stores the solved tasks' speeds in one transaction (derived values: a lost batch is recomputed). */
static void store_speeds(sweep_ctx *x, const speed_task *tasks, size_t n) {
  char msg[ERR - 64];
  if (store_begin(x->db, msg, sizeof msg) != STORE_OK) {
    sweep_set_error(x, "results store: %s", msg);
    return;
  }
  for (size_t i = 0; i < n && !x->failed; i++)
    if (tasks[i].solved) store_speed(x, &tasks[i]);
  if (x->failed || store_commit(x->db, msg, sizeof msg) != STORE_OK) {
    store_rollback(x->db, NULL, 0);
    sweep_set_error(x, "results store: %s", msg);
  }
}

/* 1 when the store has this task's speed already (a resumed run). */
static int speed_stored(sweep_ctx *x, const speed_task *t) {
  double v;
  bool found = false;
  store_get_speed(x->db, x->plan.speeds_keys[t->comb], t->method, &v, NULL, 0, &found, NULL, 0);
  return found;
}

/* The searches tasks[0..m) on this process's threads, the conversions and results.csv written meanwhile by
 * one of them. */
static void run_speeds_here(sweep_ctx *x, speed_task *tasks, size_t m, const char *dir) {
#pragma omp parallel num_threads(x->threads)
  {
    speed_eval e = {.x = x, .world = phys_world_create(NULL, 0)};
#pragma omp single nowait
    sweep_store_results(x, dir);
#pragma omp for schedule(dynamic, 1)
    for (long k = 0; k < (long)m; k++) {
      if (sweep_stop_requested(x) || !e.world) continue;
      solve_task(&e, &tasks[k]);
#pragma omp critical(sweep_store)
      progress_step(&x->bar, 1);
    }
#pragma omp critical(sweep_store)
    x->simulations += (size_t)e.simulations;
    phys_result_free(&e.result);
    phys_world_free(e.world);
  }
}

static void run_speeds(sweep_ctx *x, const char *dir) {
  speed_task *tasks = malloc((STORE_METHOD_COUNT * x->plan.comb_count + 1) * sizeof *tasks);
  if (!tasks) {
    sweep_set_error(x, "%s", "out of memory");
    return;
  }
  size_t n = list_tasks(&x->plan, tasks), m = 0;
  for (size_t i = 0; i < n; i++)
    if (!speed_stored(x, &tasks[i])) tasks[m++] = tasks[i];
  if (x->opt->merge_from && m) {
    snprintf(x->error, sizeof x->error, "%s: %zu of its permissible speeds are in none of the stores merged (a "
             "shard not finished?)", x->study->name, m);
    x->failed = 1;
  }
  progress_start(&x->bar, x->study->name, "permissible speeds", m, x->opt->progress);
  if (x->opt->cluster) sweep_mpi_speeds(x->opt->cluster, x, tasks, m, dir);
  else run_speeds_here(x, tasks, m, dir);
  progress_end(&x->bar);
  if (!x->failed) store_speeds(x, tasks, m);
  free(tasks);
}

/* ---- the run ---- */

/* "sha256:HEX" of the file `path`, "" when there is none or it cannot be read. */
static void file_hash(const char *path, char out[80]) {
  store_hash h;
  char hex[STORE_HASH_HEX_SIZE];
  store_hash_init(&h);
  out[0] = '\0';
  if (path && *path && store_hash_add_file(&h, path) == 0) {
    store_hash_hex(&h, hex);
    snprintf(out, 80, "sha256:%s", hex);
  }
}

/* "sha256:HEX" of the case files' contents: each file's name and hash, in the order they load, then the URDF
 * files robots.yaml names (a robot's data is in them); "" without a cases set. */
static void cases_hash(const cases_set *set, char out[80]) {
  const char *paths[4] = {NULL, NULL, NULL, NULL};
  if (set) paths[0] = set->body_areas_path, paths[1] = set->materials_path, paths[2] = set->devices_path,
           paths[3] = set->robots_path;
  store_hash h;
  char hex[STORE_HASH_HEX_SIZE], one[80];
  store_hash_init(&h);
  out[0] = '\0';
  for (int i = 0; set && i < 4; i++) {
    const char *slash = paths[i] ? strrchr(paths[i], '/') : NULL;
    file_hash(paths[i], one);
    store_hash_add_text(&h, slash ? slash + 1 : paths[i] ? paths[i] : "");
    store_hash_add_text(&h, " ");
    store_hash_add_text(&h, one);
    store_hash_add_text(&h, "\n");
  }
  if (!set) return;
  for (size_t i = 0; i < set->robot_count; i++) {
    const cases_kinematics *k = &set->robots[i].kinematics;
    if (!k->has_urdf_file) continue;
    const char *slash = strrchr(k->urdf_path, '/');
    file_hash(k->urdf_path, one);
    store_hash_add_text(&h, slash ? slash + 1 : k->urdf_path);
    store_hash_add_text(&h, " ");
    store_hash_add_text(&h, one);
    store_hash_add_text(&h, "\n");
  }
  store_hash_hex(&h, hex);
  snprintf(out, 80, "sha256:%s", hex);
}

/* The run's record: study (its absolute path when it resolves), case files, program, command. */
static store_run_info run_info(const sweep_ctx *x, char study[80], char cases[80], char path[PATH_MAX]) {
  const cases_set *set = x->opt->cases;
  file_hash(x->opt->study_path, study);
  cases_hash(set, cases);
  if (!x->opt->study_path || !realpath(x->opt->study_path, path))
    snprintf(path, PATH_MAX, "%s", x->opt->study_path ? x->opt->study_path : "");
  return (store_run_info){.study_name = x->study->name,
                          .study_path = path,
                          .study_hash = study,
                          .cases_dir = set && set->dir ? set->dir : "",
                          .cases_hash = cases,
                          .program_version = x->opt->program_version,
                          .command_line = x->opt->command_line ? x->opt->command_line : "",
                          .physics_version = SCENARIO_PHYSICS_VERSION,
                          .threads = x->opt->cluster ? sweep_mpi_threads(x->opt->cluster) : x->threads};
}

/* Opens (or starts afresh) the store in the output folder and records the run (its plan: run_grid). */
static int open_store(sweep_ctx *x, const char *dir, int64_t *run_id) {
  char path[1200], msg[ERR - 64], study[80], cases[80], study_path[PATH_MAX];
  layout_path(dir, LAYOUT_STORE, path, sizeof path);
  store_options so;
  store_options_default(&so);
  so.replace_unusable = x->opt->fresh; /* --fresh starts over even from a damaged or older store */
  if (store_open_options(path, &so, &x->db, msg, sizeof msg) != STORE_OK) {
    sweep_set_error(x, "%s", msg);
    return -1;
  }
  store_run_info info = run_info(x, study, cases, study_path);
  if ((x->opt->fresh && store_reset(x->db, msg, sizeof msg) != STORE_OK) ||
      store_run_start(x->db, &info, run_id, msg, sizeof msg) != STORE_OK) {
    sweep_set_error(x, "results store: %s", msg);
    return -1;
  }
  return 0;
}

static int draw(sweep_ctx *x, const char *dir, const stables *tables, sweep_report *rep);

/* Grid, conversions, speeds, exports and charts; stops early on an error or a stop request, leaving
 * x->phase at the phase it stopped in (SWEEP_PHASE_DONE when all ran). */
static void run_phases(sweep_ctx *x, const char *dir, sweep_report *rep) {
  x->phase = SWEEP_PHASE_IMPACTS;
  size_t *todo = malloc((x->plan.point_count_total + 1) * sizeof *todo);
  if (!todo) {
    sweep_set_error(x, "%s", "out of memory");
    return;
  }
  size_t n = resume(x, todo);
  x->pending = malloc((n + 1) * sizeof *x->pending);
  x->last_commit = progress_now();
  if (!x->pending) sweep_set_error(x, "%s", "out of memory");
  rep->resumed = x->plan.point_count_total - n;
  if (x->opt->merge_from && n) {
    snprintf(x->error, sizeof x->error, "%s: %zu of its %zu scenarios are in none of the stores merged (a shard "
             "missing, or not finished?)", x->study->name, n, x->plan.point_count_total);
    x->failed = 1;
  }
  if (!x->failed) run_grid(x, todo, n);
  free(todo);
  free(x->pending);
  if (sweep_stop_requested(x)) return;
  x->phase = SWEEP_PHASE_SPEEDS;
  run_speeds(x, dir);
  if (sweep_stop_requested(x)) return;
  /* every number is stored: the run is finished, and its exports and report say so (a stop during the
   * charts records it as interrupted again: run_one) */
  char msg[ERR - 64];
  if (store_run_finish(x->db, x->run_id, STORE_RUN_FINISHED, msg, sizeof msg) != STORE_OK) {
    sweep_set_error(x, "results store: %s", msg);
    return;
  }
  x->finished = 1;
  x->phase = SWEEP_PHASE_EXPORTS;
  /* an uncertainty study's tables, summed up from the store once for the exports, the charts and the report */
  stables tables;
  if (stables_compute(&x->plan, x->db, &tables, msg, sizeof msg) != 0) {
    sweep_set_error(x, "%s", msg);
    return;
  }
  if (summary_write(x->db, x->study, &x->plan, &tables, dir, msg, sizeof msg) != 0) sweep_set_error(x, "%s", msg);
  if (!sweep_stop_requested(x)) {
    x->phase = SWEEP_PHASE_CHARTS;
    /* an earlier run's report (of other numbers, maybe) would sit beside charts half redrawn after a stop */
    if (!x->opt->no_charts && layout_path(dir, LAYOUT_REPORT, msg, sizeof msg) == 0) remove(msg);
    if (x->opt->no_charts || draw(x, dir, &tables, rep)) x->phase = SWEEP_PHASE_DONE;
  }
  stables_free(&tables);
}

/* Steps the charts' progress: charts_sweep_options.on_chart. */
static void chart_drawn(void *context) { progress_step(&((sweep_ctx *)context)->bar, 1); }

/* The charts (charts/) and report.html of the finished sweep, each chart started only while no stop is
 * asked. Returns 1 when all are written, 0 when a stop request or an error cut it short. */
static int draw(sweep_ctx *x, const char *dir, const stables *tables, sweep_report *rep) {
  static const double m_h[2] = {1, 80}, m_r[2] = {1, 60}, v[2] = {0.05, 0.65}, p[2] = {0.5, 20};
  char msg[ERR - 64], charts[1100];
  charts_sweep_options co;
  charts_sweep_options_default(&co);
  co.threads = x->threads;
  if (x->opt->chart_formats) co.formats = x->opt->chart_formats;
  co.stop = x->opt->stop;
  co.on_chart = chart_drawn;
  co.context = x;
  co.p_map = &tables->p_map;
  x->chart_total = charts_sweep_count(&x->plan, &co) + 2; /* and the two sensitivity maps */
  snprintf(charts, sizeof charts, "%s/charts", dir);
  progress_start(&x->bar, x->study->name, "charts", x->chart_total, x->opt->progress);
  int rc = charts_write_sweep(&x->plan, x->db, dir, &co, &rep->charts, msg, sizeof msg), done = 0;
  if (rc == 0 && !sweep_stop_requested(x)) {
    rc = charts_write_sensitivity(charts, m_h, m_r, v, p, co.formats, msg, sizeof msg);
    if (rc == 0) rep->charts += 2;
    progress_step(&x->bar, 2);
    size_t sobol = 0; /* an uncertainty study's Saltelli design: a chart per set-up */
    if (rc == 0) rc = charts_write_sobol(&x->plan, &tables->sobol, dir, co.formats, &sobol, msg, sizeof msg);
    rep->charts += sobol;
  }
  progress_end(&x->bar);
  if (rc == 0 && !sweep_stop_requested(x)) {
    rc = report_write(&x->plan, x->db, x->study, tables, dir, msg, sizeof msg);
    done = rc == 0;
  }
  if (rc != 0) sweep_set_error(x, "%s", msg);
  return done;
}

/* Removes the temporary files that a killed run left in the output folder dir and its charts/. */
static void remove_leftovers(const char *dir) {
  char charts[1100];
  outfile_remove_leftovers(dir);
  if (layout_chart_path(dir, "", charts, sizeof charts) == 0) outfile_remove_leftovers(charts);
}

/* merge: copies the rows of the stores of options.merge_from (their subfolder of companion `study` when
 * `parent` is not NULL) into the run's store. Returns 0 or -1 with x->error. */
static int import_stores(sweep_ctx *x, const cases_study *parent) {
  char dir[1100], path[1200], msg[ERR - 64];
  for (size_t k = 0; k < x->opt->merge_count; k++) {
    if (parent) layout_companion_dir(x->opt->merge_from[k], x->study, dir, sizeof dir);
    else snprintf(dir, sizeof dir, "%s", x->opt->merge_from[k]);
    layout_path(dir, LAYOUT_STORE, path, sizeof path);
    if (store_import(x->db, path, msg, sizeof msg) != STORE_OK) {
      sweep_set_error(x, "merge: %s", msg);
      return -1;
    }
  }
  return 0;
}

/* Runs one study (not its companions: `parent` is the study of a companion, NULL for the study) into its
 * folder. */
static int run_one(const cases_study *study, const cases_study *parent, const sweep_options *o, sweep_report *rep,
                   char *msg, size_t size) {
  memset(rep, 0, sizeof *rep);
  double start = progress_now();
  sweep_ctx x = {.study = study, .opt = o, .threads = o->threads > 0 ? o->threads : omp_get_num_procs()};
  const char *dir = o->output_dir ? o->output_dir : study->options.output;
  snprintf(rep->output_dir, sizeof rep->output_dir, "%s", dir);
  if (sweep_plan_build_shard(study, (size_t)o->shard_index, (size_t)o->shard_count, &x.plan, msg, size) != 0) return 1;
  if (o->cluster) sweep_mpi_begin_study(o->cluster, study->name, &x.plan);
  rep->scenarios = x.plan.point_count_total;
  remove_leftovers(dir);
  if (open_store(&x, dir, &x.run_id) == 0 && (!o->merge_from || import_stores(&x, parent) == 0))
    run_phases(&x, dir, rep);
  rep->interrupted = !x.failed && x.phase != SWEEP_PHASE_DONE && o->stop && *o->stop;
  if (rep->interrupted)
    rep->stopped = (sweep_stop){study->name, x.phase, rep->scenarios, rep->resumed + x.computed, rep->charts,
                                x.chart_total};
  if (x.db && x.run_id > 0 && (x.failed || !x.finished || rep->interrupted)) {
    store_run_status status = x.failed ? STORE_RUN_FAILED : rep->interrupted ? STORE_RUN_INTERRUPTED : STORE_RUN_FINISHED;
    store_run_finish(x.db, x.run_id, status, NULL, 0);
  }
  store_close(x.db, NULL, 0);
  rep->computed = x.computed;
  rep->rejected = x.rejected;
  rep->simulations = x.simulations;
  rep->seconds = progress_now() - start;
  sweep_plan_free(&x.plan);
  if (x.failed) snprintf(msg, size, "%s", x.error);
  return x.failed ? 1 : 0;
}

/* Prefixes msg with the companion's name; returns 1. */
static int companion_failed(const cases_study *companion, char *msg, size_t size) {
  char why[ERR];
  snprintf(why, sizeof why, "%s", msg);
  snprintf(msg, size, "companion study %s: %s", companion->name, why);
  return 1;
}

/* Adds what one run did (a companion's when `companion`) to the totals. */
static void add_report(sweep_report *total, const sweep_report *part, int companion) {
  total->scenarios += part->scenarios;
  total->computed += part->computed;
  total->resumed += part->resumed;
  total->rejected += part->rejected;
  total->simulations += part->simulations;
  if (companion) total->companion_charts += part->charts;
  else total->charts += part->charts;
  if (part->interrupted) total->stopped = part->stopped;
  total->interrupted |= part->interrupted;
}

/* Creates the output folder `dir` if missing, checks that it can be written, and takes its lock (one
 * sweep per folder). Returns 0, or 1 with one line in msg. */
static int prepare_folder(const char *dir, store_lock **lock, char *msg, size_t size) {
  char path[1200], why[ERR - 64];
  if (outfile_make_dirs(dir) != 0)
    return err_set(msg, size, 1, "cannot create the output folder %s: %s", dir, strerror(errno));
  /* the store, its journal and the exports all go there: say so now, not as an SQLite open error */
  if (access(dir, W_OK) != 0) return err_set(msg, size, 1, "cannot write in the output folder %s: %s", dir, strerror(errno));
  layout_path(dir, LAYOUT_LOCK, path, sizeof path);
  store_status st = store_lock_take(path, lock, why, sizeof why);
  if (st == STORE_ERR_BUSY)
    return err_set(msg, size, 1, "the output folder %s is in use by another sweep (%s): wait for it to end, or use "
                   "another --output", dir, why);
  return st == STORE_OK ? 0 : err_set(msg, size, 1, "%s", why);
}

/* Takes the locks of the study's folder and its companions' (locks[0..1 + companions)), before anything
 * runs, so that a second sweep into the same folder stops at once. Returns 0, or 1 with msg (none held). */
static int lock_folders(const cases_study *study, const char *dir, store_lock **locks, char *msg, size_t size) {
  char sub[1100];
  int rc = prepare_folder(dir, &locks[0], msg, size);
  for (size_t i = 0; rc == 0 && i < study->companion_count; i++) {
    layout_companion_dir(dir, &study->companions[i], sub, sizeof sub);
    if ((rc = prepare_folder(sub, &locks[i + 1], msg, size)) != 0) companion_failed(&study->companions[i], msg, size);
  }
  if (rc != 0)
    for (size_t i = 0; i <= study->companion_count; i++) store_lock_release(locks[i]), locks[i] = NULL;
  return rc;
}

/* The study's companions, then the study itself (the locks are held). */
static int run_all(const cases_study *study, const sweep_options *o, const char *dir, sweep_report *rep, char *msg,
                   size_t size) {
  sweep_report part;
  char sub[1100];
  /* Companions first: the study's report shows their results. */
  for (size_t i = 0; i < study->companion_count && !rep->interrupted; i++) {
    sweep_options co = *o;
    layout_companion_dir(dir, &study->companions[i], sub, sizeof sub);
    co.output_dir = sub;
    co.study_path = study->companions[i].path;
    if (run_one(&study->companions[i], study, &co, &part, msg, size) != 0)
      return companion_failed(&study->companions[i], msg, size);
    add_report(rep, &part, 1);
  }
  if (!rep->interrupted) {
    if (run_one(study, NULL, o, &part, msg, size) != 0) return 1;
    add_report(rep, &part, 0);
  }
  return 0;
}

int sweep_run(const cases_study *study, const sweep_options *o, sweep_report *report, char *msg, size_t size) {
  sweep_report local;
  sweep_report *rep = report ? report : &local;
  double start = progress_now();
  const char *dir = o->output_dir ? o->output_dir : study->options.output;
  memset(rep, 0, sizeof *rep);
  store_lock **locks = calloc(study->companion_count + 1, sizeof *locks);
  if (!locks) return err_set(msg, size, 1, "out of memory");
  int rc = lock_folders(study, dir, locks, msg, size);
  if (rc == 0) rc = run_all(study, o, dir, rep, msg, size);
  for (size_t i = 0; i <= study->companion_count; i++) store_lock_release(locks[i]);
  free(locks);
  snprintf(rep->output_dir, sizeof rep->output_dir, "%s", dir);
  rep->seconds = progress_now() - start;
  return rc;
}

static int redraw_one(const cases_study *study, const char *dir, int threads, int chart_formats, size_t *charts,
                      char *msg, size_t size) {
  sweep_options o;
  sweep_options_default(&o);
  o.chart_formats = chart_formats;
  sweep_ctx x = {.study = study, .opt = &o, .threads = threads > 0 ? threads : omp_get_num_procs()};
  sweep_report rep = {0};
  char path[1200], why[ERR - 64];
  layout_path(dir, LAYOUT_STORE, path, sizeof path);
  size_t *todo = NULL;
  if (sweep_plan_build(study, &x.plan, why, sizeof why) != 0) {
    sweep_set_error(&x, "%s", why);
  } else if (!(todo = malloc((x.plan.point_count_total + 1) * sizeof *todo))) {
    sweep_set_error(&x, "%s", "out of memory");
  } else if (store_open_readonly(path, &x.db, why, sizeof why) != STORE_OK) {
    sweep_set_error(&x, "%s", why);
  } else {
    resume(&x, todo);
    remove_leftovers(dir);
    stables tables;
    if (!x.failed && stables_compute(&x.plan, x.db, &tables, why, sizeof why) != 0) sweep_set_error(&x, "%s", why);
    else if (!x.failed) draw(&x, dir, &tables, &rep), stables_free(&tables);
  }
  free(todo);
  store_close(x.db, NULL, 0);
  sweep_plan_free(&x.plan);
  if (charts) *charts = rep.charts;
  if (x.failed) snprintf(msg, size, "%s", x.error);
  return x.failed ? 1 : 0;
}

int sweep_redraw(const cases_study *study, const char *dir, int threads, int chart_formats, size_t *charts,
                 size_t *companion_charts,
                 char *msg, size_t size) {
  size_t total = 0, n = 0;
  char sub[1100];
  for (size_t i = 0; i < study->companion_count; i++) {
    layout_companion_dir(dir, &study->companions[i], sub, sizeof sub);
    if (redraw_one(&study->companions[i], sub, threads, chart_formats, &n, msg, size) != 0)
      return companion_failed(&study->companions[i], msg, size);
    total += n;
  }
  n = 0;
  int rc = redraw_one(study, dir, threads, chart_formats, &n, msg, size);
  if (charts) *charts = n;
  if (companion_charts) *companion_charts = total;
  return rc;
}
