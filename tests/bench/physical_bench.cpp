// The physical model's cost against the paper model's, measured in the same process on the
// same window-like map: the CPU back end at 1920x1080 and 3840x2160, the GL pass (OSMesa) at
// 1920x1080, and the once-per-map spectral fit of the glass colours.
//   build/tests/bench/physical_bench [--benchmark_repetitions=3]
#include "bench_maps.hpp"
#include "bench_ratio_reporter.hpp"

#include "backend/backend.hpp"
#include "backend/gl/gl_backend.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "spectral/glass_spectra.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>

namespace {

using namespace vitrail;

ModelFrame frame_for(const PreparedMap& pm, const char* model) {
  Params p = default_params();
  p.model.model = model;
  p.light.pos = Vec3{0.3, 0.4, -1.5}; // a point light and a perspective eye: the costliest path
  p.view.eye = Vec3{0.1, 0.0, 1.2};
  return *make_model_frame(p, FrameGeometry{pm.width(), pm.height(), pm.window_width_m, pm.window_height_m});
}

std::unique_ptr<Backend> make_backend(benchmark::State& state, bool gl) {
  if (!gl) return make_cpu_backend(0);
  auto ctx = gl::make_osmesa_context();
  if (!ctx) return state.SkipWithError(ctx.error().what().c_str()), nullptr;
  auto b = gl::make_gl_backend(std::move(*ctx), gl::GlOptions{}, 0);
  if (!b) return state.SkipWithError(b.error().what().c_str()), nullptr;
  return std::move(*b);
}

void frames(benchmark::State& state, bool gl, bool physical) {
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  const PreparedMap& pm = physical ? bench::window_like_physical_map(W, H) : bench::window_like_map(W, H);
  auto backend = make_backend(state, gl);
  if (!backend) return;
  if (!backend->load(pm).ok()) return state.SkipWithError("load failed");
  const ModelFrame mf = frame_for(pm, physical ? "physical" : "paper");
  LinearRGB out(W, H, 3);
  if (!render_model(*backend, mf, out).ok()) return state.SkipWithError("render failed"); // warm-up (JIT)
  for (auto _ : state) {
    if (!render_model(*backend, mf, out).ok()) return state.SkipWithError("render failed");
    benchmark::DoNotOptimize(out.plane(0));
    benchmark::ClobberMemory();
  }
  state.counters["Mpix/s"] = benchmark::Counter(static_cast<double>(W) * H * static_cast<double>(state.iterations()) / 1e6,
                                                benchmark::Counter::kIsRate);
}

void BM_PaperCpu(benchmark::State& s) { frames(s, false, false); }
void BM_PhysicalCpu(benchmark::State& s) { frames(s, false, true); }
void BM_PaperGl(benchmark::State& s) { frames(s, true, false); }
void BM_PhysicalGl(benchmark::State& s) { frames(s, true, true); }

// The spectral fit alone (spectral::fit_glass_spectra, once per map) of a map holding 4096
// distinct glass colours: 1024x1024 in tiles of 16 px.  The count is checked, not assumed.
void BM_FitGlassSpectra(benchmark::State& state) {
  const MapSource m = bench::window_like_source(1024, 1024, 16);
  auto cs = spectral::colour_system();
  if (!cs) return state.SkipWithError(cs.error().what().c_str());
  Planes coeffs(m.width(), m.height(), 3);
  std::size_t colours = 0;
  for (auto _ : state) {
    const spectral::GlassSpectraStats s = spectral::fit_glass_spectra(**cs, m, coeffs, 0, 0);
    colours = s.distinct_colours;
    benchmark::DoNotOptimize(coeffs.plane(0));
  }
  if (colours < 4000) return state.SkipWithError(("the map holds only " + std::to_string(colours) + " colours").c_str());
  state.counters["colours"] = static_cast<double>(colours);
  state.counters["colours/s"] =
      benchmark::Counter(static_cast<double>(colours) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PaperCpu)->Args({1920, 1080})->Args({3840, 2160})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PhysicalCpu)->Args({1920, 1080})->Args({3840, 2160})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PaperGl)->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PhysicalGl)->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FitGlassSpectra)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  vitrail::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nphysical model / paper model, same map, same back end:\n");
  reporter.print_ratio("  cpu 1920x1080", "BM_PhysicalCpu/1920/1080", "BM_PaperCpu/1920/1080");
  reporter.print_ratio("  cpu 3840x2160", "BM_PhysicalCpu/3840/2160", "BM_PaperCpu/3840/2160");
  reporter.print_ratio("  gl  1920x1080", "BM_PhysicalGl/1920/1080", "BM_PaperGl/1920/1080");
  std::printf("gl / cpu, physical model at 1920x1080:\n");
  reporter.print_ratio("  ", "BM_PhysicalGl/1920/1080", "BM_PhysicalCpu/1920/1080");
  benchmark::Shutdown();
  return 0;
}
