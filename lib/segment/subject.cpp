#include "segment/subject.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace vitrail::seg {
namespace {

struct Cell {
  float L, a, b; // mean CIELAB of the cell
  float x, y;    // its centre, in units of the longer side
};

float dist2(const Cell& p, const Cell& q) {
  const float dL = p.L - q.L, da = p.a - q.a, db = p.b - q.b;
  return dL * dL + da * da + db * db;
}

} // namespace

Subject find_subject(const WorkingCopy& wc, double min_fraction, double max_fraction, double min_contrast) {
  Subject out;
  const cv::Size size = wc.photo_lab.size();
  out.parts = cv::Mat1i(size, 0);
  if (size.area() == 0) return out;
  // The grid: 48 cells along the longer side, each the photo's mean colour there (a cell is
  // 2% of the side: a subject of 0.2% of the frame covers three or more).
  const int longer = std::max(size.width, size.height);
  const double cell_px = std::max(1.0, longer / 48.0);
  const int gw = std::max(1, static_cast<int>(std::lround(size.width / cell_px)));
  const int gh = std::max(1, static_cast<int>(std::lround(size.height / cell_px)));
  cv::Mat grid;
  cv::resize(wc.photo_lab, grid, cv::Size(gw, gh), 0, 0, cv::INTER_AREA);
  const int n = gw * gh;
  std::vector<Cell> cells(static_cast<std::size_t>(n));
  const float unit = 1.0f / static_cast<float>(std::max(gw, gh));
  for (int y = 0; y < gh; ++y)
    for (int x = 0; x < gw; ++x) {
      const cv::Vec3f c = grid.at<cv::Vec3f>(y, x);
      cells[static_cast<std::size_t>(y * gw + x)] = {c[0], c[1], c[2], (static_cast<float>(x) + 0.5f) * unit, (static_cast<float>(y) + 0.5f) * unit};
    }
  // Uniqueness: the mean squared colour distance to the cells nearby (sigma a quarter of the
  // longer side); distribution: how far the cells of a like colour (sigma 20 Delta E) lie from
  // their centre.  A subject is unique and compact; a sky or a ground is neither.  Each pair
  // is visited once, and the spatial weight depends only on the cells' offset (a table).
  constexpr float sigma_p = 0.25f, sigma_c = 20.0f;
  std::vector<float> near(static_cast<std::size_t>(gw * gh));
  for (int dy = 0; dy < gh; ++dy)
    for (int dx = 0; dx < gw; ++dx) {
      const float ox = static_cast<float>(dx) * unit, oy = static_cast<float>(dy) * unit;
      near[static_cast<std::size_t>(dy * gw + dx)] = std::exp(-(ox * ox + oy * oy) / (2 * sigma_p * sigma_p));
    }
  std::vector<double> wu(cells.size(), 0.0), su(cells.size(), 0.0), wv(cells.size(), 0.0), mx(cells.size(), 0.0),
      my(cells.size(), 0.0), mxx(cells.size(), 0.0);
  const float colour_k = 1.0f / (2 * sigma_c * sigma_c);
  for (int i = 0; i < n; ++i) {
    const Cell& ci = cells[static_cast<std::size_t>(i)];
    const int xi = i % gw, yi = i / gw;
    for (int j = i; j < n; ++j) {
      const Cell& cj = cells[static_cast<std::size_t>(j)];
      const float dc2 = dist2(ci, cj);
      const double w = near[static_cast<std::size_t>(std::abs(j / gw - yi) * gw + std::abs(j % gw - xi))];
      const double v = std::exp(-dc2 * colour_k);
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      wu[a] += w, su[a] += w * dc2, wv[a] += v, mx[a] += v * cj.x, my[a] += v * cj.y, mxx[a] += v * (cj.x * cj.x + cj.y * cj.y);
      if (j == i) continue;
      wu[b] += w, su[b] += w * dc2, wv[b] += v, mx[b] += v * ci.x, my[b] += v * ci.y, mxx[b] += v * (ci.x * ci.x + ci.y * ci.y);
    }
  }
  std::vector<float> unique(cells.size()), spread(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    unique[k] = static_cast<float>(su[k] / wu[k]);
    const double ux = mx[k] / wv[k], uy = my[k] / wv[k];
    spread[k] = static_cast<float>(std::max(0.0, mxx[k] / wv[k] - ux * ux - uy * uy));
  }
  const float umax = std::max(1e-6f, *std::max_element(unique.begin(), unique.end()));
  const float dmax = std::max(1e-9f, *std::max_element(spread.begin(), spread.end()));
  cv::Mat1f sal(gh, gw);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // Far enough from its surroundings in absolute terms too: a photo with nothing that
    // stands out (a plain wall, a texture all over) has no subject, however its cells rank.
    const bool contrast = std::sqrt(unique[k]) >= min_contrast;
    sal(i / gw, i % gw) = contrast ? (unique[k] / umax) * std::exp(-3.0f * spread[k] / dmax) : 0.0f;
  }
  double smax = 0;
  cv::minMaxLoc(sal, nullptr, &smax);
  if (smax <= 0) return out;
  // Each pixel takes the saliency of the cells round it, interpolated: the density that this
  // mask holds is smooth at the scale of pieces, and a finer edge (Perazzi's colour-guided
  // upsampling, 25 cells a pixel) cost a tenth of a second for nothing seen in the window.
  cv::Mat1f pix;
  cv::resize(sal, pix, size, 0, 0, cv::INTER_LINEAR);
  // The subject: well above the frame's mean saliency and at least a third of the most salient.
  const double mean = cv::mean(pix)[0];
  const double threshold = std::max(0.25 * smax, 2.5 * mean);
  cv::Mat1b mask;
  cv::compare(pix, threshold, mask, cv::CMP_GE);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  cv::Mat labels, stats, centroids;
  const int parts = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double frame_area = static_cast<double>(size.area());
  std::vector<int> keep(static_cast<std::size_t>(parts), 0);
  double kept = 0;
  for (int k = 1; k < parts; ++k) {
    const double a = stats.at<int>(k, cv::CC_STAT_AREA);
    if (a < min_fraction * frame_area) continue;
    kept += a;
    out.areas.push_back(a);
    keep[static_cast<std::size_t>(k)] = static_cast<int>(out.areas.size());
    out.boxes.emplace_back(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                           stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
  }
  if (kept > max_fraction * frame_area) {
    out.boxes.clear(), out.areas.clear();
    return out;
  }
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      if (const int k = keep[static_cast<std::size_t>(labels.at<int>(y, x))]; k > 0) out.parts(y, x) = k;
  out.area_fraction = kept / frame_area;
  return out;
}

} // namespace vitrail::seg
