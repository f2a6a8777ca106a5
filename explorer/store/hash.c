/* explorer/store/hash.c: SHA-256 for the identities of stored results (hash.h), computed by Nettle. */
#include "explorer/store/hash.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

void store_hash_init(store_hash *h) { sha256_init(&h->ctx); }

void store_hash_add(store_hash *h, const void *data, size_t n) {
  if (n) sha256_update(&h->ctx, n, data);
}

void store_hash_add_text(store_hash *h, const char *text) {
  if (text) store_hash_add(h, text, strlen(text));
}

int store_hash_add_file(store_hash *h, const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  unsigned char buf[8192];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) store_hash_add(h, buf, n);
  int failed = ferror(f);
  int saved = errno;
  fclose(f);
  if (failed) errno = saved ? saved : EIO;
  return failed ? -1 : 0;
}

void store_hash_hex(store_hash *h, char hex[STORE_HASH_HEX_SIZE]) {
  uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&h->ctx, sizeof digest, digest);
  for (size_t i = 0; i < sizeof digest; i++) snprintf(hex + 2 * i, 3, "%02x", digest[i]);
}

void store_hash_of(const void *data, size_t n, char hex[STORE_HASH_HEX_SIZE]) {
  store_hash h;
  store_hash_init(&h);
  store_hash_add(&h, data, n);
  store_hash_hex(&h, hex);
}
