// Issue 12, item 5: what a glazier does with a piece that cannot be cut as drawn, on synthetic
// labels where the answer is known.  A small piece wrapped round its neighbour loses its horn
// to the piece in its bay (no cut could leave two pieces of the smallest size); a cut is only
// made where both parts keep their glass once the lead is drawn, not only their pixels; a
// strip against the frame is measured without the pixels outside the frame's came; and the
// pieces a step changed are found exactly, so that the next step looks only at them.
#include "segment/tiling.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <set>
#include <vector>

using namespace vitrail::seg;

namespace {

int distinct_labels(const cv::Mat1i& labels) {
  std::set<int> s(labels.begin(), labels.end());
  return static_cast<int>(s.size());
}

// The deepest convexity defect of label l's outer contour, as depth / mouth (0: none).
double deepest_bay(const cv::Mat1i& labels, int l) {
  cv::Mat1b mask;
  cv::compare(labels, l, mask, cv::CMP_EQ);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  double worst = 0;
  for (const auto& c : contours) {
    if (c.size() < 8) continue;
    std::vector<int> hull;
    cv::convexHull(c, hull, false, false);
    std::vector<cv::Vec4i> defects;
    cv::convexityDefects(c, hull, defects);
    for (const cv::Vec4i& d : defects) {
      const double mouth = cv::norm(c[static_cast<std::size_t>(d[0])] - c[static_cast<std::size_t>(d[1])]);
      if (d[3] / 256.0 >= 4) worst = std::max(worst, d[3] / 256.0 / std::max(1.0, mouth));
    }
  }
  return worst;
}

// Piece 3, a disc, sits in the bay of piece 2, a C round it (open to the right); piece 1 is
// the rest.  The C's inside curve is far deeper than half its mouth.
cv::Mat1i c_round_a_disc() {
  cv::Mat1i l(80, 80, 1);
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x) {
      const double r = std::hypot(x - 40, y - 40);
      if (r < 12) l(y, x) = 3;
      else if (r < 20 && !(x > 40 && std::abs(y - 40) < 9)) l(y, x) = 2;
    }
  return l;
}

// The labels that the pixels of `old_label` have now.
std::set<int> labels_of(const cv::Mat1i& before, const cv::Mat1i& after, int old_label) {
  std::set<int> s;
  for (int y = 0; y < before.rows; ++y)
    for (int x = 0; x < before.cols; ++x)
      if (before(y, x) == old_label) s.insert(after(y, x));
  return s;
}

// Whether every pixel of `label` in `after` was of `old_label` in `before`.
bool only_from(const cv::Mat1i& before, const cv::Mat1i& after, int label, int old_label) {
  for (int y = 0; y < before.rows; ++y)
    for (int x = 0; x < before.cols; ++x)
      if (after(y, x) == label && before(y, x) != old_label) return false;
  return true;
}

// Bays from 4 pixels deep; parts of `min_glass` glass pixels with lead `lead` wide; narrow
// below a disc of radius 2.
ReliefRule rule_of(double min_glass, double lead) {
  ReliefRule rule;
  rule.min_depth = 4, rule.min_glass = min_glass, rule.min_area = min_glass, rule.narrow_radius = 2, rule.lead = lead;
  return rule;
}

// The C's fate: one piece made of its pixels alone (the rest of it), with no deep bay left;
// its horns joined neighbours (pieces with other pixels too), so that no new piece was made.
void expect_horn_given_away(const cv::Mat1i& before, const cv::Mat1i& after) {
  const std::set<int> now = labels_of(before, after, 2);
  int rests = 0, takers = 0, rest = -1;
  for (int l : now) {
    if (only_from(before, after, l, 2)) ++rests, rest = l;
    else ++takers;
  }
  ASSERT_EQ(rests, 1) << "one piece of the C's own pixels remains, and no new one";
  EXPECT_GE(takers, 1) << "a horn joined a neighbour";
  EXPECT_LE(deepest_bay(after, rest), 0.5);
}

} // namespace

