#include "spectral/glass_spectra.hpp"

#include "core/parallel.hpp"
#include "core/srgb.hpp"
#include "spectral/sigmoid_fit.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace vitrail::spectral {
namespace {

constexpr double levels = 4095.0;

std::uint64_t quantise(float r, float g, float b) {
  auto q = [](float v) {
    const double e = linear_to_srgb(std::clamp(static_cast<double>(v), 0.0, 1.0));
    return static_cast<std::uint64_t>(std::lround(e * levels));
  };
  return (q(r) << 24) | (q(g) << 12) | q(b);
}

Vec3d dequantise(std::uint64_t key) {
  auto d = [](std::uint64_t v) { return srgb_to_linear(static_cast<double>(v & 4095u) / levels); };
  return {d(key >> 24), d(key >> 12), d(key)};
}

// Keys of a row span's glass pixels, one per run of equal colours (pieces are runs).
template <class F> void for_each_run(const MapSource& map, int y, F&& f) {
  const float* r = map.planes.row(ch_r, y);
  const float* g = map.planes.row(ch_g, y);
  const float* b = map.planes.row(ch_b, y);
  const float* a = map.planes.row(ch_a, y);
  const int W = map.width();
  std::uint64_t key = 0;
  bool have = false;
  float pr = 0, pg = 0, pb = 0;
  for (int x = 0; x < W; ++x) {
    if (!(a[x] > 0)) {
      f(x, false, 0);
      continue;
    }
    if (!have || r[x] != pr || g[x] != pg || b[x] != pb) {
      key = quantise(r[x], g[x], b[x]);
      pr = r[x], pg = g[x], pb = b[x], have = true;
    }
    f(x, true, key);
  }
}

} // namespace

GlassSpectraStats fit_glass_spectra(const ColourSystem& cs, const MapSource& map, Planes& out, int first_plane,
                                    int threads) {
  const int H = map.height();
  // 1. The distinct colours.
  std::vector<std::uint64_t> keys;
  {
    std::unordered_map<std::uint64_t, char> seen;
    std::uint64_t last = ~0ull;
    for (int y = 0; y < H; ++y)
      for_each_run(map, y, [&](int, bool glass, std::uint64_t key) {
        if (!glass || key == last) return;
        last = key;
        if (seen.emplace(key, 0).second) keys.push_back(key);
      });
  }
  std::sort(keys.begin(), keys.end());

  // 2. One fit per colour.  Sorted keys are neighbours in colour, so each fit starts from the
  // previous one's solution within fixed chunks (fixed whatever --threads is: the same
  // coefficients for every thread count).
  std::vector<Vec3d> coeffs(keys.size());
  std::vector<double> error(keys.size(), 0);
  constexpr int chunk = 64;
  const int chunks = static_cast<int>((keys.size() + chunk - 1) / chunk);
  parallel_rows(chunks, threads, [&](int c0, int c1) {
    for (int c = c0; c < c1; ++c) {
      const std::size_t begin = static_cast<std::size_t>(c) * chunk;
      const std::size_t end = std::min(keys.size(), begin + chunk);
      for (std::size_t i = begin; i < end; ++i) {
        const SigmoidFit fit = fit_sigmoid(cs, dequantise(keys[i]), i > begin ? &coeffs[i - 1] : nullptr);
        coeffs[i] = fit.c;
        error[i] = fit.delta_e;
      }
    }
  }, 1);

  // 3. Each pixel's coefficients.
  std::unordered_map<std::uint64_t, std::size_t> index;
  index.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) index.emplace(keys[i], i);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o0 = out.row(first_plane, y);
      float* o1 = out.row(first_plane + 1, y);
      float* o2 = out.row(first_plane + 2, y);
      std::uint64_t last = ~0ull;
      std::size_t at = 0;
      for_each_run(map, y, [&](int x, bool glass, std::uint64_t key) {
        if (!glass) {
          o0[x] = o1[x] = o2[x] = 0.0f;
          return;
        }
        if (key != last) at = index.at(key), last = key;
        o0[x] = static_cast<float>(coeffs[at][0]);
        o1[x] = static_cast<float>(coeffs[at][1]);
        o2[x] = static_cast<float>(coeffs[at][2]);
      });
    }
  });

  GlassSpectraStats s;
  s.distinct_colours = keys.size();
  for (double e : error) s.worst_delta_e = std::max(s.worst_delta_e, e);
  return s;
}

} // namespace vitrail::spectral
