// The sun over one day for the browser window's time-of-day slider: vitrail's own solar code
// (lib/sun, through the frames a `sequence` would plan) evaluated by the CLI, so the page
// needs no second implementation of it.
#pragma once

#include "core/json.hpp"
#include "core/result.hpp"
#include "params/params.hpp"
#include "sequence/frame_plan.hpp"

#include <functional>

namespace vitrail {

// True when any of --lat, --lon, --date, --tz, --utc-offset or --facing was given.
bool wants_sun_table(const Params& params);

// Every `every_minutes` from midnight to midnight of --date, the frames between the end of
// morning and the start of evening civil twilight (apparent elevation above -6 degrees): local
// time, the sun's position, the light direction in the window's frame, the sun's colour and
// strength (0 when it cannot reach the outside face) and the sky's daylight fraction.
// `decorate` may add to each frame's row (the physical model's spectral weights).
// Usage errors name the option (--lat, --lon, --date, --tz/--utc-offset).
using SunRowDecorator = std::function<Status(const PlannedFrame& frame, Json& row)>;
Result<Json> sun_table(const Params& params, const SunRowDecorator& decorate = {}, int every_minutes = 5);

} // namespace vitrail
