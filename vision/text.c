/* vision/text.c: lays out one line of UTF-8 markup text into Hershey-font runs and glyph strokes.
 *
 * The Hershey fonts of OpenCV draw printable ASCII only. Superscripts ("^{...}") and subscripts ("_{...}")
 * are smaller runs shifted up or down; the few non-ASCII characters charts need (Greek letters of the
 * seed's symbols, ×, ±, ≤ ...) are drawn as polylines sized to the font's cap height.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vision/internal.h"

/* Cap height of the Hershey fonts at scale 1 [px]. */
#define HERSHEY_CAP 21.0
#define SCRIPT_SCALE 0.68
#define MAX_DEPTH 4

/* Glyph strokes in cap-height units, v upwards from the baseline. A stroke ends at a NAN pair; the glyph
 * ends at a second one. CIRCLE(cx, cy, r) marks a full circle. */
#define END NAN, NAN
#define CIRCLE_TAG 1e9
#define CIRCLE(cx, cy, r) CIRCLE_TAG, 0.0, cx, cy, r, 0.0, END

typedef struct {
  unsigned codepoint;
  double advance;
  const double *strokes;
} glyph;

static const double g_delta_upper[] = {0.05, 0.0, 0.45, 1.0, 0.85, 0.0, 0.05, 0.0, END, END};
static const double g_delta_lower[] = {0.58, 0.95, 0.38, 1.0, 0.22, 0.93, 0.24, 0.8, 0.45, 0.63, 0.62, 0.46,
                                       0.65, 0.28, 0.56, 0.08, 0.36, 0.0, 0.16, 0.07, 0.06, 0.27, 0.1,
                                       0.45, 0.26, 0.59, 0.45, 0.63, END, END};
static const double g_partial[] = {CIRCLE(0.38, 0.3, 0.3), 0.68, 0.3, 0.7, 0.52, 0.66, 0.74, 0.56, 0.9,
                                   0.42, 1.0, 0.27, 0.99, 0.15, 0.91, END, END};
static const double g_mu[] = {0.1,  -0.33, 0.1,  0.67, END,  0.1,  0.22, 0.18, 0.07, 0.31, 0.0,
                              0.46, 0.02,  0.58, 0.12, 0.64, 0.26, END,  0.64, 0.67, 0.64, 0.08,
                              0.7,  0.0,   0.76, 0.02, END,  END};
static const double g_sigma[] = {CIRCLE(0.36, 0.32, 0.32), 0.36, 0.64, 0.86, 0.64, END, END};
static const double g_tau[] = {0.05, 0.64, 0.75, 0.64, END, 0.4, 0.64, 0.4, 0.1, 0.48, 0.0, 0.6, 0.04, END, END};
static const double g_dot[] = {CIRCLE(0.2, 0.42, 0.05), CIRCLE(0.2, 0.42, 0.02), END};
static const double g_plusminus[] = {0.1, 0.55, 0.75, 0.55, END, 0.425, 0.23, 0.425, 0.87, END,
                                     0.1, 0.02, 0.75, 0.02, END, END};
static const double g_times[] = {0.14, 0.16, 0.6, 0.62, END, 0.14, 0.62, 0.6, 0.16, END, END};
static const double g_degree[] = {CIRCLE(0.22, 0.86, 0.14), END};
static const double g_le[] = {0.75, 0.88, 0.1, 0.6, 0.75, 0.32, END, 0.1, 0.08, 0.75, 0.08, END, END};
static const double g_ge[] = {0.1, 0.88, 0.75, 0.6, 0.1, 0.32, END, 0.1, 0.08, 0.75, 0.08, END, END};
static const double g_approx[] = {0.1,  0.62, 0.24, 0.7,  0.42, 0.64, 0.6, 0.58, 0.75, 0.66, END,
                                  0.1,  0.34, 0.24, 0.42, 0.42, 0.36, 0.6, 0.3,  0.75, 0.38, END, END};

static const double g_sqrt[] = {0.0, 0.42, 0.14, 0.5, 0.38, -0.05, 0.72, 1.12, 1.0, 1.12, END, END};
static const double g_infinity[] = {CIRCLE(0.27, 0.36, 0.2), CIRCLE(0.67, 0.36, 0.2), END};
static const double g_arrow[] = {0.08, 0.4, 0.9, 0.4, END, 0.68, 0.6, 0.9, 0.4, 0.68, 0.2, END, END};
static const double g_neq[] = {0.1, 0.52, 0.75, 0.52, END, 0.1, 0.26, 0.75, 0.26, END, 0.58, 0.72, 0.28, 0.06, END, END};

static const glyph glyphs[] = {
    {0x221A, 1.05, g_sqrt},        {0x221E, 0.95, g_infinity},   {0x2192, 1.0, g_arrow},
    {0x2260, 0.9, g_neq},
    {0x0394, 0.95, g_delta_upper}, {0x03B4, 0.8, g_delta_lower}, {0x2202, 0.9, g_partial},
    {0x03BC, 0.9, g_mu},           {0x00B5, 0.9, g_mu},          {0x03C3, 0.95, g_sigma},
    {0x03C4, 0.85, g_tau},         {0x00B7, 0.42, g_dot},        {0x22C5, 0.42, g_dot},
    {0x00B1, 0.9, g_plusminus},    {0x00D7, 0.78, g_times},      {0x00B0, 0.5, g_degree},
    {0x2264, 0.9, g_le},           {0x2265, 0.9, g_ge},          {0x2248, 0.9, g_approx},
};

