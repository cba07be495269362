// The light pool on the floor: where the window's light lands (known answers from the
// geometry), the penumbra of the sun's 0.53 degree disc, energy conservation, the point light.
#include "room/light_pool.hpp"
#include "room/room_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace vitrail {
namespace {

using test::kPi;
using test::make_beam;
using test::room_of;
using test::sun;
using test::sun_dir;

double sum3(const Vec3& c) { return c.x + c.y + c.z; }

// A 1 x 1 m window whose centre is 2 m above the floor (sill 1.5 m), in the default room
// 4 x 7.5 x 2.8 m, with a bright 0.2 x 0.2 m square in its middle.
struct SquareCase {
  RoomGeometry room = room_of(1, 1, 1.5, 4, 7.5, 2.8);
  LinearRGB beam = make_beam(400, 400, 1, 1, [](double x, double y) {
    return std::fabs(x) <= 0.1 && std::fabs(y) <= 0.1 ? 1.0 : 0.0;
  });
};

// The 50% crossings of a profile (first rising and last falling), by linear interpolation.
std::pair<double, double> half_max_span(const std::vector<double>& v, double peak) {
  const double t = 0.5 * peak;
  double lo = -1, hi = -1;
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (lo < 0 && v[k - 1] < t && v[k] >= t) lo = double(k - 1) + (t - v[k - 1]) / (v[k] - v[k - 1]);
    if (v[k - 1] >= t && v[k] < t) hi = double(k - 1) + (v[k - 1] - t) / (v[k - 1] - v[k]);
  }
  return {lo, hi};
}

TEST(LightPool, SunAt30DegreesLandsAPoint2mUp3464mIntoTheRoom) {
  SquareCase c;
  const int px = 1024;
  const LinearRGB floor = render_floor_pool(c.beam, c.room, sun(30), px, 2);
  const FloorFrame f = floor_frame(c.room, px);
  ASSERT_EQ(floor.width(), f.width);
  ASSERT_EQ(floor.height(), f.height);
  EXPECT_EQ(f.height, 1024);
  EXPECT_NEAR(f.px_x_m, f.px_z_m, 0.5 * f.px_z_m / f.width);
  const PoolStats s = floor_pool_stats(floor, c.room, window_power(c.beam, c.room, sun(30)));
  ASSERT_TRUE(s.lit);
  EXPECT_NEAR(s.centroid_z_m, 2.0 / std::tan(30 * kPi / 180), 2 * f.px_z_m); // 3.464 m
  EXPECT_NEAR(s.centroid_x_m, 0.0, 2 * f.px_x_m);

  // Stretched 1/tan(30) = 1.732x along z, not across.
  const int col = static_cast<int>((0 - f.x0_m) / f.px_x_m);
  std::vector<double> along(static_cast<std::size_t>(f.height));
  for (int j = 0; j < f.height; ++j) along[static_cast<std::size_t>(j)] = floor.at(1, col, j);
  const int row = static_cast<int>(s.centroid_z_m / f.px_z_m);
  std::vector<double> across(static_cast<std::size_t>(f.width));
  for (int i = 0; i < f.width; ++i) across[static_cast<std::size_t>(i)] = floor.at(1, i, row);
  const double peak = std::sin(30 * kPi / 180); // beam 1 * cos(angle to the floor normal)
  EXPECT_NEAR(*std::max_element(along.begin(), along.end()), peak, 0.01);
  const auto [z0, z1] = half_max_span(along, peak);
  const auto [x0, x1] = half_max_span(across, peak);
  EXPECT_NEAR((z1 - z0) * f.px_z_m, 0.2 * std::sqrt(3.0), 2 * f.px_z_m); // 0.3464 m
  EXPECT_NEAR((x1 - x0) * f.px_x_m, 0.2, 2 * f.px_x_m);
  EXPECT_NEAR((z1 - z0) * f.px_z_m / ((x1 - x0) * f.px_x_m), 1.732, 0.05);
}

TEST(LightPool, AzimuthOffTheNormalShiftsThePoolSideways) {
  SquareCase c;
  const PoolLight l = sun(30, 30); // the sun 30 degrees off the normal, towards +x outside
  const LinearRGB floor = render_floor_pool(c.beam, c.room, l, 1024, 2);
  const FloorFrame f = floor_frame(c.room, 1024);
  const PoolStats s = floor_pool_stats(floor, c.room, window_power(c.beam, c.room, l));
  ASSERT_TRUE(s.lit);
  const double reach = 2.0 / std::tan(30 * kPi / 180); // horizontal run from 2 m up
  EXPECT_NEAR(s.centroid_z_m, reach * std::cos(30 * kPi / 180), 2 * f.px_z_m); // 3.0 m
  EXPECT_NEAR(s.centroid_x_m, -reach * std::sin(30 * kPi / 180), 2 * f.px_x_m); // -1.732 m
  EXPECT_LT(s.max_x_m, -1.5);
  EXPECT_NEAR(s.floor_fraction, 1.0, 0.01);
}

