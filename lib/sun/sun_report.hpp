// `vitrail sun`: where the sun is at an instant, and with --facing where its light comes
// from in the window's frame.
#pragma once

#include "core/json.hpp"
#include "core/result.hpp"
#include "params/params.hpp"

namespace vitrail {

// Fields (docs/command-line.md): time, latitude_deg, longitude_deg, azimuth_deg,
// elevation_deg, zenith_deg (geometric), apparent_elevation_deg, declination_deg,
// equation_of_time_min, sun_cct_k and sun_relative_luminance (direct beam, --turbidity),
// and with --facing: facing_deg, light_dir [x, y, z], lit.
Result<Json> sun_report(const Params& params);

} // namespace vitrail
