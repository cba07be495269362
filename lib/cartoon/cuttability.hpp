// Can a glazier cut this piece as drawn?  Measured on the piece's cut line (mm) exactly, by
// polygon offsets (a raster of a 96th of the piece was 1.3 mm coarse on a 12 cm piece, and took
// a 10 mm disc through an 8 mm neck):
// - its minimum width (to 0.05 mm): the widest disc that, rolled about inside it, still reaches
//   all of it but its corners (a morphological opening that keeps the piece whole and loses no
//   more than its corners' share).  A piece narrower than --min-width-mm snaps when it is grozed.
// - a neck: moved in by half of --min-width-mm, the piece falls in two (an hourglass).
// - inside curves deeper than half their mouth (and 5 mm) are deeper than a hand cutter's
//   score can follow: the glass breaks across them.  The mouth is where the bay opens.
#pragma once

#include "segment/planar_tiling.hpp"

#include <string>
#include <vector>

namespace vitrail::cartoon {

struct InsideCurve {
  double depth_mm = 0, mouth_mm = 0;
};

struct Cuttability {
  double min_width_mm = 0;
  bool narrow = false, neck = false; // at the --min-width-mm asked for
  seg::Pt label;                     // the centre of the largest disc inside the piece
  std::vector<InsideCurve> inside_curves;
};

Cuttability measure_cuttability(const std::vector<std::vector<seg::Pt>>& cut, double min_width_mm);

// What a glazier could not cut as drawn.
struct Warning {
  int piece = 0;
  std::string kind;    // "narrow", "neck", "inside-curve" or "hole"
  std::string message; // for people: what and by how much
};

// The warnings for piece `id`, whose cut line is `cut` (mm; empty when moving the centreline in
// by half the heart, `heart_mm` / 2, left nothing), whose centreline has `holes` holes (other
// pieces inside it), measured by measure_cuttability as `c`: narrower than `min_width_mm`
// throughout ("narrow", a sliver when nothing is left), a neck under it between wider parts
// ("neck"), each inside curve ("inside-curve"), and a hole ("hole").
std::vector<Warning> cut_warnings(int id, const std::vector<std::vector<seg::Pt>>& cut, std::size_t holes,
                                  const Cuttability& c, double heart_mm, double min_width_mm);

} // namespace vitrail::cartoon
