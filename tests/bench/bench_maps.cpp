#include "bench_maps.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace vitrail::bench {

// A window-like map: square tiles of one glass colour each (tile_px on a side, lead 3 px wide
// between them), rippled normals.  Tile t (row-major over the tile grid) has the colour
// colour[t mod 4096]: a map of up to 4096 tiles has as many distinct glass colours.
MapSource window_like_source(int W, int H, int tile_px) {
  MapSource m = make_blank_map(W, H);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.05f, 0.95f);
  std::vector<float> colour(3 * 4096);
  for (auto& c : colour) c = u(rng);
  const int columns = (W + tile_px - 1) / tile_px;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int t = ((x / tile_px) + (y / tile_px) * columns) % 4096;
      for (int c = 0; c < 3; ++c) m.planes.at(ch_r + c, x, y) = colour[3 * t + c];
      m.planes.at(ch_a, x, y) = (x % tile_px < 3 || y % tile_px < 3) ? 0.0f : 1.0f;
      m.planes.at(ch_thickness, x, y) = 2.5f + 0.1f * static_cast<float>(t % 5);
      const float nx = 0.05f * std::sin(0.1f * static_cast<float>(x));
      const float ny = 0.05f * std::cos(0.13f * static_cast<float>(y));
      const float n = std::sqrt(nx * nx + ny * ny + 1);
      m.planes.at(ch_nx, x, y) = nx / n;
      m.planes.at(ch_ny, x, y) = ny / n;
      m.planes.at(ch_nz, x, y) = 1 / n;
    }
  return m;
}

const PreparedMap& window_like_map(int W, int H) {
  static std::map<std::pair<int, int>, std::unique_ptr<PreparedMap>> cache;
  auto& slot = cache[{W, H}];
  if (!slot) slot = std::make_unique<PreparedMap>(prepare_map(window_like_source(W, H), 3.0, 1.0, 0));
  return *slot;
}

const PreparedMap& window_like_physical_map(int W, int H) {
  static std::map<std::pair<int, int>, std::unique_ptr<PreparedMap>> cache;
  auto& slot = cache[{W, H}];
  if (!slot) slot = std::make_unique<PreparedMap>(*prepare_physical_map(window_like_source(W, H), 3.0, 1.0, 0));
  return *slot;
}

} // namespace vitrail::bench
