// Parameters of `vitrail segment` (and of `render`, which segments first).  Their names,
// ranges, defaults and help are in the table section lib/params/segment_params.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vitrail {

struct SegmentParams {
  std::int64_t tiles = 0;               // --tiles: target number of glass pieces
  std::optional<double> tile_size_px;   // --tile-size: mean piece side (px), instead of --tiles
  std::optional<double> lead_width_px;  // --lead-width (px); default from the image size
  std::string palette;                  // --palette: cathedral|heraldic|photo|FILE
  double smooth = 1;                    // --smooth: Mould's disc radius, in lead widths
  std::optional<double> min_tile_area;  // --min-tile-area (px); default from the tile size
  std::int64_t seed = 0;                // --seed: glass texture and tie-breaking
  double glass_variation = 1;           // --glass-variation: thickness/normal variation scale
  std::int64_t work_pixels = 0;         // --work-pixels: size of the segmented working copy
  std::string preview;                  // --preview FILE.png: flat unlit window, sRGB
  std::string save_map;                 // --save-map MAP.exr (render, sequence)
};

} // namespace vitrail
