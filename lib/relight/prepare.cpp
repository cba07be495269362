#include "relight/prepared_map.hpp"

#include "core/parallel.hpp"
#include "model/paper_model.hpp"

namespace vitrail {

PreparedMap prepare_map(const MapSource& map, double ref_thickness_mm, double window_width_m,
                        int threads) {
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
      const float* d = in.row(ch_thickness, y);
      for (int c = 0; c < 3; ++c) {
        const float* g = in.row(ch_r + c, y);
        float* cov = out.row(pc_cov_r + c, y);
        float* depth = out.row(pc_depth_r + c, y);
        for (int x = 0; x < W; ++x) {
          cov[x] = a[x] * g[x];
          depth[x] = glsl::optical_depth(g[x], d[x], dref);
        }
      }
      for (int c = 0; c < 3; ++c) {
        const float* n = in.row(ch_nx + c, y);
        float* o = out.row(pc_nx + c, y);
        for (int x = 0; x < W; ++x) o[x] = n[x];
      }
    }
  });
  return pm;
}

} // namespace vitrail
