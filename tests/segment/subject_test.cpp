// Issue 28 (the subject first): a small subject on a plain ground is found, keeps pieces and
// colours of its own, and a saturated colour keeps its chroma in the lit window.  Measured on
// synthetic photos whose subject's true extent is known, by rules of the tests' own (block
// CIELAB of the photo and of the lit window), not by the finder or the palette matcher.
// Seen to fail: without the density held inside the subject, the kite became two pieces of
// sky glass (median block Delta E 24 in its box); without the bold glasses, the fish went to
// lilac (10 of its 30 saturated blocks kept their chroma).
#include "mapsource/map_source.hpp"
#include "segment/subject.hpp"
#include "segment/tiling.hpp"
#include "support/default_window.hpp"
#include "support/synthetic_photos.hpp"
#include "support/test_support.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

using namespace vitrail;

namespace {

constexpr std::int64_t work_pixels = 480000; // --work-pixels' default

double overlap(const cv::Rect& found, const test::SubjectBox& truth) {
  const cv::Rect t(truth.x0, truth.y0, truth.x1 - truth.x0, truth.y1 - truth.y0);
  const double in = (found & t).area();
  return in / static_cast<double>((found | t).area());
}

// The mean CIELAB of the glass pixels of `img` in [x0, x1) x [y0, y1).
std::array<double, 3> mean_lab(const test::RgbImage& img, const std::vector<bool>& glass, int x0, int y0, int x1, int y1) {
  std::array<double, 3> sum{0, 0, 0};
  double n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * img.width + x;
      if (!glass.empty() && !glass[i]) continue;
      const auto lab = test::srgb8_to_lab(img.rgb[3 * i], img.rgb[3 * i + 1], img.rgb[3 * i + 2]);
      for (int c = 0; c < 3; ++c) sum[c] += lab[c];
      n += 1;
    }
  if (n > 0)
    for (double& v : sum) v /= n;
  return sum;
}

} // namespace

