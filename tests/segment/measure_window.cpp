// vitrail-measure-window: scores a stained-glass window against the photo it was made from,
// with the metrics of `vitrail segment --json` (lib/segment/tiling_metrics.hpp), so that
// vitrail's windows and other programs' (G'MIC's fx_stained_glass) are measured alike.
//
//   vitrail-measure-window PHOTO WINDOW [--lead-threshold T] [--lead-width PX]
//
// A vitrail map source (EXR with 'tile' and 'A') is read as it is.  Any other image is a
// painted window: pixels with luma <= T (encoded, default 0.2) are lead, and each
// 4-connected region of the rest is a tile.  Prints one JSON object.
#include "mapsource/map_source.hpp"
#include "segment/photo.hpp"
#include "segment/tiling_metrics.hpp"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace vitrail;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: vitrail-measure-window PHOTO WINDOW [--lead-threshold T] [--lead-width PX]\n");
    return 2;
  }
  double threshold = 0.2, lead_width = 0;
  for (int k = 3; k + 1 < argc; k += 2) {
    const std::string a = argv[k];
    if (a == "--lead-threshold") threshold = std::atof(argv[k + 1]);
    else if (a == "--lead-width") lead_width = std::atof(argv[k + 1]);
    else { std::fprintf(stderr, "vitrail-measure-window: unknown option %s\n", a.c_str()); return 2; }
  }
  auto photo = read_photo(argv[1], PhotoLimits{});
  if (!photo) { std::fprintf(stderr, "vitrail-measure-window: %s\n", photo.error().what().c_str()); return 1; }
  auto map = read_map_source(argv[2], MapReadOptions{});
  if (!map) { std::fprintf(stderr, "vitrail-measure-window: %s\n", map.error().what().c_str()); return 1; }
  TilingView v;
  v.width = map->width(), v.height = map->height();
  const std::size_t n = map->planes.pixels();
  v.tiles.resize(n);
  v.coverage.resize(n);
  if (map->has_tiles) {
    for (std::size_t i = 0; i < n; ++i) {
      v.tiles[i] = static_cast<std::int32_t>(map->planes.plane(ch_tile)[i]);
      v.coverage[i] = map->planes.plane(ch_a)[i];
    }
  } else {
    // Painted window: lead by luma of the encoded values (the reader decoded to linear).
    cv::Mat1b glass(v.height, v.width);
    const double t_lin = threshold <= 0.04045 ? threshold / 12.92 : std::pow((threshold + 0.055) / 1.055, 2.4);
    for (std::size_t i = 0; i < n; ++i) {
      const double y = 0.2126 * map->planes.plane(ch_r)[i] + 0.7152 * map->planes.plane(ch_g)[i] +
                       0.0722 * map->planes.plane(ch_b)[i];
      const bool lead = y <= t_lin || map->planes.plane(ch_a)[i] < 0.5f;
      glass.data[i] = lead ? 0 : 255;
      v.coverage[i] = lead ? 0.0f : 1.0f;
    }
    cv::Mat1i cc;
    cv::connectedComponents(glass, cc, 4, CV_32S);
    for (std::size_t i = 0; i < n; ++i) v.tiles[i] = reinterpret_cast<const std::int32_t*>(cc.data)[i];
  }
  if (lead_width <= 0) lead_width = default_lead_width(v.width, v.height);
  std::printf("%s\n", tiling_metrics(*photo, v, lead_width, 480000).dump().c_str());
  return 0;
}
