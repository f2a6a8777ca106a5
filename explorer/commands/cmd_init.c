/* explorer/commands/cmd_init.c: `pfmd-explorer init [FILE]`, a commented study template to start from. */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "explorer/cli/cli.h"
#include "explorer/commands/commands.h"
#include "explorer/io/outfile.h"

#define PROG "pfmd-explorer init"

/* A small study that loads as it is: one robot, one device, one body area, fixed and free. */
static const char template_text[] =
    "# A pfmd-explorer study: what `pfmd-explorer sweep FILE` runs.\n"
    "# Every number says its unit in its key. Robots, devices and body areas are those of cases/.\n"
    "name: my_study                 # names the output folder and the run\n"
    "description: UR10e on the sternum, fixed and free PFMD\n"
    "\n"
    "options:\n"
    "  dt_s: auto                   # simulation step [s], or auto (from the stiffest mode)\n"
    "  drive: passive               # passive (no motor force after contact) or stop (brakes at the threshold)\n"
    "  onset_fraction: 0.01         # contact start t0 where the force first exceeds 1 % of its peak\n"
    "  trace: simulation            # analyse the trace at the simulation step, or `device` (as recorded)\n"
    "  run_until: features          # stop each impact once peak, t0, p, p_app are certain, or `separation`\n"
    "                               # (the whole contact: results.csv then has contact_duration_s)\n"
    "  output: output/my_study      # where results.sqlite, the exports and the charts go\n"
    "\n"
    "campaigns:                     # each: robot x payloads x devices x body areas x speeds\n"
    "  - robot: UR10e               # cases/robots.yaml: UR3e, UR10e, M0607\n"
    "    payloads_kg: [10.2]        # any masses >= 0 kg: pinned in cases/robots.yaml, else from the kinematics\n"
    "    devices: [KOLROBOT]        # cases/devices.yaml: KOLROBOT, PRMS (each brings its free masses)\n"
    "    body_areas: [8]            # ISO/TS 15066 IDs 1..29 (cases/body_areas.yaml)\n"
    "    speeds: {from_mm_s: 50, to_mm_s: 650, step_mm_s: 50}\n"
    "    fixed: true                # run the clamped PFMD (needed for conversions)\n"
    "    free: true                 # run the free PFMD at each free mass\n"
    "    free_masses_kg: [17.1]     # optional: instead of the device's carrier masses\n"
    "    masses: table              # m_L, m_D from the payload table, or `kinematics` (Khatib, at the\n"
    "                               # robot's joint configuration; see `pfmd-explorer mass`)\n"
    "\n"
    "# Optional: the published figures the study reproduces, compared in report.html and summary.json\n"
    "# (\"seed vs pfmd-explorer\"); speeds need a study of one set-up. As this template is the seed's §7:\n"
    "# published:\n"
    "#   source: seed §7, Fig. 10\n"
    "#   tolerances: {speed_percent: 3, gain_points: 5, share_points: 10, mean_rel_points: 5, mean_abs_N: 5}\n"
    "#   speeds:                    # each: speed_mm_s, gain_percent (over the fixed PFMD) or\n"
    "#                              # faster_than_free_mass_kg (a force curve below that mass's)\n"
    "#     - {method: fixed, speed_mm_s: 340}\n"
    "#     - {method: converted, free_mass_kg: 17.1, speed_mm_s: 544}\n"
    "#   accuracy:                  # over every free scenario: mean errors and share conservative\n"
    "#     - {method: converted, mean_dx_rel_percent: 13, mean_dx_abs_N: 12, share_conservative_percent: 90}\n"
    "# companions: [seed_fig2.yaml] # studies (beside this file, else in cases/studies) run with it into\n"
    "#                              # OUTPUT/NAME and shown in its report\n";

/* Writes the template to `path`, never over an existing file. Returns 0, or 1 or 2 with err. */
static int write_template(const char *path, char *err) {
  struct stat st;
  if (stat(path, &st) == 0) return cli_fail(err, "%s exists already; choose another name", path);
  outfile f;
  char msg[512] = "";
  if (outfile_open(&f, path, msg, sizeof msg) != 0 || fputs(template_text, f.fp) < 0) {
    if (f.fp) outfile_abort(&f);
    return err_set(err, CLI_ERR_SIZE, 1, "%s", msg[0] ? msg : "cannot write the template");
  }
  if (outfile_commit(&f, msg, sizeof msg) != 0) return err_set(err, CLI_ERR_SIZE, 1, "%s", msg);
  return 0;
}

int cmd_init(int argc, char **argv) {
  if (argc > 1 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
    printf("Usage: " PROG " [FILE]\nWrites a commented study template to FILE (default study.yaml); an\n"
           "existing file is never overwritten. Run it with 'pfmd-explorer sweep FILE'.\n");
    return 0;
  }
  char err[CLI_ERR_SIZE] = "";
  const char *path = argc == 2 ? argv[1] : "study.yaml";
  int rc;
  if (argc > 2 || (argc == 2 && argv[1][0] == '-'))
    rc = cli_fail(err, "expected at most one FILE (run '" PROG " --help')");
  else
    rc = write_template(path, err);
  if (rc) fprintf(stderr, PROG ": %s\n", err);
  else printf("wrote %s; run it with: pfmd-explorer sweep %s\n", path, path);
  return rc;
}
