// Issue 17, item 1: a piece's glass is one body.  glass_bodies() finds, on the curves, where the
// cames meet over a piece's glass (a pinch) or thin it to less than a pixel (a thread), on
// pieces built by hand whose answer is known from their shape; mend_stray_glass() mends them
// on the labels.  And the map drawn from a pinched tiling does show a speck, measured by the
// tests' own pixel rule (support/window_measures: glass with lead all round it), so that the
// photos' tests, which find none, measure something that can be there.
#include "mapsource/map_source.hpp"
#include "segment/glass_bodies.hpp"
#include "segment/planar_tiling.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vitrail;
using namespace vitrail::seg;

namespace {

constexpr double came = 8; // full pixels

// One piece (1) with `outline` (closed, clockwise on screen) as its only curve, an island in
// a window of `w` x `h` pixels.
PlanarTiling one_piece(std::vector<Pt> outline, int w = 240, int h = 200) {
  PlanarTiling t;
  t.width = w, t.height = h;
  t.lead_width = t.frame_width = came;
  t.pieces = 1;
  outline.push_back(outline.front());
  Curve c;
  c.pts = std::move(outline);
  c.left = 0, c.right = 1;
  c.width = came;
  t.curves.push_back(c);
  t.outlines.resize(2);
  t.outlines[1] = {{CurveUse{0, false}}};
  return t;
}

std::vector<Pt> rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Two discs of radius r1 and r2 centred on y = 100 at x = 60 and 60 + gap, joined by a bar of
// half height `hb` (a neck 2 hb wide between the centrelines).
std::vector<Pt> dumbbell(double hb, double r1 = 32, double r2 = 32, double gap = 110) {
  std::vector<Pt> p;
  const double cx1 = 60, cx2 = 60 + gap, mid = 100;
  const int steps = 180;
  const double a1 = std::asin(hb / r1), a2 = std::asin(hb / r2);
  for (int k = 0; k <= steps; ++k) { // the left disc, from its bottom right round to its top right
    const double a = a1 + (2 * M_PI - 2 * a1) * k / steps;
    p.push_back({cx1 + r1 * std::cos(a), mid + r1 * std::sin(a)});
  }
  for (int k = 0; k <= steps; ++k) { // the right disc, from its top left round to its bottom left
    const double a = M_PI + a2 + (2 * M_PI - 2 * a2) * k / steps;
    p.push_back({cx2 + r2 * std::cos(a), mid + r2 * std::sin(a)});
  }
  return p;
}

// A rectangle 80 x 80 with a tail `tw` wide and 50 long on its right side.
std::vector<Pt> with_tail(double tw) {
  return {{40, 60}, {120, 60}, {120, 100 - tw / 2}, {170, 100 - tw / 2}, {170, 100 + tw / 2}, {120, 100 + tw / 2},
          {120, 140}, {40, 140}};
}

// An isosceles triangle with an apex of `deg` degrees, pointing right, 150 long.
std::vector<Pt> wedge(double deg) {
  const double half = std::tan(deg / 2 * M_PI / 180) * 150;
  return {{40, 100 - half}, {190, 100}, {40, 100 + half}};
}

// The map's tile and coverage channels drawn from `t` (draw_tiling, nothing after it).
MapSource drawn(const PlanarTiling& t) {
  std::vector<std::int32_t> tile;
  std::vector<float> cov;
  draw_tiling(t, tile, cov, 1);
  MapSource m = make_blank_map(t.width, t.height);
  for (std::size_t i = 0; i < tile.size(); ++i) m.planes.plane(ch_tile)[i] = static_cast<float>(tile[i]);
  for (std::size_t i = 0; i < cov.size(); ++i) m.planes.plane(ch_a)[i] = cov[i];
  return m;
}

} // namespace

TEST(GlassBodies, APlainPieceIsOneBodyWithNoThread) {
  for (const auto& outline : {rectangle(40, 40, 200, 160), dumbbell(12), with_tail(came + 6), wedge(60)}) {
    const GlassBodies b = glass_bodies(one_piece(outline));
    EXPECT_EQ(b.bodies[1], 1);
    EXPECT_EQ(b.threads[1], 0);
    EXPECT_TRUE(b.stray.empty());
    EXPECT_EQ(b.pinched_pieces(), 0);
  }
}

