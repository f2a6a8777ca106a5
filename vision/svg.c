/* vision/svg.c: the SVG backend of vision/ (internal.h): the display list that the OpenCV adapter rasterises,
 * written as an SVG document instead, so that a chart stays sharp at any size and its text stays text.
 *
 * Same geometry as the raster: every op is in figure pixels (the SVG's user units), lines as wide as the
 * raster draws them, text sits where the raster puts it, each run stretched (textLength) to the width the Hershey font
 * measured, so that a label never grows over what the layout kept clear for it whatever font the viewer
 * has. Glyphs the Hershey fonts lack are written as their characters. Heat-map pixels are an embedded PNG.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nettle/base64.h>

#include "vision/internal.h"

/* Cap height of DejaVu Sans and Arial as a share of the font size: font-size = cap height / this. */
#define CAP_PER_EM 0.72

typedef struct {
  char *data;
  size_t len, cap;
  int failed;
  int clip_open; /* a <g clip-path> is open */
  int clips;     /* clipPaths written so far (their ids) */
} svg_buf;

static void reserve(svg_buf *b, size_t more) {
  if (b->failed || b->len + more + 1 <= b->cap) return;
  size_t cap = b->cap ? b->cap : 65536;
  while (cap < b->len + more + 1) cap *= 2;
  char *grown = realloc(b->data, cap);
  if (!grown) {
    b->failed = 1;
    return;
  }
  b->data = grown;
  b->cap = cap;
}

static void put(svg_buf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void put(svg_buf *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  char small[512];
  int n = vsnprintf(small, sizeof small, fmt, ap);
  va_end(ap);
  if (n < 0) {
    b->failed = 1;
    return;
  }
  reserve(b, (size_t)n);
  if (b->failed) return;
  if ((size_t)n < sizeof small) {
    memcpy(b->data + b->len, small, (size_t)n + 1);
  } else {
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
  }
  b->len += (size_t)n;
}

/* A coordinate or length: finite, clamped like the raster's, two decimals. */
static double num(double v) {
  if (!isfinite(v)) return 0.0;
  return v < -1e6 ? -1e6 : v > 1e6 ? 1e6 : v;
}

/* One byte appended (text is written byte by byte: no printf per character). */
static void put_byte(svg_buf *b, char c) {
  reserve(b, 1);
  if (b->failed) return;
  b->data[b->len++] = c;
  b->data[b->len] = '\0';
}

/* Text with &, <, > and " escaped; bytes below 0x20 dropped (not allowed in XML). */
static void put_escaped(svg_buf *b, const char *s) {
  for (; s && *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '&') put(b, "&amp;");
    else if (c == '<') put(b, "&lt;");
    else if (c == '>') put(b, "&gt;");
    else if (c == '"') put(b, "&quot;");
    else if (c >= 0x20) put_byte(b, (char)c);
  }
}

/* The width the raster's anti-aliased lines and circle outlines of thickness t really cover: OpenCV rounds
 * the half width up to a whole pixel and adds a pixel and a half of blending (measured: 1 -> 1.4, 2 -> 3.6,
 * 3 and 4 -> 5.6, 6 -> 7.6 px), so that the SVG shows lines as heavy as the PNG's. */
static double raster_width(int t) {
  return t <= 1 ? 1.4 : 2.0 * ((t + 1) / 2) + 1.6;
}

static void put_points(svg_buf *b, const vis_point *p, size_t n) {
  for (size_t k = 0; k < n; k++) put(b, "%s%.2f,%.2f", k ? " " : "", num(p[k].x), num(p[k].y));
}

static void polyline(svg_buf *b, const vis_op *op) {
  if (!op->points || !op->count) return;
  int t = op->thickness < 1 ? 1 : op->thickness;
  if (op->count == 1) { /* a point standing alone: a dot, as the raster draws it */
    put(b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"#%06X\"/>\n", num(op->points[0].x),
        num(op->points[0].y), fmax(1.0, 0.75 * t), op->color);
    return;
  }
  put(b, "<%s fill=\"none\" stroke=\"#%06X\" stroke-width=\"%.1f\" stroke-linejoin=\"round\" stroke-linecap=\"round\" "
         "points=\"", op->closed ? "polygon" : "polyline", op->color, raster_width(t));
  put_points(b, op->points, op->count);
  put(b, "\"/>\n");
}

static void fill(svg_buf *b, const vis_op *op) {
  if (!op->points || op->count < 3 || !(op->alpha > 0.0)) return;
  put(b, "<polygon fill=\"#%06X\"", op->color);
  if (op->alpha < 0.999) put(b, " fill-opacity=\"%.3f\"", op->alpha);
  put(b, " points=\"");
  put_points(b, op->points, op->count);
  put(b, "\"/>\n");
}

