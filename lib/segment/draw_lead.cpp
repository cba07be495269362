// The pieces and the lead at full size, drawn from the planar tiling's curves (issue 12): each
// pixel belongs to the piece whose outline holds its centre, and its coverage is a one-pixel
// ramp on its exact distance to the nearest came's edge, each came centred on its curve at
// the curve's own face width.  So the lead is as smooth as the curves at any size, and the
// map's lead is the cartoon's.
#include "segment/planar_tiling.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vitrail::seg {
namespace {

constexpr int tiling_band_rows = 64;

struct LeadSegment {
  Pt a, b; // a before b in (y, x): both pieces it bounds find the same crossings
  double half = 0; // half its came's face width (lead segments only)
  double reach() const { return half + 1.0; } // past it, coverage is 1 anyway
  double ylo() const { return std::min(a.y, b.y); }
  double yhi() const { return std::max(a.y, b.y); }
};

LeadSegment canonical_segment(const Pt& p, const Pt& q) {
  return p.y < q.y || (p.y == q.y && p.x < q.x) ? LeadSegment{p, q} : LeadSegment{q, p};
}

// Distance from (px, py) to the segment.
double distance_to_segment(const LeadSegment& s, double px, double py) {
  const double vx = s.b.x - s.a.x, vy = s.b.y - s.a.y;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((px - s.a.x) * vx + (py - s.a.y) * vy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (s.a.x + t * vx), py - (s.a.y + t * vy));
}

// The rows whose centre y + 0.5 lies in [lo, hi): crossings are half-open, so that a row
// through a vertex counts it once.
int first_centre_at(double lo) { return static_cast<int>(std::ceil(lo - 0.5)); }

} // namespace

void draw_tiling(const PlanarTiling& t, std::vector<std::int32_t>& tile, std::vector<float>& cov, int threads) {
  const int W = t.width, H = t.height;
  const std::size_t N = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  tile.assign(N, 0);
  cov.assign(N, std::numeric_limits<float>::max()); // the distance to the nearest came's edge, first
  const int bands = (H + tiling_band_rows - 1) / tiling_band_rows;

  // Each piece's outline segments, and the pieces and curve segments each band of rows meets.
  std::vector<std::vector<LeadSegment>> piece_segments(static_cast<std::size_t>(t.pieces) + 1);
  std::vector<std::vector<int>> band_pieces(static_cast<std::size_t>(bands));
  for (int p = 1; p <= t.pieces; ++p) {
    auto& segs = piece_segments[static_cast<std::size_t>(p)];
    double lo = 1e300, hi = -1e300;
    for (const auto& outline : t.outlines[static_cast<std::size_t>(p)]) {
      const std::vector<Pt> poly = t.polygon(outline);
      for (std::size_t i = 0; i < poly.size(); ++i) {
        segs.push_back(canonical_segment(poly[i], poly[(i + 1) % poly.size()]));
        lo = std::min(lo, poly[i].y), hi = std::max(hi, poly[i].y);
      }
    }
    if (segs.empty()) continue;
    const int b0 = std::clamp(first_centre_at(lo) / tiling_band_rows, 0, bands - 1);
    const int b1 = std::clamp(first_centre_at(hi) / tiling_band_rows, 0, bands - 1);
    for (int b = b0; b <= b1; ++b) band_pieces[static_cast<std::size_t>(b)].push_back(p);
  }
  std::vector<LeadSegment> lead;
  std::vector<std::vector<int>> band_lead(static_cast<std::size_t>(bands));
  for (const Curve& c : t.curves)
    for (std::size_t i = 1; i < c.pts.size(); ++i) {
      LeadSegment s = canonical_segment(c.pts[i - 1], c.pts[i]);
      s.half = c.width / 2;
      const double reach = s.reach();
      const int b0 = std::clamp(first_centre_at(s.ylo() - reach) / tiling_band_rows, 0, bands - 1);
      const int b1 = std::clamp(first_centre_at(s.yhi() + reach) / tiling_band_rows, 0, bands - 1);
      for (int b = b0; b <= b1; ++b) band_lead[static_cast<std::size_t>(b)].push_back(static_cast<int>(lead.size()));
      lead.push_back(s);
    }

  auto draw_band = [&](int band) {
    const int y0 = band * tiling_band_rows, y1 = std::min(H, y0 + tiling_band_rows);
    // The pieces, in order (a pixel claimed twice where faired curves cross goes to the later
    // piece, whatever the thread count): even-odd scanlines through the pixel centres.
    std::vector<std::vector<double>> xs(static_cast<std::size_t>(y1 - y0));
    for (const int p : band_pieces[static_cast<std::size_t>(band)]) {
      for (auto& r : xs) r.clear();
      for (const LeadSegment& s : piece_segments[static_cast<std::size_t>(p)]) {
        if (s.a.y == s.b.y) continue;
        const int r0 = std::max(y0, first_centre_at(s.a.y)), r1 = std::min(y1, first_centre_at(s.b.y));
        for (int y = r0; y < r1; ++y) {
          const double yc = y + 0.5;
          xs[static_cast<std::size_t>(y - y0)].push_back(s.a.x + (yc - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y));
        }
      }
      for (int y = y0; y < y1; ++y) {
        auto& r = xs[static_cast<std::size_t>(y - y0)];
        std::sort(r.begin(), r.end());
        for (std::size_t k = 0; k + 1 < r.size(); k += 2) {
          const int xa = std::max(0, first_centre_at(r[k])), xb = std::min(W, first_centre_at(r[k + 1]));
          std::int32_t* row = tile.data() + static_cast<std::size_t>(y) * W;
          for (int x = xa; x < xb; ++x) row[x] = p;
        }
      }
    }
    // The distance to the nearest came's edge (negative inside a came), near the lead.
    for (const int k : band_lead[static_cast<std::size_t>(band)]) {
      const LeadSegment& s = lead[static_cast<std::size_t>(k)];
      const double reach = s.reach();
      const int r0 = std::max(y0, first_centre_at(s.ylo() - reach)), r1 = std::min(y1, first_centre_at(s.yhi() + reach));
      const int c0 = std::max(0, first_centre_at(std::min(s.a.x, s.b.x) - reach));
      const int c1 = std::min(W, first_centre_at(std::max(s.a.x, s.b.x) + reach));
      for (int y = r0; y < r1; ++y) {
        float* row = cov.data() + static_cast<std::size_t>(y) * W;
        for (int x = c0; x < c1; ++x)
          row[x] = std::min(row[x], static_cast<float>(distance_to_segment(s, x + 0.5, y + 0.5) - s.half));
      }
    }
    for (int y = y0; y < y1; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * W;
      for (int x = 0; x < W; ++x) {
        const double c = tile[row + x] == 0 ? 0.0 : std::clamp(static_cast<double>(cov[row + x]) + 0.5, 0.0, 1.0);
        cov[row + x] = static_cast<float>(c);
        if (c <= 0.0) tile[row + x] = 0;
      }
    }
  };
  // One thread is handed all the rows at once; the bands are the same.
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int b = y0 / tiling_band_rows; b * tiling_band_rows < y1; ++b) draw_band(b);
  }, tiling_band_rows);
}

