#include "segment/tiling.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::seg {

cv::Mat1i oversegment(const WorkingCopy& wc, int count, const cv::Mat1f& density) {
  const int W = wc.lab.cols, H = wc.lab.rows;
  const double step = std::max(3.0, std::sqrt(static_cast<double>(W) * H / std::max(1, count)));
  cv::Mat1i markers(H, W, 0);
  const cv::Mat1f grad = wc.grad;
  // Seeds spread by error diffusion (Floyd-Steinberg, serpentine) over cells of half a step:
  // a cell expects density * (cell / step)^2 seeds, so the seeds are as dense as the pieces
  // should be and evenly spaced at any density.  Each seed sits at the gradient minimum of its
  // cell (as SLIC moves its seeds), so that none starts on an edge.
  const int cell = std::max(2, static_cast<int>(step / 2));
  const int nx = (W + cell - 1) / cell, ny = (H + cell - 1) / cell;
  std::vector<double> expect(static_cast<std::size_t>(nx) * ny, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const cv::Rect r(i * cell, j * cell, std::min(cell, W - i * cell), std::min(cell, H - j * cell));
      const double d = density.empty() ? 1.0 : cv::mean(density(r))[0];
      expect[static_cast<std::size_t>(j) * nx + i] = d * r.area() / (step * step);
    }
  int id = 0;
  for (int j = 0; j < ny; ++j) {
    const bool rtl = j % 2 == 1;
    for (int k = 0; k < nx; ++k) {
      const int i = rtl ? nx - 1 - k : k;
      const double e = expect[static_cast<std::size_t>(j) * nx + i];
      const double put = e >= 0.5 ? 1.0 : 0.0;
      const double err = e - put;
      const int fwd = rtl ? -1 : 1;
      auto spread = [&](int di, int dj, double w) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && a < nx && b < ny) expect[static_cast<std::size_t>(b) * nx + a] += err * w;
      };
      spread(fwd, 0, 7.0 / 16), spread(-fwd, 1, 3.0 / 16), spread(0, 1, 5.0 / 16), spread(fwd, 1, 1.0 / 16);
      if (put == 0.0) continue;
      int bx = std::min(W - 1, i * cell + cell / 2), by = std::min(H - 1, j * cell + cell / 2);
      float best = grad(by, bx);
      for (int y = j * cell; y < std::min(H, (j + 1) * cell); ++y)
        for (int x = i * cell; x < std::min(W, (i + 1) * cell); ++x)
          if (grad(y, x) < best) best = grad(y, x), bx = x, by = y;
      markers(by, bx) = ++id;
    }
  }
  if (id == 0) markers(H / 2, W / 2) = ++id;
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
