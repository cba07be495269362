#include "segment/window_plan.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vitrail::seg {
namespace {

// Bilinear sample of a working-size field at working coordinates (u, v) (pixel centres at
// integers), clamped at the edges.
struct Bilinear {
  int x0, y0, x1, y1;
  float fx, fy;
  Bilinear(double u, double v, int W, int H) {
    u = std::clamp(u, 0.0, W - 1.0);
    v = std::clamp(v, 0.0, H - 1.0);
    x0 = static_cast<int>(u), y0 = static_cast<int>(v);
    x1 = std::min(x0 + 1, W - 1), y1 = std::min(y0 + 1, H - 1);
    fx = static_cast<float>(u - x0), fy = static_cast<float>(v - y0);
  }
  float operator()(const cv::Mat1f& f) const {
    const float a = f(y0, x0) + fx * (f(y0, x1) - f(y0, x0));
    const float b = f(y1, x0) + fx * (f(y1, x1) - f(y1, x0));
    return a + fy * (b - a);
  }
};

// Cubic B-spline weights at offset t in [0, 1) for the taps at -1, 0, 1, 2.  The B-spline
// approximates rather than interpolates: it smooths the working copy's staircase away while
// reproducing a linear field exactly, so a straight boundary stays where it was.
struct BSplineTaps {
  int col[4] = {}; // the taps, `knot` apart and clamped to [0, n)
  float w[4] = {};
  BSplineTaps() = default;
  BSplineTaps(double u, int n, int knot) {
    const double f = std::floor(u / knot);
    const auto t = static_cast<float>(u / knot - f);
    for (int k = 0; k < 4; ++k) col[k] = std::clamp((static_cast<int>(f) + k - 1) * knot, 0, n - 1);
    const float t2 = t * t, t3 = t2 * t;
    w[0] = (1 - t) * (1 - t) * (1 - t) / 6;
    w[1] = (3 * t3 - 6 * t2 + 4) / 6;
    w[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
    w[3] = t3 / 6;
  }
};

// The B-spline's sum over its 4 x 4 taps of tap(j, column) (j the row tap).
template <class Tap>
float bspline_sum(const BSplineTaps& tx, const BSplineTaps& ty, const Tap& tap) {
  float acc = 0;
  for (int j = 0; j < 4; ++j) {
    float r = 0;
    for (int k = 0; k < 4; ++k) r += tx.w[k] * tap(j, tx.col[k]);
    acc += ty.w[j] * r;
  }
  return acc;
}

// Union-find over pixel indices for the connectivity check.
int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
// The same without path compression: only reads, so threads may run it side by side.
int find_root_readonly(const std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i];
  return i;
}

constexpr int band_rows = 64; // rows per band of the connectivity check

// Every piece must be one connected piece of glass, with no glass on the far side of a came
// (issue 13, item 8: lit from behind, such a speck is a point of light in the lead).  The
// piece's body is the largest 4-connected part of its solid glass (coverage >= 0.5; for a
// sliver with none, of all its pixels); solid glass elsewhere becomes lead, and so does an
// anti-aliased edge pixel that does not touch the body (a ramp one pixel wide always has a
// solid 4-neighbour on its inner side).  The union-find runs in bands of rows, each joined
// within itself in parallel (every union stays inside its band), then the bands' borders
// are joined in one pass: the same components, in a third of the time of one serial pass at
// 12 MP.  The result does not depend on the thread count.
void fill_stray_glass(MapSource& map, int threads) {
  const int W = map.width(), H = map.height();
  const std::size_t N = map.planes.pixels();
  float* tile = map.planes.plane(ch_tile);
  float* cov = map.planes.plane(ch_a);
  const int n_tiles = static_cast<int>(*std::max_element(tile, tile + N)) + 1;
  std::vector<char> has_solid(static_cast<std::size_t>(n_tiles), 0);
  for (std::size_t i = 0; i < N; ++i)
    if (tile[i] != 0 && cov[i] >= 0.5f) has_solid[static_cast<int>(tile[i])] = 1;
  auto solid = [&](std::size_t i) {
    return tile[i] != 0 && (cov[i] >= 0.5f || !has_solid[static_cast<int>(tile[i])]);
  };
  std::vector<int> parent(N);
  auto join = [&](std::size_t i, std::size_t j) {
    const int a = find_root(parent, static_cast<int>(i)), b = find_root(parent, static_cast<int>(j));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (std::size_t i = static_cast<std::size_t>(y0) * W; i < static_cast<std::size_t>(y1) * W; ++i)
      parent[i] = static_cast<int>(i);
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        if (!solid(i)) continue;
        if (x + 1 < W && tile[i + 1] == tile[i] && solid(i + 1)) join(i, i + 1);
        if (y + 1 < y1 && tile[i + W] == tile[i] && solid(i + W)) join(i, i + W);
      }
  }, band_rows);
  for (int y = band_rows - 1; y + 1 < H; y += band_rows)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      if (solid(i) && tile[i + W] == tile[i] && solid(i + W)) join(i, i + W);
    }
  std::vector<int> root(N);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (std::size_t i = static_cast<std::size_t>(y0) * W; i < static_cast<std::size_t>(y1) * W; ++i)
      root[i] = solid(i) ? find_root_readonly(parent, static_cast<int>(i)) : -1;
  }, band_rows);
  std::vector<int>& size = parent; // no longer needed as parents
  std::fill(size.begin(), size.end(), 0);
  for (std::size_t i = 0; i < N; ++i)
    if (root[i] >= 0) ++size[root[i]];
  std::vector<int> best_root(n_tiles, -1);
  for (std::size_t i = 0; i < N; ++i) {
    if (root[i] != static_cast<int>(i)) continue; // each component once, at its root
    int& b = best_root[static_cast<int>(tile[i])];
    if (b < 0 || size[i] > size[b]) b = static_cast<int>(i);
  }
  // Decided from `root` alone (not from pixels cleared in this pass), so rows may go in any
  // order.
  auto in_body = [&](std::size_t i, float t) { return root[i] >= 0 && tile[i] == t && root[i] == best_root[static_cast<int>(t)]; };
  std::vector<char> clear(N, 0);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        const float t = tile[i];
        if (t == 0) continue;
        if (root[i] >= 0) {
          clear[i] = root[i] != best_root[static_cast<int>(t)];
          continue;
        }
        const bool touches = (x > 0 && in_body(i - 1, t)) || (x + 1 < W && in_body(i + 1, t)) ||
                             (y > 0 && in_body(i - W, t)) || (y + 1 < H && in_body(i + W, t));
        clear[i] = !touches;
      }
  }, band_rows);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (std::size_t i = static_cast<std::size_t>(y0) * W; i < static_cast<std::size_t>(y1) * W; ++i) {
      if (!clear[i]) continue;
      tile[i] = 0;
      cov[i] = 0;
      for (int c : {ch_r, ch_g, ch_b, ch_paint}) map.planes.plane(c)[i] = 0;
      map.planes.plane(ch_thickness)[i] = static_cast<float>(map.ref_thickness_mm.value_or(3.0));
      map.planes.plane(ch_nx)[i] = map.planes.plane(ch_ny)[i] = 0;
      map.planes.plane(ch_nz)[i] = 1;
    }
  }, band_rows);
}

} // namespace

