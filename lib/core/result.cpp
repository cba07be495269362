#include "core/result.hpp"

namespace vitrail {

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  // Collapse runs of spaces and trim, so a folded multi-line library message reads well.
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out.push_back(c);
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '.')) out.pop_back();
  return out;
}

std::string Error::what() const {
  std::string m = one_line(message);
  if (subject.empty()) return m;
  return subject + ": " + m;
}

} // namespace vitrail
