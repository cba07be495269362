// What the fuzzers (tests/fuzz/*_fuzzer.cpp) and the regression test
// (tests/unit/fuzz_regressions_test.cpp) check for one input: the same code path and the same
// properties, so a crash found by fuzzing stays fixed in the ordinary test suite.
//
// Each check returns "" when the input was handled cleanly, else what went wrong.  Memory
// errors, leaks and undefined behaviour are the sanitizers' to report; these checks add the
// contract: a refusal is one clean Error of the right kind naming its subject, and what is
// accepted satisfies the documented invariants.
#pragma once

#include "mapsource/map_source.hpp"
#include "params/config_file.hpp"
#include "params/param_table.hpp"
#include "support/param_text.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace vitrail::fuzz {

// Small enough that huge headers are refused before decoding and that every accepted input
// decodes quickly.
constexpr std::int64_t map_max_pixels = std::int64_t(1) << 20;

inline std::string check_error(const Error& e, ErrorKind kind, const std::string& subject) {
  const std::string what = e.what();
  if (e.kind != kind) return "wrong error kind: " + what;
  if (e.message.empty()) return "empty error message";
  if (what.find('\n') != std::string::npos || what.find('\r') != std::string::npos)
    return "error is not one line: " + what;
  if (!subject.empty() && e.subject.rfind(subject, 0) != 0)
    return "error does not name '" + subject + "': " + what;
  return "";
}

// The file at `path` as a map source.  `must_fail`: the input is a known-bad regression case,
// so it must be refused.
inline std::string check_map_source_file(const std::string& path, bool must_fail = false) {
  MapReadOptions options;
  options.max_pixels = map_max_pixels;
  options.lead_threshold = 0.05; // exercises the painted-map lead rule too
  options.threads = 1;
  auto map = read_map_source(path, options);
  if (!map) return check_error(map.error(), ErrorKind::input, path);
  if (must_fail) return "accepted a known-bad input";
  const int W = map->width(), H = map->height();
  if (W <= 0 || H <= 0 || std::int64_t(W) * H > map_max_pixels) return "bad size";
  if (map->planes.channels() != map_channel_count) return "wrong channel count";
  const std::size_t n = map->planes.pixels();
  for (std::size_t i = 0; i < n; ++i) {
    float v[map_channel_count];
    for (int c = 0; c < map_channel_count; ++c) v[c] = map->planes.plane(c)[i];
    for (int c = 0; c < map_channel_count; ++c)
      if (!std::isfinite(v[c])) return std::string("non-finite ") + map_channel_names[c];
    for (int c : {ch_r, ch_g, ch_b, ch_a})
      if (v[c] < 0.0f || v[c] > 1.0f) return std::string(map_channel_names[c]) + " outside [0,1]";
    if (v[ch_thickness] < 0.0f || v[ch_thickness] > 1000.0f) return "thickness outside [0,1000]";
    const double len = std::sqrt(double(v[ch_nx]) * v[ch_nx] + double(v[ch_ny]) * v[ch_ny] +
                                 double(v[ch_nz]) * v[ch_nz]);
    if (std::fabs(len - 1.0) > 1e-3 || !(v[ch_nz] > 0.0f)) return "normal not unit or not into the room";
  }
  if (map->ref_thickness_mm && !(*map->ref_thickness_mm > 0)) return "ref thickness <= 0";
  if (map->window_width_m && !(*map->window_width_m > 0)) return "window width <= 0";
  return "";
}

// `text` as the value of every option in the table; what is accepted must print back (as
// param_text) to a text that is accepted again and prints the same.
inline const Params& defaults() {
  static const Params p = default_params();
  return p;
}

inline std::string check_option_text(std::string_view text) {
  for (const ParamDef& def : param_table()) {
    Params p = defaults();
    const Status s = set_param(p, def, text);
    const std::string name = std::string("--") + def.name;
    if (!s) {
      const std::string bad = check_error(s.error(), ErrorKind::usage, name);
      if (!bad.empty()) return bad;
      continue;
    }
    const auto printed = test::param_text(p, def);
    if (!printed) {
      if (def.type == ParamType::flag) return name + ": a flag has no text";
      continue; // an optional left unset cannot come from a successful set (checked below)
    }
    Params q = defaults();
    const Status again = set_param(q, def, *printed);
    if (!again) return name + ": accepted '" + std::string(text) + "' but not its own text '" + *printed + "'";
    if (test::param_text(q, def) != printed) return name + ": text does not round-trip: " + *printed;
    (void)param_json(p, def).dump();
  }
  if (const auto v = parse_vec3(text))
    if (!std::isfinite(v->x) || !std::isfinite(v->y) || !std::isfinite(v->z))
      return "parse_vec3 accepted a non-finite vector";
  return "";
}

// The file at `path` as a --config file, for every command.
inline std::string check_config_file(const std::string& path) {
  constexpr std::pair<unsigned, const char*> commands[] = {{cmd_segment, "segment"},
                                                           {cmd_relight, "relight"},
                                                           {cmd_render, "render"},
                                                           {cmd_sequence, "sequence"},
                                                           {cmd_sun, "sun"}};
  for (const auto& [bit, name] : commands) {
    auto values = read_config_file(path, bit, name);
    if (!values) {
      const Error& e = values.error();
      const std::string bad = check_error(e, e.kind == ErrorKind::input ? ErrorKind::input : ErrorKind::usage, path);
      if (!bad.empty()) return bad;
      continue;
    }
    // What the file gives must be accepted again, in order, by the option it names.
    Params p = defaults();
    for (const ConfigValue& v : *values) {
      if (!(v.def->commands & bit)) return std::string("--") + v.def->name + " is not an option of " + name;
      if (v.line < 1) return "bad line number";
      if (!set_param(p, *v.def, v.text)) return std::string("--") + v.def->name + ": returned text not accepted";
    }
  }
  return "";
}

} // namespace vitrail::fuzz
