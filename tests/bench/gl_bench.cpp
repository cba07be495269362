// The GL pass (OSMesa) against the CPU back end, measured in the same process:
//   - steady state: one map loaded, then frame after frame (a `sequence`), at 1920x1080 and
//     3840x2160, GL and CPU;
//   - first frame: what one `relight` pays before its pixels exist: for GL the context, the
//     shader compile and link, the upload and the first draw (where llvmpipe JIT-compiles the
//     shader); for the CPU the same load + first render.
//   build/tests/bench/gl_bench [--benchmark_repetitions=3]
// Mesa's shader cache changes the first frame: compare with MESA_SHADER_CACHE_DISABLE=true.
#include "bench_maps.hpp"
#include "bench_ratio_reporter.hpp"

#include "backend/backend.hpp"
#include "backend/gl/gl_backend.hpp"
#include "params/param_table.hpp"
#include "relight/frame.hpp"
#include "relight/prepared_map.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>

namespace {

using namespace vitrail;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}


// A point light and a perspective eye: the costliest path of the model.
FrameConstants frame_for(const PreparedMap& pm, int i) {
  Params p = default_params();
  p.light.pos = Vec3{0.3 * std::sin(0.1 * i), 0.4, -1.5};
  p.view.eye = Vec3{0.1, 0.0, 1.2};
  FrameGeometry g{pm.width(), pm.height(), pm.window_width_m, pm.window_height_m};
  return *make_frame(p, g);
}

std::unique_ptr<Backend> make_gl_or_report(benchmark::State& state) {
  auto ctx = gl::make_osmesa_context();
  if (!ctx) {
    state.SkipWithError(ctx.error().what().c_str());
    return nullptr;
  }
  auto b = gl::make_gl_backend(std::move(*ctx), gl::GlOptions{}, 0);
  if (!b) {
    state.SkipWithError(b.error().what().c_str());
    return nullptr;
  }
  return std::move(*b);
}

void set_rate(benchmark::State& state, int W, int H) {
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.counters["Mpix/s"] = benchmark::Counter(
      static_cast<double>(W) * H * static_cast<double>(state.iterations()) / 1e6,
      benchmark::Counter::kIsRate);
}

void steady(benchmark::State& state, std::unique_ptr<Backend> backend) {
  if (!backend) return;
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  const PreparedMap& pm = bench::window_like_map(W, H);
  if (!backend->load(pm).ok()) return state.SkipWithError("load failed");
  LinearRGB out(W, H, 3);
  if (!backend->render(frame_for(pm, 0), out).ok()) return state.SkipWithError("render failed");
  int i = 1;
  for (auto _ : state) {
    if (!backend->render(frame_for(pm, i++), out).ok()) return state.SkipWithError("render failed");
    benchmark::DoNotOptimize(out.plane(0));
    benchmark::ClobberMemory();
  }
  set_rate(state, W, H);
}

void BM_FrameGl(benchmark::State& state) { steady(state, make_gl_or_report(state)); }
void BM_FrameCpu(benchmark::State& state) { steady(state, make_cpu_backend(0)); }

// Whole first frame, with its parts as counters (seconds, averaged over the iterations).
void BM_FirstFrameGl(benchmark::State& state) {
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  const PreparedMap& pm = bench::window_like_map(W, H);
  double t_ctx = 0, t_prog = 0, t_load = 0, t_draw = 0;
  LinearRGB out(W, H, 3);
  for (auto _ : state) {
    auto t0 = Clock::now();
    auto ctx = gl::make_osmesa_context();
    if (!ctx) return state.SkipWithError(ctx.error().what().c_str());
    t_ctx += seconds_since(t0);
    t0 = Clock::now();
    auto b = gl::make_gl_backend(std::move(*ctx), gl::GlOptions{}, 0);
    if (!b) return state.SkipWithError(b.error().what().c_str());
    t_prog += seconds_since(t0);
    t0 = Clock::now();
    if (!(*b)->load(pm).ok()) return state.SkipWithError("load failed");
    t_load += seconds_since(t0);
    t0 = Clock::now();
    if (!(*b)->render(frame_for(pm, 0), out).ok()) return state.SkipWithError("render failed");
    t_draw += seconds_since(t0);
    benchmark::DoNotOptimize(out.plane(0));
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["context_ms"] = 1e3 * t_ctx / n;
  state.counters["compile_ms"] = 1e3 * t_prog / n;
  state.counters["upload_ms"] = 1e3 * t_load / n;
  state.counters["first_draw_ms"] = 1e3 * t_draw / n;
}

void BM_FirstFrameCpu(benchmark::State& state) {
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  const PreparedMap& pm = bench::window_like_map(W, H);
  LinearRGB out(W, H, 3);
  for (auto _ : state) {
    auto b = make_cpu_backend(0);
    if (!b->load(pm).ok() || !b->render(frame_for(pm, 0), out).ok())
      return state.SkipWithError("cpu failed");
    benchmark::DoNotOptimize(out.plane(0));
  }
}

#define VT_SIZES ->Args({1920, 1080})->Args({3840, 2160})->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_FrameGl) VT_SIZES;
BENCHMARK(BM_FrameCpu) VT_SIZES;
BENCHMARK(BM_FirstFrameGl) VT_SIZES->Iterations(4);
BENCHMARK(BM_FirstFrameCpu) VT_SIZES->Iterations(4);

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  vitrail::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nGL time / CPU time (same run; > 1: the CPU is faster):\n");
  for (const char* size : {"1920/1080", "3840/2160"}) {
    const std::string s = std::string("/") + size;
    reporter.print_ratio(std::string("  steady frame ") + size,
                         "BM_FrameGl" + s, "BM_FrameCpu" + s);
    reporter.print_ratio(std::string("  first frame  ") + size,
                         "BM_FirstFrameGl" + s,
                         "BM_FirstFrameCpu" + s);
  }
  benchmark::Shutdown();
  return 0;
}
