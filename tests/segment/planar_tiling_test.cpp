// Issue 12, item 1: the tiling is one planar subdivision.  Every boundary is one curve that
// both its pieces use, the pieces' outlines close, they cover the window inside the frame's
// centreline exactly once (their areas add up to it), and fairing turns a raster T junction
// towards 120 degrees and smooths the staircase of a slanted boundary away.
#include "segment/planar_tiling.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace vitrail::seg;

namespace {

double area(const std::vector<Pt>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Pt& p = poly[i];
    const Pt& q = poly[(i + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

// A T: piece 1 on the left, 2 top right, 3 bottom right, with a slanted boundary between 2
// and 3 (a staircase), and an island, piece 4, inside piece 1.
cv::Mat1i t_labels(int w, int h) {
  cv::Mat1i l(h, w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool island = std::hypot(x - w * 0.2, y - h * 0.5) < w * 0.08;
      l(y, x) = x < w / 2 ? (island ? 4 : 1) : (y < h / 2 + (x - w / 2) / 5 ? 2 : 3);
    }
  return l;
}

// The angle (degrees) at which curve c leaves junction j: towards its point `reach` from the
// junction (interpolated along the polyline).
double leaving_angle(const PlanarTiling& t, const Curve& c, int j, double reach) {
  const bool from = c.from == j;
  const Pt o = t.junctions[static_cast<std::size_t>(j)].p;
  const std::size_t n = c.pts.size();
  Pt q = from ? c.pts.back() : c.pts.front();
  for (std::size_t k = 1; k < n; ++k) {
    const Pt& a = c.pts[from ? k - 1 : n - k];
    const Pt& b = c.pts[from ? k : n - 1 - k];
    if (std::hypot(b.x - o.x, b.y - o.y) >= reach) {
      // The point of segment a-b at distance `reach` from o (bisection; a is nearer).
      double lo = 0, hi = 1;
      for (int it = 0; it < 40; ++it) {
        const double m = (lo + hi) / 2;
        (std::hypot(a.x + m * (b.x - a.x) - o.x, a.y + m * (b.y - a.y) - o.y) < reach ? lo : hi) = m;
      }
      q = {a.x + lo * (b.x - a.x), a.y + lo * (b.y - a.y)};
      break;
    }
  }
  return std::atan2(q.y - o.y, q.x - o.x) * 180 / M_PI;
}

} // namespace

TEST(PlanarTiling, CurvesAreSharedAndOutlinesCoverTheWindowOnce) {
  const int w = 120, h = 90;
  const double lead = 6; // four full pixels to a working pixel
  const PlanarTiling t = planar_tiling(t_labels(w, h), w * 4, h * 4, lead, lead);
  ASSERT_EQ(t.pieces, 4);
  for (const Curve& c : t.curves) {
    EXPECT_NE(c.left, c.right) << "a curve between a piece and itself";
    EXPECT_GE(c.pts.size(), 2u);
  }
  double total = 0;
  for (int p = 1; p <= t.pieces; ++p) {
    const auto& outlines = t.outlines[static_cast<std::size_t>(p)];
    ASSERT_FALSE(outlines.empty()) << p;
    for (const auto& outline : outlines) {
      // Closed: each curve ends where the next begins, the last where the first begins.
      for (std::size_t k = 0; k < outline.size(); ++k) {
        const Curve& a = t.curves[static_cast<std::size_t>(outline[k].curve)];
        const Curve& b = t.curves[static_cast<std::size_t>(outline[(k + 1) % outline.size()].curve)];
        const Pt& end = outline[k].reversed ? a.pts.front() : a.pts.back();
        const Pt& start = outline[(k + 1) % outline.size()].reversed ? b.pts.back() : b.pts.front();
        EXPECT_NEAR(end.x, start.x, 1e-9);
        EXPECT_NEAR(end.y, start.y, 1e-9);
      }
      total += area(t.polygon(outline));
    }
  }
  // Piece 1 has the island's hole: two outlines, the hole's area negative.
  EXPECT_EQ(t.outlines[1].size(), 2u);
  EXPECT_LT(area(t.polygon(t.outlines[1][1])), 0);
  // Each curve is used once by each of its pieces, so the areas add up to the frame's inside.
  EXPECT_NEAR(total, (w * 4 - lead) * (h * 4 - lead), 1e-6 * w * h * 16);
}

TEST(PlanarTiling, FairingTurnsATJunctionTowards120DegreesAndSmoothsTheStaircase) {
  const int w = 120, h = 90;
  const PlanarTiling t = planar_tiling(t_labels(w, h), w, h, 2, 2);
  int interior = -1;
  for (std::size_t j = 0; j < t.junctions.size(); ++j)
    if (!t.junctions[j].on_frame) interior = static_cast<int>(j);
  ASSERT_GE(interior, 0);
  std::vector<double> angles;
  for (const Curve& c : t.curves)
    if (c.from == interior || c.to == interior) angles.push_back(leaving_angle(t, c, interior, 3));
  ASSERT_EQ(angles.size(), 3u);
  std::sort(angles.begin(), angles.end());
  // The raster's T meets at 90, 90 and 180 degrees; faired, every angle is nearer 120.
  for (std::size_t k = 0; k < 3; ++k) {
    const double gap = k < 2 ? angles[k + 1] - angles[k] : angles[0] + 360 - angles[2];
    EXPECT_GT(gap, 100) << "angle " << k;
    EXPECT_LT(gap, 150) << "angle " << k;
  }
  // The slanted boundary (a slope of 1/5, a staircase of steps five pixels long) comes out
  // straight: within 0.15 pixel of its line away from its ends (the raster's steps are a pixel).
  for (const Curve& c : t.curves) {
    if (!((c.left == 2 && c.right == 3) || (c.left == 3 && c.right == 2))) continue;
    for (const Pt& p : c.pts) {
      if (p.x < w / 2 + 10 || p.x > w - 10) continue;
      // The staircase's mean: the crack under column x (centre x + 0.5) is at
      // h/2 + floor((x - w/2) / 5), half a pixel under the line on average.
      const double line = h / 2.0 + (p.x - w / 2.0) / 5.0 - 0.5;
      EXPECT_NEAR(p.y, line, 0.15) << p.x;
    }
  }
}


TEST(PlanarTiling, JunctionsCloserThanTheCamesFaceAreOneJoint) {
  // Four pieces whose vertical boundary steps one pixel sideways where they meet: a raster
  // four-way joint, traced as two junctions a crack apart.  With lead 3 pixels wide they are
  // one joint of four curves, and the outlines still cover the window once.
  const int w = 60, h = 40;
  cv::Mat1i l(h, w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) l(y, x) = y < h / 2 ? (x < 30 ? 1 : 2) : (x < 31 ? 3 : 4);
  const double lead = 3;
  const PlanarTiling t = planar_tiling(l, w, h, lead, lead);
  int joints = 0;
  for (const Junction& j : t.junctions)
    if (!j.on_frame && j.degree >= 3) {
      ++joints;
      EXPECT_EQ(j.degree, 4);
      EXPECT_NEAR(j.p.x, 30.5, 1.0);
      EXPECT_NEAR(j.p.y, h / 2.0, 1.0);
    }
  EXPECT_EQ(joints, 1);
  for (const Curve& c : t.curves) EXPECT_GE(polyline_length(c.pts), lead) << c.left << "|" << c.right;
  double total = 0;
  for (int p = 1; p <= t.pieces; ++p)
    for (const auto& outline : t.outlines[static_cast<std::size_t>(p)]) total += area(t.polygon(outline));
  EXPECT_NEAR(total, (w - lead) * (h - lead), 1e-6 * w * h);
}

TEST(PlanarTiling, NoCurveTurnsSharperThanACutterCanFollow) {
  // Piece 2 sends a spike up into piece 1, a triangle 12 pixels wide at its base and 16
  // long (as wide as the segmentation leaves a part: narrower ones go to a neighbour): its
  // tip turns the curve between them by about 140 degrees, a notch in piece 1 and a point
  // that snaps in piece 2.  Faired, no curve turns by more than 60 degrees over 2.5 pixels.
  const int w = 60, h = 60;
  cv::Mat1i l(h, w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool spike = y >= 20 && std::abs(x + 0.5 - 30) < 6 * (y - 20) / 16.0 + 0.5;
      l(y, x) = y >= 36 || spike ? 2 : 1;
    }
  const PlanarTiling t = planar_tiling(l, w, h, 2, 2);
  bool found = false;
  for (const Curve& c : t.curves) {
    if (c.frame()) continue;
    found |= (c.left == 1 && c.right == 2) || (c.left == 2 && c.right == 1);
    EXPECT_LE(vitrail::test::sharpest_turn(vitrail::test::path_points(c.pts), 2.5), 60) << c.left << "|" << c.right;
  }
  EXPECT_TRUE(found);
}

// Issue 11, item 4: cames of several widths.  Each curve's came is drawn at its own face
// width: the border came covers the image from its edge to frame_width in, a widened curve's
// lead is that wide, the others keep the came's width; and the paint's distance to the lead
// counts from each came's edge.
TEST(PlanarTiling, EachCameIsDrawnAtItsOwnWidth) {
  const int w = 60, h = 40, W = 240, H = 160;
  cv::Mat1i labels(h, w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) labels(y, x) = x < w / 2 ? 1 : (y < h / 2 ? 2 : 3);
  const double lead = 4, frame = 8, wide = 10;
  PlanarTiling t = planar_tiling(labels, W, H, lead, frame);
  ASSERT_EQ(t.frame_width, frame);
  int widened = 0;
  for (Curve& c : t.curves) {
    EXPECT_EQ(c.width, c.frame() ? frame : lead);
    // The vertical curve between piece 1 and the others is widened; the one between 2 and 3
    // keeps the came's width.
    if (!c.frame() && (c.left == 1 || c.right == 1)) c.width = wide, ++widened;
  }
  ASSERT_GT(widened, 0);
  std::vector<std::int32_t> tile;
  std::vector<float> cov;
  draw_tiling(t, tile, cov, 2);
  auto at = [&](int x, int y) { return cov[static_cast<std::size_t>(y) * W + x]; };
  // Along a row through piece 1 and piece 3 (away from the junction and the 2|3 curve; the
  // junction's fairing leaves the vertical curve there a few hundredths of a pixel off x = 120).
  const double off = 0.05;
  const int row = 120;
  for (int x = 0; x < W; ++x) {
    const double xc = x + 0.5;
    const double from_frame = std::min(xc - frame / 2, W - frame / 2 - xc); // to its centreline
    const double from_curve = std::abs(xc - W / 2.0);
    const double expected = std::clamp(std::min(from_frame - frame / 2, from_curve - wide / 2) + 0.5, 0.0, 1.0);
    EXPECT_NEAR(at(x, row), expected, off) << "x " << x;
    EXPECT_EQ(tile[static_cast<std::size_t>(row) * W + x] == 0, at(x, row) == 0.0f) << "lead has no piece; x " << x;
  }
  // Down a column through pieces 2 and 3: the curve between them is the came's width.
  const int col = 180;
  for (int y = 20; y < 140; ++y) {
    const double from_curve = std::abs(y + 0.5 - H / 2.0);
    EXPECT_NEAR(at(col, y), std::clamp(from_curve - lead / 2 + 0.5, 0.0, 1.0), off) << "y " << y;
  }
  // The paint's distance: to the centreline for a came of the came's width, and as far from
  // a wider came's edge as from the edge of one of the came's width.
  const NearestCurve near(t, 3 * wide);
  EXPECT_NEAR(near.distance(180.5, 80 + 6), 6, off);
  EXPECT_NEAR(near.distance(120 + 9, 120), 9 - (wide - lead) / 2, off);
}
