// The map every benchmark renders: window-like, so that timings mean what they would on a
// real window (tiles of one glass colour, lead between them, rippled normals).
#pragma once

#include "relight/prepared_map.hpp"

namespace vitrail::bench {

MapSource window_like_source(int width, int height);
// Built once per size and kept for the process (paper and physical preparation).
const PreparedMap& window_like_map(int width, int height);
const PreparedMap& window_like_physical_map(int width, int height);

} // namespace vitrail::bench
