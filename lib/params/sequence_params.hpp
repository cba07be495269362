// Parameters of `vitrail sequence` (a window lit by the moving sun) and `vitrail sun`.
// Names, ranges, defaults and help: the table section lib/params/sequence_params.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vitrail {

struct SequenceParams {
  std::optional<double> lat, lon; // --lat (north) --lon (east), degrees
  std::string date;               // --date YYYY-MM-DD (local)
  std::string from, to;           // --from --to HH:MM (local, both included)
  std::string every;              // --every 10m
  std::int64_t max_frames = 2000; // --max-frames: more frames than this is a usage error
  std::string utc_offset;         // --utc-offset +HH:MM
  std::string tz;                 // --tz NAME
  std::string time;               // --time (vitrail sun) YYYY-MM-DDTHH:MM:SS+HH:MM
  std::optional<double> facing;   // --facing: azimuth the window's outside face looks towards
  std::string sun_color;          // --sun-color on|off
  double turbidity = 3;           // --turbidity
  std::string contact_sheet;      // --contact-sheet FILE
  std::string video;              // --video FILE (.mp4, .gif)
  double fps = 12;                // --fps
  bool resume = false;            // --resume
  std::string shard;              // --shard K/N
  std::int64_t jobs = 0;          // --jobs: frames (or inputs) in flight
};

} // namespace vitrail
