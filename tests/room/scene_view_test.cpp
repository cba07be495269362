// The scene view: the camera's defaults and errors, the window seen through its rectangle,
// the pool on the floor, determinism, and the ambient estimate's energy balance.
#include "params/param_table.hpp"
#include "room/scene_view.hpp"
#include "room/room_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace vitrail {
namespace {

using test::kPi;
using test::make_beam;
using test::project_to_pixel;
using test::room_of;
using test::sun;
using test::sun_dir;

Vec3 pixel(const LinearRGB& img, int x, int y) {
  return {img.at(0, x, y), img.at(1, x, y), img.at(2, x, y)};
}
Vec3 pixel_at(const LinearRGB& img, const SceneCamera& cam, const Vec3& p) {
  double px = -1, py = -1;
  EXPECT_TRUE(project_to_pixel(cam, p, &px, &py));
  const int x = static_cast<int>(px), y = static_cast<int>(py);
  EXPECT_TRUE(x >= 0 && x < img.width() && y >= 0 && y < img.height()) << px << "," << py;
  return pixel(img, std::clamp(x, 0, img.width() - 1), std::clamp(y, 0, img.height() - 1));
}

TEST(SceneCamera, DefaultsFrameTheWindowAndTheFloor) {
  RoomParams p = default_params().room; // the table's defaults: 1200 x 800, 90 degrees
  p.scene_fov_deg = 75;                  // a narrower lens frames the window too
  const RoomGeometry room = *resolve_room(p, 1.0, 1.0);
  const auto c = resolve_scene_camera(p, room);
  ASSERT_TRUE(c.ok()) << c.error().what();
  EXPECT_NEAR(c->eye.y - room.floor_y(), 1.6, 1e-12);
  EXPECT_NEAR(c->eye.z, 0.8 * room.depth_m, 1e-12);
  EXPECT_GT(c->eye.x, 0.0);
  EXPECT_TRUE(room.contains(c->eye));
  EXPECT_EQ(c->width, 1200);
  EXPECT_EQ(c->height, 800);
  EXPECT_DOUBLE_EQ(c->fov_deg, 75);
  // The whole window and the floor in front of it are in the picture.
  for (Vec3 q : {Vec3{-0.5, 0.5, 0}, Vec3{0.5, 0.5, 0}, Vec3{-0.5, -0.5, 0}, Vec3{0.5, -0.5, 0},
                 Vec3{0, room.floor_y(), 0.5}, Vec3{0, room.floor_y(), 2.0},
                 Vec3{0, room.floor_y(), 2.8}}) {
    double px, py;
    ASSERT_TRUE(project_to_pixel(*c, q, &px, &py));
    EXPECT_TRUE(px > 0 && px < 1200 && py > 0 && py < 800) << q.y << "," << q.z << ": " << px << "," << py;
  }
  // The camera looks at the window's centre line: the target is on the window wall (or on
  // the floor in front of it), the window's top edge near the picture's top.
  EXPECT_NEAR(c->target.x * c->eye.z, c->eye.x * c->target.z, 1e-9);
  EXPECT_TRUE(std::fabs(c->target.z) < 1e-9 || std::fabs(c->target.y - room.floor_y()) < 1e-9);
  double tx, ty;
  ASSERT_TRUE(project_to_pixel(*c, {0, 0.5, 0}, &tx, &ty));
  EXPECT_GT(ty, 20);
  EXPECT_LT(ty, 120);
  // A wider lens looks further down: the floor to 3.4 m in, a pool of a 30 degree sun.
  RoomParams wide = default_params().room;
  EXPECT_DOUBLE_EQ(wide.scene_fov_deg, 90);
  const auto cw = resolve_scene_camera(wide, room);
  ASSERT_TRUE(cw.ok());
  ASSERT_TRUE(project_to_pixel(*cw, {0, room.floor_y(), 3.4}, &tx, &ty));
  EXPECT_LT(ty, 800);
  ASSERT_TRUE(project_to_pixel(*cw, {0, 0.5, 0}, &tx, &ty));
  EXPECT_GT(ty, 0);

  // A tall window in its (deeper) default room is framed too.
  const RoomGeometry tall = *resolve_room(p, 1.0, 3.0);
  const auto t = resolve_scene_camera(p, tall);
  ASSERT_TRUE(t.ok());
  double px, py;
  ASSERT_TRUE(project_to_pixel(*t, {0, 1.5, 0}, &px, &py));
  EXPECT_GT(py, 0);
  ASSERT_TRUE(project_to_pixel(*t, {0, tall.floor_y(), 1.0}, &px, &py));
  EXPECT_LT(py, 800);
}

TEST(SceneCamera, GivenEyeAndTargetAndTheirErrors) {
  RoomParams p;
  const RoomGeometry room = *resolve_room(p, 1.0, 1.0);
  p.scene_eye = Vec3{0, 0, 3};
  p.scene_target = Vec3{0, -1, 0};
  auto c = resolve_scene_camera(p, room);
  ASSERT_TRUE(c.ok());
  EXPECT_DOUBLE_EQ(c->eye.z, 3);
  EXPECT_DOUBLE_EQ(c->target.y, -1);

  p.scene_eye = Vec3{0, 0, 7}; // behind the far wall
  c = resolve_scene_camera(p, room);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind, ErrorKind::usage);
  EXPECT_EQ(c.error().subject, "--scene-eye");
  p.scene_eye = Vec3{2.5, 0, 3}; // through the side wall
  EXPECT_EQ(resolve_scene_camera(p, room).error().subject, "--scene-eye");
  p.scene_eye = Vec3{0, 1.5, 3}; // above the ceiling
  EXPECT_EQ(resolve_scene_camera(p, room).error().subject, "--scene-eye");

