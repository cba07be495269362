// Robustness (issue 4, item 8): compile and link errors carry the driver's log, GL errors name
// the step and the code, and a failing GL pass under `auto` still gives the right image.
#include "backend/gl/fallback_backend.hpp"
#include "backend/gl/gl_shader_sources.hpp"
#include "gl/gl_test_support.hpp"
#include "support/test_support.hpp"

#include <string>
#include <vector>

namespace vitrail {
namespace {

Result<std::unique_ptr<gl::GlBackend>> build_with(const char* fragment) {
  auto context = gl::make_osmesa_context();
  if (!context) return context.error();
  return gl::make_gl_backend_with_shader(std::move(*context), gl::GlOptions{}, 1, fragment);
}

bool has_context() { return gl::make_osmesa_context().ok(); }

TEST(GlErrors, ShaderCompileErrorCarriesTheDriversLog) {
  if (!has_context()) VT_SKIP_WITHOUT_GL(false, "no OpenGL context");
  const std::string broken = std::string(gl::paper_fragment_shader_source()) +
                             "\nvoid broken() { undeclared_name = 1.0; }\n";
  auto b = build_with(broken.c_str());
  ASSERT_FALSE(b.ok());
  const std::string m = b.error().what();
  EXPECT_NE(m.find("GL fragment shader"), std::string::npos) << m;
  EXPECT_NE(m.find("does not compile"), std::string::npos) << m;
  EXPECT_NE(m.find("undeclared_name"), std::string::npos) << "the driver's log: " << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << "one line";
}

TEST(GlErrors, LinkErrorCarriesTheDriversLog) {
  if (!has_context()) VT_SKIP_WITHOUT_GL(false, "no OpenGL context");
  // Compiles, but the vertex stage writes nothing that this fragment stage has no main for.
  auto b = build_with("#version 450 core\nout vec4 c;\nvoid not_main() { c = vec4(1.0); }\n");
  ASSERT_FALSE(b.ok());
  const std::string m = b.error().what();
  EXPECT_NE(m.find("does not link"), std::string::npos) << m;
  EXPECT_NE(m.find("main"), std::string::npos) << "the driver's log: " << m;
}

TEST(GlErrors, TheShadersAreTheModelFilesVerbatim) {
  // One source of the formulas: each fragment shader embeds the lib/model/*.glsl files as they
  // are on disk, so an edit there changes the GL pass as it changes the CPU kernel; and each
  // model's shader holds only what that model needs.
  auto source = [](const char* path) { return test::read_file(std::string(VITRAIL_SOURCE_DIR) + "/" + path); };
  const std::string paper_model = source("lib/model/paper_model.glsl"),
                    physical_model = source("lib/model/physical_model.glsl"),
                    inputs = source("lib/backend/gl/shaders/relight_inputs.glsl");
  ASSERT_FALSE(paper_model.empty() || physical_model.empty() || inputs.empty());
  const std::string paper = gl::paper_fragment_shader_source(), physical = gl::physical_fragment_shader_source();
  for (const std::string* shader : {&paper, &physical}) {
    EXPECT_EQ(shader->rfind("#version 450 core\n#define VT_FN\n", 0), 0u);
    EXPECT_NE(shader->find(paper_model), std::string::npos);
    EXPECT_NE(shader->find(inputs), std::string::npos);
  }
  EXPECT_NE(paper.find(source("lib/backend/gl/shaders/paper_main.frag.glsl")), std::string::npos);
  EXPECT_NE(physical.find(source("lib/backend/gl/shaders/physical_main.frag.glsl")), std::string::npos);
  EXPECT_NE(physical.find(physical_model), std::string::npos);
  EXPECT_EQ(paper.find("physical_pixel("), std::string::npos) << "the paper shader compiles no physical model";
}

// A map wider than the texture limit with tiles forced to its full width: GL itself refuses
// the texture, which is the kind of failure `auto` must survive.
struct OversizeTile {
  MapSource map;
  gl::GlOptions options;
};
OversizeTile oversize_tile(int max_texture_size) {
  OversizeTile o{test::random_map(max_texture_size + 2, 1, 41), {}};
  o.options.forced_tile_edge = max_texture_size + 2;
  return o;
}

TEST(GlErrors, AGlErrorNamesTheStepAndTheCode) {
  VT_GL_OR_SKIP(probe, test::make_test_gl());
  const OversizeTile o = oversize_tile(probe.driver().max_texture_size);
  VT_GL_OR_SKIP(gl, test::make_test_gl(o.options));
  test::RefScene s;
  const PreparedMap pm = test::prepare(o.map, s);
  const Status st = gl.load(pm);
  ASSERT_FALSE(st.ok());
  const std::string m = st.error().what();
  EXPECT_NE(m.find("GL_INVALID_VALUE"), std::string::npos) << m;
  EXPECT_NE(m.find("float textures"), std::string::npos) << m;
  LinearRGB out;
  EXPECT_FALSE(gl.render(test::frame_for(pm, s), out).ok()) << "no frame from a failed load";
}

TEST(GlFallback, AFailingGlLoadFallsBackToTheCpuWithAWarning) {
  VT_GL_OR_SKIP(probe, test::make_test_gl());
  const OversizeTile o = oversize_tile(probe.driver().max_texture_size);
  auto made = test::make_test_gl(o.options);
  ASSERT_TRUE(made.backend) << made.reason;
  std::vector<std::string> warnings;
  auto b = make_fallback_backend(std::move(made.backend), make_cpu_backend(2),
                                 [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_EQ(b->name(), "gl");
  test::RefScene s;
  const PreparedMap pm = test::prepare(o.map, s);
  const LinearRGB got = test::render_with(*b, pm, s);
  EXPECT_EQ(b->name(), "cpu") << "the back end that produced the pixels";
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("GL_INVALID_VALUE"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("falling back to the cpu"), std::string::npos) << warnings[0];
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(test::identical(got, test::render_with(*cpu, pm, s)));
}

// A primary that loads, then fails on its second frame: what a lost context looks like.
class FailsOnSecondFrame final : public Backend {
public:
  std::string name() const override { return "gl"; }
  std::string description() const override { return "a GL pass that fails"; }
  Status load(const PreparedMap& map) override { return cpu_->load(map); }
  Status render(const FrameConstants& f, LinearRGB& out) override {
    if (++frames_ == 2) {
      out = LinearRGB(out.width(), out.height(), 3, -1.0f); // garbage left behind
      return Error::runtime("OpenGL", "rendering a frame raised GL_CONTEXT_LOST");
    }
    return cpu_->render(f, out);
  }

private:
  std::unique_ptr<Backend> cpu_ = make_cpu_backend(1);
  int frames_ = 0;
};

TEST(GlFallback, AFailingFrameIsRenderedAgainOnTheCpu) {
  std::vector<std::string> warnings;
  auto b = make_fallback_backend(std::make_unique<FailsOnSecondFrame>(), make_cpu_backend(2),
                                 [&](const std::string& w) { warnings.push_back(w); });
  const MapSource map = test::random_map(20, 10, 42);
  test::RefScene s;
  const PreparedMap pm = test::prepare(map, s);
  auto cpu = make_cpu_backend(2);
  ASSERT_TRUE(cpu->load(pm).ok());
  ASSERT_TRUE(b->load(pm).ok());
  for (int frame = 0; frame < 3; ++frame) {
    s.light = {0.1 * frame, 0.2, -1};
    const LinearRGB got = test::render_frame(*b, pm, s);
    EXPECT_TRUE(test::identical(got, test::render_frame(*cpu, pm, s))) << "frame " << frame;
    EXPECT_EQ(b->name(), frame == 0 ? "gl" : "cpu") << "frame " << frame;
  }
  ASSERT_EQ(warnings.size(), 1u) << "one warning, at the failure";
  EXPECT_NE(warnings[0].find("GL_CONTEXT_LOST"), std::string::npos) << warnings[0];
}

} // namespace
} // namespace vitrail
