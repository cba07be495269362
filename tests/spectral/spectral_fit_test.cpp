// Spectral upsampling of glass colours (Jakob & Hanika 2019), the light's spectrum and the
// per-band integration the renderer uses, against docs/reference-values.md.
#include "mapsource/map_source.hpp"
#include "model/physical_model.hpp"
#include "spectral/cie_tables.hpp"
#include "spectral/colour_system.hpp"
#include "spectral/glass_spectra.hpp"
#include "spectral/light_spectrum.hpp"
#include "spectral/sigmoid_fit.hpp"

#include "support/physical_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vitrail::spectral {
namespace {

const ColourSystem& cs() {
  auto r = colour_system();
  if (!r) ADD_FAILURE() << r.error().what();
  return **r;
}

double hue_of_rgb(const Vec3d& rgb) { return test::lab_hue_deg(cs().lab(cs().xyz(rgb))); }

Vec3d to3(const glsl::vec3& v) { return {v.x, v.y, v.z}; }

TEST(SpectralFit, ReproducesGlassColoursExactly) {
  const Vec3d colours[] = {{0.9, 0.6, 0.1},   {0.08, 0.15, 0.7}, {0.7, 0.05, 0.04}, {0.05, 0.4, 0.1},
                           {0.95, 0.93, 0.8}, {1, 1, 1},         {1e-4, 1e-4, 1e-4}, {0.5, 0.02, 0.6},
                           {0.002, 0.3, 0.9}, {0.99, 0.99, 0.01}};
  for (const Vec3d& c : colours) {
    const SigmoidFit fit = fit_sigmoid(cs(), c);
    EXPECT_LT(fit.delta_e, 1e-3) << c[0] << "," << c[1] << "," << c[2];
    const Vec3d back = test::reference_sigmoid_rgb(cs(), fit.c);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], c[i], 2e-4 + 2e-3 * c[i]) << c[0] << "," << c[1] << "," << c[2];
    for (double nm = 360; nm <= 830; nm += 5) {
      const double T = sigmoid_spectrum(fit.c, nm);
      EXPECT_GT(T, 0.0);
      EXPECT_LE(T, 1.0);
    }
  }
}

TEST(SpectralFit, WarmStartGivesTheSameSpectrum) {
  const SigmoidFit a = fit_sigmoid(cs(), {0.3, 0.5, 0.2});
  const SigmoidFit b = fit_sigmoid(cs(), {0.31, 0.5, 0.19});
  const SigmoidFit c = fit_sigmoid(cs(), {0.31, 0.5, 0.19}, &a.c);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b.c[i], c.c[i], 1e-3 * std::max(1.0, std::fabs(b.c[i])));
}

// docs/reference-values.md: hue (CIELAB h) at four times the reference thickness: amber (.9,.6,.1) 88.4 ->
// 71.9 degrees; cobalt (.08,.15,.7) 292.0 -> 317.2 degrees.  Thicker glass is not just darker.
TEST(SpectralFit, ThickerGlassShiftsInHueAsRealGlassDoes) {
  struct Case { Vec3d rgb; double h1, h4; } cases[] = {{{0.9, 0.6, 0.1}, 88.4, 71.9}, {{0.08, 0.15, 0.7}, 292.0, 317.2}};
  for (const auto& k : cases) {
    const SigmoidFit fit = fit_sigmoid(cs(), k.rgb);
    EXPECT_NEAR(hue_of_rgb(test::reference_sigmoid_rgb(cs(), fit.c, 1.0)), k.h1, 0.1);
    EXPECT_NEAR(hue_of_rgb(test::reference_sigmoid_rgb(cs(), fit.c, 4.0)), k.h4, 0.15);
  }
}

// The renderer integrates per band (VT_BANDS), not on the 5 nm grid: at normal incidence its
// slab transmittance keeps the hue within half a degree of the 5 nm reference, thin or thick,
// and each channel within 1e-3 + 1.2%.
TEST(SpectralFit, RendererBandsKeepTheHue) {
  auto pc = physical_constants(cs(), LightSpectrum{}, 0.5, 20);
  ASSERT_TRUE(pc.ok()) << pc.error().what();
  for (const Vec3d& rgb : {Vec3d{0.9, 0.6, 0.1}, Vec3d{0.08, 0.15, 0.7}, Vec3d{0.7, 0.05, 0.04}, Vec3d{0.1, 0.5, 0.15}})
    for (double k : {0.5, 1.0, 2.0, 4.0}) {
      const SigmoidFit fit = fit_sigmoid(cs(), rgb);
      const glsl::vec3 c(static_cast<float>(fit.c[0]), static_cast<float>(fit.c[1]), static_cast<float>(fit.c[2]));
      glsl::vec3 sum(0.0f);
      for (int i = 0; i < glsl::VT_BANDS; ++i)
        sum = sum + pc->light_weight[i] *
                        glsl::band_transmittance(c, pc->lambda[i], static_cast<float>(k), glsl::vec2(0.0f));
      const Vec3d want = test::reference_sigmoid_rgb(cs(), fit.c, k);
      EXPECT_NEAR(hue_of_rgb(to3(sum)), hue_of_rgb(want), 0.5) << rgb[0] << "," << rgb[1] << "," << rgb[2] << " x" << k;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(to3(sum)[i], want[i], 1e-3 + 0.012 * std::fabs(want[i]));
    }
}

