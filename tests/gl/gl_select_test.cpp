// select_backend(), the one place the back end is chosen (docs/command-line.md).
#include "gl/gl_test_support.hpp"
#include "support/test_support.hpp"

namespace vitrail {
namespace {

TEST(GlSelect, ExplicitGlRunsTheGlPass) {
  if (!gl::make_osmesa_context().ok()) VT_SKIP_WITHOUT_GL(false, "no OpenGL context");
  auto c = select_backend("gl", 2);
  ASSERT_TRUE(c.ok()) << c.error().what();
  EXPECT_EQ(c->backend->name(), "gl");
  EXPECT_EQ(c->note, "");
  EXPECT_NE(c->backend->description().find("OSMesa"), std::string::npos)
      << c->backend->description();
  // And it renders what the CPU renders.
  const MapSource map = test::random_map(30, 20, 51);
  test::RefScene s;
  const PreparedMap pm = test::prepare(map, s);
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(test::agree(test::render_with(*c->backend, pm, s),
                          test::render_with(*cpu, pm, s), 1e-3));
}

// docs/command-line.md: auto runs GL on a GPU and the CPU everywhere else (a software
// rasteriser is slower than the CPU kernel), and says which and why, once per process.
TEST(GlSelect, AutoTakesTheCpuWithoutAGpuAndGlOnOneAndSaysWhyOnce) {
  std::vector<std::string> notes;
  Log log;
  log.info = [&](const std::string& m) { notes.push_back(m); };
  auto c = select_backend("auto", 2, log);
  ASSERT_TRUE(c.ok()) << c.error().what();
  const std::string gpu = gl::egl_hardware_device();
  if (gpu.empty()) {
    EXPECT_EQ(c->backend->name(), "cpu");
    EXPECT_NE(c->note.find("no GPU"), std::string::npos) << c->note;
  } else {
    EXPECT_EQ(c->backend->name(), "egl") << c->note;
    EXPECT_NE(c->note.find(gpu), std::string::npos) << c->note;
  }
  EXPECT_EQ(c->note.rfind("backend auto: ", 0), 0u) << c->note;
  auto again = select_backend("auto", 2, log);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->note, c->note) << "each output records it";
  EXPECT_EQ(notes, std::vector<std::string>{c->note}) << "said once per process";
  // Whatever it took renders what the CPU renders.
  const MapSource map = test::random_map(30, 20, 52);
  test::RefScene s;
  const PreparedMap pm = test::prepare(map, s);
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(test::agree(test::render_with(*c->backend, pm, s), test::render_with(*cpu, pm, s), 1e-3));
}

TEST(GlSelect, CpuAndUnknownChoices) {
  auto c = select_backend("cpu", 2);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->backend->name(), "cpu");
  EXPECT_EQ(c->note, "");
  auto bad = select_backend("vulkan", 2);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::usage);
  EXPECT_EQ(bad.error().subject, "--backend");
}

TEST(GlSelect, ExplicitEglRunsTheGlPassOrSaysWhyNot) {
  auto c = select_backend("egl", 2);
  if (!c.ok()) {
    // Not a skip of the check: the refusal must name the option and give the reason.
    EXPECT_EQ(c.error().subject, "--backend egl");
    EXPECT_NE(c.error().message.find("cannot run the OpenGL pass"), std::string::npos);
    VT_SKIP_WITHOUT_GL(true, "no EGL context here: " << c.error().what());
  }
  EXPECT_EQ(c->backend->name(), "egl");
}

} // namespace
} // namespace vitrail
