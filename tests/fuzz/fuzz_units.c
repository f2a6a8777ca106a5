/* tests/fuzz/fuzz_units.c: libFuzzer harness for the unit parser (explorer/cli/units.h).
 *
 * Each input is one command-line value ("300mm/s", "25 N/mm"; cut at the first NUL), parsed as every
 * kind of quantity the commands ask for, each with the bare unit the command line documents. Checked:
 * success gives a finite value; an invalid value gives a one-line message; UNITS_ERR_SYSTEM (a wrong unit
 * given by the program) never happens, whatever the text. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explorer/cli/units.h"

#define CHECK(cond)                                                                  \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      fprintf(stderr, "fuzz_units: %s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      abort();                                                                       \
    }                                                                                \
  } while (0)

static units_system *sys;

/* SI unit and bare unit pairs, as the commands use them. */
static const char *const kinds[][2] = {
    {"m/s", "mm/s"}, {"kg", "kg"},       {"N/m", "N/mm"}, {"N s/m", "N s/m"}, {"N", "N"},
    {"s", "s"},      {"s", "ms"},        {"m/s^2", "m/s^2"}, {"m", "mm"},    {"1", "1"},
    {"N s", "N s"},
};

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  char msg[256];
  sys = units_create(msg, sizeof msg);
  if (!sys) {
    fprintf(stderr, "fuzz_units: %s\n", msg);
    abort();
  }
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 4096) return 0; /* command-line values are short; longer ones only cost time */
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0'; /* argv strings end at the first NUL, as here */
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
    double value = NAN;
    char msg[512];
    memset(msg, 'x', sizeof msg);
    units_status st = units_parse(sys, text, kinds[k][0], kinds[k][1], &value, msg, sizeof msg);
    CHECK(st == UNITS_OK || st == UNITS_ERR_INVALID);
    if (st == UNITS_OK) {
      CHECK(isfinite(value));
    } else {
      size_t len = strnlen(msg, sizeof msg);
      CHECK(len > 0 && len < sizeof msg);
    }
  }
  free(text);
  return 0;
}