typedef struct {
  vis_arena *arena;
  int font, thickness;
  double cap;              /* cap height of normal text [px] */
  vis_text_run *runs;      /* malloc'd while building */
  size_t count, capacity;
  double pen;              /* x of the next run */
  double ascent, descent;
  char buf[512];
  size_t len;
  double size[MAX_DEPTH + 1], shift[MAX_DEPTH + 1]; /* per script depth: relative size, baseline shift */
  int depth;
  int ok;
} builder;

static vis_text_run *new_run(builder *b) {
  if (b->count == b->capacity) {
    size_t cap = b->capacity ? 2 * b->capacity : 8;
    vis_text_run *grown = realloc(b->runs, cap * sizeof *grown);
    if (!grown) {
      b->ok = 0;
      return NULL;
    }
    b->runs = grown;
    b->capacity = cap;
  }
  vis_text_run *r = &b->runs[b->count++];
  memset(r, 0, sizeof *r);
  return r;
}

static void flush(builder *b) {
  if (!b->len || !b->ok) {
    b->len = 0;
    return;
  }
  b->buf[b->len] = '\0';
  double rel = b->size[b->depth], shift = b->shift[b->depth];
  double scale = b->cap * rel / HERSHEY_CAP;
  double w = 0, asc = 0, desc = 0;
  if (vis_backend_text_size(b->font, scale, b->thickness, b->buf, &w, &asc, &desc) != VIS_OK) {
    b->ok = 0;
    return;
  }
  vis_text_run *r = new_run(b);
  if (!r) return;
  r->kind = VIS_RUN_TEXT;
  r->text = vis_arena_strdup(b->arena, b->buf);
  if (!r->text) b->ok = 0;
  r->scale = scale;
  r->x = b->pen;
  r->y = shift;
  r->width = w;
  r->size = b->cap * rel;
  b->pen += w;
  if (asc - shift > b->ascent) b->ascent = asc - shift;
  if (desc + shift > b->descent) b->descent = desc + shift;
  b->len = 0;
}

static void put_ascii(builder *b, char c) {
  if (b->len + 1 >= sizeof b->buf) flush(b);
  b->buf[b->len++] = c;
}

/* One stroke of a glyph as a STROKE run; the first stroke of a glyph carries its UTF-8 text (else NULL). */
static void add_stroke(builder *b, const double *uv, size_t n, double unit, double shift, const char *utf8,
                       double advance) {
  vis_text_run *r = new_run(b);
  if (!r) return;
  r->text = utf8;
  r->x = b->pen;
  r->y = shift;
  r->width = advance;
  r->size = unit;
  vis_point *pts = vis_arena_alloc(b->arena, n * sizeof *pts);
  if (!pts) {
    b->ok = 0;
    return;
  }
  for (size_t k = 0; k < n; k++) {
    pts[k].x = b->pen + uv[2 * k] * unit;
    pts[k].y = shift - uv[2 * k + 1] * unit;
    if (-pts[k].y > b->ascent) b->ascent = -pts[k].y;
    if (pts[k].y > b->descent) b->descent = pts[k].y;
  }
  r->kind = VIS_RUN_STROKE;
  r->points = pts;
  r->count = n;
}

/* The UTF-8 bytes of code point cp (below U+10000) in the arena; NULL when out of memory. */
static const char *utf8_of(builder *b, unsigned cp) {
  char buf[4];
  if (cp < 0x800) buf[0] = (char)(0xC0 | (cp >> 6)), buf[1] = (char)(0x80 | (cp & 0x3F)), buf[2] = 0;
  else buf[0] = (char)(0xE0 | (cp >> 12)), buf[1] = (char)(0x80 | ((cp >> 6) & 0x3F)), buf[2] = (char)(0x80 | (cp & 0x3F)), buf[3] = 0;
  char *out = vis_arena_strdup(b->arena, buf);
  if (!out) b->ok = 0;
  return out;
}

static void put_glyph(builder *b, const glyph *g) {
  flush(b);
  if (!b->ok) return;
  double unit = b->cap * b->size[b->depth], shift = b->shift[b->depth];
  const char *utf8 = utf8_of(b, g->codepoint);
  const double *s = g->strokes;
  while (!isnan(s[0])) {
    if (s[0] == CIRCLE_TAG) {
      double cx = s[2], cy = s[3], rad = s[4];
      double uv[2 * 17];
      for (int k = 0; k <= 16; k++) {
        double a = 2.0 * 3.14159265358979323846 * k / 16.0;
        uv[2 * k] = cx + rad * cos(a);
        uv[2 * k + 1] = cy + rad * sin(a);
      }
      add_stroke(b, uv, 17, unit, shift, utf8, g->advance * unit);
      utf8 = NULL;
      s += 6;
      s += 2; /* the END of the circle */
      continue;
    }
    size_t n = 0;
    while (!isnan(s[2 * n])) n++;
    add_stroke(b, s, n, unit, shift, utf8, g->advance * unit);
    utf8 = NULL;
    s += 2 * n + 2;
  }
  b->pen += g->advance * unit;
}

