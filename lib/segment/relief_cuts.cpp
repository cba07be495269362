// Relief cuts (issue 12): what a glazier does with a piece that cannot be cut as drawn.  A bay
// deeper than half its mouth cannot be scored in one curve, and glass is never cut round a
// hole; both become two pieces, split along the shortest straight line across the piece from
// the bay's deepest point that leaves both parts pieces of the smallest size (or through the
// hole), which a came then covers.  Where no such line exists, the horn beside the bay goes
// to a neighbour.  And a piece with a neck narrower than a cutter can follow is split at it,
// while a narrow tail goes to the piece it touches most.  Pieces are measured without the
// pixels outside the frame's came, as the cartoon's cut lines are drawn.
#include "segment/tiling.hpp"

#include "segment/bay.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::seg {
namespace {

// Pixels of `mask` (CV_8U, 255 = the piece) split by the line a-b drawn through them, as
// labels 1 and 2 of the two largest parts (4-connected); the line's own pixels join the part
// of a 4-neighbour.  Empty when the line does not split the piece in two parts of `min_glass`
// glass pixels each: those half the lead's width (`lead`) inside the part, as absorb_small
// counts them, which would otherwise give a part back.
cv::Mat1i split_by_line(const cv::Mat1b& mask, cv::Point a, cv::Point b, double min_glass, double lead) {
  const double min_area = std::max(1.0, min_glass);
  cv::Mat1b cut = mask.clone();
  // Drawn two pixels past both ends, so that it meets the outside at both.
  const double len = std::max(1.0, std::hypot(b.x - a.x, b.y - a.y));
  const cv::Point2d u((b.x - a.x) / len, (b.y - a.y) / len);
  const cv::Point a2(static_cast<int>(std::lround(a.x - 2 * u.x)), static_cast<int>(std::lround(a.y - 2 * u.y)));
  const cv::Point b2(static_cast<int>(std::lround(b.x + 2 * u.x)), static_cast<int>(std::lround(b.y + 2 * u.y)));
  cv::line(cut, a2, b2, cv::Scalar(0), 1, cv::LINE_8);
  cv::Mat1i parts;
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(cut, parts, stats, centroids, 4, CV_32S);
  if (n < 3) return {};
  std::vector<int> order;
  for (int k = 1; k < n; ++k) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return stats.at<int>(x, cv::CC_STAT_AREA) > stats.at<int>(y, cv::CC_STAT_AREA);
  });
  if (stats.at<int>(order[1], cv::CC_STAT_AREA) < min_area) return {};
  cv::Mat1i out(mask.size(), 0);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      const int p = parts(y, x);
      if (p == order[0]) out(y, x) = 1;
      else if (p == order[1]) out(y, x) = 2;
    }
  // The line's pixels, and any crumbs, go to a neighbouring part (a few sweeps reach them all).
  for (int sweep = 0; sweep < 8; ++sweep) {
    bool left = false;
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x) {
        if (!mask(y, x) || out(y, x)) continue;
        const int nb = x > 0 && out(y, x - 1) ? out(y, x - 1)
                       : y > 0 && out(y - 1, x) ? out(y - 1, x)
                       : x + 1 < mask.cols && out(y, x + 1) ? out(y, x + 1)
                       : y + 1 < mask.rows && out(y + 1, x) ? out(y + 1, x) : 0;
        out(y, x) = nb;
        left |= nb == 0;
      }
    if (!left) break;
  }
  if (min_glass > 0)
    for (int k = 1; k <= 2; ++k) {
      cv::Mat1b part;
      cv::compare(out, k, part, cv::CMP_EQ);
      cv::Mat1f dt;
      cv::distanceTransform(part, dt, cv::DIST_L2, cv::DIST_MASK_5);
      // The distance to the crack between pixels is half a pixel less than to the pixel.
      if (cv::countNonZero(dt >= 0.5 * lead + 0.5) < min_glass) return {};
    }
  return out;
}

