#include "relight/relight.hpp"

#include "backend/backend.hpp"
#include "core/atomic_file.hpp"
#include "core/parallel.hpp"
#include "core/timing.hpp"
#include "core/version.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "relight/room_outputs.hpp"
#include "web/window_page.hpp"

#include <algorithm>

namespace vitrail {
namespace {

// Mean and peak of the linear radiance: cheap statistics for --json.
Json radiance_stats(const LinearRGB& img) {
  double sum[3] = {0, 0, 0};
  float peak = 0;
  for (int c = 0; c < 3; ++c) {
    const float* p = img.plane(c);
    double s = 0;
    for (std::size_t i = 0; i < img.pixels(); ++i) {
      s += p[i];
      peak = std::max(peak, p[i]);
    }
    sum[c] = s / static_cast<double>(std::max<std::size_t>(1, img.pixels()));
  }
  Json j = Json::object();
  j.set("mean_radiance", Json::vec3(sum[0], sum[1], sum[2]));
  j.set("max_radiance", static_cast<double>(peak));
  return j;
}

} // namespace

MapSettings resolve_map_settings(const Params& params, const MapSource& map) {
  MapSettings s;
  s.ref_thickness_mm = params.model.ref_thickness_mm.value_or(map.ref_thickness_mm.value_or(3.0));
  s.window_width_m = params.map.window_width_m.value_or(map.window_width_m.value_or(1.0));
  return s;
}

MapReadOptions map_read_options(const Params& params) {
  MapReadOptions o;
  o.lead_threshold = params.map.lead_threshold;
  o.max_pixels = params.map.max_pixels;
  o.threads = static_cast<int>(params.run.threads);
  return o;
}

Result<WriteOptions> output_options(const Params& params, const std::string& out_path, bool template_folders) {
  auto format = resolve_output_format(out_path, params.output.format, params.output.bit_depth);
  if (!format) return format.error();
  if (out_path == "-" && params.run.json)
    return Error::usage("--json", "cannot be combined with -o - (both would write to standard output)");
  if (out_path != "-") VT_TRY(check_destination(out_path, template_folders));
  WriteOptions w;
  w.format = *format;
  w.encode.exposure_ev = params.output.exposure;
  w.encode.tonemap = tonemap_from_name(params.output.tonemap);
  w.encode.threads = static_cast<int>(params.run.threads);
  w.quality = static_cast<int>(params.output.quality);
  return w;
}

Result<WriteOptions> lit_output_options(const Params& params, const std::string& out_path) {
  const bool page = is_window_page_path(out_path);
  VT_TRY(check_window_page_options(params, page));
  if (!page) return output_options(params, out_path);
  if (!params.output.format.empty())
    return Error::usage("--format", "cannot be combined with -o " + out_path + ", an .html window");
  if (params.output.bit_depth != "auto" && !params.output.bit_depth.empty())
    return Error::usage("--bit-depth", "cannot be combined with -o " + out_path + ", an .html window (8-bit)");
  VT_TRY(check_destination(out_path));
  WriteOptions w; // the page encodes in the browser, from the parameters it carries
  w.format.name = "html";
  return w;
}

Attributes output_metadata(const std::string& command, const std::string& backend,
                           const Params& params, unsigned command_bit, const Json& frame,
                           const std::string& input, bool with_segmentation) {
  const Json params_object = params_json(params, command_bit, with_segmentation);
  const std::string p = params_object.dump();
  // The description holds everything in one JSON string, for formats (TIFF, JPEG) that keep
  // a description but no custom attributes.
  Json description = Json::object();
  description.set("software", "vitrail");
  description.set("version", version);
  description.set("command", command);
  description.set("backend", backend);
  description.set("input", input);
  description.set("params", params_object);
  description.set("frame", frame);
  Attributes a;
  a.emplace_back("Software", std::string("vitrail ") + version);
  a.emplace_back("ImageDescription", description.dump());
  a.emplace_back("vitrail:version", version);
  a.emplace_back("vitrail:command", command);
  a.emplace_back("vitrail:backend", backend);
  a.emplace_back("vitrail:params", p);
  a.emplace_back("vitrail:frame", frame.dump());
  a.emplace_back("vitrail:input", input);
  return a;
}

namespace {

// relight_map's work.  When `owned` is given (it is `map`), the map is released as soon as it
// is prepared: the prepared planes are all that rendering reads, and a 12-megapixel map is
// 430 MB that need not stay alive during the render.
Result<Json> relight(const MapSource& map, MapSource* owned, const std::string& input_name,
                     const std::string& out_path, const Params& params, const Log& log,
                     const std::string& command, unsigned command_bit, Json timings) {
  auto wopt = lit_output_options(params, out_path);
  if (!wopt) return wopt.error();
  const int threads = static_cast<int>(params.run.threads);

  const MapSettings settings = resolve_map_settings(params, map);
  FrameGeometry geom{map.width(), map.height(), settings.window_width_m,
                     settings.window_width_m * map.height() / map.width()};
  VT_TRY(check_room_outputs(params, params.room.floor, params.room.scene, geom.width_m, geom.height_m));
  VT_TRY(check_room_paths(params, params.room.floor, params.room.scene, out_path));
  auto model_frame = make_model_frame(params, geom);
  if (!model_frame) return model_frame.error();
  const FrameConstants* frame = &model_frame->frame;
  // A light on the room side (z > 0; outside is z < 0) sends nothing through the glass: a
  // legitimate frame, but one a user asks for by mistake far more often than on purpose.
  if (frame->light.z > 0) {
    const bool sky = frame->sky.x > 0 || frame->sky.y > 0 || frame->sky.z > 0;
    log.warn(std::string(frame->light_is_point > 0.5f ? "--light-pos" : "--light-dir") +
             " puts the light on the room side of the window (z > 0; outside is z < 0): " +
             (sky ? "only the sky lights the glass" : "no light comes through, and the window is black"));
  }

  const int W = map.width(), H = map.height();
  const bool page = wopt->format.name == "html";
  WindowPage window_page;
  Json frame_info = frame_json(*frame);
  frame_info.set("ref_thickness_mm", settings.ref_thickness_mm);
  const Json model_info = model_json(*model_frame, params);
  for (const auto& [k, v] : model_info.members()) frame_info.set(k, v);
  // --json's result: what ran and where it went, then the frame and the parameters.
  const auto result = [&](const std::string& backend_name, const std::string& note, const std::string& format,
                          const std::string& bit_depth) {
    Json j = Json::object();
    j.set("command", command);
    j.set("input", input_name);
    j.set("output", out_path);
    j.set("width", W);
    j.set("height", H);
    j.set("backend", backend_name);
    if (!note.empty()) j.set("backend_note", note);
    j.set("format", format);
    if (!bit_depth.empty()) j.set("bit_depth", bit_depth);
    j.set("frame", frame_info);
    j.set("params", params_json(params, command_bit));
    return j;
  };
  // Writes the page, committed with `pending` (the floor file, when there is one).
  const auto write_page = [&](PendingFiles& pending, Json timings_so_far) -> Result<Json> {
    const auto start = Clock::now();
    VT_TRY(write_file_atomically(out_path, window_page.html, &pending));
    VT_TRY(commit_all(pending));
    timings_so_far.set("write_ms", ms_since(start));
    Json j = result("webgl2", "", "html", "");
    j.set("page", window_page.info);
    j.set("timings", std::move(timings_so_far));
    return j;
  };
  // The page takes what it needs of the map from the map itself, before the map is released.
  auto t0 = Clock::now();
  if (page) {
    WindowPageInputs in;
    in.input_name = input_name;
    in.command = command;
    in.command_bit = command_bit;
    // A render that saved its map: the page's command line relights that map, which gives
    // the frame without segmenting again.
    if (command == "render" && !params.segment.save_map.empty()) {
      in.input_name = params.segment.save_map;
      in.command = "relight";
      in.command_bit = cmd_relight;
    }
    in.ref_thickness_mm = settings.ref_thickness_mm;
    in.geometry = geom;
    in.frame = *frame;
    in.threads = threads;
    auto made = make_window_page(map, params, in);
    if (!made) return made.error();
    window_page = std::move(*made);
    timings.set("page_ms", ms_since(t0));
  }
  // A page without a floor file prepares and renders nothing here: the browser does.
  if (page && !wants_room(params)) {
    PendingFiles none;
    return write_page(none, std::move(timings));
  }

  t0 = Clock::now();
  Json spectral_stats;
  auto prepared_or = prepare_for_model(params, map, settings.ref_thickness_mm, settings.window_width_m, threads,
                                       &spectral_stats);
  if (!prepared_or) return prepared_or.error();
  const PreparedMap& prepared = *prepared_or;
  timings.set("prepare_ms", ms_since(t0));
  // What was done to the photo on the way in stays with the picture made from it.
  Attributes carried;
  for (const auto& [k, v] : map.attributes)
    if (k == "vitrail:orientation") carried.emplace_back(k, v);
  if (owned) *owned = MapSource{};

  auto choice = select_backend(params.run.backend, threads, log);
  if (!choice) return choice.error();
  Backend& backend = *choice->backend;
  log.note("relighting " + std::to_string(W) + "x" + std::to_string(H) + " on " + backend.description());

  const std::string chosen = backend.name();
  t0 = Clock::now();
  VT_TRY(backend.load(prepared));
  timings.set("load_ms", ms_since(t0));
  LinearRGB image; // not for a page, which the browser renders: its floor file is all that is drawn here
  if (!page) {
    t0 = Clock::now();
    VT_TRY(render_model(backend, *model_frame, image));
    timings.set("render_ms", ms_since(t0));
  }
  // Under auto a failed GL pass is finished on the CPU: the note says what really happened.
  std::string note = choice->note;
  if (backend.name() != chosen)
    note = "the " + chosen + " pass failed and the image was rendered on the " + backend.name() + " instead";

  // The room behind the window, from the same frame; written before the window and committed
  // with it (a failure leaves none of them).
  PendingFiles pending;
  Json room_info;
  if (wants_room(params)) {
    t0 = Clock::now();
    auto room = render_room(params, prepared, *model_frame, backend, threads);
    if (!room) return room.error();
    timings.set("room_ms", ms_since(t0));
    room_info = room->info;
    const Json meta_frame = frame_json(*frame);
    const std::pair<const std::string*, const LinearRGB*> extra[] = {{&params.room.floor, &room->floor},
                                                                      {&params.room.scene, &room->scene}};
    for (const auto& [path, img] : extra) {
      if (path->empty()) continue;
      auto format = room_output_format(params, *path);
      if (!format) return format.error();
      WriteOptions wo = *wopt;
      wo.format = *format;
      wo.metadata = output_metadata(command, backend.name(), params, command_bit, meta_frame, input_name);
      wo.defer_commit = &pending;
      VT_TRY(write_output(*img, *path, wo));
    }
  }

  if (page) {
    auto j = write_page(pending, std::move(timings));
    if (!j) return j.error();
    j->set("floor", params.room.floor);
    j->set("room", room_info);
    return j;
  }
  WriteOptions w = *wopt;
  w.metadata = output_metadata(command, backend.name(), params, command_bit, frame_info, input_name);
  w.metadata.insert(w.metadata.end(), carried.begin(), carried.end());
  t0 = Clock::now();
  if (!pending.empty()) w.defer_commit = &pending;
  VT_TRY(write_output(image, out_path, w));
  VT_TRY(commit_all(pending));
  timings.set("write_ms", ms_since(t0));

  Json j = result(backend.name(), note, w.format.name, sample_type_name(w.format.sample));
  j.set("timings", timings);
  j.set("stats", radiance_stats(image));
  if (spectral_stats.type() != Json::Type::null) j.set("spectral", spectral_stats);
  if (room_info.type() != Json::Type::null) {
    if (!params.room.floor.empty()) j.set("floor", params.room.floor);
    if (!params.room.scene.empty()) j.set("scene", params.room.scene);
    j.set("room", room_info);
  }
  return j;
}

} // namespace

Result<Json> relight_map(const MapSource& map, const std::string& input_name, const std::string& out_path,
                         const Params& params, const Log& log, const std::string& command, unsigned command_bit,
                         Json timings) {
  return without_exceptions(input_name, [&] {
    return relight(map, nullptr, input_name, out_path, params, log, command, command_bit, std::move(timings));
  });
}

Result<Json> relight_map(MapSource&& map, const std::string& input_name, const std::string& out_path,
                         const Params& params, const Log& log, const std::string& command, unsigned command_bit,
                         Json timings) {
  return without_exceptions(input_name, [&] {
    return relight(map, &map, input_name, out_path, params, log, command, command_bit, std::move(timings));
  });
}

Result<Json> relight_file(const std::string& map_path, const std::string& out_path,
                          const Params& params, const Log& log) {
  // Fail on the output before spending time on the input.
  auto wopt = lit_output_options(params, out_path);
  if (!wopt) return wopt.error();
  VT_TRY(check_room_paths(params, params.room.floor, params.room.scene, out_path));
  const auto t0 = Clock::now();
  auto map = read_map_source(map_path, map_read_options(params));
  if (!map) return map.error();
  for (const auto& w : map->warnings) log.warn(map_path + ": " + w);
  Json timings = Json::object();
  timings.set("read_ms", ms_since(t0));
  return relight_map(std::move(*map), map_path, out_path, params, log, "relight", cmd_relight,
                     std::move(timings));
}

} // namespace vitrail
