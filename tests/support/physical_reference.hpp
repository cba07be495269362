// An independent evaluation of the whole physical pixel (--model physical), in double
// precision on the colour-matching functions' own 5 nm grid, written from the physics and
// not from lib/model/physical_model.glsl: Fresnel per polarisation in the tangent/sine form,
// the slab's inter-reflections summed bounce by bounce, Bouguer-Lambert per wavelength, the
// CIE 1931 integral under the light, the energy-conserving lobe, the point light's 1/r^2.
// The renderer integrates 32 bands in float instead; the tests compare the two.
//
// What it takes from the library is data only: the CIE tables and light spectra
// (lib/spectral, read from colord-data) and each glass colour's fitted sigmoid coefficients
// (the prepared map's; the fit itself is tested against its CIELAB targets elsewhere).
#pragma once

#include "relight/prepared_map.hpp"
#include "spectral/colour_system.hpp"
#include "support/reference_model.hpp"

#include <array>
#include <string>
#include <vector>

namespace vitrail::test {

struct PhysicalRefLight {
  std::vector<double> spectrum; // on the colour system's grid
  double diffusion = 0.5;       // --diffusion
};

// Linear sRGB of the glass spectrum T(lambda)^k (sigmoid coefficients c) under D65 on the
// 5 nm grid: what the renderer's 32 bands are held to.
spectral::Vec3d reference_sigmoid_rgb(const spectral::ColourSystem& cs, const spectral::Vec3d& c, double k = 1.0);

// CIELAB hue angle h_ab in degrees, [0, 360).
double lab_hue_deg(const spectral::Vec3d& lab);

// The light spectrum named as on the command line (d65, d50, a, blackbody at `cct`).
PhysicalRefLight physical_ref_light(const spectral::ColourSystem& cs, const std::string& name, double cct,
                                    double diffusion);

// C_final at pixel (i, j): `map` gives A, the thickness and N; `prepared` (a physical
// preparation of the same map) gives the glass's sigmoid coefficients.
std::array<double, 3> reference_physical_pixel(const spectral::ColourSystem& cs, const MapSource& map,
                                               const PreparedMap& prepared, int i, int j, const RefScene& s,
                                               const PhysicalRefLight& light);

} // namespace vitrail::test
