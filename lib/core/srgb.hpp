// The sRGB transfer function (IEC 61966-2-1), exact, for decoding inputs and for tests.
// The output stage has its own vectorised encoder (lib/output/encode.cpp).
#pragma once

#include <cmath>

namespace vitrail {

inline double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
inline double linear_to_srgb(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

} // namespace vitrail
