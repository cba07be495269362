// The map source (docs/map-source.md): per pixel the glass colour, the coverage (glass or
// lead), the glass thickness, the surface normal, the tile id and the vitreous paint.  It is everything that
// relighting needs, whether it came from `vitrail segment` (a multi-channel EXR) or from a
// painted texture with black lead lines.
#pragma once

#include "core/atomic_file.hpp"
#include "core/planes.hpp"
#include "core/result.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vitrail {

// Channel order of MapSource::planes, and the EXR channel names of the contract.
enum MapChannel : int { ch_r, ch_g, ch_b, ch_a, ch_thickness, ch_nx, ch_ny, ch_nz, ch_tile, ch_paint };
constexpr int map_channel_count = 10;
extern const char* const map_channel_names[map_channel_count]; // "R", ..., "N.x", ..., "tile", "paint"

using Attributes = std::vector<std::pair<std::string, std::string>>;

struct MapSource {
  Planes planes; // map_channel_count planes; absent channels hold their contract defaults
  bool has_thickness = false, has_normals = false, has_tiles = false;
  bool has_paint = false; // a `paint` channel (grisaille); without one, paint is 0 everywhere
  std::optional<double> ref_thickness_mm; // header vitrail:ref_thickness_mm
  std::optional<double> window_width_m;   // header vitrail:window_width_m
  Attributes attributes;                  // the other vitrail:* header attributes
  std::vector<std::string> warnings;      // things fixed up while reading (clamped colours)

  int width() const { return planes.width(); }
  int height() const { return planes.height(); }
};

// A map of the given size with every channel at its default: clear glass, flat, no tiles.
MapSource make_blank_map(int width, int height, float thickness_mm = 3.0f);

struct MapReadOptions {
  std::optional<double> lead_threshold; // --lead-threshold (encoded values)
  std::int64_t max_pixels = 100000000;  // --max-pixels, checked before decoding
  int threads = 0;
};

// Reads a map source: the contract's EXR channels by name, or any image OIIO reads as a
// painted map (8/16-bit decoded from sRGB, float linear, alpha as coverage).  Rejects NaN/Inf,
// negative thickness and zero normals with the file, channel and pixel in the message.
Result<MapSource> read_map_source(const std::string& path, const MapReadOptions& options);

// Writes the canonical EXR map source atomically: R G B A N.* (and paint, when the map has
// it) as half, thickness and tile as float, with vitrail:ref_thickness_mm, vitrail:window_width_m and `extra` attributes.
// With `defer_commit`, the file is left for the caller to commit (core/atomic_file.hpp).
Status write_map_source(const MapSource& map, const std::string& path, double ref_thickness_mm,
                        double window_width_m, const Attributes& extra,
                        PendingFiles* defer_commit = nullptr);

// The same file written strip by strip, for a map that is never held whole (segment of a
// large photo draws it strip by strip): rows in increasing order, at most rows_per_strip per
// call.  The bytes are those of write_map_source for the same samples and attributes.
class MapStripWriter {
public:
  // A multiple of every scanline compression's block height (16 for zip, 32 for piz), large
  // enough to keep OpenEXR's compression threads busy, small enough that the packed copy
  // stays a few tens of MB instead of a second whole image.
  static constexpr int rows_per_strip = 256;
  MapStripWriter();
  ~MapStripWriter(); // an unfinished file's temporary is removed
  MapStripWriter(const MapStripWriter&) = delete;
  MapStripWriter& operator=(const MapStripWriter&) = delete;

  Status open(const std::string& path, int width, int height, bool has_paint, double ref_thickness_mm,
              double window_width_m, const Attributes& attributes, PendingFiles* defer_commit = nullptr);
  // Rows [y0, y1): channel c's row y is row(c, y).
  Status write(int y0, int y1, const std::function<const float*(int c, int y)>& row);
  // Finishes the file and commits it (or hands it to defer_commit).
  Status close();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace vitrail
