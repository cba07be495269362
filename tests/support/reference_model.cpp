#include "support/reference_model.hpp"

#include "params/param_table.hpp"
#include "support/reference_vectors.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail::test {

Params scene_params(const RefScene& s) {
  Params p = default_params();
  const Vec3 l{s.light[0], s.light[1], s.light[2]};
  if (s.point_light) p.light.pos = l;
  else p.light.dir = l;
  const Vec3 e{s.eye[0], s.eye[1], s.eye[2]};
  if (s.perspective) p.view.eye = e;
  else p.view.view_dir = e;
  p.light.intensity = s.intensity;
  p.light.color = {s.light_color[0], s.light_color[1], s.light_color[2]};
  p.model.ior = s.eta;
  p.model.highlight_exponent = s.n;
  p.light.sky = {s.sky[0], s.sky[1], s.sky[2]};
  return p;
}

double reference_fresnel(double t1, double eta) {
  if (t1 >= M_PI / 2) return 1.0;
  if (t1 < 1e-9) return std::pow((eta - 1) / (eta + 1), 2);
  const double t2 = std::asin(std::sin(t1) / eta);
  if (std::fabs(t1 - t2) < 1e-15) return 0.0; // eta = 1: no interface
  const double fp = std::pow(std::tan(t1 - t2), 2) / std::pow(std::tan(t1 + t2), 2);
  const double fs = std::pow(std::sin(t1 - t2), 2) / std::pow(std::sin(t1 + t2), 2);
  return 0.5 * (fp + fs);
}

std::array<double, 3> reference_pixel(const MapSource& map, int i, int j, const RefScene& s) {
  const int W = map.width(), H = map.height();
  const double w = s.window_width, h = w * H / W;
  const V3 p{((i + 0.5) / W - 0.5) * w, (0.5 - (j + 0.5) / H) * h, 0};

  V3 L;
  double falloff = 1;
  if (s.point_light) {
    const V3 d{s.light[0] - p[0], s.light[1] - p[1], s.light[2] - p[2]};
    falloff = 1 / dot(d, d);
    L = normalize(d);
  } else {
    L = normalize(s.light);
  }
  const V3 V = s.perspective ? normalize(V3{s.eye[0] - p[0], s.eye[1] - p[1], s.eye[2] - p[2]})
                             : normalize(s.eye);
  const V3 N{map.planes.at(ch_nx, i, j), map.planes.at(ch_ny, i, j), map.planes.at(ch_nz, i, j)};
  // design.md section 3: a pixel gives A (1 - P) C_final; lead and paint stop light alike.
  const double A = map.planes.at(ch_a, i, j) * (1.0 - map.planes.at(ch_paint, i, j));
  const double d = map.planes.at(ch_thickness, i, j);

  const double cos1 = std::max(0.0, -dot(L, N));
  const double t1 = std::acos(std::min(1.0, cos1));
  const double F = reference_fresnel(t1, s.eta);
  const double sin2 = std::sin(t1) / s.eta;
  const double cos2 = std::sqrt(1 - sin2 * sin2);
  const double l = d / cos2;
  const double hl = std::pow(std::max(0.0, -dot(V, L)), s.n);

  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) {
    const double Cg = map.planes.at(ch_r + c, i, j);
    const double Cd = Cg * cos1;
    const double Ch = Cg * hl;
    const double Cr = (1 - F) * (Cd + Ch);
    const double a = -std::log10(std::max(Cg, 1e-4)) / s.ref_thickness;
    const double T = std::pow(10.0, -a * l);
    out[c] = A * s.intensity * s.light_color[c] * Cr * T * falloff;
  }
  // The sky seen along the view ray (an extension; zero unless asked for).
  const double cosv = std::max(0.0, dot(V, N));
  const double tv = std::acos(std::min(1.0, cosv));
  const double Fv = reference_fresnel(tv, s.eta);
  const double sinv2 = std::sin(tv) / s.eta;
  const double lv = d / std::sqrt(1 - sinv2 * sinv2);
  for (int c = 0; c < 3; ++c) {
    const double Cg = map.planes.at(ch_r + c, i, j);
    const double a = -std::log10(std::max(Cg, 1e-4)) / s.ref_thickness;
    out[c] += A * s.sky[c] * (1 - Fv) * Cg * std::pow(10.0, -a * lv);
  }
  return out;
}

std::array<double, 3> reference_beam(const MapSource& map, int i, int j, const RefScene& s) {
  const V3 L = normalize(s.light);
  const V3 N{map.planes.at(ch_nx, i, j), map.planes.at(ch_ny, i, j), map.planes.at(ch_nz, i, j)};
  const double cos1 = std::max(0.0, -dot(L, N));
  std::array<double, 3> out{};
  if (cos1 <= 0) return out;
  const double t1 = std::acos(std::min(1.0, cos1));
  const double F = reference_fresnel(t1, s.eta);
  const double sin2 = std::sin(t1) / s.eta;
  const double l = map.planes.at(ch_thickness, i, j) / std::sqrt(1 - sin2 * sin2);
  for (int c = 0; c < 3; ++c) {
    const double Cg = map.planes.at(ch_r + c, i, j);
    const double a = -std::log10(std::max(Cg, 1e-4)) / s.ref_thickness;
    out[c] = map.planes.at(ch_a, i, j) * (1.0 - map.planes.at(ch_paint, i, j)) * s.intensity * s.light_color[c] * Cg * (1 - F) * std::pow(10.0, -a * l);
  }
  return out;
}

} // namespace vitrail::test
