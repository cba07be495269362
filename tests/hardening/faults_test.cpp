// Faults during work: a full disk midway through a batch (RLIMIT_FSIZE in the child: a write
// beyond the limit fails with EFBIG, as on a full disk; SIGXFSZ is ignored), an output folder
// that cannot exist (its parent is a regular file: the tests run as root, so permissions
// would not stop a write), a destination that is not a regular file, and SIGINT / SIGTERM
// while an output is being written.  In every case: the failing file is named, completed
// outputs stay intact, nothing partial and no temporary file is left.
#include "hardening/hardening_support.hpp"
#include "mapsource/map_source.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <sys/stat.h>

namespace vitrail::hardening {
namespace {

bool is_hidden_temp(const std::string& name) { return name.find(".vitrail-") != std::string::npos; }

std::string make_map(const test::TempDir& dir, const std::string& name, int w, int h, unsigned seed) {
  const std::string path = dir.file(name);
  const Status s = write_map_source(test::random_map(w, h, seed), path, 3, 1, {});
  EXPECT_TRUE(s.ok()) << s.error().what();
  return path;
}

std::size_t size_of(const std::string& path) { return test::read_file(path).size(); }

// relight a.exr big.exr c.exr -o 'out/{stem}.EXT': the limit lets the small outputs through
// and stops the big one midway.
TEST(Faults, FullDiskMidwayThroughABatch) {
  test::TempDir dir;
  const std::string a = make_map(dir, "a.exr", 24, 16, 1), big = make_map(dir, "big.exr", 320, 240, 2),
                    c = make_map(dir, "c.exr", 24, 16, 3);
  for (const char* ext : {"png", "jpg", "tif", "exr", "webp", "hdr"}) {
    SCOPED_TRACE(ext);
    const std::string ref = dir.file(std::string("ref_") + ext), out = dir.file(std::string("out_") + ext);
    ASSERT_EQ(::mkdir(ref.c_str(), 0755), 0);
    ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
    const std::vector<std::string> common = {"--backend", "cpu", "--quiet", "--jobs", "1"};
    std::vector<std::string> args = {"relight", a, big, c, "-o", ref + "/{stem}." + ext};
    args.insert(args.end(), common.begin(), common.end());
    const BoundedRun full = run_bounded(args);
    ASSERT_EQ(full.exit_code, 0) << full.err;
    const std::size_t small = std::max(size_of(ref + "/a." + ext), size_of(ref + "/c." + ext));
    const std::size_t large = size_of(ref + "/big." + ext);
    ASSERT_LT(small * 2, large) << "the big output must not fit under the limit";

    args = {"relight", a, big, c, "-o", out + "/{stem}." + ext};
    args.insert(args.end(), common.begin(), common.end());
    RunLimits limits;
    limits.max_file_bytes = static_cast<long long>((small + large) / 2);
    const BoundedRun r = run_bounded(args, limits);
    EXPECT_EQ(r.signal, 0);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    // In a batch the line names its input first (issue 22, item 5), then the file it concerns.
    EXPECT_EQ(lines[0].rfind("vitrail: error: " + big + ": " + out + "/big." + ext + ": cannot write: ", 0), 0u) << lines[0];
    // TIFF is written by libtiff itself (see write_output.cpp), which reports "Write error".
    EXPECT_NE(lines[0].find(std::string(ext) == "tif" ? "Write error" : "File too large"), std::string::npos) << lines[0];
    const std::vector<std::string> want = {std::string("a.") + ext, std::string("c.") + ext};
    EXPECT_EQ(list_folder(out), want) << "the completed outputs, and nothing else (no temporary file)";
    for (const char* stem : {"a", "c"})
      EXPECT_TRUE(test::read_file(out + "/" + stem + "." + ext) == test::read_file(ref + "/" + stem + "." + ext))
          << stem << "." << ext << " differs from the same output written without a limit";
  }
}

// The same limit on the other writers: a map (segment), frames and a contact sheet (sequence).
TEST(Faults, FullDiskInEveryWriter) {
  test::TempDir dir;
  const std::string map = make_map(dir, "m.exr", 64, 48, 4);
  const std::string photo = test::data_path("photos/coffee.png");
  const std::string seg = dir.file("seg");
  ASSERT_EQ(::mkdir(seg.c_str(), 0755), 0);
  RunLimits limits;
  limits.max_file_bytes = 20000;
  BoundedRun r = run_bounded({"segment", photo, "-o", seg + "/map.exr", "--quiet"}, limits);
  EXPECT_EQ(check_run(r, fails(1, "cannot write"), seg + "/map.exr", seg, {}), "");

  // Frames fit, the contact sheet of them does not: the frames stay, complete.
  const std::string day = dir.file("day");
  ASSERT_EQ(::mkdir(day.c_str(), 0755), 0);
  const std::vector<std::string> seq = {"sequence", map, "-o", day + "/f_%02d.png", "--lat", "48.85", "--lon",
                                        "2.35", "--date", "2024-06-21", "--utc-offset", "+02:00", "--from",
                                        "10:00", "--to", "14:00", "--every", "60m", "--backend", "cpu",
                                        "--quiet", "--contact-sheet", day + "/sheet.png"};
  limits.max_file_bytes = 12000;
  r = run_bounded(seq, limits);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err_lines()[0].find(day + "/sheet.png: cannot write: File too large"), std::string::npos) << r.err;
  const std::vector<std::string> frames = {"f_00.png", "f_01.png", "f_02.png", "f_03.png", "f_04.png"};
  EXPECT_EQ(list_folder(day), frames);
  for (const auto& f : frames) EXPECT_TRUE(image_is_readable(day + "/" + f)) << f;

