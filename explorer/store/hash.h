/* explorer/store/hash.h: SHA-256 (FIPS 180-4; computed by Nettle), the hash that identifies what a stored result was computed
 * from: a scenario's resolved parameters (explorer/study/scenario.h), the study file and the case files
 * of a run. Written out as 64 lowercase hex digits. No allocation; nothing here fails except reading a
 * file. */
#ifndef EXPLORER_STORE_HASH_H
#define EXPLORER_STORE_HASH_H

#include <stddef.h>
#include <stdint.h>

#include <nettle/sha2.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Room for a hash in hex, with its NUL. */
#define STORE_HASH_HEX_SIZE 65

/* A hash being computed. Start it with store_hash_init. */
typedef struct {
  struct sha256_ctx ctx;
} store_hash;

/* Starts a hash. */
void store_hash_init(store_hash *h);

/* Adds n bytes (data may be NULL when n is 0). */
void store_hash_add(store_hash *h, const void *data, size_t n);

/* Adds a NUL-terminated text (NULL adds nothing). */
void store_hash_add_text(store_hash *h, const char *text);

/* Adds the bytes of the file `path`. Returns 0, or -1 with errno set when it cannot be read (the hash has
 * then taken what was read). */
int store_hash_add_file(store_hash *h, const char *path);

/* Finishes the hash and writes it into hex (64 digits and a NUL). h must be started again to be reused. */
void store_hash_hex(store_hash *h, char hex[STORE_HASH_HEX_SIZE]);

/* The hash of n bytes, in hex. */
void store_hash_of(const void *data, size_t n, char hex[STORE_HASH_HEX_SIZE]);

#ifdef __cplusplus
}
#endif

#endif
