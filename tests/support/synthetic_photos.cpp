#include "support/synthetic_photos.hpp"

#include "segment/colour.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace vitrail::test {
namespace {

namespace OIIO = OIIO_NAMESPACE;

double linear_to_srgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

// sRGB bytes of a CIELAB colour (D65), by inverting seg::linear_rgb_to_lab.
void lab_to_srgb8(double L, double a, double b, std::uint8_t out[3]) {
  const double fy = (L + 16) / 116, fx = fy + a / 500, fz = fy - b / 200;
  auto inv = [](double f) { return f * f * f > 216.0 / 24389.0 ? f * f * f : (116 * f - 16) * 27.0 / 24389.0; };
  const double X = 0.95047 * inv(fx), Y = inv(fy), Z = 1.08883 * inv(fz);
  const double r = 3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z;
  const double g = -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z;
  const double bl = 0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z;
  const double v[3] = {r, g, bl};
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<std::uint8_t>(std::lround(255 * linear_to_srgb(std::clamp(v[c], 0.0, 1.0))));
}

} // namespace

Photo blob_photo(unsigned seed, int W, int H) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Photo p;
  p.width = W, p.height = H;
  p.rgb.resize(static_cast<std::size_t>(W) * H * 3);
  struct Blob { double cx, cy, rx, ry; int c[3]; };
  std::vector<Blob> blobs;
  for (int k = 0; k < 9; ++k)
    blobs.push_back({u(rng) * W, u(rng) * H, (0.08 + 0.2 * u(rng)) * W, (0.08 + 0.2 * u(rng)) * H,
                     {int(255 * u(rng)), int(255 * u(rng)), int(255 * u(rng))}});
  std::normal_distribution<double> noise(0, 6);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double c[3] = {90.0 + 120.0 * y / H, 140.0 + 60.0 * y / H, 220.0 - 40.0 * y / H};
      for (const auto& b : blobs) {
        const double dx = (x - b.cx) / b.rx, dy = (y - b.cy) / b.ry;
        if (dx * dx + dy * dy < 1)
          for (int q = 0; q < 3; ++q) c[q] = b.c[q] + 12 * std::sin(x * 0.3 + q) * std::cos(y * 0.2);
      }
      for (int q = 0; q < 3; ++q)
        p.rgb[(static_cast<std::size_t>(y) * W + x) * 3 + q] =
            static_cast<std::uint8_t>(std::clamp(c[q] + noise(rng), 0.0, 255.0));
    }
  return p;
}


namespace {

struct Canvas {
  Photo p;
  std::mt19937 rng{11};
  Canvas(int W, int H) {
    p.width = W, p.height = H;
    p.rgb.resize(static_cast<std::size_t>(W) * H * 3);
  }
  void set(int x, int y, const double c[3]) {
    for (int q = 0; q < 3; ++q)
      p.rgb[(static_cast<std::size_t>(y) * p.width + x) * 3 + q] = static_cast<std::uint8_t>(std::clamp(c[q], 0.0, 255.0));
  }
  void add_noise(double sigma) {
    std::normal_distribution<double> n(0, sigma);
    for (auto& v : p.rgb) v = static_cast<std::uint8_t>(std::clamp(v + n(rng), 0.0, 255.0));
  }
};

// Which side of the line a->b the point p is on (positive: left).
double side(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

} // namespace

Photo plain_sky_photo(int W, int H) {
  Canvas cv(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double t = static_cast<double>(y) / H;
      const double c[3] = {90 + 80 * t, 170 + 45 * t, 235 + 15 * t};
      cv.set(x, y, c);
    }
  cv.add_noise(4);
  return cv.p;
}

Photo kite_photo(int W, int H, double fraction, SubjectBox* box) {
  Canvas cv(W, H);
  cv.p = plain_sky_photo(W, H);
  // A diamond of half-width r and height 2.3 r has area 2.3 r^2.
  const double r = std::sqrt(fraction * W * H / 2.3);
  const double cx = 0.68 * W, cy = 0.32 * H;
  const double px[4] = {cx, cx + r, cx, cx - r}, py[4] = {cy - r, cy, cy + 1.3 * r, cy};
  const double hues[4][3] = {{220, 40, 40}, {250, 160, 30}, {60, 200, 60}, {120, 60, 200}}; // red, orange, green, purple
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int k = 0; k < 4; ++k) {
        const int n = (k + 1) % 4;
        // Triangle centre, corner k, corner k+1 (the diamond's corners run clockwise on screen).
        const double s0 = side(cx, cy, px[k], py[k], x, y), s1 = side(px[k], py[k], px[n], py[n], x, y),
                     s2 = side(px[n], py[n], cx, cy, x, y);
        if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) cv.set(x, y, hues[k]);
      }
  if (box) *box = {static_cast<int>(cx - r), static_cast<int>(cy - r), static_cast<int>(cx + r) + 1, static_cast<int>(cy + 1.3 * r) + 1};
  return cv.p;
}

