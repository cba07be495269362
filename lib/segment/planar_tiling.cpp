#include "segment/planar_tiling.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace vitrail::seg {
namespace {

// The crack graph of the labels, padded with the frame (label 0) all round.  Corners are the
// grid points (i, j), 0 <= i <= w, 0 <= j <= h, in working pixels; a crack joins two corners
// a unit apart where the pixels on its two sides differ.
class Cracks {
public:
  explicit Cracks(const cv::Mat1i& labels) : L(labels), w(labels.cols), h(labels.rows) {
    horiz.assign(static_cast<std::size_t>(h + 1) * w, 0);
    vert.assign(static_cast<std::size_t>(h) * (w + 1), 0);
  }
  int label(int x, int y) const { return x < 0 || y < 0 || x >= w || y >= h ? 0 : L(y, x); }

  // The four directions: right, down, left, up.
  static constexpr int dx[4] = {1, 0, -1, 0};
  static constexpr int dy[4] = {0, 1, 0, -1};

  // The pixel on the right of a crack from corner (i, j) in direction d, as the image is seen
  // (y down), and the one on its left: the centres at the crack's middle plus and minus its
  // direction turned a quarter clockwise on screen, (-dy, dx), halved.
  int right_of(int i, int j, int d) const { return pixel_at(i, j, d, +1); }
  int left_of(int i, int j, int d) const { return pixel_at(i, j, d, -1); }

  bool exists(int i, int j, int d) const {
    const int ni = i + dx[d], nj = j + dy[d];
    if (ni < 0 || nj < 0 || ni > w || nj > h) return false;
    return right_of(i, j, d) != left_of(i, j, d);
  }
  int degree(int i, int j) const {
    int n = 0;
    for (int d = 0; d < 4; ++d) n += exists(i, j, d);
    return n;
  }
  // The visited flag of the crack from (i, j) in direction d (either way round).
  char& visited(int i, int j, int d) {
    if (d == 2) --i, d = 0;
    if (d == 3) --j, d = 1;
    return d == 0 ? horiz[static_cast<std::size_t>(j) * w + i] : vert[static_cast<std::size_t>(j) * (w + 1) + i];
  }

  const cv::Mat1i& L;
  const int w, h;

private:
  int pixel_at(int i, int j, int d, int side) const {
    // Twice the centre: 2*(i, j) + d + side * (-dy, dx).
    const int cx2 = 2 * i + dx[d] - side * dy[d], cy2 = 2 * j + dy[d] + side * dx[d];
    return label((cx2 - 1) / 2, (cy2 - 1) / 2); // both odd, at least -1
  }
  std::vector<char> horiz, vert;
};

// Laplacian smoothing, `steps` of half the way to the neighbours' mean: a Gaussian of variance
// steps / 2 (points a working pixel apart), so that the staircase of a boundary at a shallow
// slope (a wiggle eleven pixels long at a slope of 1/10) goes too.  An open curve's ends (its
// junctions) stay; a closed one shrinks by about steps / (4 R), R its radius.
void smooth_curve(std::vector<Pt>& p, bool closed, int steps) {
  const std::size_t n = p.size();
  if (n < 3) return;
  std::vector<Pt> q(n);
  for (int it = 0; it < steps; ++it) {
    const double k = 0.5;
    for (std::size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n)) {
        q[i] = p[i];
        continue;
      }
      // A closed curve's last point is its first: its neighbours are n-2 and 1.
      const std::size_t a = i == 0 ? n - 2 : i - 1, b = i + 1 == n ? 1 : i + 1;
      q[i].x = p[i].x + k * ((p[a].x + p[b].x) / 2 - p[i].x);
      q[i].y = p[i].y + k * ((p[a].y + p[b].y) / 2 - p[i].y);
    }
    if (closed) q[n - 1] = q[0];
    p.swap(q);
  }
}

