#include "segment/palette.hpp"

#include "core/srgb.hpp"

#include <algorithm>
#include <cmath>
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
    {"clear", 246, 247, 242},       {"seedy clear", 226, 232, 226},  {"opal white", 234, 230, 216},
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
    // The muted and mixed tones of the larger sample sets (streaky and antique glass in
    // earth colours, dusky blues and greens), without which a photo's shadows and fur
    // would have only the pure hues above to go to.
    {"ivory", 245, 238, 210},       {"honey", 220, 170, 80},         {"ochre", 196, 150, 60},
    {"caramel", 170, 110, 50},      {"cinnamon", 140, 80, 40},       {"chocolate", 90, 50, 30},
    {"rust", 160, 72, 36},          {"terracotta", 190, 100, 70},    {"salmon", 232, 140, 120},
    {"coral", 230, 110, 90},        {"blush", 240, 200, 196},        {"wine", 110, 20, 40},
    {"plum", 100, 40, 80},          {"aubergine", 60, 30, 55},       {"mauve", 170, 120, 150},
    {"lilac", 200, 180, 220},       {"heather", 140, 110, 150},      {"navy", 20, 30, 70},
    {"denim", 60, 90, 130},         {"slate blue", 90, 110, 150},    {"steel blue", 120, 150, 180},
    {"powder blue", 200, 220, 235}, {"seafoam", 160, 210, 180},      {"jade", 60, 150, 110},
    {"midnight green", 20, 50, 45}, {"forest", 40, 90, 50},          {"moss", 96, 108, 58},
    {"sage", 150, 164, 120},        {"khaki", 180, 168, 110},        {"lime", 170, 210, 60},
    {"taupe", 140, 120, 100},       {"charcoal", 45, 45, 50},
    // Bold glass, as studios stock it (issue 28, item 6): selenium reds and oranges, gold
    // pinks and magentas, royal blue, a bright green.  Without them a saturated photo went to
    // the nearest dull glass: a magenta fish to lilac, a red kite's panel to rose.
    {"selenium red", 214, 24, 18},  {"selenium orange", 246, 110, 10}, {"gold pink", 224, 72, 168},
    {"magenta", 196, 36, 150},      {"cranberry", 160, 20, 70},      {"royal blue", 30, 60, 190},
    {"bright green", 40, 170, 50},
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

namespace {

double chroma(const Lab& c) { return std::hypot(c.a, c.b); }

// The matching distance (squared): lightness at 0.7, chroma at 1 when the glass is duller
// than the region and 0.7 when it is richer, hue (the chroma-scaled hue difference, CIE's
// Delta H) at 1.6.  (Tuned on 16 photos not shipped here, scripts/judge_windows.sh: the
// flat window's 24-block median Delta E from its photo is 2.2-9.8.)
double match_distance(const Lab& region, const Lab& glass) {
  const double dL = region.L - glass.L;
  const double cr = chroma(region), cg = chroma(glass), dC = cr - cg;
  const double da = region.a - glass.a, db = region.b - glass.b;
  const double dH2 = std::max(0.0, da * da + db * db - dC * dC);
  const double wC = cg > cr ? 0.7 : 1.0;
  return 0.49 * dL * dL + wC * wC * dC * dC + 2.56 * dH2;
}

constexpr double neutral_region_chroma = 5, neutral_glass_chroma = 6;
constexpr double lightness_gap = 20; // L*: no sheet nearer than this, and lightness decides

} // namespace

SheetTable sheet_table(const Palette& palette, double ref_thickness_mm) {
  SheetTable t;
  for (std::size_t k = 0; k < palette.glasses.size(); ++k) {
    const Glass& g = palette.glasses[k];
    for (double d = min_sheet_mm; d <= max_sheet_mm + 1e-9; d += 0.1) {
      const double e = d / ref_thickness_mm;
      GlassChoice c;
      c.glass = k;
      c.thickness_mm = d;
      for (int ch = 0; ch < 3; ++ch) c.shown[ch] = static_cast<float>(std::pow(static_cast<double>(g.linear[ch]), e));
      t.sheets.push_back(c);
      t.lab.push_back(linear_rgb_to_lab(c.shown[0], c.shown[1], c.shown[2]));
    }
  }
  return t;
}

GlassChoice choose_sheet(const Palette& palette, const SheetTable& table, const Lab& lab) {
  // A palette with no glass of the region's lightness (no dark glass for a black ground) is
  // matched by lightness first (issue 22, item 4): among the sheets within 5 L* of the
  // nearest lightness there is; otherwise the chroma and hue terms could make clear glass,
  // the brightest there is, the nearest to black.
  double nearest_L = 1e300;
  for (const Lab& l : table.lab) nearest_L = std::min(nearest_L, std::fabs(l.L - lab.L));
  const bool by_lightness = nearest_L > lightness_gap;
  GlassChoice best;
  double best_d = 1e300;
  const bool coloured = chroma(lab) >= neutral_region_chroma;
  for (int pass = 0; pass < 2 && best_d == 1e300; ++pass) {
    for (std::size_t i = 0; i < table.sheets.size(); ++i) {
      const GlassChoice& c = table.sheets[i];
      if (by_lightness && std::fabs(table.lab[i].L - lab.L) > nearest_L + 5) continue;
      // First pass: a coloured region considers coloured glass only (unless there is none).
      if (pass == 0 && coloured && chroma(palette.glasses[c.glass].lab) < neutral_glass_chroma) continue;
      const double dist = match_distance(lab, table.lab[i]);
      if (dist < best_d) best_d = dist, best = c;
    }
  }
  return best;
}

GlassChoice choose_sheet(const Palette& palette, const Lab& lab, double ref_thickness_mm) {
  return choose_sheet(palette, sheet_table(palette, ref_thickness_mm), lab);
}

std::size_t nearest_glass(const Palette& palette, const Lab& lab) { return choose_sheet(palette, lab, 3.0).glass; }

} // namespace vitrail::seg
