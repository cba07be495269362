#include "cartoon/cuttability.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::cartoon {
namespace {

// The inside curves of the outer cut line: the convex hull's defects, deeper than half their
// mouth and than 5 mm (a shallower bay is grozed away).
std::vector<InsideCurve> inside_curves(const std::vector<seg::Pt>& outer) {
  std::vector<InsideCurve> out;
  if (outer.size() < 4) return out;
  std::vector<cv::Point> pts;
  pts.reserve(outer.size());
  for (const seg::Pt& p : outer) pts.emplace_back(static_cast<int>(std::lround(p.x * 100)), static_cast<int>(std::lround(p.y * 100)));
  std::vector<int> hull;
  cv::convexHull(pts, hull, false, false);
  if (hull.size() < 3) return out;
  std::vector<cv::Vec4i> defects;
  try {
    cv::convexityDefects(pts, hull, defects);
  } catch (const cv::Exception&) {
    return out; // a cut line that touches itself: its bays are not measured
  }
  for (const cv::Vec4i& d : defects) {
    const double depth = d[3] / 256.0 / 100.0;
    const cv::Point a = pts[static_cast<std::size_t>(d[0])], b = pts[static_cast<std::size_t>(d[1])];
    const double mouth = std::hypot(a.x - b.x, a.y - b.y) / 100.0;
    if (depth >= 5.0 && depth > 0.5 * mouth) out.push_back({depth, mouth});
  }
  return out;
}

} // namespace

Cuttability measure_cuttability(const std::vector<std::vector<seg::Pt>>& cut, double min_width_mm) {
  Cuttability c;
  if (cut.empty()) return c;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& path : cut)
    for (const seg::Pt& p : path) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double res = std::max(0.25, std::max(x1 - x0, y1 - y0) / 96.0); // mm per raster pixel
  constexpr int margin = 2, shift = 4;
  const int W = static_cast<int>(std::ceil((x1 - x0) / res)) + 2 * margin;
  const int H = static_cast<int>(std::ceil((y1 - y0) / res)) + 2 * margin;
  std::vector<std::vector<cv::Point>> polys;
  for (const auto& path : cut) {
    std::vector<cv::Point> q;
    for (const seg::Pt& p : path)
      q.emplace_back(static_cast<int>(std::lround(((p.x - x0) / res + margin) * (1 << shift))),
                     static_cast<int>(std::lround(((p.y - y0) / res + margin) * (1 << shift))));
    polys.push_back(std::move(q));
  }
  cv::Mat1b mask(H, W, static_cast<unsigned char>(0));
  cv::fillPoly(mask, polys, 255, cv::LINE_8, shift); // holes come out (odd coverage only)
  const int area = cv::countNonZero(mask);
  c.label = {(x0 + x1) / 2, (y0 + y1) / 2};
  if (area == 0) {
    c.narrow = true;
    return c;
  }
  cv::Mat1f dt;
  cv::distanceTransform(mask, dt, cv::DIST_L2, cv::DIST_MASK_5);
  double max_dt = 0;
  cv::Point at;
  cv::minMaxLoc(dt, nullptr, &max_dt, nullptr, &at);
  c.label = {x0 + (at.x + 0.5 - margin) * res, y0 + (at.y + 0.5 - margin) * res};

  // 0: a disc of width w reaches the piece but its corners; 1: it does not (narrow); 2: the
  // opening splits the piece (a neck).
  auto test = [&](double w) {
    const double r = w / 2 / res;
    if (r <= 0.5) return 0; // finer than the raster
    const cv::Mat core = dt >= r;
    if (cv::countNonZero(core) == 0) return 1;
    cv::Mat1f to_core;
    cv::distanceTransform(~core, to_core, cv::DIST_L2, cv::DIST_MASK_5);
    const cv::Mat opened = (to_core <= r) & mask;
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(opened, labels, stats, centroids, 8, CV_32S);
    int parts = 0;
    for (int k = 1; k < n; ++k) parts += stats.at<int>(k, cv::CC_STAT_AREA) >= std::max(4.0, 0.02 * area);
    if (parts >= 2) return 2;
    // A corner of angle a loses (cot(a/2) - (pi - a)/2) r^2 to the disc: under 0.6 w^2 down
    // to 30 degrees.  Allow that and 3% of the piece.
    const double lost = area - cv::countNonZero(opened);
    return lost > 0.03 * area + (w / res) * (w / res) ? 1 : 0;
  };
  // Bisection for the widest disc that passes: first at --min-width-mm, where a warning turns
  // on it; then to a tenth of a millimetre below it, or to 5% above it.
  double lo = 0, hi = 2 * max_dt * res + res;
  const int at_min = min_width_mm < hi ? test(min_width_mm) : 1;
  (at_min == 0 ? lo : hi) = std::min(min_width_mm, hi);
  while (hi - lo > (lo >= min_width_mm ? 0.05 * lo : 0.1)) {
    const double mid = (lo + hi) / 2;
    (test(mid) == 0 ? lo : hi) = mid;
  }
  c.min_width_mm = lo;
  if (lo < min_width_mm) {
    c.neck = at_min == 2;
    c.narrow = !c.neck;
  }
  // The outer cut line: the path of largest area.
  const std::vector<seg::Pt>* outer = &cut.front();
  for (const auto& path : cut)
    if (std::abs(seg::polygon_area(path)) > std::abs(seg::polygon_area(*outer))) outer = &path;
  c.inside_curves = inside_curves(*outer);
  return c;
}

} // namespace vitrail::cartoon
