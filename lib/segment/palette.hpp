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

// How a glazier matches a piece to glass: the hue and saturation first, then the sheet's
// density, by its thickness (2-6 mm, real sheet glass): a sheet that shows colour P at the
// reference thickness d_ref shows P^(d/d_ref) at d (Bouguer-Lambert).  Colours are
// compared in CIELAB with the hue weighted up and a glass richer than the region forgiven
// more than a duller one (a shadow of a coloured thing is deep glass of its hue), and a
// region with any real colour (chroma >= 5) never gets a neutral glass (chroma < 6).  Where
// no sheet comes within 20 L* of the region's lightness (a palette without dark glass, for
// a black ground), the sheets nearest in lightness are the only ones considered.
struct GlassChoice {
  std::size_t glass = 0;
  double thickness_mm = 3;
  float shown[3] = {1, 1, 1}; // linear RGB the sheet shows at that thickness
};
constexpr double min_sheet_mm = 2, max_sheet_mm = 6;
GlassChoice choose_sheet(const Palette& palette, const Lab& lab, double ref_thickness_mm);

// Every sheet choose_sheet considers (each glass at 2-6 mm in steps of 0.1 mm, in that order)
// with its CIELAB, computed once for a window's many pieces.
struct SheetTable {
  std::vector<GlassChoice> sheets;
  std::vector<Lab> lab;
};
SheetTable sheet_table(const Palette& palette, double ref_thickness_mm);
// The same choice as choose_sheet, from the table.
GlassChoice choose_sheet(const Palette& palette, const SheetTable& table, const Lab& lab);

// A region farther than this (CIE76 Delta E) from the sheet it is given is one the palette
// cannot show: segment warns of such pieces (issue 22, item 4).
constexpr double far_from_palette_delta_e = 25;

// The glass of choose_sheet (what a piece of colour `lab` is made of).
std::size_t nearest_glass(const Palette& palette, const Lab& lab);

} // namespace vitrail::seg
