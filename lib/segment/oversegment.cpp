#include "segment/tiling.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::seg {

cv::Mat1i oversegment(const WorkingCopy& wc, int count) {
  const int W = wc.lab.cols, H = wc.lab.rows;
  const double step = std::max(3.0, std::sqrt(static_cast<double>(W) * H / std::max(1, count)));
  const int nx = std::max(1, static_cast<int>(std::lround(W / step)));
  const int ny = std::max(1, static_cast<int>(std::lround(H / step)));
  cv::Mat1i markers(H, W, 0);
  const cv::Mat1f grad = wc.grad;
  // Seeds on a grid, each moved to the gradient minimum of its neighbourhood (as SLIC
  // does) so that no seed sits on an edge.
  const int jitter = std::max(1, static_cast<int>(step / 4));
  int id = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int cx = std::min(W - 1, static_cast<int>((i + 0.5) * W / nx));
      const int cy = std::min(H - 1, static_cast<int>((j + 0.5) * H / ny));
      int bx = cx, by = cy;
      float best = grad(cy, cx);
      for (int y = std::max(0, cy - jitter); y <= std::min(H - 1, cy + jitter); ++y)
        for (int x = std::max(0, cx - jitter); x <= std::min(W - 1, cx + jitter); ++x)
          if (grad(y, x) < best) best = grad(y, x), bx = x, by = y;
      markers(by, bx) = ++id;
    }
  cv::Mat bgr;
  cv::cvtColor(wc.simplified, bgr, cv::COLOR_RGB2BGR);
  cv::watershed(bgr, markers);

  // Watershed leaves boundary pixels (-1), the outer frame among them: give each one the
  // label of the 4-neighbour closest in colour, sweeping until none is left.
  const cv::Mat3f lab = wc.lab;
  for (bool left = true; left;) {
    left = false;
    cv::Mat1i next = markers.clone();
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (markers(y, x) > 0) continue;
        const cv::Vec3f p = lab(y, x);
        int best = -1;
        float best_d = 1e30f;
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int qx = x + dx[k], qy = y + dy[k];
          if (qx < 0 || qy < 0 || qx >= W || qy >= H || markers(qy, qx) <= 0) continue;
          const cv::Vec3f d = lab(qy, qx) - p;
          const float dd = d.dot(d);
          if (dd < best_d) best_d = dd, best = markers(qy, qx);
        }
        if (best > 0) next(y, x) = best;
        else left = true;
      }
    markers = next;
  }
  return markers;
}

} // namespace vitrail::seg