// Clips the end of a curve that reaches the frame at the frame's centreline (the rectangle
// inset by e): the points beyond it go, and the crossing becomes the curve's end.
void clip_end_to_frame(std::vector<Pt>& p, double x0, double y0, double x1, double y1) {
  auto inside = [&](const Pt& q) { return q.x >= x0 && q.x <= x1 && q.y >= y0 && q.y <= y1; };
  std::size_t k = p.size();
  while (k > 1 && !inside(p[k - 1])) --k;
  if (k == p.size()) return;
  const Pt a = p[k - 1], b = p[k];
  // The largest t in [0, 1] for which a + t (b - a) stays inside.
  double t = 1;
  auto limit = [&](double from, double to, double bound) {
    if (to != from) {
      const double s = (bound - from) / (to - from);
      if (s >= 0 && s < t) t = s;
    }
  };
  if (b.x < x0) limit(a.x, b.x, x0);
  if (b.x > x1) limit(a.x, b.x, x1);
  if (b.y < y0) limit(a.y, b.y, y0);
  if (b.y > y1) limit(a.y, b.y, y1);
  p.resize(k);
  Pt c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  c.x = std::clamp(c.x, x0, x1), c.y = std::clamp(c.y, y0, y1);
  p.push_back(c);
}

// Douglas-Peucker: the fewest points that stay within `tol` of the curve (its ends kept).
void simplify_curve(std::vector<Pt>& p, double tol) {
  if (p.size() < 3) return;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, p.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double vx = p[b].x - p[a].x, vy = p[b].y - p[a].y, len = std::hypot(vx, vy);
    double worst = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = len > 0 ? std::abs((p[i].x - p[a].x) * vy - (p[i].y - p[a].y) * vx) / len
                               : std::hypot(p[i].x - p[a].x, p[i].y - p[a].y);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tol) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (keep[i]) p[n++] = p[i];
  p.resize(n);
}


// Two junctions joined by a curve shorter than the came's face are one solder joint: the curve
// would be hidden under the joint, and its two corners make the notch of a zigzag in each
// piece beside it.  Such a curve goes, and its ends become one junction where the others meet
// (at the frame's junction if one is on the frame; never at a corner of the frame, nor where
// another curve joins the same two).  Before fairing, on the working copy's cracks.
void merge_close_junctions(PlanarTiling& t, int w, int h, double min_length, int max_degree) {
  auto is_corner = [&](const Junction& jn) { return (jn.p.x == 0 || jn.p.x == w) && (jn.p.y == 0 || jn.p.y == h); };
  std::vector<int> alias(t.junctions.size());
  for (std::size_t k = 0; k < alias.size(); ++k) alias[k] = static_cast<int>(k);
  auto root = [&](int j) {
    while (alias[static_cast<std::size_t>(j)] != j) j = alias[static_cast<std::size_t>(j)];
    return j;
  };
  std::vector<char> gone(t.curves.size(), 0);
  std::map<std::pair<int, int>, int> joining; // curves between each pair of junctions
  for (const Curve& c : t.curves)
    if (c.from >= 0) ++joining[{std::min(c.from, c.to), std::max(c.from, c.to)}];
  for (std::size_t k = 0; k < t.curves.size(); ++k) {
    Curve& c = t.curves[k];
    if (c.frame() || c.from < 0) continue;
    const int a = root(c.from), b = root(c.to);
    if (a == b || polyline_length(c.pts) >= min_length) continue;
    if (joining[{std::min(c.from, c.to), std::max(c.from, c.to)}] > 1) continue;
    Junction &ja = t.junctions[static_cast<std::size_t>(a)], &jb = t.junctions[static_cast<std::size_t>(b)];
    if (is_corner(ja) || is_corner(jb) || (ja.on_frame && jb.on_frame)) continue;
    // A glazier solders at most four cames at one joint.
    if (ja.degree + jb.degree - 2 > max_degree) continue;
    // The survivor: the one on the frame, if either is (it must stay on it).
    Junction& keep = jb.on_frame ? jb : ja;
    if (!keep.on_frame) keep.p = {(ja.p.x + jb.p.x) / 2, (ja.p.y + jb.p.y) / 2};
    keep.degree = ja.degree + jb.degree - 2;
    const int kept = jb.on_frame ? b : a, dropped = jb.on_frame ? a : b;
    alias[static_cast<std::size_t>(dropped)] = kept;
    t.junctions[static_cast<std::size_t>(dropped)].degree = 0; // no longer a joint
    gone[k] = 1;
  }
  std::vector<Curve> kept;
  kept.reserve(t.curves.size());
  for (std::size_t k = 0; k < t.curves.size(); ++k) {
    if (gone[k]) continue;
    Curve c = std::move(t.curves[k]);
    if (c.from >= 0) c.from = root(c.from), c.to = root(c.to);
    kept.push_back(std::move(c));
  }
  t.curves = std::move(kept);
}

