// The map as the browser window (lib/web/window_page) carries it: three 8-bit RGB textures,
// stored in the page as PNG.  A 12-megapixel map is 430 MB of floats; these are what a page
// can hold and a browser can decode.
//
//   glass:  the sRGB-encoded glass colour C_g (R, G, B): 8-bit sRGB keeps dark glass, where
//           Bouguer-Lambert is most sensitive, within a few percent, as a linear code could not
//   cover:  coverage A, paint P, and the thickness d as a code over the map's own range
//           [thickness_lo_mm, thickness_hi_mm]
//   normal: the unit normal as (N + 1) / 2, renormalised by the page
//
// decode_page_map() turns the textures back into the map the page sees, with the formulas
// of the page's shader (lib/web/page/page_inputs.glsl): the browser test relights it on the CPU
// and compares, so what it measures is the WebGL pass and not the quantisation.
#pragma once

#include "core/result.hpp"
#include "mapsource/map_source.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vitrail {

struct PageTextures {
  int width = 0, height = 0;
  std::vector<std::uint8_t> glass, cover, normal; // interleaved RGB, rows top to bottom
  float thickness_lo_mm = 3, thickness_hi_mm = 3;
};

PageTextures quantise_for_page(const MapSource& map, int threads);

// The map that the page's shader reads from these textures: C_g, A, paint, thickness and
// normal decoded; tiles and the header copied from `like`.
MapSource decode_page_map(const PageTextures& textures, const MapSource& like);

// One texture as a PNG file's bytes (8-bit RGB, no colour chunks: the page decodes the
// codes as they are).  Errors name `what`.
Result<std::string> encode_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height,
                                   const std::string& what);

std::string base64(const std::string& bytes);

} // namespace vitrail
