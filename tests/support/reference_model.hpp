// An independent evaluation of docs/geometry.md and docs/models.md, written from the contract's text in
// double precision with the tangent/sine form of Fresnel: the tests' yardstick for the
// shared model (which is float, in cosine form, with polynomial exp2/log2).
#pragma once

#include "mapsource/map_source.hpp"
#include "params/params.hpp"

#include <array>

namespace vitrail::test {

struct RefScene {
  bool point_light = false;
  std::array<double, 3> light{0.3, 0.45, -1}; // direction (any length) or position (m)
  bool perspective = true;
  std::array<double, 3> eye{0, 0, 1.5};       // position (m) or direction (any length)
  double intensity = 1;
  std::array<double, 3> light_color{1, 1, 1};
  double eta = 1.5, n = 20, ref_thickness = 3, window_width = 1;
  std::array<double, 3> sky{0, 0, 0}; // --sky: A (1 - F(theta_v)) C_g T(theta_v) per unit
};

// The same scene as vitrail's parameters (what the command line would set), for rendering it
// with the library while the reference evaluates it independently.
Params scene_params(const RefScene& s);

// F(theta1) from eq. 3-5 in the tangent/sine form, with its limits at 0 and 90 degrees.
double reference_fresnel(double theta1_rad, double eta);

// C_final at pixel (i, j) of the map, linear.
std::array<double, 3> reference_pixel(const MapSource& map, int i, int j, const RefScene& s);

// The direct beam behind pixel (i, j) under a directional light, as irradiance normal to the
// beam: what eq. 6-9 let through, E A C_g (1 - F) T, without the viewing lobe C_d + C_h
// (the light pools, lib/room).
std::array<double, 3> reference_beam(const MapSource& map, int i, int j, const RefScene& s);

} // namespace vitrail::test
