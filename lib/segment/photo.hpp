// A photo as segmentation reads it: 8-bit sRGB, three channels, interleaved RGB.  Grey,
// 16-bit, float, alpha and CMYK inputs are all brought to this one form.
#pragma once

#include "core/result.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vitrail {

struct Photo {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; // width*height*3, sRGB-encoded, rows top to bottom, upright
  // The EXIF orientation found in the file (1 to 8; 1 when it has none), already applied to
  // `rgb` as image viewers do: a phone photo taken upright comes out upright.
  int orientation = 1;
};

// What was done for an EXIF orientation ("none" for 1), for the metadata and --json.
const char* orientation_applied(int orientation);

struct PhotoLimits {
  std::int64_t max_pixels = 100000000; // checked from the header, before decoding
  int min_width = 1, min_height = 1;   // smaller photos are refused with this reason
  std::string too_small_reason;
};

// Reads any image OIIO reads ('-' for standard input is resolved by the caller).  Alpha is
// composited over white (clear glass), CMYK converted, float data taken as linear, the EXIF
// orientation applied.  A float photo with a NaN or infinite sample in a channel it uses is
// refused, naming the channel and the first such pixel (in the file's own coordinates).
Result<Photo> read_photo(const std::string& path, const PhotoLimits& limits);

// Only the size, from the header, as read_photo returns it (width and height swapped for an
// orientation that turns the photo): lets the caller derive size-dependent limits first.
Result<std::pair<int, int>> photo_size(const std::string& path);

} // namespace vitrail