// The opening of `mask` by a disc of `radius` (what the disc, rolled about inside, reaches),
// labelled 8-connected in `parts`: the labels of its parts of `min_body` pixels or more, the
// bodies that are pieces of their own.  None: the piece is narrow throughout.
std::vector<int> opening_bodies(const cv::Mat1b& mask, double radius, double min_body, cv::Mat1i& parts) {
  cv::Mat1f dt, to_core;
  cv::distanceTransform(mask, dt, cv::DIST_L2, cv::DIST_MASK_5);
  const cv::Mat core = dt >= radius;
  cv::distanceTransform(~core, to_core, cv::DIST_L2, cv::DIST_MASK_5);
  const cv::Mat opened = (to_core <= radius) & mask;
  cv::Mat stats, centroids;
  const int np = cv::connectedComponentsWithStats(opened, parts, stats, centroids, 8, CV_32S);
  std::vector<int> big;
  for (int k = 1; k < np; ++k)
    if (stats.at<int>(k, cv::CC_STAT_AREA) >= min_body) big.push_back(k);
  return big;
}

// Straight cuts across the piece from the bay's deepest point f, away from the bay's mouth
// (within 45 degrees of straight on), shortest first: rays marched through the piece until
// they leave it, each ending at its last pixel inside.
std::vector<cv::Point> chords(cv::Point f, cv::Point2d away, const cv::Mat1b& mask) {
  std::vector<std::pair<double, cv::Point>> found;
  if (std::hypot(away.x, away.y) <= 0) return {};
  const double base = std::atan2(away.y, away.x);
  for (int k = -6; k <= 6; ++k) {
    const double a = base + k * (M_PI / 4) / 6;
    const double dx = std::cos(a), dy = std::sin(a);
    cv::Point last = f;
    for (double t = 1; t < 4.0 * (mask.cols + mask.rows); t += 0.5) {
      const cv::Point p(static_cast<int>(std::lround(f.x + t * dx)), static_cast<int>(std::lround(f.y + t * dy)));
      if (p.x < 0 || p.y < 0 || p.x >= mask.cols || p.y >= mask.rows || !mask(p.y, p.x)) {
        if (t > 2) found.push_back({t, last});
        break;
      }
      last = p;
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<cv::Point> out;
  for (const auto& [t, p] : found) out.push_back(p);
  return out;
}

// The bays of closed contour `c`: its convexity defects (start, end, deepest point, depth x
// 256, as OpenCV gives them).  With `nested` > 0, each bay at least that deep is also split at
// the horn tips inside it that come within `nested_touch` pixels of its mouth: a tip that falls
// just inside the hull by a pixel's rounding makes one bay of two, while the faired cut line,
// with that tip on its hull, shows each as a bay of its own.  Each part is a bay measured
// against its own mouth.
constexpr double nested_touch = 1.5;
std::vector<cv::Vec4i> bays(const std::vector<cv::Point>& c, double nested) {
  std::vector<cv::Vec4i> out;
  std::vector<int> hull;
  cv::convexHull(c, hull, false, false);
  if (hull.size() < 3) return out;
  try {
    cv::convexityDefects(c, hull, out);
  } catch (const cv::Exception&) {
    return {}; // a contour that touches itself: its bays are not measured
  }
  if (!(nested > 0)) return out;
  const int n = static_cast<int>(c.size());
  auto at = [&](int i) { return c[static_cast<std::size_t>(((i % n) + n) % n)]; };
  // Distance of point p from the line through a and b.
  auto off_line = [](cv::Point p, cv::Point a, cv::Point b) {
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::max(1e-9, std::hypot(dx, dy));
    return std::fabs((p.x - a.x) * dy - (p.y - a.y) * dx) / len;
  };
  const std::size_t top = out.size();
  for (std::size_t k = 0; k < top; ++k) {
    const cv::Vec4i d = out[k];
    if (d[3] / 256.0 < nested) continue;
    const int length = (d[1] - d[0] + n) % n;
    if (length < 8) continue;
    // Split points: local minima of the distance to the mouth, within nested_touch of it.
    std::vector<int> splits{0};
    for (int i = 2; i + 2 < length; ++i) {
      const double h = off_line(at(d[0] + i), at(d[0]), at(d[1]));
      if (h <= nested_touch && h <= off_line(at(d[0] + i - 1), at(d[0]), at(d[1])) &&
          h < off_line(at(d[0] + i + 1), at(d[0]), at(d[1])) && i - splits.back() >= 3)
        splits.push_back(i);
    }
    if (splits.size() < 2) continue;
    splits.push_back(length);
    for (std::size_t s = 0; s + 1 < splits.size(); ++s) {
      const int p = d[0] + splits[s], q = d[0] + splits[s + 1];
      double depth = 0;
      int far = p;
      for (int i = p + 1; i < q; ++i) {
        const double h = off_line(at(i), at(p), at(q));
        if (h > depth) depth = h, far = i;
      }
      if (depth > 0) out.push_back({p % n, q % n, far % n, static_cast<int>(std::lround(depth * 256))});
    }
  }
  return out;
}

// The 4-neighbour label of (x, y) other than `self` that the most pixels of `part` touch.
int best_neighbour(const cv::Mat1i& labels, const std::vector<cv::Point>& part, int self) {
  std::vector<std::pair<int, int>> count; // (label, contacts)
  for (const cv::Point& p : part) {
    const cv::Point nb[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
    for (const cv::Point& q : nb) {
      if (q.x < 0 || q.y < 0 || q.x >= labels.cols || q.y >= labels.rows) continue;
      const int l = labels(q.y, q.x);
      if (l == self || l <= 0) continue;
      auto it = std::find_if(count.begin(), count.end(), [&](const auto& c) { return c.first == l; });
      if (it == count.end()) count.push_back({l, 1});
      else ++it->second;
    }
  }
  int best = 0, most = 0;
  for (const auto& [l, c] : count)
    if (c > most || (c == most && l < best)) best = l, most = c;
  return best;
}

// Each label's bounding box (1..n; empty for a label with no pixel), in one pass.
std::vector<cv::Rect> label_boxes(const cv::Mat1i& labels, int n) {
  std::vector<int> x0(static_cast<std::size_t>(n) + 1, labels.cols), y0(x0.size(), labels.rows), x1(x0.size(), -1),
      y1(x0.size(), -1);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels(y, x);
      if (l <= 0 || l > n) continue;
      const auto k = static_cast<std::size_t>(l);
      x0[k] = std::min(x0[k], x), x1[k] = std::max(x1[k], x), y0[k] = std::min(y0[k], y), y1[k] = std::max(y1[k], y);
    }
  std::vector<cv::Rect> boxes(x0.size());
  for (std::size_t k = 1; k < boxes.size(); ++k)
    if (x1[k] >= 0) boxes[k] = cv::Rect(x0[k], y0[k], x1[k] - x0[k] + 1, y1[k] - y0[k] + 1);
  return boxes;
}

// The box grown by `pad`, inside the image.
cv::Rect padded(const cv::Rect& box, int pad, const cv::Mat1i& labels) {
  const int x0 = std::max(0, box.x - pad), y0 = std::max(0, box.y - pad);
  return {x0, y0, std::min(labels.cols, box.br().x + pad) - x0, std::min(labels.rows, box.br().y + pad) - y0};
}

// Whether pixel (x, y)'s centre lies within `inset` of the image's edge: outside the frame's
// came, which runs that far in, so not glass.
bool outside_frame(int x, int y, int w, int h, double inset) { return frame_distance(x, y, w, h) < inset; }

// The labels of the pixels outside the frame's came (which piece masks leave out) follow the
// glass just inside them, so that no piece keeps a crumb out there.
void frame_strip_follows(cv::Mat1i& labels, double inset) {
  if (inset <= 0) return;
  const int W = labels.cols, H = labels.rows;
  const int s = static_cast<int>(std::ceil(inset - 0.5)); // the first row or column inside
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!outside_frame(x, y, W, H, inset)) continue;
      const int ix = std::clamp(x, std::min(s, W - 1), std::max(0, W - 1 - s));
      const int iy = std::clamp(y, std::min(s, H - 1), std::max(0, H - 1 - s));
      labels(y, x) = labels(iy, ix);
    }
}

