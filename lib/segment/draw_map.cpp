#include "segment/window_plan.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace vitrail::seg {
// A named namespace, not an anonymous one: MapDrawing::Setup, declared in the header, holds
// these types (an anonymous namespace's types in such a class draw -Wsubobject-linkage in a
// unity build).
namespace draw_detail {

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

// Union-find over pixel indices for the connectivity check.  A parent always has a smaller
// index than its child (unions point the larger root at the smaller), which lets the roots
// be read off in one ascending pass.
int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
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
// are joined in one pass.  5 bytes a pixel besides the tiles and coverage; the result does
// not depend on the thread count.
void fill_stray_glass(std::vector<std::int32_t>& tile, std::vector<float>& cov, int W, int H, int threads) {
  const std::size_t N = tile.size();
  const int n_tiles = N ? *std::max_element(tile.begin(), tile.end()) + 1 : 1;
  std::vector<char> has_solid(static_cast<std::size_t>(n_tiles), 0);
  for (std::size_t i = 0; i < N; ++i)
    if (tile[i] != 0 && cov[i] >= 0.5f) has_solid[tile[i]] = 1;
  auto solid = [&](std::size_t i) { return tile[i] != 0 && (cov[i] >= 0.5f || !has_solid[tile[i]]); };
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
  // In one ascending pass every solid pixel's entry becomes -1 - k, k its part's number: a
  // parent is met before its children, so it already holds the part's number.  Other pixels
  // get INT_MAX.
  std::vector<int> part_size;
  for (std::size_t i = 0; i < N; ++i) {
    if (!solid(i)) {
      parent[i] = std::numeric_limits<int>::max();
      continue;
    }
    const int p = parent[i];
    if (p == static_cast<int>(i)) {
      parent[i] = -1 - static_cast<int>(part_size.size());
      part_size.push_back(0);
    } else {
      parent[i] = parent[p];
    }
    ++part_size[static_cast<std::size_t>(-1 - parent[i])];
  }
  const std::vector<int>& part = parent;
  std::vector<int> body(static_cast<std::size_t>(n_tiles), std::numeric_limits<int>::max()); // part number
  std::vector<int> body_size(static_cast<std::size_t>(n_tiles), 0);
  for (std::size_t i = 0; i < N; ++i) {
    if (part[i] >= 0) continue;
    const int k = -1 - part[i];
    if (part_size[k] > body_size[tile[i]] || (part_size[k] == body_size[tile[i]] && part[i] > body[tile[i]])) {
      body_size[tile[i]] = part_size[k];
      body[tile[i]] = part[i];
    }
  }
  auto in_body = [&](std::size_t i, std::int32_t t) { return part[i] < 0 && tile[i] == t && part[i] == body[t]; };
  std::vector<char> clear(N, 0);
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        const std::int32_t t = tile[i];
        if (t == 0) continue;
        if (part[i] < 0) {
          clear[i] = part[i] != body[t];
          continue;
        }
        const bool touches = (x > 0 && in_body(i - 1, t)) || (x + 1 < W && in_body(i + 1, t)) ||
                             (y > 0 && in_body(i - W, t)) || (y + 1 < H && in_body(i + W, t));
        clear[i] = !touches;
      }
  }, band_rows);
  for (std::size_t i = 0; i < N; ++i)
    if (clear[i]) tile[i] = 0, cov[i] = 0;
}

// The bilinear taps of one column (the same arithmetic as Bilinear).
struct Column {
  int x0, x1;
  float fx;
};

} // namespace draw_detail
using namespace draw_detail;

// What every row of the drawing shares, computed once: the taps of each column.
struct MapDrawing::Setup {
  const WindowPlan& plan;
  int W, H, w, h;
  double s, half;
  bool smooth_edges;
  std::vector<BSplineTaps> xtaps1;
  std::vector<Column> cols;
  float lead_thickness, ream_depth;
  NearestCurve lead; // the paint's trace lines fade out within two came widths of it

  Setup(const WindowPlan& p, double variation)
      : plan(p), W(p.width), H(p.height), w(p.labels.cols), h(p.labels.rows), s(p.scale), half(p.lead_width / 2.0),
        lead(p.geometry, 2.0 * p.lead_width + 1.0) {
    // Above 1.5 full pixels per working pixel, the paint's trace lines are drawn from a cubic
    // B-spline of their distance field instead of its bilinear interpolation, whose working
    // pixel staircase would show as beads along every line.  (The lead is drawn from the
    // planar tiling's curves: draw_lead.cpp.)
    smooth_edges = s > 1.5;
    xtaps1.resize(smooth_edges && plan.paint.on ? W : 0);
    for (int x = 0; x < static_cast<int>(xtaps1.size()); ++x) xtaps1[x] = BSplineTaps((x + 0.5) / s - 0.5, w, 1);
    cols.resize(W);
    for (int x = 0; x < W; ++x) {
      const Bilinear b((x + 0.5) / s - 0.5, 0.0, w, h);
      cols[x] = {b.x0, b.x1, b.fx};
    }
    lead_thickness = static_cast<float>(plan.ref_thickness_mm);
    ream_depth = static_cast<float>(0.06 * variation * plan.ref_thickness_mm);
  }
};

