// The CIE tables that the physical model integrates against, read at run time from Debian's
// colord-data package (GPL data: installed by scripts/setup.sh, never copied into vitrail):
//   /usr/share/colord/cmf/CIE1931-2deg-XYZ.cmf    CIE 1931 2-degree colour-matching functions
//   /usr/share/colord/illuminant/CIE-<name>.sp     CIE illuminants (D50, D55, D65, A, ...)
// VITRAIL_COLORD_DIR replaces /usr/share/colord (tests point it at broken copies).
#pragma once

#include "core/result.hpp"

#include <string>
#include <vector>

namespace vitrail::spectral {

// Values on a regular wavelength grid: values[k] at start_nm + k * step_nm.
struct Sampled {
  double start_nm = 0, step_nm = 5;
  std::vector<double> values;

  double end_nm() const { return start_nm + step_nm * static_cast<double>(values.size() - 1); }
  // Linear interpolation; 0 outside the grid.
  double at(double nm) const;
};

struct Cmf {
  Sampled x, y, z; // same grid
};

std::string colord_dir();

// The CIE 1931 2-degree observer.  Errors name the file (and say to install colord-data).
Result<Cmf> cie1931_cmf();
// A CIE illuminant shipped by colord-data: "D65", "D50", "D55", "A", ...
Result<Sampled> cie_illuminant(const std::string& name);

// Parses colord's CMF/SPECT text format (exposed for the tests and the fuzzer).
Result<std::vector<Sampled>> parse_colord_spectra(const std::string& text, const std::string& subject);

} // namespace vitrail::spectral