// The pixels of label `l` in `roi`, less those outside the frame's came.
cv::Mat1b piece_mask(const cv::Mat1i& labels, const cv::Rect& roi, int l, double frame_inset) {
  cv::Mat1b mask;
  cv::compare(labels(roi), l, mask, cv::CMP_EQ);
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x)
      if (outside_frame(roi.x + x, roi.y + y, labels.cols, labels.rows, frame_inset)) mask(y, x) = 0;
  return mask;
}

} // namespace

std::vector<char> changed_pieces(const cv::Mat1i& before, const cv::Mat1i& after) {
  double lo = 0, hi = 0, hb = 0;
  cv::minMaxLoc(after, &lo, &hi);
  cv::minMaxLoc(before, &lo, &hb);
  const auto na = static_cast<std::size_t>(hi) + 1, nb = static_cast<std::size_t>(hb) + 1;
  std::vector<int> was(na, -1);            // the before label of each after label's pixels
  std::vector<std::size_t> count_a(na, 0), count_b(nb, 0);
  std::vector<char> changed(na, 0);
  for (int y = 0; y < after.rows; ++y)
    for (int x = 0; x < after.cols; ++x) {
      const auto a = static_cast<std::size_t>(std::max(0, after(y, x)));
      const int b = before(y, x);
      ++count_a[a], ++count_b[static_cast<std::size_t>(std::max(0, b))];
      if (was[a] < 0) was[a] = b;
      else if (was[a] != b) changed[a] = 1;
    }
  for (std::size_t a = 0; a < na; ++a)
    if (was[a] >= 0 && count_a[a] != count_b[static_cast<std::size_t>(was[a])]) changed[a] = 1;
  return changed;
}

