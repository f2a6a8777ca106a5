/* explorer/commands/fit_material.c: the fitted pad as a cases/materials.yaml file (fit_material.h): its
 * origin in comments, the material through libyaml's emitter (explorer/io/yaml_out.h), so that a name with
 * ": ", '#' or a line break reads back as that name instead of adding keys. */
#include "explorer/commands/fit_material.h"

#include <math.h>
#include <stdio.h>
#include <time.h>

#include "base/version.h"
#include "explorer/cli/cli.h"
#include "explorer/commands/fit_report.h"
#include "explorer/io/outfile.h"
#include "explorer/io/yaml_out.h"

/* Value and standard error [SI] of model parameter i: the estimate, or the fixed value (error NAN). */
static void value_of(const fitcmd_run *run, int i, double *value, double *std_error, int *fitted) {
  *value = run->result.values[i];
  *std_error = NAN;
  *fitted = 0;
  for (size_t v = 0; v < run->result.count; v++)
    if (run->result.estimates[v].model_index == i) *std_error = run->result.estimates[v].std_error, *fitted = 1;
}

/* A Hunt-Crossley pad as fitted and as materials.yaml takes it: F = F1 (d / 1 mm)^n (1 + alpha d'), with
 * F1 [N], n and alpha [s/m] and their standard errors (NAN when fixed). */
typedef struct {
  double force_at_1mm, exponent, alpha;
  double force_at_1mm_se, exponent_se, alpha_se;
} hc_material;

static hc_material hunt_crossley_of(const fitcmd_run *run) {
  hc_material m;
  int fitted;
  value_of(run, FORWARD_PAD_STIFFNESS, &m.force_at_1mm, &m.force_at_1mm_se, &fitted);
  value_of(run, FORWARD_PAD_EXPONENT, &m.exponent, &m.exponent_se, &fitted);
  value_of(run, FORWARD_PAD_DAMPING, &m.alpha, &m.alpha_se, &fitted);
  return m;
}

/* Writes text into a comment line: control characters (a line break would end the comment) as '?'. */
static void comment_text(FILE *fp, const char *text) {
  for (const unsigned char *p = (const unsigned char *)text; *p; p++) fputc(*p < 0x20 || *p == 0x7f ? '?' : *p, fp);
}

/* The comments: pfmd-explorer, the traces, the scenario, every parameter, the fit's quality. */
static void write_origin(FILE *fp, const fitcmd_args *a, const fitcmd_run *run) {
  time_t now = time(NULL);
  char date[32];
  strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&now));
  fprintf(fp, "# Pad material identified by pfmd-explorer %s fit, %s.\n", PFMD_VERSION, date);
  fprintf(fp, "# Traces (fitted jointly):\n");
  for (size_t k = 0; k < a->count; k++) {
    const fitcmd_item *it = &a->items[k];
    fprintf(fp, "#   ");
    comment_text(fp, it->path);
    fprintf(fp, ": %s test", mopt_test_name(it->test.kind));
    if (it->test.kind == FORWARD_COMPRESSION) fprintf(fp, " of the %s", mopt_element_name(it->test.element));
    else fprintf(fp, " at %.6g mm/s, moving mass %g kg", it->test.speed * 1e3, it->set.mass);
    if (!isnan(it->test.drop_height)) fprintf(fp, " (drop height %.6g mm)", it->test.drop_height * 1e3);
    fprintf(fp, ", %zu samples, RMS residual %.4g N\n", it->data.n, run->result.traces[k].rms);
  }
  fprintf(fp, "# Scenario: %s pad, fixed PFMD; forward model phys_simulate at a\n"
              "# fixed step of %.4g s%s.\n", a->model.pad_law == PHYS_PAD_HUNT_CROSSLEY ? "Hunt-Crossley" : "Kelvin-Voigt",
          run->dt,
          a->extrapolate ? " (Richardson-extrapolated from dt and dt/2)" : "");
  fprintf(fp, "# Parameters (fitted +- standard error, or fixed):\n");
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    if (i == FORWARD_PAD_EXPONENT && a->model.pad_law != PHYS_PAD_HUNT_CROSSLEY) continue;
    double v, se;
    int fitted;
    value_of(run, i, &v, &se, &fitted);
    const char *unit;
    double fac = fitcmd_shown_factor(i, a->model.pad_law, &unit);
    const char *name = forward_param_label(i, a->model.pad_law);
    if (fitted) fprintf(fp, "#   %-14s %.6g +- %.3g %s (fitted)\n", name, v * fac, se * fac, unit);
    else fprintf(fp, "#   %-14s %.6g %s (fixed)\n", name, v * fac, unit);
  }
  fprintf(fp, "# RMS residual %.4g N, R^2 %.6f, Durbin-Watson %.3f; Ceres: %d iterations, %s.\n", run->result.rms,
          run->result.r_squared, run->result.durbin_watson, run->result.iterations, fit_stop_name(run->result.stop));
  if (a->model.pad_law == PHYS_PAD_HUNT_CROSSLEY) {
    hc_material m = hunt_crossley_of(run);
    fprintf(fp, "# Hunt-Crossley: F = c (d / 1 mm)^n (1 + alpha d'), in SI c_D = c / (1 mm)^n and d_D = alpha c_D.\n"
                "#   force_at_1mm_N   c, the static force at 1 mm compression: %.6g +- %.3g N\n"
                "#   exponent         n [-]: %.6g +- %.3g\n"
                "#   damping_s_per_m  alpha, the Hunt-Crossley damping factor: %.6g +- %.3g s/m\n",
            m.force_at_1mm, m.force_at_1mm_se, m.exponent, m.exponent_se, m.alpha, m.alpha_se);
  }
  fprintf(fp, "# The spring and the bumper mass belong to the PFMD, not to the pad: only the pad's law is below.\n");
}