  // Frames that do not fit: the sequence stops, names the frame, leaves no temporary file.
  const std::string day2 = dir.file("day2");
  ASSERT_EQ(::mkdir(day2.c_str(), 0755), 0);
  std::vector<std::string> seq2 = seq;
  seq2[3] = day2 + "/f_%02d.exr";
  seq2.resize(seq2.size() - 2);
  limits.max_file_bytes = 4000;
  r = run_bounded(seq2, limits);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err_lines()[0].find(": cannot write: File too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines()[0].find(day2 + "/f_0"), std::string::npos) << r.err;
  for (const auto& f : list_folder(day2)) {
    EXPECT_FALSE(is_hidden_temp(f)) << f;
    EXPECT_TRUE(image_is_readable(day2 + "/" + f)) << f;
  }
}

// An output folder that cannot exist midway through a batch: out/b is a regular file.
TEST(Faults, UnwritableFolderMidwayThroughABatch) {
  test::TempDir dir;
  const std::string a = make_map(dir, "a.exr", 24, 16, 1), b = make_map(dir, "b.exr", 24, 16, 2),
                    c = make_map(dir, "c.exr", 24, 16, 3);
  const std::string out = dir.file("out");
  for (const char* sub : {"", "/a", "/c"}) ASSERT_EQ(::mkdir((out + sub).c_str(), 0755), 0);
  test::write_file(out + "/b", "a file, not a folder");
  const BoundedRun r = run_bounded({"relight", a, b, c, "-o", out + "/{stem}/lit.png", "--backend", "cpu", "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("vitrail: error: " + b + ": " + out + "/b/lit.png: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("is not a folder"), std::string::npos) << lines[0];
  EXPECT_TRUE(image_is_readable(out + "/a/lit.png"));
  EXPECT_TRUE(image_is_readable(out + "/c/lit.png"));
  EXPECT_EQ(list_folder(out + "/a"), std::vector<std::string>{"lit.png"});
  EXPECT_EQ(test::read_file(out + "/b"), "a file, not a folder");
}

// Every format written to standard output is a readable file (TIFF through OIIO's IOProxy
// was not: its header pointed at the Exif directory).
TEST(Faults, EveryFormatOnStandardOutputIsReadable) {
  test::TempDir dir;
  const std::string map = make_map(dir, "m.exr", 16, 16, 8);
  for (const char* f : {"png", "jpg", "tif", "exr", "webp", "hdr"}) {
    const BoundedRun r = run_bounded({"relight", map, "-o", "-", "--format", f, "--backend", "cpu", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << f << ": " << r.err;
    const std::string copy = dir.file(std::string("out.") + f);
    test::write_file(copy, r.out);
    std::string why;
    EXPECT_TRUE(image_is_readable(copy, &why)) << f << ": " << why;
  }
}

// A file name of 250 bytes is valid; its temporary name must not make it fail.
TEST(Faults, ALongFileNameIsWritten) {
  test::TempDir dir;
  const std::string map = make_map(dir, "m.exr", 16, 16, 6);
  const std::string out = dir.file(std::string(246, 'n') + ".png");
  const BoundedRun r = run_bounded({"relight", map, "-o", out, "--backend", "cpu", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(image_is_readable(out));
  EXPECT_EQ(list_folder(dir.path()).size(), 2u);
}

// SIGINT and SIGTERM while the output is being written (its temporary file exists): the
// process ends by the signal, and leaves neither the output nor its temporary file.
void interrupt_while_writing(int sig, const std::vector<std::string>& args, const std::string& out_folder,
                             bool frames) {
  RunLimits limits;
  limits.timeout_s = 60;
  limits.send_signal_when = [&] {
    for (const auto& n : list_folder(out_folder))
      if (is_hidden_temp(n)) return sig;
    return 0;
  };
  const BoundedRun r = run_bounded(args, limits);
  ASSERT_FALSE(r.timed_out);
  EXPECT_TRUE(r.signal == sig || (r.signal == 0 && r.exit_code != 0))
      << "signal " << r.signal << ", exit " << r.exit_code << ": " << r.err;
  for (const auto& n : list_folder(out_folder)) {
    EXPECT_FALSE(is_hidden_temp(n)) << n << " left behind";
    // A frame finished before the signal may stay; it must be complete.
    if (!is_hidden_temp(n)) {
      EXPECT_TRUE(frames) << n << ": the interrupted output exists";
      EXPECT_TRUE(image_is_readable(out_folder + "/" + n)) << n << " is partial";
    }
  }
}

TEST(Faults, SignalsMidWriteLeaveNoPartialFile) {
  test::TempDir dir;
  const std::string map = make_map(dir, "big.exr", 1600, 1200, 7);
  for (int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const std::string out = dir.file("out" + std::to_string(sig));
    ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
    interrupt_while_writing(sig, {"relight", map, "-o", out + "/lit.exr", "--backend", "cpu", "--bit-depth", "float"},
                            out, false);
    const std::string day = dir.file("day" + std::to_string(sig));
    ASSERT_EQ(::mkdir(day.c_str(), 0755), 0);
    interrupt_while_writing(sig,
                            {"sequence", map, "-o", day + "/f_%02d.tif", "--lat", "48.85", "--lon", "2.35",
                             "--date", "2024-06-21", "--from", "08:00", "--to", "18:00", "--every", "60m",
                             "--backend", "cpu", "--bit-depth", "float", "--jobs", "2"},
                            day, true);
  }
}

} // namespace
} // namespace vitrail::hardening
