// Every user-settable parameter of vitrail, as plain values.  What each one means, its
// type, range, default and help text live in one table (param_table.hpp); this struct is
// only where the parsed values land.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "params/room_params.hpp"
#include "params/segment_params.hpp"
#include "params/sequence_params.hpp"
#include "params/vec3.hpp"

namespace vitrail {

struct LightParams {
  std::optional<Vec3> dir;   // --light-dir (towards the light), or
  std::optional<Vec3> pos;   // --light-pos (metres)
  Vec3 color;                // --light-color, linear
  double intensity = 1;      // --light-intensity E
  Vec3 sky;                  // --sky: radiance of the sky behind the window (0: none)
  std::string spectrum;      // --light-spectrum (physical model)
  double cct_kelvin = 6504;  // --light-cct (blackbody)
};

struct ViewParams {
  std::optional<Vec3> eye;      // --eye (metres, z > 0), or
  std::optional<Vec3> view_dir; // --view-dir (towards the viewer, z > 0)
};

struct ModelParams {
  std::string model;                         // --model
  double ior = 1.5;                          // --ior
  double highlight_exponent = 20;            // --highlight-exponent
  double diffusion = 0.5;                    // --diffusion (physical model)
  std::optional<double> ref_thickness_mm;    // --ref-thickness (else the map's header, else 3)
};

struct MapInputParams {
  std::optional<double> lead_threshold;   // --lead-threshold (painted maps)
  std::optional<double> window_width_m;   // --window-width (else the map's header, else 1)
  std::int64_t max_pixels = 0;            // --max-pixels
  std::string grisaille;                  // --grisaille on|off: show the map's paint channel
};

struct OutputParams {
  double exposure = 0;       // --exposure EV
  std::string tonemap;       // --tonemap
  std::string format;        // --format (else from the extension)
  std::string bit_depth;     // --bit-depth
  std::int64_t quality = 0;  // --quality (JPEG, WebP)
};

struct RunParams {
  std::string backend;      // --backend
  std::int64_t threads = 0; // --threads
  bool json = false;        // --json
  bool quiet = false;       // --quiet
  std::string config;       // --config FILE (TOML), applied under the command line
  // The options a --config file set and the command line did not: where one cannot apply to
  // a command's output, it is ignored, not refused (issue 22, item 3; apps/vitrail/cli.cpp).
  std::vector<std::string> from_config; // names without dashes
};

struct Params {
  SegmentParams segment;
  SequenceParams sequence;
  RoomParams room;
  LightParams light;
  ViewParams view;
  ModelParams model;
  MapInputParams map;
  OutputParams output;
  RunParams run;
};

} // namespace vitrail
