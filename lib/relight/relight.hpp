// `vitrail relight`: map source in, lit window out.  The whole job, as the CLI runs it:
// check the output can be written, read and prepare the map, pick the back end, render,
// encode, write atomically with metadata, and report what was done as JSON.
#pragma once

#include "core/json.hpp"
#include "core/log.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "output/write_output.hpp"
#include "params/params.hpp"
#include "relight/frame.hpp"
#include "relight/prepared_map.hpp"

#include <string>

namespace vitrail {

// Map-level settings resolved from the options and the map's header (command line wins).
struct MapSettings {
  double ref_thickness_mm = 3;
  double window_width_m = 1;
};
MapSettings resolve_map_settings(const Params& params, const MapSource& map);

MapReadOptions map_read_options(const Params& params);

// Resolves and checks everything about the output before any work is done.
// `template_folders`: the path is a sequence's frame, whose folders are made before the first
// frame is written (design.md section 4), so they need not exist yet.
Result<WriteOptions> output_options(const Params& params, const std::string& out_path, bool template_folders = false);

// output_options, or for an interactive window (-o FILE.html, lib/web) the page's: what relight
// and render write.  Also refuses what only a page takes for an image, and the reverse.
Result<WriteOptions> lit_output_options(const Params& params, const std::string& out_path);

// Metadata stored in every output: version, command, back end, parameters, frame.
Attributes output_metadata(const std::string& command, const std::string& backend,
                           const Params& params, unsigned command_bit, const Json& frame,
                           const std::string& input, bool with_segmentation = true);

Result<Json> relight_file(const std::string& map_path, const std::string& out_path,
                          const Params& params, const Log& log);

// The part of relight_file after the map is in memory; `render` uses it too.  `timings`
// holds the stages already run (reading, segmenting); the rest are appended.
Result<Json> relight_map(const MapSource& map, const std::string& input_name,
                         const std::string& out_path, const Params& params, const Log& log,
                         const std::string& command, unsigned command_bit,
                         Json timings = Json::object());
// The same, taking the map: it is released once prepared, before rendering (less memory).
Result<Json> relight_map(MapSource&& map, const std::string& input_name,
                         const std::string& out_path, const Params& params, const Log& log,
                         const std::string& command, unsigned command_bit,
                         Json timings = Json::object());

} // namespace vitrail
