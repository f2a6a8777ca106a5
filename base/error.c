/* base/error.c: the one error-message writer (base/error.h). */
#include "base/error.h"

#include <stdio.h>

int err_vset(char *msg, size_t size, int status, const char *fmt, va_list ap) {
  if (!msg || size == 0) return status;
  vsnprintf(msg, size, fmt, ap);
  for (char *c = msg; *c; c++)
    if ((unsigned char)*c < 0x20 || *c == 0x7f) *c = '?';
  return status;
}

int err_set(char *msg, size_t size, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  err_vset(msg, size, status, fmt, ap);
  va_end(ap);
  return status;
}
