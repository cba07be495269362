// What a day of frames becomes besides the frames: a contact sheet (a grid of all frames with
// their times) and an animation (.mp4 through OpenCV's video writer, or an animated .gif).
// Both are built from the frame files on disk, so they work after --resume and after the
// shards of a day were rendered on different machines.
#pragma once

#include "core/log.hpp"
#include "core/result.hpp"
#include "params/params.hpp"
#include "sequence/frame_plan.hpp"

#include <string>
#include <vector>

namespace vitrail {

Status check_contact_sheet_path(const std::string& path); // a PNG/JPEG/TIFF/WebP destination
Status check_video_path(const std::string& path);         // .mp4 or .gif

Status write_contact_sheet(const std::vector<PlannedFrame>& frames, const std::string& path, const Params& params,
                           const Log& log);
Status write_video(const std::vector<PlannedFrame>& frames, const std::string& path, double fps, const Log& log);

} // namespace vitrail