// Fraction of a uniform disc's area beyond a chord at distance c (radius 1) is 0.1 at c.
double chord_for_fraction(double fraction) {
  double lo = 0, hi = 1;
  for (int k = 0; k < 60; ++k) {
    const double c = 0.5 * (lo + hi);
    const double f = (std::acos(c) - c * std::sqrt(1 - c * c)) / kPi;
    (f > fraction ? lo : hi) = c;
  }
  return 0.5 * (lo + hi);
}

TEST(LightPool, PenumbraOfTheSunsDiscGrowsWithDistance) {
  // Left half of a 1 x 2 m window lit, right half lead: the shadow edge lands on the floor
  // along x = 0; its 10-90% width across is 2 * 0.687 * d * tan(0.2665 deg).
  const RoomGeometry room = room_of(1, 2, 0.2, 4, 6, 3);
  const LinearRGB beam = make_beam(1000, 2000, 1, 2, [](double x, double) { return x < 0 ? 1.0 : 0.0; });
  const PoolLight l = sun(30);
  const DirectBeam direct(beam, room, l);
  ASSERT_TRUE(direct.lit());
  EXPECT_EQ(direct.directions().size(), 32u);
  const double c10 = chord_for_fraction(0.1); // 0.687
  const double tan_r = std::tan(0.2665 * kPi / 180);
  std::vector<double> widths;
  for (double z : {0.9, 1.8, 3.4}) {
    const double d = z / std::cos(30 * kPi / 180); // floor point to window, along the beam
    const double full = std::sin(30 * kPi / 180);
    double x90 = 0, x10 = 0;
    bool got90 = false, got10 = false;
    for (double x = -0.05; x <= 0.05; x += 2e-5) {
      const double e = direct.irradiance({x, room.floor_y(), z}, {0, 1, 0}).y / full;
      if (!got90 && e < 0.9) { x90 = x; got90 = true; }
      if (!got10 && e < 0.1) { x10 = x; got10 = true; }
    }
    ASSERT_TRUE(got90 && got10) << z;
    const double width = x10 - x90;
    const double expected = 2 * c10 * d * tan_r;
    EXPECT_NEAR(width, expected, 0.08 * expected + 0.0005) << "z = " << z << " d = " << d;
    widths.push_back(width);
    // The edge's middle sits where the geometry puts it.
    const double mid = direct.irradiance({0, room.floor_y(), z}, {0, 1, 0}).y / full;
    EXPECT_NEAR(mid, 0.5, 0.1);
  }
  EXPECT_GT(widths[1], 1.5 * widths[0]);
  EXPECT_NEAR(widths[2] / widths[1], 3.4 / 1.8, 0.35);
}

TEST(LightPool, LeadShadowsShowNearTheWindowAndBlurAwayFarFromIt) {
  // A 2 cm lead bar shows in the floor pool; a 4 mm lead line is sharp where the floor is
  // near the window and blurred to a faint trace 4 m away.
  const RoomGeometry room = room_of(1, 2, 0.2, 1, 4, 3);
  const LinearRGB bar = make_beam(500, 1000, 1, 2, [](double x, double) { return std::fabs(x - 0.2) < 0.01 ? 0.0 : 1.0; });
  const LinearRGB floor = render_floor_pool(bar, room, sun(30), 800, 2);
  const FloorFrame f = floor_frame(room, 800);
  const int row = static_cast<int>(2.0 / f.px_z_m);
  const int c_bar = static_cast<int>((0.2 - f.x0_m) / f.px_x_m);
  const int c_open = static_cast<int>((-0.2 - f.x0_m) / f.px_x_m);
  EXPECT_LT(floor.at(1, c_bar, row), 0.15 * floor.at(1, c_open, row));
  EXPECT_GT(floor.at(1, c_open, row), 0.45);

  const LinearRGB line = make_beam(2000, 4000, 1, 2, [](double x, double) { return std::fabs(x) < 0.002 ? 0.0 : 1.0; });
  const DirectBeam direct(line, room, sun(30));
  auto contrast = [&](double z) {
    const double open = direct.irradiance({0.1, room.floor_y(), z}, {0, 1, 0}).y;
    const double lead = direct.irradiance({0, room.floor_y(), z}, {0, 1, 0}).y;
    return lead / open;
  };
  EXPECT_LT(contrast(0.4), 0.2) << "d = 0.46 m: the sun's disc spans 4.3 mm";
  EXPECT_GT(contrast(3.6), 0.7) << "d = 4.2 m: the sun's disc spans 39 mm";
}