TEST(ReliefCuts, ACutGivesTwoPiecesWhereBothKeepTheSmallestSize) {
  const cv::Mat1i before = c_round_a_disc();
  ASSERT_GT(deepest_bay(before, 2), 0.5);
  cv::Mat1i l = before.clone();
  EXPECT_GE(relief_cuts(l, rule_of(150, 0)), 1);
  // (Piece 1, round the island, is cut through its hole too.)
  const std::set<int> now = labels_of(before, l, 2);
  ASSERT_EQ(now.size(), 2u) << "the C is cut in two";
  for (int k : now) {
    EXPECT_TRUE(only_from(before, l, k, 2)) << "both parts are the C's own";
    EXPECT_GE(cv::countNonZero(l == k), 150);
    EXPECT_LE(deepest_bay(l, k), 0.5) << "piece " << k;
  }
}

TEST(ReliefCuts, WhereNoCutLeavesTwoPiecesTheHornGoesToThePieceItTouchesMost) {
  const cv::Mat1i before = c_round_a_disc();
  cv::Mat1i l = before.clone();
  // The C holds about 690 pixels: no cut leaves two parts of 400.
  EXPECT_GE(relief_cuts(l, rule_of(400, 0)), 1);
  expect_horn_given_away(before, l);
}

TEST(ReliefCuts, APartMustKeepItsGlassOnceTheLeadIsDrawnNotOnlyItsPixels) {
  // The first test's sizes, but with lead 8 pixels wide: a part of the C, 8 pixels thick,
  // keeps hardly any glass, so no cut makes two pieces, and its horn goes instead.
  const cv::Mat1i before = c_round_a_disc();
  cv::Mat1i l = before.clone();
  EXPECT_GE(relief_cuts(l, rule_of(150, 8)), 1);
  expect_horn_given_away(before, l);
}

TEST(TrimNarrowParts, AStripAgainstTheFrameIsMeasuredInsideTheFramesCame) {
  // Piece 1: rows 0-4 against the top edge; piece 2 the rest.  Five rows pass a disc of radius
  // 3 when the image's edge counts as glass, but not when the 1.5 pixels outside the frame's
  // came do not: then the strip is narrow throughout and goes whole to its neighbour, the
  // pixels outside the came included.
  cv::Mat1i l(40, 80, 2);
  l(cv::Rect(10, 0, 60, 5)).setTo(1);
  cv::Mat1i kept = l.clone();
  trim_narrow_parts(kept, 3, 20, 0);
  EXPECT_EQ(distinct_labels(kept), 2);
  cv::Mat1i trimmed = l.clone();
  EXPECT_EQ(trim_narrow_parts(trimmed, 3, 20, 1.5), 1);
  EXPECT_EQ(distinct_labels(trimmed), 1);
}

TEST(TrimNarrowParts, OnlyThePiecesItIsGivenAreLookedAt) {
  cv::Mat1i l(40, 80, 1);
  l(cv::Rect(10, 20, 60, 3)).setTo(2); // a strip 3 pixels wide inside piece 1 (labels 1..n in raster order)
  const std::vector<char> neither = {0, 0, 0};
  cv::Mat1i kept = l.clone();
  EXPECT_EQ(trim_narrow_parts(kept, 3, 20, 0, &neither), 0);
  EXPECT_EQ(distinct_labels(kept), 2);
  const std::vector<char> strip = {0, 0, 1};
  EXPECT_EQ(trim_narrow_parts(kept, 3, 20, 0, &strip), 1);
  EXPECT_EQ(distinct_labels(kept), 1);
}

