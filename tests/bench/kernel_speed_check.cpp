// The guard on the CPU kernels' speed (issue 16): run by ctest in Release builds (label
// `speed`), it fails when a kernel is several times slower than it should be, as the paper
// kernel was for a release when GCC stopped inlining the shared model into its loop.
//
// Absolute times mean nothing on shared, noisy machines, so every figure is a ratio to a
// baseline measured in the same process, interleaved within each round; each ratio is the
// median of the rounds' ratios (a round that a neighbour slowed is one of many, not a retry):
//   paper kernel / scalar model      (the same per-pixel function in a loop GCC may not
//                                     vectorise: compute against compute.  The bandwidth floor,
//                                     a pass over the same bytes, is printed too, but a
//                                     neighbour sharing the memory halves that ratio.)
//   physical kernel / paper kernel   (32 spectral bands per pixel against 3 channels)
//   frame / paper kernel             (the whole per-frame render stage of a sequence: the
//                                     paper kernel, then exposure, the soft tone map, the sRGB
//                                     encoding and the 8-bit samples a PNG writer takes)
// The bounds are about 1.3 times what a healthy build measures on the 2-core CI machines
// (docs/performance.md gives the figures and the date): a regression of a third fails, not
// only the 5-30x ones they were first written for.  ctest does not rerun them (label `speed`,
// scripts/test.sh).
//   kernel_speed_check [--paper-max R] [--physical-max R] [--frame-max R] [--rounds N]
#include "bench_floor.hpp"
#include "bench_maps.hpp"

#include "backend/backend.hpp"
#include "output/encode.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace vitrail;

namespace {

// About 1.3 times the medians measured on these 2-core machines on 2026-12-21, quiet and with
// a neighbour streaming memory (docs/performance.md): the paper kernel 0.090-0.100 of the
// scalar model, a frame 2.24-2.35 times the kernel alone, the physical kernel 10.8-12.3 times
// the paper kernel.  The portable build (the default; its kernels' x86-64-v4 copies run
// here) measured 0.052-0.061, 2.30-2.31 and 12.8-13.2 on 2026-12-22; its kernels with no
// copies but the SSE2 baseline's, 0.95 and 17: both guards failed on them, as they should.
constexpr double paper_bound = 0.13, physical_bound = 16.0, frame_bound = 3.0;

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ModelFrame frame_for(const PreparedMap& pm, const char* model) {
  Params p = default_params();
  p.model.model = model;
  return *make_model_frame(p, FrameGeometry{pm.width(), pm.height(), pm.window_width_m, pm.window_height_m});
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

} // namespace

int main(int argc, char** argv) {
  double paper_max = paper_bound, physical_max = physical_bound, frame_max = frame_bound;
  int rounds = 9;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--paper-max")) paper_max = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--physical-max")) physical_max = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--frame-max")) frame_max = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--rounds")) rounds = std::atoi(argv[k + 1]);
    else {
      std::fprintf(stderr, "kernel_speed_check: unknown option %s\n", argv[k]);
      return 2;
    }
  }
  const int W = 1920, H = 1080;
  const PreparedMap& paper_map = bench::window_like_map(W, H);
  const PreparedMap& physical_map = bench::window_like_physical_map(W, H);
  auto paper = make_cpu_backend(0), physical = make_cpu_backend(0);
  if (!paper->load(paper_map).ok() || !physical->load(physical_map).ok()) {
    std::fprintf(stderr, "kernel_speed_check: cannot load the maps\n");
    return 1;
  }
  const ModelFrame paper_frame = frame_for(paper_map, "paper"), physical_frame = frame_for(physical_map, "physical");
  LinearRGB out(W, H, 3), floor_out(W, H, 3);
  EncodeOptions png;
  png.tonemap = Tonemap::soft;
  png.sample = SampleType::u8;
  bool ok = true;
  auto render = [&](Backend& b, const ModelFrame& f) {
    ok = ok && render_model(b, f, out).ok();
  };
  std::size_t encoded_bytes = 0;
  auto frame = [&] {
    render(*paper, paper_frame);
    encoded_bytes = encode_image(out, png).bytes.size();
  };
  // Warm-up: first touches of every page, the spectral tables.
  render(*physical, physical_frame);
  frame();
  bench::bandwidth_floor(paper_map, floor_out, 0);

  bench::scalar_paper_pass(paper_map, paper_frame.frame, floor_out, 0);
  std::vector<double> paper_ratio_of, physical_ratio_of, frame_ratio_of, floor_ratio_of, scalars;
  for (int r = 0; r < rounds; ++r) {
    const double t_floor = seconds_of([&] { bench::bandwidth_floor(paper_map, floor_out, 0); });
    const double t_scalar = seconds_of([&] { bench::scalar_paper_pass(paper_map, paper_frame.frame, floor_out, 0); });
    const double t_paper = seconds_of([&] { render(*paper, paper_frame); });
    const double t_frame = seconds_of(frame);
    const double t_physical = seconds_of([&] { render(*physical, physical_frame); });
    scalars.push_back(t_scalar);
    paper_ratio_of.push_back(t_paper / t_scalar);
    floor_ratio_of.push_back(t_paper / t_floor);
    frame_ratio_of.push_back(t_frame / t_paper);
    physical_ratio_of.push_back(t_physical / t_paper);
  }
  if (!ok || encoded_bytes != static_cast<std::size_t>(W) * H * 3) {
    std::fprintf(stderr, "kernel_speed_check: a render failed\n");
    return 1;
  }
  const double t_scalar = median(scalars), paper_ratio = median(paper_ratio_of);
  const double physical_ratio = median(physical_ratio_of), frame_ratio = median(frame_ratio_of);
  const double t_paper = t_scalar * paper_ratio;
  std::printf("1920x1080, the median of %d rounds' ratios, CPU back end:\n", rounds);
  std::printf("  scalar model     %8.2f ms  (the paper model unvectorised)\n", 1e3 * t_scalar);
  std::printf("  paper kernel     %8.2f ms  %.3fx the scalar model  (bound %.3fx); %.2fx the bandwidth floor\n",
              1e3 * t_paper, paper_ratio, paper_max, median(floor_ratio_of));
  std::printf("  whole frame      %8.2f ms  %.2fx the paper kernel  (bound %.2fx): kernel, tone map, sRGB, 8 bits\n",
              1e3 * t_paper * frame_ratio, frame_ratio, frame_max);
  std::printf("  physical kernel  %8.2f ms  %.2fx the paper kernel  (bound %.2fx)\n", 1e3 * t_paper * physical_ratio,
              physical_ratio, physical_max);
  int status = 0;
  if (paper_ratio > paper_max) {
    std::printf("FAIL: the paper kernel is %.3fx the scalar model (bound %.3fx): is the shared model still "
                "inlined into its vectorised loop? (tests/bench/check_kernels_inline.sh)\n",
                paper_ratio, paper_max);
    status = 1;
  }
  if (frame_ratio > frame_max) {
    std::printf("FAIL: a frame (kernel and encoding) is %.2fx the paper kernel alone (bound %.2fx)\n", frame_ratio,
                frame_max);
    status = 1;
  }
  if (physical_ratio > physical_max) {
    std::printf("FAIL: the physical kernel is %.2fx the paper kernel (bound %.2fx)\n", physical_ratio, physical_max);
    status = 1;
  }
  return status;
}
