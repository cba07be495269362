#include "segment/palette.hpp"

#include "core/srgb.hpp"

#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace vitrail::seg {
namespace {

struct Swatch {
  const char* name;
  int r, g, b; // sRGB, as the glass looks held against a white sky
};

// Cathedral and antique sheet glass, after the colour ranges of Kokomo, Lamberts and
// Wissmach sample sets: several densities per hue, the pale and clear glasses that fill
// backgrounds, and the browns and flesh tones that painted windows use.
constexpr Swatch cathedral[] = {
    {"clear", 238, 240, 234},       {"seedy clear", 222, 228, 222},  {"opal white", 232, 228, 214},
    {"pale straw", 242, 228, 170},  {"straw", 236, 208, 120},        {"lemon", 246, 226, 60},
    {"gold", 240, 180, 30},         {"amber", 212, 136, 30},         {"dark amber", 150, 84, 22},
    {"orange", 232, 110, 26},       {"flame red", 206, 42, 30},      {"ruby", 150, 16, 32},
    {"pink", 236, 164, 172},        {"rose", 196, 80, 120},          {"lavender", 182, 164, 212},
    {"violet", 118, 62, 150},       {"purple", 78, 30, 98},          {"pale blue", 176, 208, 232},
    {"sky blue", 100, 160, 214},    {"medium blue", 40, 92, 172},    {"cobalt", 22, 42, 140},
    {"midnight blue", 16, 26, 78},  {"turquoise", 40, 168, 176},     {"aqua", 126, 200, 198},
    {"pale green", 194, 222, 164},  {"spring green", 124, 190, 92},  {"emerald", 22, 128, 62},
    {"dark green", 16, 74, 36},     {"olive", 112, 120, 42},         {"teal", 22, 108, 100},
    {"silver grey", 184, 184, 178}, {"grey", 122, 122, 118},         {"smoke", 62, 62, 62},
    {"peach", 240, 192, 152},       {"tan", 200, 160, 112},          {"brown", 120, 70, 36},
    {"dark brown", 68, 40, 22},     {"sable", 26, 26, 30},
};

// Mould's heraldic tinctures (two metals, five colours) and the three stains.
constexpr Swatch heraldic[] = {
    {"or", 238, 188, 40},     {"argent", 234, 234, 228}, {"gules", 188, 22, 32},
    {"azure", 30, 72, 170},   {"vert", 22, 120, 52},     {"purpure", 110, 42, 120},
    {"sable", 30, 30, 32},    {"tenne", 196, 108, 32},   {"sanguine", 128, 22, 22},
    {"murrey", 128, 32, 72},
};

Glass make_glass(std::string name, int r, int g, int b) {
  Glass gl;
  gl.name = std::move(name);
  const int v[3] = {r, g, b};
  for (int c = 0; c < 3; ++c) gl.linear[c] = static_cast<float>(srgb_to_linear(v[c] / 255.0));
  gl.lab = linear_rgb_to_lab(gl.linear[0], gl.linear[1], gl.linear[2]);
  return gl;
}

template <std::size_t N> Palette builtin(const char* name, const Swatch (&s)[N]) {
  Palette p;
  p.name = name;
  for (const auto& w : s) p.glasses.push_back(make_glass(w.name, w.r, w.g, w.b));
  return p;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool parse_byte(const std::string& t, int& out) {
  if (t.empty() || t.size() > 3) return false;
  for (char ch : t)
    if (ch < '0' || ch > '9') return false;
  out = std::stoi(t);
  return out <= 255;
}

// The user's text in a message: at most 60 bytes of it (a line of a binary file can be
// any length; Error::what() escapes what is not printable).
std::string quoted(const std::string& text) {
  constexpr std::size_t max_shown = 60;
  if (text.size() <= max_shown) return "'" + text + "'";
  std::size_t cut = max_shown;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut; // whole characters
  return "'" + text.substr(0, cut) + "...' (" + std::to_string(text.size()) + " bytes)";
}

int hex_digit(char ch) {
  if (ch >= '0' && ch <= '9') return ch - '0';
  if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
  if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
  return -1;
}

} // namespace

Result<Palette> parse_palette(const std::string& text, const std::string& source) {
  Palette p;
  p.name = source;
  // A UTF-8 byte-order mark, as some editors write, is not part of the first line.
  const bool bom = text.rfind("\xEF\xBB\xBF", 0) == 0;
  std::istringstream in(bom ? text.substr(3) : text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number);
    // Comments: ';' anywhere, '#' when it does not start a colour ('#' then a space or end).
    if (const auto sc = line.find(';'); sc != std::string::npos) line.erase(sc);
    for (std::size_t h = line.find('#'); h != std::string::npos; h = line.find('#', h + 1))
      if (h + 1 >= line.size() || line[h + 1] == ' ' || line[h + 1] == '\t' || line[h + 1] == '#') {
        line.erase(h);
        break;
      }
    line = trim(line);
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string first;
    words >> first;
    int rgb[3] = {0, 0, 0};
    if (first[0] == '#') {
      if (first.size() != 7)
        return Error::input(where, "expected '#RRGGBB [name]', got " + quoted(first));
      for (int c = 0; c < 3; ++c) {
        const int hi = hex_digit(first[1 + 2 * c]), lo = hex_digit(first[2 + 2 * c]);
        if (hi < 0 || lo < 0) return Error::input(where, quoted(first) + " is not a hex colour");
        rgb[c] = hi * 16 + lo;
      }
    } else {
      std::string g, b;
      words >> g >> b;
      if (!parse_byte(first, rgb[0]) || !parse_byte(g, rgb[1]) || !parse_byte(b, rgb[2]))
        return Error::input(where, "expected 'R G B [name]' with integers 0-255 or '#RRGGBB "
                                   "[name]', got " + quoted(line));
    }
    std::string name;
    std::getline(words, name);
    name = trim(name);
    if (name.empty()) name = "glass " + std::to_string(p.glasses.size() + 1);
    p.glasses.push_back(make_glass(name, rgb[0], rgb[1], rgb[2]));
  }
  if (p.glasses.empty()) return Error::input(source, "palette has no colours");
  return p;
}

