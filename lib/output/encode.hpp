// From linear radiance to stored samples (docs/command-line.md): exposure, then for integer
// outputs the tone map and the sRGB transfer function.  Kernels are per row; threads come
// from parallel_rows.
#pragma once

#include "core/planes.hpp"
#include "output/output_format.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vitrail {

// none clamps to [0, 1]; soft (the default) is the identity up to 0.8 and then a rational
// shoulder towards 1, so that a window's highlights roll off instead of clipping (code 250
// of 255 only above 1.49; model/output_encoding.glsl); reinhard x / (1 + x); aces
// Narkowicz's fit of the ACES filmic curve.
enum class Tonemap { none, soft, reinhard, aces };
Tonemap tonemap_from_name(const std::string& name); // "none" | "soft" | "reinhard" | "aces"

struct EncodeOptions {
  double exposure_ev = 0;
  Tonemap tonemap = Tonemap::none;
  SampleType sample = SampleType::u8;
  int threads = 0;
};

// Interleaved RGB samples of the requested type, rows top to bottom.
struct EncodedImage {
  int width = 0, height = 0;
  SampleType sample = SampleType::u8;
  std::vector<std::uint8_t> bytes;
};

EncodedImage encode_image(const LinearRGB& linear, const EncodeOptions& options);

// The scalar definitions the encoder vectorises, exposed for tests: tone map of one value
// and the sRGB encoding of one value in [0,1].
float apply_tonemap(Tonemap t, float x);
float encode_srgb(float linear01);

} // namespace vitrail