TEST(ChangedPieces, FlagsExactlyThePiecesWhosePixelsChanged) {
  cv::Mat1i before(20, 30, 1);
  before(cv::Rect(0, 10, 15, 10)).setTo(2);
  before(cv::Rect(15, 10, 15, 10)).setTo(3);
  // Renumbered (3 becomes 4) but the same pixels: unchanged.  Piece 2 takes a column of 1.
  cv::Mat1i after = before.clone();
  after.setTo(4, before == 3);
  after(cv::Rect(5, 5, 1, 5)).setTo(2);
  const std::vector<char> c = changed_pieces(before, after);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_TRUE(c[1]) << "piece 1 lost pixels";
  EXPECT_TRUE(c[2]) << "piece 2 gained pixels";
  EXPECT_FALSE(c[4]) << "piece 3 was only renumbered";
}

// A body with a tower at its left end, a low bump at its right, and a peak between them whose
// tip lies just inside the line from the tower's top to the bump's (OpenCV's hull runs
// through pixel centres, and leaves it off): the deep, narrow bay
// between tower and peak is then, to the hull, one shallow bay with the wide one beyond the
// peak (depth about 0.37 of a mouth of 89 pixels).  The faired cut line puts the tip on its
// hull and the cartoon sees the deep bay; so does a bay measured from where it opens (bay.hpp).
TEST(ReliefCuts, ABayBesideAHornWhoseTipFallsJustInsideTheHullIsMeasuredFromWhereItOpens) {
  cv::Mat1i l(80, 120, 1);
  l(cv::Rect(10, 40, 101, 36)).setTo(2); // body
  l(cv::Rect(10, 5, 16, 36)).setTo(2);   // tower, top at y = 5, right side x = 25
  l(cv::Rect(100, 30, 11, 11)).setTo(2); // bump, top at y = 30
  // The hull's line from (25, 5) to (110, 30) is at y = 11.8 over x = 48: the peak stops at 13.
  l(cv::Rect(45, 13, 8, 28)).setTo(2);
  // Measured against the hull's chord, the bay was one shallow bay 0.37 of a mouth of 89
  // pixels, and only the nested search found it.  From where it opens, between the tower and
  // the peak's tip on the chord, it is 27 deep across 20: both rules cut the piece at it.
  for (const bool nested : {false, true}) {
    ReliefRule rule = rule_of(150, 0);
    rule.nested = nested;
    cv::Mat1i cut = l.clone();
    EXPECT_GE(relief_cuts(cut, rule), 1) << nested; // (piece 1, round the island, is cut through its hole)
    const std::set<int> now = labels_of(l, cut, 2);
    ASSERT_EQ(now.size(), 2u) << "the piece is cut in two at the bay (nested " << nested << ")";
    for (int k : now) {
      EXPECT_TRUE(only_from(l, cut, k, 2));
      EXPECT_GE(cv::countNonZero(cut == k), 150);
    }
  }
}

TEST(CarriedOver, AFlagFollowsItsPixelsThroughARenumbering) {
  // Piece 1 a band on top, 2 and 3 side by side below.  Piece 1 is given away to 2 and 3
  // (a trim can do that), and relabelling renumbers 2 and 3 as 1 and 2.
  cv::Mat1i before(20, 30, 1);
  before(cv::Rect(0, 10, 15, 10)).setTo(2);
  before(cv::Rect(15, 10, 15, 10)).setTo(3);
  cv::Mat1i after(20, 30, 1);
  after(cv::Rect(15, 0, 15, 20)).setTo(2);
  const std::vector<char> only3 = {0, 0, 0, 1};
  std::vector<char> c = carried_over(only3, before, after);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c[2]) << "piece 3 is now 2, and flagged";
  EXPECT_TRUE(c[1]) << "piece 2, now 1, changed (it took half of piece 1)";
  // Renumbered only: the flag moves with the pixels and nothing else is flagged.
  cv::Mat1i renumbered = before.clone();
  renumbered.setTo(5, before == 3);
  c = carried_over(only3, before, renumbered);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_TRUE(c[5]);
  EXPECT_FALSE(c[1]);
  EXPECT_FALSE(c[2]);
}
