// A bay as a glazier measures it (issue 17, item 2).  A piece's convex hull gives its bays as
// convexity defects, each spanning a chord of the hull; but the chord's ends are the hull's
// corners, and a narrow bay cut into a long side has the whole side for its chord (a bay 12 mm
// wide and 36 deep in a side 180 mm long measured as 36 deep across 180).  Its mouth is where
// it opens: the last points either side of its deepest point that still lie on the chord, and
// its depth is measured below that mouth.  The cartoon's warning (lib/cartoon/cuttability.cpp)
// and the relief cuts that mend the labels (relief_cuts.cpp) measure bays alike.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace vitrail::seg {

struct Bay {
  int from = 0, to = 0, far = 0; // contour indices: the mouth's ends, the deepest point
  double depth = 0, mouth = 0;   // contour units
};

// The bay of convexity defect `d` (OpenCV's: start, end, deepest point, depth x 256) of closed
// contour `c`.  A point lies on the chord within `on_chord` or a tenth of the defect's depth,
// whichever is more.
Bay bay_of(const std::vector<cv::Point>& c, const cv::Vec4i& d, double on_chord);

} // namespace vitrail::seg
