#include "segment/glass_bodies.hpp"

#include "segment/clipper_paths.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace vitrail::seg {
namespace {

constexpr double units = 256.0; // Clipper's integers: 1/256 of a full pixel
// Arcs are drawn as chords within 0.02 pixels: the opening grows the eroded glass back a little
// further than it shrank, so that the chords' differences along a curved edge are no thread.
constexpr double slack = 0.05;

ClipperLib::IntPoint to_units(const Pt& p) { return to_clipper(p, units); }
ClipperLib::Path to_path(const std::vector<Pt>& pts) { return to_clipper(pts, units); }
std::vector<Pt> from_path(const ClipperLib::Path& p) { return from_clipper(p, units); }

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(const Pt& p) { x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y); }
};

// A came's face over the glass: the curve widened by `half` each side, round at its ends and
// joints (the union of the capsules round its segments that draw_tiling covers).
ClipperLib::Paths came_face(const Curve& c, double half) {
  ClipperLib::ClipperOffset off(2.0, 0.02 * units);
  const bool closed = c.from < 0 && c.pts.size() > 2;
  ClipperLib::Path path = to_path(c.pts);
  if (closed) path.pop_back(); // the last point repeats the first
  off.AddPath(path, ClipperLib::jtRound, closed ? ClipperLib::etClosedLine : ClipperLib::etOpenRound);
  ClipperLib::Paths out;
  off.Execute(out, half * units);
  return out;
}

struct Body {
  ClipperLib::Path outer;
  double area = 0; // units squared, holes taken out
};

// The bodies of `glass` (outer contours at any depth of the tree, each less its holes).
std::vector<Body> bodies_of(const ClipperLib::PolyTree& tree) {
  std::vector<Body> out;
  for (const ClipperLib::PolyNode* n = tree.GetFirst(); n; n = n->GetNext()) {
    if (n->IsHole()) continue;
    Body b;
    b.outer = n->Contour;
    b.area = std::abs(ClipperLib::Area(n->Contour));
    for (const ClipperLib::PolyNode* h : n->Childs) b.area -= std::abs(ClipperLib::Area(h->Contour));
    out.push_back(std::move(b));
  }
  return out;
}

// The largest distance between two of a contour's points (units).
double length_of(const ClipperLib::Path& c) {
  double best = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      best = std::max(best, std::hypot(static_cast<double>(c[i].X - c[j].X), static_cast<double>(c[i].Y - c[j].Y)));
  return best;
}

} // namespace

int GlassBodies::pinched_pieces() const {
  return static_cast<int>(std::count_if(bodies.begin(), bodies.end(), [](int n) { return n > 1; }));
}

int GlassBodies::threaded_pieces() const {
  return static_cast<int>(std::count_if(threads.begin(), threads.end(), [](int n) { return n > 0; }));
}

