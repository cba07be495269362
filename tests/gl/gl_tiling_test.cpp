// Images larger than the GL texture limit or the memory budget are drawn in tiles, with the
// global pixel centres, so a tiled frame is the untiled frame exactly: no seams.
#include "backend/gl/gl_tiling.hpp"
#include "gl/gl_test_support.hpp"
#include "relight/model_frame.hpp"
#include "support/test_support.hpp"

#include <vector>

namespace vitrail {
namespace {

// Every pixel covered exactly once, and no tile beyond `edge`.
void expect_exact_cover(const gl::TilePlan& plan, int W, int H, int edge) {
  std::vector<int> hits(static_cast<std::size_t>(W) * H, 0);
  for (const gl::Tile& t : plan.tiles) {
    EXPECT_LE(t.width, edge);
    EXPECT_LE(t.height, edge);
    EXPECT_LE(t.width, plan.max_width);
    EXPECT_LE(t.height, plan.max_height);
    for (int y = t.y0; y < t.y0 + t.height; ++y)
      for (int x = t.x0; x < t.x0 + t.width; ++x) ++hits[static_cast<std::size_t>(y) * W + x];
  }
  for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], 1) << "pixel " << i;
}

TEST(GlTilePlan, CoversTheImageOnceWithinTheTextureLimit) {
  gl::TileLimits lim;
  lim.max_edge = 64;
  const gl::TilePlan p = gl::plan_tiles(200, 70, lim);
  EXPECT_EQ(p.tiles.size(), 4u * 2u); // ceil(200/64) x ceil(70/64)
  EXPECT_TRUE(p.resident);
  EXPECT_EQ(p.max_width, 50);  // nearly equal tiles, not 64+64+64+8
  EXPECT_EQ(p.max_height, 35);
  expect_exact_cover(p, 200, 70, 64);
}

TEST(GlTilePlan, OneTileWhenTheImageFits) {
  const gl::TilePlan p = gl::plan_tiles(1920, 1080, gl::TileLimits{});
  ASSERT_EQ(p.tiles.size(), 1u);
  EXPECT_EQ(p.tiles[0].width, 1920);
  EXPECT_EQ(p.tiles[0].height, 1080);
  EXPECT_TRUE(gl::plan_tiles(0, 10, gl::TileLimits{}).tiles.empty());
}

TEST(GlTilePlan, StreamsWhenTheMapExceedsTheBudget) {
  gl::TileLimits lim;
  lim.max_edge = 16384;
  lim.memory_budget = std::size_t{64} << 20; // 64 MiB: a 4K map's 300 MB of planes do not fit
  const gl::TilePlan p = gl::plan_tiles(3840, 2160, lim);
  EXPECT_FALSE(p.resident);
  const std::size_t one_tile = static_cast<std::size_t>(p.max_width) * p.max_height *
                               (gl::gl_texture_bytes_per_px + gl::gl_target_bytes_per_px);
  EXPECT_LE(one_tile, lim.memory_budget);
  EXPECT_GT(p.tiles.size(), 1u);
  expect_exact_cover(p, 3840, 2160, 16384);

  lim.memory_budget = std::size_t{1} << 30; // 1 GiB: it fits, one resident tile
  const gl::TilePlan q = gl::plan_tiles(3840, 2160, lim);
  EXPECT_TRUE(q.resident);
  EXPECT_EQ(q.tiles.size(), 1u);
}

TEST(GlTiling, ForcedSmallTilesGiveTheUntiledFrameExactly) {
  VT_GL_OR_SKIP(whole, test::make_test_gl());
  gl::GlOptions small;
  small.forced_tile_edge = 7;
  VT_GL_OR_SKIP(tiled, test::make_test_gl(small));
  const MapSource map = test::random_map(50, 31, 21);
  test::RefScene s;
  s.point_light = true;
  s.light = {0.1, -0.2, -0.6};
  s.eye = {-0.1, 0.05, 0.6};
  const PreparedMap pm = test::prepare(map, s);
  const LinearRGB a = test::render_with(whole, pm, s);
  const LinearRGB b = test::render_with(tiled, pm, s);
  EXPECT_EQ(whole.tile_count(), 1);
  EXPECT_EQ(tiled.tile_count(), 8 * 5);
  EXPECT_TRUE(tiled.resident());
  EXPECT_TRUE(test::identical(a, b));
}

