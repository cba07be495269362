// The paper model on both back ends against the independent double-precision reference
// (tests/support/reference_model), and the physics it must obey.  Every test runs on the CPU
// kernel and on the GL pass (PaperModel/cpu, PaperModel/gl): they evaluate the same file,
// but through two compilers, two sets of built-ins and two schedules.
#include "backend/backend.hpp"
#include "backend/gl/gl_backend.hpp"
#include "params/param_table.hpp"
#include "relight/frame.hpp"
#include "relight/prepared_map.hpp"
#include "support/reference_model.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace vitrail {
namespace {

// One GL back end for the whole process (a context and a shader compile per test would cost
// seconds on llvmpipe); nullptr when no context can be made, with the reason.
gl::GlBackend* shared_gl(std::string* why) {
  static std::string reason;
  static std::unique_ptr<gl::GlBackend> backend = [] {
    auto context = gl::make_osmesa_context();
    if (!context) return reason = context.error().what(), std::unique_ptr<gl::GlBackend>();
    auto b = gl::make_gl_backend(std::move(*context), gl::GlOptions{}, 2);
    if (!b) return reason = b.error().what(), std::unique_ptr<gl::GlBackend>();
    return std::move(*b);
  }();
  if (why) *why = reason;
  return backend.get();
}

class PaperModel : public ::testing::TestWithParam<std::string> {
protected:
  void SetUp() override {
    std::string why;
    if (gl() && !shared_gl(&why)) VT_SKIP_WITHOUT_GL(false, "no OpenGL context: " << why);
  }
  bool gl() const { return GetParam() == "gl"; }

  LinearRGB render(const MapSource& map, const test::RefScene& s) {
    const PreparedMap pm = prepare_map(map, s.ref_thickness, s.window_width, 2);
    FrameGeometry g{map.width(), map.height(), pm.window_width_m, pm.window_height_m};
    auto frame = make_frame(test::scene_params(s), g);
    EXPECT_TRUE(frame.ok()) << (frame.ok() ? "" : frame.error().what());
    std::unique_ptr<Backend> cpu;
    Backend* backend = gl() ? static_cast<Backend*>(shared_gl(nullptr)) : (cpu = make_cpu_backend(2)).get();
    LinearRGB out;
    EXPECT_TRUE(backend->load(pm).ok());
    EXPECT_TRUE(backend->render(*frame, out).ok());
    return out;
  }

  // A tolerance for `value`: the CPU's as given; the GL pass's no tighter than the two back
  // ends' agreement (1e-3 relative, docs/command-line.md).
  double tol(double cpu_tolerance, double value) const {
    return gl() ? std::max(cpu_tolerance, 1e-3 * std::fabs(value)) : cpu_tolerance;
  }

  void expect_matches_reference(const MapSource& map, const test::RefScene& s, const std::string& what) {
    const LinearRGB out = render(map, s);
    std::vector<float> got, want;
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        const auto ref = test::reference_pixel(map, x, y, s);
        for (int c = 0; c < 3; ++c) {
          got.push_back(out.at(c, x, y));
          want.push_back(static_cast<float>(ref[c]));
        }
      }
    // Relative to max(|ref|, 1e-3): float evaluation with polynomial exp2/log2 vs double.
    const double rel = gl() ? 1.2e-3 : 1e-4;
    const auto r = test::compare(got, want, rel, 0.0, rel, true);
    EXPECT_TRUE(r.pass) << what << ": " << r.summary;
  }
};

