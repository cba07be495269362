#include "output/output_format.hpp"

#include <algorithm>
#include <cctype>

namespace vitrail {
namespace {

struct FormatRow {
  const char* name;
  const char* oiio;
  const char* extensions; // space-separated, with the dot
  const char* depths;     // allowed --bit-depth values, the first is the default
};

// What each writer of OIIO 2.4 can store (JPEG and WebP are 8-bit only; HDR is RGBE float).
constexpr FormatRow formats[] = {
    {"png", "png", ".png", "8 16"},
    {"jpg", "jpeg", ".jpg .jpeg", "8"},
    {"tif", "tiff", ".tif .tiff", "16 8 half float"},
    {"exr", "openexr", ".exr", "float half"},
    {"webp", "webp", ".webp", "8"},
    {"hdr", "hdr", ".hdr", "float"},
};

bool word_in(const std::string& word, const char* list) {
  const std::string l = std::string(" ") + list + " ";
  return l.find(" " + word + " ") != std::string::npos;
}

std::string first_word(const char* list) {
  const std::string l = list;
  return l.substr(0, l.find(' '));
}

SampleType to_sample(const std::string& d) {
  if (d == "8") return SampleType::u8;
  if (d == "16") return SampleType::u16;
  if (d == "half") return SampleType::f16;
  return SampleType::f32;
}

} // namespace

std::string sample_type_name(SampleType t) {
  switch (t) {
  case SampleType::u8: return "8";
  case SampleType::u16: return "16";
  case SampleType::f16: return "half";
  case SampleType::f32: return "float";
  }
  return "?";
}

Result<OutputFormat> resolve_output_format(const std::string& path, const std::string& format,
                                           const std::string& bit_depth) {
  const FormatRow* row = nullptr;
  if (!format.empty()) {
    for (const auto& f : formats)
      if (format == f.name) row = &f;
    if (!row) return Error::usage("--format", "unknown format '" + format + "'");
  } else {
    if (path == "-") return Error::usage("--format", "is required when writing to standard output (-o -)");
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    std::string ext = (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                          ? std::string()
                          : path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const auto& f : formats)
      if (!ext.empty() && word_in(ext, f.extensions)) row = &f;
    if (!row)
      return Error::usage(path, ext.empty() ? "has no extension to tell the output format "
                                              "(use .png, .jpg, .tif, .exr, .webp, .hdr or --format)"
                                            : "unknown output extension '" + ext +
                                                  "' (use .png, .jpg, .tif, .exr, .webp, .hdr)");
  }
  OutputFormat out;
  out.name = row->name;
  out.oiio_name = row->oiio;
  const std::string depth = (bit_depth.empty() || bit_depth == "auto") ? first_word(row->depths) : bit_depth;
  if (!word_in(depth, row->depths))
    return Error::usage("--bit-depth", "'" + depth + "' is not possible for " + row->name +
                                           " (possible: " + row->depths + ")");
  out.sample = to_sample(depth);
  return out;
}

} // namespace vitrail
