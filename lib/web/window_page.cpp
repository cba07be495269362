#include "web/window_page.hpp"

#include "core/version.hpp"
#include "core/xml_escape.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "room/light_pool.hpp"
#include "room/room_geometry.hpp"
#include "web/page_spectra.hpp"
#include "web/page_template.hpp"
#include "web/page_textures.hpp"
#include "web/sun_table.hpp"

#include <algorithm>
#include <cctype>

namespace vitrail {
namespace {

// The page's floor view is a preview drawn at every frame: no more pixels than this along its
// longer side, whatever --floor-px asks of the file.
constexpr int page_floor_px = 640;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A title in the page: '@' too, which would otherwise read as a placeholder of the template.
std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : xml_escape(s)) o += c == '@' ? std::string("&#64;") : std::string(1, c);
  return o;
}

// JSON inside a <script> element: no '<' at all ("</script" would end the element early, and
// "<!--<script" would keep it from ending), as \u003c, the same JSON (it can only be in a string).
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

void replace_once(std::string& text, const std::string& key, const std::string& value) {
  const auto pos = text.find(key);
  if (pos != std::string::npos) text.replace(pos, key.size(), value);
}

// What the page sets itself, or what does not change the frame: left out of the options that
// its command line repeats.
bool page_controls(const std::string& name) {
  static const char* const names[] = {"light-dir", "light-pos", "light-color", "light-intensity", "sky", "eye",
                                      "view-dir", "exposure", "tonemap", "grisaille", "format", "bit-depth",
                                      "quality", "backend", "floor", "scene", "lat", "lon", "date", "tz",
                                      "utc-offset", "facing", "sun-color", "save-map", "preview", "pattern",
                                      "cut-list", "light-spectrum", "model", "json", "quiet", "config", "threads", "jobs", "shard"};
  return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

// The options given that the page cannot change, as arguments: with them, the page's command
// line renders its frame from the same input.
Json fixed_arguments(const Params& params, unsigned command_bit) {
  const Params defaults = default_params();
  Json args = Json::array();
  for (const ParamDef& d : param_table()) {
    if (!(d.commands & command_bit) || !d.recorded || page_controls(d.name)) continue;
    const auto v = param_text(params, d);
    if (!v || v == param_text(defaults, d)) continue;
    if (d.type == ParamType::flag) {
      if (*v == "true") args.push(std::string("--") + d.name);
      continue;
    }
    args.push(std::string("--") + d.name);
    args.push(*v);
  }
  return args;
}

Json floats(const float* v, int n) {
  Json a = Json::array();
  for (int i = 0; i < n; ++i) a.push(v[i]);
  return a;
}

// PhysicalConstants as the page uploads them: the band arrays flattened.
Json physical_json(const PhysicalConstants& pc) {
  Json j = Json::object();
  j.set("light_weight", floats(&pc.light_weight[0].x, 3 * glsl::VT_BANDS));
  j.set("sky_weight", floats(&pc.sky_weight[0].x, 3 * glsl::VT_BANDS));
  j.set("lambda", floats(pc.lambda, glsl::VT_BANDS));
  j.set("diffusion", pc.diffusion);
  j.set("lobe_n", pc.lobe_n);
  return j;
}

// Each lit frame of the sun table gets the band weights of the sun's spectrum at its
// elevation (lib/sequence lights the physical model so); an unlit frame sends no direct
// light, and keeps the dragged light's weights.
SunRowDecorator sun_spectra(const Params& physical, const FrameGeometry& geometry) {
  return [physical, geometry](const PlannedFrame& f, Json& row) -> Status {
    if (!f.lit) return {};
    Params p = physical;
    p.light.dir = f.light_dir;
    auto mf = make_model_frame(p, geometry, spectral::sun_spectrum_at(f.sun.apparent_elevation_deg, physical.sequence.turbidity));
    if (!mf) return mf.error();
    row.set("light_weight", floats(&mf->physical.light_weight[0].x, 3 * glsl::VT_BANDS));
    return {};
  };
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
    if (q.sun_color == "off")
      return Error::usage("--sun-color", "sets the sun of an interactive window's time of day (-o FILE.html); for "
                                         "images of the sun over a day, use `vitrail sequence`");
    return {};
  }
  if (params.light.pos)
    return Error::usage("--light-pos", "an .html window moves a distant light under the user's hand; give "
                                       "--light-dir for its first frame instead");
  if (params.view.view_dir)
    return Error::usage("--view-dir", "an .html window has an eye in the room; give --eye instead");
  if (params.light.spectrum == "sun")
    return Error::usage("--light-spectrum", "sun cannot light an .html window's dragged light, which keeps one "
                                            "spectrum; its time-of-day slider (--lat, --lon, --date) lights the "
                                            "window with the sun's");
  if (!params.room.scene.empty())
    return Error::usage("--scene", "is not shown by an .html window (it shows --floor); write the scene with "
                                   "-o FILE.png");
  return {};
}

