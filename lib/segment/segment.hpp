// `vitrail segment` and `vitrail render`: photo in, stained-glass map source out
// (docs/map-source.md, docs/segmentation.md), and in `render` straight on to relighting, in
// one process.
//
// The tiling runs on a working copy of at most --work-pixels pixels, so its cost does not
// grow with the photo; the lead and glass are drawn at the photo's full size.
#pragma once

#include "core/json.hpp"
#include "core/log.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "params/params.hpp"
#include "segment/photo.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace vitrail {

namespace cartoon {
struct Pattern; // cartoon/pattern.hpp
}

// The sizes that follow from the options and the photo's size (full-size pixels).
struct TilingTargets {
  int tiles = 0;           // target number of pieces
  double lead_width = 2;   // px: the came between pieces
  double outline_width = 2; // px: the came on the strongest outlines (--outline-lead)
  double frame_width = 2;  // px: the border came (--frame-lead)
  double min_area = 0;     // px, glass only
  int min_side = 16;       // smallest photo side that holds one piece inside the frame
  // A window of a physical size (issue 22, item 2): its came is real, and the pieces it holds
  // follow from its area and the came, the lead at most about lead_budget of it.
  bool physical = false;
  int asked_tiles = 0;    // --tiles (or --tile-size's count) when given, else 0
  int max_tiles = 0;      // physical: the most pieces the lead budget allows
  double frame_share = 0; // physical: the border came's share of the window
  double mm_per_px = 1;   // millimetres of the window (1 m wide unless given) per photo pixel
  std::vector<std::string> notes; // requests met only as closely as they can be (stderr, --json)
};
// The came a window of a physical size gets unless --lead-mm or --lead-width says otherwise:
// 3/16 inch, the commonest lead came for panels (4.8 mm across its face).
constexpr double physical_came_mm = 4.8;
// The lead's share of a window that a glazier would draw at most (issue 22, item 2), and the
// part of it the border may take before it is drawn narrower (never below the inner came).
constexpr double lead_budget = 0.15, frame_budget = 0.075;
// `window_width_m`, when given (--window-width), makes the window physical, as --lead-mm does
// (on a window 1 m wide by default); it turns millimetres into pixels of the photo.
TilingTargets tiling_targets(const SegmentParams& p, int width, int height, std::optional<double> window_width_m);
// The targets as --json reports them (tiling.targets).
Json targets_json(const TilingTargets& t);

struct GlassReport {
  std::string model = "paper"; // whose lit appearance chose the glass (vitrail:glass_for)
  int pieces = 0, unreachable = 0;
  double worst_delta_e = 0;
  int far_from_palette = 0;      // pieces farther than far_from_palette_delta_e from every glass
  double farthest_delta_e = 0;   // the farthest piece's Delta E from its glass
};

struct SegmentResult {
  MapSource map;
  TilingTargets targets;
  GlassReport glass;
  std::vector<std::array<float, 3>> shown; // per tile id: what the piece shows in the default light
  Json stats;   // tiling_metrics(), when asked for
  Json paint;   // paint_metrics() with the strength and the faces found, when asked for
  Json timings; // per stage, ms
  int work_width = 0, work_height = 0;
  int faces = 0; // faces found for the painter
  std::vector<std::array<int, 4>> subjects; // subjects found (subject.hpp): x, y, width, height in photo pixels
  int outline_curves = 0;            // curves given the outline came
  double outline_length_fraction = 0; // their share of the lead between pieces, by length
  int pinched_pieces = 0, threaded_pieces = 0; // glass the cames still part or thin to a thread
                                                // (glass_bodies.hpp): 0
  int orientation = 1; // the photo's EXIF orientation, applied (segment_photo_file)
  // The cartoon, made when --pattern, --cut-list or --json asks for it.
  std::shared_ptr<const cartoon::Pattern> pattern;
};

// The whole segmentation of an in-memory photo.  Errors: --palette (usage / input).
Result<SegmentResult> segment_photo(const Photo& photo, const Params& params, const Log& log,
                                    bool with_stats);

// Reads the photo (checks --max-pixels and the minimum size before decoding), segments it.
Result<SegmentResult> segment_photo_file(const std::string& photo_path, const Params& params,
                                         const Log& log, bool with_stats);

// `render` and `sequence` light the window with --model, so the glass is chosen for it.
Params glass_for_the_model(const Params& params);

// --json's report of the glass choice.
Json glass_json(const GlassReport& g);

// --save-map's checks before any work: an OpenEXR name, not standard output, a destination
// that can be written.  Errors name --save-map.
Status check_save_map(const std::string& path);

Result<Json> segment_file(const std::string& photo_path, const std::string& map_path,
                          const Params& params, const Log& log);

Result<Json> render_file(const std::string& photo_path, const std::string& out_path,
                         const Params& params, const Log& log);

// The flat window (the preview): each piece's colour as the default light shows it
// (`shown`, by tile id), times coverage; lead black; linear RGB.
Planes flat_window(const MapSource& map, const std::vector<std::array<float, 3>>& shown);

} // namespace vitrail
