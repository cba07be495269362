// The fuzzers' findings, kept: every input in tests/fuzz/regressions/<target>/ once crashed,
// leaked or broke an invariant.  Each goes through the fuzzer's own checks
// (tests/fuzz/fuzz_checks.hpp), from an extension-less file as the fuzzer writes it, and must
// now give a clean Error.  The seeds go through the same checks and must be accepted: they
// are what the fuzzers start from, so each must reach the decoder or parser it is for.
#include "fuzz/fuzz_checks.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace vitrail {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const std::string& folder) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(VITRAIL_SOURCE_DIR) / "tests" / "fuzz" / folder;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The file's bytes in an extension-less file, as the fuzzers write their inputs.
std::string as_fuzz_input(const test::TempDir& dir, const fs::path& file) {
  const std::string path = dir.file("input");
  test::write_file(path, test::read_file(file.string()));
  return path;
}

TEST(FuzzRegressions, MapSourceCasesGiveACleanError) {
  const auto cases = files_in("regressions/map_source");
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases) {
    SCOPED_TRACE(c.filename().string());
    test::TempDir dir;
    const std::string path = as_fuzz_input(dir, c);
    EXPECT_EQ(fuzz::check_map_source_file(path, /*must_fail=*/true), "");
  }
}

TEST(FuzzRegressions, ParamsCasesGiveCleanErrors) {
  const auto cases = files_in("regressions/params");
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases) {
    SCOPED_TRACE(c.filename().string());
    test::TempDir dir;
    const std::string path = as_fuzz_input(dir, c);
    EXPECT_EQ(fuzz::check_option_text(test::read_file(path)), "");
    EXPECT_EQ(fuzz::check_config_file(path), "");
    // Each case so far is also a malformed config file: refused, on one line naming the file.
    const auto values = read_config_file(path, cmd_sequence, "sequence");
    ASSERT_FALSE(values.ok());
    EXPECT_EQ(fuzz::check_error(values.error(), ErrorKind::usage, path + ":"), "");
  }
}

// The case above as an option value: a UTC offset with more digits than an int holds (it made
// parse_int overflow, signed, in lib/sun/solar_position.cpp).
TEST(FuzzRegressions, HugeUtcOffsetIsRefused) {
  const ParamDef* def = find_param("utc-offset");
  ASSERT_NE(def, nullptr);
  Params p = default_params();
  for (const char* text : {"-000100001000000", "+99999999999:00", "+1:99999999999"}) {
    const Status s = set_param(p, *def, text);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_EQ(fuzz::check_error(s.error(), ErrorKind::usage, "--utc-offset"), "") << text;
  }
}

TEST(FuzzSeeds, EveryMapSourceSeedIsAValidMap) {
  const auto seeds = files_in("seeds/map_source");
  ASSERT_GE(seeds.size(), 10u);
  for (const auto& s : seeds) {
    SCOPED_TRACE(s.filename().string());
    test::TempDir dir;
    const std::string path = as_fuzz_input(dir, s);
    MapReadOptions options;
    options.max_pixels = fuzz::map_max_pixels;
    const auto map = read_map_source(path, options);
    ASSERT_TRUE(map.ok()) << map.error().what();
    EXPECT_EQ(fuzz::check_map_source_file(path), "");
  }
}

TEST(FuzzSeeds, EveryParamsSeedPassesTheChecks) {
  const auto seeds = files_in("seeds/params");
  ASSERT_GE(seeds.size(), 5u);
  for (const auto& s : seeds) {
    SCOPED_TRACE(s.filename().string());
    test::TempDir dir;
    const std::string path = as_fuzz_input(dir, s);
    EXPECT_EQ(fuzz::check_option_text(test::read_file(path)), "");
    EXPECT_EQ(fuzz::check_config_file(path), "");
    // The .toml seeds are valid config files for every command they have a table for.
    if (s.extension() == ".toml") {
      const auto values = read_config_file(path, cmd_relight, "relight");
      EXPECT_TRUE(values.ok()) << values.error().what();
    }
  }
}

} // namespace
} // namespace vitrail
