#include "spectral/light_spectrum.hpp"

#include "spectral/cie_tables.hpp"
#include "sun/sun_light.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace vitrail::spectral {

LightSpectrum light_spectrum_named(const std::string& name) {
  LightSpectrum l;
  if (name == "blackbody") l.kind = LightSpectrum::blackbody;
  else if (name == "sun") l.kind = LightSpectrum::sun;
  else {
    l.kind = LightSpectrum::cie;
    l.cie_name = name;
    for (char& c : l.cie_name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return l;
}

double planck(double nm, double kelvin) {
  const double l = nm * 1e-9;
  const double c2 = 1.4387769e-2; // hc/k in m K
  return 1.0 / (std::pow(l, 5) * std::expm1(c2 / (l * kelvin)));
}

Result<std::vector<double>> light_spectrum(const ColourSystem& cs, const LightSpectrum& light) {
  std::vector<double> S(cs.nm.size());
  switch (light.kind) {
  case LightSpectrum::cie: {
    if (light.cie_name == "D65") return cs.d65;
    auto table = cie_illuminant(light.cie_name);
    if (!table) return table.error();
    for (std::size_t k = 0; k < S.size(); ++k) S[k] = table->at(cs.nm[k]);
    break;
  }
  case LightSpectrum::blackbody:
    for (std::size_t k = 0; k < S.size(); ++k) S[k] = planck(cs.nm[k], light.cct_kelvin);
    break;
  case LightSpectrum::sun: {
    const double m = air_mass(light.elevation_deg);
    for (std::size_t k = 0; k < S.size(); ++k)
      S[k] = std::isfinite(m) ? sun_beam_spectrum(cs.nm[k], m, light.turbidity) : 0.0;
    break;
  }
  }
  return S;
}

namespace {

// Which band a grid wavelength belongs to: VT_BANDS equal bands over 380-780 nm, the grid's
// tails (360-380, 780-830 nm, where the observer is nearly blind) joined to the end bands.
int band_of(double nm) {
  const double width = 400.0 / glsl::VT_BANDS;
  return std::clamp(static_cast<int>(std::floor((nm - 380.0) / width)), 0, glsl::VT_BANDS - 1);
}

struct Bands {
  Vec3d weight[glsl::VT_BANDS];
  double lambda[glsl::VT_BANDS];
};

// Per band: the exact 5 nm sum of the observer times S, as linear sRGB, over the luminance of
// `norm_spectrum`; the band's wavelength is the centroid of x+y+z times S over it (the
// renderer uses D65's centroids for every light, so that light and sky share wavelengths).
Bands bands_of(const ColourSystem& cs, const std::vector<double>& S, const std::vector<double>& norm_spectrum) {
  Bands b{};
  double Y = 0;
  double lsum[glsl::VT_BANDS] = {}, wsum[glsl::VT_BANDS] = {};
  Vec3d xyz[glsl::VT_BANDS] = {};
  for (std::size_t k = 0; k < cs.nm.size(); ++k) {
    const int i = band_of(cs.nm[k]);
    xyz[i][0] += S[k] * cs.x[k];
    xyz[i][1] += S[k] * cs.y[k];
    xyz[i][2] += S[k] * cs.z[k];
    const double w = S[k] * (cs.x[k] + cs.y[k] + cs.z[k]) + 1e-30;
    lsum[i] += w * cs.nm[k];
    wsum[i] += w;
    Y += norm_spectrum[k] * cs.y[k];
  }
  for (int i = 0; i < glsl::VT_BANDS; ++i) {
    const Vec3d n{xyz[i][0] / Y, xyz[i][1] / Y, xyz[i][2] / Y};
    b.weight[i] = cs.rgb(n);
    b.lambda[i] = ColourSystem::lambda_norm(lsum[i] / wsum[i]);
  }
  return b;
}

glsl::vec3 to_vec3(const Vec3d& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

} // namespace

Result<PhysicalConstants> physical_constants(const ColourSystem& cs, const LightSpectrum& light, double diffusion,
                                             double lobe_n) {
  auto S = light_spectrum(cs, light);
  if (!S) return S.error();
  PhysicalConstants pc{};
  Bands b;
  if (light.kind == LightSpectrum::sun) {
    // Relative to the sun at the zenith, white-balanced to it: clear glass at the zenith is
    // exactly (1,1,1), as sun_light() makes the paper model's sun colour.
    LightSpectrum zenith = light;
    zenith.elevation_deg = 90;
    auto Z = light_spectrum(cs, zenith);
    if (!Z) return Z.error();
    const Bands bz = bands_of(cs, *Z, *Z);
    Vec3d white{0, 0, 0};
    for (int i = 0; i < glsl::VT_BANDS; ++i)
      for (int c = 0; c < 3; ++c) white[c] += bz.weight[i][c];
    b = bands_of(cs, *S, *Z);
    for (int i = 0; i < glsl::VT_BANDS; ++i)
      for (int c = 0; c < 3; ++c) b.weight[i][c] /= white[c];
  } else {
    b = bands_of(cs, *S, *S);
  }
  const Bands sky = bands_of(cs, cs.d65, cs.d65);
  for (int i = 0; i < glsl::VT_BANDS; ++i) {
    pc.light_weight[i] = to_vec3(b.weight[i]);
    pc.sky_weight[i] = to_vec3(sky.weight[i]);
    pc.lambda[i] = static_cast<float>(sky.lambda[i]); // one set of wavelengths for every light
  }
  pc.diffusion = static_cast<float>(diffusion);
  pc.lobe_n = static_cast<float>(lobe_n);
  return pc;
}

} // namespace vitrail::spectral
