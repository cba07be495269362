// Issue 17, items 2 and 3: the cartoon's checks and the cut list, measured on pieces built by
// hand whose answers are known from their shape, not by the code's own loops.  Segmentation
// mends pieces until make_pattern warns of none, so "no warnings" on a photo shows only that
// the mending stopped: here each warning must fire on a piece that has its fault, and stay
// quiet on a safe piece of the same size.
#include "cartoon/cuttability.hpp"
#include "cartoon/pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace vitrail;
using vitrail::seg::Pt;

namespace {

using Path = std::vector<Pt>;

Path rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Two squares of side `side` joined by a bar `neck` wide and `bar` long: an hourglass.
Path hourglass(double side, double neck, double bar) {
  const double m = side / 2, a = side, b = side + bar;
  return {{0, 0}, {a, 0}, {a, m - neck / 2}, {b, m - neck / 2}, {b, 0}, {b + side, 0}, {b + side, side}, {b, side},
          {b, m + neck / 2}, {a, m + neck / 2}, {a, side}, {0, side}};
}

// A square of side `side` with a bay `mouth` wide and `depth` deep cut into its top edge's middle.
Path bay(double side, double mouth, double depth) {
  const double l = (side - mouth) / 2, r = (side + mouth) / 2;
  return {{0, 0}, {l, 0}, {l, depth}, {r, depth}, {r, 0}, {side, 0}, {side, side}, {0, side}};
}

Path disc(double ox, double oy, double r, int n = 720) {
  Path p;
  for (int k = 0; k < n; ++k) p.push_back({ox + r * std::cos(2 * M_PI * k / n), oy + r * std::sin(2 * M_PI * k / n)});
  return p;
}

// Two discs of radius r, centres `gap` apart on y = oy, joined by a bar `neck` wide (y down,
// clockwise on screen).
Path dumbbell(double ox, double oy, double r, double gap, double neck, int steps = 360) {
  Path p;
  const double a = std::asin(neck / 2 / r);
  for (int k = 0; k <= steps; ++k) {
    const double t = a + (2 * M_PI - 2 * a) * k / steps;
    p.push_back({ox + r * std::cos(t), oy + r * std::sin(t)});
  }
  for (int k = 0; k <= steps; ++k) {
    const double t = M_PI + a + (2 * M_PI - 2 * a) * k / steps;
    p.push_back({ox + gap + r * std::cos(t), oy + r * std::sin(t)});
  }
  return p;
}

std::vector<cartoon::Warning> warnings_of(const std::vector<Path>& cut, double min_width = 6, std::size_t holes = 0) {
  const cartoon::Cuttability c = cartoon::measure_cuttability(cut, min_width);
  return cartoon::cut_warnings(7, cut, holes, c, 1.6, min_width);
}

std::vector<std::string> kinds(const std::vector<cartoon::Warning>& w) {
  std::vector<std::string> k;
  for (const auto& x : w) {
    k.push_back(x.kind);
    EXPECT_EQ(x.piece, 7);
    EXPECT_NE(x.message.find("piece 7"), std::string::npos) << x.message;
  }
  return k;
}

using Kinds = std::vector<std::string>;

// One piece, the island `outline` (px, clockwise on screen), in a 1000 px window 1 m wide:
// a millimetre a pixel.
seg::PlanarTiling island_tiling(Path outline) {
  seg::PlanarTiling t;
  t.width = t.height = 1000;
  t.lead_width = t.frame_width = 8;
  t.pieces = 1;
  outline.push_back(outline.front());
  seg::Curve c;
  c.pts = std::move(outline);
  c.left = 0, c.right = 1;
  c.width = 8;
  t.curves.push_back(c);
  t.outlines.resize(2);
  t.outlines[1] = {{seg::CurveUse{0, false}}};
  return t;
}

cartoon::CutPiece cut_piece(const Path& outline, double heart_mm = 1.6, double min_width_mm = 6) {
  cartoon::PatternSettings s;
  s.window_width_m = 1;
  s.heart_mm = heart_mm;
  s.min_width_mm = min_width_mm;
  const cartoon::Pattern p = cartoon::make_pattern(island_tiling(outline), {}, s);
  EXPECT_EQ(p.pieces.size(), 1u);
  return p.pieces.empty() ? cartoon::CutPiece{} : p.pieces[0];
}

} // namespace

