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
  // No fill after it: the plan's pieces are each one body of glass (glass_bodies.hpp).
  draw_tiling(plan.geometry, tiles_, coverage_, threads);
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
          if (d.smooth_edges && line_d * d.s < max_line_weight * plan.paint.line_width + 2.0 * d.s)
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
