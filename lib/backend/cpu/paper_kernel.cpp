#include "backend/cpu/paper_kernel.hpp"

#include "backend/cpu/kernel_targets.hpp"

namespace vitrail {

VT_KERNEL_TARGETS void paper_kernel_row(const RowIn& in, const RowOut& out, int x0, int x1, int y,
                      const FrameConstants& frame) {
  using namespace glsl;
  const FrameConstants f = frame; // a local copy: no aliasing with the outputs
  const float py = static_cast<float>(y) + 0.5f;
  const float* __restrict cr = in.p[pc_cov_r];
  const float* __restrict cg = in.p[pc_cov_g];
  const float* __restrict cb = in.p[pc_cov_b];
  const float* __restrict dr = in.p[pc_depth_r];
  const float* __restrict dg = in.p[pc_depth_g];
  const float* __restrict db = in.p[pc_depth_b];
  const float* __restrict nx = in.p[pc_nx];
  const float* __restrict ny = in.p[pc_ny];
  const float* __restrict nz = in.p[pc_nz];
  float* __restrict o_r = out.r;
  float* __restrict o_g = out.g;
  float* __restrict o_b = out.b;
  // The sky term is chosen once per row, never per pixel: two vectorised loops.  (Keep the
  // loop bodies one expression: named vec3 locals inside an omp simd loop become per-lane
  // arrays in memory and stop GCC from vectorising.)
  if (f.sky.x == 0.0f && f.sky.y == 0.0f && f.sky.z == 0.0f) {
#pragma omp simd
    for (int x = x0; x < x1; ++x) {
      const vec3 c = paper_pixel(vec2(static_cast<float>(x) + 0.5f, py), vec3(cr[x], cg[x], cb[x]),
                                 vec3(dr[x], dg[x], db[x]), vec3(nx[x], ny[x], nz[x]), f);
      o_r[x] = c.x;
      o_g[x] = c.y;
      o_b[x] = c.z;
    }
    return;
  }
#pragma omp simd
  for (int x = x0; x < x1; ++x) {
    const vec3 c = paper_pixel_with_sky(vec2(static_cast<float>(x) + 0.5f, py), vec3(cr[x], cg[x], cb[x]),
                                        vec3(dr[x], dg[x], db[x]), vec3(nx[x], ny[x], nz[x]), f);
    o_r[x] = c.x;
    o_g[x] = c.y;
    o_b[x] = c.z;
  }
}

} // namespace vitrail
