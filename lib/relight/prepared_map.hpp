// What relighting actually reads per pixel: the map source reduced to the light-independent
// inputs of the model, computed once per map and shared by every frame and every back end.
#pragma once

#include "core/planes.hpp"
#include "mapsource/map_source.hpp"

namespace vitrail {

// Plane order of PreparedMap::planes (the GL back end uploads them in this order too).
enum PreparedChannel : int {
  pc_cov_r, pc_cov_g, pc_cov_b,       // A * C_g: coverage times glass colour
  pc_depth_r, pc_depth_g, pc_depth_b, // optical_depth(C_g, d, d_ref): T = 2^(-depth / cos t2)
  pc_nx, pc_ny, pc_nz,                // unit normal
};
constexpr int prepared_channel_count = 9;

struct PreparedMap {
  Planes planes;
  double window_width_m = 1, window_height_m = 1;
  double ref_thickness_mm = 3;

  int width() const { return planes.width(); }
  int height() const { return planes.height(); }
};

// Uses the shared model's optical_depth(), so the precomputation is part of the one model.
PreparedMap prepare_map(const MapSource& map, double ref_thickness_mm, double window_width_m,
                        int threads);

} // namespace vitrail
