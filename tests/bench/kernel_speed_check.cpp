// The guard on the CPU kernels' speed (issue 16): run by ctest in Release builds (label
// `speed`), it fails when a kernel is several times slower than it should be, as the paper
// kernel was for a release when GCC stopped inlining the shared model into its loop.
//
// Absolute times mean nothing on shared, noisy machines, so every figure is a ratio to a
// baseline measured in the same process, interleaved round by round, best of N rounds:
//   paper kernel  / bandwidth floor  (a pass reading the same 9 planes, writing the same 3)
//   physical kernel / paper kernel   (32 spectral bands per pixel against 3 channels)
// The bounds are generous (about twice what a healthy build measures on the 2-core CI
// machines, see the README's Performance section); the regressions they exist for cost
// 5-30x.
//   kernel_speed_check [--paper-max R] [--physical-max R] [--rounds N]
#include "bench_floor.hpp"
#include "bench_maps.hpp"

#include "backend/backend.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

using namespace vitrail;

namespace {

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

} // namespace

int main(int argc, char** argv) {
  double paper_max = 6.0, physical_max = 40.0;
  int rounds = 7;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--paper-max")) paper_max = std::atof(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--physical-max")) physical_max = std::atof(argv[k + 1]);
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
  bool ok = true;
  auto render = [&](Backend& b, const ModelFrame& f) {
    ok = ok && render_model(b, f, out).ok();
  };
  // Warm-up: first touches of every page, the spectral tables.
  render(*paper, paper_frame);
  render(*physical, physical_frame);
  bench::bandwidth_floor(paper_map, floor_out, 0);

  double t_floor = 1e30, t_paper = 1e30, t_physical = 1e30;
  for (int r = 0; r < rounds; ++r) {
    t_floor = std::min(t_floor, seconds_of([&] { bench::bandwidth_floor(paper_map, floor_out, 0); }));
    t_paper = std::min(t_paper, seconds_of([&] { render(*paper, paper_frame); }));
    if (r % 2 == 0) t_physical = std::min(t_physical, seconds_of([&] { render(*physical, physical_frame); }));
  }
  if (!ok) {
    std::fprintf(stderr, "kernel_speed_check: a render failed\n");
    return 1;
  }
  const double paper_ratio = t_paper / t_floor, physical_ratio = t_physical / t_paper;
  std::printf("1920x1080, best of %d rounds, CPU back end:\n", rounds);
  std::printf("  bandwidth floor  %8.2f ms\n", 1e3 * t_floor);
  std::printf("  paper kernel     %8.2f ms  (%.0f Mpixel/s)  %.2fx the floor  (bound %.1fx)\n", 1e3 * t_paper,
              W * H / t_paper / 1e6, paper_ratio, paper_max);
  std::printf("  physical kernel  %8.2f ms  (%.0f Mpixel/s)  %.2fx the paper kernel  (bound %.1fx)\n",
              1e3 * t_physical, W * H / t_physical / 1e6, physical_ratio, physical_max);
  int status = 0;
  if (paper_ratio > paper_max) {
    std::printf("FAIL: the paper kernel is %.1fx the bandwidth floor (bound %.1fx): is the shared model still "
                "inlined into its loop? (tests/bench/check_kernels_inline.sh)\n",
                paper_ratio, paper_max);
    status = 1;
  }
  if (physical_ratio > physical_max) {
    std::printf("FAIL: the physical kernel is %.1fx the paper kernel (bound %.1fx)\n", physical_ratio, physical_max);
    status = 1;
  }
  return status;
}