Result<Palette> load_palette(const std::string& spec) {
  if (spec == "cathedral") return builtin("cathedral", cathedral);
  if (spec == "heraldic") return builtin("heraldic", heraldic);
  if (spec == "photo") {
    Palette p;
    p.name = "photo";
    p.from_photo = true;
    return p;
  }
  struct stat st {};
  if (::stat(spec.c_str(), &st) != 0)
    return Error::usage("--palette", "'" + spec + "' is neither cathedral, heraldic, photo nor a "
                                     "palette file that exists");
  if (S_ISDIR(st.st_mode)) return Error::input(spec, "is a folder, not a palette file");
  // Read at most max_bytes + 1: a device (/dev/zero) or a huge file must not be read forever.
  constexpr std::size_t max_bytes = std::size_t(4) << 20; // 4 MiB: ~250000 glasses
  std::ifstream f(spec, std::ios::binary);
  if (!f) return Error::input(spec, "cannot be opened");
  std::string text(max_bytes + 1, '\0');
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (f.bad()) return Error::input(spec, "cannot be read");
  text.resize(static_cast<std::size_t>(f.gcount()));
  if (text.size() > max_bytes) return Error::input(spec, "is over 4 MiB: not a palette file");
  return parse_palette(text, spec);
}

std::size_t nearest_glass(const Palette& palette, const Lab& lab) {
  std::size_t best = 0;
  double best_d = 1e300;
  for (std::size_t k = 0; k < palette.glasses.size(); ++k) {
    const Lab& g = palette.glasses[k].lab;
    const double dL = 0.6 * (lab.L - g.L), da = lab.a - g.a, db = lab.b - g.b;
    const double d = dL * dL + da * da + db * db;
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

} // namespace vitrail::seg
