/* explorer/commands/model_options.c: the model options of fit and synth read from argv (getopt_long). */
#include "explorer/commands/model_options.h"

#include <string.h>

#include "explorer/cli/cli.h"

/* The options fit and synth share (mopt_bench_collect): the test, and the PFMD under test. */
static const mopt_id bench[] = {MOPT_SPEED,        MOPT_DROP_HEIGHT, MOPT_DROP_SPEED,    MOPT_COMPRESSION,
                                MOPT_ROBOT_MASS,   MOPT_PAD_MODEL,   MOPT_PAD_STIFFNESS, MOPT_PAD_DAMPING,
                                MOPT_PAD_EXPONENT, MOPT_SPRING,      MOPT_BUMPER_MASS};

int mopt_of_code(int code) {
  return code >= MOPT_CODE(0) && code < MOPT_CODE(MOPT_COUNT) ? code - MOPT_CODE(0) : -1;
}

/* Room for the getopt_long entries of the shared options (aliases too) and of a command's own. */
#define BENCH_ENTRIES 12
#define OWN_MAX 40

/* 1 when getopt_long code `code` is among the 0-terminated `codes` (NULL: none). */
static int code_in(int code, const int *codes) {
  for (; codes && *codes; codes++)
    if (*codes == code) return 1;
  return 0;
}

/* The options of mopt_bench_collect into all[] (the shared ones and their aliases, then `own`); returns their
 * count, or -1 when `own` has too many. */
static int bench_options(const struct option *own, struct option all[BENCH_ENTRIES + OWN_MAX + 1]) {
  int n = 0;
  for (size_t i = 0; i < sizeof bench / sizeof bench[0]; i++) {
    const mopt_option *o = &mopt_options[bench[i]];
    all[n++] = (struct option){o->name, required_argument, NULL, MOPT_CODE(bench[i])};
    if (o->alias) all[n++] = (struct option){o->alias, required_argument, NULL, MOPT_CODE(bench[i])};
  }
  for (size_t i = 0; own[i].name; i++) {
    if (i == OWN_MAX) return -1;
    all[n++] = own[i];
  }
  all[n] = (struct option){NULL, 0, NULL, 0};
  return n;
}

int mopt_bench_collect(const units_system *sys, int argc, char **argv, const struct option *own, const char *prog,
                       const int *repeatable, mopt_apply_fn apply, void *args, char *err) {
  struct option all[BENCH_ENTRIES + OWN_MAX + 1];
  const char *given[BENCH_ENTRIES + OWN_MAX] = {NULL};
  int n = bench_options(own, all);
  if (n < 0) return cli_fail(err, "%s: more than %d options", prog, OWN_MAX); /* a programming error */
  opterr = 0; /* the messages are ours, one line each */
  optind = 1;
  int code, index = -1;
  while ((code = getopt_long(argc, argv, "-:", all, &index)) != -1) {
    if (code == '?') return cli_unknown_option(err, prog, argc, argv, optind, optopt);
    if (code == ':') return cli_fail(err, "%s: missing value", argv[optind - 1]);
    if (code != 1 && index >= 0 && all[index].has_arg == required_argument) {
      if (cli_value_is_option(argv, optind, optarg))
        return cli_fail(err, "%s: missing value (found '%s')", argv[optind - 2], optarg);
      int slot = 0; /* the first entry of this code: an alias shares its option's */
      while (all[slot].val != code) slot++;
      if (!code_in(code, repeatable) && cli_once(&given[slot], all[slot].name, optarg, err)) return 2;
    }
    int rc = apply(sys, args, code, optarg, err);
    if (rc) return rc;
    index = -1;
  }
  for (int i = optind; i < argc; i++) { /* after "--": operands only */
    int rc = apply(sys, args, 1, argv[i], err);
    if (rc) return rc;
  }
  return 0;
}