static void circle(svg_buf *b, const vis_op *op) {
  if (!(op->radius > 0.0) || !isfinite(op->radius) || op->radius > 1e4) return;
  put(b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", num(op->x), num(op->y), op->radius);
  if (op->thickness <= 0) put(b, " fill=\"#%06X\"", op->color);
  else put(b, " fill=\"none\" stroke=\"#%06X\" stroke-width=\"%.1f\"", op->color, raster_width(op->thickness));
  if (op->alpha < 0.999) put(b, " opacity=\"%.3f\"", op->alpha);
  put(b, "/>\n");
}

static const char *family(int font) {
  return font == VIS_FONT_SERIF ? "'DejaVu Serif','Times New Roman',serif" : "'DejaVu Sans',Arial,Helvetica,sans-serif";
}

/* One line of text: a <text> at the baseline-left of the line, a <tspan> per run. */
static void text(svg_buf *b, const vis_op *op) {
  const vis_text_line *line = op->text;
  if (!line || !line->count || !(line->width > 0.0)) return;
  /* the raster puts the box's top-left at (x, y); rotated 90 deg anticlockwise, the baseline-left of the
   * line lands at (x + ascent, y + width) and the text runs upwards */
  double bx = op->rotated ? op->x + line->ascent : op->x, by = op->rotated ? op->y + line->width : op->y + line->ascent;
  put(b, "<text transform=\"translate(%.2f %.2f)%s\" fill=\"#%06X\" font-family=\"%s\"%s", num(bx), num(by),
      op->rotated ? " rotate(-90)" : "", op->color, family(op->font), line->thickness >= 2 ? " font-weight=\"bold\"" : "");
  if (op->alpha > 0.0 && op->alpha < 0.999) put(b, " fill-opacity=\"%.3f\"", op->alpha);
  put(b, ">");
  for (size_t k = 0; k < line->count; k++) {
    const vis_text_run *r = &line->runs[k];
    if (!r->text || !r->text[0] || !(r->width > 0.0) || !(r->size > 0.0)) continue; /* later strokes of a glyph */
    put(b, "<tspan x=\"%.2f\" y=\"%.2f\" font-size=\"%.2f\" textLength=\"%.2f\" lengthAdjust=\"spacingAndGlyphs\">",
        num(r->x), num(r->y), r->size / CAP_PER_EM, r->width);
    put_escaped(b, r->text);
    put(b, "</tspan>");
  }
  put(b, "</text>\n");
}

static void image(svg_buf *b, const vis_op *op) {
  if (!op->rgba || op->iw <= 0 || op->ih <= 0) return;
  unsigned char *png = NULL;
  size_t n = 0;
  if (vis_png_encode(op->rgba, op->iw, op->ih, 4, &png, &n) != VIS_OK) {
    b->failed = 1;
    return;
  }
  put(b, "<image x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" preserveAspectRatio=\"none\" "
         "xlink:href=\"data:image/png;base64,", op->ix, op->iy, op->iw, op->ih);
  reserve(b, BASE64_ENCODE_RAW_LENGTH(n) + 8);
  if (!b->failed) {
    base64_encode_raw(b->data + b->len, n, png);
    b->len += BASE64_ENCODE_RAW_LENGTH(n);
    b->data[b->len] = '\0';
  }
  free(png);
  put(b, "\"/>\n");
}

/* Ends the open clip group; a clip rectangle (iw > 0) starts a new one. */
static void clip(svg_buf *b, const vis_op *op) {
  if (b->clip_open) put(b, "</g>\n");
  b->clip_open = 0;
  if (op->iw <= 0 || op->ih <= 0) return;
  int id = ++b->clips;
  put(b, "<clipPath id=\"c%d\"><rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\"/></clipPath>\n<g clip-path=\"url(#c%d)\">\n",
      id, op->ix, op->iy, op->iw, op->ih, id);
  b->clip_open = 1;
}

vis_status vis_svg_render(const vis_op *ops, size_t count, int width, int height, vis_color background,
                          unsigned char **out, size_t *out_size, char *msg, size_t msg_size) {
  if (!out || !out_size || (count && !ops) || width < 1 || height < 1) {
    if (msg && msg_size) snprintf(msg, msg_size, "svg: bad canvas size, display list or output pointers");
    return VIS_ERR_INVALID;
  }
  svg_buf b = {0};
  put(&b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
          "xmlns:xlink=\"http://www.w3.org/1999/xlink\" xml:space=\"preserve\" width=\"%d\" height=\"%d\" "
          "viewBox=\"0 0 %d %d\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"#%06X\"/>\n",
      width, height, width, height, background);
  for (size_t k = 0; k < count && !b.failed; k++) {
    switch (ops[k].kind) {
      case VIS_OP_POLYLINE: polyline(&b, &ops[k]); break;
      case VIS_OP_FILL: fill(&b, &ops[k]); break;
      case VIS_OP_CIRCLE: circle(&b, &ops[k]); break;
      case VIS_OP_TEXT: text(&b, &ops[k]); break;
      case VIS_OP_IMAGE: image(&b, &ops[k]); break;
      case VIS_OP_CLIP: clip(&b, &ops[k]); break;
      default: break;
    }
  }
  if (b.clip_open) put(&b, "</g>\n");
  put(&b, "</svg>\n");
  if (b.failed) {
    free(b.data);
    if (msg && msg_size) snprintf(msg, msg_size, "svg: out of memory");
    return VIS_ERR_NOMEM;
  }
  *out = (unsigned char *)b.data;
  *out_size = b.len;
  return VIS_OK;
}
