#include "spectral/sigmoid_fit.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail::spectral {
namespace {

// The observer times D65 on the grid, normalised to Y = 1, with each sample's normalised
// wavelength: what one evaluation of a candidate spectrum's colour needs (the fit's inner
// loop, so nothing is recomputed per call).
struct Weights {
  std::vector<double> l, wx, wy, wz;
  explicit Weights(const ColourSystem& cs) {
    double norm = 0;
    for (std::size_t k = 0; k < cs.nm.size(); ++k) norm += cs.d65[k] * cs.y[k];
    for (std::size_t k = 0; k < cs.nm.size(); ++k) {
      l.push_back(ColourSystem::lambda_norm(cs.nm[k]));
      wx.push_back(cs.d65[k] * cs.x[k] / norm);
      wy.push_back(cs.d65[k] * cs.y[k] / norm);
      wz.push_back(cs.d65[k] * cs.z[k] / norm);
    }
  }
};

const Weights& weights_for(const ColourSystem& cs) {
  static const Weights w(cs); // one colour system per process
  return w;
}

Vec3d lab_of(const ColourSystem& cs, const Vec3d& c) {
  const Weights& w = weights_for(cs);
  double X = 0, Y = 0, Z = 0;
  for (std::size_t k = 0; k < w.l.size(); ++k) {
    const double T = sigmoid((c[0] * w.l[k] + c[1]) * w.l[k] + c[2]);
    X += T * w.wx[k];
    Y += T * w.wy[k];
    Z += T * w.wz[k];
  }
  return cs.lab({X, Y, Z});
}

double norm(const Vec3d& a, const Vec3d& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Solves J d = r for a 3x3 J (Cramer); false when J is singular.
bool solve3(const double J[3][3], const Vec3d& r, Vec3d& d) {
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(J);
  if (!(std::fabs(det) > 1e-300)) return false;
  for (int c = 0; c < 3; ++c) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == c ? r[i] : J[i][j];
    d[c] = det3(m) / det;
  }
  return true;
}

// Gauss-Newton with a backtracking line search, from `c` towards the CIELAB target.
int gauss_newton(const ColourSystem& cs, const Vec3d& target, Vec3d& c, double tol, int max_iter) {
  Vec3d cur = lab_of(cs, c);
  double err = norm(cur, target);
  int it = 0;
  for (; it < max_iter && err > tol; ++it) {
    double J[3][3];
    for (int j = 0; j < 3; ++j) {
      Vec3d cp = c;
      const double h = 1e-6 * std::max(1.0, std::fabs(c[j]));
      cp[j] += h;
      const Vec3d l = lab_of(cs, cp);
      for (int i = 0; i < 3; ++i) J[i][j] = (l[i] - cur[i]) / h;
    }
    Vec3d r{target[0] - cur[0], target[1] - cur[1], target[2] - cur[2]};
    Vec3d d;
    if (!solve3(J, r, d)) break;
    double step = 1.0;
    bool better = false;
    for (int k = 0; k < 30; ++k, step *= 0.5) {
      Vec3d cn{c[0] + step * d[0], c[1] + step * d[1], c[2] + step * d[2]};
      const Vec3d ln = lab_of(cs, cn);
      const double en = norm(ln, target);
      if (en < err) {
        c = cn, cur = ln, err = en, better = true;
        break;
      }
    }
    if (!better) break;
  }
  return it;
}

} // namespace

double sigmoid(double x) { return 0.5 + x / (2.0 * std::sqrt(1.0 + x * x)); }

double sigmoid_spectrum(const Vec3d& c, double nm) {
  const double l = ColourSystem::lambda_norm(nm);
  return sigmoid((c[0] * l + c[1]) * l + c[2]);
}

SigmoidFit fit_sigmoid(const ColourSystem& cs, const Vec3d& rgb_in, const Vec3d* start) {
  Vec3d rgb;
  for (int i = 0; i < 3; ++i) rgb[i] = std::clamp(rgb_in[i], 1e-4, 1.0);
  const Vec3d target = cs.lab(cs.xyz(rgb));
  constexpr double tol = 1e-4; // Delta E: far below what anyone sees
  SigmoidFit out;
  if (start) {
    out.c = *start;
    out.iterations = gauss_newton(cs, target, out.c, tol, 40);
    out.delta_e = norm(lab_of(cs, out.c), target);
    if (out.delta_e <= tol) return out;
  }
  // Continuation from mid grey (c = 0, T = 1/2 everywhere) along a straight path in CIELAB,
  // as Jakob & Hanika do: each step starts from the previous step's solution, so saturated
  // and very dark colours are reached without the iteration wandering off.
  const Vec3d grey = lab_of(cs, {0, 0, 0});
  for (int steps : {1, 8, 32}) {
    Vec3d c{0, 0, 0};
    int iters = 0;
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      const Vec3d goal{grey[0] + t * (target[0] - grey[0]), grey[1] + t * (target[1] - grey[1]),
                       grey[2] + t * (target[2] - grey[2])};
      iters += gauss_newton(cs, goal, c, s == steps ? tol : 1e-2, 40);
    }
    const double e = norm(lab_of(cs, c), target);
    if (!start && steps == 1) out.delta_e = 1e300;
    if (e < out.delta_e) out.c = c, out.delta_e = e, out.iterations += iters;
    if (out.delta_e <= tol) break;
  }
  return out;
}

} // namespace vitrail::spectral
