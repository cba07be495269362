// The room section of the parameter table: the light pool on the floor and the scene view.
#include "params/param_table.hpp"

namespace vitrail {
namespace {

const char* positive_size(const Vec3& v) {
  if (!(v.x > 0 && v.y > 0 && v.z > 0)) return "width, depth and height must all be > 0";
  return nullptr;
}
const char* reflectance(const Vec3& v) {
  if (v.x < 0 || v.y < 0 || v.z < 0 || v.x > 1 || v.y > 1 || v.z > 1)
    return "reflectances must be in [0, 1]";
  return nullptr;
}
const char* inside_room(const Vec3& v) {
  if (!(v.z > 0)) return "must lie in the room, in front of the window (z > 0)";
  return nullptr;
}
const char* any_point(const Vec3&) { return nullptr; }

} // namespace

void add_room_params(std::vector<ParamDef>& t) {
  auto add = [&](ParamDef d) { t.push_back(d); };

  add({"floor", ParamType::path, cmd_lighting, "Room", nullptr,
       "also write the light pool: the coloured light the window casts on the floor, seen from "
       "above with the window wall at the top (irradiance relative to the light's; in sequences "
       "a template like floor/f_%04d.png)",
       unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.room.floor; }});
  add({"scene", ParamType::path, cmd_lighting, "Room", nullptr,
       "also write the room seen from --scene-eye: the lit window in its wall and the light pool "
       "on the floor (in sequences a template like scene/s_%04d.png)",
       unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.room.scene; }});
  add({"sill-height", ParamType::real, cmd_lighting, "Room", "1",
       "height of the window's bottom edge above the floor, in metres", 0, 1000, nullptr, nullptr,
       +[](Params& p) -> double& { return p.room.sill_height_m; }});
  add({"room", ParamType::vec3, cmd_lighting, "Room", nullptr,
       "room size in metres: width (along the window wall, centred on the window), depth (from "
       "the window wall), height; default max(4,3w), max(6,3(sill+h)), sill+h+max(0.6,0.3h)",
       unbounded_lo, unbounded_hi, nullptr, positive_size,
       +[](Params& p) -> std::optional<Vec3>& { return p.room.room; }});
  add({"floor-px", ParamType::integer, cmd_lighting, "Room", "1024",
       "pixels along the longer side of the floor image", 16, 16384, nullptr, nullptr,
       +[](Params& p) -> std::int64_t& { return p.room.floor_px; }});
  add({"floor-albedo", ParamType::vec3, cmd_lighting, "Room", "0.55,0.5,0.42",
       "linear RGB reflectance of the floor (pale sandstone)", unbounded_lo, unbounded_hi, nullptr,
       reflectance, +[](Params& p) -> Vec3& { return p.room.floor_albedo; }});
  add({"wall-albedo", ParamType::vec3, cmd_lighting, "Room", "0.7,0.68,0.62",
       "linear RGB reflectance of the walls and ceiling (limewash), for --scene", unbounded_lo,
       unbounded_hi, nullptr, reflectance, +[](Params& p) -> Vec3& { return p.room.wall_albedo; }});
  add({"scene-eye", ParamType::vec3, cmd_lighting, "Room", nullptr,
       "camera position of --scene in metres (window centre at the origin, z into the room); "
       "default --eye if given, else 1.6 m above the floor, 0.8 of the room's depth back, a "
       "little to the side",
       unbounded_lo, unbounded_hi, nullptr, inside_room,
       +[](Params& p) -> std::optional<Vec3>& { return p.room.scene_eye; }});
  add({"scene-target", ParamType::vec3, cmd_lighting, "Room", nullptr,
       "point the --scene camera looks at, in metres; default on the window's centre line, as low "
       "as keeps the whole window in the picture (the same for every hour of a sequence)",
       unbounded_lo, unbounded_hi, nullptr, any_point,
       +[](Params& p) -> std::optional<Vec3>& { return p.room.scene_target; }});
  add({"scene-fov", ParamType::real, cmd_lighting, "Room", "90",
       "horizontal field of view of --scene in degrees", 10, 150, nullptr, nullptr,
       +[](Params& p) -> double& { return p.room.scene_fov_deg; }});
  add({"scene-width", ParamType::integer, cmd_lighting, "Room", "1200", "width of --scene in pixels",
       16, 16384, nullptr, nullptr, +[](Params& p) -> std::int64_t& { return p.room.scene_width_px; }});
  add({"scene-height", ParamType::integer, cmd_lighting, "Room", "800", "height of --scene in pixels",
       16, 16384, nullptr, nullptr, +[](Params& p) -> std::int64_t& { return p.room.scene_height_px; }});
}

} // namespace vitrail
