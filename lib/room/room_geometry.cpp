#include "room/room_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vitrail {
namespace {

std::string metres(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v << " m";
  return s.str();
}

} // namespace

bool RoomGeometry::contains(const Vec3& p, double margin) const {
  const double fy = floor_y();
  return p.x > -0.5 * width_m + margin && p.x < 0.5 * width_m - margin && p.y > fy + margin &&
         p.y < fy + height_m - margin && p.z > margin && p.z < depth_m - margin;
}

double RoomGeometry::total_area() const {
  return 2 * (width_m * depth_m + width_m * height_m + depth_m * height_m);
}

Result<RoomGeometry> resolve_room(const RoomParams& params, double window_w_m, double window_h_m) {
  if (!(window_w_m > 0) || !std::isfinite(window_w_m))
    return Error::usage("--window-width", "the window's width must be > 0 m");
  if (!(window_h_m > 0) || !std::isfinite(window_h_m))
    return Error::usage("--window-width", "the window's height must be > 0 m");
  const double sill = params.sill_height_m;
  if (!(sill >= 0) || !std::isfinite(sill))
    return Error::usage("--sill-height", "must be a finite height >= 0 m");

  RoomGeometry g;
  g.window_w_m = window_w_m;
  g.window_h_m = window_h_m;
  g.sill_m = sill;
  const double top = sill + window_h_m; // the window's top edge above the floor
  if (params.room) {
    const Vec3& r = *params.room;
    if (!(r.x > 0 && r.y > 0 && r.z > 0) || !std::isfinite(r.x) || !std::isfinite(r.y) ||
        !std::isfinite(r.z))
      return Error::usage("--room", "width, depth and height must all be finite and > 0");
    g.width_m = r.x;
    g.depth_m = r.y;
    g.height_m = r.z;
    if (g.width_m < window_w_m)
      return Error::usage("--room", "the room's width " + metres(g.width_m) +
                                        " is less than the window's width " + metres(window_w_m) +
                                        ": the window does not fit in its wall");
    if (g.height_m < top)
      return Error::usage("--room", "the room's height " + metres(g.height_m) +
                                        " is below the window's top edge at --sill-height " +
                                        metres(sill) + " + window height " + metres(window_h_m) +
                                        " = " + metres(top));
  } else {
    g.width_m = std::max(4.0, 3 * window_w_m);
    g.depth_m = std::max(6.0, 3 * top);
    g.height_m = top + std::max(0.6, 0.3 * window_h_m);
  }
  return g;
}

} // namespace vitrail
