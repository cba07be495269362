// The tests' runner (tests/support/vitrail_runner.hpp) runs the program's entry point in
// forked processes instead of exec'ing the executable.  These tests hold it to that promise:
// the same command gives the same exit status, the same standard output and error, and the
// same bytes on disk either way; environment, working folder, standard input, file-size
// limits and signals reach the run; and the suite really runs in-process (else it would be
// several times slower without anyone noticing).
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace vitrail {
namespace {

test::RunResult run_exec(const std::vector<std::string>& args, test::RunOptions o = {}) {
  o.exec = true;
  return test::run_vitrail(args, o);
}

void expect_same(const test::RunResult& a, const test::RunResult& b, const std::string& what) {
  EXPECT_EQ(a.exit_code, b.exit_code) << what << "\n" << a.err << "\n" << b.err;
  EXPECT_EQ(a.signal, b.signal) << what;
  EXPECT_EQ(a.out, b.out) << what;
  EXPECT_EQ(a.err, b.err) << what;
}

TEST(Runner, TheSuiteRunsTheProgramInProcess) {
  const char* exec = std::getenv("VITRAIL_TEST_EXEC");
  if (exec && *exec && std::string(exec) != "0") GTEST_SKIP() << "VITRAIL_TEST_EXEC is set";
  EXPECT_STREQ(test::vitrail_runner_mode(), "zygote");
}

TEST(Runner, GivesWhatTheExecutableGives) {
  test::TempDir dir;
  const std::string rose = test::data_path("rose_window.exr");
  const std::vector<std::vector<std::string>> cases = {
      {"--version"},
      {"relight", "--help"},
      {"sun", "--lat", "39.742476", "--lon", "-105.1786", "--time", "2003-10-17T12:30:30-07:00", "--json"},
      {"relight", rose, "-o", dir.file("x.png"), "--ior", "0.5"},                 // a usage error
      {"relight", dir.file("missing.exr"), "-o", dir.file("y.png")},             // a missing file
      {"frobnicate"},                                                           // no such command
  };
  for (const auto& args : cases) expect_same(test::run_vitrail(args), run_exec(args), args[0] + " " + args.back());

  // The same image, byte for byte, metadata included.
  const std::vector<std::string> a = {"relight", rose, "-o", dir.file("a.png"), "--backend", "cpu", "--quiet"};
  const std::vector<std::string> b = {"relight", rose, "-o", dir.file("b.png"), "--backend", "cpu", "--quiet"};
  ASSERT_EQ(test::run_vitrail(a).exit_code, 0);
  ASSERT_EQ(run_exec(b).exit_code, 0);
  EXPECT_TRUE(test::read_file(dir.file("a.png")) == test::read_file(dir.file("b.png")));
}

TEST(Runner, StandardInputEnvironmentAndWorkingFolderReachTheRun) {
  test::TempDir dir;
  const std::string png = test::read_file(test::data_path("photos/coffee.png"));
  ASSERT_FALSE(png.empty());
  for (bool exec : {false, true}) {
    test::RunOptions o;
    o.exec = exec;
    o.stdin_data = "not an image";
    const auto r = test::run_vitrail({"relight", "-", "-o", dir.file("s.png")}, o);
    EXPECT_EQ(r.exit_code, 1) << exec;
    EXPECT_NE(r.err.find("standard input"), std::string::npos) << r.err;
    // The environment: a missing CIE folder is named in the error.
    o = {};
    o.exec = exec;
    o.env = {"VITRAIL_COLORD_DIR=" + dir.file("no-colord")};
    const auto e = test::run_vitrail({"relight", test::data_path("rose_window.exr"), "-o", dir.file("p.png"),
                                      "--model", "physical", "--backend", "cpu"},
                                     o);
    EXPECT_EQ(e.exit_code, 1) << exec;
    EXPECT_NE(e.err.find(dir.file("no-colord")), std::string::npos) << e.err;
  }
  // The working folder: a relative output lands in the test's current folder.
  char here[4096];
  ASSERT_NE(::getcwd(here, sizeof here), nullptr);
  ASSERT_EQ(::chdir(dir.path().c_str()), 0);
  const auto r = test::run_vitrail({"relight", test::data_path("rose_window.exr"), "-o", "rel.png", "--backend",
                                    "cpu", "--quiet"});
  ASSERT_EQ(::chdir(here), 0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::file_exists(dir.file("rel.png")));
}

TEST(Runner, FileSizeLimitsAndSignalsReachTheRun) {
  test::TempDir dir;
  const std::string rose = test::data_path("rose_window.exr");
  for (bool exec : {false, true}) {
    test::RunOptions o;
    o.exec = exec;
    o.max_file_bytes = 1000;
    const auto r = test::run_vitrail({"relight", rose, "-o", dir.file("big.tif"), "--backend", "cpu"}, o);
    EXPECT_EQ(r.exit_code, 1) << exec << ": " << r.err;
    EXPECT_FALSE(test::file_exists(dir.file("big.tif")));
    // A signal ends a long run, and a time bound kills one that ignores it.
    o = {};
    o.exec = exec;
    o.timeout_s = 30;
    o.send_signal_when = [] { return SIGTERM; };
    const auto s = test::run_vitrail({"sequence", rose, "-o", dir.file("f_%04d.png"), "--lat", "48.85", "--lon",
                                      "2.35", "--date", "2024-06-21", "--utc-offset", "+02:00", "--every", "1m",
                                      "--backend", "cpu"},
                                     o);
    EXPECT_FALSE(s.timed_out);
    EXPECT_TRUE(s.signal == SIGTERM || s.exit_code != 0) << exec << ": " << s.exit_code << " " << s.err;
  }
}

} // namespace
} // namespace vitrail
