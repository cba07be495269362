#include "mapsource/map_source.hpp"

#include "core/atomic_file.hpp"
#include "core/parallel.hpp"
#include "params/param_table.hpp"

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#ifdef __F16C__
#include <immintrin.h>
#endif

namespace vitrail {

namespace OIIO = OIIO_NAMESPACE;

namespace {

// Colours, coverage and normals are fine in half; thickness and tile ids are not (half holds
// integers exactly only up to 2048).
bool stored_as_float(int c) { return c == ch_thickness || c == ch_tile; }

// Rows handed to the EXR writer per call: a multiple of every scanline compression's block
// height (16 for zip, 32 for piz), large enough to keep OpenEXR's compression threads busy,
// small enough that the packed copy stays a few tens of MB instead of a second whole image.
constexpr int strip_rows = 256;

// A row of floats to half floats, rounding to nearest even as OIIO's (Imath's) half does.
// With F16C (any x86-64 CPU with AVX2) eight at a time: the same bits, since both round to
// nearest even and the map's samples are finite (tests/unit/map_source_test.cpp compares
// the two on every float class); 0.2 s of a 12 MP map's write otherwise.
void to_halves(const float* src, std::uint16_t* dst, int n) {
  int x = 0;
#ifdef __F16C__
  for (; x + 8 <= n; x += 8) {
    const __m128i h = _mm256_cvtps_ph(_mm256_loadu_ps(src + x), _MM_FROUND_TO_NEAREST_INT);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + x), h);
  }
#endif
  for (; x < n; ++x) {
    const half h(src[x]);
    std::memcpy(dst + x, &h, sizeof h);
  }
}

} // namespace

// Where the time went (4000x3000, 2 cores): about 3 s of CPU in zlib (zip, level 4), and
// about 0.8 s in OIIO converting an interleaved float buffer to the per-channel half/float
// layout, which it does one value at a time.  So: samples are packed here, in the file's own
// layout, in parallel, and written without conversion; and the compression is RLE, which is
// lossless and needs about a fifth of zip's CPU for under twice the size (see
// tests/bench/map_io_bench.cpp).  The bytes depend neither on our thread count (each row is
// packed alone) nor on OpenEXR's (scanline blocks are written in increasing y).
Status write_map_source(const MapSource& map, const std::string& path, double ref_thickness_mm,
                        double window_width_m, const Attributes& extra, PendingFiles* defer_commit) {
  VT_TRY(check_destination(path));
  const int W = map.width(), H = map.height();
  // The paint channel only when the map has paint: a map without it reads as paint 0, and
  // maps made before paint existed keep their bytes.
  const int nch = map.has_paint ? map_channel_count : ch_paint;
  OIIO::ImageSpec spec(W, H, nch, OIIO::TypeFloat);
  spec.channelnames.clear();
  spec.channelformats.clear();
  std::size_t pixel_bytes = 0;
  for (int c = 0; c < nch; ++c) {
    spec.channelnames.emplace_back(map_channel_names[c]);
    spec.channelformats.push_back(stored_as_float(c) ? OIIO::TypeFloat : OIIO::TypeHalf);
    pixel_bytes += stored_as_float(c) ? sizeof(float) : sizeof(half);
  }
  spec.alpha_channel = ch_a;
  spec.attribute("compression", "rle");
  spec.attribute("vitrail:ref_thickness_mm", static_cast<float>(ref_thickness_mm));
  spec.attribute("vitrail:window_width_m", static_cast<float>(window_width_m));
  for (const auto& [k, v] : map.attributes) spec.attribute(k, v);
  for (const auto& [k, v] : extra) spec.attribute(k, v);
  spec.attribute("DateTime", ""); // no time stamp: same map, same bytes

  auto owned = std::make_unique<AtomicFile>(path);
  AtomicFile& file = *owned;
  VT_TRY(file.status());
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) return Error::output(path, "OpenEXR writer unavailable: " + OIIO::geterror());
  if (!out->open(file.temp_path(), spec))
    return Error::output(path, "cannot write: " + out->geterror());

  const std::size_t row_bytes = static_cast<std::size_t>(W) * pixel_bytes;
  std::vector<unsigned char> strip(row_bytes * static_cast<std::size_t>(std::min(H, strip_rows)));
  for (int y0 = 0; y0 < H; y0 += strip_rows) {
    const int y1 = std::min(H, y0 + strip_rows);
    parallel_rows(y1 - y0, 0, [&](int r0, int r1) {
      // Per row: the half channels converted plane by plane (vectorised), then every pixel's
      // samples written one after the other, so that the strip is filled in address order.
      std::vector<std::uint16_t> halves(static_cast<std::size_t>(W) * nch);
      const float* floats[map_channel_count] = {};
      const std::uint16_t* halfs[map_channel_count] = {};
      for (int r = r0; r < r1; ++r) {
        for (int c = 0; c < nch; ++c) {
          const float* row = map.planes.row(c, y0 + r);
          if (stored_as_float(c)) {
            floats[c] = row;
          } else {
            std::uint16_t* h = halves.data() + static_cast<std::size_t>(c) * W;
            to_halves(row, h, W);
            halfs[c] = h;
          }
        }
        unsigned char* d = strip.data() + static_cast<std::size_t>(r) * row_bytes;
        for (int x = 0; x < W; ++x)
          for (int c = 0; c < nch; ++c) {
            if (floats[c]) {
              std::memcpy(d, floats[c] + x, sizeof(float));
              d += sizeof(float);
            } else {
              std::memcpy(d, halfs[c] + x, sizeof(std::uint16_t));
              d += sizeof(std::uint16_t);
            }
          }
      }
    });
    // TypeUnknown: the buffer is already in the file's per-channel types.
    if (!out->write_scanlines(y0, y1, 0, OIIO::TypeUnknown, strip.data()))
      return Error::output(path, "cannot write: " + out->geterror());
  }
  if (!out->close()) return Error::output(path, "cannot write: " + out->geterror());
  if (defer_commit) {
    defer_commit->push_back(std::move(owned));
    return {};
  }
  return file.commit();
}

} // namespace vitrail
