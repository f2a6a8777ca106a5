/* explorer/commands/commands.h: the commands of pfmd-explorer. Each takes its own argv (argv[0] is the command
 * name), prints its results and messages, and returns the process exit status: 0 success, 1 runtime
 * failure (engine, files), 2 bad usage or bad values. None calls exit(). */
#ifndef EXPLORER_COMMANDS_H
#define EXPLORER_COMMANDS_H

/* `pfmd-explorer simulate [options]`: runs one impact and prints its results; returns the exit status. */
int cmd_simulate(int argc, char **argv);

/* `pfmd-explorer convert TRACE... --speed V ...`: converts fixed-PFMD traces to free-collision forces. */
int cmd_convert(int argc, char **argv);

/* `pfmd-explorer sweep [STUDY] [...]`: the main job, a whole study with a resumable results store. */
int cmd_sweep(int argc, char **argv);

/* `pfmd-explorer merge OUT DIR...`: combines the output folders of a study's shards into one. */
int cmd_merge(int argc, char **argv);

/* `pfmd-explorer chart RESULTS.sqlite`: draws a sweep's charts and report again from its store. */
int cmd_chart(int argc, char **argv);

/* `pfmd-explorer sensitivity [...]`: draws the sensitivity maps of the conversion. */
int cmd_sensitivity(int argc, char **argv);

/* `pfmd-explorer init [FILE]`: writes a commented study template. */
int cmd_init(int argc, char **argv);

/* `pfmd-explorer mass --robot NAME --payload M [...]`: the robot's apparent mass at the contact point. */
int cmd_mass(int argc, char **argv);

/* `pfmd-explorer fit TRACE --speed V ... --fit NAMES`: identifies PFMD parameters from traces (Ceres). */
int cmd_fit(int argc, char **argv);

/* `pfmd-explorer synth [...]`: writes a synthetic drop, impact or compression trace. */
int cmd_synth(int argc, char **argv);

/* `pfmd-explorer limits [...]`: prints the ISO/TS 15066 body areas and Annex A permissible speeds. */
int cmd_limits(int argc, char **argv);

#endif
