// --cut-list FILE.csv: the bill of materials, one row per piece (design.md §9).
#include "cartoon/pattern.hpp"

#include <cstdio>

namespace vitrail::cartoon {
namespace {

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

} // namespace

Status write_cut_list(const Pattern& p, const std::string& path, PendingFiles* defer) {
  std::string s = "piece,glass,colour,area_mm2,perimeter_mm,width_mm,height_mm,min_width_mm\n";
  char buf[160];
  for (const CutPiece& c : p.pieces) {
    std::snprintf(buf, sizeof buf, ",%.1f,%.1f,%.1f,%.1f,%.1f\n", c.area_mm2, c.perimeter_mm, c.width_mm, c.height_mm,
                  c.min_width_mm);
    s += std::to_string(c.id) + "," + csv_field(c.glass) + "," + c.colour + buf;
  }
  return write_file_atomically(path, s, defer);
}

} // namespace vitrail::cartoon
