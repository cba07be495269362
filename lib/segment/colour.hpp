// CIELAB (D65) from linear sRGB, and the colour difference used to match glass to the photo.
#pragma once

#include <cmath>

namespace vitrail::seg {

struct Lab {
  double L = 0, a = 0, b = 0;
};

inline Lab linear_rgb_to_lab(double r, double g, double b) {
  // IEC 61966-2-1 primaries, D65 white.
  const double X = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double Z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
  auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16) / 116; };
  const double fx = f(X), fy = f(Y), fz = f(Z);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

// CIE76 Delta E: what docs/segmentation.md reports, and good enough for nearest-glass
// matching once lightness is weighted as glaziers choose glass (hue first).
inline double delta_e(const Lab& p, const Lab& q) {
  return std::sqrt((p.L - q.L) * (p.L - q.L) + (p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b));
}

} // namespace vitrail::seg