  p.scene_eye = Vec3{0, 0, 3};
  p.scene_target = Vec3{0, 0, 3};
  c = resolve_scene_camera(p, room);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind, ErrorKind::usage);
  EXPECT_EQ(c.error().subject, "--scene-target");

  // Straight down is allowed: the picture's up is then towards the window wall.
  p.scene_target = Vec3{0, -1.5, 3};
  c = resolve_scene_camera(p, room);
  ASSERT_TRUE(c.ok());
  double px, py;
  ASSERT_TRUE(project_to_pixel(*c, {0, -1.5, 2.5}, &px, &py));
  EXPECT_LT(py, 400); // nearer the window: upper half
}

TEST(SceneView, ARayThroughTheWindowSeesTheWindowRadiance) {
  const RoomGeometry room = room_of(1, 1, 1, 4, 6, 2.6);
  // Left half red, right half blue, as seen from the room.
  const LinearRGB win = make_beam(64, 64, 1, 1, [](double, double) { return 1.0; });
  LinearRGB radiance(64, 64, 3, 0.0f);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      radiance.at(0, i, j) = i < 32 ? 0.8f : 0.0f;
      radiance.at(2, i, j) = i < 32 ? 0.0f : 0.6f;
      radiance.at(1, i, j) = 0.25f;
    }
  SceneCamera cam;
  cam.eye = {0, 0, 2};
  cam.target = {0, 0, 0};
  cam.fov_deg = 40;
  cam.width = 64;
  cam.height = 48;
  const LinearRGB img = render_scene(radiance, win, room, sun(30), cam, SceneMaterials{}, 2);
  const Vec3 left = pixel_at(img, cam, {-0.25, 0.1, 0});
  const Vec3 right = pixel_at(img, cam, {0.25, -0.1, 0});
  EXPECT_FLOAT_EQ(static_cast<float>(left.x), 0.8f);
  EXPECT_FLOAT_EQ(static_cast<float>(left.z), 0.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(right.x), 0.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(right.z), 0.6f);
  EXPECT_FLOAT_EQ(static_cast<float>(right.y), 0.25f);
  // The ray helpers agree with each other.
  double px, py;
  const Vec3 d = camera_ray(cam, 10.5, 7.5);
  ASSERT_TRUE(project_to_pixel(cam, {cam.eye.x + d.x, cam.eye.y + d.y, cam.eye.z + d.z}, &px, &py));
  EXPECT_NEAR(px, 10.5, 1e-9);
  EXPECT_NEAR(py, 7.5, 1e-9);
  // Outside the window (and its frame): the wall, much darker than the window.
  const Vec3 wall = pixel_at(img, cam, {0.62, 0, 0});
  EXPECT_LT(wall.y, 0.05);
}

