#include "segment/piece_density.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::seg {
namespace {

// A field divided by its mean (flat 1 when it has none).
cv::Mat1f normalised(const cv::Mat1f& f) {
  const double m = cv::mean(f)[0];
  cv::Mat1f out(f.size(), 1.0f);
  if (m > 1e-12) f.convertTo(out, CV_32F, 1.0 / m);
  return out;
}

// Lightness detail at the scale of pieces.
cv::Mat1f form_detail(const WorkingCopy& wc) {
  cv::Mat1f L;
  cv::extractChannel(wc.photo_lab, L, 0);
  const double sigma = 0.01 * std::max(L.cols, L.rows);
  cv::GaussianBlur(L, L, cv::Size(0, 0), std::max(0.5, sigma));
  cv::Mat1f gx, gy, mag;
  cv::Sobel(L, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(L, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(gx, gy, mag);
  const double spread = 0.02 * std::max(L.cols, L.rows);
  cv::GaussianBlur(mag, mag, cv::Size(0, 0), std::max(0.5, spread), 0, cv::BORDER_REPLICATE);
  return normalised(mag);
}

// Where the photo is plain on its plainer side (plain_side_detail under 0.7 Delta E per pixel;
// from 0.7 to 2.1 the detail comes back), the ground's density.  The detail of an edge is
// spread over 2% of the frame, and cut the plain ground beside every lone edge (water beside
// a fish, a sky beside a horizon, a leaf on its ground) into a ring of small pieces, where a
// glazier runs one lead along the edge and cuts the sheets on either side as large as the
// rest (issue 28, item 4).  A texture (a crowd, foliage, fur) is busy on every side and keeps
// its detail.  Not inside a subject, whose own plain panes (a kite's four) are what it is made
// of.  (Tuned on the 16 sample photos with the synthetic fish and kite: at 1 Delta E the
// footballer before a crowd fell to a detail correlation of 0.40, at 0.5 a joint of five
// cames appeared on a synthetic photo.)
void keep_plain_ground_even(cv::Mat1f& d, const WorkingCopy& wc, const Subject& subject, float ground) {
  constexpr float plain_below = 0.7f;
  const cv::Mat1f plain = plain_side_detail(wc);
  cv::Mat1b inside(d.size(), static_cast<unsigned char>(0));
  if (!subject.parts.empty()) {
    cv::compare(subject.parts, 0, inside, cv::CMP_GT);
    cv::dilate(inside, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  }
  for (int y = 0; y < d.rows; ++y)
    for (int x = 0; x < d.cols; ++x) {
      if (inside(y, x)) continue;
      const float busy = std::clamp((plain(y, x) - plain_below) / (2.0f * plain_below), 0.0f, 1.0f);
      d(y, x) = ground + busy * (d(y, x) - ground);
    }
}

// Inside a subject (subject.hpp) and within 1.5% of the frame round it, the density is held to
// at most 4, pieces a quarter of the mean: a piece smaller than that does not survive Mould's
// disc and the lead's share (the smallest piece is a twelfth of the mean, and the disc takes a
// came's width all round).  The steep field gives a small, contrasty subject on a plain photo
// thirty times the mean density, hundreds of seeds and regions, which the disc then wiped out:
// a kite of four hues on 1% of a sky became two pieces of sky-blue glass, where an even
// density kept its four panes.  The subject's parts come from a grid of cells and miss its
// edges by up to a cell; with the ground beside it even (keep_plain_ground_even), those edges
// alone kept the steep density and the kite was lost again, so the hold reaches 1.5% beyond.
// (Held to 4 over the whole photo, the field lost the detail correlation of busy photos, a
// footballer before a crowd, and the contours of a painting; raised to at least four pieces
// per subject, it gave the footballer's shirt pieces that the crowd then lacked.)
// Only small subjects are held (at most 5% of the frame each): a larger one (a baboon's nose)
// has pieces to spare, and holding it cost the painting-like photos their contours.  The
// bound holds for the field as it is used, normalised: clamped and normalised again until it
// stays (the even ground's small density would otherwise lift the subject again).
cv::Mat1f hold_subjects_to_piece_bounds(cv::Mat1f d, const Subject& subject) {
  constexpr float most = 4.0f;
  d = normalised(d);
  if (subject.areas.empty()) return d;
  cv::Mat1b held(d.size(), static_cast<unsigned char>(0));
  for (int y = 0; y < d.rows; ++y)
    for (int x = 0; x < d.cols; ++x) {
      const int k = subject.parts(y, x);
      held(y, x) = k > 0 && subject.areas[static_cast<std::size_t>(k - 1)] <= 0.05 * static_cast<double>(d.total()) ? 255 : 0;
    }
  const int r = std::max(1, static_cast<int>(std::lround(0.015 * std::max(d.cols, d.rows))));
  cv::dilate(held, held, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  for (int round = 0; round < 12; ++round) {
    bool clamped = false;
    for (int y = 0; y < d.rows; ++y)
      for (int x = 0; x < d.cols; ++x)
        if (held(y, x) && d(y, x) > most * 1.001f) d(y, x) = most, clamped = true;
    if (!clamped) break;
    d = normalised(d);
  }
  return d;
}

} // namespace

cv::Mat1f piece_density(const WorkingCopy& wc, const std::vector<cv::Rect>& faces, const Subject& subject, double focus) {
  const cv::Size size = wc.rgb8.size();
  if (focus <= 0) return cv::Mat1f(size, 1.0f);
  cv::Mat1f raw = form_detail(wc);
  // Round a face: the head, about twice the detector's box, at least as detailed as a busy
  // part of the photo (1.5 times the mean detail at its centre).
  for (const cv::Rect& f : faces) {
    const double cx = f.x + 0.5 * f.width, cy = f.y + 0.55 * f.height;
    const double rx = 1.0 * f.width, ry = 1.1 * f.height;
    for (int y = std::max(0, static_cast<int>(cy - ry)); y < std::min(size.height, static_cast<int>(cy + ry) + 1); ++y)
      for (int x = std::max(0, static_cast<int>(cx - rx)); x < std::min(size.width, static_cast<int>(cx + rx) + 1); ++x) {
        const auto dx = static_cast<float>((x - cx) / rx), dy = static_cast<float>((y - cy) / ry);
        const float r2 = dx * dx + dy * dy;
        if (r2 < 1.0f) raw(y, x) = std::max(raw(y, x), 1.5f * (1.0f - r2 * r2));
      }
  }
  // Detail from half to twice the mean, raised to the 5th power at focus 1: a steep contrast,
  // since the tiling realises a density only roughly (colour decides where the boundaries go)
  // and a gentle one was lost in that noise (measured on the 16 sample photos, its tuning set: the rank
  // correlation of pieces to detail fell below 0.5 on busy photos).  The pieces' sizes stay
  // bounded by the tiling itself: no smaller than the minimum piece, no larger than six mean
  // pieces.
  const float lo = 0.5f, hi = 2.0f;
  const float gamma = static_cast<float>(5.0 * focus);
  cv::Mat1f d(size);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) d(y, x) = std::pow(std::clamp(raw(y, x), lo, hi), gamma);
  keep_plain_ground_even(d, wc, subject, std::pow(lo, gamma));
  return hold_subjects_to_piece_bounds(d, subject);
}

cv::Mat1f plain_side_detail(const WorkingCopy& wc) {
  cv::Mat1f g;
  wc.grad.convertTo(g, CV_32F);
  const int r = std::max(2, static_cast<int>(std::lround(0.012 * std::max(g.cols, g.rows))));
  cv::Mat1f mean;
  cv::blur(g, mean, cv::Size(r, r), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  // The four r-by-r windows that have the pixel at a corner are centred half a window off it.
  const int h = r / 2;
  cv::Mat1f out(g.size());
  for (int y = 0; y < g.rows; ++y) {
    const int y0 = std::max(0, y - h), y1 = std::min(g.rows - 1, y + h);
    for (int x = 0; x < g.cols; ++x) {
      const int x0 = std::max(0, x - h), x1 = std::min(g.cols - 1, x + h);
      out(y, x) = std::min(std::min(mean(y0, x0), mean(y0, x1)), std::min(mean(y1, x0), mean(y1, x1)));
    }
  }
  return out;
}

} // namespace vitrail::seg
