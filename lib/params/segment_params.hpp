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
  std::optional<double> lead_mm;        // --lead-mm: the came's face width, in mm of the window
  double outline_lead = 1.5;            // --outline-lead: outline came, in came widths
  double frame_lead = 1.6;              // --frame-lead: border came, in came widths
  std::string palette;                  // --palette: cathedral|heraldic|photo|FILE
  std::string glass_for;                // --glass-for: paper|physical (render, sequence: --model)
  double smooth = 1;                    // --smooth: Mould's disc radius, in lead widths
  std::optional<double> min_tile_area;  // --min-tile-area (px); default from the tile size
  std::int64_t seed = 0;                // --seed: glass texture and tie-breaking
  double glass_variation = 1;           // --glass-variation: thickness/normal variation scale
  double paint = 1;                     // --paint: grisaille strength, 0 none
  double focus = 1;                     // --focus: pieces smaller on the subject, 0 even
  double bubbles = 0;                   // --bubbles: mean seeds (air bubbles) per piece
  double streaks = 0;                   // --streaks: streaky glass, 0..1
  std::string surface;                  // --surface: ream|hammered|rippled
  double surface_depth = 1;             // --surface-depth: relief scale of the surface
  double blown = 0;                     // --blown: hand-blown thickness variation, 0..1
  std::int64_t work_pixels = 0;         // --work-pixels: size of the segmented working copy
  std::string preview;                  // --preview FILE.png: flat unlit window, sRGB
  std::string save_map;                 // --save-map MAP.exr (render, sequence)
  std::string pattern;                  // --pattern FILE.svg|FILE.pdf: the cartoon
  std::string cut_list;                 // --cut-list FILE.csv
  double heart_mm = 1.6;                // --heart-mm: the came's heart
  double min_width_mm = 6;              // --min-width-mm: narrower pieces are warned of
  std::string page;                     // --page: a4|letter, for a PDF pattern
};

} // namespace vitrail
