// Map source I/O at photo size: write_map_source and read_map_source on a 4000x3000 map
// (by default) that looks like what `vitrail segment` draws -- Voronoi pieces of constant
// colour, anti-aliased lead came, thickness and normals varying smoothly across each sheet.
// Random noise would compress far worse than a real map and mislead the timings.
//
// Prints the best and median wall time of each over --reps runs, the file size, and checks
// that (1) every run wrote the same bytes, (2) the bytes do not depend on OpenEXR's thread
// count (exr_threads 1 against the default), (3) the map reads back losslessly (every value
// equals the written one after rounding to the stored type: half or float).
//
//   build/tests/bench/map_io_bench [--width 4000] [--height 3000] [--reps 3] [--dir /tmp]

#include "mapsource/map_source.hpp"

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace {

using namespace vitrail;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A window of Voronoi pieces on a jittered grid of `cell` pixels, drawn the way
// segment/draw_map.cpp draws one: a came of constant width centred on each boundary with a
// one-pixel coverage ramp; per piece a colour, a thickness and a tilt; a smooth ream over the
// whole sheet on thickness and normals.
MapSource tiled_map(int W, int H, int cell, unsigned seed) {
  MapSource m = make_blank_map(W, H, 3.0f);
  m.has_thickness = m.has_normals = m.has_tiles = true;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const int gw = W / cell + 2, gh = H / cell + 2;
  struct Piece {
    float x, y, r, g, b, d, tx, ty;
  };
  std::vector<Piece> pieces(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh));
  for (int j = 0; j < gh; ++j)
    for (int i = 0; i < gw; ++i) {
      Piece& p = pieces[static_cast<std::size_t>(j) * gw + i];
      p.x = (static_cast<float>(i) - 0.5f + u01(rng)) * static_cast<float>(cell);
      p.y = (static_cast<float>(j) - 0.5f + u01(rng)) * static_cast<float>(cell);
      p.r = u01(rng), p.g = u01(rng), p.b = u01(rng);
      p.d = 2.0f + 2.0f * u01(rng);
      p.tx = 0.1f * (u01(rng) - 0.5f), p.ty = 0.1f * (u01(rng) - 0.5f);
    }
  const float half_came = 3.0f;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
      int k1 = -1, k2 = -1;
      float d1 = 1e30f, d2 = 1e30f;
      for (int j = y / cell - 1; j <= y / cell + 2; ++j)
        for (int i = x / cell - 1; i <= x / cell + 2; ++i) {
          if (i < 0 || j < 0 || i >= gw || j >= gh) continue;
          const int k = j * gw + i;
          const Piece& p = pieces[static_cast<std::size_t>(k)];
          const float d = (p.x - px) * (p.x - px) + (p.y - py) * (p.y - py);
          if (d < d1) {
            d2 = d1, k2 = k1, d1 = d, k1 = k;
          } else if (d < d2) {
            d2 = d, k2 = k;
          }
        }
      const Piece& p1 = pieces[static_cast<std::size_t>(k1)];
      const Piece& p2 = pieces[static_cast<std::size_t>(k2)];
      // Distance from the pixel to the bisector of its two nearest seeds.
      const float inside = (d2 - d1) / (2.0f * std::hypot(p2.x - p1.x, p2.y - p1.y));
      const float cov = std::clamp(inside - half_came + 0.5f, 0.0f, 1.0f);
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      if (cov <= 0.0f) { // lead: black, tile 0, flat, reference thickness
        for (int c : {ch_r, ch_g, ch_b, ch_a}) m.planes.plane(c)[i] = 0.0f;
        continue;
      }
      m.planes.plane(ch_a)[i] = cov;
      m.planes.plane(ch_r)[i] = p1.r;
      m.planes.plane(ch_g)[i] = p1.g;
      m.planes.plane(ch_b)[i] = p1.b;
      m.planes.plane(ch_tile)[i] = static_cast<float>(k1 + 1);
      const float wx = 0.013f * px, wy = 0.017f * py;
      m.planes.plane(ch_thickness)[i] = p1.d + 0.15f * std::sin(wx + 0.7f * wy);
      const float sx = p1.tx + 0.03f * std::cos(wx) * std::sin(wy);
      const float sy = p1.ty + 0.03f * std::sin(wx + wy);
      const float len = std::sqrt(sx * sx + sy * sy + 1.0f);
      m.planes.plane(ch_nx)[i] = -sx / len;
      m.planes.plane(ch_ny)[i] = -sy / len;
      m.planes.plane(ch_nz)[i] = 1.0f / len;
    }
  return m;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

