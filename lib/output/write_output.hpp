// Writes a rendered image: encodes it (exposure, tone map, sRGB, quantisation) and stores it
// atomically with its metadata (parameters, version, back end) where the format keeps any.
#pragma once

#include "core/atomic_file.hpp"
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
  // When set, the written file is not renamed into place but added here, for the caller to
  // commit with the other outputs of the same job (core/atomic_file.hpp).
  PendingFiles* defer_commit = nullptr;
};

// path "-" writes the encoded file to standard output.
Status write_output(const LinearRGB& image, const std::string& path, const WriteOptions& options);

} // namespace vitrail
