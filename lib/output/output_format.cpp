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

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  std::string ext = (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? std::string()
                                                                                          : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const FormatRow* row_for_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  for (const auto& f : formats)
    if (!ext.empty() && word_in(ext, f.extensions)) return &f;
  return nullptr;
}

} // namespace

std::string format_named_by(const std::string& path) {
  const FormatRow* row = row_for_extension(path);
  return row ? row->name : "";
}

Status check_map_extension(const std::string& option, const std::string& path) {
  const std::string named = format_named_by(path);
  if (named.empty() || named == "exr") return {};
  return Error::usage(option, "'" + path + "' names a ." + named +
                                  " file, but a map source is always OpenEXR: name it .exr (or use the "
                                  "preview, --preview, for a picture)");
}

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
    // '-o a.jpg --format png' would write a PNG named .jpg.
    if (const FormatRow* named = row_for_extension(path); named && named != row)
      return Error::usage("--format", std::string(row->name) + " cannot be written to '" + path + "', whose extension names " +
                                          named->name + " (change one of them)");
  } else {
    if (path == "-") return Error::usage("--format", "is required when writing to standard output (-o -)");
    const std::string ext = lower_extension(path);
    row = row_for_extension(path);
    if (!row && (ext == ".html" || ext == ".htm"))
      return Error::usage(path, "an .html file is an interactive window, which only relight's and render's -o "
                                "write; write an image here (.png, .jpg, .tif, .exr, .webp, .hdr)");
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
