// --pattern FILE.svg: the cartoon at full size, in millimetres (design.md §9).
#include "core/xml_escape.hpp"
#include "cartoon/pattern.hpp"
#include "cartoon/pattern_layout.hpp"

#include <cstdio>
#include <string>

namespace vitrail::cartoon {
namespace {

std::string svg_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  // 12.50 -> 12.5, 3.00 -> 3: shorter files, the same hundredths of a millimetre.
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

void svg_path_data(std::string& d, const std::vector<Pt>& pts, bool closed) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    d += i == 0 ? "M" : i == 1 ? " L" : " ";
    d += svg_number(pts[i].x) + "," + svg_number(pts[i].y);
  }
  if (closed) d += " Z";
}

} // namespace

Status write_pattern_svg(const Pattern& p, const std::string& path, PendingFiles* defer) {
  const KeyLayout key = key_layout(p);
  const double total_h = p.height_mm + key.height_mm;
  std::string s;
  s.reserve(1 << 20);
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(p.width_mm) + "mm\" height=\"" + svg_number(total_h) +
       "mm\" viewBox=\"0 0 " + svg_number(p.width_mm) + " " + svg_number(total_h) + "\">\n";
  s += "<title>vitrail cartoon: " + std::to_string(p.pieces.size()) + " pieces, " + svg_number(p.width_mm) + " x " +
       svg_number(p.height_mm) + " mm</title>\n";
  s += "<desc>Full size, in millimetres: print at 100%. Each piece's path is its cut line, the lead's centreline "
       "moved in by half the came's heart (" + svg_number(p.heart_mm) + " mm); the lead is drawn at each came's face width (" +
       svg_number(p.face_mm) + " mm between pieces, wider where a path says so: outlines and the border). The window is the top " + svg_number(p.height_mm) + " mm; the key is below it.</desc>\n";
  s += "<g id=\"pieces\" stroke=\"#000\" stroke-width=\"0.25\" fill-rule=\"evenodd\">\n";
  for (const CutPiece& c : p.pieces) {
    std::string d;
    for (const auto& path_mm : c.cut) {
      if (!d.empty()) d += " ";
      svg_path_data(d, path_mm, true);
    }
    s += "<path id=\"piece-" + std::to_string(c.id) + "\" fill=\"" + c.colour + "\" data-glass=\"" + xml_escape(c.glass) +
         "\" d=\"" + d + "\"/>\n";
  }
  s += "</g>\n";
  s += "<g id=\"lead\" fill=\"none\" stroke=\"#303030\" stroke-opacity=\"0.55\" stroke-width=\"" + svg_number(p.face_mm) +
       "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  for (const LeadLine& line : p.lead) {
    const auto& curve = line.pts;
    std::string d;
    const bool closed = curve.size() > 2 && curve.front().x == curve.back().x && curve.front().y == curve.back().y;
    svg_path_data(d, curve, closed);
    // A wider came (an outline, the border) says its own width; the group's is the inside came's.
    const std::string width = line.face_mm != p.face_mm ? "\" stroke-width=\"" + svg_number(line.face_mm) : "";
    s += "<path d=\"" + d + width + "\"/>\n";
  }
  s += "</g>\n";
  s += "<g id=\"numbers\" font-family=\"sans-serif\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#000\" "
       "stroke=\"#fff\" stroke-width=\"0.6\" paint-order=\"stroke\">\n";
  for (const CutPiece& c : p.pieces)
    s += "<text x=\"" + svg_number(c.label.x) + "\" y=\"" + svg_number(c.label.y) + "\" font-size=\"" + svg_number(number_size_mm(c)) +
         "\">" + std::to_string(c.id) + "</text>\n";
  s += "</g>\n";
  s += "<g id=\"key\" font-family=\"sans-serif\" font-size=\"" + svg_number(key.font_mm) + "\">\n";
  s += "<text x=\"" + svg_number(key.margin_mm) + "\" y=\"" + svg_number(p.height_mm + key.margin_mm + key.font_mm) + "\">" +
       xml_escape(key.title) + "</text>\n";
  for (const KeyEntry& e : key.entries) {
    const double y = p.height_mm + e.y_mm;
    s += "<rect x=\"" + svg_number(e.x_mm) + "\" y=\"" + svg_number(y) + "\" width=\"" + svg_number(key.swatch_mm) + "\" height=\"" +
         svg_number(key.swatch_mm) + "\" fill=\"" + e.colour + "\" stroke=\"#000\" stroke-width=\"0.2\"/>\n";
    s += "<text x=\"" + svg_number(e.x_mm + key.swatch_mm + 2) + "\" y=\"" + svg_number(y + key.swatch_mm * 0.75) + "\">" +
         xml_escape(e.text) + "</text>\n";
  }
  s += "</g>\n</svg>\n";
  return write_file_atomically(path, s, defer);
}

} // namespace vitrail::cartoon
