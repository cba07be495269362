// From linear radiance to an 8- or 16-bit sample (design.md section 4): the tone maps and the
// sRGB transfer function, once for every writer.  lib/output/encode.cpp vectorises these per
// row for the image files; the browser window (lib/web) calls the very same text in its
// fragment shader, so a page and a PNG of one frame are encoded alike.
//
// Valid GLSL (4.50 and ES 3.00) and C++17 after lib/model/glsl_compat.hpp, under the rules of
// paper_model.glsl: no branches on data, float literals with an 'f' suffix, VT_FN on functions.
// Every function takes x >= 0 (the caller clamps negative and NaN radiance to 0) and may
// return more than 1 (the caller clamps to 1 after the tone map).
#ifndef VITRAIL_OUTPUT_ENCODING_GLSL
#define VITRAIL_OUTPUT_ENCODING_GLSL

// soft: the identity up to the knee at 0.8, then a rational shoulder towards 1, value and
// slope continuous at the knee: y = k + (1 - k) t / (1 + t), t = (x - k) / (1 - k).  A window's
// highlights roll off instead of clipping, and keep their gradation: the paper model's
// highlight can double a light piece's radiance, and code 250 of 255 is reached only at 1.49
// (the exponential shoulder this replaced reached it at 0.98 and flattened every glare).
VT_FN float tonemap_soft(float x) {
  // Clamped first, at 64 (0.9994, the top code): mix(x, s, 1) = x + (s - x) loses s once x is
  // large (2^25 gave 0), and t / (1 + t) of an infinite t is not a number.
  x = min(x, 64.0f);
  float t = (x - 0.8f) * 5.0f;
  float shoulder = 0.8f + 0.2f * t / (1.0f + max(t, 0.0f));
  return mix(x, shoulder, step(0.8f, x));
}

VT_FN float tonemap_reinhard(float x) { return x / (1.0f + x); }

// Narkowicz 2015's fit of the ACES RRT + ODT.
VT_FN float tonemap_aces(float x) {
  return (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
}

// The sRGB transfer function of a value in [0, 1] (IEC 61966-2-1).
VT_FN float srgb_encode(float v) {
  float curve = 1.055f * exp2(log2(max(v, 1e-30f)) * (1.0f / 2.4f)) - 0.055f;
  return mix(curve, 12.92f * v, step(v, 0.0031308f));
}

// Its inverse: an sRGB-encoded value in [0, 1] back to linear.
VT_FN float srgb_decode(float e) {
  float curve = exp2(2.4f * log2(max((e + 0.055f) * (1.0f / 1.055f), 1e-30f)));
  return mix(curve, e * (1.0f / 12.92f), step(e, 0.04045f));
}

#endif