std::vector<char> carried_over(const std::vector<char>& flags, const cv::Mat1i& before, const cv::Mat1i& after) {
  std::vector<char> out = changed_pieces(before, after);
  for (int y = 0; y < after.rows; ++y)
    for (int x = 0; x < after.cols; ++x) {
      const int b = before(y, x), a = after(y, x);
      if (b >= 0 && static_cast<std::size_t>(b) < flags.size() && flags[static_cast<std::size_t>(b)] && a >= 0 &&
          static_cast<std::size_t>(a) < out.size())
        out[static_cast<std::size_t>(a)] = 1;
    }
  return out;
}

int trim_narrow_parts(cv::Mat1i& labels, double radius, double min_area, double frame_inset,
                      const std::vector<char>* only, double corner_factor) {
  int changed = 0;
  const int n = relabel(labels);
  int next = n + 1;
  const double corner = corner_factor * radius * radius;
  const std::vector<cv::Rect> boxes = label_boxes(labels, n);
  for (int l = 1; l <= n; ++l) {
    if (boxes[static_cast<std::size_t>(l)].area() == 0) continue;
    if (only && (static_cast<std::size_t>(l) >= only->size() || !(*only)[static_cast<std::size_t>(l)])) continue;
    const cv::Rect roi = padded(boxes[static_cast<std::size_t>(l)], static_cast<int>(std::ceil(radius)) + 2, labels);
    // Measured without the pixels outside the frame's came.
    cv::Mat1b whole;
    cv::compare(labels(roi), l, whole, cv::CMP_EQ);
    const cv::Mat1b mask = piece_mask(labels, roi, l, frame_inset);
    cv::Mat1i parts;
    const std::vector<int> big = opening_bodies(mask, radius, std::max(min_area, corner), parts);
    // Grow the big parts through the piece (a breadth-first flood, so each stays whole);
    // what they do not reach stays unassigned.
    cv::Mat1i owner(mask.size(), 0);
    std::vector<cv::Point> queue;
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x) {
        const int p = parts(y, x);
        for (std::size_t b = 0; b < big.size(); ++b)
          if (p == big[b]) owner(y, x) = static_cast<int>(b) + 1, queue.push_back({x, y});
      }
    // Only the neck (and the narrow tails) is in dispute: the disc reached the rest.
    const bool split = big.size() >= 2;
    if (split) {
      for (std::size_t qi = 0; qi < queue.size(); ++qi) {
        const cv::Point p = queue[qi];
        const cv::Point nb[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
        for (const cv::Point& q : nb)
          if (q.x >= 0 && q.y >= 0 && q.x < mask.cols && q.y < mask.rows && whole(q.y, q.x) && !owner(q.y, q.x)) {
            owner(q.y, q.x) = owner(p.y, p.x);
            queue.push_back(q);
          }
      }
      for (int y = 0; y < roi.height; ++y)
        for (int x = 0; x < roi.width; ++x)
          if (owner(y, x) >= 2) labels(roi.y + y, roi.x + x) = next + owner(y, x) - 2;
      next += static_cast<int>(big.size()) - 1;
      ++changed;
      continue;
    }
    // One body (or none): the narrow tails it leaves, each larger than a corner's loss, go to
    // the neighbour they touch most; a piece that is all narrow goes whole.
    const cv::Mat tails = mask & ~(big.empty() ? cv::Mat(mask.size(), CV_8U, cv::Scalar(0)) : cv::Mat(parts == big[0]));
    cv::Mat1i tail_parts;
    cv::Mat tstats, tcent;
    const int nt = cv::connectedComponentsWithStats(tails, tail_parts, tstats, tcent, 4, CV_32S);
    for (int k = 1; k < nt; ++k) {
      if (!big.empty() && tstats.at<int>(k, cv::CC_STAT_AREA) < corner) continue;
      std::vector<cv::Point> part;
      for (int y = 0; y < roi.height; ++y)
        for (int x = 0; x < roi.width; ++x)
          if (tail_parts(y, x) == k) part.push_back({roi.x + x, roi.y + y});
      const int to = best_neighbour(labels, part, l);
      if (to == 0) continue;
      for (const cv::Point& p : part) labels(p.y, p.x) = to;
      ++changed;
    }
  }
  if (changed > 0) frame_strip_follows(labels, frame_inset);
  // A tail given away can leave its piece in two: each part is a piece.
  split_disconnected(labels);
  relabel(labels);
  return changed;
}