NearestCurve::NearestCurve(const PlanarTiling& t, double reach) : cell_(std::max(8.0, reach)), reach_(reach) {
  cols_ = static_cast<int>(std::ceil(t.width / cell_)) + 1, rows_ = static_cast<int>(std::ceil(t.height / cell_)) + 1;
  for (const Curve& c : t.curves)
    for (std::size_t i = 1; i < c.pts.size(); ++i) segs_.push_back({c.pts[i - 1], c.pts[i], std::max(0.0, (c.width - t.lead_width) / 2)});
  // Each segment goes in every cell its box, grown by the reach (and by how much wider its came
  // is), meets (counted, then placed).
  auto cells = [&](const Seg& s, auto&& f) {
    const double grown = reach_ + s.wider;
    const int c0 = std::clamp(static_cast<int>((std::min(s.a.x, s.b.x) - grown) / cell_), 0, cols_ - 1);
    const int c1 = std::clamp(static_cast<int>((std::max(s.a.x, s.b.x) + grown) / cell_), 0, cols_ - 1);
    const int r0 = std::clamp(static_cast<int>((std::min(s.a.y, s.b.y) - grown) / cell_), 0, rows_ - 1);
    const int r1 = std::clamp(static_cast<int>((std::max(s.a.y, s.b.y) + grown) / cell_), 0, rows_ - 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) f(r * cols_ + c);
  };
  start_.assign(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  for (const Seg& s : segs_) cells(s, [&](int k) { ++start_[static_cast<std::size_t>(k) + 1]; });
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  items_.resize(static_cast<std::size_t>(start_.back()));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int i = 0; i < static_cast<int>(segs_.size()); ++i)
    cells(segs_[static_cast<std::size_t>(i)], [&](int k) { items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(k)]++)] = i; });
}

double NearestCurve::distance(double x, double y) const {
  const int c = std::clamp(static_cast<int>(x / cell_), 0, cols_ - 1), r = std::clamp(static_cast<int>(y / cell_), 0, rows_ - 1);
  const std::size_t k = static_cast<std::size_t>(r) * cols_ + c;
  double best = reach_;
  for (int i = start_[k]; i < start_[k + 1]; ++i) {
    const Seg& s = segs_[static_cast<std::size_t>(items_[static_cast<std::size_t>(i)])];
    best = std::min(best, distance_to_segment(LeadSegment{s.a, s.b}, x, y) - s.wider);
  }
  return best;
}

} // namespace vitrail::seg