/* Decodes one UTF-8 character at *p (advancing it); invalid bytes give '?'. */
static unsigned next_codepoint(const unsigned char **p) {
  const unsigned char *s = *p;
  unsigned c = s[0];
  if (c < 0x80) {
    *p = s + 1;
    return c;
  }
  int extra = (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
  if (extra < 0) {
    *p = s + 1;
    return '?';
  }
  unsigned cp = c & (0x3F >> extra);
  for (int k = 1; k <= extra; k++) {
    if ((s[k] & 0xC0) != 0x80) {
      *p = s + k;
      return '?';
    }
    cp = (cp << 6) | (s[k] & 0x3F);
  }
  *p = s + extra + 1;
  return cp;
}

static void push_script(builder *b, int up) {
  flush(b);
  if (b->depth >= MAX_DEPTH) {
    b->depth++; /* counted, drawn at the deepest size */
    return;
  }
  double parent = b->size[b->depth], pshift = b->shift[b->depth];
  b->depth++;
  b->size[b->depth] = parent * SCRIPT_SCALE;
  b->shift[b->depth] = pshift + (up ? -0.52 : 0.3) * b->cap * parent;
}

static void pop_script(builder *b) {
  flush(b);
  if (b->depth > 0) b->depth--;
}

vis_text_line *vis_text_layout(vis_arena *arena, const char *markup, int font, double cap_px, int thickness) {
  builder b;
  memset(&b, 0, sizeof b);
  b.arena = arena;
  b.font = font;
  b.thickness = thickness < 1 ? 1 : thickness;
  b.cap = cap_px > 1.0 ? cap_px : 1.0;
  b.size[0] = 1.0;
  b.ok = 1;
  /* an empty line still has the font's height */
  double w = 0, asc = 0, desc = 0;
  if (vis_backend_text_size(font, b.cap / HERSHEY_CAP, b.thickness, "H", &w, &asc, &desc) != VIS_OK) return NULL;
  b.ascent = asc;
  b.descent = desc;

  const unsigned char *p = (const unsigned char *)(markup ? markup : "");
  int real_depth = 0; /* depth including levels beyond MAX_DEPTH */
  while (*p && b.ok) {
    if ((*p == '^' || *p == '_') && p[1] == '{') {
      push_script(&b, *p == '^');
      real_depth++;
      p += 2;
      continue;
    }
    if (*p == '}' && real_depth > 0) {
      real_depth--;
      if (b.depth > MAX_DEPTH) b.depth--;
      else pop_script(&b);
      p++;
      continue;
    }
    unsigned cp = next_codepoint(&p);
    if (cp >= 0x20 && cp < 0x7F) {
      put_ascii(&b, (char)cp);
      continue;
    }
    if (cp == '\t' || cp == 0x00A0 || cp == 0x2009 || cp == 0x202F) {
      put_ascii(&b, ' ');
      continue;
    }
    if (cp == 0x2212 || cp == 0x2013 || cp == 0x2010 || cp == 0x2011) {
      put_ascii(&b, '-');
      continue;
    }
    if (cp == 0x2014) {
      put_ascii(&b, '-');
      put_ascii(&b, '-');
      continue;
    }
    if (cp == 0x00BD || cp == 0x00BC || cp == 0x00BE) {
      const char *frac = cp == 0x00BD ? "1/2" : cp == 0x00BC ? "1/4" : "3/4";
      for (const char *q = frac; *q; q++) put_ascii(&b, *q);
      continue;
    }
    if (cp == 0x2026) {
      for (int k = 0; k < 3; k++) put_ascii(&b, '.');
      continue;
    }
    if (cp == 0x00B2 || cp == 0x00B3 || cp == 0x00B9) {
      push_script(&b, 1);
      put_ascii(&b, cp == 0x00B2 ? '2' : cp == 0x00B3 ? '3' : '1');
      pop_script(&b);
      continue;
    }
    const glyph *g = NULL;
    for (size_t k = 0; k < sizeof glyphs / sizeof glyphs[0]; k++)
      if (glyphs[k].codepoint == cp) g = &glyphs[k];
    if (g) put_glyph(&b, g);
    else put_ascii(&b, '?');
  }
  flush(&b);
  vis_text_line *line = NULL;
  if (b.ok) {
    line = vis_arena_alloc(arena, sizeof *line);
    vis_text_run *runs = b.count ? vis_arena_alloc(arena, b.count * sizeof *runs) : NULL;
    if (line && (runs || !b.count)) {
      if (b.count) memcpy(runs, b.runs, b.count * sizeof *runs);
      line->runs = runs;
      line->count = b.count;
      line->width = b.pen;
      line->ascent = b.ascent;
      line->descent = b.descent;
      line->thickness = b.thickness;
    } else {
      line = NULL;
    }
  }
  free(b.runs);
  return line;
}
