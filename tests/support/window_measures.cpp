#include "support/window_measures.hpp"

#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace vitrail::test {
namespace {

namespace OIIO = OIIO_NAMESPACE;

double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double lab_f(double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; }

struct Point {
  long long x, y;
};
long long cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Twice the area of the convex hull of `p` (Andrew's monotone chain).
long long hull_area2(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  p.erase(std::unique(p.begin(), p.end(), [](const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  if (p.size() < 3) return 0;
  std::vector<Point> h(2 * p.size());
  std::size_t k = 0;
  for (const Point& q : p) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  long long a = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Point& u = h[i];
    const Point& v = h[(i + 1) % h.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return std::llabs(a);
}

// Canny's edges of a lightness image (L*, modified): smoothed by a Gaussian of `sigma` px,
// gradients in L* per pixel, hysteresis at 2 and 5 L* per pixel.
cv::Mat lightness_edges(cv::Mat1f& L, double sigma) {
  cv::GaussianBlur(L, L, cv::Size(0, 0), sigma);
  cv::Mat1f gx, gy;
  cv::Sobel(L, gx, CV_32F, 1, 0, 3, 1.0 / 8.0); // 1/8: the 3x3 Sobel of a unit ramp is 8
  cv::Sobel(L, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::Mat dx, dy, edges;
  gx.convertTo(dx, CV_16S, 10.0); // tenths of an L* unit per pixel
  gy.convertTo(dy, CV_16S, 10.0);
  cv::Canny(dx, dy, edges, 20, 50, true);
  return edges;
}

// Ranks 1..n, ties given the mean of the ranks they span.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

} // namespace

namespace {

// Pieces per block (by centroid) against `detail` per block (its mean over the block's pixels):
// Spearman's rho.
double pieces_against(const cv::Mat1f& detail_px, const MapSource& map, int blocks) {
  const int W = map.width(), H = map.height();
  const std::size_t nb = static_cast<std::size_t>(blocks) * blocks;
  std::vector<double> detail(nb, 0), px(nb, 0), pieces(nb, 0);
  const float* tile = map.planes.plane(ch_tile);
  int n = 0;
  for (std::size_t i = 0; i < map.planes.pixels(); ++i) n = std::max(n, static_cast<int>(tile[i]));
  std::vector<double> sx(n + 1, 0), sy(n + 1, 0), area(n + 1, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t b = static_cast<std::size_t>(y * blocks / H) * blocks + x * blocks / W;
      detail[b] += detail_px(y, x), px[b] += 1;
      const int t = static_cast<int>(tile[static_cast<std::size_t>(y) * W + x]);
      if (t > 0) sx[t] += x + 0.5, sy[t] += y + 0.5, area[t] += 1;
    }
  for (int t = 1; t <= n; ++t) {
    if (area[t] <= 0) continue;
    const int bx = std::min(blocks - 1, static_cast<int>(sx[t] / area[t] * blocks / W));
    const int by = std::min(blocks - 1, static_cast<int>(sy[t] / area[t] * blocks / H));
    pieces[static_cast<std::size_t>(by) * blocks + bx] += 1;
  }
  for (std::size_t b = 0; b < nb; ++b) detail[b] /= std::max(1.0, px[b]);
  return pearson(ranks(pieces), ranks(detail));
}

// The photo's CIELAB lightness L*, per pixel.
cv::Mat1f lightness_of(const RgbImage& photo) {
  cv::Mat1f L(photo.height, photo.width);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * photo.width + x;
      L(y, x) = static_cast<float>(srgb8_to_lab(photo.rgb[3 * i], photo.rgb[3 * i + 1], photo.rgb[3 * i + 2])[0]);
    }
  return L;
}

// The photo's luma Y' (Rec. 601, 8-bit scale), as float: another signal than CIELAB L*.
cv::Mat1f luma(const RgbImage& photo) {
  cv::Mat1f y(photo.height, photo.width);
  for (int r = 0; r < photo.height; ++r)
    for (int c = 0; c < photo.width; ++c) {
      const std::size_t i = (static_cast<std::size_t>(r) * photo.width + c) * 3;
      y(r, c) = 0.299f * photo.rgb[i] + 0.587f * photo.rgb[i + 1] + 0.114f * photo.rgb[i + 2];
    }
  return y;
}

} // namespace

double detail_correlation(const RgbImage& photo, const MapSource& map, int blocks) {
  const int W = map.width(), H = map.height();
  cv::Mat1f L = lightness_of(photo);
  cv::GaussianBlur(L, L, cv::Size(0, 0), 0.01 * std::max(W, H));
  cv::Mat1f gx, gy, mag;
  cv::Sobel(L, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(L, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(gx, gy, mag);
  return pieces_against(mag, map, blocks);
}

double contour_correlation(const RgbImage& photo, const MapSource& map, int blocks) {
  const int W = map.width(), H = map.height();
  cv::Mat1f L = lightness_of(photo);
  const cv::Mat edges = lightness_edges(L, 0.0025 * std::hypot(W, H)); // measure_window's strong edges
  cv::Mat1f density;
  edges.convertTo(density, CV_32F, 1.0 / 255.0);
  return pieces_against(density, map, blocks);
}

cv::Mat long_lines(const cv::Mat& edges, double min_extent) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(edges, labels, stats, centroids, 8, CV_32S);
  std::vector<char> keep(static_cast<std::size_t>(n), 0);
  for (int k = 1; k < n; ++k)
    keep[static_cast<std::size_t>(k)] =
        std::max(stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT)) >= min_extent;
  cv::Mat1b out(edges.size(), static_cast<unsigned char>(0));
  for (int y = 0; y < edges.rows; ++y)
    for (int x = 0; x < edges.cols; ++x)
      if (keep[static_cast<std::size_t>(labels.at<int>(y, x))] && labels.at<int>(y, x) > 0) out(y, x) = 255;
  return out;
}

cv::Mat marr_hildreth_edges(const RgbImage& photo, double sigma, double min_slope) {
  cv::Mat1f y = luma(photo);
  cv::GaussianBlur(y, y, cv::Size(0, 0), sigma);
  cv::Mat1f lap, gx, gy;
  cv::Laplacian(y, lap, CV_32F, 3);
  cv::Sobel(y, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(y, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::Mat1b edges(y.size(), static_cast<unsigned char>(0));
  for (int r = 0; r < y.rows; ++r)
    for (int c = 0; c < y.cols; ++c) {
      if (std::hypot(gx(r, c), gy(r, c)) < min_slope) continue;
      // A sign change to the right or below: the pixel of the two nearer to zero is the edge.
      const float v = lap(r, c);
      for (const auto& [nr, nc] : {std::pair<int, int>{r, c + 1}, std::pair<int, int>{r + 1, c}}) {
        if (nr >= y.rows || nc >= y.cols) continue;
        const float w = lap(nr, nc);
        if ((v < 0) != (w < 0) && v != w) {
          if (std::fabs(v) <= std::fabs(w)) edges(r, c) = 255;
          else if (std::hypot(gx(nr, nc), gy(nr, nc)) >= min_slope) edges(nr, nc) = 255;
        }
      }
    }
  return edges;
}

double outline_roughness(const MapSource& map, double sigma) {
  const int W = map.width(), H = map.height();
  const float* tile = map.planes.plane(ch_tile);
  const float* cov = map.planes.plane(ch_a);
  int n = 0;
  for (std::size_t i = 0; i < map.planes.pixels(); ++i) n = std::max(n, static_cast<int>(tile[i]));
  // Each piece's bounding box, so that its mask is cut out small.
  std::vector<cv::Rect> box(static_cast<std::size_t>(n) + 1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int t = static_cast<int>(tile[static_cast<std::size_t>(y) * W + x]);
      if (t > 0) box[t] |= cv::Rect(x, y, 1, 1);
    }
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<double> per_piece;
  for (int t = 1; t <= n; ++t) {
    if (box[t].area() == 0) continue;
    const cv::Rect r(box[t].x - 1, box[t].y - 1, box[t].width + 2, box[t].height + 2);
    cv::Mat1b mask(r.size(), static_cast<std::uint8_t>(0));
    for (int y = std::max(0, r.y); y < std::min(H, r.y + r.height); ++y)
      for (int x = std::max(0, r.x); x < std::min(W, r.x + r.width); ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        if (static_cast<int>(tile[i]) == t && cov[i] >= 0.5f) mask(y - r.y, x - r.x) = 255;
      }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    const auto& c = *std::max_element(contours.begin(), contours.end(),
                                      [](const auto& a, const auto& b) { return a.size() < b.size(); });
    const int m = static_cast<int>(c.size());
    if (m < 4 * radius) continue; // too small to smooth at this scale
    std::vector<double> dev(m);
    for (int i = 0; i < m; ++i) {
      double sx = 0, sy = 0, sw = 0;
      for (int k = -radius; k <= radius; ++k) {
        const cv::Point& q = c[static_cast<std::size_t>(((i + k) % m + m) % m)];
        sx += kernel[k + radius] * q.x, sy += kernel[k + radius] * q.y, sw += kernel[k + radius];
      }
      dev[i] = std::hypot(c[i].x - sx / sw, c[i].y - sy / sw);
    }
    std::nth_element(dev.begin(), dev.begin() + m / 2, dev.end());
    per_piece.push_back(dev[m / 2]);
  }
  if (per_piece.empty()) return NAN;
  std::nth_element(per_piece.begin(), per_piece.begin() + per_piece.size() / 2, per_piece.end());
  return per_piece[per_piece.size() / 2];
}

std::array<double, 3> srgb8_to_lab(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8) {
  return linear_rgb_to_lab(srgb_to_linear(r8 / 255.0), srgb_to_linear(g8 / 255.0), srgb_to_linear(b8 / 255.0));
}

std::array<double, 3> linear_rgb_to_lab(double r, double g, double b) {
  // IEC 61966-2-1 (sRGB, D65) to XYZ, then CIELAB against D65's white.
  const double X = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double Z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double fx = lab_f(X / 0.95047), fy = lab_f(Y / 1.0), fz = lab_f(Z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

RgbImage read_rgb(const std::string& path) {
  RgbImage img;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return img;
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<std::uint8_t> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data())) return img;
  img.width = spec.width, img.height = spec.height;
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  for (std::size_t i = 0; i < static_cast<std::size_t>(img.width) * img.height; ++i)
    for (int c = 0; c < 3; ++c) img.rgb[3 * i + c] = px[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
  return img;
}

RgbImage resized(const RgbImage& photo, int width, int height) {
  if (photo.width == width && photo.height == height) return photo;
  const cv::Mat src(photo.height, photo.width, CV_8UC3, const_cast<std::uint8_t*>(photo.rgb.data()));
  cv::Mat dst;
  cv::resize(src, dst, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  RgbImage out;
  out.width = width, out.height = height;
  out.rgb.assign(dst.data, dst.data + dst.total() * 3);
  return out;
}

WindowMeasures measure_window(const RgbImage& photo, const MapSource& map, double reach) {
  WindowMeasures m;
  const int W = map.width(), H = map.height();
  const float* tile = map.planes.plane(ch_tile);
  const float* cov = map.planes.plane(ch_a);
  int n = 0;
  for (std::size_t i = 0; i < map.planes.pixels(); ++i) n = std::max(n, static_cast<int>(tile[i]));

  // Solidity: per piece and row, the extreme pixels; their squares' corners span the hull.
  std::vector<std::vector<Point>> corners(static_cast<std::size_t>(n) + 1);
  std::vector<long long> area(static_cast<std::size_t>(n) + 1, 0);
  for (int y = 0; y < H; ++y) {
    std::vector<int> lo(static_cast<std::size_t>(n) + 1, W), hi(static_cast<std::size_t>(n) + 1, -1);
    std::vector<int> seen;
    for (int x = 0; x < W; ++x) {
      const int t = static_cast<int>(tile[static_cast<std::size_t>(y) * W + x]);
      if (t <= 0) continue;
      if (hi[t] < 0) seen.push_back(t);
      lo[t] = std::min(lo[t], x), hi[t] = std::max(hi[t], x);
      ++area[t];
    }
    for (int t : seen)
      for (long long cx : {static_cast<long long>(lo[t]), static_cast<long long>(hi[t]) + 1})
        for (long long cy : {static_cast<long long>(y), static_cast<long long>(y) + 1}) corners[t].push_back({cx, cy});
  }
  for (int t = 1; t <= n; ++t) {
    if (!area[t]) continue;
    ++m.pieces;
    const long long h2 = hull_area2(corners[t]);
    m.solidity.push_back(h2 > 0 ? 2.0 * static_cast<double>(area[t]) / static_cast<double>(h2) : 1.0);
  }
  std::sort(m.solidity.begin(), m.solidity.end());
  if (!m.solidity.empty())
    m.solidity_p05 = m.solidity[static_cast<std::size_t>(0.05 * static_cast<double>(m.solidity.size() - 1))];

  double lead = 0;
  for (std::size_t i = 0; i < map.planes.pixels(); ++i) lead += 1.0 - cov[i];
  m.lead_fraction = lead / static_cast<double>(std::max<std::size_t>(1, map.planes.pixels()));

  // The photo's lightness, its smoothed gradient in L* per pixel, and Canny's hysteresis.
  cv::Mat1f L(H, W);
  std::vector<std::array<double, 3>> lab(static_cast<std::size_t>(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      lab[i] = srgb8_to_lab(photo.rgb[3 * i], photo.rgb[3 * i + 1], photo.rgb[3 * i + 2]);
      L(y, x) = static_cast<float>(lab[i][0]);
    }
  const cv::Mat edges = lightness_edges(L, 0.0025 * std::hypot(W, H));
  cv::Mat1b not_lead(H, W);
  for (std::size_t i = 0; i < map.planes.pixels(); ++i) not_lead.data[i] = cov[i] < 0.5f ? 0 : 255;
  cv::Mat1f dist;
  cv::distanceTransform(not_lead, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  long long near = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!edges.at<std::uint8_t>(y, x)) continue;
      ++m.strong_edge_px;
      near += dist(y, x) <= reach;
    }
  m.edge_on_lead = m.strong_edge_px ? static_cast<double>(near) / static_cast<double>(m.strong_edge_px) : NAN;

  // The photo against its pieces' mean colours (in CIELAB).
  std::vector<std::array<double, 4>> sum(static_cast<std::size_t>(n) + 1, {0, 0, 0, 0});
  for (std::size_t i = 0; i < lab.size(); ++i) {
    const int t = static_cast<int>(tile[i]);
    if (t <= 0) continue;
    for (int c = 0; c < 3; ++c) sum[t][c] += lab[i][c];
    sum[t][3] += 1;
  }
  double de = 0, count = 0;
  for (std::size_t i = 0; i < lab.size(); ++i) {
    const int t = static_cast<int>(tile[i]);
    if (t <= 0) continue;
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(lab[i][c] - sum[t][c] / sum[t][3], 2);
    de += std::sqrt(d2);
    count += 1;
  }
  m.piece_delta_e = count > 0 ? de / count : NAN;
  return m;
}

BlockDeltaE block_delta_e(const RgbImage& a, const RgbImage& b, const std::vector<bool>& glass, int blocks) {
  BlockDeltaE r;
  const int W = a.width, H = a.height;
  std::vector<std::array<double, 7>> acc(static_cast<std::size_t>(blocks) * blocks, {0, 0, 0, 0, 0, 0, 0});
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      if (!glass.empty() && !glass[i]) continue;
      const auto la = srgb8_to_lab(a.rgb[3 * i], a.rgb[3 * i + 1], a.rgb[3 * i + 2]);
      const auto lb = srgb8_to_lab(b.rgb[3 * i], b.rgb[3 * i + 1], b.rgb[3 * i + 2]);
      auto& s = acc[static_cast<std::size_t>(y * blocks / H) * blocks + x * blocks / W];
      for (int c = 0; c < 3; ++c) s[c] += la[c], s[3 + c] += lb[c];
      s[6] += 1;
    }
  std::vector<double> de;
  double la_sum = 0, lb_sum = 0;
  for (const auto& s : acc) {
    if (s[6] < 1) continue;
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += std::pow((s[c] - s[3 + c]) / s[6], 2);
    de.push_back(std::sqrt(d2));
    la_sum += s[0] / s[6], lb_sum += s[3] / s[6];
  }
  if (de.empty()) return r;
  r.mean = std::accumulate(de.begin(), de.end(), 0.0) / static_cast<double>(de.size());
  std::sort(de.begin(), de.end());
  r.median = de[de.size() / 2];
  r.mean_lightness_a = la_sum / static_cast<double>(de.size());
  r.mean_lightness_b = lb_sum / static_cast<double>(de.size());
  return r;
}

GlassClipping glass_clipping(const MapSource& map, const RgbImage& lit, int clip_level) {
  GlassClipping g;
  g.glass.resize(map.planes.pixels());
  for (std::size_t i = 0; i < g.glass.size(); ++i) {
    g.glass[i] = map.planes.plane(ch_a)[i] >= 0.999f;
    if (!g.glass[i]) continue;
    ++g.glass_px;
    g.clipped += lit.rgb[3 * i] >= clip_level || lit.rgb[3 * i + 1] >= clip_level || lit.rgb[3 * i + 2] >= clip_level;
  }
  return g;
}

SeenWindow seen_as_a_whole(const RgbImage& photo, const RgbImage& window, int blocks) {
  // Linear light, averaged: what the eye takes in where it no longer tells lead from glass.
  auto lab_of = [](const std::array<double, 3>& rgb) { return linear_rgb_to_lab(rgb[0], rgb[1], rgb[2]); };
  auto linear = [](std::uint8_t v) { return srgb_to_linear(v / 255.0); };
  const int W = photo.width, H = photo.height;
  std::vector<std::array<double, 7>> acc(static_cast<std::size_t>(blocks) * blocks, {0, 0, 0, 0, 0, 0, 0});
  std::array<double, 3> whole_a{0, 0, 0}, whole_b{0, 0, 0};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      auto& s = acc[static_cast<std::size_t>(y * blocks / H) * blocks + x * blocks / W];
      for (int c = 0; c < 3; ++c) {
        const double a = linear(photo.rgb[3 * i + c]), b = linear(window.rgb[3 * i + c]);
        s[c] += a, s[3 + c] += b, whole_a[c] += a, whole_b[c] += b;
      }
      s[6] += 1;
    }
  SeenWindow r;
  std::vector<double> de;
  for (const auto& s : acc) {
    if (s[6] < 1) continue;
    const auto a = lab_of({s[0] / s[6], s[1] / s[6], s[2] / s[6]}), b = lab_of({s[3] / s[6], s[4] / s[6], s[5] / s[6]});
    de.push_back(std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])));
  }
  if (de.empty()) return r;
  std::sort(de.begin(), de.end());
  r.block_median_delta_e = de[de.size() / 2];
  const double n = static_cast<double>(W) * H;
  r.lightness_photo = lab_of({whole_a[0] / n, whole_a[1] / n, whole_a[2] / n})[0];
  r.lightness_window = lab_of({whole_b[0] / n, whole_b[1] / n, whole_b[2] / n})[0];
  return r;
}

PaintMeasures measure_paint(const RgbImage& photo, const MapSource& map, double lead_width) {
  PaintMeasures m;
  const int W = map.width(), H = map.height();
  const float* cov = map.planes.plane(ch_a);
  const float* paint = map.planes.plane(ch_paint);
  cv::Mat1f L = lightness_of(photo);
  const cv::Mat edges = lightness_edges(L, 2.0);
  // The other rule's lines (issue 17, item 5): zero crossings of the luma's Laplacian of a
  // Gaussian (sigma 2 px) where it rises at least 8 levels a pixel, in chains at least 2% of
  // the diagonal long: the strong lines a painter traces, not texture, which he leaves to the
  // matt (glazier-notes.md).
  const cv::Mat other = long_lines(marr_hildreth_edges(photo, 2.0, 8.0), 0.02 * std::hypot(W, H));

  // Distances (px) to lead, to paint >= 0.25 and to an edge.
  cv::Mat1b not_lead(H, W), not_painted(H, W), not_edge(H, W);
  double paint_sum = 0;
  long long glass = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      not_lead(y, x) = cov[i] < 0.5f ? 0 : 255;
      not_painted(y, x) = paint[i] >= 0.25f ? 0 : 255;
      not_edge(y, x) = edges.at<std::uint8_t>(y, x) ? 0 : 255;
      if (cov[i] >= 0.5f) paint_sum += paint[i], ++glass;
    }
  cv::Mat1f to_lead, to_paint, to_edge;
  cv::distanceTransform(not_lead, to_lead, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(not_painted, to_paint, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::distanceTransform(not_edge, to_edge, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  m.mean_paint = glass ? paint_sum / static_cast<double>(glass) : 0.0;
  long long recalled = 0, precise = 0;
  const double far = 2.0 * lead_width;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!(to_lead(y, x) > far)) continue;
      if (!not_edge(y, x)) {
        ++m.far_edges;
        recalled += to_paint(y, x) <= 2.0f;
      }
      if (!not_painted(y, x)) {
        ++m.far_painted;
        precise += to_edge(y, x) <= 3.0f;
      }
    }
  m.edge_recall = m.far_edges ? static_cast<double>(recalled) / static_cast<double>(m.far_edges) : NAN;
  long long other_recalled = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (to_lead(y, x) > far && other.at<std::uint8_t>(y, x)) ++m.far_other_edges, other_recalled += to_paint(y, x) <= 2.0f;
  m.other_edge_recall =
      m.far_other_edges ? static_cast<double>(other_recalled) / static_cast<double>(m.far_other_edges) : NAN;
  m.paint_precision = m.far_painted ? static_cast<double>(precise) / static_cast<double>(m.far_painted) : NAN;
  return m;
}

int most_pieces_round_a_point(const MapSource& map, double radius) {
  const int W = map.width(), H = map.height();
  const float* tile = map.planes.plane(ch_tile);
  constexpr int samples = 48;
  std::vector<std::pair<int, int>> ring;
  for (int k = 0; k < samples; ++k) {
    const double a = 2 * M_PI * k / samples;
    ring.emplace_back(static_cast<int>(std::lround(radius * std::cos(a))), static_cast<int>(std::lround(radius * std::sin(a))));
  }
  int most = 0;
  std::vector<int> seen;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (tile[static_cast<std::size_t>(y) * W + x] != 0) continue; // lead only
      seen.clear();
      for (const auto& [dx, dy] : ring) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= W || v >= H) continue;
        const int t = static_cast<int>(tile[static_cast<std::size_t>(v) * W + u]);
        if (t > 0 && std::find(seen.begin(), seen.end(), t) == seen.end()) seen.push_back(t);
      }
      most = std::max(most, static_cast<int>(seen.size()));
    }
  return most;
}

int glass_specks(const MapSource& map) {
  const int W = map.width(), H = map.height();
  const float* tile = map.planes.plane(ch_tile);
  const float* a = map.planes.plane(ch_a);
  auto glass = [&](int i) { return tile[i] != 0 && a[i] > 0.0f; };
  std::vector<char> seen(map.planes.pixels(), 0);
  std::vector<char> has_part(static_cast<std::size_t>(*std::max_element(tile, tile + map.planes.pixels())) + 1, 0);
  int specks = 0;
  std::vector<int> stack;
  for (int start = 0; start < W * H; ++start) {
    if (!glass(start) || seen[start]) continue;
    char& part = has_part[static_cast<std::size_t>(tile[start])];
    if (part) ++specks;
    part = 1;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % W, y = i / W;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
          const int j = ny * W + nx;
          if (!seen[j] && glass(j) && tile[j] == tile[i]) seen[j] = 1, stack.push_back(j);
        }
    }
  }
  return specks;
}

