// Which frames a time-of-day sequence has (docs/geometry.md, docs/command-line.md): local
// times from --from to --to, both included, every --every, each with the sun's position, the
// light direction in the window's frame and the sun's colour; their output paths from the
// '%04d' template.
#pragma once

#include "core/json.hpp"
#include "core/result.hpp"
#include "params/params.hpp"
#include "sun/solar_position.hpp"
#include "sun/sun_light.hpp"

#include <string>
#include <vector>

namespace vitrail {

struct PlannedFrame {
  int index = 0;          // from 0, what %04d becomes
  LocalTime time;         // local, at --utc-offset or in --tz's zone (its offset then)
  SunPosition sun;
  Vec3 light_dir;         // L in the window's frame (apparent position)
  bool lit = false;       // sun above the horizon and in front of the window's outside face
  SunLight light;         // colour and strength of the direct sun (white when --sun-color off)
  std::string path;       // the output file
};

// Checks a printf-like template with exactly one integer conversion (%d, %4d, %04d; %% for a
// percent sign) and expands it.  Errors name -o.
Status check_frame_template(const std::string& pattern);
std::string expand_frame_template(const std::string& pattern, int index);

struct Shard {
  int k = 0, n = 1;
};
Result<Shard> parse_shard(const std::string& text); // "" -> 0/1

// Every frame of the day (the shard filter is applied by the caller, so indices stay global).
Result<std::vector<PlannedFrame>> plan_frames(const Params& params, const std::string& out_pattern);

// The frame's sun, as --json and metadata report it.
Json planned_frame_json(const PlannedFrame& f);

} // namespace vitrail
