#include "support/physical_reference.hpp"

#include "spectral/light_spectrum.hpp"
#include "support/reference_vectors.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail::test {
namespace {

// Fresnel reflectance of one face for s and p light, tangent/sine form, with its limits.
void fresnel_sp(double cos1, double eta, double& rs, double& rp) {
  if (cos1 <= 0) {
    rs = rp = 1;
    return;
  }
  const double t1 = std::acos(std::min(1.0, cos1));
  if (t1 < 1e-9) {
    rs = rp = std::pow((eta - 1) / (eta + 1), 2);
    return;
  }
  const double t2 = std::asin(std::sin(t1) / eta);
  if (std::fabs(t1 - t2) < 1e-15) {
    rs = rp = 0;
    return;
  }
  rs = std::pow(std::sin(t1 - t2) / std::sin(t1 + t2), 2);
  rp = std::pow(std::tan(t1 - t2) / std::tan(t1 + t2), 2);
}

// A slab with reflectance R at each face and internal transmittance tau, summed over the
// bounces: the light crosses once (1-R) tau (1-R), then every further pass through costs two
// more internal reflections and two more crossings (R tau)^2.
double slab_by_bounces(double R, double tau) {
  double sum = 0, term = (1 - R) * tau * (1 - R);
  for (int bounce = 0; bounce < 400 && term > 1e-18; ++bounce) {
    sum += term;
    term *= R * R * tau * tau;
  }
  return sum;
}

double sigmoid(double x) { return 0.5 + x / (2 * std::sqrt(1 + x * x)); }

// sRGB of transmittance T(lambda) under `S`, normalised so that T = 1 has luminance 1 (for
// D65: (1,1,1), by the colour system's white-balanced matrix).
V3 rgb_under(const spectral::ColourSystem& cs, const std::vector<double>& T, const std::vector<double>& S) {
  double X = 0, Y = 0, Z = 0, norm = 0;
  for (std::size_t k = 0; k < cs.nm.size(); ++k) {
    X += cs.x[k] * S[k] * T[k];
    Y += cs.y[k] * S[k] * T[k];
    Z += cs.z[k] * S[k] * T[k];
    norm += cs.y[k] * S[k];
  }
  const V3 xyz{X / norm, Y / norm, Z / norm};
  V3 rgb{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rgb[r] += cs.rgb_from_xyz[r][c] * xyz[c];
  return rgb;
}

// The slab's spectral transmittance for a ray meeting the outer face at cos1.
std::vector<double> slab_spectrum(const spectral::ColourSystem& cs, const V3& coeffs, double thickness_ratio,
                                  double cos1, double eta) {
  double rs, rp;
  fresnel_sp(cos1, eta, rs, rp);
  const double sin2 = std::sqrt(std::max(0.0, 1 - cos1 * cos1)) / eta;
  const double cos2 = std::sqrt(1 - sin2 * sin2);
  const double k = thickness_ratio / cos2; // path length in units of d_ref
  std::vector<double> T(cs.nm.size());
  for (std::size_t q = 0; q < cs.nm.size(); ++q) {
    const double l = (cs.nm[q] - 360.0) / 470.0;
    const double tau = std::pow(sigmoid((coeffs[0] * l + coeffs[1]) * l + coeffs[2]), k);
    T[q] = 0.5 * (slab_by_bounces(rs, tau) + slab_by_bounces(rp, tau));
  }
  return T;
}

} // namespace

spectral::Vec3d reference_sigmoid_rgb(const spectral::ColourSystem& cs, const spectral::Vec3d& c, double k) {
  std::vector<double> T(cs.nm.size());
  for (std::size_t i = 0; i < T.size(); ++i)
    T[i] = std::pow(sigmoid(((c[0] * (cs.nm[i] - 360.0) / 470.0) + c[1]) * (cs.nm[i] - 360.0) / 470.0 + c[2]), k);
  return rgb_under(cs, T, cs.d65);
}

double lab_hue_deg(const spectral::Vec3d& lab) {
  const double h = std::atan2(lab[2], lab[1]) * 180.0 / 3.14159265358979323846;
  return h < 0 ? h + 360.0 : h;
}

PhysicalRefLight physical_ref_light(const spectral::ColourSystem& cs, const std::string& name, double cct,
                                    double diffusion) {
  spectral::LightSpectrum ls = spectral::light_spectrum_named(name);
  ls.cct_kelvin = cct;
  PhysicalRefLight l;
  l.spectrum = *spectral::light_spectrum(cs, ls);
  l.diffusion = diffusion;
  return l;
}

std::array<double, 3> reference_physical_pixel(const spectral::ColourSystem& cs, const MapSource& map,
                                               const PreparedMap& prepared, int i, int j, const RefScene& s,
                                               const PhysicalRefLight& light) {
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
  const V3 V = s.perspective ? normalize(V3{s.eye[0] - p[0], s.eye[1] - p[1], s.eye[2] - p[2]}) : normalize(s.eye);
  const V3 N{map.planes.at(ch_nx, i, j), map.planes.at(ch_ny, i, j), map.planes.at(ch_nz, i, j)};
  const double A = map.planes.at(ch_a, i, j) * (1.0 - map.planes.at(ch_paint, i, j)); // A (1 - P)
  const double ratio = map.planes.at(ch_thickness, i, j) / s.ref_thickness;
  const V3 coeffs{prepared.at(pc_coeff0, i, j), prepared.at(pc_coeff1, i, j),
                  prepared.at(pc_coeff2, i, j)};

  std::array<double, 3> out{};
  // The sun's side: irradiance E cos(theta1) on the outer face, what the slab lets through,
  // spread by the lobe: a Lambertian part and (n+2)/2 cos^n around the ray's direction -L.
  const double cos1 = std::max(0.0, -dot(L, N));
  if (cos1 > 0 && A > 0) {
    const double c = std::max(0.0, -dot(V, L));
    const double lobe = light.diffusion + (1 - light.diffusion) * 0.5 * (s.n + 2) * (c > 0 ? std::pow(c, s.n) : 0.0);
    const V3 rgb = rgb_under(cs, slab_spectrum(cs, coeffs, ratio, cos1, s.eta), light.spectrum);
    const double scale = A * cos1 * lobe * falloff * s.intensity;
    for (int k = 0; k < 3; ++k) out[k] = s.light_color[k] * scale * std::max(0.0, rgb[k]);
  }
  // The sky behind the window, seen along V through the slab, under a white (D65) sky.
  const double cosv = std::max(0.0, dot(V, N));
  if ((s.sky[0] > 0 || s.sky[1] > 0 || s.sky[2] > 0) && cosv > 0 && A > 0) {
    const V3 rgb = rgb_under(cs, slab_spectrum(cs, coeffs, ratio, cosv, s.eta), cs.d65);
    for (int k = 0; k < 3; ++k) out[k] += s.sky[k] * A * std::max(0.0, rgb[k]);
  }
  return out;
}

} // namespace vitrail::test
