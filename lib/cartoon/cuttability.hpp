// Can a glazier cut this piece as drawn?  Measured on the piece's cut line (mm), rasterised
// finely enough (a quarter millimetre, or 96 pixels across a large piece):
// - its minimum width: the widest disc that, rolled about inside it, still reaches all of it
//   but its corners (a morphological opening that keeps the piece whole and loses no more than
//   its corners' share).  A piece narrower than --min-width-mm snaps when it is grozed.
// - a neck: the opening at --min-width-mm splits the piece in two (an hourglass).
// - inside curves deeper than half their mouth (and 5 mm) are deeper than a hand cutter's
//   score can follow: the glass breaks across them.
#pragma once

#include "segment/planar_tiling.hpp"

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

} // namespace vitrail::cartoon
