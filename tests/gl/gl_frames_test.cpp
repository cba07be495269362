// Many frames over one map: the map is uploaded once, each frame is a draw and a readback,
// and nothing accumulates from frame to frame (memory flat over 200 frames).
#include "gl/gl_test_support.hpp"
#include "support/test_support.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>

namespace vitrail {
namespace {

long resident_bytes() {
  std::ifstream f("/proc/self/statm");
  long size = 0, resident = 0;
  f >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

test::RefScene scene_at(int frame) {
  test::RefScene s;
  const double t = 0.05 * frame;
  s.light = {std::sin(t), 0.4 * std::cos(t), -1};
  s.eye = {0.2 * std::cos(t), 0.1, 1.2};
  return s;
}

TEST(GlFrames, OneUploadManyFramesEachEqualToTheCpu) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  auto cpu = make_cpu_backend(2);
  const MapSource map = test::random_map(40, 24, 31);
  const PreparedMap pm = test::prepare(map, scene_at(0));
  ASSERT_TRUE(gl.load(pm).ok());
  ASSERT_TRUE(cpu->load(pm).ok());
  ASSERT_EQ(gl.tile_count(), 1);
  for (int frame = 0; frame < 6; ++frame) {
    const LinearRGB a = test::render_frame(gl, pm, scene_at(frame * 10));
    const LinearRGB b = test::render_frame(*cpu, pm, scene_at(frame * 10));
    EXPECT_TRUE(test::agree(a, b, 1e-3)) << "frame " << frame;
  }
  EXPECT_EQ(gl.uploads(), 1) << "frames must not upload the map again";
}

TEST(GlFrames, MemoryIsFlatOver200Frames) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  const MapSource map = test::random_map(64, 64, 32);
  const PreparedMap pm = test::prepare(map, scene_at(0));
  ASSERT_TRUE(gl.load(pm).ok());
  LinearRGB out;
  // Warm-up: the first frames JIT-compile the shader and size Mesa's internal pools.
  for (int f = 0; f < 20; ++f) ASSERT_TRUE(gl.render(test::frame_for(pm, scene_at(f)), out).ok());
  const long before = resident_bytes();
  for (int f = 0; f < 200; ++f) {
    const Status s = gl.render(test::frame_for(pm, scene_at(f)), out);
    ASSERT_TRUE(s.ok()) << "frame " << f << ": " << s.error().what();
  }
  const long grown = resident_bytes() - before;
  RecordProperty("rss_growth_bytes_200_frames", std::to_string(grown));
  // One leaked 64x64 RGBA32F readback or texture per frame would be 64 KiB x 200 = 12.5 MiB.
  EXPECT_LT(grown, 1L << 20) << "resident memory grew by " << grown << " bytes over 200 frames";
  EXPECT_GT(test::lit_fraction(out), 0.5);
}

TEST(GlFrames, MemoryIsFlatOverRepeatedLoads) {
  VT_GL_OR_SKIP(gl, test::make_test_gl());
  const MapSource map = test::random_map(64, 64, 33);
  const PreparedMap pm = test::prepare(map, scene_at(0));
  LinearRGB out;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(gl.load(pm).ok());
    ASSERT_TRUE(gl.render(test::frame_for(pm, scene_at(i)), out).ok());
  }
  const long before = resident_bytes();
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(gl.load(pm).ok()) << "load " << i;
    ASSERT_TRUE(gl.render(test::frame_for(pm, scene_at(i)), out).ok()) << "load " << i;
  }
  const long grown = resident_bytes() - before;
  RecordProperty("rss_growth_bytes_50_loads", std::to_string(grown));
  // A leaked set of textures per load would be 64x64x(36+16) bytes x 50 = 10 MiB.
  EXPECT_LT(grown, 1L << 20) << "resident memory grew by " << grown << " bytes over 50 loads";
  EXPECT_EQ(gl.uploads(), 55);
}

} // namespace
} // namespace vitrail
