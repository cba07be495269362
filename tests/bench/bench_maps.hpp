// The map every benchmark renders: window-like, so that timings mean what they would on a
// real window (tiles of one glass colour, lead between them, rippled normals).
#pragma once

#include "relight/prepared_map.hpp"

namespace vitrail::bench {

// Tiles of tile_px on a side, each its own colour up to 4096 tiles (1024x1024 at 16 px: 4096).
MapSource window_like_source(int width, int height, int tile_px = 64);
// Built once per size and kept for the process (paper and physical preparation).
const PreparedMap& window_like_map(int width, int height);
const PreparedMap& window_like_physical_map(int width, int height);

} // namespace vitrail::bench
