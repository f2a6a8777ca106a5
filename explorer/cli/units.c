/* explorer/cli/units.c: number + unit parsing over UDUNITS-2. */
#include "explorer/cli/units.h"

#include "base/error.h"

#include <ctype.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <udunits2.h>

/* Longest number or unit text accepted; a command-line value is far shorter. */
#define UNITS_TEXT_MAX 256

struct units_system {
  ut_system *ut;
  locale_t c_locale; /* strtod and ut_parse read '.' as the decimal point whatever the user's locale */
};

/* The kinds of quantity the program asks for, named for error messages. */
static const struct {
  const char *si_unit;
  const char *phrase;
} kind_phrases[] = {
    {"m/s", "a speed such as 300mm/s"},
    {"kg", "a mass such as 17kg"},
    {"N/m", "a stiffness such as 25N/mm"},
    {"N s/m", "a damping coefficient such as 50N s/m"},
    {"N", "a force such as 50N"},
    {"s", "a time such as 10ms"},
    {"m/s^2", "an acceleration such as 2m/s^2"},
    {"m", "a length such as 5mm"},
    {"1", "a plain number such as 1.5"},
};

units_system *units_create(char *msg, size_t msg_size) {
  /* ut_read_xml reports overridden definitions on stderr; the user should not see database chatter. */
  ut_set_error_message_handler(ut_ignore);
  units_system *sys = calloc(1, sizeof *sys);
  if (!sys) {
    err_set(msg, msg_size, UNITS_ERR_SYSTEM, "out of memory");
    return NULL;
  }
  sys->c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
  sys->ut = ut_read_xml(NULL);
  if (!sys->ut || sys->c_locale == (locale_t)0) {
    const char *path = getenv("UDUNITS2_XML_PATH");
    err_set(msg, msg_size, UNITS_ERR_SYSTEM, "cannot read the UDUNITS-2 unit database %s (status %d)",
         path ? path : "(installed default)", (int)ut_get_status());
    units_free(sys);
    return NULL;
  }
  return sys;
}

void units_free(units_system *sys) {
  if (!sys) return;
  if (sys->ut) ut_free_system(sys->ut);
  if (sys->c_locale != (locale_t)0) freelocale(sys->c_locale);
  free(sys);
}

const char *units_kind_phrase(const char *si_unit) {
  for (size_t i = 0; i < sizeof kind_phrases / sizeof kind_phrases[0]; i++)
    if (si_unit && strcmp(kind_phrases[i].si_unit, si_unit) == 0) return kind_phrases[i].phrase;
  return "a quantity of the expected kind";
}

/* Our own scan, so strtod cannot take "inf", "nan" or hex. */
size_t units_number_length(const char *s) {
  size_t i = 0, digits = 0;
  if (s[i] == '+' || s[i] == '-') i++;
  while (isdigit((unsigned char)s[i])) i++, digits++;
  if (s[i] == '.') {
    i++;
    while (isdigit((unsigned char)s[i])) i++, digits++;
  }
  if (digits == 0) return 0;
  if (s[i] == 'e' || s[i] == 'E') {
    size_t j = i + 1;
    if (s[j] == '+' || s[j] == '-') j++;
    if (isdigit((unsigned char)s[j])) {
      while (isdigit((unsigned char)s[j])) j++;
      i = j;
    } /* else "2e" is 2 followed by a unit starting with e: UDUNITS will judge it */
  }
  return i;
}

/* 1 when every digit in a unit text is an exponent ("m2", "m^-2", "m**2", "s-1", "(m/s)2"). UDUNITS reads a
 * free-standing number as a scale factor, so "mm/s 2" would silently mean 2 mm/s, "mm/s*2" and
 * "mm/s<U+00B7>2" (a middle dot) 2 mm/s too, and "N/m^1.5" would mean 5 N/m: all are trailing junk here. */
static int digits_are_exponents(const char *u) {
  for (size_t i = 0; u[i]; i++) {
    if (!isdigit((unsigned char)u[i]) || (i > 0 && isdigit((unsigned char)u[i - 1]))) continue;
    size_t j = i;
    if (j > 0 && (u[j - 1] == '-' || u[j - 1] == '+')) j--;
    if (j == 0) return 0;
    unsigned char before = (unsigned char)u[j - 1];
    int power = before == '*' && j >= 2 && u[j - 2] == '*'; /* "**" is a power, a single '*' a product */
    int middle_dot = before == 0xB7 && j >= 2 && (unsigned char)u[j - 2] == 0xC2; /* U+00B7, a product */
    if (!(isalpha(before) || before == '^' || before == ')' || power || (before >= 0x80 && !middle_dot)))
      return 0;
  }
  return 1;
}

