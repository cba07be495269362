#include "segment/window_plan.hpp"

#include "core/srgb.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace vitrail::seg {

void choose_glass(WindowPlan& plan, const WorkingCopy& wc, const Palette& palette,
                  std::uint64_t seed, double variation) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(plan.labels, &lo, &hi);
  const int n = static_cast<int>(hi);
  std::vector<cv::Vec3d> sum(static_cast<std::size_t>(n) + 1, cv::Vec3d(0, 0, 0));
  std::vector<cv::Vec3d> lin(static_cast<std::size_t>(n) + 1, cv::Vec3d(0, 0, 0));
  std::vector<double> count(static_cast<std::size_t>(n) + 1, 0);
  // sRGB decoding table for the 8-bit working photo.
  double decode[256];
  for (int k = 0; k < 256; ++k) decode[k] = srgb_to_linear(k / 255.0);
  const cv::Mat3f lab = wc.photo_lab;
  const cv::Mat3b rgb = wc.rgb8;
  for (int y = 0; y < plan.labels.rows; ++y)
    for (int x = 0; x < plan.labels.cols; ++x) {
      const int l = plan.labels(y, x);
      const cv::Vec3f c = lab(y, x);
      sum[l] += cv::Vec3d(c[0], c[1], c[2]);
      const cv::Vec3b p = rgb(y, x);
      lin[l] += cv::Vec3d(decode[p[0]], decode[p[1]], decode[p[2]]);
      count[l] += 1;
    }
  plan.pieces.assign(static_cast<std::size_t>(n) + 1, PieceGlass{});
  const SheetTable sheets = palette.from_photo ? SheetTable{} : sheet_table(palette, plan.ref_thickness_mm);
  constexpr double deg = 3.14159265358979323846 / 180.0;
  for (int l = 1; l <= n; ++l) {
    PieceGlass& g = plan.pieces[l];
    const double k = count[l] > 0 ? 1.0 / count[l] : 0.0;
    g.mean = {sum[l][0] * k, sum[l][1] * k, sum[l][2] * k};
    // Each sheet differs: thickness +-15% (within real sheet glass, 2-6 mm), and the piece's
    // face tilted up to 2.5 degrees (cylinder and crown glass is never flat), seeded per
    // piece.  What the piece shows follows its actual thickness.
    const double spread = 1.0 + 0.15 * variation * uniform(seed, l, 1);
    if (palette.from_photo) {
      g.thickness_mm = static_cast<float>(plan.ref_thickness_mm * spread);
      for (int c = 0; c < 3; ++c) g.shown[c] = static_cast<float>(std::clamp(lin[l][c] * k, 0.0, 1.0));
    } else {
      const GlassChoice sheet = choose_sheet(palette, sheets, g.mean);
      g.glass = static_cast<int>(sheet.glass);
      g.thickness_mm = static_cast<float>(std::clamp(sheet.thickness_mm * spread, min_sheet_mm, max_sheet_mm));
      const double e = g.thickness_mm / plan.ref_thickness_mm;
      for (int c = 0; c < 3; ++c)
        g.shown[c] = static_cast<float>(std::pow(static_cast<double>(palette.glasses[g.glass].linear[c]), e));
      g.palette_delta_e = delta_e(g.mean, linear_rgb_to_lab(sheet.shown[0], sheet.shown[1], sheet.shown[2]));
    }
    const double angle = 2.5 * deg * variation * 0.5 * (1.0 + uniform(seed, l, 2));
    const double dir = 3.14159265358979323846 * uniform(seed, l, 3);
    g.tilt_x = static_cast<float>(std::tan(angle) * std::cos(dir));
    g.tilt_y = static_cast<float>(std::tan(angle) * std::sin(dir));
  }

  // Ream: a smooth random height field (seeded value noise on a grid of cells about a
  // fifth of a piece across, cubic interpolation), whose slopes ripple the normals and
  // whose height adds to the thickness, the way antique glass is wavy and uneven.
  const int W = plan.labels.cols, H = plan.labels.rows;
  const double piece_side = std::sqrt(static_cast<double>(W) * H / std::max(1, n));
  const double cell = std::max(3.0, piece_side / 5.0);
  const int gx = static_cast<int>(std::ceil(W / cell)) + 3, gy = static_cast<int>(std::ceil(H / cell)) + 3;
  cv::Mat1f grid(gy, gx);
  for (int j = 0; j < gy; ++j)
    for (int i = 0; i < gx; ++i) grid(j, i) = static_cast<float>(uniform(seed, 1000003u + j, 7919u + i));
  cv::Mat1f big;
  cv::resize(grid, big, cv::Size(static_cast<int>(std::lround(gx * cell)), static_cast<int>(std::lround(gy * cell))),
             0, 0, cv::INTER_CUBIC);
  const int off = static_cast<int>(cell);
  plan.ream = big(cv::Rect(off, off, W, H)).clone();
  // Normals are dimensionless slopes: a bump of unit height over one cell tilts the face
  // by about 1.5 degrees, whatever the photo's resolution (Sobel/8 is the slope per pixel).
  const double k = cell * std::tan(1.5 * deg) * variation / 8.0;
  cv::Sobel(plan.ream, plan.ream_dx, CV_32F, 1, 0, 3, k);
  cv::Sobel(plan.ream, plan.ream_dy, CV_32F, 0, 1, 3, k);
}

} // namespace vitrail::seg
