#include "segment/tiling_metrics.hpp"

#include "segment/colour.hpp"
#include "segment/tiling.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vitrail {

double default_lead_width(int width, int height) {
  return std::max(1.5, 0.004 * std::sqrt(static_cast<double>(width) * height));
}

namespace {

int root(std::vector<int>& p, int i) {
  while (p[i] != i) i = p[i] = p[p[i]];
  return i;
}

// Per tile, the 4-connected (or, `eight`, 8-connected) parts of its pixels where `member(i)`
// holds: how many, their pixels together, and the pixels of the largest.
struct TileParts {
  std::vector<int> parts, largest;
  std::vector<long long> total;
};

template <class Member> TileParts tile_parts(const TilingView& v, int n, const Member& member, bool eight = false) {
  const int W = v.width, H = v.height;
  std::vector<int> parent(v.tiles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int i = y * W + x;
      if (!member(i)) continue;
      const bool below = y + 1 < H;
      for (int j : {x + 1 < W ? i + 1 : -1, below ? i + W : -1, eight && below && x + 1 < W ? i + W + 1 : -1,
                    eight && below && x > 0 ? i + W - 1 : -1})
        if (j >= 0 && member(j) && v.tiles[j] == v.tiles[i]) {
          const int a = root(parent, i), b = root(parent, j);
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    }
  std::vector<int> size(v.tiles.size(), 0);
  for (int i = 0; i < static_cast<int>(v.tiles.size()); ++i)
    if (member(i)) ++size[root(parent, i)];
  TileParts p;
  p.parts.assign(static_cast<std::size_t>(n) + 1, 0);
  p.largest.assign(static_cast<std::size_t>(n) + 1, 0);
  p.total.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < static_cast<int>(v.tiles.size()); ++i) {
    if (!member(i) || root(parent, i) != i) continue;
    const int t = v.tiles[i];
    ++p.parts[t];
    p.total[t] += size[i];
    p.largest[t] = std::max(p.largest[t], size[i]);
  }
  return p;
}

// Number of tiles made of more than one 8-connected part (a thin tip of glass that crosses the
// pixel grid diagonally is one piece).
int count_disconnected(const TilingView& v, int n) {
  const TileParts p = tile_parts(v, n, [&](int i) { return v.tiles[i] != 0; }, true);
  return static_cast<int>(std::count_if(p.parts.begin(), p.parts.end(), [](int k) { return k > 1; }));
}

// Glass on the wrong side of a came (issue 13, item 8): per tile, the 8-connected parts of its
// glass (coverage > 0) other than the largest, and their pixels.  Lit from behind, each shows
// as a point of light in the lead.  Lead is coverage 0: glass joined to its piece through
// anti-aliased pixels, or corner to corner where a thin tip crosses the grid diagonally, is
// not cut off by lead (a tip's last pixel can reach 0.5 beside pixels of 0.4).
std::pair<int, long long> count_glass_specks(const TilingView& v, int n) {
  const TileParts p = tile_parts(v, n, [&](int i) { return v.tiles[i] != 0 && v.coverage[i] > 0.0f; }, true);
  int specks = 0;
  long long pixels = 0;
  for (int t = 1; t <= n; ++t)
    if (p.parts[t] > 1) specks += p.parts[t] - 1, pixels += p.total[t] - p.largest[t];
  return {specks, pixels};
}

// Ranks 1..n, ties the mean of the ranks they span.
std::vector<double> ranks_of(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

// Spearman's rho over 6 x 6 blocks between the pieces whose centroid lies in a block and the
// block's mean lightness gradient (Gaussian sigma 1% of the longer side); NaN when either is
// constant.
double detail_rho(const seg::WorkingCopy& wc, const TilingView& v, int n) {
  constexpr int blocks = 6;
  cv::Mat1f L;
  cv::extractChannel(wc.photo_lab, L, 0);
  cv::GaussianBlur(L, L, cv::Size(0, 0), std::max(0.5, 0.01 * std::max(L.cols, L.rows)));
  cv::Mat1f gx, gy, mag;
  cv::Sobel(L, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(L, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(gx, gy, mag);
  std::vector<double> detail(blocks * blocks, 0), px(blocks * blocks, 0), pieces(blocks * blocks, 0);
  for (int y = 0; y < mag.rows; ++y)
    for (int x = 0; x < mag.cols; ++x) {
      const int b = (y * blocks / mag.rows) * blocks + x * blocks / mag.cols;
      detail[b] += mag(y, x), px[b] += 1;
    }
  std::vector<double> sx(static_cast<std::size_t>(n) + 1, 0), sy(sx.size(), 0), area(sx.size(), 0);
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      const int t = v.tiles[static_cast<std::size_t>(y) * v.width + x];
      if (t > 0) sx[t] += x + 0.5, sy[t] += y + 0.5, area[t] += 1;
    }
  for (int t = 1; t <= n; ++t) {
    if (area[t] <= 0) continue;
    const int bx = std::min(blocks - 1, static_cast<int>(sx[t] / area[t] * blocks / v.width));
    const int by = std::min(blocks - 1, static_cast<int>(sy[t] / area[t] * blocks / v.height));
    pieces[static_cast<std::size_t>(by) * blocks + bx] += 1;
  }
  for (std::size_t b = 0; b < detail.size(); ++b) detail[b] /= std::max(1.0, px[b]);
  const std::vector<double> a = ranks_of(pieces), d = ranks_of(detail);
  const double mean = (blocks * blocks + 1) / 2.0;
  double sad = 0, saa = 0, sdd = 0;
  for (std::size_t b = 0; b < a.size(); ++b)
    sad += (a[b] - mean) * (d[b] - mean), saa += (a[b] - mean) * (a[b] - mean), sdd += (d[b] - mean) * (d[b] - mean);
  return saa > 0 && sdd > 0 ? sad / std::sqrt(saa * sdd) : NAN;
}

} // namespace

cv::Mat strong_edges(const seg::WorkingCopy& wc) {
  cv::Mat grey, edges;
  cv::cvtColor(wc.simplified, grey, cv::COLOR_RGB2GRAY);
  cv::Canny(grey, edges, strong_edge_low, strong_edge_high, 3, true);
  return edges;
}

Json tiling_metrics(const Photo& photo, const TilingView& v, double lead_width,
                    std::int64_t work_pixels) {
  const int W = v.width, H = v.height;
  // Compare at the window's size: resample the photo to it if the sizes differ.
  if (photo.width != W || photo.height != H) {
    Photo same;
    const cv::Mat src(photo.height, photo.width, CV_8UC3, const_cast<std::uint8_t*>(photo.rgb.data()));
    cv::Mat dst;
    cv::resize(src, dst, cv::Size(W, H), 0, 0, cv::INTER_AREA);
    same.width = W, same.height = H;
    same.rgb.assign(dst.data, dst.data + dst.total() * 3);
    return tiling_metrics(seg::make_working_copy(same, work_pixels), v, lead_width);
  }
  return tiling_metrics(seg::make_working_copy(photo, work_pixels), v, lead_width);
}

Json tiling_metrics(const seg::WorkingCopy& wc, const TilingView& v, double lead_width) {
  const int W = v.width, H = v.height;
  const double s = wc.scale;

  // Areas.
  const int n = v.tiles.empty() ? 0 : *std::max_element(v.tiles.begin(), v.tiles.end());
  std::vector<double> area(static_cast<std::size_t>(n) + 1, 0);
  for (auto t : v.tiles) area[t] += 1;
  std::vector<double> areas;
  for (int t = 1; t <= n; ++t)
    if (area[t] > 0) areas.push_back(area[t]);
  std::sort(areas.begin(), areas.end());

  // Solidity.
  const cv::Mat1i tiles(H, W, const_cast<std::int32_t*>(v.tiles.data()));
  const auto sol_all = seg::solidities(tiles, n);
  std::vector<double> sol;
  for (int t = 1; t <= n; ++t)
    if (area[t] > 0) sol.push_back(sol_all[t]);
  std::sort(sol.begin(), sol.end());

  // Lead fraction.
  double lead = 0;
  for (float c : v.coverage) lead += 1.0 - c;
  lead /= static_cast<double>(std::max<std::size_t>(1, v.coverage.size()));

  // Delta E between the photo and its piece means, on the working copy.
  const int w = wc.photo_lab.cols, h = wc.photo_lab.rows;
  std::vector<cv::Vec3d> sum(static_cast<std::size_t>(n) + 1, cv::Vec3d(0, 0, 0));
  std::vector<double> cnt(static_cast<std::size_t>(n) + 1, 0);
  std::vector<int> at(static_cast<std::size_t>(w) * h, 0);
  const cv::Mat3f lab = wc.photo_lab;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int fx = std::min(W - 1, static_cast<int>((x + 0.5) * s)), fy = std::min(H - 1, static_cast<int>((y + 0.5) * s));
      const int t = v.tiles[static_cast<std::size_t>(fy) * W + fx];
      at[static_cast<std::size_t>(y) * w + x] = t;
      if (!t) continue;
      const cv::Vec3f c = lab(y, x);
      sum[t] += cv::Vec3d(c[0], c[1], c[2]);
      cnt[t] += 1;
    }
  double de = 0, de_n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int t = at[static_cast<std::size_t>(y) * w + x];
      if (!t) continue;
      const cv::Vec3d m = sum[t] / cnt[t];
      const cv::Vec3f c = lab(y, x);
      de += seg::delta_e({c[0], c[1], c[2]}, {m[0], m[1], m[2]});
      de_n += 1;
    }

