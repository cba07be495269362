#include "segment/bay.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail::seg {
namespace {

// Distance of p from the line through a and b.
double off_line(const cv::Point& p, const cv::Point& a, const cv::Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len = std::max(1e-9, std::hypot(dx, dy));
  return std::fabs((p.x - a.x) * dy - (p.y - a.y) * dx) / len;
}

} // namespace

Bay bay_of(const std::vector<cv::Point>& c, const cv::Vec4i& d, double on_chord) {
  const int n = static_cast<int>(c.size());
  auto at = [&](int i) { return c[static_cast<std::size_t>(((i % n) + n) % n)]; };
  const cv::Point a = at(d[0]), b = at(d[1]);
  const double tol = std::max(on_chord, 0.1 * d[3] / 256.0);
  // Indices from d[0] onwards: the deepest point and the end after the start.
  const int far = d[2] < d[0] ? d[2] + n : d[2], end = d[1] < d[0] ? d[1] + n : d[1];
  int from = d[0], to = end;
  for (int i = d[0]; i <= far; ++i)
    if (off_line(at(i), a, b) <= tol) from = i;
  for (int i = end; i >= far; --i)
    if (off_line(at(i), a, b) <= tol) to = i;
  Bay bay;
  bay.from = from % n, bay.to = to % n, bay.far = far % n;
  for (int i = from; i <= to; ++i) {
    const double h = off_line(at(i), at(from), at(to));
    if (h > bay.depth) bay.depth = h, bay.far = i % n;
  }
  bay.mouth = std::hypot(at(from).x - at(to).x, at(from).y - at(to).y);
  return bay;
}

} // namespace vitrail::seg
