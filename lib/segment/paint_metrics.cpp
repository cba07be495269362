#include "segment/paint_metrics.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace vitrail {

Json paint_metrics(const Photo& photo, const MapSource& map, double lead_width) {
  const int W = map.width(), H = map.height();
  const cv::Mat rgb8(photo.height, photo.width, CV_8UC3, const_cast<std::uint8_t*>(photo.rgb.data()));
  cv::Mat rgb, lab;
  rgb8.convertTo(rgb, CV_32F, 1.0 / 255.0);
  cv::cvtColor(rgb, lab, cv::COLOR_RGB2Lab);
  cv::Mat1f L;
  cv::extractChannel(lab, L, 0);
  cv::GaussianBlur(L, L, cv::Size(0, 0), 2.0);
  // Derivatives in tenths of an L* unit per pixel (a 3x3 Sobel is 8 times the gradient).
  cv::Mat dx, dy, edges;
  cv::Sobel(L, dx, CV_16S, 1, 0, 3, 10.0 / 8.0);
  cv::Sobel(L, dy, CV_16S, 0, 1, 3, 10.0 / 8.0);
  cv::Canny(dx, dy, edges, 20, 50, true);

  const cv::Mat1f cov(H, W, const_cast<float*>(map.planes.plane(ch_a)));
  const cv::Mat1f paint(H, W, const_cast<float*>(map.planes.plane(ch_paint)));
  cv::Mat1b not_lead, not_painted, not_edge;
  cv::compare(cov, 0.5, not_lead, cv::CMP_GE);
  cv::compare(paint, 0.25, not_painted, cv::CMP_LT);
  cv::compare(edges, 0, not_edge, cv::CMP_EQ);
  cv::Mat1f to_lead, to_paint, to_edge;
  cv::distanceTransform(not_lead, to_lead, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(not_painted, to_paint, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(not_edge, to_edge, cv::DIST_L2, cv::DIST_MASK_PRECISE);

  double paint_sum = 0;
  long long glass = 0, far_edges = 0, recalled = 0, far_painted = 0, precise = 0;
  const float far = static_cast<float>(2.0 * lead_width);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (not_lead(y, x)) paint_sum += paint(y, x), ++glass;
      if (!(to_lead(y, x) > far)) continue;
      if (!not_edge(y, x)) ++far_edges, recalled += to_paint(y, x) <= 2.0f;
      if (!not_painted(y, x)) ++far_painted, precise += to_edge(y, x) <= 3.0f;
    }
  Json j = Json::object();
  j.set("mean_paint", glass ? paint_sum / static_cast<double>(glass) : 0.0);
  j.set("far_edge_px", far_edges);
  if (far_edges) j.set("edge_recall", static_cast<double>(recalled) / static_cast<double>(far_edges));
  else j.set("edge_recall", Json());
  if (far_painted) j.set("paint_precision", static_cast<double>(precise) / static_cast<double>(far_painted));
  else j.set("paint_precision", Json());
  return j;
}

} // namespace vitrail
