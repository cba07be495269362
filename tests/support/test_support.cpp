#include "support/test_support.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vitrail::test {

namespace OIIO = OIIO_NAMESPACE;

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base && *base ? base : "/tmp") + "/vitrail-test-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back(0);
  if (!::mkdtemp(buf.data())) std::abort();
  path_ = buf.data();
}

TempDir::~TempDir() {
  const std::string cmd = "rm -rf '" + path_ + "'";
  if (std::system(cmd.c_str()) != 0) {
  }
}

std::vector<std::string> TempDir::entries() const { return list_folder(path_); }

std::vector<std::string> list_folder(const std::string& path) {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(path.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") out.push_back(n);
    }
    ::closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f << bytes;
}

std::string data_path(const std::string& name) { return std::string(VITRAIL_SOURCE_DIR) + "/data/" + name; }

Image read_image(const std::string& path) {
  Image img;
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) return img;
  const auto& spec = in->spec();
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.px.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
  if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeFloat, img.px.data())) img = Image{};
  return img;
}

std::string read_attribute(const std::string& path, const std::string& name) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return "";
  return in->spec().get_string_attribute(name);
}

CompareResult compare(const std::vector<float>& a, const std::vector<float>& b, double fail_threshold,
                      double fail_percent, double hard_fail, bool relative) {
  CompareResult r;
  if (a.size() != b.size() || a.empty()) {
    r.summary = "sizes differ: " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
    return r;
  }
  std::size_t over = 0, worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    double e = std::fabs(static_cast<double>(a[i]) - b[i]);
    if (relative) e /= std::max(1e-3, std::fabs(static_cast<double>(b[i])));
    if (!(e <= r.max_error)) {
      r.max_error = std::isnan(e) ? INFINITY : e;
      worst = i;
    }
    if (!(e <= fail_threshold)) ++over;
  }
  r.percent_over = 100.0 * static_cast<double>(over) / static_cast<double>(a.size());
  r.pass = r.max_error <= hard_fail && r.percent_over <= fail_percent;
  std::ostringstream s;
  s << "max error " << r.max_error << " at value " << worst << " (" << a[worst] << " vs " << b[worst]
    << "), " << r.percent_over << "% over " << fail_threshold;
  r.summary = s.str();
  return r;
}

MapSource random_map(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), tilt(-0.5f, 0.5f), thick(0.5f, 9.0f);
  MapSource m = make_blank_map(width, height);
  m.has_thickness = m.has_normals = m.has_tiles = true;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) m.planes.at(ch_r + c, x, y) = u01(rng);
      const float r = u01(rng);
      m.planes.at(ch_a, x, y) = r < 0.15f ? 0.0f : (r < 0.3f ? u01(rng) : 1.0f);
      m.planes.at(ch_thickness, x, y) = thick(rng);
      const float nx = tilt(rng), ny = tilt(rng), n = std::sqrt(nx * nx + ny * ny + 1);
      m.planes.at(ch_nx, x, y) = nx / n;
      m.planes.at(ch_ny, x, y) = ny / n;
      m.planes.at(ch_nz, x, y) = 1 / n;
      m.planes.at(ch_tile, x, y) = static_cast<float>(1 + (x / 8) + (y / 8) * 100);
    }
  // Paint from a stream of its own, so that the other channels are what they always were:
  // a third of the pixels unpainted, the rest anywhere in [0, 0.95].
  std::mt19937 paint_rng(seed ^ 0x5eedu);
  m.has_paint = true;
  for (std::size_t i = 0; i < m.planes.pixels(); ++i) {
    const float r = u01(paint_rng);
    m.planes.plane(ch_paint)[i] = r < 0.33f ? 0.0f : 0.95f * u01(paint_rng);
  }
  return m;
}

bool gl_required(bool egl) {
  const char* v = std::getenv("VITRAIL_REQUIRE_GL");
  if (!v || !*v || std::string(v) == "0") return false;
  return egl ? std::string(v) == "egl" : true;
}

} // namespace vitrail::test