Photo fish_photo(int W, int H, SubjectBox* box) {
  Canvas cv(W, H);
  const double cx = 0.47 * W, cy = 0.5 * H, rx = 0.11 * W, ry = 0.09 * H;
  const double magenta[3] = {232, 60, 198};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double t = static_cast<double>(y) / H;
      const double water[3] = {65 + 50 * t, 30 + 40 * t, 95 + 50 * t};
      const double dx = (x - cx) / rx, dy = (y - cy) / ry;
      const bool body = dx * dx + dy * dy < 1;
      // The tail: a triangle behind the body; the fin: one above it.
      const double tx = (x - (cx + 0.85 * rx)) / (0.9 * rx);
      const bool tail = tx > 0 && tx < 1 && std::fabs(y - cy) < tx * 1.1 * ry;
      const double fx = (x - (cx - 0.2 * rx)) / (0.5 * rx), fy = (cy - ry * 0.8 - y) / (0.9 * ry);
      const bool fin = fy > 0 && fy < 1 && fx > fy * 0.6 && fx < 1;
      cv.set(x, y, body || tail || fin ? magenta : water);
    }
  cv.add_noise(4);
  if (box) *box = {static_cast<int>(cx - rx), static_cast<int>(cy - 1.7 * ry), static_cast<int>(cx + 1.75 * rx) + 1, static_cast<int>(cy + ry) + 1};
  return cv.p;
}

Photo dark_photo(int W, int H, std::vector<DarkPatch>* patches) {
  // Two rows of three patches: deep purple, green, red / blue, brown, neutral grey.
  const double colours[6][3] = {{22, 28, -30}, {28, -26, 18}, {24, 40, 26}, {20, 18, -42}, {30, 14, 24}, {26, 0, 0}};
  std::vector<DarkPatch> v;
  for (int k = 0; k < 6; ++k) {
    const int col = k % 3, row = k / 3;
    DarkPatch p{W * (4 + 31 * col) / 100, H * (8 + 46 * row) / 100, W * (31 + 31 * col) / 100,
                H * (46 + 46 * row) / 100, colours[k][0], colours[k][1], colours[k][2]};
    v.push_back(p);
  }
  Photo photo;
  photo.width = W, photo.height = H;
  photo.rgb.resize(static_cast<std::size_t>(W) * H * 3);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 1.2);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double L = 6, a = 0, b = 0;
      for (const auto& p : v)
        if (x >= p.x0 && x < p.x1 && y >= p.y0 && y < p.y1) L = p.L, a = p.a, b = p.b;
      lab_to_srgb8(L + noise(rng), a + noise(rng), b + noise(rng), &photo.rgb[(static_cast<std::size_t>(y) * W + x) * 3]);
    }
  if (patches) *patches = v;
  return photo;
}

void write_photo_png(const Photo& photo, const std::string& path) {
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(photo.width, photo.height, 3, OIIO::TypeDesc::UINT8);
  out->open(path, spec);
  out->write_image(OIIO::TypeDesc::UINT8, photo.rgb.data());
  out->close();
}

RgbImage as_rgb(const Photo& photo) {
  RgbImage img;
  img.width = photo.width, img.height = photo.height;
  img.rgb = photo.rgb;
  return img;
}

} // namespace vitrail::test