// The angle (radians, 0 to pi) by which curve `p` turns at point i, between its chords to the
// points `arm` before and after it along the curve; -1 where the curve ends within `arm`.
// `s` is the curve's arc length at each point.
double turn_at(const std::vector<Pt>& p, const std::vector<double>& s, std::size_t i, double arm) {
  const auto first = s.begin(), at = first + static_cast<std::ptrdiff_t>(i);
  const auto before = std::upper_bound(first, at + 1, s[i] - arm); // just past the last point arm back
  const auto after = std::lower_bound(at, s.end(), s[i] + arm);    // the first point arm on
  if (before == first || after == s.end()) return -1;
  const Pt &pa = p[static_cast<std::size_t>(before - first - 1)], &o = p[i],
           &pb = p[static_cast<std::size_t>(after - first)];
  const double ux = o.x - pa.x, uy = o.y - pa.y, vx = pb.x - o.x, vy = pb.y - o.y;
  return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
}

// A turn sharper than `max_turn` within `arm` of a point is a notch in the piece on its inside,
// which a cutter cannot follow (and a point on the piece outside it, which snaps): the stretch
// of three arms either side of it is smoothed further, 16 steps at a time, until no such turn
// is left (a point as wide as the segmentation leaves one takes about 20 passes).  The
// curve's ends (its junctions) stay.  Open curves only: a closed curve round an island is a
// whole shape, and its fairing is enough.
void relieve_sharp_turns(std::vector<Pt>& p, double arm, double max_turn) {
  const std::size_t n = p.size();
  if (n < 3) return;
  std::vector<double> s(n, 0); // arc length
  for (int pass = 0; pass < 40; ++pass) {
    for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
    std::vector<char> in(n, 0);
    bool any = false;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (turn_at(p, s, i, arm) <= max_turn) continue;
      any = true;
      for (std::size_t k = i; k > 0 && s[i] - s[k] <= 3 * arm; --k) in[k] = 1;
      for (std::size_t k = i; k + 1 < n && s[k] - s[i] <= 3 * arm; ++k) in[k] = 1;
    }
    if (!any) return;
    std::vector<Pt> q = p;
    for (int it = 0; it < 16; ++it) {
      for (std::size_t i = 1; i + 1 < n; ++i)
        if (in[i]) q[i] = {p[i].x + 0.5 * ((p[i - 1].x + p[i + 1].x) / 2 - p[i].x), p[i].y + 0.5 * ((p[i - 1].y + p[i + 1].y) / 2 - p[i].y)};
      p = q;
    }
  }
}