TEST(Cuttability, ANarrowStripWarnsAndASquareOfItsAreaDoesNot) {
  EXPECT_EQ(kinds(warnings_of({rect(0, 0, 60, 4)})), Kinds{"narrow"});
  EXPECT_EQ(kinds(warnings_of({rect(0, 0, 15.5, 15.5)})), Kinds{});
  // The rule is the one asked for: the same strip is fine when 3 mm is enough.
  EXPECT_EQ(kinds(warnings_of({rect(0, 0, 60, 4)}, 3)), Kinds{});
}

TEST(Cuttability, AnHourglassWarnsOfItsNeckAndARectangleOfItsSizeDoesNot) {
  // The waist is as long as the bays either side of it are deep: no inside curve to warn of.
  EXPECT_EQ(kinds(warnings_of({hourglass(30, 3, 30)})), Kinds{"neck"});
  EXPECT_EQ(kinds(warnings_of({rect(0, 0, 90, 26)})), Kinds{});
  // A neck wider than --min-width-mm is no fault.
  EXPECT_EQ(kinds(warnings_of({hourglass(30, 9, 30)})), Kinds{});
  // A short waist: the bays beside it (13.5 mm deep across 10) are deep inside curves too.
  EXPECT_EQ(kinds(warnings_of({hourglass(30, 3, 10)})), (Kinds{"neck", "inside-curve", "inside-curve"}));
}

TEST(Cuttability, ABayDeeperThanHalfItsMouthWarnsAndAShallowOneDoesNot) {
  const auto deep = warnings_of({bay(60, 12, 36)});
  EXPECT_EQ(kinds(deep), Kinds{"inside-curve"});
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_NE(deep[0].message.find("36.0 mm deep across a mouth of 12.0 mm"), std::string::npos) << deep[0].message;
  EXPECT_EQ(kinds(warnings_of({bay(60, 40, 12)})), Kinds{});
  // Deeper than half its mouth but under 5 mm: grozed away.
  EXPECT_EQ(kinds(warnings_of({bay(60, 6, 4.5)})), Kinds{});
  // The mouth is the bay's own opening, not the side it is cut in: the same bay in a piece
  // three times as long is as deep across the same 12 mm (the hull's chord, 180 mm, hid it).
  Path long_bay = {{0, 0}, {84, 0}, {84, 36}, {96, 36}, {96, 0}, {180, 0}, {180, 60}, {0, 60}};
  const auto in_long = warnings_of({long_bay});
  EXPECT_EQ(kinds(in_long), Kinds{"inside-curve"});
  ASSERT_EQ(in_long.size(), 1u);
  EXPECT_NE(in_long[0].message.find("across a mouth of 12.0 mm"), std::string::npos) << in_long[0].message;
}

TEST(Cuttability, APieceRoundAHoleWarnsAndTheSamePieceWholeDoesNot) {
  Path hole = rect(20, 20, 40, 40);
  std::reverse(hole.begin(), hole.end());
  EXPECT_EQ(kinds(warnings_of({rect(0, 0, 60, 60), hole}, 6, 1)), Kinds{"hole"});
  EXPECT_EQ(kinds(warnings_of({rect(0, 0, 60, 60)}, 6, 0)), Kinds{});
}

TEST(Cuttability, APieceTheHeartSwallowsIsASliver) {
  const auto w = warnings_of({});
  EXPECT_EQ(kinds(w), Kinds{"narrow"});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].message.find("sliver"), std::string::npos);
}

