// The physical model in the browser window: each glass colour's spectrum, as the sigmoid
// coefficients that lib/spectral fits (Jakob & Hanika 2019), for the colours the page's glass
// texture holds.  Per pixel the page reads an index (an 8-bit RGB texture: low, middle and
// high byte) into a palette of coefficients (float RGB), so the float data stay one entry
// per colour, not three floats per pixel.
//
// The colours are fitted exactly as `relight --model physical` fits the map that the page's
// textures decode to (decode_page_map): the same set of colours, so the same coefficients,
// and a page and the CPU agree on that map.
#pragma once

#include "core/result.hpp"
#include "web/page_textures.hpp"

#include <cstdint>
#include <vector>

namespace vitrail {

struct PageSpectra {
  std::vector<std::uint8_t> index; // interleaved RGB, the palette entry of each pixel
  std::vector<float> palette;      // 3 floats an entry, padded to palette_width x palette_height
  int entries = 0, palette_width = 0, palette_height = 0;
};

// Fails only when the CIE tables that the fit needs cannot be read (colord-data).
Result<PageSpectra> page_spectra(const PageTextures& textures, int threads);

} // namespace vitrail