TEST(LightPool, FloorPowerEqualsWindowPowerWhenThePoolFits) {
  const RoomGeometry room = room_of(1, 1, 1, 4, 6, 2.6);
  // Coloured tiles with lead lines, like a window.
  LinearRGB beam(256, 256, 3, 0.0f);
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i) {
      const bool lead = i % 32 < 3 || j % 32 < 3;
      const int t = (i / 32) * 7 + (j / 32) * 3;
      beam.at(0, i, j) = lead ? 0.f : 0.2f + 0.1f * float(t % 7);
      beam.at(1, i, j) = lead ? 0.f : 0.1f + 0.1f * float(t % 5);
      beam.at(2, i, j) = lead ? 0.f : 0.1f + 0.15f * float(t % 4);
    }
  for (auto [e, a] : {std::pair{45.0, 20.0}, {30.0, -25.0}, {60.0, 0.0}}) {
    const PoolLight l = sun(e, a);
    const Vec3 pw = window_power(beam, room, l);
    const LinearRGB floor = render_floor_pool(beam, room, l, 768, 2);
    const PoolStats s = floor_pool_stats(floor, room, pw);
    for (double k : {0, 1, 2}) {
      const double w = k == 0 ? pw.x : k == 1 ? pw.y : pw.z;
      const double fl = k == 0 ? s.floor_power.x : k == 1 ? s.floor_power.y : s.floor_power.z;
      EXPECT_NEAR(fl / w, 1.0, 0.01) << "elevation " << e << " azimuth " << a << " channel " << k;
      EXPECT_LE(fl, w * 1.002);
    }
    EXPECT_NEAR(s.floor_fraction, 1.0, 0.01);
    EXPECT_GT(pw.x, 0);
    // Sanity of the window power itself: sum of beam * area * |L.z|.
    double sum = 0;
    for (int j = 0; j < 256; ++j)
      for (int i = 0; i < 256; ++i) sum += beam.at(1, i, j);
    EXPECT_NEAR(pw.y, sum / (256.0 * 256.0) * -l.dir.z, 1e-9);
  }
}

TEST(LightPool, FloorPowerFallsShortWhenThePoolSpillsOffTheFloor) {
  const LinearRGB beam = make_beam(200, 200, 1, 1, [](double, double) { return 1.0; });
  // Low sun: the pool runs past the far wall (5.7 .. 11.3 m in a 6 m room).
  {
    const RoomGeometry room = room_of(1, 1, 1, 4, 6, 2.6);
    const PoolLight l = sun(10);
    const Vec3 pw = window_power(beam, room, l);
    const PoolStats s = floor_pool_stats(render_floor_pool(beam, room, l, 512, 2), room, pw);
    EXPECT_LT(s.floor_power.y, 0.2 * pw.y);
    EXPECT_GT(s.floor_power.y, 0.0);
  }
  // Sun far off the normal in a narrow room: part lands on the side wall.
  {
    const RoomGeometry room = room_of(1, 1, 1, 1.2, 6, 2.6);
    const PoolLight l = sun(35, 25);
    const Vec3 pw = window_power(beam, room, l);
    const PoolStats s = floor_pool_stats(render_floor_pool(beam, room, l, 512, 2), room, pw);
    EXPECT_LT(s.floor_power.y, 0.9 * pw.y);
    EXPECT_GT(s.floor_power.y, 0.1 * pw.y);
    EXPECT_LT(s.floor_fraction, 0.9);
  }
}

TEST(LightPool, NoLightWhenTheSunIsBehindTheWall) {
  const RoomGeometry room = room_of(1, 1, 1, 4, 6, 2.6);
  const LinearRGB beam = make_beam(64, 64, 1, 1, [](double, double) { return 1.0; });
  for (Vec3 d : {Vec3{0, 0.5, 0.866}, Vec3{0, 1, 0}, Vec3{0.3, 0.2, 0.0}, Vec3{0, 0, 0}}) {
    PoolLight l;
    l.dir = d;
    EXPECT_FALSE(DirectBeam(beam, room, l).lit());
    const LinearRGB floor = render_floor_pool(beam, room, l, 128, 2);
    double total = 0;
    for (int c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < floor.pixels(); ++k) total += floor.plane(c)[k];
    EXPECT_EQ(total, 0.0);
    EXPECT_EQ(sum3(window_power(beam, room, l)), 0.0);
    EXPECT_FALSE(floor_pool_stats(floor, room, {0, 0, 0}).lit);
  }
  // Sun below the horizon but in front (z < 0): light goes up, the floor stays dark.
  const PoolLight under = sun(-10);
  const LinearRGB floor = render_floor_pool(beam, room, under, 128, 2);
  double total = 0;
  for (std::size_t k = 0; k < floor.pixels(); ++k) total += floor.plane(1)[k];
  EXPECT_EQ(total, 0.0);
}

