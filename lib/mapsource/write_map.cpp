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
struct MapStripWriter::Impl {
  std::string path;
  int width = 0, height = 0, nch = 0, next_row = 0;
  std::size_t pixel_bytes = 0;
  std::unique_ptr<AtomicFile> file;
  std::unique_ptr<OIIO::ImageOutput> out;
  PendingFiles* defer_commit = nullptr;
  std::vector<unsigned char> strip;
};

MapStripWriter::MapStripWriter() : impl_(std::make_unique<Impl>()) {}
MapStripWriter::~MapStripWriter() = default;

Status MapStripWriter::open(const std::string& path, int width, int height, bool has_paint, double ref_thickness_mm,
                            double window_width_m, const Attributes& attributes, PendingFiles* defer_commit) {
  Impl& m = *impl_;
  VT_TRY(check_destination(path));
  m.path = path;
  m.width = width, m.height = height;
  // The paint channel only when the map has paint: a map without it reads as paint 0, and
  // maps made before paint existed keep their bytes.
  m.nch = has_paint ? map_channel_count : ch_paint;
  OIIO::ImageSpec spec(width, height, m.nch, OIIO::TypeFloat);
  spec.channelnames.clear();
  spec.channelformats.clear();
  m.pixel_bytes = 0;
  for (int c = 0; c < m.nch; ++c) {
    spec.channelnames.emplace_back(map_channel_names[c]);
    spec.channelformats.push_back(stored_as_float(c) ? OIIO::TypeFloat : OIIO::TypeHalf);
    m.pixel_bytes += stored_as_float(c) ? sizeof(float) : sizeof(half);
  }
  spec.alpha_channel = ch_a;
  spec.attribute("compression", "rle");
  spec.attribute("vitrail:ref_thickness_mm", static_cast<float>(ref_thickness_mm));
  spec.attribute("vitrail:window_width_m", static_cast<float>(window_width_m));
  for (const auto& [k, v] : attributes) spec.attribute(k, v);
  spec.attribute("DateTime", ""); // no time stamp: same map, same bytes

  m.file = std::make_unique<AtomicFile>(path);
  VT_TRY(m.file->status());
  m.defer_commit = defer_commit;
  m.out = OIIO::ImageOutput::create("openexr");
  if (!m.out) return Error::output(path, "OpenEXR writer unavailable: " + OIIO::geterror());
  if (!m.out->open(m.file->temp_path(), spec)) return Error::output(path, "cannot write: " + m.out->geterror());
  m.strip.assign(static_cast<std::size_t>(width) * m.pixel_bytes * static_cast<std::size_t>(std::min(height, rows_per_strip)), 0);
  m.next_row = 0;
  return {};
}

Status MapStripWriter::write(int y0, int y1, const std::function<const float*(int c, int y)>& row) {
  Impl& m = *impl_;
  if (!m.out || y0 != m.next_row || y1 <= y0 || y1 > m.height || y1 - y0 > rows_per_strip)
    return Error::runtime(m.path, "map rows written out of order");
  const int W = m.width, nch = m.nch;
  const std::size_t row_bytes = static_cast<std::size_t>(W) * m.pixel_bytes;
  parallel_rows(y1 - y0, 0, [&](int r0, int r1) {
    // Per row: the half channels converted plane by plane (vectorised), then every pixel's
    // samples written one after the other, so that the strip is filled in address order.
    std::vector<std::uint16_t> halves(static_cast<std::size_t>(W) * nch);
    const float* floats[map_channel_count] = {};
    const std::uint16_t* halfs[map_channel_count] = {};
    for (int r = r0; r < r1; ++r) {
      for (int c = 0; c < nch; ++c) {
        const float* src = row(c, y0 + r);
        floats[c] = nullptr;
        halfs[c] = nullptr;
        if (stored_as_float(c)) {
          floats[c] = src;
        } else {
          std::uint16_t* h = halves.data() + static_cast<std::size_t>(c) * W;
          to_halves(src, h, W);
          halfs[c] = h;
        }
      }
      unsigned char* d = m.strip.data() + static_cast<std::size_t>(r) * row_bytes;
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
  if (!m.out->write_scanlines(y0, y1, 0, OIIO::TypeUnknown, m.strip.data()))
    return Error::output(m.path, "cannot write: " + m.out->geterror());
  m.next_row = y1;
  return {};
}

Status MapStripWriter::close() {
  Impl& m = *impl_;
  if (!m.out) return Error::runtime(m.path, "map writer was not opened");
  if (m.next_row != m.height) return Error::runtime(m.path, "map closed before its last row");
  if (!m.out->close()) return Error::output(m.path, "cannot write: " + m.out->geterror());
  m.out.reset();
  m.strip = {};
  if (m.defer_commit) {
    m.defer_commit->push_back(std::move(m.file));
    return {};
  }
  return m.file->commit();
}

Status write_map_source(const MapSource& map, const std::string& path, double ref_thickness_mm,
                        double window_width_m, const Attributes& extra, PendingFiles* defer_commit) {
  Attributes attributes = map.attributes;
  attributes.insert(attributes.end(), extra.begin(), extra.end());
  MapStripWriter writer;
  VT_TRY(writer.open(path, map.width(), map.height(), map.has_paint, ref_thickness_mm, window_width_m, attributes,
                     defer_commit));
  for (int y0 = 0; y0 < map.height(); y0 += MapStripWriter::rows_per_strip) {
    const int y1 = std::min(map.height(), y0 + MapStripWriter::rows_per_strip);
    VT_TRY(writer.write(y0, y1, [&](int c, int y) { return map.planes.row(c, y); }));
  }
  return writer.close();
}

} // namespace vitrail
