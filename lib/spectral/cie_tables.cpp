#include "spectral/cie_tables.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

namespace vitrail::spectral {
namespace {

constexpr std::size_t max_table_bytes = 1 << 20; // the real files are a few kB

Result<std::string> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Error::input(path, "cannot be read (the physical model needs Debian's colord-data package: "
                              "apt-get install colord-data)");
  std::string text;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_table_bytes) return Error::input(path, "is too large for a spectral table");
  }
  return text;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

} // namespace

double Sampled::at(double nm) const {
  if (values.empty() || nm < start_nm || nm > end_nm()) return 0.0;
  const double u = (nm - start_nm) / step_nm;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(u));
  if (k + 1 >= values.size()) return values.back();
  const double f = u - static_cast<double>(k);
  return values[k] + f * (values[k + 1] - values[k]);
}

std::string colord_dir() {
  const char* env = std::getenv("VITRAIL_COLORD_DIR");
  return env && *env ? std::string(env) : std::string("/usr/share/colord");
}

Result<std::vector<Sampled>> parse_colord_spectra(const std::string& text, const std::string& subject) {
  std::istringstream in(text);
  std::string line;
  double start = -1, end = -1, bands = -1;
  std::vector<Sampled> sets;
  bool in_data = false, in_format = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    if (in_format) {
      if (key == "END_DATA_FORMAT") in_format = false;
      continue;
    }
    if (key == "BEGIN_DATA_FORMAT") { in_format = true; continue; }
    if (key == "BEGIN_DATA") {
      if (start < 0 || end <= start || bands < 2)
        return Error::input(subject, "has data before a valid SPECTRAL_START_NM/END_NM/BANDS header");
      in_data = true;
      continue;
    }
    if (key == "END_DATA") { in_data = false; continue; }
    if (in_data) {
      Sampled s;
      s.start_nm = start;
      s.step_nm = (end - start) / (bands - 1);
      std::string w = key;
      do {
        double v;
        if (!parse_number(w, v)) return Error::input(subject, "has a value that is not a number: '" + w + "'");
        s.values.push_back(v);
      } while (words >> w);
      if (s.values.size() != static_cast<std::size_t>(bands))
        return Error::input(subject, "has a data row of " + std::to_string(s.values.size()) + " values, not " +
                                         std::to_string(static_cast<long>(bands)));
      sets.push_back(std::move(s));
      continue;
    }
    std::string value;
    words >> value;
    double v = 0;
    if (key == "SPECTRAL_START_NM" && parse_number(value, v)) start = v;
    if (key == "SPECTRAL_END_NM" && parse_number(value, v)) end = v;
    if (key == "SPECTRAL_BANDS" && parse_number(value, v) && v >= 2 && v <= 10000 && std::floor(v) == v) bands = v;
  }
  if (sets.empty()) return Error::input(subject, "holds no spectral data");
  return sets;
}

Result<Cmf> cie1931_cmf() {
  // Read once per process: every map and frame uses the same observer.
  static std::once_flag once;
  static Result<Cmf> cached = Error::runtime("", "");
  std::call_once(once, [] {
    const std::string path = colord_dir() + "/cmf/CIE1931-2deg-XYZ.cmf";
    cached = [&]() -> Result<Cmf> {
      auto text = slurp(path);
      if (!text) return text.error();
      auto sets = parse_colord_spectra(*text, path);
      if (!sets) return sets.error();
      // colord's file repeats the three rows; the first x, y, z are the observer.
      if (sets->size() < 3) return Error::input(path, "does not hold the three functions x, y, z");
      Cmf c{(*sets)[0], (*sets)[1], (*sets)[2]};
      if (c.y.start_nm > 400 || c.y.end_nm() < 700)
        return Error::input(path, "does not cover the visible range 400-700 nm");
      double peak = 0;
      for (double v : c.y.values) peak = std::max(peak, v);
      if (!(peak > 0.9 && peak < 1.1)) return Error::input(path, "is not the CIE 1931 observer (y peak is not 1)");
      return c;
    }();
  });
  return cached;
}

Result<Sampled> cie_illuminant(const std::string& name) {
  const std::string path = colord_dir() + "/illuminant/CIE-" + name + ".sp";
  auto text = slurp(path);
  if (!text) return text.error();
  auto sets = parse_colord_spectra(*text, path);
  if (!sets) return sets.error();
  Sampled s = (*sets)[0];
  for (double v : s.values)
    if (v < 0) return Error::input(path, "has a negative spectral power");
  return s;
}

} // namespace vitrail::spectral
