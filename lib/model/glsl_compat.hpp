// The subset of GLSL that the shared model files (lib/model/*.glsl) are written in, as C++.
//
// The model's formulas exist once, in .glsl files that are valid both as GLSL 4.50 and as
// C++17 once this header is included: the CPU back end includes them inside namespace
// vitrail::glsl, the GL back end embeds the very same text into its fragment shader at build
// time.  Only what both languages share is allowed there: float, vec2, vec3, structs of those,
// the built-ins defined below, no references, no overloading on return type, no recursion.
//
// Everything here is branch-free and inline so that the CPU loop around it vectorises
// (exp2/log2 are polynomial approximations accurate to a few ulp; libm's are not inlined).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace vitrail::glsl {

// Every function here and every VT_FN function of the model is forced inline.  'inline' alone
// is only a hint: once paper_model.glsl grew a helper (incidence()), GCC stopped inlining
// paper_pixel() and the `omp simd` loops of lib/backend/cpu made one scalar out-of-line call
// per pixel, 25-30x slower, with no warning (issue 16).  The guard that fails when that
// happens again is tests/bench/kernel_speed_test (ctest label `speed`).
#if defined(__GNUC__) || defined(__clang__)
#define VT_INLINE inline __attribute__((always_inline))
#else
#define VT_INLINE inline
#endif
// In the .glsl files, VT_FN marks a function: forced inline in C++, nothing in GLSL.
#define VT_FN VT_INLINE

struct vec2 {
  float x, y;
  constexpr vec2() : x(0), y(0) {}
  constexpr explicit vec2(float s) : x(s), y(s) {}
  constexpr vec2(float x_, float y_) : x(x_), y(y_) {}
};

struct vec3 {
  float x, y, z;
  constexpr vec3() : x(0), y(0), z(0) {}
  constexpr explicit vec3(float s) : x(s), y(s), z(s) {}
  constexpr vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
};

