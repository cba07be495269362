// The colorimetry of the physical model: the CIE 1931 observer and D65 on one 5 nm grid
// (360-830 nm, colord-data's), the XYZ <-> linear sRGB matrices and CIELAB.  Built once per
// process from the installed tables.
#pragma once

#include "core/result.hpp"

#include <array>
#include <vector>

namespace vitrail::spectral {

using Vec3d = std::array<double, 3>;

struct ColourSystem {
  std::vector<double> nm;      // the grid (the CMF file's)
  std::vector<double> x, y, z; // colour-matching functions on the grid
  std::vector<double> d65;     // CIE D65 on the grid (colord-data's)
  // XYZ -> linear sRGB: IEC 61966-2-1's matrix, its rows scaled so that D65 integrated on
  // this grid maps to exactly (1,1,1): clear glass under D65 stays white, not 0.3% off.
  double rgb_from_xyz[3][3];
  double xyz_from_rgb[3][3];
  Vec3d white; // XYZ of D65 on this grid, Y = 1 (the CIELAB white)

  // Normalised wavelength of the sigmoid polynomial: (nm - 360) / 470, in [0, 1].
  static double lambda_norm(double nm) { return (nm - 360.0) / 470.0; }
  Vec3d rgb(const Vec3d& xyz) const;
  Vec3d xyz(const Vec3d& rgb) const;
  Vec3d lab(const Vec3d& xyz) const; // CIELAB relative to `white`
  // XYZ of transmittance T (on the grid) under illuminant S (on the grid), scaled so that
  // T = 1 gives Y = 1.
  Vec3d xyz_under(const std::vector<double>& T, const std::vector<double>& S) const;
};

// Reads the tables on first use (errors name the file); the same object afterwards.
Result<const ColourSystem*> colour_system();

} // namespace vitrail::spectral
