#include "cartoon/cuttability.hpp"

#include "segment/bay.hpp"
#include "segment/clipper_paths.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vitrail::cartoon {
namespace {

constexpr double um = 1000.0; // Clipper works in integers: micrometres

double area_of(const ClipperLib::Paths& paths) { return seg::clipper_area(paths, um); } // mm²

// The piece moved in (delta < 0) or out by |delta| mm, as a disc rolled along it moves: round
// where it turns away from the disc.  The arcs are chords within 0.005 mm.
ClipperLib::Paths offset(const ClipperLib::Paths& piece, double delta) {
  ClipperLib::ClipperOffset off(2.0, 0.005 * um);
  off.AddPaths(piece, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  off.Execute(out, delta * um);
  return out;
}

// The parts of `paths` (outer outlines at any depth, each with its holes).
std::vector<ClipperLib::Paths> parts_of(const ClipperLib::Paths& paths) {
  ClipperLib::Clipper c;
  c.AddPaths(paths, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  std::vector<ClipperLib::Paths> out;
  for (const ClipperLib::PolyNode* n = tree.GetFirst(); n; n = n->GetNext()) {
    if (n->IsHole()) continue;
    ClipperLib::Paths part{n->Contour};
    for (const ClipperLib::PolyNode* h : n->Childs) part.push_back(h->Contour);
    out.push_back(std::move(part));
  }
  return out;
}

// The centre of a part's area (mm).
seg::Pt centroid(const ClipperLib::Paths& part) {
  double a = 0, cx = 0, cy = 0;
  for (const auto& p : part)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto& u = p[i];
      const auto& v = p[(i + 1) % p.size()];
      const seg::Pt p0 = seg::from_clipper(u, um), p1 = seg::from_clipper(v, um);
      const double k = p0.x * p1.y - p1.x * p0.y;
      a += k, cx += (p0.x + p1.x) * k, cy += (p0.y + p1.y) * k;
    }
  if (a == 0) return part.empty() || part[0].empty() ? seg::Pt{} : seg::from_clipper(part[0][0], um);
  return {cx / (3 * a), cy / (3 * a)};
}

// The inside curves of the outer cut line: the convex hull's defects, deeper than half their
// mouth and than 5 mm (a shallower bay is grozed away), each measured from where it opens
// (segment/bay.hpp).
std::vector<InsideCurve> inside_curves(const std::vector<seg::Pt>& outer) {
  std::vector<InsideCurve> out;
  if (outer.size() < 4) return out;
  std::vector<cv::Point> pts;
  pts.reserve(outer.size());
  for (const seg::Pt& p : outer) pts.emplace_back(static_cast<int>(std::lround(p.x * 100)), static_cast<int>(std::lround(p.y * 100)));
  std::vector<int> hull;
  cv::convexHull(pts, hull, false, false);
  if (hull.size() < 3) return out;
  std::vector<cv::Vec4i> defects;
  try {
    cv::convexityDefects(pts, hull, defects);
  } catch (const cv::Exception&) {
    return out; // a cut line that touches itself: its bays are not measured
  }
  for (const cv::Vec4i& d : defects) {
    if (d[3] / 256.0 / 100.0 < 5.0) continue;
    const seg::Bay bay = seg::bay_of(pts, d, 50.0); // on the chord within half a millimetre
    const double depth = bay.depth / 100.0, mouth = bay.mouth / 100.0;
    if (depth >= 5.0 && depth > 0.5 * mouth) out.push_back({depth, mouth});
  }
  return out;
}

std::string mm_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

} // namespace

Cuttability measure_cuttability(const std::vector<std::vector<seg::Pt>>& cut, double min_width_mm) {
  Cuttability c;
  if (cut.empty()) return c;
  // Vertices a hundredth of a millimetre off the line through their neighbours go first: a
  // dense outline moved in by nearly its inner radius crosses itself at every vertex, which
  // Clipper sorts out in quadratic time (a disc of 720 vertices took seconds).
  ClipperLib::Paths piece = seg::to_clipper(cut, um);
  ClipperLib::CleanPolygons(piece, 0.01 * um);
  const double area = area_of(piece);
  if (cut.front().empty() || area <= 0) {
    c.narrow = true;
    return c;
  }
  // On the exact outline (Clipper's offsets, not a raster): the opening by a disc of width w is
  // the piece moved in by w/2 and out again.  0: the disc reaches all of the piece but its
  // corners; 1: it does not (narrow); 2: the piece moved in falls in two or more parts that
  // each hold 2% of the piece once grown back (a neck between them).  The parts moved in of
  // the last width that passed are kept: the piece's number goes inside them.
  std::vector<ClipperLib::Paths> passed;
  auto test = [&](double w) {
    const double r = w / 2;
    std::vector<ClipperLib::Paths> cores = parts_of(offset(piece, -r));
    if (cores.empty()) return 1;
    double kept = 0;
    int parts = 0;
    for (const ClipperLib::Paths& core : cores) {
      const double a = area_of(offset(core, r));
      parts += a >= 0.02 * area;
      kept += a;
    }
    if (parts >= 2) return 2;
    // A corner of angle a loses (cot(a/2) - (pi - a)/2) r^2 to the disc: under 0.6 w^2 down
    // to 30 degrees.  Allow that and 3% of the piece.
    if (area - kept > 0.03 * area + w * w) return 1;
    passed = std::move(cores);
    return 0;
  };
  // Bisection for the widest disc that passes, no wider than the piece's box: first at
  // --min-width-mm, where a warning turns on it; then to 0.05 mm, or 2% above 2.5 mm.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& path : cut)
    for (const seg::Pt& p : path) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  double lo = 0, hi = std::min(x1 - x0, y1 - y0) + 0.05;
  const int at_min = min_width_mm < hi ? test(min_width_mm) : 1;
  (at_min == 0 ? lo : hi) = std::min(min_width_mm, hi);
  while (hi - lo > std::max(0.05, 0.02 * lo)) {
    const double mid = (lo + hi) / 2;
    (test(mid) == 0 ? lo : hi) = mid;
  }
  c.min_width_mm = lo;
  if (lo < min_width_mm) {
    c.neck = at_min == 2;
    c.narrow = !c.neck;
  }
  // The number: at the centre of the largest part the widest passing disc's centre sweeps, or
  // of the piece when none passed (inside it, or on its first point for a piece it falls outside).
  const ClipperLib::Paths* label_part = nullptr;
  double largest = -1;
  for (const ClipperLib::Paths& part : passed)
    if (const double a = area_of(part); a > largest) largest = a, label_part = &part;
  const ClipperLib::Paths& where = label_part ? *label_part : piece;
  c.label = centroid(where);
  if (!where.empty() && !where[0].empty() && ClipperLib::PointInPolygon(seg::to_clipper(c.label, um), where[0]) == 0)
    c.label = seg::from_clipper(where[0][0], um);
  // The outer cut line: the path of largest area.
  const std::vector<seg::Pt>* outer = &cut.front();
  for (const auto& path : cut)
    if (std::abs(seg::polygon_area(path)) > std::abs(seg::polygon_area(*outer))) outer = &path;
  c.inside_curves = inside_curves(*outer);
  return c;
}

std::vector<Warning> cut_warnings(int id, const std::vector<std::vector<seg::Pt>>& cut, std::size_t holes,
                                  const Cuttability& c, double heart_mm, double min_width_mm) {
  std::vector<Warning> out;
  const std::string piece = "piece " + std::to_string(id);
  if (cut.empty()) {
    out.push_back({id, "narrow", piece + " vanishes when its cut line is moved in by half the heart (" +
                                     mm_text(heart_mm / 2) + " mm): it is a sliver"});
  } else if (c.narrow) {
    out.push_back({id, "narrow", piece + " is " + mm_text(c.min_width_mm) + " mm wide at its narrowest, under --min-width-mm " +
                                     mm_text(min_width_mm) + ": a strip that narrow snaps when it is grozed"});
  } else if (c.neck) {
    out.push_back({id, "neck", piece + " has a neck " + mm_text(c.min_width_mm) + " mm wide between wider parts, under "
                               "--min-width-mm " + mm_text(min_width_mm) + ": it breaks there; cut it as two pieces"});
  }
  for (const InsideCurve& ic : c.inside_curves)
    out.push_back({id, "inside-curve", piece + " has an inside curve " + mm_text(ic.depth_mm) + " mm deep across a mouth of " +
                                           mm_text(ic.mouth_mm) + " mm: deeper than a hand cutter can follow"});
  if (holes > 0)
    out.push_back({id, "hole", piece + " surrounds " + std::to_string(holes) +
                                   " other piece(s): glass is not cut round a hole; cut it in two across it"});
  return out;
}

} // namespace vitrail::cartoon