  // Strong edges of the simplified photo, and their distance to lead (full size).
  const cv::Mat edges = strong_edges(wc);
  cv::Mat1b not_lead(H, W);
  for (std::size_t i = 0; i < v.coverage.size(); ++i) not_lead.data[i] = v.coverage[i] < 0.5f ? 0 : 255;
  cv::Mat1f dist;
  cv::distanceTransform(not_lead, dist, cv::DIST_L2, cv::DIST_MASK_5, CV_32F);
  double strong = 0, near = 0;
  const double reach = 1.5 * lead_width;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!edges.at<std::uint8_t>(y, x)) continue;
      strong += 1;
      const int fx = std::min(W - 1, static_cast<int>((x + 0.5) * s)), fy = std::min(H - 1, static_cast<int>((y + 0.5) * s));
      if (dist(fy, fx) <= reach) near += 1;
    }

  auto pct = [](const std::vector<double>& a, double q) {
    return a.empty() ? 0.0 : a[static_cast<std::size_t>(q * static_cast<double>(a.size() - 1))];
  };
  Json j = Json::object();
  j.set("tile_count", static_cast<long long>(areas.size()));
  Json a = Json::object();
  a.set("min", pct(areas, 0.0));
  a.set("median", pct(areas, 0.5));
  a.set("max", pct(areas, 1.0));
  j.set("tile_area_px", a);
  Json so = Json::object();
  so.set("min", pct(sol, 0.0));
  so.set("p05", pct(sol, 0.05));
  j.set("solidity", so);
  j.set("mean_delta_e", de_n > 0 ? de / de_n : 0.0);
  j.set("lead_fraction", lead);
  j.set("lead_width_px", lead_width);
  j.set("strong_edge_px", static_cast<long long>(strong));
  // null, not a perfect score, when the photo has no strong edge to follow.
  j.set("edge_on_lead_fraction", strong > 0 ? Json(near / strong) : Json());
  j.set("disconnected_tiles", count_disconnected(v, n));
  const auto [specks, speck_px] = count_glass_specks(v, n);
  j.set("glass_specks", specks);
  j.set("glass_speck_px", speck_px);
  // Issue 11's piece-size target: do the pieces follow the photo's detail?
  const double rho = detail_rho(wc, v, n);
  j.set("detail_rho", std::isfinite(rho) ? Json(rho) : Json());
  return j;
}

} // namespace vitrail