Result<WindowPage> make_window_page(const MapSource& map, const Params& params, const WindowPageInputs& in) {
  const int W = map.width(), H = map.height();
  const PageTextures t = quantise_for_page(map, in.threads);

  // The physical model: the glass colours' spectra, and the light's spectral weights for the
  // dragged light and, below, for each of the sun's frames.  Without the CIE tables the page
  // offers the paper's model alone, and says why.
  Params physical_params = params;
  physical_params.model.model = "physical";
  std::optional<PageSpectra> spectra;
  std::optional<ModelFrame> physical_frame;
  std::string physical_why;
  {
    auto s = page_spectra(t, in.threads);
    auto mf = s ? make_model_frame(physical_params, in.geometry) : Result<ModelFrame>(s.error());
    if (s && mf) {
      spectra = std::move(*s);
      physical_frame = *mf;
    } else {
      const Error e = s ? mf.error() : s.error();
      if (params.model.model == "physical") return e;
      physical_why = e.message;
    }
  }

  Json sun;
  if (wants_sun_table(params)) {
    // --sun-color off keeps the light's own colour and spectrum all day, as in `sequence`.
    const bool sun_spectrum = spectra && params.sequence.sun_color != "off";
    auto table = sun_table(params, sun_spectrum ? sun_spectra(physical_params, in.geometry) : SunRowDecorator{});
    if (!table) return table.error();
    sun = std::move(*table);
  }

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
  light.set("spectrum", params.light.spectrum.empty() ? std::string("d65") : params.light.spectrum);
  data.set("light", std::move(light));
  Json view = Json::object();
  view.set("eye", Json::vec3(f.eye.x, f.eye.y, f.eye.z));
  data.set("view", std::move(view));
  Json model = Json::object();
  model.set("ior", params.model.ior);
  model.set("highlight_exponent", params.model.highlight_exponent);
  model.set("initial", params.model.model.empty() ? std::string("paper") : params.model.model);
  data.set("model", std::move(model));

  std::string spectra_html;
  Json physical_data;
  if (spectra) {
    auto index_png = encode_png_rgb(spectra->index, W, H, in.input_name);
    if (!index_png) return index_png.error();
    texture_bytes += index_png->size();
    const std::string palette(reinterpret_cast<const char*>(spectra->palette.data()),
                              spectra->palette.size() * sizeof(float)); // little-endian float32, as JS reads it
    spectra_html = "<img id=\"vt-tex-index\" hidden alt=\"\" src=\"data:image/png;base64," + base64(*index_png) +
                   "\">\n<script type=\"text/plain\" id=\"vt-palette\">" + base64(palette) + "</script>";
    physical_data = physical_json(physical_frame->physical);
    physical_data.set("entries", spectra->entries);
    Json palette_size = Json::array();
    palette_size.push(spectra->palette_width);
    palette_size.push(spectra->palette_height);
    physical_data.set("palette_size", std::move(palette_size));
  }
  data.set("physical", physical_data);
  Json models = Json::array();
  Json paper = Json::object();
  paper.set("name", "paper");
  paper.set("label", "paper (Kim, Ming & Kim)");
  paper.set("available", true);
  models.push(std::move(paper));
  Json physical = Json::object();
  physical.set("name", "physical");
  physical.set("label", "physical (spectral slab)");
  physical.set("available", physical_why.empty());
  if (!physical_why.empty()) physical.set("why", physical_why);
  models.push(std::move(physical));
  data.set("models", std::move(models));
  Json output = Json::object();
  output.set("exposure", params.output.exposure);
  output.set("tonemap", params.output.tonemap);
  data.set("output", std::move(output));
  Json m = Json::object();
  m.set("has_paint", map.has_paint);
  m.set("paint_on", params.map.grisaille != "off");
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

  // From the template's end to its start: nothing a value brings in (a file name in the
  // data, say) can be taken for a placeholder still to come, which all lie before it.
  std::string html = web::window_page_template();
  replace_once(html, "@SPECTRA@", spectra_html);
  for (int k = 2; k >= 0; --k) replace_once(html, textures[k].first, encoded[k]);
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
