// Helpers shared by the tests: temporary folders, reading images back, OIIO idiff-style image
// comparison, random maps.  Running vitrail: support/vitrail_runner.hpp.
#pragma once

#include "core/planes.hpp"
#include "mapsource/map_source.hpp"
#include "support/vitrail_runner.hpp" // run_vitrail

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vitrail::test {

// A fresh folder under the system temp dir, removed with its contents on destruction.
class TempDir {
public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Names of the entries in the folder (to check nothing, not even a temp file, was left).
  std::vector<std::string> entries() const;

private:
  std::string path_;
};

// Names in a folder, sorted, without . and .. (empty if it cannot be read).
std::vector<std::string> list_folder(const std::string& path);

bool file_exists(const std::string& path);
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& bytes);
std::string data_path(const std::string& name); // <source>/data/<name>
// The shipped sample map, data/rose_window.exr (the CLI tests' usual input).
inline const std::string rose = data_path("rose_window.exr");

// An image read back as float, interleaved, with its channel count.
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> px;
  float at(int x, int y, int c) const { return px[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
};
Image read_image(const std::string& path);
std::string read_attribute(const std::string& path, const std::string& name);

// idiff-style comparison: fails when any value differs by more than hard_fail, or when more
// than fail_percent % of the values differ by more than fail_threshold.
struct CompareResult {
  bool pass = false;
  double max_error = 0;
  double percent_over = 0;
  std::string summary;
};
CompareResult compare(const std::vector<float>& a, const std::vector<float>& b, double fail_threshold,
                      double fail_percent, double hard_fail, bool relative = false);

// Where OpenGL must work (CI, where scripts/setup.sh installs OSMesa and EGL, sets
// VITRAIL_REQUIRE_GL), a test that finds no context fails; elsewhere it is skipped, with the
// reason.  EGL contexts are required only with VITRAIL_REQUIRE_GL=egl.
bool gl_required(bool egl = false);
#define VT_SKIP_WITHOUT_GL(egl, reason)                                                           \
  do {                                                                                            \
    if (::vitrail::test::gl_required(egl)) FAIL() << "VITRAIL_REQUIRE_GL is set, but " << reason; \
    GTEST_SKIP() << reason;                                                                       \
  } while (0)

// A random but valid map source: every channel set (paint included), partial coverage on
// some pixels, tilted normals, varied thickness.
MapSource random_map(int width, int height, unsigned seed);

} // namespace vitrail::test
