#include "relight/frame.hpp"

#include "params/param_table.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail {
namespace {

glsl::vec3 to_vec3(const Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

Vec3 normalised(const Vec3& v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / len, v.y / len, v.z / len};
}

} // namespace

Result<FrameConstants> make_frame(const Params& params, const FrameGeometry& g) {
  const LightParams& light = params.light;
  const ViewParams& view = params.view;
  if (light.dir && light.pos)
    return Error::usage("--light-pos", "cannot be combined with --light-dir (choose one light)");
  if (view.eye && view.view_dir)
    return Error::usage("--view-dir", "cannot be combined with --eye (choose one viewer)");

  FrameConstants f{};
  if (light.pos) {
    f.light = to_vec3(*light.pos);
    f.light_is_point = 1.0f;
  } else {
    Vec3 dir;
    if (light.dir) {
      dir = *light.dir;
    } else {
      // The table's default, declared there once.
      dir = *parse_vec3(find_param("light-dir")->default_text);
    }
    f.light = to_vec3(normalised(dir));
    f.light_is_point = 0.0f;
  }

  if (view.view_dir) {
    f.eye = to_vec3(normalised(*view.view_dir));
    f.eye_is_point = 0.0f;
  } else {
    const Vec3 eye = view.eye ? *view.eye : Vec3{0, 0, 1.5 * std::max(g.width_m, g.height_m)};
    f.eye = to_vec3(eye);
    f.eye_is_point = 1.0f;
  }

  const Vec3& c = light.color;
  f.radiance = to_vec3({c.x * light.intensity, c.y * light.intensity, c.z * light.intensity});
  f.sky = to_vec3(light.sky);
  f.eta = static_cast<float>(params.model.ior);
  f.highlight_n = static_cast<float>(params.model.highlight_exponent);
  f.window_size_m = {static_cast<float>(g.width_m), static_cast<float>(g.height_m)};
  f.image_size_px = {static_cast<float>(g.width_px), static_cast<float>(g.height_px)};
  return f;
}

Json frame_json(const FrameConstants& f) {
  Json j = Json::object();
  const bool point = f.light_is_point > 0.5f;
  j.set(point ? "light_pos" : "light_dir", Json::vec3(f.light.x, f.light.y, f.light.z));
  const bool eye_point = f.eye_is_point > 0.5f;
  j.set(eye_point ? "eye" : "view_dir", Json::vec3(f.eye.x, f.eye.y, f.eye.z));
  Json size = Json::array();
  size.push(f.window_size_m.x);
  size.push(f.window_size_m.y);
  j.set("window_size_m", std::move(size));
  return j;
}

} // namespace vitrail