TEST(GlassBodies, ANeckNarrowerThanTheCameIsAPinch) {
  // Neck 6 px between centrelines under a came 8 wide: the faces overlap by 2 px there, and
  // the smaller disc is a body apart.
  const GlassBodies b = glass_bodies(one_piece(dumbbell(3, 32, 20)));
  EXPECT_EQ(b.bodies[1], 2);
  EXPECT_EQ(b.pinched_pieces(), 1);
  ASSERT_EQ(b.stray.size(), 2u); // the small disc, as drawn and in the wider look
  for (const StrayBody& s : b.stray) {
    EXPECT_FALSE(s.thread);
    // The small disc's glass: radius 20 less half the came, give or take the neck's stub.
    EXPECT_NEAR(s.area, M_PI * 16 * 16, 0.1 * M_PI * 16 * 16);
    for (const Pt& q : s.outline) EXPECT_GT(q.x, 60 + 110 - 20 - 10) << "the stray body is the small disc";
  }
}

TEST(GlassBodies, ABodyHangingByAThreadNarrowerThanAPixelIsAPinch) {
  // Neck 8.6 px: 0.6 px of glass joins the discs as drawn, which the pixels sample as gaps.
  const GlassBodies b = glass_bodies(one_piece(dumbbell(4.3)));
  EXPECT_EQ(b.bodies[1], 2);
  EXPECT_FALSE(b.stray.empty());
  // 2 px of glass at the neck: one body.
  EXPECT_EQ(glass_bodies(one_piece(dumbbell(5))).bodies[1], 1);
}

TEST(GlassBodies, ATailAsWideAsItsCameIsAThread) {
  // 0.6 px of glass along a tail 50 px long: a thread about 50 px long.
  const GlassBodies b = glass_bodies(one_piece(with_tail(came + 0.6)));
  EXPECT_EQ(b.bodies[1], 1);
  EXPECT_EQ(b.threads[1], 1);
  EXPECT_EQ(b.threaded_pieces(), 1);
  ASSERT_EQ(b.stray.size(), 1u);
  EXPECT_TRUE(b.stray[0].thread);
  double x0 = 1e9, x1 = -1e9;
  for (const Pt& q : b.stray[0].outline) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
  EXPECT_GT(x1 - x0, 40) << "the thread runs along the tail";
  EXPECT_GT(x0, 115);
}

TEST(GlassBodies, ACornerSharperThanAbout23DegreesIsAThread) {
  EXPECT_EQ(glass_bodies(one_piece(wedge(12))).threads[1], 1);
  EXPECT_EQ(glass_bodies(one_piece(wedge(18))).threads[1], 1);
  EXPECT_EQ(glass_bodies(one_piece(wedge(30))).threads[1], 0);
  EXPECT_EQ(glass_bodies(one_piece(wedge(90))).threads[1], 0);
}

TEST(GlassBodies, APinchedPieceIsDrawnWithASpeckAndAMendedOneWithout) {
  // Labels at working size (4 full pixels a working pixel): a
  // dumbbell of label 2 in a ground of label 1, its neck one working pixel (4 full) high under
  // a came 8 full pixels wide.
  const int w = 70, h = 50, s = 4;
  cv::Mat1i labels(h, w, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool left = std::hypot(x - 20, y - 25) < 9, right = std::hypot(x - 50, y - 25) < 6;
      const bool neck = x >= 20 && x <= 50 && y == 25;
      if (left || right || neck) labels(y, x) = 2;
    }
  const PlanarTiling before = planar_tiling(labels, w * s, h * s, came, came);
  const GlassBodies pinched = glass_bodies(before);
  ASSERT_EQ(pinched.pinched_pieces(), 1);
  EXPECT_GT(test::glass_specks(drawn(before)), 0) << "the pixel rule sees the pinch as a speck";

  cv::Mat1i mended = labels.clone();
  EXPECT_EQ(mend_stray_glass(mended, pinched, s, came / 2 + 0.5 + s, 1e9), 1);
  // The small disc and the neck by it went to the ground; the large disc is untouched.
  EXPECT_EQ(mended(25, 50), 1);
  EXPECT_EQ(mended(25, 20), 2);
  const PlanarTiling after = planar_tiling(mended, w * s, h * s, came, came);
  const GlassBodies whole = glass_bodies(after);
  EXPECT_EQ(whole.pinched_pieces(), 0);
  EXPECT_EQ(test::glass_specks(drawn(after)), 0);

  // Large enough, the part beyond the pinch is cut off as a piece of its own instead.
  cv::Mat1i cut = labels.clone();
  EXPECT_EQ(mend_stray_glass(cut, pinched, s, came / 2 + 0.5 + s, 20), 1);
  EXPECT_EQ(cut(25, 50), 3);
  EXPECT_EQ(cut(25, 20), 2);
}
