// Writes a rendered image: encodes it (exposure, tone map, sRGB, quantisation) and stores it
// atomically with its metadata (parameters, version, back end) where the format keeps any.
#pragma once

#include "core/planes.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "output/encode.hpp"
#include "output/output_format.hpp"

#include <string>

namespace vitrail {

struct WriteOptions {
  OutputFormat format;
  EncodeOptions encode;
  int quality = 92;      // JPEG and WebP
  Attributes metadata;   // stored as string attributes (vitrail:*, Software, ImageDescription)
};

// path "-" writes the encoded file to standard output.
Status write_output(const LinearRGB& image, const std::string& path, const WriteOptions& options);

} // namespace vitrail
