// --resume: a frame on disk is complete when its metadata carries the key of the frame that
// would be rendered now.  Files are written atomically, so a file that exists is whole; the
// key says it was made from the same map, parameters, time and version.
#pragma once

#include "mapsource/map_source.hpp"
#include "output/output_format.hpp"
#include "params/params.hpp"
#include "sequence/frame_plan.hpp"

#include <string>

namespace vitrail {

// Everything but the frame's time that decides a frame's pixels and encoding: the map's
// content, the parameters (not those that only choose which frames exist, like --to, nor
// those that only steer the run, nor those the frames' `format` ignores: --quality but for
// JPEG and WebP, --tonemap for float frames), the program's version.
std::string sequence_base_key(const Params& params, const MapSource& map, const OutputFormat& format);

// 16 hex digits (FNV-1a 64) of the base key and the frame's time and sun.
std::string frame_key(const std::string& base_key, const PlannedFrame& frame);

// True when `path` is an image whose vitrail:frame_key (or, for formats without custom
// attributes, its description) holds `key`.
bool frame_is_complete(const std::string& path, const std::string& key);

} // namespace vitrail
