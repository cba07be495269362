// Points to Clipper's integer paths and back, at a scale of `units` integers to one unit of the
// points (full pixels in lib/segment, millimetres in lib/cartoon).  Clipper (Debian's
// libpolyclipping) clips and offsets exactly on integers.
#pragma once

#include "segment/planar_tiling.hpp"

#include <polyclipping/clipper.hpp>

#include <cmath>
#include <vector>

namespace vitrail::seg {

inline ClipperLib::IntPoint to_clipper(const Pt& p, double units) {
  return {static_cast<ClipperLib::cInt>(std::llround(p.x * units)), static_cast<ClipperLib::cInt>(std::llround(p.y * units))};
}

inline ClipperLib::Path to_clipper(const std::vector<Pt>& pts, double units) {
  ClipperLib::Path out;
  out.reserve(pts.size());
  for (const Pt& p : pts) out.push_back(to_clipper(p, units));
  return out;
}

inline ClipperLib::Paths to_clipper(const std::vector<std::vector<Pt>>& paths, double units) {
  ClipperLib::Paths out;
  out.reserve(paths.size());
  for (const auto& p : paths) out.push_back(to_clipper(p, units));
  return out;
}

// The area of closed paths in units of the points squared, holes (wound the other way) taken out.
inline double clipper_area(const ClipperLib::Paths& paths, double units) {
  double a = 0;
  for (const auto& p : paths) a += ClipperLib::Area(p);
  return std::abs(a) / (units * units);
}

inline Pt from_clipper(const ClipperLib::IntPoint& q, double units) {
  return {static_cast<double>(q.X) / units, static_cast<double>(q.Y) / units};
}

inline std::vector<Pt> from_clipper(const ClipperLib::Path& p, double units) {
  std::vector<Pt> out;
  out.reserve(p.size());
  for (const auto& q : p) out.push_back(from_clipper(q, units));
  return out;
}

} // namespace vitrail::seg