INSTANTIATE_TEST_SUITE_P(Backends, PaperModel, ::testing::Values("cpu", "gl"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST_P(PaperModel, MatchesReferenceDirectionalPerspective) {
  const MapSource map = test::random_map(64, 48, 1);
  test::RefScene s;
  s.light = {0.2, 0.35, -1};
  s.eye = {0.1, -0.05, 0.9};
  expect_matches_reference(map, s, "directional light, perspective eye");
}

TEST_P(PaperModel, MatchesReferencePointLightDistantViewer) {
  const MapSource map = test::random_map(50, 70, 2);
  test::RefScene s;
  s.point_light = true;
  s.light = {0.3, 0.8, -1.2};
  s.perspective = false;
  s.eye = {0.1, 0.2, 1};
  s.intensity = 2.5;
  s.light_color = {1.0, 0.8, 0.6};
  s.window_width = 0.7;
  expect_matches_reference(map, s, "point light, distant viewer");
}

TEST_P(PaperModel, MatchesReferenceAcrossGlassParameters) {
  const MapSource map = test::random_map(32, 32, 3);
  for (double eta : {1.0, 1.2, 1.5, 2.0})
    for (double n : {1.0, 5.0, 20.0, 200.0})
      for (double dref : {1.0, 3.0, 6.0}) {
        test::RefScene s;
        s.eta = eta;
        s.n = n;
        s.ref_thickness = dref;
        s.light = {-0.4, 0.1, -0.7};
        s.eye = {0, 0, 0.5}; // close: the eye sees the light through part of the window
        expect_matches_reference(map, s, "eta " + std::to_string(eta) + " n " + std::to_string(n));
      }
}

TEST_P(PaperModel, ReferenceThicknessAtNormalIncidenceTransmitsTheMapColour) {
  // Glass of thickness d_ref lit and seen head-on: T = C_g, so C_final = (1-F)(1+1)C_g^2.
  MapSource map = make_blank_map(4, 4, 3.0f);
  const float cg[3] = {0.8f, 0.3f, 0.05f};
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < map.planes.pixels(); ++i) map.planes.plane(ch_r + c)[i] = cg[c];
  test::RefScene s;
  s.light = {0, 0, -1};
  s.perspective = false;
  s.eye = {0, 0, 1};
  const LinearRGB out = render(map, s);
  for (int c = 0; c < 3; ++c) {
    const double want = 0.96 * 2 * cg[c] * cg[c];
    EXPECT_NEAR(out.at(c, 1, 1), want, tol(2e-6 * cg[c], want));
  }
}

// The paper's model is not energy-conserving (docs/models.md): its lobe cos(theta1) + cos^n
// reaches 2.  What holds, and is tested: the output is finite, never negative, and at most
// 2 E A C_g, since (1 - F) <= 1 and T <= 1.
TEST_P(PaperModel, NeverNegativeAndAtMostTwiceTheLightTimesTheGlass) {
  const MapSource map = test::random_map(64, 64, 4);
  for (int trial = 0; trial < 12; ++trial) {
    test::RefScene s;
    s.light = {std::sin(trial * 0.7), std::cos(trial * 1.3), -0.2 - 0.1 * trial};
    s.eye = {0.3 * std::cos(trial), 0.2, 0.3 + 0.1 * trial};
    s.intensity = 1 + trial;
    s.eta = 1 + 0.1 * trial;
    const LinearRGB out = render(map, s);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        for (int c = 0; c < 3; ++c) {
          const float v = out.at(c, x, y);
          ASSERT_TRUE(std::isfinite(v));
          ASSERT_GE(v, 0.0f);
          // (1-F) <= 1, cos1 + highlight <= 2, T <= 1: never more than 2 E C_g A.
          const double bound = 2 * s.intensity * map.planes.at(ch_a, x, y) * map.planes.at(ch_r + c, x, y);
          ASSERT_LE(v, bound * (1 + (gl() ? 1e-3 : 1e-5)) + 1e-7) << x << "," << y;
        }
  }
}

TEST_P(PaperModel, LeadIsBlackAndCoverageScales) {
  MapSource map = test::random_map(16, 16, 5);
  for (int x = 0; x < 16; ++x) map.planes.at(ch_a, x, 3) = 0.0f;
  MapSource half = map;
  for (std::size_t i = 0; i < half.planes.pixels(); ++i) half.planes.plane(ch_a)[i] *= 0.5f;
  test::RefScene s;
  const LinearRGB full = render(map, s), halved = render(half, s);
  for (int x = 0; x < 16; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(full.at(c, x, 3), 0.0f);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(halved.at(c, x, y), 0.5f * full.at(c, x, y), tol(1e-6, 0.5 * full.at(c, x, y)));
}

TEST_P(PaperModel, LightFromTheRoomSideGivesNoLight) {
  const MapSource map = test::random_map(16, 16, 6);
  test::RefScene s;
  s.light = {0.1, 0.2, 1}; // the light is inside the room: the outer face is not lit
  const LinearRGB out = render(map, s);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < out.pixels(); ++i) EXPECT_EQ(out.plane(c)[i], 0.0f);
}

TEST_P(PaperModel, ThickerGlassIsDarkerAndDeeper) {
  // Deeper: the ratio between the strongest and the weakest channel grows with thickness.
  MapSource map = make_blank_map(1, 1);
  const float cg[3] = {0.7f, 0.4f, 0.2f};
  for (int c = 0; c < 3; ++c) map.planes.at(ch_r + c, 0, 0) = cg[c];
  test::RefScene s;
  s.light = {0.3, 0.2, -1};
  double prev_sum = 1e9, prev_ratio = 0;
  for (float d = 0.5f; d <= 12.0f; d += 0.5f) {
    map.planes.at(ch_thickness, 0, 0) = d;
    const LinearRGB out = render(map, s);
    const double sum = out.at(0, 0, 0) + out.at(1, 0, 0) + out.at(2, 0, 0);
    const double ratio = out.at(0, 0, 0) / out.at(2, 0, 0);
    EXPECT_LT(sum, prev_sum) << d << " mm";
    EXPECT_GT(ratio, prev_ratio) << d << " mm";
    prev_sum = sum;
    prev_ratio = ratio;
  }
}

TEST_P(PaperModel, ReflectionLossVanishesAsIorTendsToOne) {
  MapSource map = make_blank_map(1, 1);
  for (int c = 0; c < 3; ++c) map.planes.at(ch_r + c, 0, 0) = 0.6f;
  test::RefScene s;
  s.light = {0, 0, -1};
  s.perspective = false;
  s.eye = {0, 0, 1};
  double prev = 0;
  for (double eta : {2.0, 1.5, 1.2, 1.05, 1.01, 1.0}) {
    s.eta = eta;
    const double v = render(map, s).at(0, 0, 0);
    EXPECT_GT(v, prev) << "eta " << eta;
    prev = v;
  }
  EXPECT_NEAR(prev, 2 * 0.6 * 0.6, tol(1e-6, 0.72)) << "eta = 1: (1-F) = 1";
}

TEST_P(PaperModel, PointLightFallsOffWithTheSquareOfDistance) {
  MapSource map = make_blank_map(1, 1);
  test::RefScene s;
  s.point_light = true;
  s.perspective = false;
  s.eye = {0, 0, 1};
  s.n = 0.0; // highlight 1 when the eye faces the light: isolates the falloff
  s.light = {0, 0, -1};
  const double near = render(map, s).at(0, 0, 0);
  s.light = {0, 0, -3};
  const double far = render(map, s).at(0, 0, 0);
  EXPECT_NEAR(near / far, 9.0, tol(1e-4, 9.0));
}

TEST_P(PaperModel, HighlightPeaksWhereTheEyeLooksIntoTheLight) {
  MapSource map = make_blank_map(101, 101);
  test::RefScene s;
  s.light = {0, 0, -1};
  s.eye = {0, 0, 1.5};
  s.n = 50;
  const LinearRGB out = render(map, s);
  EXPECT_GT(out.at(0, 50, 50), out.at(0, 10, 50));
  EXPECT_GT(out.at(0, 50, 50), out.at(0, 50, 90));
}

TEST_P(PaperModel, SkyTermMatchesReferenceAndAddsToTheSun) {
  const MapSource map = test::random_map(40, 30, 7);
  test::RefScene s;
  s.light = {0.2, 0.1, -1};
  s.eye = {0.2, -0.1, 0.8};
  s.sky = {0.3, 0.5, 0.9};
  expect_matches_reference(map, s, "sun and sky");
  // Sky alone: a light behind the window in the room gives nothing, the sky still shows.
  s.light = {0, 0, 1};
  expect_matches_reference(map, s, "sky only");
  const LinearRGB sky_only = render(map, s);
  double sum = 0;
  for (std::size_t i = 0; i < sky_only.pixels(); ++i) sum += sky_only.plane(2)[i];
  EXPECT_GT(sum, 1.0);
}

TEST_P(PaperModel, SkyAddsAtMostItsRadianceThroughTheGlass) {
  const MapSource map = test::random_map(32, 32, 8);
  test::RefScene s;
  s.sky = {2, 1, 0.5};
  const LinearRGB out = render(map, s);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int c = 0; c < 3; ++c) {
        const double A = map.planes.at(ch_a, x, y), Cg = map.planes.at(ch_r + c, x, y);
        ASSERT_LE(out.at(c, x, y), (2 * s.intensity + s.sky[c]) * A * Cg * (1 + (gl() ? 1e-3 : 1e-5)) + 1e-7);
      }
}

} // namespace
} // namespace vitrail
