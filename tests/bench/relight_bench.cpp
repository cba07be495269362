// Relight throughput of the paper model on the CPU back end at 1920x1080 and 3840x2160, and
// in the same run the memory-bandwidth floor: a pass over the same 9 prepared planes that
// reads every byte the kernel reads and writes every byte it writes, with no arithmetic.
//   build/tests/bench/relight_bench [--benchmark_repetitions=5]
#include "bench_floor.hpp"
#include "bench_maps.hpp"
#include "bench_ratio_reporter.hpp"

#include "backend/backend.hpp"
#include "params/param_table.hpp"
#include "relight/frame.hpp"
#include "relight/prepared_map.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

namespace {

using namespace vitrail;

FrameConstants frame_for(const PreparedMap& pm) {
  Params p = default_params();
  FrameGeometry g{pm.width(), pm.height(), pm.window_width_m, pm.window_height_m};
  return *make_frame(p, g);
}

void BM_RelightPaperCpu(benchmark::State& state) {
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  const PreparedMap& pm = bench::window_like_map(W, H);
  auto backend = make_cpu_backend(0);
  (void)backend->load(pm);
  const FrameConstants f = frame_for(pm);
  LinearRGB out(W, H, 3);
  for (auto _ : state) {
    (void)backend->render(f, out);
    benchmark::DoNotOptimize(out.plane(0));
    benchmark::ClobberMemory();
  }
  state.counters["Mpix/s"] = benchmark::Counter(static_cast<double>(W) * H * static_cast<double>(state.iterations()) / 1e6,
                                                benchmark::Counter::kIsRate);
}

// The floor: same bytes in (9 planes) and out (3 planes), same threads and row blocks.
void BM_BandwidthFloor(benchmark::State& state) {
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  const PreparedMap& pm = bench::window_like_map(W, H);
  LinearRGB out(W, H, 3);
  for (auto _ : state) {
    bench::bandwidth_floor(pm, out, 0);
    benchmark::DoNotOptimize(out.plane(0));
    benchmark::ClobberMemory();
  }
  state.counters["Mpix/s"] = benchmark::Counter(static_cast<double>(W) * H * static_cast<double>(state.iterations()) / 1e6,
                                                benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RelightPaperCpu)->Args({1920, 1080})->Args({3840, 2160})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BandwidthFloor)->Args({1920, 1080})->Args({3840, 2160})->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  vitrail::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nrelight vs bandwidth floor (CI fails above 6x at 1920x1080: tests/bench/kernel_speed_check):\n");
  for (const char* size : {"1920/1080", "3840/2160"})
    reporter.print_ratio(std::string("  ") + size, std::string("BM_RelightPaperCpu/") + size,
                         std::string("BM_BandwidthFloor/") + size);
  const double t4k = reporter.seconds("BM_RelightPaperCpu/3840/2160");
  if (t4k > 0) std::printf("paper model at 3840x2160: %.0f Mpixel/s\n", 3840.0 * 2160.0 / t4k / 1e6);
  benchmark::Shutdown();
  return 0;
}
