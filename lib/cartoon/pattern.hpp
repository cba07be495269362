// The cartoon (design.md §9, issue 12): the window's pieces as a glazier cuts and leads them,
// in millimetres, from the planar tiling's curves (segment/planar_tiling.hpp), the same curves
// that the map's lead is drawn from.
//
// A piece's cut line is its lead centreline moved inward by half the came's heart: the heart
// is the web between the came's two flanges, and the glass goes up to it.  Its visible glass
// ends where the came's face covers it: --lead-mm between pieces, wider on the outlines
// (--outline-lead) and round the border (--frame-lead); the heart is the same in all three.
#pragma once

#include "cartoon/cuttability.hpp"
#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "core/result.hpp"
#include "segment/planar_tiling.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace vitrail::cartoon {

using seg::Pt;

// What the segmentation knows of each piece: its glass's name and sheet colour, and the
// colour it shows lit (both linear RGB).
struct PieceGlass {
  std::string glass;
  std::array<float, 3> sheet{1, 1, 1};
  std::array<float, 3> shown{1, 1, 1};
};

// Measurements of cut lines by their key (the cut line's points and the width asked for): the
// segmenter makes the pattern again after each mending, of which most pieces come out as they
// went in.  Not shared between threads.
using CuttabilityCache = std::unordered_map<std::uint64_t, Cuttability>;

struct PatternSettings {
  double window_width_m = 1;
  double heart_mm = 1.6;     // --heart-mm
  double min_width_mm = 6;   // --min-width-mm: narrower than this, a piece is warned of
  int threads = 1;           // pieces are measured in parallel; the pattern does not depend on it
  CuttabilityCache* cache = nullptr; // when given, looked in first and filled
};

struct CutPiece {
  int id = 0;                 // the map's tile value
  std::string glass;          // the glass's name
  std::string colour;         // "#rrggbb", the lit colour (sRGB)
  std::vector<std::vector<Pt>> cut; // the cut line's closed paths (mm); holes run the other way
  std::vector<std::vector<Pt>> centreline; // the outlines on the lead's centreline (mm)
  double area_mm2 = 0, perimeter_mm = 0, width_mm = 0, height_mm = 0;
  double min_width_mm = 0;    // the widest disc that reaches all of the piece but its corners
  double centreline_mm2 = 0;  // inside the lead's centreline (the piece's share of the lead)
  Pt label;                   // the centre of the largest disc inside it: where its number goes
};

struct GlassTotal {
  std::string glass, colour; // the sheet's colour (sRGB)
  int pieces = 0;
  double area_mm2 = 0;
};

struct LeadLine {
  std::vector<Pt> pts; // a curve's centreline (mm)
  double face_mm = 0;  // its came's face width
};

struct Came {
  std::string use;    // "inside" (between the pieces of a form), "outline" or "border"
  double face_mm = 0;
  double length_m = 0;
};

struct Pattern {
  double width_mm = 0, height_mm = 0; // the window
  double mm_per_px = 1;               // of the full-size map
  double face_mm = 0, heart_mm = 0, min_width_mm = 0; // face_mm: the came between pieces
  std::vector<CutPiece> pieces;       // by id, 1..n (pieces[0] is id 1)
  std::vector<LeadLine> lead;         // every curve's came, the frame's included
  double lead_length_m = 0;
  std::vector<Came> cames;            // the lengths of each width of came: the glazier's order
  int solder_joints = 0;              // junctions where three or more cames meet
  int most_cames_at_a_joint = 0;      // the most cames that meet at one joint (a glazier solders four at most)
  double closest_joints_mm = 0;       // the least distance between two joints (0 with fewer than two)
  std::vector<GlassTotal> glasses;    // the key: each glass, most pieces first
  std::vector<Warning> warnings;
};

// The pattern of `tiling` (full-size pixels, `width` of them across the window);
// `glass[id]` for each piece id (index 0 unused).
Pattern make_pattern(const seg::PlanarTiling& tiling, const std::vector<PieceGlass>& glass, const PatternSettings& s);

// --json's "pattern" object.
Json pattern_json(const Pattern& p);

// "#rrggbb" of a linear RGB colour.
std::string srgb_hex(const std::array<float, 3>& linear);

// The writers (atomically, committed with `defer` when given).  Errors name the file.
Status write_pattern_svg(const Pattern& p, const std::string& path, PendingFiles* defer);
Status write_pattern_pdf(const Pattern& p, const std::string& path, const std::string& page, PendingFiles* defer);
Status write_cut_list(const Pattern& p, const std::string& path, PendingFiles* defer);

// --pattern's format from its name: "svg" or "pdf"; a usage error naming --pattern otherwise.
Result<std::string> pattern_format(const std::string& path);

} // namespace vitrail::cartoon
