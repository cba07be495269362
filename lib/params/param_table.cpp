// The parameter table itself: the light, view, model, map, output and run sections, the
// table assembled from every section (segment_params.cpp, sequence_params.cpp and
// room_params.cpp hold theirs), lookup and defaults.  Parsing and validating values:
// param_values.cpp; help text and JSON: param_report.cpp.
#include "params/param_table.hpp"

#include <cstdio>
#include <variant>

namespace vitrail {
namespace {

const char* nonzero(const Vec3& v) {
  return (v.x == 0 && v.y == 0 && v.z == 0) ? "the vector must not be zero" : nullptr;
}
const char* in_room(const Vec3& v) {
  if (!(v.z > 0)) return "must lie in the room, in front of the window (z > 0)";
  return nullptr;
}
const char* towards_room(const Vec3& v) {
  if (nonzero(v)) return nonzero(v);
  if (!(v.z > 0)) return "must point into the room (z > 0): the viewer is in front of the window";
  return nullptr;
}
const char* off_window_plane(const Vec3& v) {
  if (v.z == 0) return "must not lie in the window's plane (z = 0)";
  return nullptr;
}
const char* colour(const Vec3& v) {
  if (v.x < 0 || v.y < 0 || v.z < 0) return "colour components must be >= 0";
  return nullptr;
}

// A window width out of its range is most often centimetres or millimetres typed for metres.
std::string window_width_hint(double v) {
  if (!(v > 20)) return v < 0.05 && v > 0 ? "is in metres: a window " + format_for_people(v * 1000, 1) +
                                              " mm wide holds no piece of glass" : "";
  const double metres = v <= 200 ? v / 100 : v / 1000; // centimetres up to 2 m, else millimetres
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", metres);
  return "is in metres, and no window is " + format_for_people(v, 0) + " m wide: did you mean " + buf + "?";
}

// The lighting, output and run sections of the table.  Order is the order of --help and of
// --json's "params" object.
void add_relight_params(std::vector<ParamDef>& t) {
  auto add = [&](ParamDef d) { t.push_back(d); };

  // ---- light ---------------------------------------------------------------------------
  add({"light-dir", ParamType::vec3, cmd_relight | cmd_render, "Light", "0.3,0.45,-1",
       "direction from the window towards a distant light, x,y,z (normalised; the sun is "
       "outside, so z < 0 lights the window); used unless --light-pos is given",
       unbounded_lo, unbounded_hi, nullptr, nonzero,
       +[](Params& p) -> std::optional<Vec3>& { return p.light.dir; }});
  add({"light-pos", ParamType::vec3, cmd_relight | cmd_render, "Light", nullptr,
       "position of a point light in metres, x,y,z (window centre at the origin); irradiance "
       "falls off as 1/r^2",
       unbounded_lo, unbounded_hi, nullptr, off_window_plane,
       +[](Params& p) -> std::optional<Vec3>& { return p.light.pos; }});
  add({"light-color", ParamType::vec3, cmd_lighting, "Light", "1,1,1",
       "linear RGB colour of the light", unbounded_lo, unbounded_hi, nullptr, colour,
       +[](Params& p) -> Vec3& { return p.light.color; }});
  add({"light-intensity", ParamType::real, cmd_lighting, "Light", "1",
       "light intensity E (a multiplier on the light colour)", 0, 1e6, nullptr, nullptr,
       +[](Params& p) -> double& { return p.light.intensity; }});

  add({"sky", ParamType::vec3, cmd_lighting, "Light", "0,0,0",
       "linear RGB radiance of the sky seen through the glass (an extension outside the paper "
       "model; 0 = none). In sequences it follows the sun's elevation from twilight to day",
       unbounded_lo, unbounded_hi, nullptr, colour, +[](Params& p) -> Vec3& { return p.light.sky; }});

  add({"light-spectrum", ParamType::choice, cmd_lighting, "Light", "d65",
       "physical model: the light's spectrum: CIE daylight d65, d50, d55, d93, CIE a "
       "(tungsten), blackbody (at --light-cct) or sun (the direct sun at the elevation of the "
       "light's direction, --turbidity); sequences use the sun unless --sun-color off",
       unbounded_lo, unbounded_hi, "d65|d50|d55|d93|a|blackbody|sun", nullptr,
       +[](Params& p) -> std::string& { return p.light.spectrum; }});
  add({"light-cct", ParamType::real, cmd_lighting, "Light", "6504",
       "colour temperature in kelvin of --light-spectrum blackbody", 1000, 40000, nullptr, nullptr,
       +[](Params& p) -> double& { return p.light.cct_kelvin; }});

  // ---- view ----------------------------------------------------------------------------
  add({"eye", ParamType::vec3, cmd_lighting, "View", nullptr,
       "eye position in metres, x,y,z with z > 0 (perspective); default 0,0,1.5*max(w,h)",
       unbounded_lo, unbounded_hi, nullptr, in_room,
       +[](Params& p) -> std::optional<Vec3>& { return p.view.eye; }});
  add({"view-dir", ParamType::vec3, cmd_lighting, "View", nullptr,
       "one direction towards a distant viewer for all pixels, x,y,z with z > 0 (instead of "
       "--eye)",
       unbounded_lo, unbounded_hi, nullptr, towards_room,
       +[](Params& p) -> std::optional<Vec3>& { return p.view.view_dir; }});

  // ---- glass and model -----------------------------------------------------------------
  add({"model", ParamType::choice, cmd_lighting, "Model", "paper",
       "illumination model: paper (Kim, Ming & Kim, eq. 1-9, as docs/models.md defines it) or "
       "physical (the whole slab with Fresnel per polarisation and every internal reflection, "
       "spectral absorption under --light-spectrum, a diffusing surface lobe)",
       unbounded_lo, unbounded_hi, "paper|physical", nullptr,
       +[](Params& p) -> std::string& { return p.model.model; }});
  add({"ior", ParamType::real, cmd_lighting, "Model", "1.5",
       "index of refraction of the glass (eta)", 1, 4, nullptr, nullptr,
       +[](Params& p) -> double& { return p.model.ior; }});
  add({"highlight-exponent", ParamType::real, cmd_lighting, "Model", "20",
       "exponent n of the highlight term max(0,-V.L)^n", 0, 1e4, nullptr, nullptr,
       +[](Params& p) -> double& { return p.model.highlight_exponent; }});
  add({"diffusion", ParamType::real, cmd_lighting, "Model", "0.5",
       "physical model: fraction of the transmitted light the glass spreads evenly (Lambertian); "
       "the rest leaves in a lobe of exponent --highlight-exponent around the light's direction",
       0, 1, nullptr, nullptr, +[](Params& p) -> double& { return p.model.diffusion; }});
  add({"ref-thickness", ParamType::real, cmd_lighting, "Model", nullptr,
       "reference thickness d_ref in mm at which glass transmits its map colour; default "
       "the map's vitrail:ref_thickness_mm, else 3",
       1e-3, 1e3, nullptr, nullptr,
       +[](Params& p) -> std::optional<double>& { return p.model.ref_thickness_mm; }});

  // ---- map source ----------------------------------------------------------------------
  add({"window-width", ParamType::real, cmd_lighting | cmd_segment, "Map", nullptr,
       "window width w in metres (height follows the image's aspect); segment and render write it "
       "into the map (vitrail:window_width_m) and make the window physical: its came is real "
       "(4.8 mm unless --lead-mm says), and the pieces it holds follow from its size; default the "
       "map's, else 1",
       0.05, 20, nullptr, nullptr, +[](Params& p) -> std::optional<double>& { return p.map.window_width_m; },
       true, nullptr, window_width_hint});
  add({"lead-threshold", ParamType::real, cmd_relight | cmd_sequence, "Map", nullptr,
       "for a painted map without alpha: pixels with max(R,G,B) <= t (encoded 0..1) are lead",
       0, 1, nullptr, nullptr,
       +[](Params& p) -> std::optional<double>& { return p.map.lead_threshold; }});
  add({"grisaille", ParamType::choice, cmd_lighting, "Map", "on",
       "show the vitreous paint of the map's paint channel (on), or relight the glass as if it were "
       "unpainted (off)",
       unbounded_lo, unbounded_hi, "on|off", nullptr, +[](Params& p) -> std::string& { return p.map.grisaille; }});
  add({"max-pixels", ParamType::integer, cmd_all & ~cmd_sun, "Map", "100000000",
       "refuse inputs with more pixels than this, before decoding them", 1, 4e9, nullptr,
       nullptr, +[](Params& p) -> std::int64_t& { return p.map.max_pixels; }});

  // ---- output --------------------------------------------------------------------------
  add({"exposure", ParamType::real, cmd_lighting, "Output", "0",
       "exposure in EV: output = radiance * 2^EV", -30, 30, nullptr, nullptr,
       +[](Params& p) -> double& { return p.output.exposure; }});
  add({"tonemap", ParamType::choice, cmd_lighting, "Output", "soft",
       "tone map for 8- and 16-bit outputs: soft is the identity up to 0.8, then rolls off "
       "towards 1 so highlights keep their gradation (code 250 only above 1.49); none clamps to [0,1]; reinhard x/(1+x); aces "
       "(Narkowicz's ACES filmic fit)",
       unbounded_lo, unbounded_hi, "soft|none|reinhard|aces", nullptr,
       +[](Params& p) -> std::string& { return p.output.tonemap; }});
  add({"format", ParamType::choice, cmd_lighting, "Output", nullptr,
       "output format; default from the output's extension (required with -o -)",
       unbounded_lo, unbounded_hi, "png|jpg|tif|exr|webp|hdr", nullptr,
       +[](Params& p) -> std::string& { return p.output.format; }});
  add({"bit-depth", ParamType::choice, cmd_lighting, "Output", "auto",
       "sample type: auto (8 for PNG/JPEG/WebP, 16 for TIFF, float for EXR/HDR), 8, 16, "
       "half or float",
       unbounded_lo, unbounded_hi, "auto|8|16|half|float", nullptr,
       +[](Params& p) -> std::string& { return p.output.bit_depth; }});
  add({"quality", ParamType::integer, cmd_lighting, "Output", "92",
       "JPEG and WebP quality", 1, 100, nullptr, nullptr,
       +[](Params& p) -> std::int64_t& { return p.output.quality; }});

}

void add_run_params(std::vector<ParamDef>& t) {
  auto add = [&](ParamDef d) { t.push_back(d); };
  // ---- run -----------------------------------------------------------------------------
  add({"backend", ParamType::choice, cmd_lighting, "Run", "auto",
       "where the model runs: auto (GL on a GPU through EGL when there is one, else the CPU, "
       "which beats a software rasteriser; says which and why), cpu, gl (OpenGL through OSMesa, "
       "a software rasteriser), egl (OpenGL through EGL: a GPU if there is one, else Mesa's "
       "surfaceless llvmpipe)",
       unbounded_lo, unbounded_hi, "auto|cpu|gl|egl", nullptr,
       +[](Params& p) -> std::string& { return p.run.backend; }});
  add({"threads", ParamType::integer, cmd_all & ~cmd_sun, "Run", "0",
       "worker threads; 0 uses every hardware thread", 0, 1024, nullptr, nullptr,
       +[](Params& p) -> std::int64_t& { return p.run.threads; }});
  t.back().recorded = false;
  add({"config", ParamType::path, cmd_all, "Run", nullptr,
       "read options from a TOML file (keys are option names; [command] tables; the command line "
       "wins)",
       unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.run.config; }});
  t.back().recorded = false;
  add({"json", ParamType::flag, cmd_all, "Run", "false",
       "print JSON Lines on stdout: one JSON object per line, per result, each with its input_index "
       "(read it line by line: the whole output is not one JSON document); messages stay on stderr",
       unbounded_lo,
       unbounded_hi, nullptr, nullptr, +[](Params& p) -> bool& { return p.run.json; }});
  add({"quiet", ParamType::flag, cmd_all, "Run", "false",
       "print nothing on stderr but errors", unbounded_lo, unbounded_hi, nullptr, nullptr,
       +[](Params& p) -> bool& { return p.run.quiet; }});
}

// The table, assembled from its sections (each section declares its entries once).
std::vector<ParamDef> make_table() {
  std::vector<ParamDef> t;
  add_segment_params(t);
  add_relight_params(t);
  add_sequence_params(t);
  add_room_params(t);
  add_run_params(t);
  return t;
}

} // namespace

std::vector<std::string> ParamDef::choice_list() const {
  std::vector<std::string> out;
  if (!choices) return out;
  std::string item;
  for (const char* c = choices;; ++c) {
    if (*c == '|' || *c == 0) {
      out.push_back(item);
      item.clear();
      if (*c == 0) break;
    } else {
      item.push_back(*c);
    }
  }
  return out;
}

const std::vector<ParamDef>& param_table() {
  static const std::vector<ParamDef> table = make_table();
  return table;
}

const ParamDef* find_param(std::string_view name) {
  for (const auto& d : param_table())
    if (name == d.name) return &d;
  return nullptr;
}

Params default_params() {
  Params p;
  for (const auto& def : param_table()) {
    const bool optional = std::holds_alternative<std::optional<double>& (*)(Params&)>(def.at) ||
                          std::holds_alternative<std::optional<Vec3>& (*)(Params&)>(def.at);
    if (def.default_text && !optional) {
      const Status s = set_param(p, def, def.default_text);
      (void)s; // the table's own defaults are checked by the tests (ParamTable.DefaultsValid)
    }
  }
  return p;
}

} // namespace vitrail
