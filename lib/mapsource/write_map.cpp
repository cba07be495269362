#include "mapsource/map_source.hpp"

#include "core/atomic_file.hpp"
#include "params/param_table.hpp"

#include <OpenImageIO/imageio.h>

namespace vitrail {

namespace OIIO = OIIO_NAMESPACE;

Status write_map_source(const MapSource& map, const std::string& path, double ref_thickness_mm,
                        double window_width_m, const Attributes& extra) {
  VT_TRY(check_destination(path));
  const int W = map.width(), H = map.height();
  OIIO::ImageSpec spec(W, H, map_channel_count, OIIO::TypeFloat);
  spec.channelnames.clear();
  spec.channelformats.clear();
  for (int c = 0; c < map_channel_count; ++c) {
    spec.channelnames.emplace_back(map_channel_names[c]);
    // Colours, coverage and normals are fine in half; thickness and tile ids are not
    // (half holds integers exactly only up to 2048).
    const bool full = c == ch_thickness || c == ch_tile;
    spec.channelformats.push_back(full ? OIIO::TypeFloat : OIIO::TypeHalf);
  }
  spec.alpha_channel = ch_a;
  spec.attribute("compression", "zip");
  spec.attribute("vitrail:ref_thickness_mm", static_cast<float>(ref_thickness_mm));
  spec.attribute("vitrail:window_width_m", static_cast<float>(window_width_m));
  for (const auto& [k, v] : map.attributes) spec.attribute(k, v);
  for (const auto& [k, v] : extra) spec.attribute(k, v);
  spec.attribute("DateTime", ""); // no time stamp: same map, same bytes

  // Interleave once; the EXR writer converts each channel to its stored type.
  std::vector<float> buf(map.planes.pixels() * map_channel_count);
  for (std::size_t i = 0; i < map.planes.pixels(); ++i)
    for (int c = 0; c < map_channel_count; ++c) buf[i * map_channel_count + c] = map.planes.plane(c)[i];

  AtomicFile file(path);
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) return Error::output(path, "OpenEXR writer unavailable: " + OIIO::geterror());
  if (!out->open(file.temp_path(), spec))
    return Error::output(path, "cannot write: " + out->geterror());
  if (!out->write_image(OIIO::TypeFloat, buf.data()) || !out->close())
    return Error::output(path, "cannot write: " + out->geterror());
  return file.commit();
}

} // namespace vitrail
