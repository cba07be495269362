// The tiling's contract on the shipped photos and on synthetic photos made for the test,
// measured against the photo with the tests' own code (support/window_measures): every pixel
// is lead or in exactly one connected piece, no piece under the minimum area, 40-3000 pieces,
// 5th-percentile solidity >= 0.6, lead <= 15%, >= 60% of the photo's strong edges within 1.5
// lead widths of lead, pieces close in colour to the photo under them, a cartoon without a
// warning; and the same map at any thread count.
#include "cartoon/pattern.hpp"
#include "params/param_table.hpp"
#include "segment/segment.hpp"
#include "support/test_support.hpp"
#include "support/synthetic_photos.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace vitrail;

namespace {

// A number from a flat JSON dump ("key":value); the stats object is one line.
double json_number(const Json& j, const std::string& key) {
  const std::string s = j.dump();
  const auto at = s.find("\"" + key + "\":");
  if (at == std::string::npos) return NAN;
  return std::stod(s.substr(at + key.size() + 3));
}

Params quiet_defaults(int threads = 0) {
  Params p = default_params();
  p.run.threads = threads;
  return p;
}

// The defaults, with the cartoon made (as --json makes it) and so its warnings.
Params with_cartoon() {
  Params p = quiet_defaults();
  p.run.json = true;
  return p;
}

// Checks the per-pixel contract directly on the map, independently of the reported stats.
void expect_pixel_contract(const MapSource& m, double min_area, const std::string& what) {
  const int W = m.width(), H = m.height();
  const float* tile = m.planes.plane(ch_tile);
  const float* a = m.planes.plane(ch_a);
  int max_tile = 0;
  for (std::size_t i = 0; i < m.planes.pixels(); ++i) {
    ASSERT_EQ(tile[i] == 0.0f, a[i] == 0.0f) << what << ": lead and tile 0 must coincide at " << i;
    ASSERT_EQ(tile[i], std::floor(tile[i])) << what;
    max_tile = std::max(max_tile, static_cast<int>(tile[i]));
  }
  // Connected components per tile (flood fill): exactly one each.
  std::vector<int> comp(m.planes.pixels(), 0), first(static_cast<std::size_t>(max_tile) + 1, 0);
  std::vector<double> area(static_cast<std::size_t>(max_tile) + 1, 0);
  int next = 0;
  std::vector<int> stack;
  for (int start = 0; start < W * H; ++start) {
    if (tile[start] == 0 || comp[start]) continue;
    const int t = static_cast<int>(tile[start]);
    ASSERT_EQ(first[t], 0) << what << ": tile " << t << " is in more than one piece";
    first[t] = ++next;
    stack.assign(1, start);
    comp[start] = next;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      area[t] += 1;
      const int x = i % W, y = i / W;
      // 8-connected: a thin tip of glass crossing the pixel grid diagonally is still one piece.
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy, j = ny * W + nx;
          if (nx >= 0 && ny >= 0 && nx < W && ny < H && !comp[j] && tile[j] == tile[i]) comp[j] = next, stack.push_back(j);
        }
    }
  }
  for (int t = 1; t <= max_tile; ++t) {
    if (area[t] > 0) {
      EXPECT_GE(area[t], min_area) << what << ": tile " << t << " is too small";
    }
  }
  // No pinholes (issue 13, item 8): no speck of glass on the far side of a came (the map is
  // drawn from the curves with nothing after it: issue 17, item 1).
  EXPECT_EQ(test::glass_specks(m), 0) << what << ": specks of glass cut off from their piece by lead";
  // Lead round the frame.
  for (int x = 0; x < W; ++x) EXPECT_EQ(a[x], 0.0f) << what << ": no lead on the top frame";
}

