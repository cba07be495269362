// Text for XML and HTML: the five characters that markup gives a meaning replaced by their
// entities (the cartoon's SVG, the browser window's page).
#pragma once

#include <string>

namespace vitrail {

inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    case '\'': out += "&apos;"; break;
    default: out += c;
    }
  }
  return out;
}

} // namespace vitrail