TEST(SceneView, TheFloorUnderThePoolIsBrighterAndShowsTheBeam) {
  RoomParams p;
  const RoomGeometry room = *resolve_room(p, 1.0, 1.0); // 4 x 6 x 2.6
  const SceneCamera cam = [&] {
    auto c = *resolve_scene_camera(p, room);
    c.width = 300;
    c.height = 200;
    return c;
  }();
  const LinearRGB beam = make_beam(128, 128, 1, 1, [](double, double) { return 1.0; }, {0.9, 0.5, 0.2});
  const LinearRGB win = make_beam(128, 128, 1, 1, [](double, double) { return 2.0; });
  SceneMaterials m;
  AmbientEstimate amb;
  const PoolLight l = sun(30);
  const LinearRGB img = render_scene(win, beam, room, l, cam, m, 2, &amb);
  // Sun 30 degrees: the window (1 .. 2 m up) lights z in [1.73, 3.46] on the floor.
  const double fy = room.floor_y();
  const Vec3 in_pool = pixel_at(img, cam, {0, fy, 2.6});
  const Vec3 beside = pixel_at(img, cam, {1.4, fy, 2.6});
  const Vec3 nearer = pixel_at(img, cam, {0, fy, 1.0});
  EXPECT_GT(in_pool.x, 20 * beside.x);
  EXPECT_GT(in_pool.x, 20 * nearer.x);
  EXPECT_GT(in_pool.x, in_pool.z) << "the pool has the beam's colour";
  const double E = std::sin(30 * kPi / 180) * 0.9;
  // The model's unit: a white diffuser facing the light shows E, so the floor shows a * E.
  EXPECT_NEAR(in_pool.x, m.floor_albedo.x * (E + amb.irradiance.x), 0.02 * in_pool.x);
  EXPECT_NEAR(beside.x, m.floor_albedo.x * amb.irradiance.x, 1e-6);
  // The window itself is what the caller rendered.
  const Vec3 w = pixel_at(img, cam, {0.1, 0.1, 0});
  EXPECT_FLOAT_EQ(static_cast<float>(w.y), 2.0f);
  // Nothing odd anywhere.
  for (int c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < img.pixels(); ++k) {
      ASSERT_TRUE(std::isfinite(img.plane(c)[k]));
      ASSERT_GE(img.plane(c)[k], 0.0f);
    }
}

TEST(SceneView, LightOnASideWallShowsThere) {
  const RoomGeometry room = room_of(1, 1, 1, 1.6, 6, 2.6);
  const LinearRGB beam = make_beam(64, 64, 1, 1, [](double, double) { return 1.0; });
  const PoolLight l = sun(20, 60); // light travels towards -x: the left wall
  const RoomFlux f = direct_flux(beam, room, l);
  EXPECT_GT(f.on_face[face_left_wall].y, 0.3 * f.window.y);
  EXPECT_EQ(f.on_face[face_right_wall].y, 0.0);
  EXPECT_EQ(f.on_face[face_ceiling].y, 0.0);
  // Where a window-centre ray lands on the left wall.
  const Vec3 L = l.dir;
  const double s = (0.8) / L.x; // from (0,0,0) along -L to x = -0.8
  const Vec3 q{-0.8, -s * L.y, -s * L.z};
  ASSERT_TRUE(room.contains({q.x + 0.01, q.y, q.z}));
  SceneCamera cam;
  cam.eye = {0.5, 0, 5.5};
  cam.target = {-0.8, q.y, q.z};
  cam.fov_deg = 60;
  cam.width = 120;
  cam.height = 90;
  const LinearRGB img = render_scene(LinearRGB(), beam, room, l, cam, SceneMaterials{}, 2);
  const Vec3 lit = pixel_at(img, cam, q);
  const Vec3 dark = pixel_at(img, cam, {-0.8, q.y, q.z + 1.5});
  EXPECT_GT(lit.y, 10 * dark.y);
}

TEST(SceneView, DeterministicAndThreadIndependent) {
  RoomParams p;
  const RoomGeometry room = *resolve_room(p, 1.0, 1.5);
  auto cam = *resolve_scene_camera(p, room);
  cam.width = 160;
  cam.height = 100;
  const LinearRGB beam = make_beam(96, 144, 1, 1.5, [](double x, double y) {
    return std::fmod(std::fabs(x * 7 + y * 3), 1.0) < 0.1 ? 0.0 : 0.8;
  });
  const LinearRGB a = render_scene(beam, beam, room, sun(35, -20), cam, SceneMaterials{}, 1);
  const LinearRGB b = render_scene(beam, beam, room, sun(35, -20), cam, SceneMaterials{}, 2);
  const LinearRGB c = render_scene(beam, beam, room, sun(35, -20), cam, SceneMaterials{}, 2);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_EQ(0, std::memcmp(a.plane(ch), b.plane(ch), a.pixels() * sizeof(float)));
    EXPECT_EQ(0, std::memcmp(b.plane(ch), c.plane(ch), a.pixels() * sizeof(float)));
  }
}

