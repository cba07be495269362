#include "web/window_page.hpp"

#include "core/version.hpp"
#include "params/param_table.hpp"
#include "room/light_pool.hpp"
#include "room/room_geometry.hpp"
#include "web/page_template.hpp"
#include "web/page_textures.hpp"
#include "web/sun_table.hpp"

#include <algorithm>
#include <cctype>
#include <type_traits>
#include <variant>

namespace vitrail {
namespace {

// The page's floor view is a preview drawn at every frame: no more pixels than this along its
// longer side, whatever --floor-px asks of the file.
constexpr int page_floor_px = 640;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
    case '&': o += "&amp;"; break;
    case '<': o += "&lt;"; break;
    case '>': o += "&gt;"; break;
    case '"': o += "&quot;"; break;
    default: o += c;
    }
  }
  return o;
}

// JSON inside a <script> element: "</" would end the element early ("<\/" is the same JSON).
std::string script_safe(std::string json) {
  for (auto pos = json.find("</"); pos != std::string::npos; pos = json.find("</", pos + 3)) json.replace(pos, 2, "<\\/");
  return json;
}

void replace_once(std::string& text, const std::string& key, const std::string& value) {
  const auto pos = text.find(key);
  if (pos != std::string::npos) text.replace(pos, key.size(), value);
}

// A parameter's value as the command line writes it.
std::string value_text(Params& p, const ParamDef& d) {
  return std::visit(
      [&](auto at) -> std::string {
        if (!at) return "";
        const auto& v = at(p);
        using V = std::decay_t<decltype(v)>;
        const auto vec = [](const Vec3& x) {
          return format_number(x.x) + "," + format_number(x.y) + "," + format_number(x.z);
        };
        if constexpr (std::is_same_v<V, double>) return format_number(v);
        else if constexpr (std::is_same_v<V, std::optional<double>>) return v ? format_number(*v) : "";
        else if constexpr (std::is_same_v<V, std::int64_t>) return std::to_string(v);
        else if constexpr (std::is_same_v<V, Vec3>) return vec(v);
        else if constexpr (std::is_same_v<V, std::optional<Vec3>>) return v ? vec(*v) : "";
        else if constexpr (std::is_same_v<V, std::string>) return v;
        else return v ? "true" : "false";
      },
      d.at);
}

// What the page sets itself, or what does not change the frame: left out of the options that
// its command line repeats.
bool page_controls(const std::string& name) {
  static const char* const names[] = {"light-dir", "light-pos", "light-color", "light-intensity", "sky", "eye",
                                      "view-dir", "exposure", "tonemap", "grisaille", "format", "bit-depth",
                                      "quality", "backend", "floor", "scene", "lat", "lon", "date", "tz",
                                      "utc-offset", "facing", "sun-color", "save-map", "preview", "pattern",
                                      "cut-list", "json", "quiet", "config", "threads", "jobs", "shard"};
  return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

// The options given that the page cannot change, as arguments: with them, the page's command
// line renders its frame from the same input.
Json fixed_arguments(const Params& params, unsigned command_bit) {
  Params given = params;
  Params defaults = default_params();
  Json args = Json::array();
  for (const ParamDef& d : param_table()) {
    if (!(d.commands & command_bit) || !d.recorded || page_controls(d.name)) continue;
    const std::string v = value_text(given, d), dv = value_text(defaults, d);
    if (v == dv || v.empty()) continue;
    if (d.type == ParamType::flag) {
      if (v == "true") args.push(std::string("--") + d.name);
      continue;
    }
    args.push(std::string("--") + d.name);
    args.push(v);
  }
  return args;
}

std::string stem_of(const std::string& path) {
  std::string s = path.substr(path.find_last_of('/') + 1);
  const auto dot = s.find_last_of('.');
  if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
  return s.empty() || s == "-" ? std::string("window") : s;
}

} // namespace

bool is_window_page_path(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  const std::string ext = lower(path.substr(dot));
  return ext == ".html" || ext == ".htm";
}

Status check_window_page_options(const Params& params, bool page) {
  const SequenceParams& q = params.sequence;
  if (!page) {
    const std::pair<const char*, bool> only[] = {{"--lat", q.lat.has_value()}, {"--lon", q.lon.has_value()},
                                                 {"--date", !q.date.empty()}, {"--tz", !q.tz.empty()},
                                                 {"--utc-offset", !q.utc_offset.empty()},
                                                 {"--facing", q.facing.has_value()}};
    for (const auto& [name, given] : only)
      if (given)
        return Error::usage(name, "sets the time of day of an interactive window (-o FILE.html); for images of "
                                  "the sun over a day, use `vitrail sequence`");
    return {};
  }
  if (params.light.pos)
    return Error::usage("--light-pos", "an .html window moves a distant light under the user's hand; give "
                                       "--light-dir for its first frame instead");
  if (params.view.view_dir)
    return Error::usage("--view-dir", "an .html window has an eye in the room; give --eye instead");
  if (params.model.model == "physical")
    return Error::usage("--model", "an .html window runs the paper's model (--model paper): the physical "
                                   "model's per-pixel spectra are float data that the page's 8-bit textures "
                                   "do not carry");
  if (!params.room.scene.empty())
    return Error::usage("--scene", "is not shown by an .html window (it shows --floor); write the scene with "
                                   "-o FILE.png");
  return {};
}