/* Copies s into buf without leading and trailing white space; returns 0 when it does not fit. */
static int copy_trimmed(const char *s, char *buf, size_t size) {
  while (isspace((unsigned char)*s)) s++;
  size_t n = strlen(s);
  while (n > 0 && isspace((unsigned char)s[n - 1])) n--;
  if (n >= size) return 0;
  memcpy(buf, s, n);
  buf[n] = '\0';
  return 1;
}

/* Converts value from unit text `from` to unit text `to` with UDUNITS; 0 = ok, 1 = `from` unknown,
 * 2 = `to` unknown, 3 = not convertible. Runs in the C locale of sys. */
static int convert_value(const units_system *sys, double value, const char *from, const char *to,
                         double *out) {
  locale_t previous = uselocale(sys->c_locale);
  ut_unit *u_from = ut_parse(sys->ut, from, UT_UTF8);
  ut_unit *u_to = ut_parse(sys->ut, to, UT_UTF8);
  int rc = !u_from ? 1 : !u_to ? 2 : !ut_are_convertible(u_from, u_to) ? 3 : 0;
  if (rc == 0) {
    cv_converter *cv = ut_get_converter(u_from, u_to);
    if (cv) {
      *out = cv_convert_double(cv, value);
      cv_free(cv);
    } else {
      rc = 3;
    }
  }
  ut_free(u_from);
  ut_free(u_to);
  uselocale(previous);
  return rc;
}

units_status units_convert(const units_system *sys, double value, const char *from, const char *to,
                           double *out, char *msg, size_t msg_size) {
  int rc = convert_value(sys, value, from, to, out);
  if (rc == 0) return UNITS_OK;
  if (rc == 3) return err_set(msg, msg_size, UNITS_ERR_SYSTEM, "cannot convert %s to %s", from, to);
  return err_set(msg, msg_size, UNITS_ERR_SYSTEM, "unknown unit '%s'", rc == 1 ? from : to);
}

/* Reads the leading number of text (already trimmed) in the C locale; sets *rest to what follows it.
 * Returns 1 on success, 0 when text does not start with a finite decimal number. */
static int read_number(const units_system *sys, const char *text, double *number, const char **rest) {
  size_t len = units_number_length(text);
  char buf[UNITS_TEXT_MAX];
  if (len == 0 || len >= sizeof buf) return 0;
  memcpy(buf, text, len);
  buf[len] = '\0';
  locale_t previous = uselocale(sys->c_locale);
  char *end = NULL;
  *number = strtod(buf, &end);
  uselocale(previous);
  *rest = text + len;
  while (isspace((unsigned char)**rest)) (*rest)++;
  return end == buf + len && isfinite(*number);
}

units_status units_parse(const units_system *sys, const char *text, const char *si_unit,
                         const char *bare_unit, double *value, char *msg, size_t msg_size) {
  const char *kind = units_kind_phrase(si_unit);
  char buf[UNITS_TEXT_MAX];
  if (!text || !copy_trimmed(text, buf, sizeof buf) || buf[0] == '\0')
    return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, got an empty value", kind);
  double number = 0;
  const char *unit = NULL;
  if (!read_number(sys, buf, &number, &unit))
    return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, not '%s' (not a finite decimal number)",
                kind, buf);
  unsigned char first = (unsigned char)unit[0];
  int bare = unit[0] == '\0';
  if (!bare && !(isalpha(first) || first == '%' || first == '(' || first >= 0x80 /* µ, ° */))
    return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, not '%s' (junk after the number)", kind, buf);
  if (!bare && !digits_are_exponents(unit))
    return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, not '%s' (a number inside the unit '%s')",
                kind, buf, unit);
  int rc = convert_value(sys, number, bare ? bare_unit : unit, si_unit, value);
  if (rc == 0 && !isfinite(*value))
    return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, not '%s' (out of range)", kind, buf);
  if (rc == 0) return UNITS_OK;
  if (bare || rc == 2)
    return err_set(msg, msg_size, UNITS_ERR_SYSTEM, "internal: units '%s' and '%s' do not match", bare_unit,
                si_unit);
  if (rc == 1)
    return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, not '%s' (unknown unit '%s')", kind, buf, unit);
  return err_set(msg, msg_size, UNITS_ERR_INVALID, "expected %s, not '%s' ('%s' is not a unit of that kind)",
              kind, buf, unit);
}
