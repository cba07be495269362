// `vitrail sequence`: one map, the sun moving over a day, a frame every few minutes.  The map
// is prepared and handed to the back end once; each frame is one render; encoding and
// writing (the expensive part, PNG compression is single-threaded) run on --jobs writer
// threads while the next frame renders.  Frames already on disk with the same parameters are
// skipped with --resume; --shard K/N renders every N-th frame.
#pragma once

#include "core/json.hpp"
#include "core/log.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "params/params.hpp"

#include <functional>
#include <string>

namespace vitrail {

// `emit` receives one JSON object per frame (written or skipped), in frame order.  Returns the
// summary: frame counts, timings, back end, and the contact sheet and video paths.
Result<Json> run_sequence(const MapSource& map, const std::string& input_name, const std::string& out_pattern,
                          const Params& params, const Log& log, const std::function<void(const Json&)>& emit);

// The whole command: reads the map source, or segments a photo once (--save-map keeps its
// map), then run_sequence().  EXR inputs, and any input with --lead-threshold (a painted
// map), are map sources; other images are photos.
bool sequence_input_is_map(const std::string& input, const Params& params);
Result<Json> sequence_file(const std::string& input, const std::string& out_pattern, const Params& params,
                           const Log& log, const std::function<void(const Json&)>& emit);

// Checks everything about the sequence's options and outputs that can be checked before any
// work (dates, template, folders, extras' formats).
Status check_sequence(const Params& params, const std::string& out_pattern);

} // namespace vitrail
