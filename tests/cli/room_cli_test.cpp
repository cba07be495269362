// --floor and --scene from the command line: the light pool and the room written with the
// lit window (and committed with it), their errors, batches and sequences.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace vitrail {
namespace {

using test::run_vitrail;
const std::string rose = test::data_path("rose_window.exr");

TEST(RoomCli, RelightWritesTheWindowItsPoolAndTheRoom) {
  test::TempDir dir;
  const auto r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--floor", dir.file("floor.exr"), "--scene",
                              dir.file("scene.png"), "--light-dir", "0,0.5,-0.866", "--backend", "cpu", "--json",
                              "--floor-px", "256", "--scene-width", "240", "--scene-height", "160"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"floor.exr", "scene.png", "w.png"}));
  // The sun 30 degrees up, straight in front: the whole pool lands on the floor, with the
  // power that came through the window.
  EXPECT_NE(r.out.find("\"lit\":true"), std::string::npos) << r.out;
  const auto floor = test::read_image(dir.file("floor.exr"));
  EXPECT_EQ(std::max(floor.width, floor.height), 256);
  EXPECT_NE(test::read_attribute(dir.file("floor.exr"), "vitrail:params").find("\"floor-px\":256"), std::string::npos);
  const auto scene = test::read_image(dir.file("scene.png"));
  EXPECT_EQ(scene.width, 240);
  EXPECT_EQ(scene.height, 160);
  EXPECT_NE(r.err.find("wrote the floor's light pool"), std::string::npos) << r.err;
}

TEST(RoomCli, ErrorsNameTheOptionOrFileAndWriteNothing) {
  test::TempDir dir;
  auto r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--floor", dir.file("missing/floor.png")});
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("missing/floor.png"), std::string::npos) << r.err;
  r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--scene", dir.file("s.png"), "--scene-eye", "0,0,40"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--scene-eye"), std::string::npos) << r.err;
  r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--floor", dir.file("f.png"), "--room", "0.5,6,3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--room"), std::string::npos) << r.err;
  r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--floor", "-"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--floor"), std::string::npos) << r.err;
  r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--floor-albedo", "0.5,0.5,1.5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--floor-albedo"), std::string::npos) << r.err;
  // Several inputs: each side output must be told apart like -o.
  r = run_vitrail({"relight", rose, rose, "-o", dir.file("{index}.png"), "--floor", dir.file("floor.png")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--floor"), std::string::npos) << r.err;
  EXPECT_TRUE(dir.entries().empty());
}

// Without --scene-eye the scene is seen from --eye, the viewer the window is lit for.
TEST(RoomCli, TheSceneIsSeenFromTheEye) {
  test::TempDir dir;
  const auto r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--scene", dir.file("s.png"), "--eye",
                              "0.5,-0.2,3", "--backend", "cpu", "--json", "--scene-width", "64", "--scene-height",
                              "48"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"eye\":[0.5,-0.2,3]"), std::string::npos) << r.out;
  const auto bad = run_vitrail({"relight", rose, "-o", dir.file("w2.png"), "--scene", dir.file("s2.png"), "--eye",
                                "0,0,50"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--eye"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::file_exists(dir.file("w2.png")));
}

TEST(RoomCli, BatchesExpandTheSideOutputs) {
  test::TempDir dir;
  const auto r = run_vitrail({"relight", rose, rose, "-o", dir.file("w{index}.png"), "--floor", dir.file("f{index}.png"),
                              "--floor-px", "64", "--backend", "cpu", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"f0.png", "f1.png", "w0.png", "w1.png"}));
}

// In a sequence the pool moves with the sun: later in a summer afternoon, for a window facing
// south-west, the sun is lower, so the pool lies further into the room.
TEST(RoomCli, SequencePoolsFollowTheSun) {
  test::TempDir dir;
  const auto r = run_vitrail({"sequence", rose, "-o", dir.file("w_%02d.png"), "--floor", dir.file("f_%02d.exr"),
                              "--lat", "48.85", "--lon", "2.35", "--date", "2026-06-21", "--from", "15:00", "--to",
                              "18:00", "--every", "3h", "--utc-offset", "+02:00", "--facing", "230", "--floor-px",
                              "200", "--room", "8,20,5", "--backend", "cpu", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto depth = [&](const std::string& path) {
    const auto img = test::read_image(path);
    double sum = 0, weighted = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const double v = img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2);
        sum += v, weighted += v * y;
      }
    EXPECT_GT(sum, 0) << path;
    return weighted / sum;
  };
  EXPECT_GT(depth(dir.file("f_01.exr")), 1.3 * depth(dir.file("f_00.exr")));
  const auto bad = run_vitrail({"sequence", rose, "-o", dir.file("x_%02d.png"), "--floor", dir.file("f.png"), "--lat",
                                "48.85", "--lon", "2.35", "--date", "2026-06-21"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--floor"), std::string::npos) << bad.err;
}

} // namespace
} // namespace vitrail
