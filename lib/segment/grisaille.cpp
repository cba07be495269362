#include "segment/grisaille.hpp"

#include "segment/window_plan.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::seg {
namespace {

// Lightness gradients, in L* per full-size pixel of the photo smoothed at sigma = 2 full-size
// pixels (at least 1 working pixel): the
// trace follows edges stronger than `strong` and continues along them while they stay above
// `weak` (Canny's hysteresis), so that a line runs the length of a contour instead of
// breaking into dashes where it fades.
constexpr double weak_edge = 2.0, strong_edge = 5.0;

// Pieces of trace whose extent (the longer side of their bounding box) is under this fraction
// of the working copy's side are texture (fur, seeds, grain, noise), not drawing: a painter
// traces the form, not every hair.
constexpr double min_trace_fraction = 0.02;

// ...unless the short piece stands alone: a small form on a plain ground (a star, a pupil, a
// button, a bird far off) is drawn, as a painter outlines it.  It stands alone when the other
// edges round it, within twice its extent (and at least the short pieces' limit), are fewer
// than its own, so that a field of hairs or grain, where every short edge has many
// neighbours, stays untraced (tests/segment/grisaille_test.cpp: dots two diameters apart
// are grain, dots ten diameters apart are stars).  Under `min_feature` working pixels it is
// a speck of noise.
constexpr int min_feature = 4;

// The matting wash: at most this opacity per unit of strength, so that it shades the glass
// without ever reading as a line.
constexpr double matting_cap = 0.2;

cv::Mat1f lightness(const WorkingCopy& wc) {
  cv::Mat ch[3];
  cv::split(wc.photo_lab, ch);
  return ch[0];
}

struct TraceStyle {
  double sigma;      // working px
  double weak, strong; // L* per working px
  int min_extent;    // working px
};

// A brush stroke's weight: a painter's trace line swells with the pressure on the brush and
// comes to a point where the stroke starts and ends, so that a line reads as drawn, not
// plotted.  Along each traced edge the weight grows from `tip` at an end to 1 at `taper`
// working pixels from it (the geodesic distance along the edge, from every end at once; a
// closed loop has no end and is full all round), and is scaled by the edge's strength, from
// 0.8 at the weakest traced edge to 1.3 at three times the strong threshold.
constexpr double tip = 0.45, weakest_weight = 0.8, strongest_weight = max_line_weight;

cv::Mat1f stroke_taper(const cv::Mat1b& kept, double taper) {
  cv::Mat1f along(kept.size(), -1.0f);
  std::vector<cv::Point> queue;
  auto on = [&](int x, int y) { return x >= 0 && y >= 0 && x < kept.cols && y < kept.rows && kept(y, x); };
  for (int y = 0; y < kept.rows; ++y)
    for (int x = 0; x < kept.cols; ++x) {
      if (!kept(y, x)) continue;
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) n += (dx || dy) && on(x + dx, y + dy);
      if (n <= 1) along(y, x) = 0.0f, queue.emplace_back(x, y);
    }
  // Breadth first in steps of one pixel (a diagonal step counts as one: the taper is short).
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const cv::Point p = queue[head];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy) && on(p.x + dx, p.y + dy) && along(p.y + dy, p.x + dx) < 0) {
          along(p.y + dy, p.x + dx) = along(p.y, p.x) + 1.0f;
          queue.emplace_back(p.x + dx, p.y + dy);
        }
  }
  cv::Mat1f weight(kept.size(), 1.0f);
  for (int y = 0; y < kept.rows; ++y)
    for (int x = 0; x < kept.cols; ++x)
      if (kept(y, x) && along(y, x) >= 0)
        weight(y, x) = static_cast<float>(tip + (1.0 - tip) * std::min(1.0, along(y, x) / taper));
  return weight;
}

