// Output formats and sample types (docs/command-line.md).
#pragma once

#include "core/result.hpp"

#include <string>

namespace vitrail {

enum class SampleType { u8, u16, f16, f32 };

struct OutputFormat {
  std::string name;      // --format value: png, jpg, tif, exr, webp, hdr
  std::string oiio_name; // OpenImageIO's format name
  SampleType sample = SampleType::u8;
  bool is_float() const { return sample == SampleType::f16 || sample == SampleType::f32; }
};

// Resolves the format from --format (or else the path's extension) and --bit-depth.
// Usage errors name -o, --format or --bit-depth.
Result<OutputFormat> resolve_output_format(const std::string& path, const std::string& format,
                                           const std::string& bit_depth);

std::string sample_type_name(SampleType t);

// The --format name that a path's extension names (png, jpg, tif, exr, webp, hdr), or "".
std::string format_named_by(const std::string& path);

// A map source is always OpenEXR: a path whose extension names another format (`segment -o
// map.png`) is a usage error naming `option` (design.md section 7).
Status check_map_extension(const std::string& option, const std::string& path);

} // namespace vitrail
