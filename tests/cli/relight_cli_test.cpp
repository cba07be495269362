// `vitrail relight` as a user runs it: the real executable, its exit codes, its one-line
// errors, its outputs (compared with the independent reference), metadata and atomicity.
#include "mapsource/map_source.hpp"
#include "support/reference_model.hpp"
#include "support/json_reader.hpp"
#include "support/test_support.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>

namespace vitrail {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using test::run_vitrail;

using test::rose;

TEST(RelightCli, RendersTheShippedWindowWithMetadata) {
  test::TempDir dir;
  const std::string out = dir.file("rose.png");
  const auto r = run_vitrail({"relight", rose, "-o", out, "--json", "--backend", "cpu"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(test::file_exists(out));
  const auto img = test::read_image(out);
  EXPECT_EQ(img.width, 512);
  EXPECT_EQ(img.channels, 3);
  EXPECT_EQ(test::read_attribute(out, "vitrail:backend"), "cpu");
  EXPECT_NE(test::read_attribute(out, "vitrail:params").find("\"ior\":1.5"), std::string::npos);
  EXPECT_NE(test::read_attribute(out, "Software").find("vitrail"), std::string::npos);
  // --json: exactly one object on stdout, naming the back end and the output.
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_NE(r.out.find("\"backend\":\"cpu\""), std::string::npos);
  EXPECT_NE(r.out.find("\"output\":\"" + out + "\""), std::string::npos);
  EXPECT_NE(r.out.find("\"render_ms\""), std::string::npos);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"rose.png"}) << "no temporary file left";
}

// Issue 13: a light on the room side is a legitimate frame, but a silent black one was a trap.
TEST(RelightCli, ALightOnTheRoomSideIsNamedInAWarning) {
  test::TempDir dir;
  for (const std::vector<std::string>& light : {std::vector<std::string>{"--light-dir", "0,0,1"},
                                                std::vector<std::string>{"--light-pos", "0,0,2"}}) {
    std::vector<std::string> args = {"relight", rose, "-o", dir.file("room.exr"), "--backend", "cpu", "--sky", "0,0,0"};
    args.insert(args.end(), light.begin(), light.end());
    const auto r = run_vitrail(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find(light[0] + " puts the light on the room side of the window"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the window is black"), std::string::npos) << r.err;
    double sum = 0;
    for (float v : test::read_image(dir.file("room.exr")).px) sum += v;
    EXPECT_EQ(sum, 0.0) << "and it is black";
  }
  // With sky, it says what lights the window; from outside, nothing is said.
  auto sky = run_vitrail({"relight", rose, "-o", dir.file("sky.exr"), "--backend", "cpu", "--light-dir", "0,0,1",
                          "--sky", "0.2,0.2,0.3"});
  EXPECT_NE(sky.err.find("only the sky lights the glass"), std::string::npos) << sky.err;
  auto outside = run_vitrail({"relight", rose, "-o", dir.file("out.exr"), "--backend", "cpu", "--light-dir", "0,0,-1"});
  EXPECT_EQ(outside.err.find("room side"), std::string::npos) << outside.err;
}

TEST(RelightCli, ExrOutputMatchesTheIndependentReference) {
  test::TempDir dir;
  const MapSource map = test::random_map(48, 32, 21);
  const std::string in = dir.file("map.exr"), out = dir.file("lit.exr");
  ASSERT_TRUE(write_map_source(map, in, 2.5, 0.8, {}).ok());
  const auto r = run_vitrail({"relight", in, "-o", out, "--light-pos", "-0.3,0.5,-0.8", "--eye", "0.1,0.0,0.6",
                              "--light-intensity", "1.7", "--light-color", "1,0.9,0.7", "--ior", "1.52",
                              "--highlight-exponent", "12", "--exposure", "1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "--quiet prints nothing";
  // The reference reads the map as stored (half channels) to compare like with like.
  auto stored = read_map_source(in, MapReadOptions{});
  ASSERT_TRUE(stored.ok());
  test::RefScene s;
  s.point_light = true;
  s.light = {-0.3, 0.5, -0.8};
  s.eye = {0.1, 0.0, 0.6};
  s.intensity = 1.7;
  s.light_color = {1, 0.9, 0.7};
  s.eta = 1.52;
  s.n = 12;
  s.ref_thickness = 2.5; // from the map's header
  s.window_width = 0.8;  // from the map's header
  const auto img = test::read_image(out);
  ASSERT_EQ(img.width, 48);
  std::vector<float> got(img.px), want;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 48; ++x) {
      const auto ref = test::reference_pixel(*stored, x, y, s);
      for (int c = 0; c < 3; ++c) want.push_back(static_cast<float>(2.0 * ref[c])); // 2^exposure
    }
  const auto cmp = test::compare(got, want, 1e-4, 0.0, 1e-4, true);
  EXPECT_TRUE(cmp.pass) << cmp.summary;
}

TEST(RelightCli, HeaderValuesAreOverriddenByFlags) {
  test::TempDir dir;
  const MapSource map = test::random_map(16, 16, 22);
  const std::string in = dir.file("map.exr");
  ASSERT_TRUE(write_map_source(map, in, 2.5, 0.8, {}).ok());
  const auto a = run_vitrail({"relight", in, "-o", dir.file("a.exr"), "--json"});
  const auto b = run_vitrail({"relight", in, "-o", dir.file("b.exr"), "--json", "--ref-thickness", "5",
                              "--window-width", "2"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.out.find("\"ref_thickness_mm\":2.5"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("\"window_size_m\":[0.800000012,0.800000012]"), std::string::npos) << a.out;
  EXPECT_NE(b.out.find("\"ref_thickness_mm\":5"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("\"window_size_m\":[2,2]"), std::string::npos) << b.out;
}

TEST(RelightCli, OutputsAreByteIdenticalAcrossThreadCounts) {
  test::TempDir dir;
  for (const char* ext : {"png", "exr"}) {
    const std::string one = dir.file(std::string("one.") + ext), two = dir.file(std::string("two.") + ext);
    ASSERT_EQ(run_vitrail({"relight", rose, "-o", one, "--threads", "1", "--quiet"}).exit_code, 0);
    ASSERT_EQ(run_vitrail({"relight", rose, "-o", two, "--threads", "2", "--quiet"}).exit_code, 0);
    EXPECT_TRUE(test::read_file(one) == test::read_file(two)) << ext << " files differ";
  }
}

TEST(RelightCli, EveryFormatIsWritten) {
  test::TempDir dir;
  for (const char* name : {"w.png", "w.jpg", "w.tif", "w.exr", "w.webp", "w.hdr"}) {
    const auto r = run_vitrail({"relight", rose, "-o", dir.file(name), "--quiet", "--backend", "cpu"});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto img = test::read_image(dir.file(name));
    EXPECT_EQ(img.width, 512) << name;
  }
  // 16-bit PNG on request; parameters kept in the formats that keep metadata.
  ASSERT_EQ(run_vitrail({"relight", rose, "-o", dir.file("w16.png"), "--bit-depth", "16", "--quiet", "--backend", "cpu"}).exit_code, 0);
  auto in = OIIO::ImageInput::open(dir.file("w16.png"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  for (const char* name : {"w.png", "w.exr"})
    EXPECT_EQ(test::read_attribute(dir.file(name), "vitrail:backend"), "cpu") << name;
  // TIFF and JPEG keep no custom attributes, but keep the description, which holds them all.
  for (const char* name : {"w.tif", "w.jpg"}) {
    const std::string d = test::read_attribute(dir.file(name), "ImageDescription");
    EXPECT_NE(d.find("\"backend\":\"cpu\""), std::string::npos) << name << ": " << d;
    EXPECT_NE(d.find("\"ior\":1.5"), std::string::npos) << name << ": " << d;
  }
}

TEST(RelightCli, WritesToStandardOutput) {
  test::TempDir dir;
  const auto r = run_vitrail({"relight", rose, "-o", "-", "--format", "png", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_GT(r.out.size(), 8u);
  EXPECT_EQ(r.out.substr(1, 3), "PNG");
}

TEST(RelightCli, GreyAndPaintedMapsWork) {
  test::TempDir dir;
  // A painted map: the shipped photo, its darkest pixels taken as lead.
  const auto r = run_vitrail({"relight", test::data_path("photos/coffee.png"), "-o", dir.file("c.png"),
                              "--lead-threshold", "0.1", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  OIIO::ImageSpec spec(8, 8, 1, OIIO::TypeUInt8);
  std::vector<unsigned char> grey(64, 180);
  auto out = OIIO::ImageOutput::create(dir.file("grey.png"));
  ASSERT_TRUE(out->open(dir.file("grey.png"), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeUInt8, grey.data()));
  out->close();
  const auto g = run_vitrail({"relight", dir.file("grey.png"), "-o", dir.file("g.png"), "--quiet"});
  EXPECT_EQ(g.exit_code, 0) << g.err;
}

TEST(RelightCli, HelpAndVersion) {
  const auto h = run_vitrail({"relight", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  for (const char* s : {"--light-dir", "--light-pos", "--eye", "--view-dir", "--ior", "(default 1.5)",
                        "--highlight-exponent", "--ref-thickness", "--exposure", "--tonemap", "--backend",
                        "--json", "--threads", "--quiet", "--window-width", "--lead-threshold", "--max-pixels"})
    EXPECT_NE(h.out.find(s), std::string::npos) << s;
  const auto v = run_vitrail({"--version"});
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("vitrail ", 0), 0u);
}

// ---- bad input: one line naming the file or option, exit 2 or 1, nothing written -----------

struct BadRun {
  const char* what;
  std::vector<std::string> args; // MAP and -o are prepended unless args start with "!"
  int exit_code;
  std::string expect; // substring of the single stderr line
};

class RelightErrors : public ::testing::Test {
protected:
  test::TempDir dir;
  std::string map(const std::string& name, const std::string& bytes) {
    test::write_file(dir.file(name), bytes);
    return dir.file(name);
  }
};

TEST_F(RelightErrors, EachGetsOneLineAnExitCodeAndNoOutput) {
  const std::string png = test::read_file(test::data_path("photos/astronaut.png"));
  const std::string jpg = test::read_file(test::data_path("photos/rocket.jpg"));
  const std::string exr = test::read_file(rose);
  const std::string empty = map("empty.png", ""), garbage = map("garbage.exr", std::string(3000, '\x7f'));
  const std::string trunc_png = map("t.png", png.substr(0, png.size() / 3));
  const std::string trunc_jpg = map("t.jpg", jpg.substr(0, jpg.size() / 2));
  const std::string trunc_exr = map("t.exr", exr.substr(0, exr.size() / 2));
  MapSource nan_map = test::random_map(4, 4, 1);
  nan_map.planes.at(ch_thickness, 2, 1) = NAN;
  ASSERT_TRUE(write_map_source(nan_map, dir.file("nan.exr"), 3, 1, {}).ok());
  const std::string out = dir.file("out.png");

  const std::vector<BadRun> runs = {
      {"missing file", {"!", dir.file("nope.exr"), "-o", out}, 1, dir.file("nope.exr") + ": no such file"},
      {"zero-byte file", {"!", empty, "-o", out}, 1, empty + ": is empty"},
      {"garbage", {"!", garbage, "-o", out}, 1, garbage + ": cannot read"},
      {"truncated PNG", {"!", trunc_png, "-o", out}, 1, trunc_png + ": cannot decode"},
      {"truncated JPEG", {"!", trunc_jpg, "-o", out}, 1, trunc_jpg + ": cannot decode"},
      {"truncated EXR", {"!", trunc_exr, "-o", out}, 1, trunc_exr},
      {"NaN in a map", {"!", dir.file("nan.exr"), "-o", out}, 1, "NaN in channel 'thickness' at pixel (2, 1)"},
      {"unknown extension", {"!", rose, "-o", dir.file("out.xyz")}, 2, "unknown output extension '.xyz'"},
      {"missing output folder", {"!", rose, "-o", dir.file("no/such/out.png")}, 1, "does not exist"},
      {"zero vector", {"--light-dir", "0,0,0"}, 2, "--light-dir: the vector must not be zero"},
      {"invalid vector", {"--light-dir", "1,x,2"}, 2, "--light-dir: expects three numbers"},
      {"two-component vector", {"--eye", "-1,2"}, 2, "--eye: expects three numbers"},
      {"eye behind the window", {"--eye", "0,0,-1"}, 2, "--eye: must lie in the room"},
      {"viewer behind the window", {"--view-dir", "0,0.5,-1"}, 2, "--view-dir: must point into the room"},
      {"ior below 1", {"--ior", "0.9"}, 2, "--ior: must be in [1, 4]"},
      {"negative exponent", {"--highlight-exponent", "-2"}, 2, "--highlight-exponent: must be in"},
      {"negative thickness", {"--ref-thickness", "-1"}, 2, "--ref-thickness: must be in"},
      {"not a number", {"--exposure", "bright"}, 2, "--exposure: expects a number"},
      {"too many pixels", {"--max-pixels", "1000"}, 1, "more than --max-pixels 1000"},
      {"unknown back end", {"--backend", "vulkan"}, 2, "--backend: must be one of auto, cpu, gl, egl"},
      {"two lights", {"--light-dir", "0,0,-1", "--light-pos", "0,0,-2"}, 2, "--light-pos: cannot be combined"},
      {"two viewers", {"--eye", "0,0,1", "--view-dir", "0,0,1"}, 2, "--view-dir: cannot be combined"},
      {"unknown option", {"--shiny"}, 2, "--shiny"},
      {"unknown tonemap", {"--tonemap", "hable"}, 2, "--tonemap: must be one of soft, none, reinhard, aces"},
      {"jpeg at 16 bits", {"!", rose, "-o", dir.file("x.jpg"), "--bit-depth", "16"}, 2, "--bit-depth"},
      {"stdout without format", {"!", rose, "-o", "-"}, 2, "--format: is required"},
      {"stdout and json", {"!", rose, "-o", "-", "--format", "png", "--json"}, 2, "--json: cannot be combined"},
  };
  for (const auto& run : runs) {
    std::vector<std::string> args = {"relight"};
    if (!run.args.empty() && run.args[0] == "!") {
      args.insert(args.end(), run.args.begin() + 1, run.args.end());
    } else {
      args.insert(args.end(), {rose, "-o", out});
      args.insert(args.end(), run.args.begin(), run.args.end());
    }
    const auto before = dir.entries();
    const auto r = run_vitrail(args);
    EXPECT_EQ(r.signal, 0) << run.what;
    EXPECT_EQ(r.exit_code, run.exit_code) << run.what << ": " << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << run.what << ": " << r.err;
    EXPECT_EQ(lines[0].rfind("vitrail: error: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(run.expect), std::string::npos) << run.what << ": " << lines[0];
    EXPECT_EQ(r.out, "") << run.what;
    EXPECT_EQ(dir.entries(), before) << run.what << ": something was written";
  }
}

TEST_F(RelightErrors, AFailedRunLeavesAnExistingOutputUntouched) {
  const std::string out = dir.file("keep.png");
  test::write_file(out, "precious");
  const auto r = run_vitrail({"relight", dir.file("missing.exr"), "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(test::read_file(out), "precious");
}

// '-0.3,0.5,-0.8' is a value, not a short option: the frame that was rendered is lit from
// that direction (normalised) and seen from that eye, as --json reports it.
TEST_F(RelightErrors, NegativeVectorValuesParseAsValues) {
  const std::string out = dir.file("neg.png");
  const auto r = run_vitrail({"relight", rose, "-o", out, "--light-dir", "-0.3,0.5,-0.8", "--eye", "-0.2,-0.1,2",
                              "--backend", "cpu", "--quiet", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::file_exists(out));
  std::string why;
  const auto lines = test::parse_json_lines(r.out, &why);
  ASSERT_TRUE(lines && lines->size() == 1) << why << r.out;
  const std::vector<double> L = (*lines)[0].nums("frame.light_dir"), eye = (*lines)[0].nums("frame.eye");
  ASSERT_EQ(L.size(), 3u) << r.out;
  ASSERT_EQ(eye.size(), 3u) << r.out;
  const double n = std::sqrt(0.3 * 0.3 + 0.5 * 0.5 + 0.8 * 0.8);
  EXPECT_NEAR(L[0], -0.3 / n, 1e-6);
  EXPECT_NEAR(L[1], 0.5 / n, 1e-6);
  EXPECT_NEAR(L[2], -0.8 / n, 1e-6);
  EXPECT_NEAR(eye[0], -0.2, 1e-6);
  EXPECT_NEAR(eye[1], -0.1, 1e-6);
  EXPECT_NEAR(eye[2], 2.0, 1e-6);
}

} // namespace
} // namespace vitrail

namespace vitrail {
namespace {

TEST(SampleData, ShippedRoseWindowIsWhatTheScriptMakes) {
  test::TempDir dir;
  const std::string made = dir.file("rose.exr");
  const std::string cmd = std::string(VITRAIL_MAKE_WINDOW_EXE) + " -o " + made + " --size 512 --seed 7";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(test::read_file(made) == test::read_file(test::data_path("rose_window.exr")))
      << "data/rose_window.exr differs from scripts/make_sample_map.sh's output: regenerate it";
  auto map = read_map_source(made, MapReadOptions{});
  ASSERT_TRUE(map.ok());
  // A real window: mostly glass, lead along the joints, many pieces.
  double glass = 0;
  std::set<float> tiles;
  for (std::size_t i = 0; i < map->planes.pixels(); ++i) {
    glass += map->planes.plane(ch_a)[i];
    tiles.insert(map->planes.plane(ch_tile)[i]);
  }
  glass /= static_cast<double>(map->planes.pixels());
  EXPECT_GT(glass, 0.5); // the circle is 79 % of the square
  EXPECT_LT(glass, 0.75); // stone outside the circle and the lead
  EXPECT_GT(tiles.size(), 120u);
}

} // namespace
} // namespace vitrail
