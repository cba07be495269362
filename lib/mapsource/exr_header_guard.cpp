#include "mapsource/exr_header_guard.hpp"

#include <cstring>

namespace vitrail {
namespace {

std::uint32_t u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::size_t>(k)]);
  return v;
}
std::int32_t i32(const std::string& s, std::size_t at) {
  const std::uint32_t u = u32(s, at);
  std::int32_t v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

} // namespace

Status check_exr_header(const std::string& head, std::uint64_t file_size, const std::string& path,
                        std::int64_t max_pixels) {
  if (head.size() < 8 || u32(head, 0) != 20000630u) return {}; // not OpenEXR: its magic number
  const std::uint32_t flags = u32(head, 4);
  const bool multipart = (flags & 0x1000u) != 0;
  // "cannot read: ", as for every file the decoders refuse.
  auto damaged = [&](const std::string& why) { return Error::input(path, "cannot read: a damaged OpenEXR header: " + why); };
  // An attribute's name as text, only when it is one (a damaged header's bytes are not).
  auto shown = [](const std::string& name) {
    if (name.empty() || name.size() > 31) return std::string("an attribute");
    for (char c : name)
      if (c < 0x21 || c > 0x7e) return std::string("an attribute");
    return "attribute '" + name + "'";
  };
  std::size_t at = 8;
  for (int part = 0;; ++part) {
    if (at >= head.size()) return {}; // longer than what was read: OpenEXR's to judge
    if (head[at] == 0) return {};     // the (multi-part) list of headers ends
    for (;;) {                        // one header: attributes up to an empty name
      if (at >= head.size()) return {};
      if (head[at] == 0) {
        ++at;
        break;
      }
      const std::size_t name_end = head.find('\0', at);
      if (name_end == std::string::npos || name_end - at > 255) return {};
      const std::string name = head.substr(at, name_end - at);
      const std::size_t type_end = head.find('\0', name_end + 1);
      if (type_end == std::string::npos || type_end - name_end > 256 || type_end + 5 > head.size()) return {};
      const std::string type = head.substr(name_end + 1, type_end - name_end - 1);
      const std::int32_t size = i32(head, type_end + 1);
      const std::uint64_t value_at = type_end + 5;
      if (size < 0 || value_at + static_cast<std::uint64_t>(size) > file_size)
        return damaged(shown(name) + " claims " + std::to_string(size) + " bytes, more than the file's " +
                       std::to_string(file_size));
      if (name == "dataWindow" && type == "box2i" && size == 16 && value_at + 16 <= head.size()) {
        const std::int64_t x0 = i32(head, value_at), y0 = i32(head, value_at + 4);
        const std::int64_t x1 = i32(head, value_at + 8), y1 = i32(head, value_at + 12);
        const std::int64_t w = x1 - x0 + 1, h = y1 - y0 + 1;
        if (w <= 0 || h <= 0) return damaged("its data window is empty");
        if (w > max_pixels / h)
          return Error::input(path, "is " + std::to_string(w) + "x" + std::to_string(h) + " = " +
                                        std::to_string(w * h) + " pixels, more than --max-pixels " +
                                        std::to_string(max_pixels));
      }
      at = static_cast<std::size_t>(value_at) + static_cast<std::size_t>(size);
    }
    if (!multipart) return {};
  }
}

} // namespace vitrail
