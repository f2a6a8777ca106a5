/* explorer/cli/units.h: quantities with units on the command line ("300mm/s", "25 N/mm", "5lbf"), read with
 * UDUNITS-2 and converted to SI. A bare number takes a documented default unit, so no number is unit-less
 * (design.md §6). */
#ifndef EXPLORER_UNITS_H
#define EXPLORER_UNITS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status of the units calls; 0 is success. */
typedef enum {
  UNITS_OK = 0,
  UNITS_ERR_INVALID = 1, /* the text is not a number with a unit of the expected kind; msg says why */
  UNITS_ERR_SYSTEM = 2   /* the unit database could not be read, or a unit given by the program is wrong */
} units_status;

/* A loaded unit database (opaque; wraps UDUNITS-2's ut_system and a C numeric locale). */
typedef struct units_system units_system;

/* Loads the UDUNITS-2 database (UDUNITS2_XML_PATH or the installed default) quietly; returns NULL on
 * failure with a message in msg (may be NULL). */
units_system *units_create(char *msg, size_t msg_size);

/* Frees a unit system; NULL is allowed. */
void units_free(units_system *sys);

/* Reads `text` ("300mm/s", "0.3 m/s", "-3"), a decimal number optionally followed by a unit, and stores
 * its value in `si_unit` in *value. A bare number is in `bare_unit`. Returns UNITS_OK, UNITS_ERR_INVALID
 * with one line in msg (may be NULL) such as "expected a speed such as 300mm/s, not '3kg'", or
 * UNITS_ERR_SYSTEM when si_unit or bare_unit is not a unit of the same kind. value must not be NULL. */
units_status units_parse(const units_system *sys, const char *text, const char *si_unit,
                         const char *bare_unit, double *value, char *msg, size_t msg_size);

/* Converts `value` from unit `from` to unit `to` (e.g. 0.3, "m/s", "mm/s" -> 300) into *out; returns
 * UNITS_OK or UNITS_ERR_SYSTEM with a message (msg may be NULL) when a unit is unknown or they differ in
 * kind. out must not be NULL. */
units_status units_convert(const units_system *sys, double value, const char *from, const char *to,
                           double *out, char *msg, size_t msg_size);

/* The kind of quantity measured in `si_unit` with an example, e.g. "a speed such as 300mm/s"; a generic
 * phrase for a unit it does not know. Never NULL. */
const char *units_kind_phrase(const char *si_unit);

#ifdef __cplusplus
}
#endif

/* Length of the decimal number at the start of s: [+-] (digits [. digits] | . digits) [e [+-] digits]
 * ("2e" counts as 2: the e may start a unit); 0 when s does not start with one. */
size_t units_number_length(const char *s);

#endif
