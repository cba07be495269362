// Spectral upsampling of a glass colour (Jakob & Hanika, "A Low-Dimensional Function Space
// for Efficient Spectral Upsampling", 2019): the transmittance spectrum
//     T(l) = s(c0 l^2 + c1 l + c2),  s(x) = 1/2 + x / (2 sqrt(1 + x^2)),  l = (nm - 360) / 470,
// whose colour under D65 is the given linear sRGB colour, found by Gauss-Newton in CIELAB.
// Three coefficients for three targets: the spectrum is the smooth one the family holds,
// and it stays strictly inside (0, 1), so every thickness has a finite absorbance.
#pragma once

#include "spectral/colour_system.hpp"

namespace vitrail::spectral {

struct SigmoidFit {
  Vec3d c{0, 0, 0};
  double delta_e = 0; // CIELAB distance between the target and the fitted spectrum's colour
  int iterations = 0;
};

double sigmoid(double x);
double sigmoid_spectrum(const Vec3d& c, double nm);

// rgb: linear sRGB transmittance in [0, 1] (clamped to [1e-4, 1]: the model's darkest glass).
// `start`: coefficients of a nearby colour, when known (faster; the result does not depend
// on it beyond the fit's tolerance).
SigmoidFit fit_sigmoid(const ColourSystem& cs, const Vec3d& rgb, const Vec3d* start = nullptr);


} // namespace vitrail::spectral
