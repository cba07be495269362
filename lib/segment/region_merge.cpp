#include "segment/region_graph.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace vitrail::seg {

RegionGraph::RegionGraph(const cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& weight) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(labels, &lo, &hi);
  const int n = static_cast<int>(hi) + 1;
  n_.assign(n, 0);
  w_.assign(n, 0);
  sum_.assign(n, cv::Vec3d(0, 0, 0));
  adj_.resize(n);
  stamp_.assign(n, 0);
  alive_.assign(n, 0);
  parent_.resize(n);
  for (int i = 0; i < n; ++i) parent_[i] = i;
  const cv::Mat3f lab = wc.lab;
  const cv::Mat1f grad = wc.grad;
  const int W = labels.cols, H = labels.rows;
  for (int y = 0; y < H; ++y) {
    const int* row = labels[y];
    const int* below = y + 1 < H ? labels[y + 1] : nullptr;
    for (int x = 0; x < W; ++x) {
      const int r = row[x];
      n_[r] += 1;
      w_[r] += weight.empty() ? 1.0 : weight(y, x);
      const cv::Vec3f c = lab(y, x);
      sum_[r] += cv::Vec3d(c[0], c[1], c[2]);
      alive_[r] = 1;
      auto link = [&](int q, float g) {
        if (q == r) return;
        Boundary& e1 = adj_[r][q];
        e1.length += 1, e1.grad_sum += g;
        Boundary& e2 = adj_[q][r];
        e2.length += 1, e2.grad_sum += g;
      };
      if (x + 1 < W) link(row[x + 1], 0.5f * (grad(y, x) + grad(y, x + 1)));
      if (below) link(below[x], 0.5f * (grad(y, x) + grad(y + 1, x)));
    }
  }
}

double RegionGraph::colour_distance2(int a, int b) const {
  const cv::Vec3d d = sum_[a] / n_[a] - sum_[b] / n_[b];
  return d.dot(d);
}

int RegionGraph::find(int r) const {
  while (parent_[r] != r) r = parent_[r] = parent_[parent_[r]];
  return r;
}

void RegionGraph::merge(int a, int b) {
  n_[a] += n_[b];
  w_[a] += w_[b];
  sum_[a] += sum_[b];
  alive_[b] = 0;
  parent_[b] = a;
  ++stamp_[a];
  ++stamp_[b];
  for (const auto& [c, e] : adj_[b]) {
    if (c == a) continue;
    Boundary& ac = adj_[a][c];
    ac.length += e.length, ac.grad_sum += e.grad_sum;
    adj_[c].erase(b);
    Boundary& ca = adj_[c][a];
    ca.length += e.length, ca.grad_sum += e.grad_sum;
  }
  adj_[a].erase(b);
  adj_[b].clear();
}

void RegionGraph::apply(cv::Mat1i& labels) const {
  std::vector<int> root(parent_.size());
  for (std::size_t i = 0; i < root.size(); ++i) root[i] = find(static_cast<int>(i));
  for (int y = 0; y < labels.rows; ++y) {
    int* row = labels[y];
    for (int x = 0; x < labels.cols; ++x) row[x] = root[row[x]];
  }
}

namespace {

// (cost, a, b, stamp a, stamp b); the smallest cost first, ties by ids: deterministic.
using Entry = std::tuple<double, int, int, int, int>;
using Heap = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

// Mumford-Shah merging cost (areas weighted by the piece density), raised on boundaries that
// run along strong gradients so that contours of the photo stay lead lines even between
// regions of similar mean colour.
double merge_cost(const RegionGraph& g, int a, int b, const Boundary& e) {
  const double na = g.weight(a), nb = g.weight(b);
  const double mean_grad = e.grad_sum / e.length;
  const double ward = na * nb / (na + nb) * (g.colour_distance2(a, b) + 1.0);
  return ward / e.length * (1.0 + mean_grad * mean_grad / 2.0);
}

} // namespace

void merge_regions(cv::Mat1i& labels, const WorkingCopy& wc, int target, const cv::Mat1f& density) {
  RegionGraph g(labels, wc, density);
  int alive = 0;
  double total = 0;
  for (int r = 0; r < g.size(); ++r) alive += g.alive(r), total += g.alive(r) ? g.weight(r) : 0.0;
  const double mean_weight = total / std::max(1, target);
  Heap heap;
  auto push_all = [&](int a) {
    for (const auto& [b, e] : g.neighbours(a)) {
      const int lo = std::min(a, b), hi = std::max(a, b);
      heap.emplace(merge_cost(g, a, b, e), lo, hi, g.stamp(lo), g.stamp(hi));
    }
  };
  for (int r = 0; r < g.size(); ++r)
    if (g.alive(r))
      for (const auto& [b, e] : g.neighbours(r))
        if (b > r) heap.emplace(merge_cost(g, r, b, e), r, b, g.stamp(r), g.stamp(b));
  // No region grows past 1.5 mean regions (density-weighted) while others can still merge:
  // colour alone would let a contrasty subject keep many regions and a busy but even
  // background few, whatever the density.  When no merge is left under the cap, it rises.
  double cap = 1.5 * mean_weight;
  std::vector<Entry> deferred;
  while (alive > target) {
    if (heap.empty()) {
      if (deferred.empty()) break;
      cap *= 1.25;
      for (const Entry& d : deferred) heap.push(d);
      deferred.clear();
    }
    const Entry top = heap.top();
    const auto [cost, a, b, sa, sb] = top;
    heap.pop();
    (void)cost;
    if (!g.alive(a) || !g.alive(b) || g.stamp(a) != sa || g.stamp(b) != sb) continue;
    if (g.weight(a) + g.weight(b) > cap) {
      deferred.push_back(top);
      continue;
    }
    // Keep the larger region's id so that the adjacency maps that move are the small ones.
    const bool a_big = g.area(a) >= g.area(b);
    const int keep = a_big ? a : b, gone = a_big ? b : a;
    g.merge(keep, gone);
    --alive;
    push_all(keep);
  }
  g.apply(labels);
}

void absorb_small(cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& glass_weight,
                  double min_area) {
  RegionGraph g(labels, wc, glass_weight);
  using Small = std::tuple<double, int, int>; // (glass area, region, stamp)
  std::priority_queue<Small, std::vector<Small>, std::greater<Small>> queue;
  int alive = 0;
  for (int r = 0; r < g.size(); ++r)
    if (g.alive(r)) {
      ++alive;
      if (g.weight(r) < min_area) queue.emplace(g.weight(r), r, g.stamp(r));
    }
  while (!queue.empty() && alive > 1) {
    const auto [w, r, s] = queue.top();
    queue.pop();
    (void)w;
    if (!g.alive(r) || g.stamp(r) != s || g.weight(r) >= min_area) continue;
    // The neighbour of nearest colour, among those sharing a real stretch of boundary; a
    // piece touching only by a corner is joined to its longest neighbour instead.
    int best = -1;
    double best_score = 1e300, longest = 0;
    for (const auto& [q, e] : g.neighbours(r)) longest = std::max(longest, e.length);
    for (const auto& [q, e] : g.neighbours(r)) {
      if (e.length < 0.25 * longest) continue;
      const double score = g.colour_distance2(r, q) / e.length;
      if (score < best_score) best_score = score, best = q;
    }
    if (best < 0) continue;
    g.merge(best, r);
    --alive;
    if (g.weight(best) < min_area) queue.emplace(g.weight(best), best, g.stamp(best));
  }
  g.apply(labels);
}

} // namespace vitrail::seg
