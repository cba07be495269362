#include "bench_floor.hpp"

#include "core/parallel.hpp"

namespace vitrail::bench {
namespace {

// Unit-stride restrict pointers, as the kernels have, so that the floor is a vectorised
// stream: with plain pointers GCC assumed the rows might alias and made it a scalar loop,
// once slower than the kernel it was meant to bound.
void floor_row(const Planes& in, LinearRGB& out, int y, int W) {
  const float* __restrict a0 = in.row(0, y);
  const float* __restrict a1 = in.row(1, y);
  const float* __restrict a2 = in.row(2, y);
  const float* __restrict a3 = in.row(3, y);
  const float* __restrict a4 = in.row(4, y);
  const float* __restrict a5 = in.row(5, y);
  const float* __restrict a6 = in.row(6, y);
  const float* __restrict a7 = in.row(7, y);
  const float* __restrict a8 = in.row(8, y);
  float* __restrict o0 = out.row(0, y);
  float* __restrict o1 = out.row(1, y);
  float* __restrict o2 = out.row(2, y);
#pragma omp simd
  for (int x = 0; x < W; ++x) {
    o0[x] = a0[x] + a3[x] + a6[x];
    o1[x] = a1[x] + a4[x] + a7[x];
    o2[x] = a2[x] + a5[x] + a8[x];
  }
}

__attribute__((optimize("no-tree-vectorize"))) void scalar_row(const Planes& in, LinearRGB& out, int y, int W,
                                                                 const FrameConstants& f) {
  using namespace glsl;
  const float py = static_cast<float>(y) + 0.5f;
  for (int x = 0; x < W; ++x) {
    const vec3 c = paper_pixel(vec2(static_cast<float>(x) + 0.5f, py),
                               vec3(in.row(pc_cov_r, y)[x], in.row(pc_cov_g, y)[x], in.row(pc_cov_b, y)[x]),
                               vec3(in.row(pc_depth_r, y)[x], in.row(pc_depth_g, y)[x], in.row(pc_depth_b, y)[x]),
                               vec3(in.row(pc_nx, y)[x], in.row(pc_ny, y)[x], in.row(pc_nz, y)[x]), f);
    out.row(0, y)[x] = c.x;
    out.row(1, y)[x] = c.y;
    out.row(2, y)[x] = c.z;
  }
}

} // namespace

void scalar_paper_pass(const PreparedMap& map, const FrameConstants& frame, LinearRGB& out, int threads) {
  const int W = map.width(), H = map.height();
  if (out.width() != W || out.height() != H || out.channels() != 3) out = LinearRGB(W, H, 3);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) scalar_row(map.planes, out, y, W, frame);
  });
}

void bandwidth_floor(const PreparedMap& map, LinearRGB& out, int threads) {
  static_assert(prepared_channel_count == 9, "the floor reads every prepared plane");
  const int W = map.width(), H = map.height();
  if (out.width() != W || out.height() != H || out.channels() != 3) out = LinearRGB(W, H, 3);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) floor_row(map.planes, out, y, W);
  });
}

} // namespace vitrail::bench