Result<WindowPage> make_window_page(const MapSource& map, const Params& params, const WindowPageInputs& in) {
  const int W = map.width(), H = map.height();
  Json sun;
  if (wants_sun_table(params)) {
    auto table = sun_table(params);
    if (!table) return table.error();
    sun = std::move(*table);
  }

  const PageTextures t = quantise_for_page(map, in.threads);
  const std::pair<const char*, const std::vector<std::uint8_t>*> textures[] = {
      {"@GLASS@", &t.glass}, {"@COVER@", &t.cover}, {"@NORMAL@", &t.normal}};
  std::string encoded[3];
  std::size_t texture_bytes = 0;
  for (int k = 0; k < 3; ++k) {
    auto png = encode_png_rgb(*textures[k].second, W, H, in.input_name);
    if (!png) return png.error();
    texture_bytes += png->size();
    encoded[k] = base64(*png);
  }

  const FrameConstants& f = in.frame;
  Json data = Json::object();
  data.set("format", "vitrail window page 1");
  data.set("version", version);
  data.set("width", W);
  data.set("height", H);
  Json size = Json::array();
  size.push(in.geometry.width_m);
  size.push(in.geometry.height_m);
  data.set("window_size_m", std::move(size));
  Json light = Json::object();
  light.set("dir", Json::vec3(f.light.x, f.light.y, f.light.z));
  light.set("color", Json::vec3(params.light.color.x, params.light.color.y, params.light.color.z));
  light.set("intensity", params.light.intensity);
  light.set("sky", Json::vec3(params.light.sky.x, params.light.sky.y, params.light.sky.z));
  data.set("light", std::move(light));
  Json view = Json::object();
  view.set("eye", Json::vec3(f.eye.x, f.eye.y, f.eye.z));
  data.set("view", std::move(view));
  Json model = Json::object();
  model.set("ior", params.model.ior);
  model.set("highlight_exponent", params.model.highlight_exponent);
  data.set("model", std::move(model));
  Json models = Json::array();
  Json paper = Json::object();
  paper.set("name", "paper");
  paper.set("label", "paper (Kim, Ming & Kim)");
  paper.set("available", true);
  models.push(std::move(paper));
  Json physical = Json::object();
  physical.set("name", "physical");
  physical.set("label", "physical (spectral slab)");
  physical.set("available", false);
  physical.set("why", "its per-pixel spectra are float data that the page's 8-bit textures do not carry: "
                      "render it with vitrail relight --model physical");
  models.push(std::move(physical));
  data.set("models", std::move(models));
  Json output = Json::object();
  output.set("exposure", params.output.exposure);
  output.set("tonemap", params.output.tonemap);
  data.set("output", std::move(output));
  Json m = Json::object();
  m.set("has_paint", map.has_paint && params.map.grisaille != "off");
  Json thickness = Json::array();
  thickness.push(t.thickness_lo_mm);
  thickness.push(t.thickness_hi_mm);
  m.set("thickness_mm", std::move(thickness));
  m.set("ref_thickness_mm", in.ref_thickness_mm);
  data.set("map", std::move(m));
  data.set("sun", sun);

  Json floor_info;
  if (!params.room.floor.empty()) {
    auto room = resolve_room(params.room, in.geometry.width_m, in.geometry.height_m);
    if (!room) return room.error();
    const FloorFrame ff = floor_frame(*room, std::min<int>(page_floor_px, static_cast<int>(params.room.floor_px)));
    Json fl = Json::object();
    Json px = Json::array();
    px.push(ff.width);
    px.push(ff.height);
    fl.set("size_px", std::move(px));
    Json pm = Json::array();
    pm.push(ff.px_x_m);
    pm.push(ff.px_z_m);
    fl.set("px_m", std::move(pm));
    fl.set("x0_m", ff.x0_m);
    fl.set("floor_y_m", room->floor_y());
    floor_info = fl;
    data.set("floor", std::move(fl));
  } else {
    data.set("floor", nullptr);
  }

  Json command = Json::object();
  command.set("program", "vitrail");
  command.set("verb", in.command);
  command.set("input", in.input_name);
  command.set("fixed", fixed_arguments(params, in.command_bit));
  data.set("command", std::move(command));
  data.set("params", params_json(params, in.command_bit));

  // In this order: nothing a value brings in (a file name in the data, say) can be taken
  // for a placeholder still to come, which all lie before it in the template.
  std::string html = web::window_page_template();
  for (int k = 0; k < 3; ++k) replace_once(html, textures[k].first, encoded[k]);
  replace_once(html, "@DATA@", script_safe(data.dump()));
  const std::string title = html_escape(stem_of(in.input_name));
  replace_once(html, "@TITLE@", title); // the <title>
  replace_once(html, "@TITLE@", title); // the heading
  replace_once(html, "@GENERATOR@", std::string("vitrail ") + version);

  WindowPage page;
  page.info = Json::object();
  page.info.set("page_bytes", static_cast<long long>(html.size()));
  page.info.set("texture_png_bytes", static_cast<long long>(texture_bytes));
  if (sun.type() != Json::Type::null) page.info.set("sun", sun);
  if (floor_info.type() != Json::Type::null) page.info.set("floor_view", floor_info);
  page.html = std::move(html);
  return page;
}

} // namespace vitrail