namespace {

// `path` with points inserted so that none is more than `step` from the next; a closed
// outline is followed back to its first point.
std::vector<PathPoint> resampled(const std::vector<PathPoint>& path, double step, bool closed) {
  std::vector<PathPoint> p;
  if (path.empty()) return p;
  if (!closed) p.push_back(path.front());
  const std::size_t segments = closed ? path.size() : path.size() - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const PathPoint &a = path[k], &b = path[(k + 1) % path.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / step)));
    for (int i = closed ? 0 : 1; closed ? i < n : i <= n; ++i)
      p.push_back({a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n});
  }
  return p;
}

// The chord-turn angle (radians, signed: positive counter-clockwise) at every point with
// `arm` of the path on both sides, the chords' ends exactly `arm` along it; a closed path is laid out three times so that every point
// of the middle lap has.  `f` is called with each angle.
template <class F> void each_turn(const std::vector<PathPoint>& path, double arm, bool closed, F&& f) {
  const std::vector<PathPoint> lap = resampled(path, arm / 10, closed);
  std::vector<PathPoint> p = lap;
  if (closed)
    for (int k = 0; k < 2; ++k) p.insert(p.end(), lap.begin(), lap.end());
  std::vector<double> s(p.size(), 0); // arc length
  for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  const std::size_t first = closed ? lap.size() : 0, last = closed ? 2 * lap.size() : p.size();
  // The point at arc length t, between the samples around it.
  auto at_length = [&](double t) {
    const auto k = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin()); // s[k-1] <= t < s[k]
    const PathPoint &u = p[k - 1], &v = p[std::min(k, p.size() - 1)];
    const double span = k < p.size() ? s[k] - s[k - 1] : 0, w = span > 0 ? (t - s[k - 1]) / span : 0;
    return PathPoint{u.x + (v.x - u.x) * w, u.y + (v.y - u.y) * w};
  };
  for (std::size_t i = first; i < last; ++i) {
    if (s[i] - arm < 0 || s[i] + arm > s.back()) continue;
    const PathPoint a = at_length(s[i] - arm), &o = p[i], b = at_length(s[i] + arm);
    const double ux = o.x - a.x, uy = o.y - a.y, vx = b.x - o.x, vy = b.y - o.y;
    f(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  }
}

} // namespace

double sharpest_turn(const std::vector<PathPoint>& curve, double arm) {
  double worst = 0;
  each_turn(curve, arm, false, [&](double t) { worst = std::max(worst, std::abs(t)); });
  return worst * 180 / M_PI;
}

double sharpest_inside_turn(const std::vector<PathPoint>& outline, double arm) {
  if (outline.size() < 3) return 0;
  double area = 0; // twice the signed area: its sign is the outline's sense
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const PathPoint &a = outline[k], &b = outline[(k + 1) % outline.size()];
    area += a.x * b.y - b.x * a.y;
  }
  const double sense = area > 0 ? 1 : -1;
  double worst = 0;
  each_turn(outline, arm, true, [&](double t) { worst = std::max(worst, -t * sense); });
  return worst * 180 / M_PI;
}

} // namespace vitrail::test
