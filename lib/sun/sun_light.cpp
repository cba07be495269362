#include "sun/sun_light.hpp"

#include "core/angles.hpp"

#include <cmath>
#include <limits>

namespace vitrail {
namespace {

// Piecewise Gaussian of the multi-lobe fit.
double g(double l, double mu, double s1, double s2) {
  const double t = (l - mu) / (l < mu ? s1 : s2);
  return std::exp(-0.5 * t * t);
}
double xbar(double l) { return 1.056 * g(l, 599.8, 37.9, 31.0) + 0.362 * g(l, 442.0, 16.0, 26.7) - 0.065 * g(l, 501.1, 20.4, 26.2); }
double ybar(double l) { return 0.821 * g(l, 568.8, 46.9, 40.5) + 0.286 * g(l, 530.9, 16.3, 31.1); }
double zbar(double l) { return 1.217 * g(l, 437.0, 11.8, 36.0) + 0.681 * g(l, 459.0, 26.0, 13.8); }

// The sun above the atmosphere, as a black body of 5900 K: the colour temperature of the
// extraterrestrial visible spectrum (its effective temperature, 5772 K, describes the total
// power, and Fraunhofer lines make the visible part bluer than that black body).
double extraterrestrial(double nm) {
  const double l = nm * 1e-9;
  const double c2 = 1.4387769e-2; // hc/k in m K
  return 1.0 / (std::pow(l, 5) * (std::exp(c2 / (l * 5900.0)) - 1.0));
}

// Ozone's Chappuis band as a Gaussian around 600 nm (peak 0.12 per atm-cm, after the
// absorption coefficients tabulated by Preetham et al. 1999), for a 0.35 atm-cm column.
double ozone_optical_depth(double nm) {
  const double t = (nm - 600.0) / 55.0;
  return 0.35 * 0.12 * std::exp(-0.5 * t * t);
}

struct XYZ {
  double X = 0, Y = 0, Z = 0;
};

double beam_spectrum(double nm, double m, double turbidity) {
  const double beta = 0.04608 * turbidity - 0.04586; // Angstrom turbidity (Preetham 1999)
  const double alpha = 1.3;
  const double um = nm / 1000.0;
  const double tau_rayleigh = 0.008735 * std::pow(um, -4.08);
  const double tau_aerosol = beta * std::pow(um, -alpha);
  return extraterrestrial(nm) * std::exp(-m * (tau_rayleigh + tau_aerosol + ozone_optical_depth(nm)));
}

XYZ beam_xyz(double m, double turbidity) {
  XYZ out;
  for (double nm = 380; nm <= 780; nm += 5) {
    const double e = beam_spectrum(nm, m, turbidity);
    out.X += e * xbar(nm);
    out.Y += e * ybar(nm);
    out.Z += e * zbar(nm);
  }
  return out;
}

Vec3 xyz_to_linear_srgb(const XYZ& c) {
  return {3.2404542 * c.X - 1.5371385 * c.Y - 0.4985314 * c.Z,
          -0.9692660 * c.X + 1.8760108 * c.Y + 0.0415560 * c.Z,
          0.0556434 * c.X - 0.2040259 * c.Y + 1.0572252 * c.Z};
}

double kasten_young(double elevation_deg) {
  const double zen = 90.0 - elevation_deg;
  return 1.0 / (std::cos(radians(zen)) + 0.50572 * std::pow(96.07995 - zen, -1.6364));
}

} // namespace

double sun_beam_spectrum(double nm, double m, double turbidity) { return beam_spectrum(nm, m, turbidity); }

double air_mass(double apparent_elevation_deg) {
  if (!(apparent_elevation_deg > 0)) return std::numeric_limits<double>::infinity();
  return kasten_young(apparent_elevation_deg);
}

Vec3 sun_vector_enu(double az, double el) {
  return {std::sin(radians(az)) * std::cos(radians(el)), std::cos(radians(az)) * std::cos(radians(el)), std::sin(radians(el))};
}

Vec3 window_light_dir(const Vec3& s, double facing) {
  const double a = radians(facing);
  // x = (cos AZ, -sin AZ, 0), y = (0, 0, 1), z = -f = (-sin AZ, -cos AZ, 0)
  return {s.x * std::cos(a) - s.y * std::sin(a), s.z, -s.x * std::sin(a) - s.y * std::cos(a)};
}

SunLight sun_light(double apparent_elevation_deg, double turbidity) {
  SunLight out{{0, 0, 0}, 0, 0, std::numeric_limits<double>::infinity()};
  if (!(apparent_elevation_deg > 0)) return out;
  const XYZ zen = beam_xyz(kasten_young(90.0), turbidity);
  const Vec3 zen_rgb = xyz_to_linear_srgb(zen);
  const double m = kasten_young(apparent_elevation_deg);
  const XYZ c = beam_xyz(m, turbidity);
  const Vec3 rgb = xyz_to_linear_srgb(c);
  out.air_mass = m;
  out.relative_luminance = c.Y / zen.Y;
  // White balance: the zenith sun is (1,1,1); a lower sun is redder and weaker.
  out.color = {std::fmax(0.0, rgb.x / zen_rgb.x), std::fmax(0.0, rgb.y / zen_rgb.y), std::fmax(0.0, rgb.z / zen_rgb.z)};
  const double sum = c.X + c.Y + c.Z;
  const double x = c.X / sum, y = c.Y / sum;
  const double n = (x - 0.3320) / (0.1858 - y);
  out.cct_kelvin = 449.0 * n * n * n + 3525.0 * n * n + 6823.3 * n + 5520.33;
  return out;
}

double daylight_fraction(double e) {
  const double t = std::fmin(1.0, std::fmax(0.0, (e + 6.0) / 26.0));
  return t * t * (3.0 - 2.0 * t);
}

} // namespace vitrail
