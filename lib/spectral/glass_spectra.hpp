// The spectra of a map's glass: every distinct colour of the map is fitted once (sigmoid
// polynomial, lib/spectral/sigmoid_fit.hpp) and each pixel gets its colour's coefficients.
#pragma once

#include "core/planes.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "spectral/colour_system.hpp"

namespace vitrail::spectral {

struct GlassSpectraStats {
  std::size_t distinct_colours = 0; // fits made
  double worst_delta_e = 0;         // CIELAB error of the worst fit
};

// Fills `out` (3 planes c0, c1, c2 at the map's size; lead pixels get 0).  Colours are told
// apart at 12 bits per sRGB-encoded channel (steps of 1/4095: invisible; a map painted with
// every colour of a photo still fits in seconds), fitted in parallel with warm starts.
GlassSpectraStats fit_glass_spectra(const ColourSystem& cs, const MapSource& map, Planes& out, int first_plane,
                                    int threads);

} // namespace vitrail::spectral
