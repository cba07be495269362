// Double-precision 3-vectors of the tests' independent references (reference_model,
// physical_reference): written apart from lib/model's float vec3 on purpose.
#pragma once

#include <array>
#include <cmath>

namespace vitrail::test {

using V3 = std::array<double, 3>;
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 normalize(const V3& a) {
  const double l = std::sqrt(dot(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

} // namespace vitrail::test
