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
  fprintf(fp, "# Scenario: Kelvin-Voigt pad, fixed PFMD; forward model phys_simulate at a\n"
              "# fixed step of %.4g s%s.\n", run->dt,
          a->extrapolate ? " (Richardson-extrapolated from dt and dt/2)" : "");
  fprintf(fp, "# Parameters (fitted +- standard error, or fixed):\n");
  for (int i = 0; i < FORWARD_PARAM_COUNT; i++) {
    if (i == FORWARD_PAD_EXPONENT) continue;
    double v, se;
    int fitted;
    value_of(run, i, &v, &se, &fitted);
    const char *unit;
    double fac = fitcmd_shown_factor(i, a->model.pad_law, &unit);
    if (fitted) fprintf(fp, "#   %-14s %.6g +- %.3g %s (fitted)\n", forward_param_name(i), v * fac, se * fac, unit);
    else fprintf(fp, "#   %-14s %.6g %s (fixed)\n", forward_param_name(i), v * fac, unit);
  }
  fprintf(fp, "# RMS residual %.4g N, R^2 %.6f, Durbin-Watson %.3f; Ceres: %d iterations, %s.\n", run->result.rms,
          run->result.r_squared, run->result.durbin_watson, run->result.iterations, fit_stop_name(run->result.stop));
  fprintf(fp, "# The spring and the bumper mass belong to the PFMD, not to the pad: only c_D and d_D are below.\n");
}

/* One key and its number. */
static void key_number(yaml_out *y, const char *key, double value) {
  yaml_out_plain(y, key);
  yaml_out_number(y, value);
}

/* The document: materials: [{name, shore_A, ..., illustrative: false}]. */
static void write_document(yaml_out *y, const fitcmd_args *a, const fitcmd_run *run) {
  double cd, cd_se, dd, dd_se;
  int f1, f2;
  value_of(run, FORWARD_PAD_STIFFNESS, &cd, &cd_se, &f1);
  value_of(run, FORWARD_PAD_DAMPING, &dd, &dd_se, &f2);
  yaml_out_map_begin(y);
  yaml_out_plain(y, "materials");
  yaml_out_seq_begin(y);
  yaml_out_map_begin(y);
  yaml_out_plain(y, "name");
  yaml_out_string(y, a->material_out_name[0] ? a->material_out_name : "fitted");
  key_number(y, "shore_A", a->shore_a);
  key_number(y, "shore_tolerance_A", a->shore_tolerance);
  yaml_out_plain(y, "pad_law");
  yaml_out_plain(y, "kelvin-voigt");
  key_number(y, "stiffness_N_per_mm", cd * 1e-3);
  key_number(y, "damping_N_s_per_m", dd);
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