// Where three curves meet, each is turned about the junction, most at the junction and not
// at all `reach` along it (a smoothstep), so that they leave it at 120 degrees to each other:
// the three directions are fitted with the nearest ideal star and each turns towards its ray,
// by 35 degrees at most (where the form does not allow 120, they only come nearer).  A curve
// that meets the frame turns towards its perpendicular.  Curves shorter than two reaches
// turn over less of their length.
void turn_junctions(PlanarTiling& t, int w, double reach) {
  constexpr double max_turn = 35 * M_PI / 180;
  std::vector<std::vector<std::pair<int, bool>>> at(t.junctions.size()); // (curve, starts here)
  for (int k = 0; k < static_cast<int>(t.curves.size()); ++k) {
    const Curve& c = t.curves[static_cast<std::size_t>(k)];
    if (c.frame() || c.from < 0) continue;
    at[static_cast<std::size_t>(c.from)].push_back({k, true});
    at[static_cast<std::size_t>(c.to)].push_back({k, false});
  }
  auto wrap = [](double a) { return std::remainder(a, 2 * M_PI); };
  for (std::size_t j = 0; j < t.junctions.size(); ++j) {
    const Junction& jn = t.junctions[j];
    const auto& mine = at[j];
    if (mine.empty()) continue;
    const bool frame = jn.on_frame;
    if (frame ? mine.size() != 1 : (jn.degree != 3 || mine.size() != 3)) continue;
    // Each curve's direction, and how far along it turns.
    std::vector<double> dir(mine.size()), len(mine.size());
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const auto& pts = t.curves[static_cast<std::size_t>(mine[i].first)].pts;
      len[i] = std::min(reach, 0.4 * polyline_length(pts));
      Pt q = mine[i].second ? pts.back() : pts.front();
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Pt& p = pts[mine[i].second ? k : pts.size() - 1 - k];
        if (std::hypot(p.x - jn.p.x, p.y - jn.p.y) >= len[i]) {
          q = p;
          break;
        }
      }
      dir[i] = std::atan2(q.y - jn.p.y, q.x - jn.p.x);
    }
    std::vector<double> target(mine.size());
    if (frame) {
      // The inward perpendicular of the side the junction is on.
      target[0] = jn.p.x <= 0 ? 0 : jn.p.x >= w ? M_PI : jn.p.y <= 0 ? M_PI / 2 : -M_PI / 2;
    } else {
      double sx = 0, sy = 0;
      for (double d : dir) sx += std::cos(3 * d), sy += std::sin(3 * d);
      const double phi = std::atan2(sy, sx) / 3;
      std::vector<int> ray(3);
      for (std::size_t i = 0; i < 3; ++i) {
        ray[i] = static_cast<int>(std::lround(wrap(dir[i] - phi) / (2 * M_PI / 3)) + 3) % 3;
        target[i] = phi + ray[i] * 2 * M_PI / 3;
      }
      if (ray[0] == ray[1] || ray[1] == ray[2] || ray[0] == ray[2]) continue; // too far from a star
    }
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const double turn = std::clamp(wrap(target[i] - dir[i]), -max_turn, max_turn);
      auto& pts = t.curves[static_cast<std::size_t>(mine[i].first)].pts;
      double s = 0;
      for (std::size_t k = 1; k < pts.size(); ++k) {
        const std::size_t a = mine[i].second ? k : pts.size() - 1 - k;
        const std::size_t b = mine[i].second ? k - 1 : pts.size() - k;
        s += std::hypot(pts[a].x - pts[b].x, pts[a].y - pts[b].y);
        if (s >= len[i]) break;
        const double u = s / len[i], weight = 1 - u * u * (3 - 2 * u);
        const double ang = turn * weight, cs = std::cos(ang), sn = std::sin(ang);
        const double dx = pts[a].x - jn.p.x, dy = pts[a].y - jn.p.y;
        pts[a] = {jn.p.x + cs * dx - sn * dy, jn.p.y + sn * dx + cs * dy};
      }
    }
  }
}

} // namespace

