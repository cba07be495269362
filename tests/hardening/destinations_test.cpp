// Outputs that are not plain files (design.md sections 4 and 7), for every command and every
// output option: a symbolic link is written through (its target replaced atomically, the link
// kept), a FIFO or character device is written to directly and never renamed over, '-o -'
// writes standard output, and an output whose extension names another format is refused.
#include "hardening/hardening_support.hpp"
#include "mapsource/map_source.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace vitrail::hardening {
namespace {

bool is_link(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

bool no_temporary_in(const std::string& folder) {
  for (const auto& n : list_folder(folder))
    if (n.find(".vitrail-") != std::string::npos) return false;
  return true;
}

std::string small_map(const test::TempDir& dir) {
  const std::string path = dir.file("m.exr");
  const Status s = write_map_source(test::random_map(48, 32, 3), path, 3, 1, {});
  EXPECT_TRUE(s.ok()) << s.error().what();
  return path;
}

// What is checked here is where the bytes go, not the window: a photo a ninth of coffee.png's
// area (200x133) segments in a fraction of its time, most of all under the sanitizers.
const std::string& small_photo() {
  static const test::TempDir dir;
  static const std::string path = [] {
    const std::string out = dir.file("coffee-small.png");
    OIIO::ImageBuf full(test::data_path("photos/coffee.png"));
    OIIO::ImageBuf small = OIIO::ImageBufAlgo::resize(full, "", 0, OIIO::ROI(0, 200, 0, 133, 0, 1, 0, 3));
    EXPECT_TRUE(small.write(out)) << small.geterror();
    return out;
  }();
  return path;
}

struct LinkedOutput {
  const char* what;           // for the failure message
  std::vector<std::string> args; // the command; "@" stands for the linked output's path
  std::string name;           // the output's file name (its extension picks the format)
};

// Every output option of every command, each in turn written through a link (into another
// folder, whose file exists) and through a dangling link (whose file does not exist yet).
TEST(Destinations, EveryOutputIsWrittenThroughALink) {
  test::TempDir dir;
  const std::string map = small_map(dir);
  const std::vector<std::string> cpu = {"--backend", "cpu", "--quiet"};
  const std::vector<std::string> day = {"--lat", "48.85", "--lon", "2.35", "--date", "2024-03-20", "--utc-offset",
                                        "+01:00", "--facing", "180", "--from", "11:00", "--to", "12:00", "--every", "1h"};
  const std::string frames = dir.file("frames");
  const std::vector<LinkedOutput> cases = {
      {"segment -o", {"segment", small_photo(), "-o", "@", "--quiet"}, "map.exr"},
      {"segment --preview", {"segment", small_photo(), "-o", dir.file("seg.exr"), "--preview", "@", "--quiet"}, "p.png"},
      {"relight -o", {"relight", map, "-o", "@"}, "lit.png"},
      {"relight --floor", {"relight", map, "-o", dir.file("w.png"), "--floor", "@", "--floor-px", "64"}, "floor.exr"},
      {"relight --scene", {"relight", map, "-o", dir.file("w.png"), "--scene", "@", "--scene-width", "64",
                           "--scene-height", "48"}, "scene.png"},
      {"render -o", {"render", small_photo(), "-o", "@"}, "lit.jpg"},
      {"render --save-map", {"render", small_photo(), "-o", dir.file("r.png"), "--save-map", "@"}, "saved.exr"},
      {"render --preview", {"render", small_photo(), "-o", dir.file("r.png"), "--preview", "@"}, "flat.png"},
      {"sequence --contact-sheet", {"sequence", map, "-o", frames + "/f_%02d.png", "--contact-sheet", "@"}, "sheet.png"},
      {"sequence --video", {"sequence", map, "-o", frames + "/f_%02d.png", "--video", "@"}, "day.gif"},
  };
  for (const bool dangling : {false, true})
    for (const auto& c : cases) {
      SCOPED_TRACE(std::string(c.what) + (dangling ? ", dangling link" : ", link to a file"));
      test::TempDir links, targets;
      const std::string link = links.file(c.name), target = targets.file(c.name);
      if (!dangling) test::write_file(target, "the old contents");
      ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
      std::vector<std::string> args;
      for (const auto& a : c.args) args.push_back(a == "@" ? link : a);
      if (args[0] != "segment") args.insert(args.end(), cpu.begin(), cpu.end());
      if (args[0] == "sequence") args.insert(args.end(), day.begin(), day.end());
      const BoundedRun r = run_bounded(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_TRUE(is_link(link)) << "the link was replaced by a file";
      EXPECT_TRUE(image_is_readable(target)) << "the link's target holds no image";
      EXPECT_EQ(list_folder(links.path()), std::vector<std::string>{c.name});
      EXPECT_EQ(list_folder(targets.path()), std::vector<std::string>{c.name});
    }
  // A frame template's frames, each a link.
  test::TempDir links, targets;
  for (const char* f : {"f_00.png", "f_01.png"})
    ASSERT_EQ(::symlink(targets.file(f).c_str(), links.file(f).c_str()), 0);
  std::vector<std::string> args = {"sequence", map, "-o", links.file("f_%02d.png")};
  args.insert(args.end(), cpu.begin(), cpu.end());
  args.insert(args.end(), day.begin(), day.end());
  const BoundedRun r = run_bounded(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"f_00.png", "f_01.png"}) {
    EXPECT_TRUE(is_link(links.file(f))) << f;
    EXPECT_TRUE(image_is_readable(targets.file(f))) << f;
  }
  EXPECT_TRUE(no_temporary_in(links.path()));
  EXPECT_TRUE(no_temporary_in(targets.path()));
}

// The issue's own case: a link to /proc/self/fd/1 is the process's standard output, a pipe
// here; the image goes down the pipe and the link stays.
TEST(Destinations, ALinkToStandardOutputWritesThePipe) {
  test::TempDir dir;
  const std::string map = small_map(dir), link = dir.file("s.png");
  ASSERT_EQ(::symlink("/proc/self/fd/1", link.c_str()), 0);
  const BoundedRun r = run_bounded({"relight", map, "-o", link, "--backend", "cpu", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_link(link));
  EXPECT_EQ(r.out.substr(1, 3), "PNG");
  EXPECT_EQ(list_folder(dir.path()), (std::vector<std::string>{"m.exr", "s.png"}));
}

// A named pipe is written to directly: the reader gets the whole image and the pipe stays.
TEST(Destinations, AFifoIsWrittenNotReplaced) {
  test::TempDir dir;
  const std::string map = small_map(dir);
  const std::string fifo = dir.file("pipe.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::string received;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    if (fd < 0) return;
    char buf[65536];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) received.append(buf, static_cast<std::size_t>(n));
    ::close(fd);
  });
  const BoundedRun r = run_bounded({"relight", map, "-o", fifo, "--backend", "cpu", "--quiet"});
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the pipe was replaced";
  test::write_file(dir.file("got.png"), received);
  EXPECT_TRUE(image_is_readable(dir.file("got.png")));
  EXPECT_TRUE(no_temporary_in(dir.path()));
}

// /dev/null takes any output, of every command, and stays a device (the tests run as root,
// where a rename would have replaced it).
TEST(Destinations, DevNullStaysADevice) {
  test::TempDir dir;
  const std::string map = small_map(dir);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"segment", small_photo(), "-o", "/dev/null", "--quiet"},
        std::vector<std::string>{"relight", map, "-o", "/dev/null", "--format", "png", "--backend", "cpu", "--quiet"},
        std::vector<std::string>{"render", small_photo(), "-o", "/dev/null", "--format", "jpg", "--save-map", "/dev/null",
                                 "--backend", "cpu", "--quiet"}}) {
    const BoundedRun r = run_bounded(args);
    EXPECT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    struct stat st {};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    ASSERT_TRUE(S_ISCHR(st.st_mode)) << args[0] << " replaced /dev/null";
  }
}