TEST(Cuttability, TheNarrowestWidthOfKnownShapes) {
  // A rectangle is as wide as its short side, a disc as its diameter, a dumbbell as its neck,
  // to the measure's raster (a quarter millimetre, or a 96th of the piece) and its 5%.
  EXPECT_NEAR(cartoon::measure_cuttability({rect(0, 0, 100, 30)}, 6).min_width_mm, 30, 0.06 * 30);
  EXPECT_NEAR(cartoon::measure_cuttability({disc(50, 50, 20)}, 6).min_width_mm, 40, 0.06 * 40);
  const cartoon::Cuttability d = cartoon::measure_cuttability({dumbbell(30, 30, 25, 70, 8)}, 10);
  EXPECT_NEAR(d.min_width_mm, 8, 0.6);
  EXPECT_TRUE(d.neck);
  EXPECT_FALSE(cartoon::measure_cuttability({dumbbell(30, 30, 25, 70, 8)}, 6).neck);
}

TEST(CutList, ARectanglesCutPieceIsItsCentrelineMovedInByHalfTheHeart) {
  const cartoon::CutPiece p = cut_piece(rect(100, 100, 200, 160));
  EXPECT_NEAR(p.width_mm, 98.4, 1e-3);
  EXPECT_NEAR(p.height_mm, 58.4, 1e-3);
  EXPECT_NEAR(p.area_mm2, 98.4 * 58.4, 0.05);
  EXPECT_NEAR(p.perimeter_mm, 2 * (98.4 + 58.4), 0.01);
  EXPECT_NEAR(p.min_width_mm, 58.4, 0.06 * 58.4);
  EXPECT_NEAR(p.centreline_mm2, 100 * 60, 1e-6);
}

TEST(CutList, ADiscsCutPieceIsTheDiscOfTheHeartsSmallerRadius) {
  const cartoon::CutPiece p = cut_piece(disc(300, 300, 40));
  const double r = 40 - 0.8;
  EXPECT_NEAR(p.area_mm2, M_PI * r * r, 0.002 * M_PI * r * r);
  EXPECT_NEAR(p.perimeter_mm, 2 * M_PI * r, 0.002 * 2 * M_PI * r);
  EXPECT_NEAR(p.width_mm, 2 * r, 0.05);
  EXPECT_NEAR(p.height_mm, 2 * r, 0.05);
  EXPECT_NEAR(p.min_width_mm, 2 * r, 0.06 * 2 * r);
}

TEST(CutList, ADumbbellsNarrowestWidthIsItsNeckLessTheHeart) {
  const cartoon::CutPiece p = cut_piece(dumbbell(300, 300, 25, 70, 10));
  EXPECT_NEAR(p.min_width_mm, 10 - 1.6, 0.6);
}

TEST(CutList, TheHeartTakesItsHalfWidthAlongThePerimeter) {
  // The same piece with no heart and with a 1.6 mm heart: the areas differ by the perimeter
  // times 0.8 mm, to 1%; exactly so by the mean of the two perimeters (the strip between two
  // parallel outlines, mitred at the corners), to 0.2%.
  for (const Path& outline : {rect(100, 100, 300, 220), disc(300, 300, 40), dumbbell(300, 300, 25, 70, 10)}) {
    const cartoon::CutPiece whole = cut_piece(outline, 0), cut = cut_piece(outline, 1.6);
    const double lost = whole.area_mm2 - cut.area_mm2, strip = whole.perimeter_mm * 0.8;
    EXPECT_NEAR(lost, strip, 0.01 * strip);
    EXPECT_NEAR(lost, 0.8 * (whole.perimeter_mm + cut.perimeter_mm) / 2, 0.002 * strip);
    EXPECT_NEAR(whole.area_mm2, whole.centreline_mm2, 0.01) << "with no heart the cut line is the centreline";
  }
}
