#include "sequence/resume.hpp"

#include "core/quiet_stderr.hpp"
#include "core/version.hpp"
#include "params/param_table.hpp"

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <sys/stat.h>

namespace vitrail {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

} // namespace

std::string sequence_base_key(const Params& params, const MapSource& map, const OutputFormat& format) {
  // Options that choose which frames exist or what else is written, not what a frame holds.
  static const std::set<std::string> not_in_key = {"from", "to", "every", "max-frames", "contact-sheet", "video", "fps"};
  // And those the frames' format ignores (issue 22, item 6): --quality is JPEG's and WebP's,
  // the tone map an integer format's; a float frame holds the radiance itself.
  const bool lossy = format.name == "jpg" || format.name == "webp";
  const bool integer = !format.is_float();
  Json p = Json::object();
  for (const auto& def : param_table()) {
    if (!(def.commands & cmd_sequence) || def.type == ParamType::flag || !def.recorded) continue;
    if (not_in_key.count(def.name)) continue;
    if ((def.name == std::string("quality") && !lossy) || (def.name == std::string("tonemap") && !integer)) continue;
    Json v = param_json(params, def);
    if (v.type() != Json::Type::null) p.set(def.name, std::move(v));
  }
  // The map by content: a changed map invalidates its frames, a moved one does not.
  std::uint64_t h = fnv1a(map.planes.plane(0), map.planes.pixels() * map_channel_count * sizeof(float));
  return std::string(version) + "|" + std::to_string(map.width()) + "x" + std::to_string(map.height()) + "|" +
         hex(h) + "|" + p.dump();
}

std::string frame_key(const std::string& base_key, const PlannedFrame& f) {
  const std::string s = base_key + "|" + planned_frame_json(f).dump();
  return hex(fnv1a(s.data(), s.size()));
}

bool frame_is_complete(const std::string& path, const std::string& key) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  QuietStderr quiet;
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    (void)OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.get_string_attribute("vitrail:frame_key") == key) return true;
  const std::string d = spec.get_string_attribute("ImageDescription");
  return d.find("\"frame_key\":\"" + key + "\"") != std::string::npos;
}

} // namespace vitrail