/* One key and its number. */
static void key_number(yaml_out *y, const char *key, double value) {
  yaml_out_plain(y, key);
  yaml_out_number(y, value);
}

/* The document: materials: [{name, shore_A, shore_tolerance_A, pad_law, the law's keys, illustrative: false}],
 * every key materials.yaml asks for (explorer/study/cases_body.c), so that a study or `simulate --material`
 * loads it as it is. */
static void write_document(yaml_out *y, const fitcmd_args *a, const fitcmd_run *run) {
  yaml_out_map_begin(y);
  yaml_out_plain(y, "materials");
  yaml_out_seq_begin(y);
  yaml_out_map_begin(y);
  yaml_out_plain(y, "name");
  yaml_out_string(y, a->material_out_name[0] ? a->material_out_name : "fitted");
  key_number(y, "shore_A", a->shore_a);
  key_number(y, "shore_tolerance_A", a->shore_tolerance);
  yaml_out_plain(y, "pad_law");
  if (a->model.pad_law == PHYS_PAD_HUNT_CROSSLEY) {
    hc_material m = hunt_crossley_of(run);
    yaml_out_plain(y, "hunt-crossley");
    key_number(y, "force_at_1mm_N", m.force_at_1mm);
    key_number(y, "exponent", m.exponent);
    key_number(y, "damping_s_per_m", m.alpha);
  } else {
    double cd, cd_se, dd, dd_se;
    int fitted;
    value_of(run, FORWARD_PAD_STIFFNESS, &cd, &cd_se, &fitted);
    value_of(run, FORWARD_PAD_DAMPING, &dd, &dd_se, &fitted);
    yaml_out_plain(y, "kelvin-voigt");
    key_number(y, "stiffness_N_per_mm", cd * 1e-3);
    key_number(y, "damping_N_s_per_m", dd);
  }
  yaml_out_plain(y, "illustrative");
  yaml_out_plain(y, "false");
  yaml_out_map_end(y);
  yaml_out_seq_end(y);
  yaml_out_map_end(y);
}

int fitcmd_write_material(const fitcmd_args *a, const fitcmd_run *run, char *err) {
  outfile f;
  char why[CLI_ERR_SIZE - 64];
  if (outfile_open(&f, a->material_out, why, sizeof why) != 0) return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  write_origin(f.fp, a, run);
  yaml_out *y = yaml_out_begin(f.fp);
  write_document(y, a, run);
  if (yaml_out_end(y, why, sizeof why) != 0) {
    outfile_abort(&f);
    return err_set(err, CLI_ERR_SIZE, 1, "cannot write %s: %s", a->material_out, why);
  }
  if (outfile_commit(&f, why, sizeof why) != 0) return err_set(err, CLI_ERR_SIZE, 1, "%s", why);
  return 0;
}
