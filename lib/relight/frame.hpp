// From parameters to the per-frame constants of the model (docs/geometry.md): light and
// eye resolved (defaults, normalisation, exclusive options checked), window size in metres.
#pragma once

#include "core/json.hpp"
#include "core/result.hpp"
#include "model/paper_model.hpp"
#include "params/params.hpp"

namespace vitrail {

struct FrameGeometry {
  int width_px = 0, height_px = 0;
  double width_m = 1, height_m = 1;
};

// Builds the frame for one rendering.  Usage errors name the option.
Result<FrameConstants> make_frame(const Params& params, const FrameGeometry& geometry);

// The resolved light and eye of a frame, for --json and metadata.
Json frame_json(const FrameConstants& frame);

} // namespace vitrail
