// How an image is cut into tiles for the GL pass: no tile exceeds the driver's texture and
// framebuffer limits, and, when the whole map cannot stay resident, one tile's textures fit
// the memory budget.  Pure arithmetic, tested on its own.
#pragma once

#include <cstddef>
#include <vector>

namespace vitrail::gl {

struct Tile {
  int x0 = 0, y0 = 0; // first pixel, in the image (rows from the top)
  int width = 0, height = 0;
};

struct TilePlan {
  std::vector<Tile> tiles;   // row-major, covering the image exactly once
  int max_width = 0;         // the largest tile's size: what the framebuffer must hold
  int max_height = 0;
  bool resident = true;      // every tile's textures stay uploaded between frames
};

// GPU-side bytes per pixel of the pass: the map's 9 float planes (two RGBA32F textures and
// one R32F) and the RGBA32F render target.
constexpr std::size_t gl_texture_bytes_per_px = 9 * sizeof(float);
constexpr std::size_t gl_target_bytes_per_px = 4 * sizeof(float);

struct TileLimits {
  int max_edge = 16384;           // min of GL_MAX_TEXTURE_SIZE, viewport and framebuffer limits
  std::size_t memory_budget = 0;  // bytes the pass may hold; 0 for no limit
  int forced_edge = 0;            // > 0: use this edge whatever the limits (tests)
};

// Cuts W x H into ceil(W/e) x ceil(H/e) nearly equal tiles for the edge e that the limits
// allow.  Resident when the whole map's textures plus one render target fit the budget;
// otherwise the tiles are uploaded frame by frame and e is shrunk so that one tile fits.
TilePlan plan_tiles(int width, int height, const TileLimits& limits);

} // namespace vitrail::gl
