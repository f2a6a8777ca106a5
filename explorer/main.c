/* explorer/main.c: `pfmd-explorer COMMAND [options]`, dispatching to the commands of commands.h. */
#include <stdio.h>
#include <string.h>

#include "base/version.h"
#include "explorer/commands/commands.h"

/* One command: its name on the command line, its function, and the line `help` shows for it. A new
 * command is one row here and one function in commands.h. */
typedef struct {
  const char *name;
  int (*run)(int argc, char **argv);
  const char *summary;
} command;

static const command commands[] = {
    {"sweep", cmd_sweep, "run a study: fixed and free impacts, conversions, permissible speeds (main job)"},
    {"merge", cmd_merge, "combine the output folders of a study's shards (sweep --shard K/N) into one"},
    {"chart", cmd_chart, "draw a sweep's charts and report.html again from its results.sqlite"},
    {"sensitivity", cmd_sensitivity, "draw the sensitivity maps of the conversion (seed Figs. 5, 6)"},
    {"init", cmd_init, "write a commented study template to start a study from"},
    {"simulate", cmd_simulate, "run one impact on a fixed or free PFMD and print its force features"},
    {"convert", cmd_convert, "convert fixed-PFMD traces into free-collision forces and permissible speeds"},
    {"mass", cmd_mass, "a robot's apparent mass m_R = m_L + m_D at the contact point (Khatib), beside ISO's"},
    {"fit", cmd_fit, "identify PFMD pad and spring parameters from drop, impact and compression traces"},
    {"synth", cmd_synth, "write a synthetic drop, impact or compression trace with known parameters"},
    {"limits", cmd_limits, "ISO/TS 15066 body-area limits and Annex A permissible speeds"},
};
#define COMMAND_COUNT (sizeof commands / sizeof commands[0])

/* The command called `name`, or NULL. */
static const command *find_command(const char *name) {
  for (size_t i = 0; i < COMMAND_COUNT; i++)
    if (strcmp(commands[i].name, name) == 0) return &commands[i];
  return NULL;
}

/* Prints the program's usage and command list to `out`. */
static void print_usage(FILE *out) {
  fprintf(out,
          "Usage: pfmd-explorer COMMAND [options]\n"
          "Simulates collisions of a robot with a pressure and force measurement device (PFMD) and\n"
          "converts fixed-PFMD forces into free-collision forces.\n\nCommands:\n");
  for (size_t i = 0; i < COMMAND_COUNT; i++) fprintf(out, "  %-12s %s\n", commands[i].name, commands[i].summary);
  fprintf(out,
          "  %-12s %s\n\n"
          "  --help       show this text\n"
          "  --version    print the version\n\n"
          "Run 'pfmd-explorer COMMAND --help' for the options of a command.\n",
          "help [CMD]", "show this text, or the options of CMD");
}

/* `help [COMMAND]`: the usage, or the help of one command; returns the exit status. */
static int run_help(int argc, char **argv) {
  if (argc < 2) {
    print_usage(stdout);
    return 0;
  }
  const command *cmd = find_command(argv[1]);
  if (!cmd) {
    fprintf(stderr, "pfmd-explorer help: unknown command '%s' (run 'pfmd-explorer --help' for the list)\n",
            argv[1]);
    return 2;
  }
  char help_option[] = "--help";
  char *help_argv[] = {argv[1], help_option, NULL};
  return cmd->run(2, help_argv);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "pfmd-explorer: no command given (run 'pfmd-explorer --help' for the list)\n");
    return 2;
  }
  const char *name = argv[1];
  if (strcmp(name, "--version") == 0) {
    printf("pfmd-explorer %s\n", PFMD_VERSION);
    return 0;
  }
  if (strcmp(name, "--help") == 0 || strcmp(name, "help") == 0) return run_help(argc - 1, argv + 1);
  const command *cmd = find_command(name);
  if (!cmd) {
    fprintf(stderr, "pfmd-explorer: unknown command '%s' (run 'pfmd-explorer --help' for the list)\n", name);
    return 2;
  }
  return cmd->run(argc - 1, argv + 1);
}