TEST(SceneView, NoNaNsInAwkwardCases) {
  const RoomGeometry room = room_of(1, 1, 0, 1, 2, 1.2);
  const LinearRGB beam = make_beam(32, 32, 1, 1, [](double, double) { return 1.0; });
  SceneCamera cam;
  cam.width = 48;
  cam.height = 32;
  cam.fov_deg = 150;
  PoolLight point;
  point.is_point = true;
  point.pos = {0.3, 1, -0.01};
  for (const PoolLight& l : {sun(0.1, 89), sun(89.9), sun(-5), point}) {
    for (Vec3 eye : {Vec3{0.499, -0.499, 0.001}, Vec3{0, 0, 1.999}, Vec3{-0.4, 0.69, 1}}) {
      cam.eye = eye;
      cam.target = {0, -0.5, 0};
      const LinearRGB img = render_scene(beam, beam, room, l, cam, SceneMaterials{}, 2);
      for (int c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < img.pixels(); ++k) ASSERT_TRUE(std::isfinite(img.plane(c)[k]));
    }
  }
}

TEST(SceneView, AmbientEstimateConservesEnergy) {
  const RoomGeometry room = room_of(1, 1, 1, 4, 6, 2.6);
  const LinearRGB beam = make_beam(64, 64, 1, 1, [](double, double) { return 1.0; }, {1, 0.7, 0.4});
  SceneMaterials m;
  m.sky_flux = {0.05, 0.06, 0.08};
  for (const PoolLight& l : {sun(30), sun(10), sun(50, 40)}) {
    const RoomFlux f = direct_flux(beam, room, l);
    const Vec3 pw = window_power(beam, room, l);
    EXPECT_NEAR(f.window.x, pw.x, 1e-9);
    Vec3 faces{0, 0, 0};
    for (const Vec3& v : f.on_face) faces = {faces.x + v.x, faces.y + v.y, faces.z + v.z};
    EXPECT_NEAR(faces.y, f.window.y, 1e-9);
    EXPECT_EQ(f.on_face[face_window_wall].y, 0.0);
    const AmbientEstimate a = estimate_ambient(f, room, m);
    const double in[3] = {a.incoming.x, a.incoming.y, a.incoming.z};
    const double out[3] = {a.absorbed.x + a.escaped.x, a.absorbed.y + a.escaped.y,
                           a.absorbed.z + a.escaped.z};
    const double first[3] = {a.first_bounce.x, a.first_bounce.y, a.first_bounce.z};
    const double rho[3] = {a.mean_reflectance.x, a.mean_reflectance.y, a.mean_reflectance.z};
    const double eir[3] = {a.interreflected.x, a.interreflected.y, a.interreflected.z};
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(out[c], in[c], 1e-9 * in[c]) << "absorbed + escaped = incoming";
      EXPECT_LE(first[c], in[c]) << "one bounce reflects at most what came in";
      EXPECT_GT(rho[c], 0);
      EXPECT_LT(rho[c], 1);
      // The interreflected light is the geometric series of bounces F1 (1 + rho + rho^2 ..).
      EXPECT_NEAR(eir[c] * a.area_m2, first[c] / (1 - rho[c]), 1e-9);
      // Each bounce's flux never exceeds the one before.
      EXPECT_LE(eir[c] * a.area_m2 * rho[c], eir[c] * a.area_m2);
    }
  }
  // Black room: no interreflection, only the sky's first arrival.
  SceneMaterials black;
  black.floor_albedo = black.wall_albedo = {0, 0, 0};
  black.sky_flux = {0.1, 0.1, 0.1};
  const AmbientEstimate b = estimate_ambient(direct_flux(beam, room, sun(30)), room, black);
  EXPECT_EQ(b.interreflected.y, 0.0);
  EXPECT_NEAR(b.sky_irradiance.y * (room.total_area() - room.window_area()), 0.1, 1e-12);
  // No light, no ambient.
  PoolLight behind;
  behind.dir = {0, 0.5, 0.866};
  const AmbientEstimate n = estimate_ambient(direct_flux(beam, room, behind), room, SceneMaterials{});
  EXPECT_EQ(n.irradiance.y, 0.0);
}

} // namespace
} // namespace vitrail
