#include "output/encode.hpp"

#include "backend/cpu/kernel_targets.hpp"
#include "core/parallel.hpp"
#include "model/output_encoding.hpp"

#include <OpenImageIO/half.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace vitrail {

Tonemap tonemap_from_name(const std::string& name) {
  if (name == "soft") return Tonemap::soft;
  if (name == "reinhard") return Tonemap::reinhard;
  if (name == "aces") return Tonemap::aces;
  return Tonemap::none;
}

namespace {

// The tone maps and the sRGB curve are lib/model/output_encoding.glsl's, the text that the
// browser window's shader runs too.  Forced inline: the encoder's loop calls these per
// sample, and an out-of-line call there keeps the loop scalar (a 12 MP PNG spent 0.5 s of a
// render's 4 s in them).
VT_INLINE float tone_of(Tonemap t, float x) {
  x = x > 0.0f ? x : 0.0f; // NaN-safe: NaN compares false and becomes 0
  switch (t) {
  case Tonemap::none: break;
  case Tonemap::soft: x = glsl::tonemap_soft(x); break;
  case Tonemap::reinhard: x = glsl::tonemap_reinhard(x); break;
  case Tonemap::aces: x = glsl::tonemap_aces(x); break;
  }
  return x < 1.0f ? x : 1.0f;
}

// sRGB encoding with the vectorisable exp2/log2 of the model's math layer; accurate to
// about 1e-6, far below half a step of 16-bit output.
VT_INLINE float srgb_of(float v) { return glsl::srgb_encode(v); }

template <Tonemap T> VT_INLINE float tonemapped(float x) { return tone_of(T, x); }

template <Tonemap T>
VT_INLINE void encode_span(const float* __restrict s, float* __restrict e, int W, float gain, float scale) {
#pragma omp simd
  for (int x = 0; x < W; ++x) e[x] = srgb_of(tonemapped<T>(s[x] * gain)) * scale + 0.5f;
}

// One plane of one row, tone mapped and sRGB encoded to output codes (plus 0.5, for the
// truncation that follows): the vectorised loop, one for each tone map, the choice made
// once a row.  Compiled for several instruction sets in a portable build (kernel_targets.hpp);
// never inlined, so that tests/bench/check_kernels_inline.sh finds it in every build.
[[gnu::noinline]] VT_KERNEL_TARGETS void encode_plane(Tonemap t, const float* __restrict s, float* __restrict e, int W, float gain,
                                    float scale) {
  switch (t) {
  case Tonemap::none: encode_span<Tonemap::none>(s, e, W, gain, scale); break;
  case Tonemap::soft: encode_span<Tonemap::soft>(s, e, W, gain, scale); break;
  case Tonemap::reinhard: encode_span<Tonemap::reinhard>(s, e, W, gain, scale); break;
  case Tonemap::aces: encode_span<Tonemap::aces>(s, e, W, gain, scale); break;
  }
}

template <class Out>
void encode_rows(Tonemap t, const LinearRGB& in, float gain, float scale, Out* out, int y0, int y1) {
  const int W = in.width();
  std::vector<float> encoded(static_cast<std::size_t>(W) * 3);
  for (int y = y0; y < y1; ++y) {
    // Encode each plane with unit stride (vectorised), then interleave.
    for (int c = 0; c < 3; ++c)
      encode_plane(t, in.row(c, y), encoded.data() + static_cast<std::size_t>(c) * W, W, gain, scale);
    Out* dst = out + static_cast<std::size_t>(y) * W * 3;
    const float* e0 = encoded.data();
    const float* e1 = e0 + W;
    const float* e2 = e1 + W;
    for (int x = 0; x < W; ++x) {
      dst[x * 3 + 0] = static_cast<Out>(e0[x]);
      dst[x * 3 + 1] = static_cast<Out>(e1[x]);
      dst[x * 3 + 2] = static_cast<Out>(e2[x]);
    }
  }
}

template <class Out>
void encode_int(const LinearRGB& in, const EncodeOptions& o, float gain, Out* out) {
  const float scale = sizeof(Out) == 1 ? 255.0f : 65535.0f;
  parallel_rows(in.height(), o.threads, [&](int y0, int y1) { encode_rows(o.tonemap, in, gain, scale, out, y0, y1); });
}

} // namespace

EncodedImage encode_image(const LinearRGB& in, const EncodeOptions& o) {
  EncodedImage img;
  img.width = in.width();
  img.height = in.height();
  img.sample = o.sample;
  const std::size_t n = in.pixels() * 3;
  const float gain = static_cast<float>(std::exp2(o.exposure_ev));
  switch (o.sample) {
  case SampleType::u8:
    img.bytes.resize(n);
    encode_int(in, o, gain, img.bytes.data());
    break;
  case SampleType::u16:
    img.bytes.resize(n * 2);
    encode_int(in, o, gain, reinterpret_cast<std::uint16_t*>(img.bytes.data()));
    break;
  case SampleType::f16:
  case SampleType::f32: {
    // Float outputs hold linear radiance times 2^EV, no tone map (docs/command-line.md).
    const bool half_out = o.sample == SampleType::f16;
    img.bytes.resize(n * (half_out ? 2 : 4));
    parallel_rows(in.height(), o.threads, [&](int y0, int y1) {
      const int W = in.width();
      for (int y = y0; y < y1; ++y)
        for (int c = 0; c < 3; ++c) {
          const float* s = in.row(c, y);
          const std::size_t base = static_cast<std::size_t>(y) * W * 3 + c;
          if (half_out) {
            auto* d = reinterpret_cast<half*>(img.bytes.data());
            for (int x = 0; x < W; ++x) d[base + x * 3] = half(s[x] * gain);
          } else {
            auto* d = reinterpret_cast<float*>(img.bytes.data());
            for (int x = 0; x < W; ++x) d[base + x * 3] = s[x] * gain;
          }
        }
    });
    break;
  }
  }
  return img;
}

float apply_tonemap(Tonemap t, float x) { return tone_of(t, x); }
float encode_srgb(float v) { return srgb_of(v); }

} // namespace vitrail