// The physical model reads the same planes through the same tiles (PhysicalChannel): small
// tiles give the untiled frame exactly for it too.
TEST(GlTiling, PhysicalModelTilesGiveTheUntiledFrameExactly) {
  VT_GL_OR_SKIP(whole, test::make_test_gl());
  gl::GlOptions small;
  small.forced_tile_edge = 15;
  VT_GL_OR_SKIP(tiled, test::make_test_gl(small));
  const MapSource map = test::random_map(40, 29, 24);
  test::RefScene s;
  s.point_light = true;
  s.light = {0.1, 0.3, -0.7};
  s.eye = {-0.1, 0.05, 0.6};
  s.sky = {0.2, 0.3, 0.5};
  Params p = test::scene_params(s);
  p.model.model = "physical";
  auto pm = prepare_physical_map(map, s.ref_thickness, s.window_width, 2);
  ASSERT_TRUE(pm.ok()) << pm.error().what();
  auto mf = make_model_frame(p, FrameGeometry{map.width(), map.height(), pm->window_width_m, pm->window_height_m});
  ASSERT_TRUE(mf.ok()) << mf.error().what();
  LinearRGB a, b;
  ASSERT_TRUE(whole.load(*pm).ok());
  ASSERT_TRUE(tiled.load(*pm).ok());
  ASSERT_TRUE(render_model(whole, *mf, a).ok());
  ASSERT_TRUE(render_model(tiled, *mf, b).ok());
  EXPECT_EQ(tiled.tile_count(), 3 * 2);
  EXPECT_GT(test::lit_fraction(a), 0.5);
  EXPECT_TRUE(test::identical(a, b));
}

TEST(GlTiling, StreamedTilesGiveTheUntiledFrameOnEveryFrame) {
  VT_GL_OR_SKIP(whole, test::make_test_gl());
  gl::GlOptions streamed;
  streamed.memory_budget = 1; // nothing stays resident: tiles are uploaded frame by frame
  streamed.forced_tile_edge = 16;
  VT_GL_OR_SKIP(tiled, test::make_test_gl(streamed));
  const MapSource map = test::random_map(45, 37, 22);
  test::RefScene s;
  const PreparedMap pm = test::prepare(map, s);
  ASSERT_TRUE(whole.load(pm).ok());
  ASSERT_TRUE(tiled.load(pm).ok());
  EXPECT_FALSE(tiled.resident());
  EXPECT_EQ(tiled.tile_count(), 3 * 3);
  for (int frame = 0; frame < 3; ++frame) {
    s.light = {0.3 * frame - 0.3, 0.2, -1};
    const LinearRGB a = test::render_frame(whole, pm, s);
    const LinearRGB b = test::render_frame(tiled, pm, s);
    EXPECT_TRUE(test::identical(a, b)) << "frame " << frame;
  }
  EXPECT_EQ(tiled.uploads(), 3 * 9);
}

TEST(GlTiling, WiderThanTheMaximumTextureSize) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  const int max = gl.driver().max_texture_size;
  ASSERT_GT(max, 0);
  // A strip one texture limit plus a bit wide, a few rows high: cheap, yet really too wide.
  const MapSource map = test::random_map(max + 5, 3, 23);
  test::RefScene s; // point light and perspective eye: every pixel sees its own L and V
  s.point_light = true;
  s.light = {0.2, 0.1, -0.3};
  s.eye = {-0.1, 0.0, 0.4};
  const PreparedMap pm = test::prepare(map, s);
  const LinearRGB a = test::render_with(gl, pm, s);
  EXPECT_EQ(gl.tile_count(), 2);
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(test::agree(a, test::render_with(*cpu, pm, s), 1e-3));
}

} // namespace
} // namespace vitrail
