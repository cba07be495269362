// docs/command-line.md: the GL pass and the CPU back end agree within 1e-3 (relative, linear)
// on every pixel, over random maps (every channel, partial coverage, tilted normals), point
// and directional lights, perspective and distant eyes, thick and thin glass.
#include "gl/gl_test_support.hpp"
#include "relight/model_frame.hpp"
#include "support/test_support.hpp"

#include <vector>

namespace vitrail {
namespace {

struct ParityCase {
  const char* what;
  test::RefScene scene;
  float thickness_scale; // applied to the random map's 0.5-9 mm thickness
};

std::vector<ParityCase> parity_cases() {
  std::vector<ParityCase> cases;
  test::RefScene s;
  s.light = {0.2, 0.35, -1};
  s.eye = {0.1, -0.05, 0.9};
  cases.push_back({"directional light, perspective eye", s, 1.0f});

  s = {};
  s.point_light = true;
  s.light = {0.3, 0.8, -1.2};
  s.perspective = false;
  s.eye = {0.1, 0.2, 1};
  s.intensity = 2.5;
  s.light_color = {1.0, 0.8, 0.6};
  s.window_width = 0.7;
  cases.push_back({"point light, distant viewer", s, 1.0f});

  s = {};
  s.point_light = true;
  s.light = {-0.1, 0.05, -0.4}; // close: strong falloff and grazing incidence at the edges
  s.eye = {0, 0, 0.5};          // the eye sees the light through the window: highlights
  s.n = 200;
  s.eta = 2.0;
  cases.push_back({"near point light, perspective eye into the light, thick glass", s, 3.0f});

  s = {};
  s.light = {-0.4, 0.1, -0.7};
  s.perspective = false;
  s.eye = {0.4, -0.1, 0.7}; // looking straight into the sun: the highlight everywhere
  s.n = 5;
  s.eta = 1.2;
  s.ref_thickness = 1;
  cases.push_back({"directional light, distant viewer into the light, thin glass", s, 0.1f});

  s = {};
  s.light = {0.9, 0.1, -0.15}; // low sun: near-grazing incidence, F close to 1
  s.eye = {0.2, 0.3, 2};
  s.eta = 1.5;
  s.ref_thickness = 6;
  cases.push_back({"grazing directional light, far perspective eye", s, 1.0f});

  s = {};
  s.light = {-0.2, 0.3, 0.5}; // the sun behind the window: only the sky lights it
  s.eye = {0.1, 0.0, 0.7};
  s.sky = {0.4, 0.6, 1.0};
  cases.push_back({"sky only (--sky), sun behind the window", s, 1.0f});

  s.light = {0.2, 0.4, -1};
  s.perspective = false;
  s.eye = {0.3, -0.2, 1};
  cases.push_back({"sun and sky, distant viewer", s, 1.0f});
  return cases;
}

TEST(GlParity, RandomMapsAgreeWithTheCpuOnEveryPixel) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  auto cpu = make_cpu_backend(2);
  unsigned seed = 11;
  for (const ParityCase& pc : parity_cases())
    for (const auto& [w, h] : {std::pair{61, 47}, std::pair{32, 96}}) {
      MapSource map = test::random_map(w, h, seed++);
      for (std::size_t i = 0; i < map.planes.pixels(); ++i)
        map.planes.plane(ch_thickness)[i] *= pc.thickness_scale;
      const PreparedMap pm = test::prepare(map, pc.scene);
      const LinearRGB a = test::render_with(gl, pm, pc.scene);
      const LinearRGB b = test::render_with(*cpu, pm, pc.scene);
      EXPECT_GT(test::lit_fraction(b), 0.5) << pc.what << ": the scene must light the glass";
      EXPECT_TRUE(test::agree(a, b, 1e-3)) << pc.what << " on " << w << "x" << h;
    }
}

// --model physical: the same shared source (physical_model.glsl), per-pixel band loop on GL
// and band-by-band on the CPU, over the same random maps and scenes, under two lights.
TEST(GlParity, PhysicalModelAgreesWithTheCpuOnEveryPixel) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  auto cpu = make_cpu_backend(2);
  unsigned seed = 211;
  for (const ParityCase& pc : parity_cases())
    for (const char* spectrum : {"d65", "blackbody"}) {
      MapSource map = test::random_map(45, 38, seed++);
      for (std::size_t i = 0; i < map.planes.pixels(); ++i)
        map.planes.plane(ch_thickness)[i] *= pc.thickness_scale;
      Params p = test::scene_params(pc.scene);
      p.model.model = "physical";
      p.light.spectrum = spectrum;
      p.light.cct_kelvin = 2700;
      auto pm = prepare_physical_map(map, pc.scene.ref_thickness, pc.scene.window_width, 2);
      ASSERT_TRUE(pm.ok()) << pm.error().what();
      auto mf = make_model_frame(p, FrameGeometry{map.width(), map.height(), pm->window_width_m, pm->window_height_m});
      ASSERT_TRUE(mf.ok()) << mf.error().what();
      LinearRGB a, b;
      ASSERT_TRUE(gl.load(*pm).ok());
      ASSERT_TRUE(render_model(gl, *mf, a).ok());
      ASSERT_TRUE(cpu->load(*pm).ok());
      ASSERT_TRUE(render_model(*cpu, *mf, b).ok());
      EXPECT_GT(test::lit_fraction(b), 0.5) << pc.what << ": the scene must light the glass";
      EXPECT_TRUE(test::agree(a, b, 1e-3)) << pc.what << " under " << spectrum;
    }
}

TEST(GlParity, EglProviderAgreesWithTheCpu) {
  VT_GL_OR_SKIP(egl, test::make_test_gl(gl::GlOptions{}, true));
  EXPECT_EQ(egl.name(), "egl");
  auto cpu = make_cpu_backend(2);
  unsigned seed = 101;
  for (const ParityCase& pc : parity_cases()) {
    const MapSource map = test::random_map(40, 30, seed++);
    const PreparedMap pm = test::prepare(map, pc.scene);
    const LinearRGB a = test::render_with(egl, pm, pc.scene);
    const LinearRGB b = test::render_with(*cpu, pm, pc.scene);
    EXPECT_TRUE(test::agree(a, b, 1e-3)) << pc.what;
  }
}

} // namespace
} // namespace vitrail
