// The GL pass against the independent double-precision evaluation of docs/geometry.md and docs/models.md
// (tests/support/reference_model), as tests/unit/model_test.cpp does for the CPU back end,
// and against the closed forms the contract gives.
#include "gl/gl_test_support.hpp"
#include "support/test_support.hpp"

#include <cmath>

namespace vitrail {
namespace {

LinearRGB reference_image(const MapSource& map, const test::RefScene& s) {
  LinearRGB ref(map.width(), map.height(), 3);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const auto p = test::reference_pixel(map, x, y, s);
      for (int c = 0; c < 3; ++c) ref.at(c, x, y) = static_cast<float>(p[c]);
    }
  return ref;
}

TEST(GlGolden, MatchesTheReferenceModel) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  const MapSource map = test::random_map(48, 40, 7);
  test::RefScene s;
  s.light = {0.2, 0.35, -1};
  s.eye = {0.1, -0.05, 0.9};
  const LinearRGB got = test::render_with(gl, test::prepare(map, s), s);
  // The CPU meets 1e-4 against this reference (model_test); so must the GL pass.
  EXPECT_TRUE(test::agree(got, reference_image(map, s), 1e-4)) << "directional, perspective";

  test::RefScene p;
  p.point_light = true;
  p.light = {0.3, 0.8, -1.2};
  p.perspective = false;
  p.eye = {0.1, 0.2, 1};
  p.intensity = 2.5;
  p.n = 50;
  const LinearRGB got_p = test::render_with(gl, test::prepare(map, p), p);
  EXPECT_TRUE(test::agree(got_p, reference_image(map, p), 1e-4)) << "point light, distant eye";
}

TEST(GlGolden, ReferenceThicknessAtNormalIncidenceTransmitsTheMapColour) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  // Glass of thickness d_ref lit and seen head-on: T = C_g, F = 0.04, highlight 1:
  // C_final = (1 - 0.04) (1 + 1) C_g^2.
  MapSource map = make_blank_map(4, 4, 3.0f);
  const float cg[3] = {0.8f, 0.3f, 0.05f};
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < map.planes.pixels(); ++i) map.planes.plane(ch_r + c)[i] = cg[c];
  test::RefScene s;
  s.light = {0, 0, -1};
  s.perspective = false;
  s.eye = {0, 0, 1};
  const LinearRGB out = test::render_with(gl, test::prepare(map, s), s);
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        EXPECT_NEAR(out.at(c, x, y), 0.96 * 2 * cg[c] * cg[c], 2e-6 * cg[c]) << c;
}

TEST(GlGolden, LeadIsBlackAndRowsAreNotFlipped) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  // Lead on the top row only, glass elsewhere: a flipped readback would blacken the bottom.
  MapSource map = make_blank_map(9, 5);
  for (int x = 0; x < 9; ++x) map.planes.at(ch_a, x, 0) = 0.0f;
  map.planes.at(ch_r, 8, 4) = 0.25f; // one dim pixel at the bottom right: x not mirrored
  test::RefScene s;
  const LinearRGB out = test::render_with(gl, test::prepare(map, s), s);
  for (int x = 0; x < 9; ++x)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(out.at(c, x, 0), 0.0f) << "lead at (" << x << ",0)";
      EXPECT_GT(out.at(c, x, 4), 0.0f) << "glass at (" << x << ",4)";
    }
  EXPECT_LT(out.at(0, 8, 4), 0.5f * out.at(0, 0, 4));
  EXPECT_TRUE(test::agree(out, reference_image(map, s), 1e-4));
}

} // namespace
} // namespace vitrail
