// The window's one geometry (issue 12, design.md §9): the pieces as a planar subdivision.
// Every boundary between two pieces, or between a piece and the frame, is one curve that both
// share; the junctions where three or more meet are explicit.  The map's lead and coverage
// (draw_map.cpp), the cartoon and the cut list (lib/cartoon) are all drawn from these curves,
// so they agree.
//
// The curves are traced along the cracks between the working copy's pixels of different
// labels and faired (Mould's smoothing, done on the curves): the staircase goes, and each
// junction relaxes towards the point where its curves pull equally, which is where they
// meet at 120 degrees when three meet and the form allows.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace vitrail::seg {

struct Pt {
  double x = 0, y = 0;
};

// One shared boundary: `pts` run from junction `from` to junction `to` (both -1 for a closed
// curve round an island, whose last point equals its first).  Piece `right` lies on the right
// of the direction of travel as the image is seen (y down), `left` on the left; 0 is the
// frame (outside the window).  Full-size pixels, origin at the image's top left corner.
struct Curve {
  std::vector<Pt> pts;
  int left = 0, right = 0;
  int from = -1, to = -1;
  double width = 0; // the face width of its came (full pixels): lead_width, frame_width, or
                    // wider on an outline (came_widths.hpp)
  bool frame() const { return left == 0 || right == 0; }
};

struct Junction {
  Pt p;
  int degree = 0;        // curves that meet here (3 or more, or 2 at a corner of the frame)
  bool on_frame = false; // on the frame's centreline
};

// A curve as one piece's outline uses it: reversed so that the piece is on its right.
struct CurveUse {
  int curve = 0;
  bool reversed = false;
};

struct PlanarTiling {
  int width = 0, height = 0; // full size
  double lead_width = 0;     // the face width of the came between pieces (full pixels)
  double frame_width = 0;    // the border came's; the frame's centreline is half of it in from
                             // the image's edge
  int pieces = 0;            // pieces 1..pieces
  std::vector<Junction> junctions;
  std::vector<Curve> curves;
  // Per piece (index 0 unused): its closed outlines, each the curves in order round it, the
  // piece on their right.  The first is the outer one; any others are holes round islands.
  std::vector<std::vector<std::vector<CurveUse>>> outlines;

  // An outline as one closed polygon (the first point not repeated at the end).
  std::vector<Pt> polygon(const std::vector<CurveUse>& outline) const;

  // Per piece (index 0 unused): its glass, the area inside its centrelines less half of each
  // came's face along them (full pixels squared; exact for straight sides, a little under
  // at corners, where the strips overlap).
  std::vector<double> glass_areas() const;
};

// Traces the labels' (1..n, working size) boundaries and faires them, then scales them to the
// full size (width x height).  The frame's curves are the straight sides of the window's
// rectangle half a border came (`frame_width`) in from the image's edge; a curve that meets the
// frame ends on it.  Every curve's came starts as `lead_width`, the frame's as `frame_width`.
PlanarTiling planar_tiling(const cv::Mat1i& labels, int width, int height, double lead_width, double frame_width);

// Draws the tiling at full size: `tile` is the piece whose outlines hold each pixel's centre,
// and `cov` a one-pixel ramp on the pixel's distance to the nearest came's edge, each curve's
// came centred on it at its own face width (0 on lead, where `tile` is 0 too).  Row bands run
// in parallel; the result does not depend on the thread count.
void draw_tiling(const PlanarTiling& t, std::vector<std::int32_t>& tile, std::vector<float>& cov, int threads);

// How far a point lies from the lead, found in a grid of buckets of the curves' segments: for
// the paint, whose trace lines fade out near the lead.  The distance is to the nearest came's
// edge plus half of lead_width: the distance to the centreline where the came is lead_width
// wide, and as far from a wider came's edge.
class NearestCurve {
public:
  // Distances up to `reach` are exact; farther ones are reported as `reach`.
  NearestCurve(const PlanarTiling& t, double reach);
  double distance(double x, double y) const;

private:
  struct Seg {
    Pt a, b;
    double wider = 0; // how much farther out than lead_width's this came's edge lies
  };
  double cell_, reach_;
  int cols_ = 0, rows_ = 0;
  std::vector<Seg> segs_;
  std::vector<int> start_, items_; // segments of cell k: items_[start_[k] .. start_[k + 1])
};

// Signed area of a closed polygon (shoelace; positive for an outer outline, the piece on the
// right of travel with y down; negative for a hole).
double polygon_area(const std::vector<Pt>& poly);

// Length of a polyline (full pixels).
double polyline_length(const std::vector<Pt>& pts);

} // namespace vitrail::seg