// ---- vec3 arithmetic -------------------------------------------------------------------
VT_INLINE vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
VT_INLINE vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
VT_INLINE vec3 operator*(vec3 a, vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
VT_INLINE vec3 operator/(vec3 a, vec3 b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
VT_INLINE vec3 operator*(vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
VT_INLINE vec3 operator*(float s, vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
VT_INLINE vec3 operator/(vec3 a, float s) { return {a.x / s, a.y / s, a.z / s}; }
VT_INLINE vec3 operator-(vec3 a) { return {-a.x, -a.y, -a.z}; }
VT_INLINE vec2 operator+(vec2 a, vec2 b) { return {a.x + b.x, a.y + b.y}; }
VT_INLINE vec2 operator-(vec2 a, vec2 b) { return {a.x - b.x, a.y - b.y}; }
VT_INLINE vec2 operator*(vec2 a, vec2 b) { return {a.x * b.x, a.y * b.y}; }
VT_INLINE vec2 operator/(vec2 a, vec2 b) { return {a.x / b.x, a.y / b.y}; }
VT_INLINE vec2 operator*(vec2 a, float s) { return {a.x * s, a.y * s}; }

// ---- scalar built-ins ------------------------------------------------------------------
VT_INLINE float max(float a, float b) { return a > b ? a : b; }
VT_INLINE float min(float a, float b) { return a < b ? a : b; }
VT_INLINE float clamp(float x, float lo, float hi) { return min(max(x, lo), hi); }
VT_INLINE float mix(float a, float b, float t) { return a + (b - a) * t; }
VT_INLINE float sqrt(float x) { return std::sqrt(x); }
VT_INLINE float inversesqrt(float x) { return 1.0f / std::sqrt(x); }
VT_INLINE float abs(float x) { return std::fabs(x); }
VT_INLINE float floor(float x) { return std::floor(x); }
VT_INLINE float step(float edge, float x) { return x < edge ? 0.0f : 1.0f; }

VT_INLINE float bits_to_float(std::int32_t i) {
  float f;
  std::memcpy(&f, &i, sizeof f);
  return f;
}
VT_INLINE std::int32_t float_to_bits(float f) {
  std::int32_t i;
  std::memcpy(&i, &f, sizeof i);
  return i;
}

// 2^x: 2^n from the exponent bits (n = x rounded) times the degree-7 Taylor polynomial of
// 2^f for f in [-1/2, 1/2] (truncation error < 6e-9 relative).  Below -126 the result is
// 0, the limit that the model needs (very dark glass, highlight falloff).
VT_INLINE float exp2(float x) {
  const float xc = clamp(x, -126.0f, 127.0f);
  const float n = std::floor(xc + 0.5f);
  const float f = xc - n;
  float p = 1.5252733804e-05f;
  p = p * f + 1.5403530393e-04f;
  p = p * f + 1.3333558146e-03f;
  p = p * f + 9.6181291076e-03f;
  p = p * f + 5.5504108665e-02f;
  p = p * f + 2.4022650696e-01f;
  p = p * f + 6.9314718056e-01f;
  p = p * f + 1.0f;
  const float scale = bits_to_float((static_cast<std::int32_t>(n) + 127) << 23);
  return x < -126.0f ? 0.0f : p * scale;
}

// log2(x) for normal x > 0: exponent bits plus a polynomial in s = (m-1)/(m+1) for the
// mantissa m in [sqrt(1/2), sqrt(2)) (absolute error < 3e-7).  Callers keep x positive.
VT_INLINE float log2(float x) {
  std::int32_t i = float_to_bits(x);
  // Shift the mantissa range to [0.7071, 1.4142) so the series converges fast.
  const std::int32_t off = float_to_bits(0.70710678f);
  const std::int32_t e = (i - off) >> 23;
  i -= e * (std::int32_t(1) << 23); // not e << 23: e < 0 for x < 0.7071, and C++17 leaves
                                    // a left shift of a negative value undefined
  const float m = bits_to_float(i);
  const float s = (m - 1.0f) / (m + 1.0f);
  const float s2 = s * s;
  // 2/ln2 * atanh(s) = 2/ln2 * (s + s^3/3 + s^5/5 + s^7/7 + s^9/9)
  float p = 0.3205976f;               // 2/(9 ln2)
  p = p * s2 + 0.4121985f;            // 2/(7 ln2)
  p = p * s2 + 0.5770780f;            // 2/(5 ln2)
  p = p * s2 + 0.9617967f;            // 2/(3 ln2)
  p = p * s2 + 2.8853901f;            // 2/ln2
  return static_cast<float>(e) + s * p;
}

// GLSL's pow is undefined for x < 0 and for x = 0 with y <= 0; the model only calls it on
// positive arguments.
VT_INLINE float pow(float x, float y) { return exp2(y * log2(x)); }

// ---- vec3 built-ins --------------------------------------------------------------------
VT_INLINE float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
VT_INLINE float length(vec3 a) { return sqrt(dot(a, a)); }
VT_INLINE vec3 normalize(vec3 a) { return a * inversesqrt(dot(a, a)); }
VT_INLINE vec3 max(vec3 a, float b) { return {max(a.x, b), max(a.y, b), max(a.z, b)}; }
VT_INLINE vec3 min(vec3 a, float b) { return {min(a.x, b), min(a.y, b), min(a.z, b)}; }
VT_INLINE vec3 exp2(vec3 a) { return {exp2(a.x), exp2(a.y), exp2(a.z)}; }
VT_INLINE vec3 log2(vec3 a) { return {log2(a.x), log2(a.y), log2(a.z)}; }
VT_INLINE vec3 clamp(vec3 a, float lo, float hi) {
  return {clamp(a.x, lo, hi), clamp(a.y, lo, hi), clamp(a.z, lo, hi)};
}
VT_INLINE vec3 mix(vec3 a, vec3 b, float t) { return a + (b - a) * t; }
VT_INLINE vec2 mix(vec2 a, vec2 b, float t) { return a + (b - a) * t; }

} // namespace vitrail::glsl
