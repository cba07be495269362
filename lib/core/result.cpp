#include "core/result.hpp"

#include <cstdio>

namespace vitrail {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 when the bytes there are not
// one (stray continuation byte, overlong form, surrogate, beyond U+10FFFF, cut short).
std::size_t utf8_sequence(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF; // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

void append_escape(std::string& out, unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", c);
  out += buf;
}

// Control characters and bytes that are not UTF-8 written as \xNN, so that text quoted from a
// file (a NUL, an escape sequence, binary garbage) can neither cut nor colour nor split the
// line.  `fold_space`: newlines and tabs become single spaces (a library's multi-line message).
std::string printable(const std::string& text, bool fold_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (fold_space && (c == ' ' || c == '\n' || c == '\r' || c == '\t')) {
      // Collapse runs of spaces and drop leading ones, so a folded message reads well.
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
      ++i;
    } else if (c < 0x20 || c == 0x7F) {
      append_escape(out, c);
      ++i;
    } else if (c < 0x80) {
      out.push_back(static_cast<char>(c));
      ++i;
    } else if (const std::size_t n = utf8_sequence(text, i)) {
      out.append(text, i, n);
      i += n;
    } else {
      append_escape(out, c);
      ++i;
    }
  }
  return out;
}

// A message longer than this is cut: an error line quotes the user's text, and a 200 KB line
// read from a binary file is not a clear message.
constexpr std::size_t max_message_bytes = 1000;

} // namespace

std::string one_line(std::string text) {
  std::string out = printable(text, true);
  while (!out.empty() && (out.back() == ' ' || out.back() == '.')) out.pop_back();
  return out;
}

std::string Error::what() const {
  std::string m = one_line(message);
  if (m.size() > max_message_bytes) {
    std::size_t cut = max_message_bytes;
    while (cut > 0 && (static_cast<unsigned char>(m[cut]) & 0xC0) == 0x80) --cut; // not inside a character
    m = m.substr(0, cut) + "... (" + std::to_string(m.size() - cut) + " more bytes)";
  }
  if (subject.empty()) return m;
  return printable(subject, false) + ": " + m;
}

} // namespace vitrail