// Canny's thin, connected edges of the lightness in `roi`, with the short ones dropped; each
// kept edge pixel gets its line's opacity (darker for stronger edges) in `opacity` and its
// stroke's weight (stroke_taper and the edge's strength) in `weight`; `taper` is the length
// over which a stroke comes to its point, working pixels.
void trace_edges(const cv::Mat1f& L, const cv::Rect& roi, const TraceStyle& style, double strength, double taper,
                 cv::Mat1f& opacity, cv::Mat1f& weight) {
  cv::Mat1f smooth;
  cv::GaussianBlur(L(roi), smooth, cv::Size(), style.sigma, style.sigma, cv::BORDER_REPLICATE);
  // Canny on 16-bit derivatives: L* x 16 keeps a tenth of a unit and stays in range (a
  // Sobel of [0, 1600] is at most 6400); a 3x3 Sobel is 8 times the per-pixel gradient.
  cv::Mat1s scaled;
  smooth.convertTo(scaled, CV_16S, 16.0);
  cv::Mat dx, dy;
  cv::Sobel(scaled, dx, CV_16S, 1, 0, 3);
  cv::Sobel(scaled, dy, CV_16S, 0, 1, 3);
  cv::Mat1b edges;
  const double unit = 16.0 * 8.0;
  cv::Canny(dx, dy, edges, style.weak * unit, style.strong * unit, true);

  cv::Mat1i parts;
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(edges, parts, stats, centroids, 8, CV_32S);
  cv::Mat1i count; // edge pixels above and left of each corner
  cv::integral(edges / 255, count, CV_32S);
  std::vector<char> keep(static_cast<std::size_t>(std::max(n, 1)), 0);
  for (int part = 1; part < n; ++part) {
    const cv::Rect box(stats.at<int>(part, cv::CC_STAT_LEFT), stats.at<int>(part, cv::CC_STAT_TOP),
                       stats.at<int>(part, cv::CC_STAT_WIDTH), stats.at<int>(part, cv::CC_STAT_HEIGHT));
    const int extent = std::max(box.width, box.height);
    if (extent >= style.min_extent) {
      keep[static_cast<std::size_t>(part)] = 1;
    } else if (extent >= min_feature) {
      const int m = std::max(style.min_extent, 2 * extent);
      const int x0 = std::max(0, box.x - m), y0 = std::max(0, box.y - m);
      const int x1 = std::min(roi.width, box.br().x + m), y1 = std::min(roi.height, box.br().y + m);
      const int around = count(y1, x1) - count(y0, x1) - count(y1, x0) + count(y0, x0);
      const int own = stats.at<int>(part, cv::CC_STAT_AREA);
      keep[static_cast<std::size_t>(part)] = around - own < own;
    }
  }
  cv::Mat1b kept(roi.size(), static_cast<unsigned char>(0));
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      const int part = parts(y, x);
      kept(y, x) = part > 0 && part < n && keep[static_cast<std::size_t>(part)] ? 255 : 0;
    }
  const cv::Mat1f tapered = stroke_taper(kept, taper);
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      if (!kept(y, x)) continue;
      const double gx = dx.at<short>(y, x) / unit, gy = dy.at<short>(y, x) / unit;
      const double g = std::sqrt(gx * gx + gy * gy);
      // From 0.7 at the weakest traced edge to 0.92 at three times the strong threshold:
      // trace paint is nearly opaque, and a weak edge is a lighter stroke, not a grey smear.
      const double t = std::clamp((g - style.weak) / (3.0 * style.strong - style.weak), 0.0, 1.0);
      opacity(roi.y + y, roi.x + x) = static_cast<float>(std::min(0.97, strength * (0.7 + 0.22 * t)));
      weight(roi.y + y, roi.x + x) =
          static_cast<float>(tapered(y, x) * (weakest_weight + (strongest_weight - weakest_weight) * t));
    }
}

