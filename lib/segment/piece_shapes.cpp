// Cuttable pieces: splitting, Mould's morphological smoothing, and the geometry helpers.
#include "segment/tiling.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace vitrail::seg {
namespace {

// Pixels on a label boundary (a 4-neighbour of another label), optionally the frame too.
cv::Mat1b edge_pixels(const cv::Mat1i& labels, bool frame) {
  const int W = labels.cols, H = labels.rows;
  cv::Mat1b edge(H, W, static_cast<std::uint8_t>(0));
  for (int y = 0; y < H; ++y) {
    const int* row = labels[y];
    for (int x = 0; x < W; ++x) {
      const int l = row[x];
      bool e = false;
      if (x + 1 < W && row[x + 1] != l) e = true, edge(y, x + 1) = 1;
      if (y + 1 < H && labels(y + 1, x) != l) e = true, edge(y + 1, x) = 1;
      if (frame && (x == 0 || y == 0 || x == W - 1 || y == H - 1)) e = true;
      if (e) edge(y, x) = 1;
    }
  }
  return edge;
}

// Distance from each pixel centre to the nearest edge pixel centre (exact Euclidean).
cv::Mat1f distance_to(const cv::Mat1b& edge) {
  cv::Mat1b src;
  cv::compare(edge, 0, src, cv::CMP_EQ); // 255 off the edge, 0 on it
  cv::Mat1f dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return dist;
}

// Pixel indices of each label 0..n-1, in raster order (a counting sort).
std::vector<std::vector<int>> pixels_of(const cv::Mat1i& labels, int n) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(n));
  const int* p = labels[0];
  for (int i = 0; i < static_cast<int>(labels.total()); ++i) out[p[i]].push_back(i);
  return out;
}

// Splits one region in two by 2-means on pixel positions, seeded at its two extremes.
void split_two(cv::Mat1i& labels, const std::vector<int>& px, int new_id) {
  const int W = labels.cols;
  auto pos = [&](int i) { return cv::Point2d(i % W, i / W); };
  cv::Point2d c(0, 0);
  for (int i : px) c += pos(i);
  c *= 1.0 / static_cast<double>(px.size());
  auto farthest = [&](cv::Point2d from) {
    cv::Point2d best = from;
    double bd = -1;
    for (int i : px) {
      const cv::Point2d d = pos(i) - from;
      if (d.dot(d) > bd) bd = d.dot(d), best = pos(i);
    }
    return best;
  };
  cv::Point2d a = farthest(c);
  cv::Point2d b = farthest(a);
  std::vector<char> side(px.size(), 0);
  for (int it = 0; it < 10; ++it) {
    cv::Point2d sa(0, 0), sb(0, 0);
    double na = 0, nb = 0;
    for (std::size_t k = 0; k < px.size(); ++k) {
      const cv::Point2d p = pos(px[k]);
      const cv::Point2d da = p - a, db = p - b;
      side[k] = db.dot(db) < da.dot(da);
      if (side[k]) sb += p, nb += 1;
      else sa += p, na += 1;
    }
    if (na == 0 || nb == 0) return;
    a = sa * (1.0 / na);
    b = sb * (1.0 / nb);
  }
  int* lp = labels[0];
  for (std::size_t k = 0; k < px.size(); ++k)
    if (side[k]) lp[px[k]] = new_id;
}

} // namespace

// Gives every 4-connected piece of a label its own label (the first keeps the old one).
int split_disconnected(cv::Mat1i& labels) {
  const int W = labels.cols, H = labels.rows;
  double lo = 0, hi = 0;
  cv::minMaxLoc(labels, &lo, &hi);
  int next = static_cast<int>(hi) + 1;
  std::vector<char> used(static_cast<std::size_t>(next), 0);
  cv::Mat1b seen(H, W, static_cast<std::uint8_t>(0));
  std::vector<cv::Point> stack;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (seen(y, x)) continue;
      const int l = labels(y, x);
      const int id = used[l] ? next++ : l;
      used[l] = 1;
      stack.assign(1, cv::Point(x, y));
      seen(y, x) = 1;
      while (!stack.empty()) {
        const cv::Point p = stack.back();
        stack.pop_back();
        labels(p) = id;
        const cv::Point nb[4] = {{p.x + 1, p.y}, {p.x - 1, p.y}, {p.x, p.y + 1}, {p.x, p.y - 1}};
        for (const auto& q : nb)
          if (q.x >= 0 && q.y >= 0 && q.x < W && q.y < H && !seen(q) && labels(q) == l) {
            seen(q) = 1;
            stack.push_back(q);
          }
      }
    }
  return next;
}

int relabel(cv::Mat1i& labels) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(labels, &lo, &hi);
  std::vector<int> map(static_cast<std::size_t>(hi) + 1, 0);
  int n = 0;
  int* p = labels[0];
  for (std::size_t i = 0; i < labels.total(); ++i) {
    int& m = map[p[i]];
    if (!m) m = ++n;
    p[i] = m;
  }
  return n;
}

