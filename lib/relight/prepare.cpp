#include "relight/prepared_map.hpp"

#include "core/parallel.hpp"
#include "model/paper_model.hpp"
#include "spectral/glass_spectra.hpp"

#include <algorithm>

namespace vitrail {
namespace {

// The normal, unchanged: both models read it per pixel.
void copy_normals(const Planes& in, Planes& out, int y) {
  for (int c = 0; c < 3; ++c) {
    const float* n = in.row(ch_nx + c, y);
    float* o = out.row(pc_nx + c, y);
    std::copy(n, n + in.width(), o);
  }
}

} // namespace

PreparedMap prepare_map(const MapSource& map, double ref_thickness_mm, double window_width_m,
                        int threads, bool with_paint) {
  PreparedMap pm;
  const int W = map.width(), H = map.height();
  pm.planes = Planes(W, H, prepared_channel_count);
  pm.window_width_m = window_width_m;
  pm.window_height_m = window_width_m * H / W;
  pm.ref_thickness_mm = ref_thickness_mm;
  const float dref = static_cast<float>(ref_thickness_mm);
  const Planes& in = map.planes;
  Planes& out = pm.planes;
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* a = in.row(ch_a, y);
      const float* p = in.row(ch_paint, y);
      const float* d = in.row(ch_thickness, y);
      for (int c = 0; c < 3; ++c) {
        const float* g = in.row(ch_r + c, y);
        float* cov = out.row(pc_cov_r + c, y);
        float* depth = out.row(pc_depth_r + c, y);
        for (int x = 0; x < W; ++x) {
          cov[x] = glsl::glass_coverage(a[x], with_paint ? p[x] : 0.0f) * g[x];
          depth[x] = glsl::optical_depth(g[x], d[x], dref);
        }
      }
      copy_normals(in, out, y);
    }
  });
  return pm;
}

Result<PreparedMap> prepare_physical_map(const MapSource& map, double ref_thickness_mm, double window_width_m,
                                         int threads, SpectralPrepStats* stats, bool with_paint) {
  auto cs = spectral::colour_system();
  if (!cs) return cs.error();
  PreparedMap pm;
  pm.model = ModelKind::physical;
  const int W = map.width(), H = map.height();
  pm.planes = Planes(W, H, prepared_channel_count);
  pm.window_width_m = window_width_m;
  pm.window_height_m = window_width_m * H / W;
  pm.ref_thickness_mm = ref_thickness_mm;
  const spectral::GlassSpectraStats fs = spectral::fit_glass_spectra(**cs, map, pm.planes, pc_coeff0, threads);
  if (stats) stats->distinct_colours = fs.distinct_colours, stats->worst_delta_e = fs.worst_delta_e;
  const float inv_dref = static_cast<float>(1.0 / ref_thickness_mm);
  const Planes& in = map.planes;
  Planes& out = pm.planes;
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* a = in.row(ch_a, y);
      const float* p = in.row(ch_paint, y);
      const float* d = in.row(ch_thickness, y);
      float* cov = out.row(pc_coverage, y);
      float* ratio = out.row(pc_thickness_ratio, y);
      for (int x = 0; x < W; ++x) {
        cov[x] = glsl::glass_coverage(a[x], with_paint ? p[x] : 0.0f);
        ratio[x] = d[x] * inv_dref;
      }
      copy_normals(in, out, y);
    }
  });
  return pm;
}

} // namespace vitrail
