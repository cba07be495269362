#include "backend/cpu/physical_kernel.hpp"

#include "backend/cpu/kernel_targets.hpp"

namespace vitrail {
namespace {

constexpr int chunk = 256; // pixels per pass: the scratch arrays stay in L1/L2

// Adds sum_i weight_i * band_transmittance_i to acc over the chunk, for the slab geometry in
// (k, rs, rp).
VT_KERNEL_TARGETS void accumulate_bands(const float* __restrict c0, const float* __restrict c1, const float* __restrict c2,
                      const float* __restrict k, const float* __restrict rs, const float* __restrict rp, int n,
                      const glsl::vec3* weight, const float* lambda, float* __restrict acc_r,
                      float* __restrict acc_g, float* __restrict acc_b) {
  using namespace glsl;
  for (int i = 0; i < VT_BANDS; ++i) {
    const float l = lambda[i];
    const float wr = weight[i].x, wg = weight[i].y, wb = weight[i].z;
#pragma omp simd
    for (int x = 0; x < n; ++x) {
      const float t = band_transmittance(vec3(c0[x], c1[x], c2[x]), l, k[x], vec2(rs[x], rp[x]));
      acc_r[x] += wr * t;
      acc_g[x] += wg * t;
      acc_b[x] += wb * t;
    }
  }
}

} // namespace

VT_KERNEL_TARGETS void physical_kernel_row(const RowIn& in, const RowOut& out, int x0, int x1, int y, const FrameConstants& frame,
                         const PhysicalConstants& constants) {
  using namespace glsl;
  const FrameConstants f = frame;
  const float diffusion = constants.diffusion, lobe_n = constants.lobe_n;
  const bool sky = !(f.sky.x == 0.0f && f.sky.y == 0.0f && f.sky.z == 0.0f);
  const float py = static_cast<float>(y) + 0.5f;
  alignas(64) float scale[chunk], k[chunk], rs[chunk], rp[chunk];
  alignas(64) float acc_r[chunk], acc_g[chunk], acc_b[chunk];
  alignas(64) float sky_r[chunk], sky_g[chunk], sky_b[chunk];
  for (int start = x0; start < x1; start += chunk) {
    const int n = x1 - start < chunk ? x1 - start : chunk;
    const float* __restrict c0 = in.p[pc_coeff0] + start;
    const float* __restrict c1 = in.p[pc_coeff1] + start;
    const float* __restrict c2 = in.p[pc_coeff2] + start;
    const float* __restrict cov = in.p[pc_coverage] + start;
    const float* __restrict ratio = in.p[pc_thickness_ratio] + start;
    const float* __restrict nx = in.p[pc_nx] + start;
    const float* __restrict ny = in.p[pc_ny] + start;
    const float* __restrict nz = in.p[pc_nz] + start;
#pragma omp simd
    for (int x = 0; x < n; ++x) {
      const SlabGeometry g = physical_geometry(vec2(static_cast<float>(start + x) + 0.5f, py), cov[x], ratio[x],
                                               vec3(nx[x], ny[x], nz[x]), f, diffusion, lobe_n);
      scale[x] = g.scale;
      k[x] = g.k;
      rs[x] = g.R.x;
      rp[x] = g.R.y;
      acc_r[x] = acc_g[x] = acc_b[x] = 0.0f;
    }
    accumulate_bands(c0, c1, c2, k, rs, rp, n, constants.light_weight, constants.lambda, acc_r, acc_g, acc_b);
    float* __restrict o_r = out.r + start;
    float* __restrict o_g = out.g + start;
    float* __restrict o_b = out.b + start;
#pragma omp simd
    for (int x = 0; x < n; ++x) {
      o_r[x] = f.radiance.x * (scale[x] * glsl::max(acc_r[x], 0.0f));
      o_g[x] = f.radiance.y * (scale[x] * glsl::max(acc_g[x], 0.0f));
      o_b[x] = f.radiance.z * (scale[x] * glsl::max(acc_b[x], 0.0f));
    }
    if (!sky) continue; // chosen per frame, never per pixel
#pragma omp simd
    for (int x = 0; x < n; ++x) {
      const SlabGeometry g = sky_geometry(vec2(static_cast<float>(start + x) + 0.5f, py), cov[x], ratio[x],
                                          vec3(nx[x], ny[x], nz[x]), f);
      scale[x] = g.scale;
      k[x] = g.k;
      rs[x] = g.R.x;
      rp[x] = g.R.y;
      sky_r[x] = sky_g[x] = sky_b[x] = 0.0f;
    }
    accumulate_bands(c0, c1, c2, k, rs, rp, n, constants.sky_weight, constants.lambda, sky_r, sky_g, sky_b);
#pragma omp simd
    for (int x = 0; x < n; ++x) {
      o_r[x] += f.sky.x * (scale[x] * glsl::max(sky_r[x], 0.0f));
      o_g[x] += f.sky.y * (scale[x] * glsl::max(sky_g[x], 0.0f));
      o_b[x] += f.sky.z * (scale[x] * glsl::max(sky_b[x], 0.0f));
    }
  }
}

} // namespace vitrail
