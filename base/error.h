/* base/error.h: the one way the project writes an error message.
 *
 * Every module reports failure as a status code plus one line of text in a caller's buffer (as SQLite and
 * MuJoCo do); this is the function that writes that line. The buffer may be NULL or of size 0 (the text is
 * then dropped), the text is truncated to fit, and control characters become '?' so that a message
 * quoting a file's content stays one line.
 */
#ifndef BASE_ERROR_H
#define BASE_ERROR_H

#include <stdarg.h>
#include <stddef.h>

#if defined(__GNUC__) || defined(__clang__)
#define ERR_PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define ERR_PRINTF_LIKE(f, a)
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the formatted text into msg (size bytes; msg may be NULL) as one line; returns `status`. */
int err_set(char *msg, size_t size, int status, const char *fmt, ...) ERR_PRINTF_LIKE(4, 5);

/* err_set with a va_list. */
int err_vset(char *msg, size_t size, int status, const char *fmt, va_list ap);

#ifdef __cplusplus
}
#endif

#endif
