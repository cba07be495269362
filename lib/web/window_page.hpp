// `relight MAP -o window.html` (and `render`): one self-contained HTML file that holds the map
// as three PNG textures (page_textures.hpp), a WebGL2 renderer of the model assembled from
// lib/model/*.glsl at build time (page_template.hpp), the frame the command line gave, the
// sun over the day when a place and date were given (sun_table.hpp), and the floor's light
// pool when --floor was given.  No network, no external file: the page forbids both.
#pragma once

#include "core/json.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "params/params.hpp"
#include "relight/frame.hpp"

#include <string>

namespace vitrail {

bool is_window_page_path(const std::string& path); // .html or .htm

// Options that only a page takes (--lat, --lon, --date, --tz, --utc-offset, --facing) given
// for another output, and options a page cannot show (--light-pos, --view-dir, --model
// physical): usage errors naming the option.
Status check_window_page_options(const Params& params, bool page);

struct WindowPageInputs {
  std::string input_name;   // the map (or photo) it was made from, for its command line
  std::string command;      // relight or render
  unsigned command_bit = 0; // for the recorded parameters
  double ref_thickness_mm = 3;
  FrameGeometry geometry;   // the window's size in pixels and metres
  FrameConstants frame;     // the first frame (from the options)
  int threads = 0;
};

struct WindowPage {
  std::string html;
  Json info; // for --json: bytes, texture bytes, sun frames, floor
};

// Everything the page needs of the map is taken here: call it before the map is released.
Result<WindowPage> make_window_page(const MapSource& map, const Params& params, const WindowPageInputs& in);

} // namespace vitrail
