// --floor and --scene from the command line: the light pool and the room written with the
// lit window (and committed with it), their errors, batches and sequences.
#include "mapsource/map_source.hpp"
#include "support/json_reader.hpp"
#include "support/reference_model.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vitrail {
namespace {

using test::run_vitrail;
using test::rose;

TEST(RoomCli, RelightWritesTheWindowItsPoolAndTheRoom) {
  test::TempDir dir;
  const auto r = run_vitrail({"relight", rose, "-o", dir.file("w.png"), "--floor", dir.file("floor.exr"), "--scene",
                              dir.file("scene.png"), "--light-dir", "0,0.5,-0.866", "--backend", "cpu", "--json",
                              "--floor-px", "256", "--scene-width", "240", "--scene-height", "160"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"floor.exr", "scene.png", "w.png"}));
  // The sun 30 degrees up, straight in front: the whole pool lands on the floor, with the
  // power that came through the window.  That power is computed here from the map with the
  // reference formulas (the beam E A C_g (1 - F) T on each pixel of the window, times the
  // window's irradiance cosine and the pixel's area); the floor image, integrated over the
  // 4 x 6 m floor, holds it; and the report says the same.
  std::string why;
  const auto json = test::parse_json_lines(r.out, &why);
  ASSERT_TRUE(json && json->size() == 1) << why;
  const test::JsonValue& j = (*json)[0];
  EXPECT_EQ(j.at("room.pool.lit") ? j.at("room.pool.lit")->boolean : false, true) << r.out;
  auto map = read_map_source(rose, MapReadOptions{});
  ASSERT_TRUE(map.ok());
  test::RefScene sun;
  sun.light = {0, 0.5, -0.866};
  const double cz = 0.866 / std::sqrt(0.25 + 0.866 * 0.866), pixel_m2 = 1.0 / (map->width() * map->height());
  double through[3] = {0, 0, 0};
  for (int y = 0; y < map->height(); ++y)
    for (int x = 0; x < map->width(); ++x) {
      const auto b = test::reference_beam(*map, x, y, sun);
      for (int c = 0; c < 3; ++c) through[c] += b[c] * cz * pixel_m2;
    }
  const auto floor = test::read_image(dir.file("floor.exr"));
  EXPECT_EQ(std::max(floor.width, floor.height), 256);
  ASSERT_EQ(floor.channels, 3);
  const double floor_px_m2 = (4.0 / floor.width) * (6.0 / floor.height); // --room's default 4 x 6 m
  const std::vector<double> reported_window = j.nums("room.pool.power_through_window"),
                            reported_floor = j.nums("room.pool.power_on_floor");
  ASSERT_EQ(reported_window.size(), 3u) << r.out;
  ASSERT_EQ(reported_floor.size(), 3u) << r.out;
  for (int c = 0; c < 3; ++c) {
    double on_floor = 0;
    for (int y = 0; y < floor.height; ++y)
      for (int x = 0; x < floor.width; ++x) on_floor += floor.at(x, y, c) * floor_px_m2;
    EXPECT_GT(through[c], 0.02) << c;
    EXPECT_NEAR(reported_window[c], through[c], 0.005 * through[c]) << "channel " << c;
    EXPECT_NEAR(on_floor, through[c], 0.01 * through[c]) << "channel " << c << ": the floor gets what came through";
    EXPECT_NEAR(reported_floor[c], on_floor, 0.002 * on_floor) << "channel " << c;
  }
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
                                "48.85", "--lon", "2.35", "--date", "2026-06-21", "--utc-offset", "+02:00"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--floor"), std::string::npos) << bad.err;
}

} // namespace
} // namespace vitrail