GlassBodies glass_bodies(const PlanarTiling& t, double thread, double min_area, double min_thread_length) {
  GlassBodies out;
  out.bodies.assign(static_cast<std::size_t>(t.pieces) + 1, 0);
  out.threads = out.bodies;
  // The glass of the whole window at once, in the two looks: the image's rectangle less every
  // came's face.  The faces cover every centreline, so each body lies inside one piece.
  const ClipperLib::Path window = {{0, 0}, to_units({static_cast<double>(t.width), 0}),
                                   to_units({static_cast<double>(t.width), static_cast<double>(t.height)}),
                                   to_units({0, static_cast<double>(t.height)})};
  ClipperLib::PolyTree glass[2];
  for (int l = 0; l < 2; ++l) {
    ClipperLib::Clipper clip;
    clip.AddPath(window, ClipperLib::ptSubject, true);
    for (const Curve& c : t.curves) clip.AddPaths(came_face(c, c.width / 2 + (l ? thread : 0.0)), ClipperLib::ptClip, true);
    clip.Execute(ClipperLib::ctDifference, glass[l], ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  }
  // The threads: the glass as drawn less its opening by a disc of radius `thread` (the wider
  // look grown back by the thread), where the glass is thinner than a pixel.
  ClipperLib::PolyTree thin;
  {
    ClipperLib::Paths drawn, core, opened;
    ClipperLib::ClosedPathsFromPolyTree(glass[0], drawn);
    ClipperLib::ClosedPathsFromPolyTree(glass[1], core);
    ClipperLib::ClipperOffset grow(2.0, 0.02 * units);
    grow.AddPaths(core, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
    grow.Execute(opened, (thread + slack) * units);
    ClipperLib::Clipper rest;
    rest.AddPaths(drawn, ClipperLib::ptSubject, true);
    rest.AddPaths(opened, ClipperLib::ptClip, true);
    rest.Execute(ClipperLib::ctDifference, thin, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  }

  // Each body's piece: the one whose outlines hold its first point (a point on a came's edge,
  // half a came from the centreline: inside one piece, on no outline).
  std::vector<std::vector<ClipperLib::Path>> outlines(static_cast<std::size_t>(t.pieces) + 1);
  std::vector<Box> piece_box(outlines.size());
  for (int p = 1; p <= t.pieces; ++p)
    for (const auto& outline : t.outlines[static_cast<std::size_t>(p)]) {
      const std::vector<Pt> poly = t.polygon(outline);
      for (const Pt& q : poly) piece_box[static_cast<std::size_t>(p)].add(q);
      outlines[static_cast<std::size_t>(p)].push_back(to_path(poly));
    }
  auto piece_of = [&](const ClipperLib::IntPoint& q) {
    const Pt at = from_clipper(q, units);
    for (int p = 1; p <= t.pieces; ++p) {
      const Box& b = piece_box[static_cast<std::size_t>(p)];
      if (at.x < b.x0 || at.x > b.x1 || at.y < b.y0 || at.y > b.y1) continue;
      int inside = 0; // even-odd over the outer outline and the holes
      for (const auto& path : outlines[static_cast<std::size_t>(p)]) inside ^= ClipperLib::PointInPolygon(q, path) != 0;
      if (inside) return p;
    }
    return 0;
  };
  const double min_units = min_area * units * units;
  std::vector<std::vector<Body>> found[2];
  for (int l = 0; l < 2; ++l) {
    found[l].resize(outlines.size());
    for (Body& b : bodies_of(glass[l]))
      if (b.area >= min_units && !b.outer.empty())
        if (const int p = piece_of(b.outer.front())) found[l][static_cast<std::size_t>(p)].push_back(std::move(b));
  }
  for (int p = 1; p <= t.pieces; ++p) {
    out.bodies[static_cast<std::size_t>(p)] =
        static_cast<int>(std::max(found[0][static_cast<std::size_t>(p)].size(), found[1][static_cast<std::size_t>(p)].size()));
    for (auto& look : found) {
      std::vector<Body>& bodies = look[static_cast<std::size_t>(p)];
      std::stable_sort(bodies.begin(), bodies.end(), [](const Body& a, const Body& b) { return a.area > b.area; });
      for (std::size_t k = 1; k < bodies.size(); ++k)
        out.stray.push_back({p, from_path(bodies[k].outer), bodies[k].area / (units * units), false});
    }
  }
  for (Body& b : bodies_of(thin))
    if (b.area >= min_units && length_of(b.outer) >= min_thread_length * units)
      if (const int p = piece_of(b.outer.front())) {
        out.stray.push_back({p, from_path(b.outer), b.area / (units * units), true});
        ++out.threads[static_cast<std::size_t>(p)];
      }
  // By piece, as the mending takes them.
  std::stable_sort(out.stray.begin(), out.stray.end(), [](const StrayBody& a, const StrayBody& b) { return a.piece < b.piece; });
  return out;
}

int mend_stray_glass(cv::Mat1i& labels, const GlassBodies& b, double scale, double reach, double min_area) {
  if (b.stray.empty()) return 0;
  const int W = labels.cols, H = labels.rows;
  // Per pinched piece, its pixels beyond the pinch: within reach of one of its stray bodies.
  std::map<int, cv::Mat1b> beyond;
  for (const StrayBody& s : b.stray) {
    ClipperLib::ClipperOffset off(2.0, 0.05 * units);
    off.AddPath(to_path(s.outline), ClipperLib::jtRound, ClipperLib::etClosedPolygon);
    ClipperLib::Paths grown;
    off.Execute(grown, reach * units);
    constexpr int shift = 8;
    std::vector<std::vector<cv::Point>> polys;
    for (const auto& path : grown) {
      std::vector<cv::Point> q;
      q.reserve(path.size());
      // Working pixel (x, y) has its centre at full-size ((x + 0.5) s, (y + 0.5) s); fillPoly puts
      // pixel centres at integers.
      for (const auto& pt : path)
        q.emplace_back(static_cast<int>(std::lround((static_cast<double>(pt.X) / units / scale - 0.5) * (1 << shift))),
                       static_cast<int>(std::lround((static_cast<double>(pt.Y) / units / scale - 0.5) * (1 << shift))));
      polys.push_back(std::move(q));
    }
    cv::Mat1b& mask = beyond[s.piece];
    if (mask.empty()) mask = cv::Mat1b(H, W, static_cast<unsigned char>(0));
    cv::fillPoly(mask, polys, 255, cv::LINE_8, shift);
  }
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  int next = static_cast<int>(max_label) + 1, changed = 0;
  for (auto& [piece, mask] : beyond) {
    std::vector<int> part;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (mask(y, x) && labels(y, x) == piece) part.push_back(y * W + x);
    if (part.empty()) continue;
    ++changed;
    if (static_cast<double>(part.size()) >= min_area) { // large enough to be cut as a piece
      for (const int i : part) labels(i / W, i % W) = next;
      ++next;
      continue;
    }
    // To the neighbours it touches: a breadth-first flood from its edge, each pixel taking the
    // label of the pixel that reached it (in raster order, so the result is deterministic).
    std::vector<int> given(part.size(), 0);
    std::map<int, std::size_t> index_of;
    for (std::size_t k = 0; k < part.size(); ++k) index_of[part[k]] = k;
    std::deque<std::size_t> queue;
    const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
    for (std::size_t k = 0; k < part.size(); ++k) {
      const int x = part[k] % W, y = part[k] / W;
      for (int d = 0; d < 4 && !given[k]; ++d) {
        const int nx = x + dx[d], ny = y + dy[d];
        if (nx < 0 || ny < 0 || nx >= W || ny >= H || labels(ny, nx) == piece) continue;
        given[k] = labels(ny, nx);
        queue.push_back(k);
      }
    }
    while (!queue.empty()) {
      const std::size_t k = queue.front();
      queue.pop_front();
      const int x = part[k] % W, y = part[k] / W;
      for (int d = 0; d < 4; ++d) {
        const int nx = x + dx[d], ny = y + dy[d];
        if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
        const auto it = index_of.find(ny * W + nx);
        if (it == index_of.end() || given[it->second]) continue;
        given[it->second] = given[k];
        queue.push_back(it->second);
      }
    }
    // A part that touches no other piece (under the frame's came) stays.
    for (std::size_t k = 0; k < part.size(); ++k)
      if (given[k]) labels(part[k] / W, part[k] % W) = given[k];
  }
  return changed;
}

} // namespace vitrail::seg
