// The physical model on the CPU back end: the band-by-band kernel against the shared
// per-pixel function (the one the GL pass runs), energy, and what the map's colour means.
#include "backend/backend.hpp"
#include "relight/model_frame.hpp"
#include "spectral/colour_system.hpp"
#include "support/physical_reference.hpp"
#include "support/reference_model.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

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
        const PreparedMap& p = r.map;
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

// docs/map-source.md: the map's colour is the glass's transmittance at the reference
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

// The whole physical pixel (coverage, cos(theta1), the lobe, the point light's falloff, the
// slab, the spectrum under the light) against the double-precision reference of
// tests/support/physical_reference, which shares no formula with physical_model.glsl: random
// maps, lights, eyes, indices, diffusions, exponents and light spectra.  The tolerance is
// that of the renderer's 32 bands against the 5 nm integral: 4% of the pixel's brightest
// channel plus 2e-3 of the light (measured: up to 5% of one channel, under a 2500 K black
// body, whose band centroids are D65's), well inside what a wrong term would cost (the lobe's
// (n+2)/2, a cos(theta1), a polarisation: 10% to several times).
TEST(PhysicalModel, WholePixelMatchesTheDoublePrecisionReference) {
  const spectral::ColourSystem& cs = **spectral::colour_system();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0, 1);
  const char* spectra[] = {"d65", "a", "blackbody", "d50"};
  double worst = 0;
  for (int scene = 0; scene < 12; ++scene) {
    test::RefScene s;
    s.point_light = scene % 3 == 1;
    s.light = s.point_light ? std::array<double, 3>{u(rng) - 0.5, u(rng) - 0.5, -0.3 - u(rng)}
                            : std::array<double, 3>{u(rng) - 0.5, u(rng) - 0.5, -0.2 - u(rng)};
    s.perspective = scene % 2 == 0;
    s.eye = {0.6 * (u(rng) - 0.5), 0.6 * (u(rng) - 0.5), 0.5 + u(rng)};
    s.eta = 1.2 + 0.7 * u(rng);
    s.n = scene % 4 == 3 ? 200 : 1 + 40 * u(rng);
    s.intensity = 0.5 + 2 * u(rng);
    s.light_color = {0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng)};
    s.ref_thickness = 2 + 2 * u(rng);
    if (scene % 5 == 4) s.sky = {0.3, 0.5, 0.9};
    const double diffusion = scene % 6 == 5 ? 1.0 : u(rng);
    const std::string spectrum = spectra[scene % 4];
    const double cct = 2500 + 6000 * u(rng);

    Params p = test::scene_params(s);
    p.model.model = "physical";
    p.model.diffusion = diffusion;
    p.light.spectrum = spectrum;
    p.light.cct_kelvin = cct;
    const MapSource map = test::random_map(23, 17, 300 + static_cast<unsigned>(scene));
    auto pm = prepare_physical_map(map, s.ref_thickness, s.window_width, 1);
    ASSERT_TRUE(pm.ok());
    auto mf = make_model_frame(p, FrameGeometry{map.width(), map.height(), pm->window_width_m, pm->window_height_m});
    ASSERT_TRUE(mf.ok()) << mf.error().what();
    auto cpu = make_cpu_backend(1);
    ASSERT_TRUE(cpu->load(*pm).ok());
    LinearRGB img;
    ASSERT_TRUE(render_model(*cpu, *mf, img).ok());

    const test::PhysicalRefLight light = test::physical_ref_light(cs, spectrum, cct, diffusion);
    int lit = 0;
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        const auto want = test::reference_physical_pixel(cs, map, *pm, x, y, s, light);
        const double brightest = std::max({want[0], want[1], want[2]});
        for (int c = 0; c < 3; ++c) {
          const double got = img.at(c, x, y);
          const double tol = 0.04 * brightest + 2e-3 * s.intensity;
          ASSERT_NEAR(got, want[c], tol) << "scene " << scene << " (" << spectrum << ", eta " << s.eta << ", n " << s.n
                                         << ", diffusion " << diffusion << ") pixel " << x << "," << y << " channel " << c;
          worst = std::max(worst, std::fabs(got - want[c]) / tol);
          lit += want[c] > 1e-3;
        }
      }
    EXPECT_GT(lit, 200) << "scene " << scene << " is mostly dark: the comparison would prove little";
  }
  std::printf("worst error: %.2f of the tolerance\n", worst);
}

} // namespace
} // namespace vitrail
