// What the hardening tests share: running vitrail under a time bound (and, for fault tests,
// a file-size limit or a signal sent mid-run), the corpus made by scripts/make_corpus.sh,
// hashes of inputs, and the checks that every failure and every success must pass.
#pragma once

#include "support/test_support.hpp"

#include <functional>
#include <string>
#include <vector>

namespace vitrail::hardening {

// Runs go through the tests' one runner (tests/support/vitrail_runner.hpp), here with a time
// bound of 20 s by default.
using BoundedRun = test::RunResult;
struct RunLimits : test::RunOptions {
  RunLimits() { timeout_s = 20; }
};
inline BoundedRun run_bounded(const std::vector<std::string>& args, const RunLimits& limits = {}) {
  return test::run_vitrail(args, limits);
}

// FNV-1a of the file's bytes, or of a folder's listing; "missing" when absent.
std::string fingerprint(const std::string& path);

// Entries of a folder (names, sorted), hidden ones included.
using test::list_folder; // tests/support

// True when OIIO opens the file and reads all of its pixels (every subimage's first).
bool image_is_readable(const std::string& path, std::string* why = nullptr);

// The corpus, generated once per test process into a temporary folder.
class Corpus {
public:
  static const Corpus& get();
  std::string path(const std::string& name) const { return dir_.file("corpus/" + name); }
  const std::vector<std::string>& names() const { return names_; } // from its MANIFEST
  double seconds_to_make = 0;

private:
  Corpus();
  test::TempDir dir_;
  std::vector<std::string> names_;
};

// What a run must show.  code 0: success, and every path in `outputs` exists and is readable.
// code 1 or 2: exactly one 'vitrail: error: ' line that holds `names` (a file or an option)
// and `text`, every other stderr line vitrail's own, nothing in the output folder.
struct Expect {
  int code = 0;
  std::string text;
};
inline Expect ok() { return {0, ""}; }
inline Expect fails(int code, std::string text) { return {code, std::move(text)}; }

// Checks `r` against `e` and returns "" or what went wrong (for a gtest failure message).
// `out_folder` must hold nothing after a failure and exactly `outputs` (plus nothing hidden)
// after a success.
std::string check_run(const BoundedRun& r, const Expect& e, const std::string& names,
                      const std::string& out_folder, const std::vector<std::string>& outputs);

// The time bound for one corpus run.
constexpr double corpus_timeout_s = 20;

enum class Command { segment, relight, render, sequence, sun };
const char* command_name(Command c);
bool is_exr(const std::string& name);

// The command line for one run of `c` on `input` (unused by sun), writing into `out` (a fresh
// folder), and the outputs that a success must leave there.  Lighting runs use --backend cpu;
// sequence renders two frames (12:00 and 12:10).
std::vector<std::string> command_line(Command c, const std::string& input, const std::string& out,
                                      std::vector<std::string>& outputs);

} // namespace vitrail::hardening
