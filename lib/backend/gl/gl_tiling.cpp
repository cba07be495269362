#include "backend/gl/gl_tiling.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail::gl {
namespace {

// Splits n into `parts` spans of nearly equal length (the first n % parts one longer).
std::vector<std::pair<int, int>> split(int n, int parts) {
  std::vector<std::pair<int, int>> spans;
  const int base = n / parts, extra = n % parts;
  int at = 0;
  for (int i = 0; i < parts; ++i) {
    const int len = base + (i < extra ? 1 : 0);
    spans.emplace_back(at, len);
    at += len;
  }
  return spans;
}

int parts_for(int n, int edge) { return (n + edge - 1) / edge; }

} // namespace

TilePlan plan_tiles(int width, int height, const TileLimits& limits) {
  TilePlan plan;
  if (width <= 0 || height <= 0) return plan;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  int edge = std::max(1, limits.max_edge);

  // Resident when the map's textures and a target the size of the largest tile fit.
  const int tw = (width + parts_for(width, edge) - 1) / parts_for(width, edge);
  const int th = (height + parts_for(height, edge) - 1) / parts_for(height, edge);
  const std::size_t resident_bytes = pixels * gl_texture_bytes_per_px +
      static_cast<std::size_t>(tw) * static_cast<std::size_t>(th) * gl_target_bytes_per_px;
  plan.resident = limits.memory_budget == 0 || resident_bytes <= limits.memory_budget;
  if (!plan.resident) {
    // Streaming: one tile's textures and target at a time must fit.  Tiles below 256 px
    // would cost more in draw calls than they save; a budget that small is not honoured.
    const double per_px = static_cast<double>(gl_texture_bytes_per_px + gl_target_bytes_per_px);
    const int fit = static_cast<int>(std::sqrt(static_cast<double>(limits.memory_budget) / per_px));
    edge = std::min(edge, std::max(256, fit));
  }
  if (limits.forced_edge > 0) edge = limits.forced_edge;

  const auto cols = split(width, parts_for(width, edge));
  const auto rows = split(height, parts_for(height, edge));
  for (const auto& [y0, h] : rows)
    for (const auto& [x0, w] : cols) {
      plan.tiles.push_back({x0, y0, w, h});
      plan.max_width = std::max(plan.max_width, w);
      plan.max_height = std::max(plan.max_height, h);
    }
  return plan;
}

} // namespace vitrail::gl
