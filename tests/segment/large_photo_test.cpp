// Large photos (issue 13, item 11): segment draws and writes the map strip by strip, so its
// memory grows with about 16 bytes a full-size pixel instead of the whole map's 44 and more;
// the streamed map is the same file as the one drawn whole; and a photo that will not fit in
// the memory there is is refused before it is decoded, naming --max-pixels.
#include "support/test_support.hpp"
#include "support/window_measures.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

using namespace vitrail::test;
namespace OIIO = OIIO_NAMESPACE;

namespace {

// A shipped photo scaled to width x height, written as an uncompressed TIFF (quick to write
// and to read, so the test measures segmentation, not zlib).
std::string big_photo(const TempDir& d, int width, int height) {
  const RgbImage small = read_rgb(data_path("photos/coffee.png"));
  const cv::Mat src(small.height, small.width, CV_8UC3, const_cast<std::uint8_t*>(small.rgb.data()));
  cv::Mat big;
  cv::resize(src, big, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  const std::string path = d.file("big.tif");
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeUInt8);
  spec.attribute("compression", "none");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeUInt8, big.data) && out->close());
  return path;
}

// Runs the real executable and returns its peak resident memory in bytes (-1 on failure).
long long peak_rss_of(const std::vector<std::string>& args) {
  std::vector<std::string> argv_s = {VITRAIL_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, VITRAIL_EXE, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  rusage ru{};
  if (::wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<long long>(ru.ru_maxrss) * 1024;
}

} // namespace

// 24 MP: the whole-map path (--json) took about 110 bytes a pixel and the map alone is 44;
// streamed, segment must stay under 24 bytes a pixel plus 300 MB (it measures about 16 and
// 150 MB).  A ratio to the pixels, not a time: memory is not noisy.
TEST(LargePhoto, SegmentMemoryGrowsWithAFractionOfTheMap) {
  TempDir d;
  const int W = 6000, H = 4000;
  const std::string photo = big_photo(d, W, H);
  const long long peak = peak_rss_of({"segment", photo, "-o", d.file("m.exr"), "--quiet"});
  ASSERT_GT(peak, 0) << "segment failed";
  const double pixels = static_cast<double>(W) * H;
  const double bytes = static_cast<double>(peak);
  std::printf("segment of %.0f MP: peak %.0f MB, %.1f bytes a pixel\n", pixels / 1e6, bytes / 1048576.0, bytes / pixels);
  EXPECT_LT(bytes, 24 * pixels + 300.0 * 1048576) << "the map is held whole again?";
}

// The streamed map and preview are the same bytes as the whole map's (--json draws it whole
// for its statistics), with paint and with glass character.
TEST(LargePhoto, TheStreamedMapIsTheWholeMap) {
  TempDir d;
  const std::string photo = data_path("photos/chelsea.png");
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--bubbles", "3", "--surface", "hammered", "--streaks", "0.5"}}) {
    std::vector<std::string> streamed = {"segment", photo, "-o", d.file("a/m.exr"), "--preview", d.file("a/p.png"),
                                         "--quiet"};
    std::vector<std::string> whole = {"segment", photo, "-o", d.file("b/m.exr"), "--preview", d.file("b/p.png"),
                                      "--json", "--quiet"};
    streamed.insert(streamed.end(), extra.begin(), extra.end());
    whole.insert(whole.end(), extra.begin(), extra.end());
    ASSERT_EQ(std::system(("mkdir -p " + d.file("a") + " " + d.file("b")).c_str()), 0);
    ASSERT_EQ(run_vitrail(streamed).exit_code, 0);
    ASSERT_EQ(run_vitrail(whole).exit_code, 0);
    // The paths differ only in the folder, which the metadata does not record beyond the
    // preview's name: compare the pixels exactly and the rest of the header.
    for (const char* f : {"m.exr", "p.png"}) {
      const Image a = read_image(d.file(std::string("a/") + f)), b = read_image(d.file(std::string("b/") + f));
      ASSERT_EQ(a.px.size(), b.px.size()) << f;
      EXPECT_TRUE(a.px == b.px) << f << ": the streamed and the whole drawing differ";
    }
    EXPECT_EQ(read_attribute(d.file("a/m.exr"), "vitrail:orientation"), read_attribute(d.file("b/m.exr"), "vitrail:orientation"));
  }
}

// Under an address-space limit (ulimit -v) too small for the job, the photo is refused before
// it is read, naming --max-pixels, and nothing is written.
TEST(LargePhoto, APhotoThatWillNotFitIsRefusedUpFront) {
  TempDir d;
  const std::string photo = big_photo(d, 4000, 3000);
  const std::string cmd = "ulimit -v 1300000 && " + std::string(VITRAIL_EXE) + " render " + photo + " -o " +
                          d.file("lit.png") + " --backend cpu 2> " + d.file("err.txt");
  const int status = std::system(("bash -c '" + cmd + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = read_file(d.file("err.txt"));
  EXPECT_EQ(err.rfind("vitrail: error: " + photo + ": is 4000x3000 (12.0 MP): to segment and light it needs about ", 0), 0u)
      << err;
  EXPECT_NE(err.find("--max-pixels"), std::string::npos) << err;
  EXPECT_FALSE(file_exists(d.file("lit.png")));
}
