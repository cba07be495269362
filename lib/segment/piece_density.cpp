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

// Inside a subject (subject.hpp) the density is held to at most 4, pieces a quarter of the
// mean: a piece smaller than that does not survive Mould's disc and the lead's share (the
// smallest piece is a twelfth of the mean, and the disc takes a came's width all round).  The
// steep field gives a small, contrasty subject on a plain photo thirty times the mean density,
// hundreds of seeds and regions, which the disc then wiped out: a kite of four hues on 1% of a
// sky became two pieces of sky-blue glass, where an even density kept its four panes.  (Held
// to 4 over the whole photo, the field lost the detail correlation of busy photos, a footballer
// before a crowd, and the contours of a painting; raised to at least four pieces per subject,
// it gave the footballer's shirt pieces that the crowd then lacked.)  `d` has mean 1 and is
// normalised again afterwards.
// Only small subjects are held (at most 5% of the frame each): a larger one (a baboon's nose)
// has pieces to spare, and holding it cost the painting-like photos their contours.
void hold_subjects_to_piece_bounds(cv::Mat1f& d, const Subject& subject) {
  if (subject.areas.empty()) return;
  std::vector<char> small(subject.areas.size() + 1, 0);
  for (std::size_t k = 0; k < subject.areas.size(); ++k) small[k + 1] = subject.areas[k] <= 0.05 * static_cast<double>(d.total());
  for (int y = 0; y < d.rows; ++y)
    for (int x = 0; x < d.cols; ++x)
      if (small[static_cast<std::size_t>(subject.parts(y, x))]) d(y, x) = std::min(4.0f, d(y, x));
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
  d = normalised(d);
  hold_subjects_to_piece_bounds(d, subject);
  return normalised(d);
}

} // namespace vitrail::seg