struct Stats {
  double best = 0, median = 0;
};

Stats stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t.front(), t[t.size() / 2]};
}

} // namespace

int main(int argc, char** argv) {
  int W = 4000, H = 3000, reps = 3;
  std::string dir = "/tmp";
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a];
    if (k == "--width") W = std::atoi(argv[a + 1]);
    else if (k == "--height") H = std::atoi(argv[a + 1]);
    else if (k == "--reps") reps = std::max(1, std::atoi(argv[a + 1]));
    else if (k == "--dir") dir = argv[a + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const std::string path = dir + "/map_io_bench_" + std::to_string(::getpid()) + ".exr";

  auto t0 = Clock::now();
  const MapSource map = tiled_map(W, H, 60, 1);
  std::printf("map %dx%d (%.1f Mpx), generated in %.2f s\n", W, H, 1e-6 * W * H, seconds_since(t0));

  std::vector<double> wt, rt;
  std::uint64_t hash = 0;
  bool same_bytes = true;
  std::size_t size = 0;
  for (int r = 0; r < reps; ++r) {
    t0 = Clock::now();
    const Status st = write_map_source(map, path, 3.0, 1.0, {{"vitrail:bench", "1"}});
    wt.push_back(seconds_since(t0));
    if (!st) {
      std::fprintf(stderr, "write failed: %s\n", st.error().message.c_str());
      return 1;
    }
    const std::string bytes = file_bytes(path);
    size = bytes.size();
    const std::uint64_t h = fnv1a(bytes);
    if (r > 0 && h != hash) same_bytes = false;
    hash = h;

    t0 = Clock::now();
    auto back = read_map_source(path, MapReadOptions{});
    rt.push_back(seconds_since(t0));
    if (!back) {
      std::fprintf(stderr, "read failed: %s\n", back.error().message.c_str());
      return 1;
    }
    if (r == 0) { // lossless: what was stored is what comes back
      std::size_t bad = 0;
      for (int c = 0; c < map_channel_count; ++c) {
        const bool full = c == ch_thickness || c == ch_tile;
        const float* a = map.planes.plane(c);
        const float* b = back->planes.plane(c);
        for (std::size_t i = 0; i < map.planes.pixels(); ++i) {
          float want = full ? a[i] : static_cast<float>(half(a[i]));
          if (c >= ch_nx && c <= ch_nz) { // the reader renormalises normals: compare loosely
            if (std::fabs(want - b[i]) > 2e-3f) ++bad;
          } else if (want != b[i]) {
            ++bad;
          }
        }
      }
      std::printf("read back: %zu values differ from the stored ones\n", bad);
      if (bad) return 1;
    }
  }
  const Stats w = stats(wt), rd = stats(rt);
  std::printf("write_map_source: best %.3f s, median %.3f s over %d runs; %.1f MB (%.2f bytes/px)\n",
              w.best, w.median, reps, 1e-6 * static_cast<double>(size),
              static_cast<double>(size) / (static_cast<double>(W) * H));
  std::printf("read_map_source:  best %.3f s, median %.3f s\n", rd.best, rd.median);
  std::printf("same bytes every run: %s\n", same_bytes ? "yes" : "NO");

  // OpenEXR compresses line blocks on its thread pool; the bytes must not depend on it.
  OIIO::attribute("exr_threads", 1);
  const Status st1 = write_map_source(map, path, 3.0, 1.0, {{"vitrail:bench", "1"}});
  const bool thread_free = st1 && fnv1a(file_bytes(path)) == hash;
  std::printf("same bytes with exr_threads=1: %s\n", thread_free ? "yes" : "NO");
  ::unlink(path.c_str());
  return same_bytes && thread_free ? 0 : 1;
}
