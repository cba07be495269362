#include "relight/room_outputs.hpp"

#include "core/timing.hpp"
#include "output/output_format.hpp"
#include "room/light_pool.hpp"
#include "room/room_geometry.hpp"
#include "room/scene_view.hpp"


namespace vitrail {
namespace {

Vec3 to_vec(const glsl::vec3& v) { return {v.x, v.y, v.z}; }

PoolLight pool_light(const FrameConstants& f) {
  PoolLight l;
  l.is_point = f.light_is_point > 0.5f;
  if (l.is_point) l.pos = to_vec(f.light);
  else l.dir = to_vec(f.light);
  return l;
}

Json vec_json(const Vec3& v) { return Json::vec3(v.x, v.y, v.z); }

// The scene is seen from --scene-eye, else from --eye (the viewer the window is lit for),
// else from the room's default camera.
RoomParams scene_room_params(const Params& params) {
  RoomParams r = params.room;
  if (!r.scene_eye && params.view.eye) r.scene_eye = params.view.eye;
  return r;
}

} // namespace

bool wants_room(const Params& params) { return !params.room.floor.empty() || !params.room.scene.empty(); }

Status check_room_outputs(const Params& params, const std::string& floor_path, const std::string& scene_path,
                          double window_w_m, double window_h_m) {
  if (!wants_room(params)) return {};
  auto room = resolve_room(params.room, window_w_m, window_h_m);
  if (!room) return room.error();
  if (!params.room.scene.empty()) {
    auto camera = resolve_scene_camera(scene_room_params(params), *room);
    if (!camera) {
      Error e = camera.error();
      if (!params.room.scene_eye && params.view.eye && e.subject == "--scene-eye") e.subject = "--eye";
      return e;
    }
  }
  return check_room_paths(params, floor_path, scene_path);
}

Result<OutputFormat> room_output_format(const Params& params, const std::string& path) {
  return resolve_output_format(path, "", params.output.bit_depth);
}

Status check_room_paths(const Params& params, const std::string& floor_path, const std::string& scene_path,
                        const std::string& main_path, bool template_folders) {
  const std::pair<const char*, const std::string*> outs[] = {{"--floor", &floor_path}, {"--scene", &scene_path}};
  for (const auto& [option, path] : outs) {
    if (path->empty()) continue;
    if (*path == "-") return Error::usage(option, "cannot write to standard output (only -o can)");
    auto f = room_output_format(params, *path);
    if (!f) return Error::usage(option, f.error().message);
    VT_TRY(check_destination(*path, template_folders));
  }
  return check_distinct_outputs({{"-o", main_path}, {"--floor", floor_path}, {"--scene", scene_path}});
}

Result<RoomImages> render_room(const Params& params, const PreparedMap& map, const ModelFrame& mf, Backend& backend,
                               int threads) {
  RoomImages out;
  auto room = resolve_room(params.room, map.window_width_m, map.window_height_m);
  if (!room) return room.error();
  const PoolLight light = pool_light(mf.frame);
  auto t0 = Clock::now();
  const LinearRGB beam = direct_beam(map, mf, threads);
  out.info.set("beam_ms", ms_since(t0));
  Json room_json = Json::object();
  room_json.set("size_m", Json::vec3(room->width_m, room->depth_m, room->height_m));
  room_json.set("sill_height_m", room->sill_m);
  out.info.set("room", room_json);

  if (!params.room.floor.empty()) {
    t0 = Clock::now();
    out.floor = render_floor_pool(beam, *room, light, static_cast<int>(params.room.floor_px), threads);
    out.info.set("floor_ms", ms_since(t0));
    const PoolStats s = floor_pool_stats(out.floor, *room, window_power(beam, *room, light));
    Json pool = Json::object();
    pool.set("lit", s.lit);
    pool.set("power_through_window", vec_json(s.window_power));
    pool.set("power_on_floor", vec_json(s.floor_power));
    pool.set("floor_fraction", s.floor_fraction);
    if (s.lit) {
      pool.set("centroid_m", Json::vec3(s.centroid_x_m, room->floor_y(), s.centroid_z_m));
      pool.set("peak_irradiance", s.peak_irradiance);
    }
    out.info.set("pool", pool);
  }

  if (!params.room.scene.empty()) {
    auto camera = resolve_scene_camera(scene_room_params(params), *room);
    if (!camera) return camera.error();
    // The window as the camera sees it: the same frame with the camera as the eye.
    ModelFrame seen = mf;
    seen.frame.eye = {static_cast<float>(camera->eye.x), static_cast<float>(camera->eye.y),
                      static_cast<float>(camera->eye.z)};
    seen.frame.eye_is_point = 1.0f;
    t0 = Clock::now();
    LinearRGB window;
    VT_TRY(render_model(backend, seen, window));
    SceneMaterials materials;
    materials.floor_albedo = params.room.floor_albedo;
    materials.wall_albedo = params.room.wall_albedo;
    // The sky behind the window also lights the room: a uniform sky of radiance S (in the
    // model's unit, pi times a true radiance) sends S times the window's area through it,
    // times the window's mean transmittance at normal incidence (a unit beam straight through).
    const glsl::vec3 sky = mf.frame.sky;
    if (sky.x > 0 || sky.y > 0 || sky.z > 0) {
      ModelFrame unit = mf;
      unit.frame.light = {0.0f, 0.0f, -1.0f};
      unit.frame.light_is_point = 0.0f;
      unit.frame.radiance = {1.0f, 1.0f, 1.0f};
      const LinearRGB t = direct_beam(map, unit, threads);
      double mean[3] = {0, 0, 0};
      for (int c = 0; c < 3; ++c) {
        for (std::size_t i = 0; i < t.pixels(); ++i) mean[c] += t.plane(c)[i];
        mean[c] /= static_cast<double>(std::max<std::size_t>(1, t.pixels()));
      }
      const double k = room->window_area();
      materials.sky_flux = {sky.x * k * mean[0], sky.y * k * mean[1], sky.z * k * mean[2]};
    }
    AmbientEstimate ambient;
    out.scene = render_scene(window, beam, *room, light, *camera, materials, threads, &ambient);
    out.info.set("scene_ms", ms_since(t0));
    Json cam = Json::object();
    cam.set("eye", vec_json(camera->eye));
    cam.set("target", vec_json(camera->target));
    cam.set("fov_deg", camera->fov_deg);
    cam.set("ambient_irradiance", vec_json(ambient.irradiance));
    out.info.set("scene", cam);
  }
  return out;
}

} // namespace vitrail
