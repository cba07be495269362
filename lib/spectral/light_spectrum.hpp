// The light's spectrum for the physical model, and from it the per-frame band weights that
// both back ends integrate each pixel's spectrum against (PhysicalConstants).
#pragma once

#include "core/result.hpp"
#include "model/physical_model.hpp"
#include "spectral/colour_system.hpp"

#include <string>
#include <vector>

namespace vitrail::spectral {

// What lights the window.
struct LightSpectrum {
  enum Kind { cie, blackbody, sun } kind = cie;
  std::string cie_name = "D65"; // cie: a table of colord-data (D65, D50, D55, D93, A)
  double cct_kelvin = 6504;     // blackbody
  double elevation_deg = 90;    // sun: apparent elevation (air mass from it)
  double turbidity = 3;         // sun
};

// The sun's spectrum at an apparent elevation through air of a turbidity (--turbidity): what
// `sequence` and the browser window's time of day light the physical model with.
inline LightSpectrum sun_spectrum_at(double elevation_deg, double turbidity) {
  LightSpectrum s;
  s.kind = LightSpectrum::sun;
  s.elevation_deg = elevation_deg;
  s.turbidity = turbidity;
  return s;
}

// From --light-spectrum's value: d65, d50, d55, d93 (CIE daylight tables), a (CIE A,
// tungsten), blackbody (at --light-cct) or sun (at an elevation).
LightSpectrum light_spectrum_named(const std::string& name);

// Planck's law at `nm` for a black body of `kelvin` (relative units).
double planck(double nm, double kelvin);

// The spectrum on the colour system's grid.
Result<std::vector<double>> light_spectrum(const ColourSystem& cs, const LightSpectrum& light);

// Band weights for one frame.  Clear glass (T = 1) under `light` gives its colour at
// luminance 1 (D65: (1,1,1)); for the sun, the colour and luminance relative to the sun at the
// zenith (clear glass at noon on the equator: (1,1,1); lower, redder and weaker), the white
// balance of sun_light().  The sky weights are D65's, normalised to sum to (1,1,1).
Result<PhysicalConstants> physical_constants(const ColourSystem& cs, const LightSpectrum& light,
                                             double diffusion, double lobe_n);

} // namespace vitrail::spectral
