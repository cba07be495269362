// Determinism (issue 6): the same inputs, options and seed give byte-identical files, run
// after run, and whatever --threads is.  The thread-count checks of each command live beside
// it (SegmentCli.ByteIdenticalAtAnyThreadCount, RelightCli.OutputsAreByteIdenticalAcross-
// ThreadCounts, SequenceCli.FramesAreByteIdenticalAcrossThreadCounts); these add repeated
// runs of every command (segment, relight, render, sequence), non-default seeds and options,
// render across thread counts, and the GL back end run twice.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

namespace vitrail {
namespace {

using test::run_vitrail;

using test::rose;
const std::string chelsea = test::data_path("photos/chelsea.png");

// Runs the command twice with the same paths (outputs name their paths in the metadata:
// --save-map, --preview, --contact-sheet), `extra_a` added to the first run and `extra_b` to
// the second, and expects the same non-empty files with the same bytes.
template <class Make>
void expect_identical_runs(Make make_args, const std::vector<std::string>& extra_a,
                           const std::vector<std::string>& extra_b) {
  test::TempDir dir;
  std::vector<std::pair<std::string, std::string>> first;
  for (const auto* extra : {&extra_a, &extra_b}) {
    auto args = make_args(dir);
    args.insert(args.end(), extra->begin(), extra->end());
    const auto r = run_vitrail(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& f : dir.entries()) {
      files.emplace_back(f, test::read_file(dir.file(f)));
      std::remove(dir.file(f).c_str());
    }
    ASSERT_FALSE(files.empty());
    if (extra == &extra_a) {
      first = std::move(files);
      continue;
    }
    ASSERT_EQ(files.size(), first.size());
    for (std::size_t k = 0; k < files.size(); ++k) {
      ASSERT_EQ(files[k].first, first[k].first);
      EXPECT_FALSE(files[k].second.empty()) << files[k].first;
      EXPECT_TRUE(files[k].second == first[k].second) << files[k].first << " differs between the two runs";
    }
  }
}

TEST(Determinism, SegmentRepeatedWithASeedAndOptions) {
  auto args = [](const test::TempDir& d) {
    return std::vector<std::string>{"segment", chelsea, "-o", d.file("m.exr"), "--preview", d.file("p.png"),
                                    "--seed", "12345", "--tiles", "80", "--glass-variation", "0.7",
                                    "--quiet"};
  };
  expect_identical_runs(args, {"--threads", "2"}, {"--threads", "2"});
  expect_identical_runs(args, {"--threads", "1"}, {"--threads", "2"});
}

TEST(Determinism, RelightRepeatedOnTheCpu) {
  auto args = [](const test::TempDir& d) {
    return std::vector<std::string>{"relight", rose, "-o", d.file("w.png"), "--backend", "cpu",
                                    "--light-pos", "0.4,0.6,-2", "--eye", "0.1,-0.2,1.5", "--quiet"};
  };
  expect_identical_runs(args, {"--threads", "2"}, {"--threads", "2"});
  auto exr = [](const test::TempDir& d) {
    return std::vector<std::string>{"relight", rose, "-o", d.file("w.exr"), "--backend", "cpu",
                                    "--tonemap", "aces", "--exposure", "0.5", "--quiet"};
  };
  expect_identical_runs(exr, {"--threads", "2"}, {"--threads", "2"});
}

TEST(Determinism, RelightOnGlTwiceGivesTheSameBytes) {
  for (const char* name : {"w.png", "w.exr"}) {
    SCOPED_TRACE(name);
    auto args = [&](const test::TempDir& d) {
      return std::vector<std::string>{"relight", rose, "-o", d.file(name), "--backend", "gl",
                                      "--light-dir", "0.2,-0.3,-1", "--quiet"};
    };
    expect_identical_runs(args, {}, {});
    expect_identical_runs(args, {"--threads", "1"}, {"--threads", "2"});
  }
}

TEST(Determinism, RenderRepeatedAndAcrossThreadCounts) {
  auto args = [](const test::TempDir& d) {
    return std::vector<std::string>{"render", chelsea, "-o", d.file("w.png"), "--save-map", d.file("m.exr"),
                                    "--backend", "cpu", "--seed", "7", "--tiles", "60", "--quiet"};
  };
  expect_identical_runs(args, {"--threads", "2"}, {"--threads", "2"});
  expect_identical_runs(args, {"--threads", "1"}, {"--threads", "2"});
}

TEST(Determinism, RenderOnGlTwiceGivesTheSameBytes) {
  auto args = [](const test::TempDir& d) {
    return std::vector<std::string>{"render", chelsea, "-o", d.file("w.png"), "--backend", "gl",
                                    "--seed", "7", "--tiles", "60", "--quiet"};
  };
  expect_identical_runs(args, {}, {});
}

TEST(Determinism, SequenceRepeatedOnCpuAndGl) {
  for (const char* backend : {"cpu", "gl"}) {
    SCOPED_TRACE(backend);
    auto args = [&](const test::TempDir& d) {
      return std::vector<std::string>{"sequence", rose, "-o", d.file("f_%02d.png"), "--lat", "48.85", "--lon",
                                      "2.35", "--date", "2024-06-21", "--utc-offset", "+02:00", "--facing",
                                      "160", "--from", "08:00", "--to", "18:00", "--every", "5h",
                                      "--backend", backend, "--contact-sheet", d.file("sheet.png"), "--quiet"};
    };
    expect_identical_runs(args, {"--threads", "2", "--jobs", "2"}, {"--threads", "2", "--jobs", "2"});
  }
}

} // namespace
} // namespace vitrail
