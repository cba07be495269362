// Issue 11, item 4: piece size follows the subject.  Pieces are smaller where the photo has
// form and detail and larger in plain background (--focus), measured by the tests' own rank
// correlation (support/window_measures: detail_correlation); neighbouring pieces of the same
// glass are one sheet unless a contour or the size of the sheet forbids it (join_pieces).
#include "params/param_table.hpp"
#include "segment/segment.hpp"
#include "segment/tiling.hpp"
#include "support/synthetic_photos.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace vitrail;

namespace {

// A photo busy on its left half (small blobs of many colours) and plain on its right (one
// soft gradient of sky): a glazier spends the pieces on the left.
Photo busy_and_plain(int w, int h) {
  Photo p;
  p.width = w, p.height = h;
  p.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  struct Blob { double x, y, r; int c[3]; };
  std::vector<Blob> blobs;
  for (int k = 0; k < 60; ++k)
    blobs.push_back({u(rng) * 0.5 * w, u(rng) * h, (0.03 + 0.05 * u(rng)) * h,
                     {static_cast<int>(255 * u(rng)), static_cast<int>(255 * u(rng)), static_cast<int>(255 * u(rng))}});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* px = &p.rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      px[0] = static_cast<std::uint8_t>(90 + 40.0 * y / h), px[1] = static_cast<std::uint8_t>(140 + 40.0 * y / h), px[2] = 220;
      if (x >= w / 2) continue;
      for (const Blob& b : blobs)
        if (std::hypot(x - b.x, y - b.y) < b.r)
          for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(b.c[c]);
    }
  return p;
}

// Pieces whose centroid lies in the left half, and in the right.
std::pair<int, int> pieces_by_half(const MapSource& m) {
  const float* tile = m.planes.plane(ch_tile);
  int n = 0;
  for (std::size_t i = 0; i < m.planes.pixels(); ++i) n = std::max(n, static_cast<int>(tile[i]));
  std::vector<double> sx(n + 1, 0), area(n + 1, 0);
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const int t = static_cast<int>(tile[static_cast<std::size_t>(y) * m.width() + x]);
      sx[t] += x + 0.5, area[t] += 1;
    }
  int left = 0, right = 0;
  for (int t = 1; t <= n; ++t)
    if (area[t] > 0) (sx[t] / area[t] < m.width() / 2.0 ? left : right) += 1;
  return {left, right};
}

} // namespace

TEST(PieceSize, TheBusyHalfGetsThePiecesAndFocusZeroEvensThemOut) {
  const Photo photo = busy_and_plain(600, 400);
  Params p = default_params();
  auto focused = segment_photo(photo, p, Log{}, true);
  p.segment.focus = 0;
  auto even = segment_photo(photo, p, Log{}, true);
  ASSERT_TRUE(focused.ok() && even.ok());
  const auto [fl, fr] = pieces_by_half(focused->map);
  const auto [el, er] = pieces_by_half(even->map);
  std::printf("focus 1: %d left, %d right; focus 0: %d left, %d right\n", fl, fr, el, er);
  EXPECT_GE(fl, 4 * std::max(1, fr)) << "the busy half must hold most of the pieces";
  EXPECT_GT(static_cast<double>(fl) / std::max(1, fr), 1.5 * el / std::max(1, er)) << "--focus must matter";
  const double rho = test::detail_correlation(test::as_rgb(photo), focused->map);
  EXPECT_GE(rho, 0.5);
}

// join_pieces on a hand-made tiling: two halves of one flat grey photo.
class JoinPieces : public ::testing::Test {
protected:
  void SetUp() override {
    photo.width = 80, photo.height = 40;
    photo.rgb.assign(static_cast<std::size_t>(80) * 40 * 3, 128);
    wc = seg::make_working_copy(photo, 1 << 20);
    labels = cv::Mat1i(40, 80, 1);
    labels(cv::Rect(40, 0, 40, 40)).setTo(2);
    density = cv::Mat1f(40, 80, 1.0f);
    rule.contour = cv::Mat1f(40, 80, 0.0f);
  }
  int pieces() {
    double hi = 0;
    cv::minMaxLoc(labels, nullptr, &hi);
    return static_cast<int>(hi);
  }
  Photo photo;
  seg::WorkingCopy wc;
  cv::Mat1i labels;
  cv::Mat1f density;
  seg::JoinRule rule;
};

TEST_F(JoinPieces, SameGlassJoinsAtAnyCount) {
  const std::vector<int> glass = {-1, 3, 3};
  rule.glass = &glass;
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 1);
  EXPECT_EQ(pieces(), 1);
}

TEST_F(JoinPieces, OtherGlassJoinsOnlyDownToTheTarget) {
  const std::vector<int> glass = {-1, 3, 4};
  rule.glass = &glass;
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 0);
  rule.target = 1;
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 1);
}

TEST_F(JoinPieces, AContourOrASheetTooLargeKeepsTheLead) {
  const std::vector<int> glass = {-1, 3, 3};
  rule.glass = &glass;
  rule.contour(cv::Rect(38, 0, 4, 40)).setTo(1.0f); // the boundary is on a contour
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 0);
  rule.contour.setTo(0.0f);
  rule.max_area = 3000; // the joined sheet, 3200 px, is too large to cut
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 0);
  rule.max_area = 1e300;
  rule.max_weight = 0.5 * 3200; // the same, by the density-weighted area
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 0);
  EXPECT_EQ(pieces(), 2);
}

TEST_F(JoinPieces, NeverIntoADeepConcavity) {
  // An L (the left column and the bottom row) and the rectangle that fills its corner.
  labels.setTo(1);
  labels(cv::Rect(10, 0, 70, 30)).setTo(2);
  const std::vector<int> glass = {-1, 3, 3};
  rule.glass = &glass;
  rule.min_solidity = 0.7;
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 1) << "the union is the whole rectangle";
  labels.setTo(1);
  labels(cv::Rect(10, 0, 70, 30)).setTo(2);
  labels(cv::Rect(20, 0, 40, 25)).setTo(3); // a notch from the top: piece 2 is a U round it
  const std::vector<int> glass3 = {-1, 3, 3, 4};
  rule.glass = &glass3;
  // Joined, 1 and 2 would be the rectangle less the notch: solidity 2200 / 3200 = 0.69.
  rule.min_solidity = 0.7;
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 0);
  EXPECT_EQ(pieces(), 3);
  rule.min_solidity = 0.6;
  EXPECT_EQ(seg::join_pieces(labels, wc, density, rule), 1);
  EXPECT_EQ(pieces(), 2);
}