namespace {

// One row's share of the setup: its vertical taps and the working rows they read.
struct RowTaps {
  const MapDrawing::Setup& d;
  double v;
  BSplineTaps ytaps1;
  Bilinear by;

  RowTaps(const MapDrawing::Setup& setup, int y)
      : d(setup), v((y + 0.5) / setup.s - 0.5),
        ytaps1(setup.smooth_edges ? BSplineTaps(v, setup.h, 1) : BSplineTaps()),
        by(0.0, v, setup.w, setup.h) {}

  // A working-size field's bilinear sample at this row and column c.
  float at(const cv::Mat1f& f, const Column& c) const {
    const float* r0 = f[by.y0];
    const float* r1 = f[by.y1];
    const float a = r0[c.x0] + c.fx * (r0[c.x1] - r0[c.x0]);
    const float b = r1[c.x0] + c.fx * (r1[c.x1] - r1[c.x0]);
    return a + by.fy * (b - a);
  }
};

} // namespace

MapDrawing::MapDrawing(const WindowPlan& plan, double variation, int threads)
    : setup_(std::make_unique<Setup>(plan, variation)), width_(plan.width), height_(plan.height) {
  const Setup& d = *setup_;
  draw_tiling(plan.geometry, tiles_, coverage_, threads);
  fill_stray_glass(tiles_, coverage_, d.W, d.H, threads);
}

MapDrawing::~MapDrawing() = default;

void MapDrawing::draw_rows(int y0, int y1, const MapRows& out, int threads) const {
  const Setup& d = *setup_;
  const WindowPlan& plan = d.plan;
  parallel_rows(y1 - y0, threads, [&](int r0, int r1) {
    for (int y = y0 + r0; y < y0 + r1; ++y) {
      const RowTaps r(d, y);
      const std::size_t row = static_cast<std::size_t>(y) * d.W;
      float* const out_a = out.row(ch_a, y);
      float* const out_r = out.row(ch_r, y);
      float* const out_g = out.row(ch_g, y);
      float* const out_b = out.row(ch_b, y);
      float* const out_tile = out.row(ch_tile, y);
      float* const out_paint = out.row(ch_paint, y);
      float* const out_thick = out.row(ch_thickness, y);
      float* const out_nx = out.row(ch_nx, y);
      float* const out_ny = out.row(ch_ny, y);
      float* const out_nz = out.row(ch_nz, y);
      for (int x = 0; x < d.W; ++x) {
        const int label = tiles_[row + x];
        if (label == 0) { // lead: opaque, tile 0, unpainted, flat, the reference thickness
          out_a[x] = out_r[x] = out_g[x] = out_b[x] = out_tile[x] = out_paint[x] = 0;
          out_thick[x] = d.lead_thickness;
          out_nx[x] = out_ny[x] = 0;
          out_nz[x] = 1;
          continue;
        }
        const Column& c = d.cols[x];
        const PieceGlass& g = plan.pieces[label];
        out_a[x] = coverage_[row + x];
        out_r[x] = g.rgb[0];
        out_g[x] = g.rgb[1];
        out_b[x] = g.rgb[2];
        out_tile[x] = static_cast<float>(label);
        if (plan.paint.on) {
          // The trace lines' edges are smoothed too, near a line (a B-spline with knots one
          // working pixel apart: wider would thin the lines).
          float line_d = r.at(plan.paint.line_distance, c);
          if (d.smooth_edges && line_d * d.s < plan.paint.line_width + 2.0 * d.s)
            line_d = bspline_sum(d.xtaps1[x], r.ytaps1,
                                 [&](int j, int cc) { return plan.paint.line_distance(r.ytaps1.col[j], cc); });
          auto sample = [&](const cv::Mat1f& f) { return &f == &plan.paint.line_distance ? line_d : r.at(f, c); };
          out_paint[x] = paint_at(plan.paint, [&] { return d.lead.distance(x + 0.5, y + 0.5); }, plan.lead_width, d.s, sample);
        } else {
          out_paint[x] = 0;
        }
        out_thick[x] = std::max(0.2f, g.thickness_mm + d.ream_depth * r.at(plan.ream, c));
        // Image y runs down, window y up: a slope down the image tilts the normal up.
        const float sx = g.tilt_x + r.at(plan.ream_dx, c), sy = g.tilt_y - r.at(plan.ream_dy, c);
        const float len = std::sqrt(sx * sx + sy * sy + 1.0f);
        out_nx[x] = -sx / len;
        out_ny[x] = -sy / len;
        out_nz[x] = 1.0f / len;
      }
    }
  });
}

MapSource draw_map(const WindowPlan& plan, double variation, int threads) {
  const MapDrawing drawing(plan, variation, threads);
  // Every sample of every plane is written by draw_rows.
  MapSource map;
  map.planes = Planes(plan.width, plan.height, map_channel_count, Planes::Unwritten{});
  map.has_thickness = map.has_normals = map.has_tiles = true;
  map.has_paint = plan.paint.on;
  map.ref_thickness_mm = plan.ref_thickness_mm;
  MapRows rows;
  rows.width = plan.width;
  for (int c = 0; c < map_channel_count; ++c) rows.ch[c] = map.planes.plane(c);
  drawing.draw_rows(0, plan.height, rows, threads);
  return map;
}

} // namespace vitrail::seg
