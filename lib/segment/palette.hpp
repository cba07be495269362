// Glass palettes and matching a piece's colour to a glass (docs/segmentation.md).
//
// Palette file format (--palette FILE): one glass per line, either 'R G B [name]' with three
// integers 0-255 (sRGB, the colour the glass shows against white light) or '#RRGGBB [name]'.
// Blank lines and everything after '#' followed by a space, or after ';', are comments.
// Errors name the file and the line.
#pragma once

#include "core/result.hpp"
#include "segment/colour.hpp"

#include <string>
#include <vector>

namespace vitrail::seg {

struct Glass {
  std::string name;
  float linear[3]; // transmittance at the reference thickness, linear RGB
  Lab lab;
};

struct Palette {
  std::string name;
  bool from_photo = false; // 'photo': each piece keeps its own mean colour
  std::vector<Glass> glasses;
};

// 'cathedral', 'heraldic', 'photo', or a file.  Usage errors name --palette; file errors
// name 'FILE:LINE'.
Result<Palette> load_palette(const std::string& spec);

// Parses palette text (the file's contents); `source` names it in errors.
Result<Palette> parse_palette(const std::string& text, const std::string& source);

// Index of the glass nearest to `lab` (lightness weighted down: a glazier matches hue and
// saturation first, since the light behind the window sets the brightness).
std::size_t nearest_glass(const Palette& palette, const Lab& lab);

} // namespace vitrail::seg