MapSource draw_map(const WindowPlan& plan, double variation, int threads) {
  const int W = plan.width, H = plan.height;
  const int w = plan.labels.cols, h = plan.labels.rows;
  const double s = plan.scale, half = plan.lead_width / 2.0;
  // Every sample of every plane is written below, in parallel.
  MapSource map;
  map.planes = Planes(W, H, map_channel_count, Planes::Unwritten{});
  const auto lead_thickness = static_cast<float>(plan.ref_thickness_mm);
  map.has_thickness = map.has_normals = map.has_tiles = true;
  map.has_paint = plan.paint.on;
  map.ref_thickness_mm = plan.ref_thickness_mm;
  const float ream_depth = static_cast<float>(0.06 * variation * plan.ref_thickness_mm);

  // Above 1.5 full pixels per working pixel, the lead's edge is drawn from a cubic B-spline
  // of the signed distance with knots two working pixels apart (16 taps, a smoothing of
  // sigma about 1.2 working pixels) instead of its bilinear interpolation: bilinear, the
  // working copy's pixel staircase showed as beads and waves along every came at 12 MP.
  const bool smooth_edges = s > 1.5;
  constexpr int knot = 2;
  std::vector<BSplineTaps> xtaps(smooth_edges ? W : 0);
  std::vector<BSplineTaps> xtaps1(smooth_edges && plan.paint.on ? W : 0);
  for (int x = 0; x < static_cast<int>(xtaps.size()); ++x) xtaps[x] = BSplineTaps((x + 0.5) / s - 0.5, w, knot);
  for (int x = 0; x < static_cast<int>(xtaps1.size()); ++x) xtaps1[x] = BSplineTaps((x + 0.5) / s - 0.5, w, 1);
  // The bilinear taps of each column, once (the same arithmetic as Bilinear).
  struct Column {
    int x0, x1, nx;
    float fx;
  };
  std::vector<Column> cols(W);
  for (int x = 0; x < W; ++x) {
    const Bilinear b((x + 0.5) / s - 0.5, 0.0, w, h);
    cols[x] = {b.x0, b.x1, std::min(w - 1, static_cast<int>((x + 0.5) / s)), b.fx};
  }
  float* const out_a = map.planes.plane(ch_a);
  float* const out_r = map.planes.plane(ch_r);
  float* const out_g = map.planes.plane(ch_g);
  float* const out_b = map.planes.plane(ch_b);
  float* const out_tile = map.planes.plane(ch_tile);
  float* const out_paint = map.planes.plane(ch_paint);
  float* const out_thick = map.planes.plane(ch_thickness);
  float* const out_nx = map.planes.plane(ch_nx);
  float* const out_ny = map.planes.plane(ch_ny);
  float* const out_nz = map.planes.plane(ch_nz);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * W;
      const double v = (y + 0.5) / s - 0.5;
      const BSplineTaps ytaps = smooth_edges ? BSplineTaps(v, h, knot) : BSplineTaps();
      const BSplineTaps ytaps1 = smooth_edges ? BSplineTaps(v, h, 1) : BSplineTaps();
      const int* yrows[4];
      const float* ydist[4];
      for (int j = 0; j < 4; ++j) yrows[j] = plan.labels[ytaps.col[j]], ydist[j] = plan.boundary[ytaps.col[j]];
      const int ny = std::min(h - 1, static_cast<int>((y + 0.5) / s));
      const double fy = std::min(y + 0.5, H - y - 0.5);
      const Bilinear by(0.0, v, w, h);
      const int* label_row = plan.labels[ny];
      const int* l0 = plan.labels[by.y0];
      const int* l1 = plan.labels[by.y1];
      const float* d0 = plan.boundary[by.y0];
      const float* d1 = plan.boundary[by.y1];
      // A working-size field's bilinear sample at this row and column c.
      auto at = [&](const cv::Mat1f& f, const Column& c) {
        const float* r0 = f[by.y0];
        const float* r1 = f[by.y1];
        const float a = r0[c.x0] + c.fx * (r0[c.x1] - r0[c.x0]);
        const float b = r1[c.x0] + c.fx * (r1[c.x1] - r1[c.x0]);
        return a + by.fy * (b - a);
      };
      for (int x = 0; x < W; ++x) {
        const std::size_t i = row + x;
        const Column& c = cols[x];
        const int label = label_row[c.nx];
        // Signed distance to the boundary of this pixel's piece: positive inside, negative
        // across, so the zero crossing is the midline between pieces at any scale.
        auto sd = [label](const int* l, const float* d, int xx) { return l[xx] == label ? d[xx] : -d[xx]; };
        const float s00 = sd(l0, d0, c.x0), s01 = sd(l0, d0, c.x1), s10 = sd(l1, d1, c.x0), s11 = sd(l1, d1, c.x1);
        const float a0 = s00 + c.fx * (s01 - s00);
        const float a1 = s10 + c.fx * (s11 - s10);
        const double inside = (a0 + by.fy * (a1 - a0)) * s;
        // The came's edge, smoothed where it is near.  Farther in, both say glass: the
        // B-spline stays within 1.5 working pixels of the bilinear value (a map of 12 MP drawn
        // with a margin of five knots and with this one is the same map; half a working pixel
        // changed 809 pixels).
        double edge = inside;
        if (smooth_edges && inside < half + 1.0 + 1.5 * s)
          edge = bspline_sum(xtaps[x], ytaps, [&](int j, int cc) { return sd(yrows[j], ydist[j], cc); }) * s;
        const double frame = std::min(fy, std::min(x + 0.5, W - x - 0.5));
        // Coverage: a one-pixel ramp at the came's edge (the fraction of the pixel that is
        // glass), for a came of width w centred on each boundary and round the frame.
        const double cov = std::clamp(std::min(edge - half, frame - plan.lead_width) + 0.5, 0.0, 1.0);
        if (cov <= 0.0) { // lead: opaque, tile 0, unpainted, flat, the reference thickness
          out_a[i] = out_r[i] = out_g[i] = out_b[i] = out_tile[i] = out_paint[i] = 0;
          out_thick[i] = lead_thickness;
          out_nx[i] = out_ny[i] = 0;
          out_nz[i] = 1;
          continue;
        }
        const PieceGlass& g = plan.pieces[label];
        out_a[i] = static_cast<float>(cov);
        out_r[i] = g.rgb[0];
        out_g[i] = g.rgb[1];
        out_b[i] = g.rgb[2];
        out_tile[i] = static_cast<float>(label);
        if (plan.paint.on) {
          // The trace lines' edges are smoothed too, near a line (a B-spline with knots one
          // working pixel apart: wider would thin the lines).
          float line_d = at(plan.paint.line_distance, c);
          if (smooth_edges && line_d * s < plan.paint.line_width + 2.0 * s)
            line_d = bspline_sum(xtaps1[x], ytaps1,
                                 [&](int j, int cc) { return plan.paint.line_distance(ytaps1.col[j], cc); });
          auto sample = [&](const cv::Mat1f& f) { return &f == &plan.paint.line_distance ? line_d : at(f, c); };
          out_paint[i] = paint_at(plan.paint, inside, plan.lead_width, s, sample);
        } else {
          out_paint[i] = 0;
        }
        out_thick[i] = std::max(0.2f, g.thickness_mm + ream_depth * at(plan.ream, c));
        // Image y runs down, window y up: a slope down the image tilts the normal up.
        const float sx = g.tilt_x + at(plan.ream_dx, c), sy = g.tilt_y - at(plan.ream_dy, c);
        const float len = std::sqrt(sx * sx + sy * sy + 1.0f);
        out_nx[i] = -sx / len;
        out_ny[i] = -sy / len;
        out_nz[i] = 1.0f / len;
      }
    }
  });
  fill_stray_glass(map, threads);
  return map;
}

} // namespace vitrail::seg
