#include "web/page_textures.hpp"

#include "core/parallel.hpp"
#include "model/output_encoding.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

namespace vitrail {
namespace {

std::uint8_t code_of(float v01) {
  const float c = std::clamp(v01, 0.0f, 1.0f) * 255.0f + 0.5f;
  return static_cast<std::uint8_t>(c);
}

// What the shader's texelFetch of an RGB8 texture gives for a code.
float unit_of(std::uint8_t c) { return static_cast<float>(c) * (1.0f / 255.0f); }

} // namespace

PageTextures quantise_for_page(const MapSource& map, int threads) {
  PageTextures t;
  t.width = map.width();
  t.height = map.height();
  const std::size_t n = static_cast<std::size_t>(t.width) * t.height * 3;
  t.glass.resize(n);
  t.cover.resize(n);
  t.normal.resize(n);
  const Planes& p = map.planes;
  const float* d = p.plane(ch_thickness);
  const std::size_t pixels = static_cast<std::size_t>(t.width) * t.height;
  if (pixels > 0) {
    const auto [lo, hi] = std::minmax_element(d, d + pixels);
    t.thickness_lo_mm = *lo;
    t.thickness_hi_mm = *hi;
  }
  const float span = t.thickness_hi_mm - t.thickness_lo_mm;
  const float inv_span = span > 0 ? 1.0f / span : 0.0f;
  parallel_rows(t.height, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * t.width * 3;
      for (int x = 0; x < t.width; ++x) {
        const std::size_t o = row + static_cast<std::size_t>(x) * 3;
        for (int c = 0; c < 3; ++c) {
          t.glass[o + c] = code_of(glsl::srgb_encode(std::clamp(p.row(ch_r + c, y)[x], 0.0f, 1.0f)));
          t.normal[o + c] = code_of(0.5f * p.row(ch_nx + c, y)[x] + 0.5f);
        }
        t.cover[o + 0] = code_of(p.row(ch_a, y)[x]);
        t.cover[o + 1] = code_of(p.row(ch_paint, y)[x]);
        t.cover[o + 2] = code_of((p.row(ch_thickness, y)[x] - t.thickness_lo_mm) * inv_span);
      }
    }
  });
  return t;
}

MapSource decode_page_map(const PageTextures& t, const MapSource& like) {
  MapSource m = make_blank_map(t.width, t.height);
  m.has_thickness = true;
  m.has_normals = true;
  m.has_paint = true;
  m.has_tiles = like.has_tiles;
  m.ref_thickness_mm = like.ref_thickness_mm;
  m.window_width_m = like.window_width_m;
  m.attributes = like.attributes;
  const float span = t.thickness_hi_mm - t.thickness_lo_mm;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const std::size_t o = (static_cast<std::size_t>(y) * t.width + x) * 3;
      for (int c = 0; c < 3; ++c) m.planes.row(ch_r + c, y)[x] = glsl::srgb_decode(unit_of(t.glass[o + c]));
      m.planes.row(ch_a, y)[x] = unit_of(t.cover[o + 0]);
      m.planes.row(ch_paint, y)[x] = unit_of(t.cover[o + 1]);
      m.planes.row(ch_thickness, y)[x] = t.thickness_lo_mm + span * unit_of(t.cover[o + 2]);
      // As the shader: normalize(code / 255 * 2 - 1).
      float n[3];
      for (int c = 0; c < 3; ++c) n[c] = unit_of(t.normal[o + c]) * 2.0f - 1.0f;
      const float inv = 1.0f / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c) m.planes.row(ch_nx + c, y)[x] = n[c] * inv;
      if (like.has_tiles && like.width() == t.width && like.height() == t.height)
        m.planes.row(ch_tile, y)[x] = like.planes.row(ch_tile, y)[x];
    }
  return m;
}

Result<std::string> encode_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height,
                                   const std::string& what) {
  std::vector<unsigned char> buffer;
  OIIO::Filesystem::IOVecOutput proxy(buffer);
  auto out = OIIO::ImageOutput::create("png");
  if (!out) return Error::output(what, "no PNG writer: " + OIIO::geterror());
  out->set_ioproxy(&proxy);
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("png:compressionLevel", 6);
  if (!out->open("texture.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) || !out->close())
    return Error::output(what, "cannot encode a texture: " + out->geterror());
  return std::string(buffer.begin(), buffer.end());
}

std::string base64(const std::string& bytes) {
  static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto b = [&](std::size_t k) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[k])); };
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8) | b(i + 2);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = b(i) << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

} // namespace vitrail
