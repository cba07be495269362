// `--model physical` from the command line: outputs and their metadata, the CIE tables that
// it reads at run time, its errors, and a day under the sun's spectrum.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace vitrail {
namespace {

using test::run_vitrail;
using test::rose;

TEST(PhysicalCli, RelightsTheShippedWindowAndRecordsTheModel) {
  test::TempDir dir;
  const std::string out = dir.file("phys.exr");
  const auto r = run_vitrail({"relight", rose, "-o", out, "--json", "--backend", "cpu", "--model", "physical",
                              "--light-spectrum", "blackbody", "--light-cct", "3200"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"model\":\"physical\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"glass_colours\":"), std::string::npos) << r.out;
  EXPECT_NE(test::read_attribute(out, "vitrail:params").find("\"model\":\"physical\""), std::string::npos);
  EXPECT_NE(test::read_attribute(out, "vitrail:params").find("\"light-cct\":3200"), std::string::npos);
  // A 3200 K light is warm: the window as a whole is redder than bluer.
  const auto img = test::read_image(out);
  double r_sum = 0, b_sum = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) r_sum += img.at(x, y, 0), b_sum += img.at(x, y, 2);
  EXPECT_GT(r_sum, 1.3 * b_sum);
}

TEST(PhysicalCli, MissingCieTablesAreOneLineNamingTheFileAndNothingIsWritten) {
  test::TempDir dir;
  const std::string out = dir.file("phys.png");
  ::setenv("VITRAIL_COLORD_DIR", dir.file("no-colord").c_str(), 1);
  const auto r = run_vitrail({"relight", rose, "-o", out, "--backend", "cpu", "--model", "physical"});
  ::unsetenv("VITRAIL_COLORD_DIR");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("no-colord/cmf/CIE1931-2deg-XYZ.cmf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colord-data"), std::string::npos) << r.err;
  EXPECT_TRUE(dir.entries().empty());
  // The paper model needs no table.
  ::setenv("VITRAIL_COLORD_DIR", dir.file("no-colord").c_str(), 1);
  const auto paper = run_vitrail({"relight", rose, "-o", out, "--backend", "cpu", "--quiet"});
  ::unsetenv("VITRAIL_COLORD_DIR");
  EXPECT_EQ(paper.exit_code, 0) << paper.err;
}

TEST(PhysicalCli, BadSpectrumOptionsAreUsageErrors) {
  test::TempDir dir;
  const std::string out = dir.file("phys.png");
  auto r = run_vitrail({"relight", rose, "-o", out, "--model", "physical", "--light-spectrum", "sun",
                        "--light-dir", "0.2,-0.5,-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--light-spectrum"), std::string::npos) << r.err;
  r = run_vitrail({"relight", rose, "-o", out, "--model", "physical", "--light-spectrum", "neon"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--light-spectrum"), std::string::npos) << r.err;
  r = run_vitrail({"relight", rose, "-o", out, "--model", "physical", "--diffusion", "1.5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--diffusion"), std::string::npos) << r.err;
  EXPECT_TRUE(dir.entries().empty());
}

// In a sequence the light is the direct sun's spectrum at each frame's elevation: the low
// evening sun through the same glass is redder than the high afternoon sun.
TEST(PhysicalCli, SequenceFollowsTheSunsSpectrum) {
  test::TempDir dir;
  const auto r = run_vitrail({"sequence", rose, "-o", dir.file("d_%02d.exr"), "--lat", "48.85", "--lon", "2.35",
                              "--date", "2026-06-21", "--from", "14:00", "--to", "21:00", "--every", "7h",
                              "--utc-offset", "+02:00", "--facing", "240", "--model", "physical", "--backend", "cpu",
                              "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto ratio = [&](const std::string& path) {
    const auto img = test::read_image(path);
    double rs = 0, bs = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) rs += img.at(x, y, 0), bs += img.at(x, y, 2);
    return rs / bs;
  };
  EXPECT_GT(ratio(dir.file("d_01.exr")), 1.2 * ratio(dir.file("d_00.exr")));
  EXPECT_NE(test::read_attribute(dir.file("d_00.exr"), "vitrail:frame").find("\"light_spectrum\":\"sun\""),
            std::string::npos);
}

} // namespace
} // namespace vitrail
