#include "segment/tiling.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include <cmath>
#include <mutex>

namespace vitrail::seg {

cv::Mat simplify_photo(const cv::Mat& rgb8) {
  // Domain-transform recursive filter (Gastal & Oliveira 2011): flattens texture and
  // noise in linear time while keeping the contours that the lead must follow.  The spatial
  // extent scales with the working copy, so a photo simplifies alike at any resolution.
  const double side = std::sqrt(static_cast<double>(rgb8.total()));
  cv::Mat out;
  cv::ximgproc::dtFilter(rgb8, rgb8, out, 0.02 * side, 40.0, cv::ximgproc::DTF_RF, 3);
  return out;
}

static cv::Mat lab_of(const cv::Mat& rgb8) {
  // OpenCV 4.6 builds its RGB->Lab tables on the first call, unguarded: two photos segmented
  // at once (--jobs) raced to build them (both allocated them, one set leaked: LSan found
  // 3.4 MB lost per run, and a thread could read a half-built table).  Build them once here,
  // before any concurrent call.
  static std::once_flag tables;
  std::call_once(tables, [] {
    const cv::Mat px(1, 1, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
    cv::Mat out;
    cv::cvtColor(px, out, cv::COLOR_RGB2Lab);
  });
  cv::Mat f, lab;
  rgb8.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::cvtColor(f, lab, cv::COLOR_RGB2Lab); // float input: sRGB-encoded, D65, L in [0, 100]
  return lab;
}

cv::Mat working_rgb(const Photo& photo, std::int64_t work_pixels) {
  const cv::Mat full(photo.height, photo.width, CV_8UC3, const_cast<std::uint8_t*>(photo.rgb.data()));
  const double pixels = static_cast<double>(photo.width) * photo.height;
  const double budget = static_cast<double>(work_pixels);
  const double k = pixels > budget ? std::sqrt(budget / pixels) : 1.0;
  cv::Mat out;
  if (k < 1.0) {
    const int w = std::max(8, static_cast<int>(std::lround(photo.width * k)));
    const int h = std::max(8, static_cast<int>(std::lround(photo.height * k)));
    cv::resize(full, out, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  } else {
    out = full.clone();
  }
  return out;
}

WorkingCopy make_working_copy(const Photo& photo, std::int64_t work_pixels) {
  return make_working_copy(working_rgb(photo, work_pixels), photo.width);
}

WorkingCopy make_working_copy(const cv::Mat& rgb8, int full_width) {
  WorkingCopy wc;
  wc.rgb8 = rgb8;
  wc.scale = static_cast<double>(full_width) / wc.rgb8.cols;
  wc.simplified = simplify_photo(wc.rgb8);
  wc.lab = lab_of(wc.simplified);
  wc.photo_lab = lab_of(wc.rgb8);

  // Colour gradient: Sobel per CIELAB channel, |grad| summed in quadrature; /8 turns the
  // 3x3 Sobel response into Delta E per pixel.
  cv::Mat ch[3];
  cv::split(wc.lab, ch);
  wc.grad = cv::Mat::zeros(wc.lab.size(), CV_32F);
  for (auto& c : ch) {
    cv::Mat gx, gy;
    cv::Sobel(c, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
    cv::Sobel(c, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
    wc.grad += gx.mul(gx) + gy.mul(gy);
  }
  cv::sqrt(wc.grad, wc.grad);
  return wc;
}

} // namespace vitrail::seg
