// The direct sun as a light: its direction in the window's frame (docs/geometry.md) and
// its colour and strength after the atmosphere, from the solar elevation.
#pragma once

#include "params/params.hpp"

namespace vitrail {

// Unit vector towards the sun in east-north-up coordinates.
Vec3 sun_vector_enu(double azimuth_deg, double elevation_deg);

// The window faces azimuth `facing_deg` (its outside face looks that way).  Returns the light
// direction L = (s.x, s.y, s.z) in the window's frame: x right and y up as seen from the room,
// z into the room; the window is lit from outside when L.z < 0 (s.f > 0).
Vec3 window_light_dir(const Vec3& sun_enu, double facing_deg);

struct SunLight {
  Vec3 color;                 // linear RGB, white-balanced to the sun at the zenith = (1,1,1)
  double relative_luminance;  // luminance relative to the sun at the zenith
  double cct_kelvin;          // correlated colour temperature (McCamy), 0 below the horizon
  double air_mass;            // Kasten & Young (1989), infinite below the horizon
};

// Direct-beam attenuation through a clear atmosphere of the given turbidity (Rayleigh and
// Angstrom aerosol scattering and ozone absorption per wavelength, after Preetham 1999),
// integrated against CIE 1931 colour matching functions (Wyman, Sloan & Shirley's 2013
// analytic fit).  apparent_elevation_deg <= 0: no direct sun.
SunLight sun_light(double apparent_elevation_deg, double turbidity = 3.0);

// The direct sun's spectral irradiance at `nm` after `air_mass` atmospheres of the given
// turbidity (relative units: a 5900 K black body above the atmosphere, Rayleigh, aerosol
// and ozone attenuation as in sun_light()).  The physical model's light in sequences.
double sun_beam_spectrum(double nm, double air_mass, double turbidity = 3.0);

// Relative optical air mass at an apparent elevation (Kasten & Young 1989); infinite at and
// below the horizon.
double air_mass(double apparent_elevation_deg);

// How much of its daytime brightness the clear sky has: 0 at the end of civil twilight
// (elevation -6 degrees), 1 from 20 degrees up, smooth in between (a smoothstep; sky
// brightness follows the sun's elevation roughly so, not a sky model).
double daylight_fraction(double apparent_elevation_deg);

} // namespace vitrail
