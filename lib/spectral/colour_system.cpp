#include "spectral/colour_system.hpp"

#include "spectral/cie_tables.hpp"

#include <cmath>
#include <mutex>

namespace vitrail::spectral {
namespace {

constexpr double srgb_from_xyz[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                        {-0.9692660, 1.8760108, 0.0415560},
                                        {0.0556434, -0.2040259, 1.0572252}};

void invert3(const double m[3][3], double out[3][3]) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
      out[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det;
    }
}

Result<ColourSystem> build() {
  auto cmf = cie1931_cmf();
  if (!cmf) return cmf.error();
  auto d65 = cie_illuminant("D65");
  if (!d65) return d65.error();
  ColourSystem cs;
  const Sampled& y = cmf->y;
  for (std::size_t k = 0; k < y.values.size(); ++k) {
    const double nm = y.start_nm + y.step_nm * static_cast<double>(k);
    cs.nm.push_back(nm);
    cs.x.push_back(cmf->x.at(nm));
    cs.y.push_back(cmf->y.at(nm));
    cs.z.push_back(cmf->z.at(nm));
    cs.d65.push_back(d65->at(nm));
  }
  const std::vector<double> one(cs.nm.size(), 1.0);
  // White first with the plain matrix, then scale its rows so that white maps to (1,1,1).
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cs.rgb_from_xyz[i][j] = srgb_from_xyz[i][j];
  cs.white = cs.xyz_under(one, cs.d65);
  for (int i = 0; i < 3; ++i) {
    double r = 0;
    for (int j = 0; j < 3; ++j) r += srgb_from_xyz[i][j] * cs.white[j];
    if (!(r > 0.9 && r < 1.1))
      return Error::input(colord_dir(), "D65 and the CIE 1931 observer do not give the sRGB white");
    for (int j = 0; j < 3; ++j) cs.rgb_from_xyz[i][j] = srgb_from_xyz[i][j] / r;
  }
  invert3(cs.rgb_from_xyz, cs.xyz_from_rgb);
  return cs;
}

} // namespace

Vec3d ColourSystem::rgb(const Vec3d& c) const {
  Vec3d o{};
  for (int i = 0; i < 3; ++i) o[i] = rgb_from_xyz[i][0] * c[0] + rgb_from_xyz[i][1] * c[1] + rgb_from_xyz[i][2] * c[2];
  return o;
}

Vec3d ColourSystem::xyz(const Vec3d& c) const {
  Vec3d o{};
  for (int i = 0; i < 3; ++i) o[i] = xyz_from_rgb[i][0] * c[0] + xyz_from_rgb[i][1] * c[1] + xyz_from_rgb[i][2] * c[2];
  return o;
}

Vec3d ColourSystem::lab(const Vec3d& c) const {
  auto f = [](double t) {
    constexpr double e = 6.0 / 29.0;
    return t > e * e * e ? std::cbrt(t) : t / (3 * e * e) + 4.0 / 29.0;
  };
  const double fx = f(c[0] / white[0]), fy = f(c[1] / white[1]), fz = f(c[2] / white[2]);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

Vec3d ColourSystem::xyz_under(const std::vector<double>& T, const std::vector<double>& S) const {
  double X = 0, Y = 0, Z = 0, norm = 0;
  for (std::size_t k = 0; k < nm.size(); ++k) {
    const double e = S[k] * T[k];
    X += e * x[k];
    Y += e * y[k];
    Z += e * z[k];
    norm += S[k] * y[k];
  }
  return {X / norm, Y / norm, Z / norm};
}

Result<const ColourSystem*> colour_system() {
  static std::once_flag once;
  static Result<ColourSystem> cs = Error::runtime("", "");
  std::call_once(once, [] { cs = build(); });
  if (!cs) return cs.error();
  return &*cs;
}

} // namespace vitrail::spectral
