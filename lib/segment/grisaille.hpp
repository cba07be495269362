// Grisaille: the vitreous paint a glass painter fires onto the pieces (docs/segmentation.md,
// "Painted detail").  Lead draws only the outlines of the pieces; what lies inside them (eyes,
// a mouth, folds, feathers) is painted, as in Doyle and Mould's "Painted Stained Glass":
//
// - trace lines: thin, nearly opaque strokes along the photo's strong, connected fine edges
//   inside the pieces (not along the lead, which already draws those), with a brush's line
//   weight: fuller where the edge is strong, tapering to a point at the stroke's ends;
// - filled forms: a small dark form inside a piece (a pupil, a spot) filled with trace paint;
// - matting: a soft, light wash where the photo is darker than the lit part of its piece, so
//   that a piece shows the shading of the form it covers.
//
// Both are designed on the working copy and drawn at full size by draw_map (lines keep their
// full-size width and are anti-aliased there).  Paint stops light: the map's `paint` channel
// is the fraction stopped, and a pixel gives A (1 - P) C_final in every model.
#pragma once

#include "segment/tiling.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace vitrail::seg {

struct WindowPlan;

// The widest a trace line's stroke gets, as a multiple of Grisaille::line_width.
constexpr double max_line_weight = 1.3;

struct Grisaille {
  bool on = false;          // --paint > 0
  double line_width = 1.5;  // trace line width, full pixels
  cv::Mat1f line_distance;  // working size: distance (working px) to the nearest trace line (1e6 where none is near)
  cv::Mat1f line_opacity;   // working size: opacity of that nearest line, in [0, 1]
  cv::Mat1f line_weight;    // working size: that line's width there, as a multiple of line_width
  cv::Mat1f matting;        // working size: the wash's opacity, in [0, 1]
};

// Designs the paint of every piece of `plan` (labels, boundary) from the working copy at
// strength `strength` (--paint; 0 leaves it off); `faces` (working pixels) are traced finer.
Grisaille design_grisaille(const WindowPlan& plan, const WorkingCopy& wc, const std::vector<cv::Rect>& faces,
                           double strength);

// The paint of one full-size pixel: the trace line (its anti-aliased profile, faded out
// within two lead widths of the piece's boundary, where the lead draws the contour) layered
// with the matting.  inside(): the pixel's full-size distance to the lead's centreline (asked
// only where a line is, as it costs a search); sample(field) the bilinear sample of a
// working-size field there.
template <class Inside, class Sample>
float paint_at(const Grisaille& g, const Inside& inside, double lead_width, double scale, const Sample& sample) {
  const double d = sample(g.line_distance) * scale;
  const double width = g.line_width * sample(g.line_weight);
  double line = std::min(1.0, std::max(0.0, width / 2 + 0.5 - d));
  if (line > 0) {
    const double fade = std::min(1.0, std::max(0.0, (inside() - lead_width) / lead_width));
    line *= fade * sample(g.line_opacity);
  }
  const double wash = sample(g.matting);
  return static_cast<float>(1.0 - (1.0 - line) * (1.0 - wash));
}

// Per piece (by label), the mean of 1 - P over its working pixels: how much of its light the
// paint lets through, so that its glass can be chosen a little lighter and the painted piece
// still shows its colour on average.
std::vector<double> paint_transmission(const WindowPlan& plan, const Grisaille& g);

} // namespace vitrail::seg