// The trace lines' opacity (0 off a line) and, in `weight`, their strokes' weight.  `taper`:
// working pixels over which a stroke comes to its point.
cv::Mat1f trace_lines(const cv::Mat1f& L, double scale, const std::vector<cv::Rect>& faces, double strength,
                      double taper, cv::Mat1f& weight) {
  const double side = std::sqrt(static_cast<double>(L.total()));
  cv::Mat1f opacity(L.size(), 0.0f);
  weight = cv::Mat1f(L.size(), 1.0f);
  // The thresholds are per full-size pixel, as the photo's edges are judged (paint_metrics,
  // at sigma = 2 full-size pixels).  On a working copy `scale` times smaller, smoothed at
  // sigma = max(2 / scale, 1) working pixels, i.e. max(2, scale) full-size ones, a sharp
  // edge's peak gradient per working pixel is 2 scale / max(2, scale) = min(scale, 2) times
  // its gradient per full-size pixel there.  (Without this, a photo of twice the working
  // copy's side or more traced edges half as strong as it should: a retina's faint vessels.)
  const double g = std::clamp(scale, 1.0, 2.0);
  const TraceStyle everywhere{std::max(1.0, 2.0 / scale), weak_edge * g, strong_edge * g,
                              std::max(5, static_cast<int>(std::lround(min_trace_fraction * side)))};
  trace_edges(L, cv::Rect(0, 0, L.cols, L.rows), everywhere, strength, taper, opacity, weight);
  // A face is drawn finer: its features are small and soft-edged (an eye is a few percent of
  // the face), and they are what makes it read.  Half the smoothing, half the thresholds,
  // strokes down to a twelfth of the face.
  for (const cv::Rect& face : faces) {
    const cv::Rect roi = face & cv::Rect(0, 0, L.cols, L.rows);
    if (roi.width < 8 || roi.height < 8) continue;
    const TraceStyle fine{std::max(0.7, 1.0 / scale), 0.5 * weak_edge * g, 0.5 * strong_edge * g,
                          std::max(3, roi.width / 12)};
    cv::Mat1f face_opacity(L.size(), 0.0f), face_weight(L.size(), 1.0f);
    trace_edges(L, roi, fine, strength, taper, face_opacity, face_weight);
    face_weight.copyTo(weight, face_opacity > opacity);
    opacity = cv::max(opacity, face_opacity);
  }
  return opacity;
}

// The traced pixels as smooth strokes.  Canny's edges lie on the pixel grid and follow the
// photo's noise, and a line drawn through them wobbles by a fraction of a working pixel, which
// the full-size drawing magnifies by the scale (a blind glazier: "wobbly" trace lines).  Each
// traced line is followed as a chain of its pixels (the contour OpenCV walks round a line
// one pixel wide passes along it and back), the chain is smoothed by a Gaussian of
// stroke_sigma working pixels along it (a painter's hand: the stroke holds its course over a
// few pixels), and the distance to the nearest stroke, with that stroke's opacity and weight
// there, is measured exactly within half the `widest` stroke's width (working pixels) and
// three pixels more; farther, there is no line.
constexpr double stroke_sigma = 2.0;

void draw_strokes(const cv::Mat1f& opacity, const cv::Mat1f& weight, double widest, Grisaille& g) {
  const cv::Size size = opacity.size();
  g.line_distance = cv::Mat1f(size, 1e6f);
  g.line_opacity = cv::Mat1f(size, 0.0f);
  g.line_weight = cv::Mat1f(size, 1.0f);
  cv::Mat1b traced;
  cv::compare(opacity, 0.0, traced, cv::CMP_GT);
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(traced, chains, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  const int band = static_cast<int>(std::ceil(widest / 2)) + 3;
  // One segment of a stroke, from a to b, with the stroke's opacity and weight at each end.
  auto segment = [&](cv::Point2d a, cv::Point2d b, float oa, float ob, float wa, float wb) {
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x))) - band);
    const int x1 = std::min(size.width - 1, static_cast<int>(std::ceil(std::max(a.x, b.x))) + band);
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y))) - band);
    const int y1 = std::min(size.height - 1, static_cast<int>(std::ceil(std::max(a.y, b.y))) + band);
    const cv::Point2d ab = b - a;
    const double len2 = ab.dot(ab);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const cv::Point2d ap(x - a.x, y - a.y);
        const double t = len2 > 0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
        const cv::Point2d off = ap - t * ab;
        const auto d = static_cast<float>(std::sqrt(off.dot(off)));
        if (d >= g.line_distance(y, x)) continue;
        g.line_distance(y, x) = d;
        g.line_opacity(y, x) = static_cast<float>(oa + t * (ob - oa));
        g.line_weight(y, x) = static_cast<float>(wa + t * (wb - wa));
      }
  };
  for (const std::vector<cv::Point>& chain : chains) {
    const int n = static_cast<int>(chain.size());
    // A closed walk round the line: smoothed as a loop, and less on a short one, so that a
    // small ring (a pupil, a star, radius about n / 2 pi) keeps most of its size.
    const double sigma = std::min(stroke_sigma, n / 12.0);
    const int r = static_cast<int>(std::ceil(3 * sigma));
    std::vector<double> kernel(static_cast<std::size_t>(2 * r + 1));
    double total = 0;
    for (int k = -r; k <= r; ++k) total += kernel[static_cast<std::size_t>(k + r)] = sigma > 0 ? std::exp(-0.5 * k * k / (sigma * sigma)) : 1.0;
    std::vector<cv::Point2d> p(static_cast<std::size_t>(n));
    std::vector<float> o(p.size()), w(p.size());
    for (int i = 0; i < n; ++i) {
      cv::Point2d sum(0, 0);
      for (int k = -r; k <= r; ++k) {
        const cv::Point& q = chain[static_cast<std::size_t>(((i + k) % n + n) % n)];
        sum += kernel[static_cast<std::size_t>(k + r)] * cv::Point2d(q.x, q.y);
      }
      p[static_cast<std::size_t>(i)] = sum / total;
      const cv::Point& at = chain[static_cast<std::size_t>(i)];
      o[static_cast<std::size_t>(i)] = opacity(at);
      w[static_cast<std::size_t>(i)] = weight(at);
    }
    // A walk of three points or more closes on itself; one of two is a single segment, one
    // of a point a dot.
    const int segments = n > 2 ? n : std::max(1, n - 1);
    for (int i = 0; i < segments; ++i) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>((i + 1) % n);
      segment(p[a], p[b], o[a], o[b], w[a], w[b]);
    }
  }
}

