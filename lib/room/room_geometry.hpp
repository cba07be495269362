// The room behind the window (issue 7): a box whose window wall holds the window, centred on
// it.  Frame of docs/geometry.md: the window is centred at the origin in the plane z = 0,
// x right and y up as seen from the room, z into the room.  The floor is the plane
// y = floor_y() = -(sill + h/2); the room is x in [-W/2, W/2], z in [0, D],
// y in [floor_y, floor_y + H].  Pure computations: no I/O, no threads.
#pragma once

#include "core/result.hpp"
#include "params/room_params.hpp"
#include "params/vec3.hpp"

namespace vitrail {

struct RoomGeometry {
  double window_w_m = 1, window_h_m = 1; // the window (w, h), centred at the origin
  double sill_m = 1;                     // floor to the window's bottom edge
  double width_m = 4, depth_m = 6, height_m = 2.6; // the room (W along the window wall, D, H)

  double floor_y() const { return -(sill_m + 0.5 * window_h_m); }
  double ceiling_y() const { return floor_y() + height_m; }
  // Strictly inside the box (not on a wall), by at least `margin` metres.
  bool contains(const Vec3& p, double margin = 0) const;
  // Surface areas in square metres.
  double window_area() const { return window_w_m * window_h_m; }
  double total_area() const; // all six faces, the window opening included
};

// The room for a window of w x h metres.  Defaults (the --room help text): width
// max(4, 3w), depth max(6, 3(sill+h)), height sill + h + max(0.6, 0.3h).  Usage errors
// naming --room when the window does not fit in its wall (W < w, or H < sill + h), and
// naming --window-width / --sill-height for a non-positive window or a bad sill.
Result<RoomGeometry> resolve_room(const RoomParams& params, double window_w_m, double window_h_m);

} // namespace vitrail