// The contract, measured against the photo by the tests' own code (support/window_measures),
// and the figures that `segment --json` reports held to the same measurements.
void expect_quality(const SegmentResult& r, const test::RgbImage& photo_any_size, const std::string& what) {
  const Json& s = r.stats;
  const test::RgbImage photo = test::resized(photo_any_size, r.map.width(), r.map.height());
  const double lead_width = json_number(s, "lead_width_px");
  ASSERT_GT(lead_width, 0) << what;
  const test::WindowMeasures m = test::measure_window(photo, r.map, 1.5 * lead_width);
  EXPECT_GE(m.pieces, 40) << what;
  EXPECT_LE(m.pieces, 3000) << what;
  EXPECT_GE(m.solidity_p05, 0.6) << what;
  EXPECT_LE(m.lead_fraction, 0.15) << what;
  // Lead along the photo's own strong contours (which every test photo has).
  ASSERT_GT(m.strong_edge_px, 200) << what << ": no strong edges in the photo, nothing to measure";
  EXPECT_GE(m.edge_on_lead, 0.6) << what << " (" << m.strong_edge_px << " strong edge pixels)";
  // Each piece one colour close to the photo's under it.
  EXPECT_LE(m.piece_delta_e, 14) << what;
  // Pieces follow the subject: more of them where the photo has more detail (issue 11).
  const double rho = test::detail_correlation(photo, r.map);
  EXPECT_GE(rho, 0.5) << what;
  EXPECT_NEAR(json_number(s, "detail_rho"), rho, 0.12) << what; // --json measures the working copy
  // And by another rule than the one that placed them (issue 17, item 5).
  const double contour_rho = test::contour_correlation(photo, r.map);
  EXPECT_GE(contour_rho, 0.5) << what << ": pieces per block against the density of the photo's contours";
  std::printf("%s: %d pieces, solidity p05 %.3f, lead %.3f, strong edges %lld px, on lead %.3f, piece dE %.2f, "
              "detail rho %.3f (contours %.3f)\n",
              what.c_str(), m.pieces, m.solidity_p05, m.lead_fraction, m.strong_edge_px, m.edge_on_lead,
              m.piece_delta_e, rho, contour_rho);
  // What --json says is what is measured here.
  EXPECT_EQ(json_number(s, "tile_count"), m.pieces) << what;
  EXPECT_NEAR(json_number(s, "p05"), m.solidity_p05, 0.03) << what;
  EXPECT_NEAR(json_number(s, "lead_fraction"), m.lead_fraction, 1e-4) << what;
  EXPECT_EQ(json_number(s, "disconnected_tiles"), 0) << what;
  EXPECT_EQ(json_number(s, "glass_specks"), 0) << what;
  EXPECT_EQ(json_number(s, "pinched_pieces"), 0) << what;
  EXPECT_EQ(json_number(s, "threaded_pieces"), 0) << what;
  // Issue 28, item 3: four cames at a joint at most (two joints closer than a came's face are one).
  EXPECT_LE(test::most_pieces_round_a_point(r.map, lead_width), 4) << what << ": pieces round one joint";
  EXPECT_GE(json_number(s, "min"), r.targets.min_area) << what; // tile_area_px.min comes first
  expect_pixel_contract(r.map, r.targets.min_area, what);
  // Issue 12: a glazier can cut every piece as drawn (no narrow strip, neck, deep inside curve
  // or hole at --min-width-mm's default).
  if (r.pattern) {
    for (const cartoon::Warning& w : r.pattern->warnings) ADD_FAILURE() << what << ": " << w.message;
    // Issue 11, item 6: no notch a cutter could not follow.  Over 3 mm either side, a cut line
    // turns inward by 60 degrees at most (a curve of about 6 mm radius).
    double notch = 0;
    for (const cartoon::CutPiece& piece : r.pattern->pieces)
      for (const auto& path : piece.cut) notch = std::max(notch, test::sharpest_inside_turn(test::path_points(path), 3.0));
    std::printf("%s: sharpest inside turn of a cut line %.0f degrees over 3 mm\n", what.c_str(), notch);
    EXPECT_LE(notch, 60) << what << ": a notch in a cut line";
  }
}

} // namespace

