// vision/chart_opencv.cpp: the OpenCV adapter of vision/, the only C++ file of vision/.
// It measures Hershey text and rasterises the display list that the draw_*.c files build (vision/internal.h):
// anti-aliased lines, polygons and circles with sub-pixel positions, text through a coverage mask (so it
// can be rotated and blended), RGBA images; then it returns raw RGB rows (png.c encodes them: OpenCV's
// imgcodecs would pull in GDAL and cost every start of the program 0.2 s).
// Every entry point validates its arguments before OpenCV sees them and catches every exception.
#include "vision/internal.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <vector>

namespace {

constexpr int kShift = 4;             // fixed-point bits of sub-pixel coordinates
constexpr double kOne = 1 << kShift;  // 16
constexpr double kCoordLimit = 1e6;   // coordinates are clamped to +-this before fixed point

void put(char *msg, size_t size, const char *text) {
  if (msg && size) std::snprintf(msg, size, "%s", text);
}

int hershey(int font) {
  switch (font) {
    case VIS_FONT_SANS_DOUBLE: return cv::FONT_HERSHEY_DUPLEX;
    case VIS_FONT_SERIF: return cv::FONT_HERSHEY_TRIPLEX;
    default: return cv::FONT_HERSHEY_SIMPLEX;
  }
}

bool printable_ascii(const char *s) {
  if (!s) return false;
  for (const unsigned char *p = reinterpret_cast<const unsigned char *>(s); *p; ++p)
    if (*p < 0x20 || *p > 0x7E) return false;
  return true;
}

bool scale_ok(double scale) { return std::isfinite(scale) && scale > 0.01 && scale < 50.0; }

cv::Scalar bgr(vis_color c) {
  return cv::Scalar(c & 0xFFu, (c >> 8) & 0xFFu, (c >> 16) & 0xFFu);
}

int fixed(double v) {
  if (!std::isfinite(v)) v = 0.0;
  v = std::max(-kCoordLimit, std::min(kCoordLimit, v));
  return static_cast<int>(std::lround(v * kOne));
}

int thickness_of(int t) { return std::max(1, std::min(t, 64)); }

std::vector<cv::Point> fixed_points(const vis_point *p, size_t n, double dx, double dy) {
  std::vector<cv::Point> out;
  out.reserve(n);
  for (size_t k = 0; k < n; ++k) out.emplace_back(fixed(p[k].x + dx), fixed(p[k].y + dy));
  return out;
}

// Blends colour c into img through an 8-bit coverage mask placed at `at` (top-left), inside clip. Integer
// arithmetic (weights in 1/65025): the per-pixel rounding calls were a tenth of a chart's drawing time.
void blend_mask(cv::Mat &img, const cv::Mat &mask, cv::Point at, vis_color c, double alpha, const cv::Rect &clip) {
  cv::Rect area = cv::Rect(at.x, at.y, mask.cols, mask.rows) & clip;
  if (area.width <= 0 || area.height <= 0) return;
  const int b = c & 0xFFu, g = (c >> 8) & 0xFFu, r = (c >> 16) & 0xFFu;
  const int a = static_cast<int>(std::lround(std::max(0.0, std::min(1.0, alpha)) * 255.0));
  for (int yy = area.y; yy < area.y + area.height; ++yy) {
    const unsigned char *m = mask.ptr<unsigned char>(yy - at.y) + (area.x - at.x);
    unsigned char *px = img.ptr<unsigned char>(yy) + 3 * area.x;
    for (int xx = 0; xx < area.width; ++xx, px += 3) {
      if (!m[xx]) continue;
      const int f = m[xx] * a, keep = 65025 - f;
      px[0] = static_cast<unsigned char>((px[0] * keep + b * f + 32512) / 65025);
      px[1] = static_cast<unsigned char>((px[1] * keep + g * f + 32512) / 65025);
      px[2] = static_cast<unsigned char>((px[2] * keep + r * f + 32512) / 65025);
    }
  }
}

// Integer bounding box of points, widened by pad.
cv::Rect bounds(const vis_point *p, size_t n, double pad) {
  double x0 = kCoordLimit, y0 = kCoordLimit, x1 = -kCoordLimit, y1 = -kCoordLimit;
  for (size_t k = 0; k < n; ++k) {
    x0 = std::min(x0, p[k].x);
    y0 = std::min(y0, p[k].y);
    x1 = std::max(x1, p[k].x);
    y1 = std::max(y1, p[k].y);
  }
  x0 = std::max(x0, -kCoordLimit);
  y0 = std::max(y0, -kCoordLimit);
  x1 = std::min(x1, kCoordLimit);
  y1 = std::min(y1, kCoordLimit);
  if (x1 < x0 || y1 < y0) return cv::Rect();
  int ix = static_cast<int>(std::floor(x0 - pad)), iy = static_cast<int>(std::floor(y0 - pad));
  int ex = static_cast<int>(std::ceil(x1 + pad)) + 1, ey = static_cast<int>(std::ceil(y1 + pad)) + 1;
  return cv::Rect(ix, iy, ex - ix, ey - iy);
}

void draw_polyline(cv::Mat &img, const cv::Rect &clip, const vis_op &op) {
  if (!op.points || op.count == 0) return;
  const int t = thickness_of(op.thickness);
  cv::Mat roi = img(clip);
  const double dx = -clip.x, dy = -clip.y;
  if (op.count == 1) {
    cv::circle(roi, cv::Point(fixed(op.points[0].x + dx), fixed(op.points[0].y + dy)),
               static_cast<int>(std::lround(std::max(1.0, t * 0.75) * kOne)), bgr(op.color), cv::FILLED,
               cv::LINE_AA, kShift);
    return;
  }
  std::vector<std::vector<cv::Point>> polys{fixed_points(op.points, op.count, dx, dy)};
  cv::polylines(roi, polys, op.closed != 0, bgr(op.color), t, cv::LINE_AA, kShift);
}

void draw_fill(cv::Mat &img, const cv::Rect &clip, const vis_op &op) {
  if (!op.points || op.count < 3 || op.alpha <= 0.0) return;
  if (op.alpha >= 0.999) {
    cv::Mat roi = img(clip);
    std::vector<std::vector<cv::Point>> polys{fixed_points(op.points, op.count, -clip.x, -clip.y)};
    cv::fillPoly(roi, polys, bgr(op.color), cv::LINE_AA, kShift);
    return;
  }
  cv::Rect box = bounds(op.points, op.count, 2.0) & clip;
  if (box.width <= 0 || box.height <= 0) return;
  cv::Mat mask = cv::Mat::zeros(box.height, box.width, CV_8UC1);
  std::vector<std::vector<cv::Point>> polys{fixed_points(op.points, op.count, -box.x, -box.y)};
  cv::fillPoly(mask, polys, cv::Scalar(255), cv::LINE_AA, kShift);
  blend_mask(img, mask, box.tl(), op.color, op.alpha, clip);
}

void draw_circle(cv::Mat &img, const cv::Rect &clip, const vis_op &op) {
  if (!(op.radius > 0.0) || !std::isfinite(op.radius) || op.radius > 1e4) return;
  const int t = op.thickness <= 0 ? cv::FILLED : thickness_of(op.thickness);
  const int r = fixed(op.radius);
  if (op.alpha >= 0.999) {
    cv::Mat roi = img(clip);
    cv::circle(roi, cv::Point(fixed(op.x - clip.x), fixed(op.y - clip.y)), r, bgr(op.color), t, cv::LINE_AA,
               kShift);
    return;
  }
  const double pad = op.radius + std::max(1, op.thickness) + 2.0;
  cv::Rect box = cv::Rect(static_cast<int>(std::floor(op.x - pad)), static_cast<int>(std::floor(op.y - pad)),
                          static_cast<int>(2 * pad + 2), static_cast<int>(2 * pad + 2)) & clip;
  if (box.width <= 0 || box.height <= 0) return;
  cv::Mat mask = cv::Mat::zeros(box.height, box.width, CV_8UC1);
  cv::circle(mask, cv::Point(fixed(op.x - box.x), fixed(op.y - box.y)), r, cv::Scalar(255), t, cv::LINE_AA, kShift);
  blend_mask(img, mask, box.tl(), op.color, op.alpha, clip);
}

void draw_text(cv::Mat &img, const cv::Rect &clip, const vis_op &op) {
  const vis_text_line *line = op.text;
  if (!line || line->count == 0) return;
  if (!(line->width > 0.0) || line->width > 20000.0 || !(line->ascent >= 0.0) || line->ascent > 5000.0 ||
      !(line->descent >= 0.0) || line->descent > 5000.0)
    return;
  const int margin = 4 + line->thickness;
  const int w = static_cast<int>(std::ceil(line->width)) + 2 * margin;
  const int h = static_cast<int>(std::ceil(line->ascent + line->descent)) + 2 * margin;
  cv::Mat mask = cv::Mat::zeros(h, w, CV_8UC1);
  const double ox = margin, oy = margin + line->ascent; // baseline-left of the line in the mask
  const int t = thickness_of(line->thickness);
  for (size_t k = 0; k < line->count; ++k) {
    const vis_text_run &run = line->runs[k];
    if (run.kind == VIS_RUN_TEXT) {
      if (!printable_ascii(run.text) || !run.text[0] || !scale_ok(run.scale)) continue;
      cv::putText(mask, run.text, cv::Point(static_cast<int>(std::lround(ox + run.x)),
                                            static_cast<int>(std::lround(oy + run.y))),
                  hershey(op.font), run.scale, cv::Scalar(255), t, cv::LINE_AA);
    } else if (run.points && run.count >= 2) {
      std::vector<std::vector<cv::Point>> polys{fixed_points(run.points, run.count, ox, oy)};
      cv::polylines(mask, polys, false, cv::Scalar(255), t, cv::LINE_AA, kShift);
    }
  }
  if (op.rotated) cv::rotate(mask, mask, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Point at(static_cast<int>(std::lround(op.x)) - margin, static_cast<int>(std::lround(op.y)) - margin);
  blend_mask(img, mask, at, op.color, op.alpha > 0.0 ? op.alpha : 1.0, clip);
}

void draw_image(cv::Mat &img, const cv::Rect &clip, const vis_op &op) {
  if (!op.rgba || op.iw <= 0 || op.ih <= 0 || op.iw > 20000 || op.ih > 20000) return;
  cv::Rect area = cv::Rect(op.ix, op.iy, op.iw, op.ih) & clip;
  for (int yy = area.y; yy < area.y + area.height; ++yy) {
    const unsigned char *src = op.rgba + 4 * (static_cast<size_t>(yy - op.iy) * op.iw + (area.x - op.ix));
    unsigned char *px = img.ptr<unsigned char>(yy) + 3 * area.x;
    for (int xx = 0; xx < area.width; ++xx, src += 4, px += 3) {
      const int a = src[3];
      if (a == 0) continue;
      if (a == 255) {
        px[0] = src[2];
        px[1] = src[1];
        px[2] = src[0];
        continue;
      }
      px[0] = static_cast<unsigned char>((px[0] * (255 - a) + src[2] * a + 127) / 255);
      px[1] = static_cast<unsigned char>((px[1] * (255 - a) + src[1] * a + 127) / 255);
      px[2] = static_cast<unsigned char>((px[2] * (255 - a) + src[0] * a + 127) / 255);
    }
  }
}

void render(const vis_op *ops, size_t count, cv::Mat &img) {
  const cv::Rect full(0, 0, img.cols, img.rows);
  cv::Rect clip = full;
  for (size_t k = 0; k < count; ++k) {
    const vis_op &op = ops[k];
    if (op.kind == VIS_OP_CLIP) {
      clip = op.iw > 0 && op.ih > 0 ? (cv::Rect(op.ix, op.iy, op.iw, op.ih) & full) : full;
      continue;
    }
    if (clip.width <= 0 || clip.height <= 0) continue;
    switch (op.kind) {
      case VIS_OP_POLYLINE: draw_polyline(img, clip, op); break;
      case VIS_OP_FILL: draw_fill(img, clip, op); break;
      case VIS_OP_CIRCLE: draw_circle(img, clip, op); break;
      case VIS_OP_TEXT: draw_text(img, clip, op); break;
      case VIS_OP_IMAGE: draw_image(img, clip, op); break;
      default: break;
    }
  }
}

}  // namespace

extern "C" vis_status vis_backend_text_size(int font, double scale, int thickness, const char *ascii,
                                            double *width, double *ascent, double *descent) {
  if (!ascii || !printable_ascii(ascii) || !scale_ok(scale) || !width || !ascent || !descent)
    return VIS_ERR_INVALID;
  try {
    int baseline = 0;
    const int t = thickness_of(thickness);
    cv::Size size = cv::getTextSize(ascii[0] ? ascii : " ", hershey(font), scale, t, &baseline);
    *width = ascii[0] ? size.width : 0.0;
    *ascent = size.height;
    *descent = baseline;
    return VIS_OK;
  } catch (...) {
    return VIS_ERR_BACKEND;
  }
}

extern "C" vis_status vis_backend_render(const vis_op *ops, size_t count, int width, int height,
                                         vis_color background, unsigned char **out,
                                         size_t *out_size, char *msg, size_t msg_size) {
  if (!out || !out_size) {
    put(msg, msg_size, "render: no output pointers");
    return VIS_ERR_INVALID;
  }
  *out = nullptr;
  *out_size = 0;
  if (width < 1 || height < 1 || width > 20000 || height > 20000 || (count && !ops)) {
    put(msg, msg_size, "render: bad canvas size or display list");
    return VIS_ERR_INVALID;
  }
  try {
    cv::Mat img(height, width, CV_8UC3, bgr(background));
    render(ops, count, img);
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height) * 3u;
    std::unique_ptr<unsigned char, void (*)(void *)> bytes(static_cast<unsigned char *>(std::malloc(n)), std::free);
    if (!bytes) {
      put(msg, msg_size, "render: out of memory");
      return VIS_ERR_NOMEM;
    }
    cv::Mat rgb(height, width, CV_8UC3, bytes.get());  // converted in place into the caller's buffer
    cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
    *out = bytes.release();
    *out_size = n;
    return VIS_OK;
  } catch (const cv::Exception &e) {
    if (msg && msg_size) std::snprintf(msg, msg_size, "OpenCV: %s", e.what());
    return VIS_ERR_BACKEND;
  } catch (const std::bad_alloc &) {
    put(msg, msg_size, "render: out of memory");
    return VIS_ERR_NOMEM;
  } catch (const std::exception &e) {
    if (msg && msg_size) std::snprintf(msg, msg_size, "render: %s", e.what());
    return VIS_ERR_BACKEND;
  } catch (...) {
    put(msg, msg_size, "render: unknown C++ exception");
    return VIS_ERR_BACKEND;
  }
}
