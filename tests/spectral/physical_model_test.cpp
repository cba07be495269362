// The physical model on the CPU back end: the band-by-band kernel against the shared
// per-pixel function (the one the GL pass runs), energy, and what the map's colour means.
#include "backend/backend.hpp"
#include "relight/model_frame.hpp"
#include "spectral/colour_system.hpp"
#include "support/reference_model.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vitrail {
namespace {

struct Rendered {
  PreparedMap map;
  ModelFrame frame;
  LinearRGB image;
};

Rendered render_physical(const MapSource& map, const test::RefScene& s, const std::string& spectrum = "d65") {
  Params p = test::scene_params(s);
  p.model.model = "physical";
  p.light.spectrum = spectrum;
  Rendered r;
  auto pm = prepare_physical_map(map, s.ref_thickness, s.window_width, 2);
  EXPECT_TRUE(pm.ok()) << (pm.ok() ? "" : pm.error().what());
  r.map = std::move(*pm);
  FrameGeometry g{map.width(), map.height(), r.map.window_width_m, r.map.window_height_m};
  auto mf = make_model_frame(p, g);
  EXPECT_TRUE(mf.ok()) << (mf.ok() ? "" : mf.error().what());
  r.frame = *mf;
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(cpu->load(r.map).ok());
  const Status st = render_model(*cpu, r.frame, r.image);
  EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().what());
  return r;
}

std::vector<test::RefScene> scenes() {
  std::vector<test::RefScene> v;
  test::RefScene s;
  s.light = {0.2, 0.35, -1};
  s.eye = {0.1, -0.05, 0.9};
  v.push_back(s);
  s = {};
  s.point_light = true;
  s.light = {0.3, 0.8, -1.2};
  s.perspective = false;
  s.eye = {0.1, 0.2, 1};
  s.intensity = 2.5;
  s.light_color = {1.0, 0.8, 0.6};
  v.push_back(s);
  s = {};
  s.light = {-0.2, 0.3, -0.5};
  s.eye = {0.1, 0.0, 0.7};
  s.sky = {0.4, 0.6, 1.0};
  s.n = 200;
  s.eta = 1.7;
  v.push_back(s);
  return v;
}

// The CPU kernel sums the bands outside the pixel loop (to vectorise); physical_pixel() sums
// them inside.  Same functions, same order of the sum: the same values to float rounding
// (the compilers contract different multiply-adds: 1e-4 relative to max(|v|, 1e-3)).
TEST(PhysicalModel, CpuKernelEqualsTheSharedPerPixelFunction) {
  unsigned seed = 5;
  for (const test::RefScene& s : scenes()) {
    const MapSource map = test::random_map(37, 23, seed++);
    const Rendered r = render_physical(map, s);
    std::vector<float> got, want;
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        const Planes& p = r.map.planes;
        const glsl::vec2 c(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const glsl::vec3 coeffs(p.at(pc_coeff0, x, y), p.at(pc_coeff1, x, y), p.at(pc_coeff2, x, y));
        const glsl::vec3 N(p.at(pc_nx, x, y), p.at(pc_ny, x, y), p.at(pc_nz, x, y));
        glsl::vec3 v = glsl::physical_pixel(c, coeffs, p.at(pc_coverage, x, y), p.at(pc_thickness_ratio, x, y), N,
                                            r.frame.frame, r.frame.physical);
        if (s.sky[0] > 0)
          v = v + glsl::physical_sky_pixel(c, coeffs, p.at(pc_coverage, x, y), p.at(pc_thickness_ratio, x, y), N,
                                           r.frame.frame, r.frame.physical);
        for (int k = 0; k < 3; ++k) got.push_back(r.image.at(k, x, y));
        want.push_back(v.x), want.push_back(v.y), want.push_back(v.z);
      }
    const auto cmp = test::compare(got, want, 1e-4, 0.0, 1e-4, true);
    EXPECT_TRUE(cmp.pass) << cmp.summary;
  }
}

// The direct beam behind the glass never carries more light than arrived: its luminance is
// at most E times the clear slab's .923, at any angle, thickness and colour.  (Luminance, not
// each channel: the sRGB primaries' weights are negative at some wavelengths, so a saturated
// spectrum under the light can have one channel above the light's own, as real colours outside
// the gamut do; the colour-matching function y is never negative.)
TEST(PhysicalModel, TheBeamNeverCarriesMoreThanTheLight) {
  unsigned seed = 40;
  for (double deg : {0.0, 30.0, 60.0, 80.0, 89.0}) {
    test::RefScene s;
    s.light = {std::sin(deg * M_PI / 180), 0, -std::cos(deg * M_PI / 180)};
    s.intensity = 1.7;
    const MapSource map = test::random_map(29, 31, seed++);
    const Rendered r = render_physical(map, s);
    const LinearRGB beam = direct_beam(r.map, r.frame, 2);
    const spectral::ColourSystem& cs = **spectral::colour_system();
    for (std::size_t i = 0; i < beam.pixels(); ++i) {
      const spectral::Vec3d rgb{beam.plane(0)[i], beam.plane(1)[i], beam.plane(2)[i]};
      for (double v : rgb) ASSERT_GE(v, 0.0);
      ASSERT_LE(cs.xyz(rgb)[1], 1.7 * 0.923078) << deg << " deg";
    }
  }
}

// design.md section 1: the map's colour is the glass's transmittance at the reference
// thickness.  At normal incidence under D65 the slab passes C_g times the two faces' loss
// (.9216 to within the inter-reflections), and twice as thick glass passes less and shifts.
TEST(PhysicalModel, TheMapColourIsTheTransmittanceAtTheReferenceThickness) {
  MapSource map = make_blank_map(4, 1, 3.0f);
  const float colour[3] = {0.9f, 0.6f, 0.1f};
  for (int x = 0; x < 4; ++x) {
    for (int c = 0; c < 3; ++c) map.planes.at(ch_r + c, x, 0) = colour[c];
    map.planes.at(ch_thickness, x, 0) = x < 2 ? 3.0f : 6.0f;
  }
  test::RefScene s;
  s.light = {0, 0, -1};
  s.window_width = 1e-3; // a tiny window: every pixel at normal incidence
  const Rendered r = render_physical(map, s);
  const LinearRGB beam = direct_beam(r.map, r.frame, 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(beam.at(c, 0, 0) / 0.9216, colour[c], 0.01 * colour[c] + 2e-3) << "channel " << c;
    EXPECT_LT(beam.at(c, 3, 0), beam.at(c, 0, 0));
  }
}

TEST(PhysicalModel, LeadIsOpaqueAndSunBelowTheHorizonIsAnError) {
  MapSource map = test::random_map(16, 16, 3);
  for (int x = 0; x < 16; ++x) map.planes.at(ch_a, x, 5) = 0.0f;
  test::RefScene s;
  const Rendered r = render_physical(map, s);
  for (int c = 0; c < 3; ++c)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(r.image.at(c, x, 5), 0.0f);
  Params p = test::scene_params(s);
  p.model.model = "physical";
  p.light.spectrum = "sun";
  p.light.dir = Vec3{0.2, -0.3, -1};
  auto mf = make_model_frame(p, FrameGeometry{16, 16, 1, 1});
  ASSERT_FALSE(mf.ok());
  EXPECT_EQ(mf.error().subject, "--light-spectrum");
  EXPECT_EQ(mf.error().kind, ErrorKind::usage);
}

} // namespace
} // namespace vitrail
