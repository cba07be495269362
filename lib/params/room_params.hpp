// Parameters of the room behind the window: the light pool that the sunlit window casts on
// the floor (--floor) and a view of the room from the eye (--scene).  Names, ranges, defaults
// and help: the table section lib/params/room_params.cpp.
#pragma once

#include "params/vec3.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace vitrail {

struct RoomParams {
  std::string floor;                   // --floor FILE: the light pool on the floor (plan view)
  std::string scene;                   // --scene FILE: the room seen from the eye
  double sill_height_m = 1;            // --sill-height: floor to the window's bottom edge (m)
  std::optional<Vec3> room;            // --room W,D,H in metres (default from the window)
  std::int64_t floor_px = 1024;        // --floor-px: pixels along the floor image's longer side
  Vec3 floor_albedo;                   // --floor-albedo: linear RGB reflectance of the floor
  Vec3 wall_albedo;                    // --wall-albedo: walls and ceiling (scene only)
  std::optional<Vec3> scene_eye;       // --scene-eye: camera position (m); default see table
  std::optional<Vec3> scene_target;    // --scene-target: point the camera looks at (m)
  double scene_fov_deg = 90;           // --scene-fov: horizontal field of view
  std::int64_t scene_width_px = 1200;  // --scene-width
  std::int64_t scene_height_px = 800;  // --scene-height
};

} // namespace vitrail