TEST(SubjectFinder, FindsASmallKiteOnAPlainSkyAndNothingInThePlainSky) {
  test::SubjectBox truth{};
  const Photo kite = test::kite_photo(1200, 800, 0.01, &truth);
  const seg::WorkingCopy wc = seg::make_working_copy(kite, work_pixels);
  const seg::Subject found = seg::find_subject(wc);
  ASSERT_FALSE(found.boxes.empty()) << "the kite was not found";
  // The kite's box, in working pixels, against the largest subject found.
  const double s = wc.scale;
  const test::SubjectBox t{static_cast<int>(truth.x0 / s), static_cast<int>(truth.y0 / s), static_cast<int>(truth.x1 / s),
                           static_cast<int>(truth.y1 / s)};
  const auto largest = std::max_element(found.boxes.begin(), found.boxes.end(),
                                        [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  EXPECT_GE(overlap(*largest, t), 0.4) << "found " << largest->x << "," << largest->y << " " << largest->width << "x"
                                       << largest->height;
  EXPECT_LE(found.area_fraction, 0.03);

  const seg::Subject none = seg::find_subject(seg::make_working_copy(test::plain_sky_photo(1200, 800), work_pixels));
  EXPECT_TRUE(none.boxes.empty()) << none.boxes.size() << " subjects in a plain sky";
}

TEST(SubjectFirst, ASmallKiteOnAPlainSkyKeepsItsHues) {
  test::TempDir dir;
  test::SubjectBox box{};
  test::write_photo_png(test::kite_photo(1200, 800, 0.01, &box), dir.file("kite.png"));
  const test::DefaultWindow w = test::render_at_defaults(dir.file("kite.png"), dir);
  ASSERT_TRUE(w.ok) << w.error;
  const test::GlassClipping g = test::glass_clipping(w.map, w.lit);
  // Each quarter of the kite (its four triangles meet at the centre of the box's width and at a
  // third of its height) is lit in its own hue: the block Delta E between photo and window in
  // each of 4 x 4 blocks of the box, over the glass, at most 12 at the median.
  std::vector<double> de;
  const int bw = (box.x1 - box.x0) / 4, bh = (box.y1 - box.y0) / 4;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int x0 = box.x0 + i * bw, y0 = box.y0 + j * bh;
      const auto p = mean_lab(w.photo, g.glass, x0, y0, x0 + bw, y0 + bh);
      const auto l = mean_lab(w.lit, g.glass, x0, y0, x0 + bw, y0 + bh);
      de.push_back(std::hypot(p[0] - l[0], p[1] - l[1], p[2] - l[2]));
    }
  std::nth_element(de.begin(), de.begin() + 8, de.end());
  EXPECT_LE(de[8], 12) << "the kite's blocks against the photo (median Delta E)";
  // And it is found and reported.
  const test::JsonValue* subjects = w.json.at("tiling.subjects");
  ASSERT_TRUE(subjects && subjects->kind == test::JsonValue::Kind::array);
  EXPECT_GE(subjects->items.size(), 1u);
}

TEST(BoldGlass, ASaturatedFishKeepsItsChromaAndItsHue) {
  test::TempDir dir;
  test::SubjectBox box{};
  test::write_photo_png(test::fish_photo(1200, 800, &box), dir.file("fish.png"));
  const test::DefaultWindow w = test::render_at_defaults(dir.file("fish.png"), dir);
  ASSERT_TRUE(w.ok) << w.error;
  const test::GlassClipping g = test::glass_clipping(w.map, w.lit);
  // Over the blocks (of 24 x 24 over the frame) inside the fish's box: where the photo's C* is
  // over 40 (the fish is magenta at C* ~ 80, its water purple at ~ 42), the lit window's C* is
  // at least 85% of it and its hue within 20 degrees.
  const int blocks = 24, bw = w.photo.width / blocks, bh = w.photo.height / blocks;
  int saturated = 0, kept = 0;
  for (int j = 0; j < blocks; ++j)
    for (int i = 0; i < blocks; ++i) {
      const int x0 = i * bw, y0 = j * bh;
      if (x0 < box.x0 || y0 < box.y0 || x0 + bw > box.x1 || y0 + bh > box.y1) continue;
      const auto p = mean_lab(w.photo, g.glass, x0, y0, x0 + bw, y0 + bh);
      const double cp = std::hypot(p[1], p[2]);
      if (cp <= 40) continue;
      const auto l = mean_lab(w.lit, g.glass, x0, y0, x0 + bw, y0 + bh);
      const double cl = std::hypot(l[1], l[2]);
      double dh = std::fabs(std::atan2(p[2], p[1]) - std::atan2(l[2], l[1])) * 180 / M_PI;
      dh = std::min(dh, 360 - dh);
      ++saturated;
      kept += cl >= 0.85 * cp && dh <= 20;
    }
  ASSERT_GT(saturated, 10) << "the fish's blocks";
  EXPECT_GE(kept, 0.9 * saturated) << kept << " of " << saturated << " saturated blocks keep their chroma and hue";
}

// The magenta fish on purple water (synthetic_photos) rendered at the defaults, and the fish
// told from its water in the photo by its colour (a* over 55; the water's is under 45),
// opened by a 5 x 5 disc against the noise: nothing the segmenter made.
test::DefaultWindow fish_at_defaults(const test::TempDir& dir) {
  test::write_photo_png(test::fish_photo(1200, 800), dir.file("fish.png"));
  return test::render_at_defaults(dir.file("fish.png"), dir);
}

cv::Mat1b fish_of(const test::RgbImage& photo) {
  const int W = photo.width, H = photo.height;
  cv::Mat1b fish(H, W, static_cast<unsigned char>(0));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      fish(y, x) = test::srgb8_to_lab(photo.rgb[3 * i], photo.rgb[3 * i + 1], photo.rgb[3 * i + 2])[1] > 55 ? 255 : 0;
    }
  cv::morphologyEx(fish, fish, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  return fish;
}

// Item 2: the silhouette is drawn by lead.  Along the fish's outline in the photo (body, fin
// and tail, told from the water by a* over 55), the glass a came's width or two inside it and
// the glass as far outside it are different pieces: a lead runs between them, along the
// outline.  (Lead merely near the outline, as in a ring of crumbs, does not pass.)
TEST(SubjectFirst, TheFishsSilhouetteIsLead) {
  test::TempDir dir;
  const test::DefaultWindow w = fish_at_defaults(dir);
  ASSERT_TRUE(w.ok) << w.error;
  const int W = w.photo.width, H = w.photo.height;
  cv::Mat1b fish = fish_of(w.photo);
  // The outline's inward normal, from the smoothed mask.
  cv::Mat1f soft, gx, gy;
  fish.convertTo(soft, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(soft, soft, cv::Size(0, 0), 3.0);
  cv::Sobel(soft, gx, CV_32F, 1, 0);
  cv::Sobel(soft, gy, CV_32F, 0, 1);
  const float* tile = w.map.planes.plane(ch_tile);
  const double face = w.json.num("tiling.lead_width_px");
  // The first piece met going from the outline along (nx, ny), from one to three came widths.
  auto piece_along = [&](int x, int y, double nx, double ny) {
    for (double d = face; d <= 3 * face; d += 0.5) {
      const int u = static_cast<int>(std::lround(x + d * nx)), v = static_cast<int>(std::lround(y + d * ny));
      if (u < 0 || v < 0 || u >= W || v >= H) return 0;
      if (const int t = static_cast<int>(tile[static_cast<std::size_t>(v) * W + u]); t > 0) return t;
    }
    return 0;
  };
  int outline = 0, parted = 0;
  for (int y = 1; y + 1 < H; ++y)
    for (int x = 1; x + 1 < W; ++x) {
      if (!fish(y, x)) continue;
      if (fish(y - 1, x) && fish(y + 1, x) && fish(y, x - 1) && fish(y, x + 1)) continue; // inside
      const double n = std::hypot(gx(y, x), gy(y, x));
      if (n < 1e-3) continue;
      const double nx = gx(y, x) / n, ny = gy(y, x) / n; // towards the fish
      const int in = piece_along(x, y, nx, ny), out = piece_along(x, y, -nx, -ny);
      if (in == 0 || out == 0) continue; // the tip of a fin: no glass within three cames
      ++outline;
      parted += in != out;
    }
  ASSERT_GT(outline, 500);
  EXPECT_GE(parted, 0.95 * outline) << parted << " of " << outline << " outline points have lead between the fish and its water";
}

// Item 4: no ring of crumbs round a plain subject on a plain ground.  The pieces of water
// beside the fish's silhouette (within 3% of the frame's width of it) are as large as the
// water's elsewhere: their median area at least half the median of the water pieces that lie
// farther away.  The fish is told from its water by the photo's colour (a* over 55; the water's
// is under 45), not by anything the segmenter made.
TEST(SubjectFirst, NoRingOfCrumbsRoundAPlainSubject) {
  test::TempDir dir;
  const test::DefaultWindow w = fish_at_defaults(dir);
  ASSERT_TRUE(w.ok) << w.error;
  const int W = w.photo.width, H = w.photo.height;
  cv::Mat1b fish = fish_of(w.photo);
  cv::Mat1f away; // distance from the fish, pixels
  cv::Mat1b water;
  cv::bitwise_not(fish, water);
  cv::distanceTransform(water, away, cv::DIST_L2, 3);
  const float band = 0.03f * static_cast<float>(W);
  const float* tile = w.map.planes.plane(ch_tile);
  int n = 0;
  for (std::size_t i = 0; i < w.map.planes.pixels(); ++i) n = std::max(n, static_cast<int>(tile[i]));
  std::vector<double> area(static_cast<std::size_t>(n) + 1, 0), in_fish(area.size(), 0);
  std::vector<char> beside(area.size(), 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const auto t = static_cast<std::size_t>(tile[static_cast<std::size_t>(y) * W + x]);
      if (t == 0) continue;
      area[t] += 1;
      in_fish[t] += fish(y, x) ? 1 : 0;
      if (!fish(y, x) && away(y, x) < band) beside[t] = 1;
    }
  std::vector<double> ring, ground;
  for (std::size_t t = 1; t < area.size(); ++t) {
    if (area[t] == 0 || in_fish[t] > 0.5 * area[t]) continue; // a piece of the fish
    (beside[t] ? ring : ground).push_back(area[t]);
  }
  ASSERT_GE(ring.size(), 4u);
  ASSERT_GE(ground.size(), 10u);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_GE(median(ring), 0.5 * median(ground)) << ring.size() << " pieces beside the fish, median " << median(ring)
                                                << " px; " << ground.size() << " farther, median " << median(ground) << " px";
}
