/* vision/colormap.c: the sequential (viridis) and diverging (ColorBrewer RdBu) colour maps. Both read
 * well for the common colour-vision deficiencies and print in grey as a monotone (sequential) or
 * two-sided (diverging) ramp. */
#include <math.h>

#include "vision/internal.h"

/* viridis (matplotlib) at t = 0, 1/8, ..., 1 */
static const vis_color viridis[] = {0x440154u, 0x48247Au, 0x3B528Bu, 0x2C728Eu, 0x21918Cu,
                                    0x28AE80u, 0x5EC962u, 0xADDC30u, 0xFDE725u};
/* RdBu, 9 classes, from red (low) through near-white (centre) to blue (high) */
static const vis_color rdbu[] = {0xB2182Bu, 0xD6604Du, 0xF4A582u, 0xFDDBC7u, 0xF7F7F7u,
                                 0xD1E5F0u, 0x92C5DEu, 0x4393C3u, 0x2166ACu};

/* a + f (b - a) per channel, f in [0, 1], rounded (integer arithmetic: called once per heat-map pixel) */
static vis_color mix(vis_color a, vis_color b, double f) {
  const int w = (int)(f * 4096.0 + 0.5);
  vis_color out = 0;
  for (int shift = 0; shift <= 16; shift += 8) {
    int ca = (int)((a >> shift) & 0xFFu), cb = (int)((b >> shift) & 0xFFu);
    int c = (ca * 4096 + w * (cb - ca) + 2048) >> 12;
    out |= (vis_color)(c < 0 ? 0 : c > 255 ? 255 : c) << shift;
  }
  return out;
}

vis_color vis_colormap_at(vis_colormap map, double t, vis_color no_data) {
  if (!isfinite(t)) return no_data;
  if (t < 0.0) t = 0.0;
  if (t > 1.0) t = 1.0;
  const vis_color *anchors = map == VIS_COLORMAP_DIVERGING ? rdbu : viridis;
  const int n = 9;
  double pos = t * (n - 1);
  int k = (int)floor(pos);
  if (k >= n - 1) return anchors[n - 1];
  return mix(anchors[k], anchors[k + 1], pos - k);
}
