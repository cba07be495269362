// What the SVG and the PDF cartoon lay out alike: the key of glasses (its entries' text,
// swatch colour and place) and the size of each piece's number.
#pragma once

#include "cartoon/pattern.hpp"

#include <string>
#include <vector>

namespace vitrail::cartoon {

struct KeyEntry {
  double x_mm = 0, y_mm = 0; // the swatch's top left, from the key's top left
  std::string colour, text;
};

struct KeyLayout {
  double height_mm = 0, width_mm = 0, margin_mm = 8, font_mm = 4, swatch_mm = 6;
  std::string title;          // the window's totals
  std::vector<KeyEntry> entries;
};

// The key laid out in columns across `width_mm` (the window's width by default).
KeyLayout key_layout(const Pattern& p, double width_mm = 0);

// A piece's number: large enough to read, small enough to sit inside the piece.
double number_size_mm(const CutPiece& c);

} // namespace vitrail::cartoon
