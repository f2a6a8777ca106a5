/* vision/png.c: PNG encoding of rasterised charts with libpng, into memory.
 *
 * libpng directly rather than OpenCV's imgcodecs: imgcodecs pulls in GDAL and some 140 shared libraries,
 * which cost every start of the program about 0.2 s in the dynamic loader, charts or not. The settings
 * are those OpenCV's encoder used here (the SUB filter, zlib's fastest level, the filtered strategy), so
 * the files are byte for byte what they were: measured on the default study's charts, 5x faster than
 * level 6 with adaptive filters for files about 20 % larger. */
#include <png.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "vision/internal.h"

/* The growing output buffer libpng writes into. */
typedef struct {
  unsigned char *data;
  size_t len, cap;
  int failed;
} png_buf;

static void write_bytes(png_structp png, png_bytep bytes, png_size_t n) {
  png_buf *b = png_get_io_ptr(png);
  if (b->failed) return;
  if (b->len + n > b->cap) {
    size_t cap = b->cap ? b->cap : 65536;
    while (cap < b->len + n) cap *= 2;
    unsigned char *grown = realloc(b->data, cap);
    if (!grown) {
      b->failed = 1;
      png_error(png, "out of memory");
    }
    b->data = grown, b->cap = cap;
  }
  memcpy(b->data + b->len, bytes, n);
  b->len += n;
}

static void flush_nothing(png_structp png) { (void)png; }

/* Writes the image; longjmps back to vis_png_encode on any libpng error. */
static void encode(png_structp png, png_infop info, const unsigned char *pixels, int w, int h, int channels) {
  png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_FILTERED);
  png_write_info(png, info);
  for (int r = 0; r < h; r++) png_write_row(png, pixels + (size_t)r * (size_t)w * (size_t)channels);
  png_write_end(png, info);
}

vis_status vis_png_encode(const unsigned char *pixels, int w, int h, int channels, unsigned char **out,
                          size_t *out_size) {
  if (!out || !out_size) return VIS_ERR_INVALID;
  *out = NULL;
  *out_size = 0;
  if (!pixels || w < 1 || h < 1 || w > 20000 || h > 20000 || (channels != 3 && channels != 4))
    return VIS_ERR_INVALID;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!info) {
    png_destroy_write_struct(&png, NULL);
    return VIS_ERR_NOMEM;
  }
  /* on the heap: an automatic object changed between setjmp and a longjmp from libpng is indeterminate
   * after it (C11 7.13.2.1); the pointer itself is set before setjmp and never changed */
  png_buf *b = calloc(1, sizeof *b);
  if (!b) {
    png_destroy_write_struct(&png, &info);
    return VIS_ERR_NOMEM;
  }
  if (setjmp(png_jmpbuf(png))) {
    vis_status st = b->failed ? VIS_ERR_NOMEM : VIS_ERR_BACKEND;
    png_destroy_write_struct(&png, &info);
    free(b->data);
    free(b);
    return st;
  }
  png_set_write_fn(png, b, write_bytes, flush_nothing);
  encode(png, info, pixels, w, h, channels);
  png_destroy_write_struct(&png, &info);
  *out = b->data;
  *out_size = b->len;
  free(b);
  return VIS_OK;
}