std::vector<std::vector<cv::Point>> piece_hulls(const cv::Mat1i& labels, int n) {
  const int W = labels.cols, H = labels.rows;
  std::vector<std::vector<cv::Point>> corners(static_cast<std::size_t>(n) + 1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int l = labels(y, x);
      if (l <= 0 || l > n) continue;
      const bool border = x == 0 || y == 0 || x == W - 1 || y == H - 1 || labels(y, x - 1) != l ||
                          labels(y, x + 1) != l || labels(y - 1, x) != l || labels(y + 1, x) != l;
      if (!border) continue;
      auto& c = corners[l];
      c.emplace_back(x, y), c.emplace_back(x + 1, y), c.emplace_back(x, y + 1), c.emplace_back(x + 1, y + 1);
    }
  for (auto& c : corners) {
    if (c.size() < 3) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(c, hull);
    c = std::move(hull);
  }
  return corners;
}

std::vector<double> solidities(const cv::Mat1i& labels, int n) {
  std::vector<double> area(static_cast<std::size_t>(n) + 1, 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels(y, x);
      if (l > 0 && l <= n) area[l] += 1;
    }
  const auto hulls = piece_hulls(labels, n);
  std::vector<double> out(static_cast<std::size_t>(n) + 1, 1.0);
  for (int l = 1; l <= n; ++l) {
    if (hulls[l].size() < 3) continue;
    const double h = cv::contourArea(hulls[l]);
    if (h > 0) out[l] = std::min(1.0, area[l] / h);
  }
  return out;
}

void split_pieces(cv::Mat1i& labels, double max_area, double min_solidity, double min_area,
                  const cv::Mat1f& density, double max_area_any) {
  for (int pass = 0; pass < 8; ++pass) {
    const int n = relabel(labels);
    const auto px = pixels_of(labels, n + 1);
    const auto sol = solidities(labels, n);
    std::vector<double> dens(static_cast<std::size_t>(n) + 1, 1.0);
    if (!density.empty()) {
      const float* d = density.ptr<float>(0);
      for (int l = 1; l <= n; ++l) {
        double sum = 0;
        for (int i : px[l]) sum += d[i];
        if (!px[l].empty()) dens[l] = sum / static_cast<double>(px[l].size());
      }
    }
    int next = n + 1;
    bool changed = false;
    for (int l = 1; l <= n; ++l) {
      const double area = static_cast<double>(px[l].size());
      const bool oversized = area * dens[l] > max_area || area > max_area_any;
      const bool concave = sol[l] < min_solidity;
      if ((oversized || concave) && area >= 2.2 * min_area) {
        split_two(labels, px[l], next++);
        changed = true;
      }
    }
    if (!changed) break;
    split_disconnected(labels);
  }
  relabel(labels);
}

cv::Mat1f boundary_distance(const cv::Mat1i& labels) {
  cv::Mat1f d = distance_to(edge_pixels(labels, false));
  d += 0.5f; // from an edge pixel's centre to the midline between it and its neighbour
  return d;
}

void mould_smooth(cv::Mat1i& labels, const cv::Mat1f& grad, double radius, double min_keep) {
  const float edge_cost = 8.0f; // (Delta E per pixel)^2 that doubles a step
  const cv::Mat1f dist = distance_to(edge_pixels(labels, true));
  cv::Mat1b core(labels.size());
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) core(y, x) = dist(y, x) + 0.5f >= radius ? 255 : 0;
  cv::Mat1i comp, stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(core, comp, stats, centroids, 4, CV_32S);
  // Fragments that are too small to be a piece vanish, as in Mould's erosion.
  std::vector<char> keep(static_cast<std::size_t>(n), 0);
  int kept = 0;
  for (int c = 1; c < n; ++c)
    if (stats(c, cv::CC_STAT_AREA) >= min_keep) keep[c] = 1, ++kept;
  if (kept == 0) return;
  // Regrowth: the freed pixels are shared out by a geodesic flood from the surviving cores
  // in which a step costs more where the simplified photo has a strong gradient.  In flat
  // glass the fronts meet half-way (a smooth Voronoi line); at a contour they stall on it,
  // so the lead goes back onto the edge that the erosion moved it off.
  const int W = labels.cols, H = labels.rows;
  std::vector<float> cost(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::infinity());
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  int* out = labels[0];
  const int* cp = comp[0];
  for (int i = 0; i < W * H; ++i) {
    if (keep[cp[i]]) {
      cost[i] = 0;
      out[i] = cp[i];
      queue.emplace(0.0f, i);
    } else {
      out[i] = 0;
    }
  }
  const float* g = grad.ptr<float>(0);
  while (!queue.empty()) {
    const auto [c, i] = queue.top();
    queue.pop();
    if (c > cost[i]) continue;
    const int x = i % W, y = i / W;
    const int nb[4] = {x + 1 < W ? i + 1 : -1, x > 0 ? i - 1 : -1, y + 1 < H ? i + W : -1, y > 0 ? i - W : -1};
    for (int j : nb) {
      if (j < 0) continue;
      const float step = 1.0f + g[j] * g[j] / edge_cost;
      if (c + step < cost[j]) {
        cost[j] = c + step;
        out[j] = out[i];
        queue.emplace(cost[j], j);
      }
    }
  }
  split_disconnected(labels);
  relabel(labels);
}

} // namespace vitrail::seg
