// Helpers for the room tests: synthetic beams and sun directions.
#pragma once

#include "core/planes.hpp"
#include "params/vec3.hpp"
#include "room/room_geometry.hpp"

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

// A beam of width x height pixels over a w x h window: value(x, y) at each pixel centre
// (metres, design.md section 2), the same in all three channels times `colour`.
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