double polygon_area(const std::vector<Pt>& poly) {
  double a = 0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Pt& p = poly[i];
    const Pt& q = poly[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

double polyline_length(const std::vector<Pt>& pts) {
  double len = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  return len;
}

std::vector<Pt> PlanarTiling::polygon(const std::vector<CurveUse>& outline) const {
  std::vector<Pt> poly;
  for (const CurveUse& u : outline) {
    const std::vector<Pt>& p = curves[static_cast<std::size_t>(u.curve)].pts;
    const std::size_t n = p.size();
    // Each curve's last point is the next one's first (or, closed, its own first).
    for (std::size_t k = 0; k + 1 < n; ++k) poly.push_back(u.reversed ? p[n - 1 - k] : p[k]);
  }
  return poly;
}

std::vector<double> PlanarTiling::glass_areas() const {
  std::vector<double> glass(static_cast<std::size_t>(pieces) + 1, 0.0);
  for (std::size_t l = 1; l < outlines.size() && l < glass.size(); ++l)
    for (const auto& outline : outlines[l]) glass[l] += polygon_area(polygon(outline)); // holes subtract
  for (const Curve& c : curves)
    for (const int l : {c.left, c.right})
      if (l > 0 && static_cast<std::size_t>(l) < glass.size()) glass[static_cast<std::size_t>(l)] -= polyline_length(c.pts) * c.width / 2;
  return glass;
}

PlanarTiling planar_tiling(const cv::Mat1i& labels, int width, int height, double lead_width, double frame_width) {
  PlanarTiling t;
  t.width = width, t.height = height, t.lead_width = lead_width, t.frame_width = frame_width;
  Cracks g(labels);
  const int w = g.w, h = g.h;
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  t.pieces = static_cast<int>(max_label);

  // Junctions: corners where three or four cracks meet, and the frame's four corners.
  std::map<std::pair<int, int>, int> junction_at;
  auto is_corner = [&](int i, int j) { return (i == 0 || i == w) && (j == 0 || j == h); };
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i <= w; ++i) {
      const int deg = g.degree(i, j);
      if (deg >= 3 || is_corner(i, j)) {
        junction_at[{i, j}] = static_cast<int>(t.junctions.size());
        Junction jn;
        jn.p = {static_cast<double>(i), static_cast<double>(j)};
        jn.degree = deg;
        jn.on_frame = i == 0 || j == 0 || i == w || j == h;
        t.junctions.push_back(jn);
      }
    }

  // Walks from corner (i, j) along direction d to the next junction (or back to the start).
  auto walk = [&](int i, int j, int d, int from) {
    Curve c;
    c.right = g.right_of(i, j, d), c.left = g.left_of(i, j, d);
    c.from = from;
    c.pts.push_back({static_cast<double>(i), static_cast<double>(j)});
    const int si = i, sj = j;
    for (;;) {
      g.visited(i, j, d) = 1;
      c.pts.push_back({i + Cracks::dx[d] * 0.5, j + Cracks::dy[d] * 0.5}); // the crack's middle
      i += Cracks::dx[d], j += Cracks::dy[d];
      const auto it = junction_at.find({i, j});
      if (it != junction_at.end()) {
        c.to = it->second;
        c.pts.push_back({static_cast<double>(i), static_cast<double>(j)});
        break;
      }
      if (from < 0 && i == si && j == sj) break; // round an island
      const int back = (d + 2) % 4;
      int next = -1;
      for (int e = 0; e < 4; ++e)
        if (e != back && g.exists(i, j, e)) next = e;
      d = next;
    }
    if (from < 0) { // closed: from the first crack's middle round to it again
      c.pts.erase(c.pts.begin());
      c.pts.push_back(c.pts.front());
    }
    return c;
  };
  for (const auto& [ij, idx] : junction_at)
    for (int d = 0; d < 4; ++d)
      if (g.exists(ij.first, ij.second, d) && !g.visited(ij.first, ij.second, d))
        t.curves.push_back(walk(ij.first, ij.second, d, idx));
  // What is left are closed curves round islands.
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i < w; ++i)
      if (g.exists(i, j, 0) && !g.visited(i, j, 0)) t.curves.push_back(walk(i, j, 0, -1));

  // A curve shorter than the came's face joins two junctions into one joint, where no more
  // than four cames then meet.  (Shorter than two faces, to keep joints two came widths apart,
  // it cut a shipped photo's piece in two: a piece in two parts and a speck of glass.)
  merge_close_junctions(t, w, h, lead_width * w / width, 4);

  // Fairing: the curves are smoothed with their ends held, then each junction moves half way
  // to the mean of its curves' nearest points (a Laplacian step, whose rest is where the
  // curves pull equally: 120 degrees for three), and again.  A junction on the frame slides
  // along it; the frame's corners stay.
  const auto nj = t.junctions.size();
  constexpr int rounds = 6, fairing_steps = 5; // 30 steps in all: a sigma of 3.9 working pixels
  for (int round = 0; round < rounds; ++round) {
    for (Curve& c : t.curves) {
      if (c.frame()) continue;
      if (c.from >= 0) c.pts.front() = t.junctions[static_cast<std::size_t>(c.from)].p;
      if (c.to >= 0) c.pts.back() = t.junctions[static_cast<std::size_t>(c.to)].p;
      smooth_curve(c.pts, c.from < 0, fairing_steps);
    }
    std::vector<Pt> sum(nj);
    std::vector<int> count(nj, 0);
    for (const Curve& c : t.curves) {
      if (c.frame() || c.from < 0 || c.pts.size() < 3) continue;
      auto add = [&](int jn, const Pt& q) {
        sum[static_cast<std::size_t>(jn)].x += q.x, sum[static_cast<std::size_t>(jn)].y += q.y;
        ++count[static_cast<std::size_t>(jn)];
      };
      add(c.from, c.pts[1]);
      add(c.to, c.pts[c.pts.size() - 2]);
    }
    for (std::size_t k = 0; k < nj; ++k) {
      Junction& jn = t.junctions[k];
      if (count[k] == 0) continue;
      const Pt mean{sum[k].x / count[k], sum[k].y / count[k]};
      const bool on_x_edge = jn.p.x == 0 || jn.p.x == w, on_y_edge = jn.p.y == 0 || jn.p.y == h;
      if (on_x_edge && on_y_edge) continue;
      if (!on_x_edge) jn.p.x = std::clamp(jn.p.x + 0.5 * (mean.x - jn.p.x), 0.0, static_cast<double>(w));
      if (!on_y_edge) jn.p.y = std::clamp(jn.p.y + 0.5 * (mean.y - jn.p.y), 0.0, static_cast<double>(h));
    }
  }
  for (Curve& c : t.curves) {
    if (c.from >= 0) c.pts.front() = t.junctions[static_cast<std::size_t>(c.from)].p;
    if (c.to >= 0) c.pts.back() = t.junctions[static_cast<std::size_t>(c.to)].p;
  }

  turn_junctions(t, w, 12.0);
  // No turn within a curve sharper than 50 degrees over 2.5 working pixels (3.3 mm of a metre
  // wide window at the default working size).
  for (Curve& c : t.curves)
    if (!c.frame() && c.from >= 0) relieve_sharp_turns(c.pts, 2.5, 50 * M_PI / 180);
  for (Curve& c : t.curves) { // the turn can push a point past the frame
    if (c.frame()) continue;
    for (Pt& p : c.pts) p.x = std::clamp(p.x, 0.0, static_cast<double>(w)), p.y = std::clamp(p.y, 0.0, static_cast<double>(h));
  }

  // To full size, and the frame half a border came in from the image's edge.
  const double sx = static_cast<double>(width) / w, sy = static_cast<double>(height) / h;
  const double e = frame_width / 2, x0 = e, y0 = e, x1 = width - e, y1 = height - e;
  for (Curve& c : t.curves)
    for (Pt& p : c.pts) p.x *= sx, p.y *= sy;
  for (Junction& jn : t.junctions) jn.p.x *= sx, jn.p.y *= sy;
  for (Curve& c : t.curves) {
    if (c.frame()) continue;
    const bool to_frame = c.to >= 0 && t.junctions[static_cast<std::size_t>(c.to)].on_frame;
    const bool from_frame = c.from >= 0 && t.junctions[static_cast<std::size_t>(c.from)].on_frame;
    if (to_frame) {
      clip_end_to_frame(c.pts, x0, y0, x1, y1);
      t.junctions[static_cast<std::size_t>(c.to)].p = c.pts.back();
    }
    if (from_frame) {
      std::reverse(c.pts.begin(), c.pts.end());
      clip_end_to_frame(c.pts, x0, y0, x1, y1);
      std::reverse(c.pts.begin(), c.pts.end());
      t.junctions[static_cast<std::size_t>(c.from)].p = c.pts.front();
    }
    for (Pt& p : c.pts) p.x = std::clamp(p.x, x0, x1), p.y = std::clamp(p.y, y0, y1);
  }
  for (Junction& jn : t.junctions)
    if (jn.on_frame && jn.degree == 2) jn.p = {jn.p.x <= e ? x0 : x1, jn.p.y <= e ? y0 : y1}; // the corners
  for (Curve& c : t.curves)
    if (c.frame()) c.pts = {t.junctions[static_cast<std::size_t>(c.from)].p, t.junctions[static_cast<std::size_t>(c.to)].p};

  // A fifth of a full pixel from the faired curve is invisible; a closed curve keeps a
  // second point and so its shape (its first and last are one).
  for (Curve& c : t.curves) {
    if (c.from < 0 && c.pts.size() > 4) {
      const std::size_t mid = c.pts.size() / 2;
      std::vector<Pt> a(c.pts.begin(), c.pts.begin() + static_cast<std::ptrdiff_t>(mid) + 1), b(c.pts.begin() + static_cast<std::ptrdiff_t>(mid), c.pts.end());
      simplify_curve(a, 0.2), simplify_curve(b, 0.2);
      a.insert(a.end(), b.begin() + 1, b.end());
      c.pts = std::move(a);
    } else {
      simplify_curve(c.pts, 0.2);
    }
  }

  for (Curve& c : t.curves) c.width = c.frame() ? frame_width : lead_width;

  // Each piece's outlines: its curves, the piece on their right, chained end to start.
  t.outlines.assign(static_cast<std::size_t>(t.pieces) + 1, {});
  std::vector<std::vector<CurveUse>> uses(static_cast<std::size_t>(t.pieces) + 1);
  for (int k = 0; k < static_cast<int>(t.curves.size()); ++k) {
    const Curve& c = t.curves[static_cast<std::size_t>(k)];
    if (c.right > 0) uses[static_cast<std::size_t>(c.right)].push_back({k, false});
    if (c.left > 0) uses[static_cast<std::size_t>(c.left)].push_back({k, true});
  }
  for (int piece = 1; piece <= t.pieces; ++piece) {
    auto& mine = uses[static_cast<std::size_t>(piece)];
    std::vector<char> used(mine.size(), 0);
    auto start_of = [&](const CurveUse& u) {
      const Curve& c = t.curves[static_cast<std::size_t>(u.curve)];
      return u.reversed ? c.to : c.from;
    };
    auto end_of = [&](const CurveUse& u) {
      const Curve& c = t.curves[static_cast<std::size_t>(u.curve)];
      return u.reversed ? c.from : c.to;
    };
    std::vector<std::vector<CurveUse>> loops;
    for (std::size_t s = 0; s < mine.size(); ++s) {
      if (used[s]) continue;
      std::vector<CurveUse> loop{mine[s]};
      used[s] = 1;
      const int first = start_of(mine[s]);
      int at = end_of(mine[s]);
      while (first >= 0 && at != first) {
        std::size_t next = mine.size();
        for (std::size_t k = 0; k < mine.size(); ++k)
          if (!used[k] && start_of(mine[k]) == at) {
            next = k;
            break;
          }
        if (next == mine.size()) break; // cannot happen in a planar subdivision; ends the loop
        used[next] = 1;
        loop.push_back(mine[next]);
        at = end_of(mine[next]);
      }
      loops.push_back(std::move(loop));
    }
    std::vector<double> area(loops.size());
    for (std::size_t k = 0; k < loops.size(); ++k) area[k] = polygon_area(t.polygon(loops[k]));
    std::vector<std::size_t> order(loops.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
    for (std::size_t k : order) t.outlines[static_cast<std::size_t>(piece)].push_back(std::move(loops[k]));
  }
  return t;
}

} // namespace vitrail::seg