// A small dark form inside a piece (a pupil, a nostril, a ladybird's spot, a button), too
// small to be cut, is filled with trace paint, as a painter fills it, not only outlined: where
// the photo (smoothed at about a working pixel) is dark, L* under fill_dark, and at least
// fill_contrast below the lit part of its piece, in a part of at least min_feature pixels and
// at most a fifth of the mean piece and a third of its own piece (larger dark parts are the
// piece's shading, for the matt, or glass of their own).  The fill is nearly opaque (0.9 per
// unit of strength, at most 0.95), anti-aliased by a Gaussian of 0.7 working pixels.
constexpr double fill_dark = 30.0, fill_contrast = 30.0;

// `reference` and `piece_area` are per piece (by label): the lit part's L* and the pixels.
void fill_small_dark_forms(const WindowPlan& plan, const cv::Mat1f& L, const std::vector<float>& reference,
                           const std::vector<std::size_t>& piece_area, double strength, cv::Mat1f& matting) {
  const int n = static_cast<int>(plan.pieces.size());
  if (n <= 1) return;
  cv::Mat1f soft;
  cv::GaussianBlur(L, soft, cv::Size(), 1.0, 1.0, cv::BORDER_REPLICATE);
  cv::Mat1b dark(L.size(), static_cast<unsigned char>(0));
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      const int l = plan.labels(y, x);
      if (l <= 0 || l >= n) continue;
      dark(y, x) = soft(y, x) < fill_dark && reference[static_cast<std::size_t>(l)] - soft(y, x) >= fill_contrast ? 255 : 0;
    }
  const double mean_piece = static_cast<double>(L.total()) / (n - 1);
  cv::Mat1i parts;
  cv::Mat stats, centroids;
  const int count = cv::connectedComponentsWithStats(dark, parts, stats, centroids, 8, CV_32S);
  std::vector<int> piece_of(static_cast<std::size_t>(std::max(count, 1)), -1); // -1: over several pieces
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      const int k = parts(y, x);
      if (k <= 0) continue;
      int& p = piece_of[static_cast<std::size_t>(k)];
      const int l = plan.labels(y, x);
      p = p == -1 || p == l ? l : 0;
    }
  std::vector<char> filled(piece_of.size(), 0); // filled[0], the background, stays 0
  bool any = false;
  for (int k = 1; k < count; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA), l = piece_of[static_cast<std::size_t>(k)];
    filled[static_cast<std::size_t>(k)] = l > 0 && area >= min_feature && area <= 0.2 * mean_piece &&
                                          3.0 * area <= static_cast<double>(piece_area[static_cast<std::size_t>(l)]);
    any = any || filled[static_cast<std::size_t>(k)];
  }
  if (!any) return;
  cv::Mat1f fill(L.size(), 0.0f);
  const auto opacity = static_cast<float>(std::min(0.95, 0.9 * strength));
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x)
      if (filled[static_cast<std::size_t>(parts(y, x))]) fill(y, x) = opacity;
  cv::GaussianBlur(fill, fill, cv::Size(), 0.7, 0.7, cv::BORDER_REPLICATE);
  matting = cv::max(matting, fill);
}

} // namespace