TEST(LightPool, PointLightFallsOffWithTheInverseSquare) {
  const RoomGeometry room = room_of(1, 1, 1, 4, 6, 2.6);
  PoolLight l;
  l.is_point = true;
  l.pos = {0, 3, -1};
  // The caller's beam already holds 1/r^2 from the light to each window pixel.
  const double E0 = 5;
  const LinearRGB beam = make_beam(400, 400, 1, 1, [&](double x, double y) {
    const double dx = l.pos.x - x, dy = l.pos.y - y, dz = l.pos.z;
    return E0 / (dx * dx + dy * dy + dz * dz);
  });
  const DirectBeam direct(beam, room, l);
  ASSERT_TRUE(direct.lit());
  const double fy = room.floor_y();
  for (Vec3 q : {Vec3{0, fy, 0.5}, Vec3{0.3, fy, 0.6}, Vec3{-0.2, fy, 0.35}, Vec3{0.1, fy, 0.75}}) {
    const Vec3 d{l.pos.x - q.x, l.pos.y - q.y, l.pos.z - q.z};
    const double r2 = d.x * d.x + d.y * d.y + d.z * d.z;
    const double expected = E0 / r2 * (d.y / std::sqrt(r2)); // n = (0,1,0)
    EXPECT_NEAR(direct.irradiance(q, {0, 1, 0}).y, expected, 2e-3 * expected)
        << q.x << "," << q.z;
  }
  // A point outside the lit cone gets nothing.
  EXPECT_EQ(direct.irradiance({0, fy, 2.0}, {0, 1, 0}).y, 0.0);
  // Energy through the window lands on the floor (the pool spans z 0.29 .. 0.8 m).
  const Vec3 pw = window_power(beam, room, l);
  const PoolStats s = floor_pool_stats(render_floor_pool(beam, room, l, 1024, 2), room, pw);
  EXPECT_NEAR(s.floor_power.y / pw.y, 1.0, 0.01);
  EXPECT_GT(s.min_z_m, 0.2);
  EXPECT_LT(s.max_z_m, 0.9);
  // A point light inside the room does not shine through the window.
  l.pos = {0, 3, 1};
  EXPECT_FALSE(DirectBeam(beam, room, l).lit());
  EXPECT_EQ(sum3(window_power(beam, room, l)), 0.0);
}

TEST(LightPool, SampleWindowIsBilinearAndZeroOutside) {
  LinearRGB img(2, 1, 3, 0.0f);
  img.at(0, 0, 0) = 1;
  img.at(0, 1, 0) = 3;
  // Pixel centres at x = -0.25 and +0.25 of a 1 m wide window.
  EXPECT_DOUBLE_EQ(sample_window(img, 1, 1, -0.25, 0).x, 1);
  EXPECT_DOUBLE_EQ(sample_window(img, 1, 1, 0.0, 0).x, 2);
  EXPECT_DOUBLE_EQ(sample_window(img, 1, 1, 0.5, 0.5).x, 3); // clamped to the edge pixel
  EXPECT_DOUBLE_EQ(sample_window(img, 1, 1, -0.45, 0.1).x, 1);
  EXPECT_EQ(sample_window(img, 1, 1, 0.51, 0).x, 0);
  EXPECT_EQ(sample_window(img, 1, 1, 0, -0.51).x, 0);
  EXPECT_EQ(sample_window(LinearRGB(), 1, 1, 0, 0).x, 0);
}

TEST(LightPool, DeterministicAcrossThreadCounts) {
  SquareCase c;
  const LinearRGB a = render_floor_pool(c.beam, c.room, sun(40, 15), 300, 1);
  const LinearRGB b = render_floor_pool(c.beam, c.room, sun(40, 15), 300, 2);
  ASSERT_EQ(a.pixels(), b.pixels());
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_EQ(0, std::memcmp(a.plane(ch), b.plane(ch), a.pixels() * sizeof(float)));
}

} // namespace
} // namespace vitrail
