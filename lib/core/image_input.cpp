#include "core/image_input.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

namespace vitrail {

const SniffedFormat* sniff_image_format(const unsigned char* head, std::size_t n) {
  static const SniffedFormat png{"png", ".png"}, jpeg{"jpeg", ".jpg"}, exr{"openexr", ".exr"}, tiff{"tiff", ".tif"},
      webp{"webp", ".webp"}, gif{"gif", ".gif"}, hdr{"hdr", ".hdr"}, bmp{"bmp", ".bmp"}, pnm{"pnm", ".pnm"};
  auto starts = [&](const char* magic, std::size_t len, std::size_t at = 0) {
    return n >= at + len && std::memcmp(head + at, magic, len) == 0;
  };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return &png;
  if (starts("\xff\xd8\xff", 3)) return &jpeg;
  if (starts("v/1\x01", 4)) return &exr;
  if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) return &tiff;
  if (starts("RIFF", 4) && starts("WEBP", 4, 8)) return &webp;
  if (starts("GIF87a", 6) || starts("GIF89a", 6)) return &gif;
  if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6)) return &hdr;
  if (starts("BM", 2)) return &bmp;
  if (n >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' && std::strchr(" \t\r\n#", head[2]) && head[2])
    return &pnm;
  return nullptr;
}

namespace {

std::uint32_t dpx_u32(const unsigned char* b, bool little) {
  return little ? std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24
                : std::uint32_t(b[3]) | std::uint32_t(b[2]) << 8 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[0]) << 24;
}

} // namespace

std::string dpx_header_fault(const unsigned char* head, std::size_t n, std::uint64_t file_size) {
  if (n < 36) return "";
  const bool big = std::memcmp(head, "SDPX", 4) == 0, little = std::memcmp(head, "XPDS", 4) == 0;
  if (!big && !little) return "";
  // SMPTE 268M: the image data's offset at byte 4; the generic, industry and user headers'
  // sizes at 24, 28 and 32 (0xffffffff: undefined).
  const std::uint64_t image_at = dpx_u32(head + 4, little);
  if (image_at > file_size)
    return "a damaged DPX header: its image data starts at byte " + std::to_string(image_at) +
           ", beyond the file's " + std::to_string(file_size);
  std::uint64_t headers = 0;
  for (std::size_t at : {24u, 28u, 32u}) {
    const std::uint32_t size = dpx_u32(head + at, little);
    if (size != 0xffffffffu) headers += size;
  }
  if (headers > file_size)
    return "a damaged DPX header: its headers claim " + std::to_string(headers) + " bytes, more than the file's " +
           std::to_string(file_size);
  return "";
}

namespace {

// The reader OpenImageIO names for a file's extension ("" when none does), from its
// "extension_list": "openexr:exr,sxr,mxr;tiff:tif,tiff,...".
std::string reader_for_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string list = OIIO::get_string_attribute("extension_list");
  for (std::size_t at = 0; at < list.size();) {
    std::size_t end = list.find(';', at);
    if (end == std::string::npos) end = list.size();
    const std::string entry = list.substr(at, end - at);
    at = end + 1;
    const auto colon = entry.find(':');
    if (colon == std::string::npos) continue;
    std::string exts = "," + entry.substr(colon + 1) + ",";
    if (exts.find("," + ext + ",") != std::string::npos) return entry.substr(0, colon);
  }
  return "";
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at <= s.size();) {
    std::size_t end = s.find(',', at);
    if (end == std::string::npos) end = s.size();
    if (end > at) out.push_back(s.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

} // namespace

std::unique_ptr<OIIO::ImageInput> open_image_input(const std::string& path, const OIIO::ImageSpec& config,
                                                   std::string& why) {
  unsigned char head[64];
  std::size_t n = 0;
  std::uint64_t file_size = 0;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    n = std::fread(head, 1, sizeof head, f);
    if (std::fseek(f, 0, SEEK_END) == 0) file_size = static_cast<std::uint64_t>(std::max(0L, std::ftell(f)));
    std::fclose(f);
  }
  // OpenImageIO's DPX reader believes its header's sizes (a 5.6 KB file claiming 1.6 GB of
  // headers made it allocate 1.7 GB; found by tests/fuzz): such a file is not offered to it.
  const std::string dpx_fault = dpx_header_fault(head, n, file_size);
  std::vector<std::string> order, named; // `named`: the readers the content or the name chose
  const SniffedFormat* sniffed = sniff_image_format(head, n);
  if (sniffed) named.push_back(sniffed->oiio_name);
  if (std::string by_name = reader_for_extension(path); !by_name.empty()) named.push_back(by_name);
  order = named;
  // Bytes that say what they are (a PNG's signature) are not offered to every other reader
  // when their own refuses them: a damaged PNG handed on made OpenImageIO's RLA reader abort
  // the process (tests/fuzz, 2026-12-22).  Bytes that say nothing are, as OpenImageIO's own
  // search does.
  if (!sniffed)
    for (std::string& r : split_commas(OIIO::get_string_attribute("input_format_list"))) order.push_back(std::move(r));

  // As OpenImageIO's own search does: a reader that could wait (for a socket, say) must not.
  OIIO::ImageSpec wait_not = config;
  wait_not.attribute("nowait", 1);
  std::vector<std::string> tried;
  why.clear();
  for (const std::string& reader : order) {
    if (reader == "ffmpeg" || std::find(tried.begin(), tried.end(), reader) != tried.end()) continue;
    tried.push_back(reader);
    const bool chosen = std::find(named.begin(), named.end(), reader) != named.end();
    if (reader == "dpx" && !dpx_fault.empty()) {
      if (why.empty()) why = dpx_fault;
      continue;
    }
    std::string complaint;
    try {
      auto in = OIIO::ImageInput::create(reader);
      if (!in) continue;
      OIIO::ImageSpec spec;
      if (in->open(path, spec, chosen ? config : wait_not)) return in;
      complaint = in->geterror();
    } catch (const std::exception& e) {
      complaint = std::string("the ") + reader + " reader failed: " + e.what();
    } catch (...) {
      complaint = std::string("the ") + reader + " reader failed";
    }
    if (chosen && why.empty()) why = complaint;
  }
  OIIO::geterror(); // what a reader left there is not ours to report later
  if (why.empty()) why = "not an image format that OpenImageIO can read";
  return nullptr;
}

} // namespace vitrail