Grisaille design_grisaille(const WindowPlan& plan, const WorkingCopy& wc, const std::vector<cv::Rect>& faces,
                            double strength) {
  Grisaille g;
  if (!(strength > 0)) return g;
  g.on = true;
  // Trace lines a little over half the came's width, as painters trace finer than the lead.
  g.line_width = std::max(1.5, 0.6 * plan.lead_width);
  const cv::Mat1f L = lightness(wc);
  // A stroke comes to its point over three of its widths.
  cv::Mat1f edge_weight;
  const cv::Mat1f edge_opacity = trace_lines(L, plan.scale, faces, strength, 3.0 * g.line_width / plan.scale, edge_weight);

  draw_strokes(edge_opacity, edge_weight, max_line_weight * g.line_width / plan.scale, g);

  // Matting: where the photo, softly blurred, is darker than the lit part of its piece (the
  // piece's 80th percentile of lightness), a wash that lets through what the photo shows
  // there, Y / Y_ref, at most matting_cap per unit of strength.
  const double side = std::sqrt(static_cast<double>(L.total()));
  cv::Mat1f soft;
  const double sigma = std::max(1.0, 0.004 * side);
  cv::GaussianBlur(L, soft, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  const int n = static_cast<int>(plan.pieces.size());
  std::vector<std::vector<float>> values(static_cast<std::size_t>(std::max(n, 1)));
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      const int l = plan.labels(y, x);
      if (l > 0 && l < n) values[l].push_back(soft(y, x));
    }
  std::vector<float> reference(values.size(), 100.0f);
  std::vector<std::size_t> piece_area(values.size(), 0);
  for (std::size_t l = 1; l < values.size(); ++l) {
    auto& v = values[l];
    piece_area[l] = v.size();
    if (v.empty()) continue;
    auto at = v.begin() + static_cast<std::ptrdiff_t>(0.8 * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), at, v.end());
    reference[l] = *at;
  }
  const double cap = std::min(0.9, matting_cap * strength);
  g.matting.create(L.size());
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      const int l = plan.labels(y, x);
      const double ref = l > 0 && l < n ? reference[l] : 100.0;
      const double ratio = (soft(y, x) + 16.0) / (ref + 16.0); // Y ~ ((L* + 16) / 116)^3
      const double shade = 1.0 - std::min(1.0, ratio * ratio * ratio);
      g.matting(y, x) = static_cast<float>(std::min(cap, 0.5 * strength * shade));
    }
  // The wash is brushed on: soft at its edges, never a hard step at a piece's boundary.
  cv::GaussianBlur(g.matting, g.matting, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  fill_small_dark_forms(plan, L, reference, piece_area, strength, g.matting);
  return g;
}

std::vector<double> paint_transmission(const WindowPlan& plan, const Grisaille& g) {
  const std::size_t n = plan.pieces.size();
  std::vector<double> sum(n, 0.0), count(n, 0.0);
  if (!g.on) return std::vector<double>(n, 1.0);
  const double s = plan.scale;
  for (int y = 0; y < plan.labels.rows; ++y)
    for (int x = 0; x < plan.labels.cols; ++x) {
      const int l = plan.labels(y, x);
      const double inside = plan.boundary(y, x) * s;
      if (l <= 0 || static_cast<std::size_t>(l) >= n || inside < plan.lead_width / 2) continue;
      const float p = paint_at(g, [inside] { return inside; }, plan.lead_width, s, [&](const cv::Mat1f& m) { return m(y, x); });
      sum[l] += 1.0 - p;
      count[l] += 1.0;
    }
  for (std::size_t l = 0; l < n; ++l) sum[l] = count[l] > 0 ? sum[l] / count[l] : 1.0;
  return sum;
}

} // namespace vitrail::seg
