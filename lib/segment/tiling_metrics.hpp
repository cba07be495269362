// How good a tiling is, measured the same way for any window, vitrail's or another
// program's (docs/segmentation.md and issue 3):
//   tile_count, tile_area_px {min, median, max}, solidity {min, p05} (area / convex hull of
//   the pixel squares), mean_delta_e (CIELAB Delta E76 between the photo and each piece's
//   mean photo colour), lead_fraction (mean of 1 - coverage), disconnected_tiles,
//   glass_specks and glass_speck_px (8-connected parts of a piece's glass, coverage > 0, cut
//   off from the rest of it by lead: points of light in the lead), and
//   edge_on_lead_fraction: the share of the strong Canny edges of the simplified photo that
//   lie within 1.5 lead widths of lead (null when there is none).  The tests measure the
//   same qualities against the photo itself with code of their own
//   (tests/support/window_measures.hpp).
#pragma once

#include "core/json.hpp"
#include "segment/photo.hpp"
#include "segment/tiling.hpp"

#include <cstdint>
#include <vector>

namespace vitrail {

struct TilingView {
  int width = 0, height = 0;
  std::vector<std::int32_t> tiles; // per pixel: 0 lead, else the piece's id
  std::vector<float> coverage;     // per pixel: 1 glass, 0 lead
};

// Canny thresholds (on 8-bit grey of the simplified working copy) of a "strong" edge.
constexpr double strong_edge_low = 60, strong_edge_high = 150;
// Those edges of a working copy (8-bit, 255 on an edge).
cv::Mat strong_edges(const seg::WorkingCopy& wc);

// `photo` is the photo the window was made from (any size: it is compared at the window's).
Json tiling_metrics(const Photo& photo, const TilingView& window, double lead_width,
                    std::int64_t work_pixels);
// The same from the photo's working copy at the window's size, as the segmenter made it
// (segment reuses its own instead of simplifying the photo a second time).
Json tiling_metrics(const seg::WorkingCopy& wc, const TilingView& window, double lead_width);

// The default lead width for a photo of this size (also what segment uses).
double default_lead_width(int width, int height);

} // namespace vitrail