// segment -o - writes the map to standard output; --json cannot share it.
TEST(Destinations, SegmentWritesTheMapToStandardOutput) {
  test::TempDir dir;
  const BoundedRun r = run_bounded({"segment", small_photo(), "-o", "-", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_GT(r.out.size(), 4u);
  EXPECT_EQ(r.out.substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << "not an OpenEXR file";
  test::write_file(dir.file("map.exr"), r.out);
  auto m = read_map_source(dir.file("map.exr"), MapReadOptions{});
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_GT(m->width(), 0);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.exr"});
  const BoundedRun j = run_bounded({"segment", small_photo(), "-o", "-", "--json"});
  EXPECT_EQ(j.exit_code, 2);
  EXPECT_NE(j.err.find("--json"), std::string::npos) << j.err;
  EXPECT_TRUE(j.out.empty());
}

// An extension naming another format than the one written is a usage error, and nothing is
// written: a map is always OpenEXR, and --format must agree with -o's extension.
TEST(Destinations, AnExtensionNamingAnotherFormatIsRefused) {
  test::TempDir dir;
  const std::string map = small_map(dir);
  test::TempDir out;
  EXPECT_EQ(check_run(run_bounded({"segment", small_photo(), "-o", out.file("map.png")}), fails(2, "always OpenEXR"), "-o",
                      out.path(), {}),
            "");
  EXPECT_EQ(check_run(run_bounded({"render", small_photo(), "-o", out.file("a.png"), "--save-map", out.file("m.jpg")}),
                      fails(2, "always OpenEXR"), "--save-map", out.path(), {}),
            "");
  EXPECT_EQ(check_run(run_bounded({"relight", map, "-o", out.file("a.jpg"), "--format", "png", "--backend", "cpu"}),
                      fails(2, "names jpg"), "--format", out.path(), {}),
            "");
  // A name without a known image extension is the user's choice.
  const BoundedRun r = run_bounded({"segment", small_photo(), "-o", out.file("map.bin"), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(image_is_readable(out.file("map.bin")));
}

} // namespace
} // namespace vitrail::hardening
