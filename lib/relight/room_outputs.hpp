// The room behind the lit window (issue 7): the light pool on the floor (--floor) and the
// room seen from an eye (--scene), computed from the same frame as the window and written
// with the same output options.  relight, render and sequence all call this.
#pragma once

#include "backend/backend.hpp"
#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "core/result.hpp"
#include "output/output_format.hpp"
#include "params/params.hpp"
#include "relight/model_frame.hpp"
#include "relight/prepared_map.hpp"

#include <string>

namespace vitrail {

bool wants_room(const Params& params);

// Before any work: the paths can be written, in a format that is known, and no two outputs
// (the window's -o included, when given) are the same file.  Errors name the option or the
// file.  The pool and the scene take their format from their own extension (--format is
// -o's) and the other output options (--bit-depth, --exposure, --tonemap) from the window's.
Status check_room_paths(const Params& params, const std::string& floor_path, const std::string& scene_path,
                        const std::string& main_path = "", bool template_folders = false);
Result<OutputFormat> room_output_format(const Params& params, const std::string& path);
// Once the window's size is known: the room and the camera resolve too.
Status check_room_outputs(const Params& params, const std::string& floor_path, const std::string& scene_path,
                          double window_w_m, double window_h_m);

struct RoomImages {
  LinearRGB floor, scene; // empty when not asked for
  Json info = Json::object(); // pool statistics, room and camera, timings
};

// `backend` holds the map already: the scene's window is the model rendered again with the
// camera as the eye (so it is what that eye sees).
Result<RoomImages> render_room(const Params& params, const PreparedMap& map, const ModelFrame& frame,
                               Backend& backend, int threads);

} // namespace vitrail
