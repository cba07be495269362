// What relighting actually reads per pixel: the map source reduced to the light-independent
// inputs of the model, computed once per map and shared by every frame and every back end.
#pragma once

#include <cassert>

#include "core/planes.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"

namespace vitrail {

// A prepared map has nine planes.  The last three are the unit normal for both models; the
// first six hold what the map's model reads, and so mean different things for each (both
// models share the GL pass's upload and tiling that way).  Each model names them with its own
// enum, and PreparedMap's typed rows check that the names fit the map.
enum PaperPlane : int {
  pc_cov_r, pc_cov_g, pc_cov_b,       // A (1 - P) C_g: coverage through the paint, times glass colour
  pc_depth_r, pc_depth_g, pc_depth_b, // optical_depth(C_g, d, d_ref): T = 2^(-depth / cos t2)
};
enum PhysicalPlane : int {
  pc_coeff0, pc_coeff1, pc_coeff2, // sigmoid-polynomial coefficients of the glass colour
  pc_coverage,                     // A (1 - P): coverage through the paint
  pc_thickness_ratio,              // d / d_ref
  pc_unused,                       // 0
};
enum NormalPlane : int { pc_nx = 6, pc_ny, pc_nz }; // the unit normal, for both models
constexpr int prepared_channel_count = 9;

enum class ModelKind { paper, physical };

struct PreparedMap {
  ModelKind model = ModelKind::paper;
  Planes planes; // all nine, in plane order (what the back ends upload and stream)
  double window_width_m = 1, window_height_m = 1;
  double ref_thickness_mm = 3;

  int width() const { return planes.width(); }
  int height() const { return planes.height(); }
  // A row of one plane by its model's name; a paper name on a physical map (or the reverse)
  // is a programming error.
  const float* row(PaperPlane p, int y) const {
    assert(model == ModelKind::paper);
    return planes.row(p, y);
  }
  const float* row(PhysicalPlane p, int y) const {
    assert(model == ModelKind::physical);
    return planes.row(p, y);
  }
  const float* row(NormalPlane p, int y) const { return planes.row(p, y); }
  template <class Plane> float at(Plane p, int x, int y) const { return row(p, y)[x]; }
};

// Uses the shared model's optical_depth(), so the precomputation is part of the one model.
// `with_paint` false relights the glass as if it were unpainted (--grisaille off).
PreparedMap prepare_map(const MapSource& map, double ref_thickness_mm, double window_width_m,
                        int threads, bool with_paint = true);

struct SpectralPrepStats {
  std::size_t distinct_colours = 0;
  double worst_delta_e = 0;
};

// For --model physical: every distinct glass colour's spectrum fitted once (lib/spectral),
// coverage and thickness ratio.  Fails only when the CIE tables cannot be read.
Result<PreparedMap> prepare_physical_map(const MapSource& map, double ref_thickness_mm, double window_width_m,
                                         int threads, SpectralPrepStats* stats = nullptr,
                                         bool with_paint = true);

} // namespace vitrail