class ShippedPhoto : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedPhoto, TilingMeetsTheQualityContract) {
  const std::string path = test::data_path(std::string("photos/") + GetParam());
  auto r = segment_photo_file(path, with_cartoon(), Log{}, true);
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_TRUE(r->pattern);
  const test::RgbImage photo = test::read_rgb(path);
  ASSERT_GT(photo.width, 0) << path;
  expect_quality(*r, photo, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Segment, ShippedPhoto,
                         ::testing::Values("astronaut.png", "chelsea.png", "coffee.png", "rocket.jpg"));

TEST(Segment, MeetsTheContractOnSyntheticPhotos) {
  const int sizes[][2] = {{700, 380}, {333, 500}, {420, 420}};
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Photo photo = test::blob_photo(seed, sizes[seed - 1][0], sizes[seed - 1][1]);
    auto r = segment_photo(photo, with_cartoon(), Log{}, true);
    ASSERT_TRUE(r.ok()) << r.error().what();
    ASSERT_TRUE(r->pattern);
    expect_quality(*r, test::as_rgb(photo), "synthetic photo " + std::to_string(seed));
  }
}

TEST(Segment, SameMapAtAnyThreadCountAndSeedChangesOnlyTheGlass) {
  const Photo photo = test::blob_photo(7, 300, 200);
  auto one = segment_photo(photo, quiet_defaults(1), Log{}, false);
  auto two = segment_photo(photo, quiet_defaults(2), Log{}, false);
  ASSERT_TRUE(one.ok() && two.ok());
  for (int c = 0; c < map_channel_count; ++c)
    for (std::size_t i = 0; i < one->map.planes.pixels(); ++i)
      ASSERT_EQ(one->map.planes.plane(c)[i], two->map.planes.plane(c)[i]) << map_channel_names[c] << " at " << i;
  Params other = quiet_defaults(2);
  other.segment.seed = 99;
  auto reseeded = segment_photo(photo, other, Log{}, false);
  ASSERT_TRUE(reseeded.ok());
  bool thickness_differs = false;
  for (std::size_t i = 0; i < one->map.planes.pixels(); ++i) {
    ASSERT_EQ(one->map.planes.plane(ch_tile)[i], reseeded->map.planes.plane(ch_tile)[i]);
    thickness_differs |= one->map.planes.plane(ch_thickness)[i] != reseeded->map.planes.plane(ch_thickness)[i];
  }
  EXPECT_TRUE(thickness_differs);
}

TEST(Segment, GlassIsNotFlatButNormalsAreUnitAndFaceTheRoom) {
  const Photo photo = test::blob_photo(3, 240, 240);
  auto r = segment_photo(photo, quiet_defaults(), Log{}, false);
  ASSERT_TRUE(r.ok());
  const auto& m = r->map;
  double tmin = 1e9, tmax = 0;
  for (std::size_t i = 0; i < m.planes.pixels(); ++i) {
    if (m.planes.plane(ch_a)[i] == 0) continue;
    const double nx = m.planes.plane(ch_nx)[i], ny = m.planes.plane(ch_ny)[i], nz = m.planes.plane(ch_nz)[i];
    ASSERT_NEAR(nx * nx + ny * ny + nz * nz, 1.0, 1e-5);
    ASSERT_GT(nz, 0.99); // a few degrees of tilt, no more
    tmin = std::min(tmin, double(m.planes.plane(ch_thickness)[i]));
    tmax = std::max(tmax, double(m.planes.plane(ch_thickness)[i]));
  }
  EXPECT_GT(tmax - tmin, 0.2); // mm: pieces differ in thickness
  Params flat = quiet_defaults();
  flat.segment.glass_variation = 0;
  auto f = segment_photo(photo, flat, Log{}, false);
  for (std::size_t i = 0; i < f->map.planes.pixels(); ++i) ASSERT_EQ(f->map.planes.plane(ch_nz)[i], 1.0f);
}

TEST(Segment, TileCountFollowsTheRequest) {
  const Photo photo = test::blob_photo(5, 500, 400);
  for (int n : {60, 300}) {
    Params p = quiet_defaults();
    p.segment.tiles = n;
    auto r = segment_photo(photo, p, Log{}, true);
    ASSERT_TRUE(r.ok());
    const double got = json_number(r->stats, "tile_count");
    EXPECT_GT(got, 0.6 * n) << n;
    EXPECT_LT(got, 1.6 * n) << n;
  }
}
