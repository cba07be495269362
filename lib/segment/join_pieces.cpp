// Joining neighbouring pieces that a glazier would cut as one sheet (see tiling.hpp).
#include "segment/region_graph.hpp"
#include "segment/tiling_metrics.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace vitrail::seg {
namespace {

std::vector<cv::Point> joined_hull(const std::vector<cv::Point>& a, const std::vector<cv::Point>& b) {
  std::vector<cv::Point> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::vector<cv::Point> h;
  if (all.size() >= 3) cv::convexHull(all, h);
  return h;
}

using Entry = std::tuple<double, int, int, int, int>; // (cost, a, b, stamp a, stamp b)

} // namespace

cv::Mat1f contour_field(const WorkingCopy& wc, double reach) {
  cv::Mat edges = strong_edges(wc);
  const int r = std::max(1, static_cast<int>(std::lround(reach)));
  cv::dilate(edges, edges, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  cv::Mat1f field;
  edges.convertTo(field, CV_32F, 1.0 / 255.0);
  return field;
}

int join_pieces(cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& density, const JoinRule& rule) {
  const int n = relabel(labels);
  // The graph's boundary "gradient" is the contour field: its mean is the share of the
  // boundary that lies on a contour.
  WorkingCopy on_contour = wc;
  on_contour.grad = rule.contour;
  RegionGraph g(labels, on_contour, density);
  std::vector<std::vector<cv::Point>> hull = piece_hulls(labels, n);
  std::vector<int> glass(static_cast<std::size_t>(n) + 1, -1);
  if (rule.glass)
    for (int l = 1; l <= n && l < static_cast<int>(rule.glass->size()); ++l) glass[l] = (*rule.glass)[l];
  auto same_glass = [&](int a, int b) { return glass[a] >= 0 && glass[a] == glass[b]; };
  // The cheapest pair first: small weighted pieces of near colour across a weak boundary (the
  // region merge's cost), a pair of the same glass before any other.
  auto cost = [&](int a, int b, const Boundary& e) {
    const double wa = g.weight(a), wb = g.weight(b);
    const double on = e.grad_sum / e.length;
    const double c = wa * wb / (wa + wb) * (g.colour_distance2(a, b) + 1.0) / e.length * (1.0 + 4.0 * on);
    return same_glass(a, b) ? c * 1e-6 : c;
  };
  int alive = n, joined = 0;
  // A photo busy with contours everywhere (brush strokes, foliage) would keep too many pieces,
  // and too much lead, if no contour were ever crossed: then the weakest contours are
  // crossed too, a step at a time, until the count is near the target.
  for (double max_on = rule.max_on_contour;; max_on = std::min(1.01, max_on + 0.2)) {
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    auto push = [&](int a) {
      for (const auto& [b, e] : g.neighbours(a)) {
        const int lo = std::min(a, b), hi = std::max(a, b);
        heap.emplace(cost(lo, hi, e), lo, hi, g.stamp(lo), g.stamp(hi));
      }
    };
    for (int r = 1; r <= n; ++r)
      if (g.alive(r))
        for (const auto& [b, e] : g.neighbours(r))
          if (b > r) heap.emplace(cost(r, b, e), r, b, g.stamp(r), g.stamp(b));
    while (!heap.empty()) {
      const auto [c, a, b, sa, sb] = heap.top();
      heap.pop();
      (void)c;
      if (a <= 0 || !g.alive(a) || !g.alive(b) || g.stamp(a) != sa || g.stamp(b) != sb) continue;
      const bool by_glass = same_glass(a, b);
      if (!by_glass && (rule.target <= 0 || alive <= rule.target)) continue; // same glass only
      const auto it = g.neighbours(a).find(b);
      if (it == g.neighbours(a).end()) continue;
      const Boundary& e = it->second;
      // A boundary along a contour of the photo stays lead, whatever the glass on either side.
      if (e.grad_sum / e.length > max_on) continue;
      if (g.weight(a) + g.weight(b) > rule.max_weight) continue; // too large to cut
      if (g.area(a) + g.area(b) > rule.max_area) continue;
      std::vector<cv::Point> h = joined_hull(hull[a], hull[b]);
      const double hull_area = h.size() >= 3 ? cv::contourArea(h) : 0.0;
      if (hull_area > 0 && (g.area(a) + g.area(b)) / hull_area < rule.min_solidity) continue;
      const bool a_big = g.area(a) >= g.area(b);
      const int keep = a_big ? a : b, gone = a_big ? b : a;
      g.merge(keep, gone);
      hull[keep] = std::move(h);
      hull[gone].clear();
      --alive, ++joined;
      push(keep);
    }
    if (rule.target <= 0 || alive <= rule.slack * rule.target || max_on > 1.0) break;
  }
  g.apply(labels);
  relabel(labels);
  return joined;
}

} // namespace vitrail::seg