int relief_cuts(cv::Mat1i& labels, const ReliefRule& rule, const std::vector<char>* only) {
  const double min_depth = rule.min_depth, min_glass = rule.min_glass, narrow_radius = rule.narrow_radius;
  int cuts = 0;
  std::vector<char> dirty; // after the first round, the pieces it changed
  if (only) dirty = *only;
  for (int round = 0; round < 3; ++round) {
    const int n = relabel(labels);
    const cv::Mat1i start = labels.clone();
    int next = n + 1, made = 0;
    const std::vector<cv::Rect> boxes = label_boxes(labels, n);
    for (int l = 1; l <= n; ++l) {
      if (boxes[static_cast<std::size_t>(l)].area() == 0) continue;
      if ((only || round > 0) && (static_cast<std::size_t>(l) >= dirty.size() || !dirty[static_cast<std::size_t>(l)]))
        continue;
      const cv::Rect roi = padded(boxes[static_cast<std::size_t>(l)], 1, labels);
      // Measured without the pixels outside the frame's came: a piece that meets the frame
      // only there is surrounded.
      const cv::Mat1b mask = piece_mask(labels, roi, l, rule.frame_inset);
      std::vector<std::vector<cv::Point>> contours;
      std::vector<cv::Vec4i> tree;
      cv::findContours(mask, contours, tree, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
      if (contours.empty()) continue;
      std::size_t outer = 0;
      for (std::size_t k = 0; k < contours.size(); ++k)
        if (tree[k][3] < 0 && cv::contourArea(contours[k]) > cv::contourArea(contours[outer])) outer = k;
      cv::Point a, b, horn_a, horn_b;
      bool found = false;
      double deepest_horn = 0;
      // A hole: the shortest straight cut from it to the outside, through it and on to the
      // other side (the hole's centre, across).
      for (std::size_t k = 0; k < contours.size() && !found; ++k) {
        if (tree[k][3] < 0) continue;
        const cv::Moments m = cv::moments(contours[k]);
        if (m.m00 <= 0) continue;
        const cv::Point centre(static_cast<int>(m.m10 / m.m00), static_cast<int>(m.m01 / m.m00));
        // Horizontal or vertical through the centre, whichever crosses less glass.
        const int w = mask.cols, h = mask.rows;
        const int across_x = cv::countNonZero(mask.row(std::clamp(centre.y, 0, h - 1)));
        const int across_y = cv::countNonZero(mask.col(std::clamp(centre.x, 0, w - 1)));
        if (across_x <= across_y) a = {0, centre.y}, b = {w - 1, centre.y};
        else a = {centre.x, 0}, b = {centre.x, h - 1};
        found = true;
      }
      // The deepest bay deeper than rule.mouth_ratio of its mouth.
      const std::vector<cv::Point>& c = contours[outer];
      if (!found && c.size() >= 8) {
        const std::vector<cv::Vec4i> defects = bays(c, rule.nested ? std::max(1.0, min_depth) : 0);
        double deepest = 0;
        // Where no cut leaves two pieces of the smallest size (a small piece wrapped round its
        // neighbour), the shortest cut that splits off a horn: the horn goes to the piece it
        // touches most, usually the one in the bay, as a narrow tail does.
        for (const cv::Vec4i& d : defects) {
          // Measured from where the bay opens, as the cartoon measures it (bay.hpp); a working
          // pixel's staircase off the chord still lies on it.
          const Bay bay = bay_of(c, d, 1.0);
          const double depth = bay.depth, mouth = bay.mouth;
          if (depth >= min_depth && depth > rule.mouth_ratio * mouth && depth > deepest) {
            const cv::Point fp = c[static_cast<std::size_t>(bay.far)];
            const cv::Point2d mid((c[static_cast<std::size_t>(bay.from)].x + c[static_cast<std::size_t>(bay.to)].x) / 2.0,
                                  (c[static_cast<std::size_t>(bay.from)].y + c[static_cast<std::size_t>(bay.to)].y) / 2.0);
            // The shortest cut that leaves both parts pieces of the smallest size.
            const std::vector<cv::Point> ends = chords(fp, cv::Point2d(fp.x - mid.x, fp.y - mid.y), mask);
            for (const cv::Point& to : ends)
              if (!split_by_line(mask, fp, to, min_glass, rule.lead).empty()) {
                deepest = depth;
                a = fp, b = to;
                found = true;
                break;
              }
            if (!found && depth > deepest_horn)
              for (const cv::Point& to : ends)
                if (!split_by_line(mask, fp, to, 0, rule.lead).empty()) {
                  deepest_horn = depth;
                  horn_a = fp, horn_b = to;
                  break;
                }
          }
        }
      }
      bool horn = !found && deepest_horn > 0;
      if (horn) a = horn_a, b = horn_b;
      else if (!found) continue;
      const cv::Mat1i parts = split_by_line(mask, a, b, horn ? 0 : min_glass, rule.lead);
      if (parts.empty()) continue;
      std::vector<cv::Point> second;
      for (int y = 0; y < roi.height; ++y)
        for (int x = 0; x < roi.width; ++x)
          if (parts(y, x) == 2) second.push_back({roi.x + x, roi.y + y});
      if (!horn) {
        // A part narrow throughout would be given back whole by trim_narrow_parts, which
        // restores the bay: it is a horn.
        // (trim_narrow_parts' bodies: the smallest piece and a corner's loss.)
        cv::Mat1b part2;
        cv::compare(parts, 2, part2, cv::CMP_EQ);
        cv::Mat1i unused;
        horn = opening_bodies(part2, narrow_radius, std::max(rule.min_area, rule.corner * narrow_radius * narrow_radius), unused)
                   .empty();
      }
      const int to = horn ? best_neighbour(labels, second, l) : next;
      if (to == 0) continue;
      for (const cv::Point& p : second) labels(p.y, p.x) = to;
      if (!horn) ++next;
      ++made;
    }
    if (made > 0) {
      frame_strip_follows(labels, rule.frame_inset);
      split_disconnected(labels); // a horn given away can leave a crumb behind it
    }
    cuts += made;
    if (made == 0) break;
    relabel(labels);
    dirty = changed_pieces(start, labels);
  }
  relabel(labels);
  return cuts;
}

} // namespace vitrail::seg
