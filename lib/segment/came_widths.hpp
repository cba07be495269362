// Came of more than one width, as windows are leaded (issue 11): the border came round the
// frame is the widest, and the design's strongest outlines (the subject against its ground)
// take a wider came than the lines between the pieces of one form, so that the figure reads
// from across the church and the inner lines stay light.  planar_tiling gives every curve the
// came's width and the frame's curves the border came's; this widens the outlines.
#pragma once

#include "segment/planar_tiling.hpp"
#include "segment/window_plan.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace vitrail::seg {

// An outline is a curve between pieces of strongly different colour that lies along a contour
// of the photo: its score is the CIE76 difference between the photo's mean colours over the
// two pieces (not their glass, whose thickness is seeded: the lead does not change with
// --seed), times the share of its length on the contour.  As in
// Canny's hysteresis, a curve with a strong score is an outline, and so is a curve with a
// weak one that meets an outline at a junction, so that an outline runs on as one line where
// the form's edge continues and does not flicker from curve to curve.  Most of a tiling's
// curves follow contours between different glass, so the bounds are also relative: strong
// is among the best-scored `strong_share` of the inner lead's length, weak among the best
// `weak_share`; the outlines are the design's few main lines, not every boundary.
struct OutlineRule {
  double width = 0;                 // the outline came's face width (full pixels); no wider
                                    // than the tiling's lead_width: no outlines
  double strong_score = 20, weak_score = 10; // at least (Delta E x share on the contour)
  double strong_share = 0.1, weak_share = 0.25;
  double min_glass = 0; // full pixels: an outline is widened only while both its pieces keep
                        // this much glass, so that a wide came swallows no small piece (nor
                        // takes it under the tiling's smallest)
};

struct OutlineReport {
  int curves = 0;             // curves widened
  double length_fraction = 0; // their share of the length of the curves between pieces
};

// `pieces` by label (PieceGlass::mean); `contour` the photo's strong edges at working size
// (contour_field), `scale` full pixels per working pixel.  Deterministic.
OutlineReport widen_outlines(PlanarTiling& t, const std::vector<PieceGlass>& pieces, const cv::Mat1f& contour,
                             double scale, const OutlineRule& rule);

} // namespace vitrail::seg