TEST(LightSpectrum, ClearGlassShowsTheLightsColour) {
  auto white = [&](const LightSpectrum& l) {
    auto pc = physical_constants(cs(), l, 0.5, 20);
    EXPECT_TRUE(pc.ok()) << (pc.ok() ? "" : pc.error().what());
    glsl::vec3 s(0.0f);
    for (int i = 0; i < glsl::VT_BANDS; ++i) s = s + pc->light_weight[i];
    return to3(s);
  };
  const Vec3d d65 = white(LightSpectrum{});
  for (double v : d65) EXPECT_NEAR(v, 1.0, 1e-5);
  // A 2856 K black body is CIE illuminant A (tungsten): the same colour from Planck's law and
  // from colord's table, and warm (red over blue).
  LightSpectrum bb;
  bb.kind = LightSpectrum::blackbody;
  bb.cct_kelvin = 2856;
  const Vec3d a_planck = white(bb);
  const Vec3d a_table = white(light_spectrum_named("a"));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a_planck[i], a_table[i], 0.01);
  EXPECT_GT(a_planck[0] / a_planck[2], 3.0);
  // Luminance 1 for every fixed light.
  const double Y = cs().xyz(a_planck)[1];
  EXPECT_NEAR(Y, 1.0, 1e-4);
  // The sun: white at the zenith, redder and weaker when low, nothing below the horizon.
  LightSpectrum sun;
  sun.kind = LightSpectrum::sun;
  for (double v : white(sun)) EXPECT_NEAR(v, 1.0, 1e-5);
  sun.elevation_deg = 8;
  const Vec3d low = white(sun);
  EXPECT_GT(low[0] / low[2], 1.8);
  EXPECT_LT(cs().xyz(low)[1], 0.6);
  sun.elevation_deg = -2;
  for (double v : white(sun)) EXPECT_EQ(v, 0.0);
}

TEST(CieTables, MalformedFilesAreErrorsNamingTheFile) {
  EXPECT_FALSE(parse_colord_spectra("", "x.sp").ok());
  const auto bad = parse_colord_spectra("SPECTRAL_START_NM 380\nSPECTRAL_END_NM 780\nSPECTRAL_BANDS 3\nBEGIN_DATA\n1 2\nEND_DATA\n", "y.sp");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().subject, "y.sp");
  EXPECT_NE(bad.error().message.find("3"), std::string::npos);
  const auto nan = parse_colord_spectra("SPECTRAL_START_NM 380\nSPECTRAL_END_NM 780\nSPECTRAL_BANDS 2\nBEGIN_DATA\n1 nan\nEND_DATA\n", "z.sp");
  EXPECT_FALSE(nan.ok());
  const auto good = parse_colord_spectra("SPECTRAL_START_NM 380\nSPECTRAL_END_NM 780\nSPECTRAL_BANDS 3\nBEGIN_DATA\n1 2 3\nEND_DATA\n", "w.sp");
  ASSERT_TRUE(good.ok());
  EXPECT_DOUBLE_EQ((*good)[0].at(480), 1.5);
  EXPECT_DOUBLE_EQ((*good)[0].at(900), 0.0);
}

TEST(GlassSpectra, EachDistinctColourIsFittedOnce) {
  MapSource map = make_blank_map(8, 4, 3.0f);
  const float colours[3][3] = {{0.9f, 0.6f, 0.1f}, {0.08f, 0.15f, 0.7f}, {0.9f, 0.6f, 0.1f}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      const int k = x / 3; // columns 0-2, 3-5, 6-7
      for (int c = 0; c < 3; ++c) map.planes.at(ch_r + c, x, y) = colours[k][c];
      map.planes.at(ch_a, x, y) = x == 2 ? 0.0f : 1.0f; // a lead column
    }
  Planes out(8, 4, 3);
  const GlassSpectraStats s = fit_glass_spectra(cs(), map, out, 0, 2);
  EXPECT_EQ(s.distinct_colours, 2u);
  EXPECT_LT(s.worst_delta_e, 1e-3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(out.at(c, 0, 0), out.at(c, 7, 3)) << "same colour, same coefficients";
    EXPECT_NE(out.at(c, 0, 0), out.at(c, 4, 1));
    EXPECT_EQ(out.at(c, 2, 2), 0.0f) << "lead";
  }
}

} // namespace
} // namespace vitrail::spectral
