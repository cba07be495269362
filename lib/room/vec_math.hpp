// Small vector helpers for the room's geometry (named functions, not operators, so that they
// never collide with operators that params/vec3.hpp may grow).  Internal to lib/room.
#pragma once

#include "params/vec3.hpp"

#include <cmath>

namespace vitrail::room_math {

inline Vec3 v3(double x, double y, double z) { return Vec3{x, y, z}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 scale(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 mul(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline Vec3 madd(const Vec3& a, const Vec3& b, double s) { // a + b*s
  return {a.x + b.x * s, a.y + b.y * s, a.z + b.z * s};
}
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
// Unit vector along a; (0,0,0) for a zero or non-finite vector.
inline Vec3 normalize(const Vec3& a) {
  const double l = length(a);
  if (!(l > 0) || !std::isfinite(l)) return {0, 0, 0};
  return scale(a, 1.0 / l);
}
inline bool finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
// Rec. 709 / sRGB luminance of a linear RGB triple.
inline double luminance(const Vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

} // namespace vitrail::room_math
