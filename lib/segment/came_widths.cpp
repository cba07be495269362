#include "segment/came_widths.hpp"

#include "segment/colour.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace vitrail::seg {
namespace {

// The share of a curve's length that lies on the contour field, sampled every working pixel.
double share_on_contour(const std::vector<Pt>& pts, const cv::Mat1f& contour, double scale) {
  double on = 0, length = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
    const double len = std::hypot(dx, dy);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / scale)));
    for (int k = 0; k < steps; ++k) {
      const double f = (k + 0.5) / steps;
      const int x = std::clamp(static_cast<int>((pts[i - 1].x + f * dx) / scale), 0, contour.cols - 1);
      const int y = std::clamp(static_cast<int>((pts[i - 1].y + f * dy) / scale), 0, contour.rows - 1);
      on += contour(y, x) * len / steps;
    }
    length += len;
  }
  return length > 0 ? on / length : 0.0;
}

} // namespace

OutlineReport widen_outlines(PlanarTiling& t, const std::vector<PieceGlass>& pieces, const cv::Mat1f& contour,
                             double scale, const OutlineRule& rule) {
  OutlineReport report;
  if (rule.width <= t.lead_width || contour.empty()) return report;
  const std::size_t n = t.curves.size();
  // Each inner curve's score and length, then the scores above which the best shares of the
  // length lie.
  std::vector<double> score(n, 0), length(n, 0);
  double inner_length = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Curve& c = t.curves[k];
    length[k] = polyline_length(c.pts);
    if (c.frame()) continue;
    inner_length += length[k];
    const auto a = static_cast<std::size_t>(c.left), b = static_cast<std::size_t>(c.right);
    if (a >= pieces.size() || b >= pieces.size()) continue;
    const double contrast = delta_e(pieces[a].mean, pieces[b].mean);
    if (contrast < rule.weak_score) continue; // the share on the contour is at most 1
    score[k] = contrast * share_on_contour(c.pts, contour, scale);
  }
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; ++k)
    if (score[k] > 0) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
  auto score_of_share = [&](double share) {
    double run = 0;
    for (const std::size_t k : order) {
      run += length[k];
      if (run >= share * inner_length) return score[k];
    }
    return 0.0;
  };
  const double strong_at = std::max(rule.strong_score, score_of_share(rule.strong_share));
  const double weak_at = std::max(rule.weak_score, score_of_share(rule.weak_share));
  enum Class : char { none, weak, strong };
  std::vector<char> cls(n, none);
  for (std::size_t k = 0; k < n; ++k)
    cls[k] = score[k] > 0 && score[k] >= strong_at ? strong : score[k] > 0 && score[k] >= weak_at ? weak : none;
  // The curves at each junction, then the weak curves reached from a strong one through
  // junctions (breadth first from the curves in order: the same outlines at any thread count).
  std::vector<std::vector<int>> at(t.junctions.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Curve& c = t.curves[k];
    if (c.frame()) continue;
    if (c.from >= 0) at[static_cast<std::size_t>(c.from)].push_back(static_cast<int>(k));
    if (c.to >= 0 && c.to != c.from) at[static_cast<std::size_t>(c.to)].push_back(static_cast<int>(k));
  }
  // Each piece's glass (PlanarTiling::glass_areas).  A curve becomes an outline only while
  // both its pieces keep min_glass (a wide came never swallows a small piece), and only an
  // outline leads on to its weak neighbours.
  std::vector<double> glass = t.glass_areas();
  glass.resize(std::max(glass.size(), pieces.size()), 0.0);
  std::vector<char> seen(n, 0);
  double widened = 0;
  std::deque<int> queue;
  auto widen = [&](std::size_t k) {
    seen[k] = 1;
    Curve& c = t.curves[k];
    const double loss = length[k] * (rule.width - c.width) / 2;
    const auto a = static_cast<std::size_t>(c.left), b = static_cast<std::size_t>(c.right);
    if (glass[a] - loss < rule.min_glass || glass[b] - loss < rule.min_glass) return;
    glass[a] -= loss, glass[b] -= loss;
    c.width = rule.width;
    ++report.curves;
    widened += length[k];
    queue.push_back(static_cast<int>(k));
  };
  for (std::size_t k = 0; k < n; ++k)
    if (cls[k] == strong) widen(k);
  while (!queue.empty()) {
    const Curve& c = t.curves[static_cast<std::size_t>(queue.front())];
    queue.pop_front();
    for (const int j : {c.from, c.to}) {
      if (j < 0) continue;
      for (const int k : at[static_cast<std::size_t>(j)])
        if (!seen[static_cast<std::size_t>(k)] && cls[static_cast<std::size_t>(k)] == weak) widen(static_cast<std::size_t>(k));
    }
  }
  report.length_fraction = inner_length > 0 ? widened / inner_length : 0.0;
  return report;
}

} // namespace vitrail::seg
