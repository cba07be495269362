// Helpers for the room tests: synthetic beams and sun directions.
#pragma once

#include "core/planes.hpp"
#include "params/vec3.hpp"
#include "room/light_pool.hpp"
#include "room/room_geometry.hpp"
#include "room/scene_view.hpp"

#include <algorithm>

#include <cmath>
#include <functional>

namespace vitrail::test {

constexpr double kPi = 3.14159265358979323846;

// Unit vector towards a sun at `elevation_deg` above the horizon, `azimuth_off_deg` off the
// window's normal towards +x (outside the window; lit: z < 0).
inline Vec3 sun_dir(double elevation_deg, double azimuth_off_deg = 0) {
  const double e = elevation_deg * kPi / 180, a = azimuth_off_deg * kPi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

// The sun there, as a pool's light.
inline PoolLight sun(double elevation_deg, double azimuth_off_deg = 0) {
  PoolLight l;
  l.dir = sun_dir(elevation_deg, azimuth_off_deg);
  return l;
}

// A beam of width x height pixels over a w x h window: value(x, y) at each pixel centre
// (metres, docs/geometry.md), the same in all three channels times `colour`.
inline LinearRGB make_beam(int width, int height, double w, double h,
                           const std::function<double(double, double)>& value,
                           Vec3 colour = {1, 1, 1}) {
  LinearRGB b(width, height, 3, 0.0f);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double x = ((i + 0.5) / width - 0.5) * w, y = (0.5 - (j + 0.5) / height) * h;
      const double v = value(x, y);
      b.at(0, i, j) = static_cast<float>(v * colour.x);
      b.at(1, i, j) = static_cast<float>(v * colour.y);
      b.at(2, i, j) = static_cast<float>(v * colour.z);
    }
  return b;
}

// Where a world point lands in the scene camera's picture (continuous pixel coordinates, row
// 0 at the top), by a pinhole projection written here from SceneCamera's definition: it
// looks from `eye` towards `target`, world up +y (straight up or down: the picture's up is
// -z), `fov_deg` across.  False when the point is behind the camera.
inline bool project_to_pixel(const SceneCamera& c, const Vec3& point, double* px, double* py) {
  auto sub = [](Vec3 a, Vec3 b) { return Vec3{a.x - b.x, a.y - b.y, a.z - b.z}; };
  auto dot = [](Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  auto cross = [](Vec3 a, Vec3 b) { return Vec3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; };
  auto unit = [&](Vec3 a) {
    const double l = std::sqrt(dot(a, a));
    return Vec3{a.x / l, a.y / l, a.z / l};
  };
  const Vec3 f = unit(sub(c.target, c.eye));
  Vec3 r = cross(f, {0, 1, 0});
  if (std::sqrt(dot(r, r)) < 1e-9) r = cross(f, {0, 0, -1});
  r = unit(r);
  const Vec3 u = cross(r, f);
  const Vec3 d = sub(point, c.eye);
  const double depth = dot(d, f);
  if (!(depth > 0)) return false;
  const double tan_h = std::tan(0.5 * c.fov_deg * kPi / 180), tan_v = tan_h * c.height / std::max(1, c.width);
  *px = (dot(d, r) / depth / tan_h + 1) * 0.5 * c.width;
  *py = (1 - dot(d, u) / depth / tan_v) * 0.5 * c.height;
  return true;
}

inline RoomGeometry room_of(double w, double h, double sill, double W, double D, double H) {
  RoomGeometry g;
  g.window_w_m = w;
  g.window_h_m = h;
  g.sill_m = sill;
  g.width_m = W;
  g.depth_m = D;
  g.height_m = H;
  return g;
}

} // namespace vitrail::test
