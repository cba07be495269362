// `vitrail segment` and `vitrail render` as a user runs them: exit codes, one-line messages
// that name the file or option, nothing written on failure, odd inputs that must work.
#include "mapsource/map_source.hpp"
#include "support/json_reader.hpp"
#include "support/test_support.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace vitrail::test;
namespace OIIO = OIIO_NAMESPACE;

namespace {

// Writes a small test photo with `channels` channels in `type` (a gradient and a disc).
void write_photo(const std::string& path, int W, int H, int channels, OIIO::TypeDesc type,
                 const std::vector<std::string>& names = {}) {
  OIIO::ImageSpec spec(W, H, channels, type);
  if (!names.empty()) spec.channelnames = names;
  std::vector<float> px(static_cast<std::size_t>(W) * H * channels);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < channels; ++c) {
        const bool disc = std::hypot(x - W / 2.0, y - H / 2.0) < W / 4.0;
        px[(static_cast<std::size_t>(y) * W + x) * channels + c] =
            static_cast<float>(disc ? 0.9 - 0.3 * c : 0.1 + 0.6 * x / W + 0.1 * c);
      }
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data()));
  out->close();
}

std::string photo(const char* name) { return data_path(std::string("photos/") + name); }

} // namespace

TEST(SegmentCli, WritesMapWithAllChannelsAndParameters) {
  TempDir d;
  auto r = run_vitrail({"segment", photo("chelsea.png"), "-o", d.file("m.exr"), "--preview",
                        d.file("flat.png"), "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* key : {"\"tile_count\"", "\"solidity\"", "\"mean_delta_e\"", "\"lead_fraction\"",
                          "\"edge_on_lead_fraction\"", "\"timings\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  const Image m = read_image(d.file("m.exr"));
  ASSERT_EQ(m.channels, 10); // paint included (on by default)
  EXPECT_EQ(m.width, 451);
  EXPECT_NE(read_attribute(d.file("m.exr"), "vitrail:params").find("\"palette\":\"cathedral\""), std::string::npos);
  const Image flat = read_image(d.file("flat.png"));
  EXPECT_EQ(flat.width, 451);
  EXPECT_EQ(flat.at(0, 0, 0), 0.0f); // the frame is lead, black
}

TEST(SegmentCli, ByteIdenticalAtAnyThreadCount) {
  TempDir d;
  ASSERT_EQ(run_vitrail({"segment", photo("coffee.png"), "-o", d.file("a.exr"), "--threads", "1", "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_vitrail({"segment", photo("coffee.png"), "-o", d.file("b.exr"), "--threads", "2", "--quiet"}).exit_code, 0);
  EXPECT_TRUE(read_file(d.file("a.exr")) == read_file(d.file("b.exr")));
}

TEST(SegmentCli, RenderRelightsAndKeepsTheMap) {
  TempDir d;
  auto r = run_vitrail({"render", photo("rocket.jpg"), "-o", d.file("w.png"), "--save-map", d.file("m.exr"),
                        "--backend", "cpu", "--light-dir", "0.2,0.3,-1", "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"tiling\""), std::string::npos);
  EXPECT_EQ(read_image(d.file("w.png")).width, 640);
  EXPECT_EQ(read_image(d.file("m.exr")).channels, 10);
}

TEST(SegmentCli, OddInputsWork) {
  TempDir d;
  write_photo(d.file("grey.png"), 160, 120, 1, OIIO::TypeDesc::UINT8);
  write_photo(d.file("deep.png"), 160, 120, 3, OIIO::TypeDesc::UINT16);
  write_photo(d.file("alpha.png"), 160, 120, 4, OIIO::TypeDesc::UINT8);
  write_photo(d.file("cmyk.tif"), 160, 120, 4, OIIO::TypeDesc::UINT8, {"C", "M", "Y", "K"});
  write_photo(d.file("linear.exr"), 160, 120, 3, OIIO::TypeDesc::HALF);
  for (const char* f : {"grey.png", "deep.png", "alpha.png", "cmyk.tif", "linear.exr"}) {
    auto r = run_vitrail({"segment", d.file(f), "-o", d.file(std::string(f) + ".map.exr"), "--tiles", "20", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << f << ": " << r.err;
    EXPECT_EQ(read_image(d.file(std::string(f) + ".map.exr")).width, 160) << f;
  }
}

TEST(SegmentCli, FailuresNameTheirCauseAndWriteNothing) {
  TempDir d;
  write_photo(d.file("tiny.png"), 9, 9, 3, OIIO::TypeDesc::UINT8);
  write_file(d.file("bad.pal"), "255 0 0 red\n12 34\n");
  struct Case {
    std::vector<std::string> args;
    int code;
    std::string needle;
  };
  const std::string out = d.file("out.exr");
  const std::vector<Case> cases = {
      {{"segment", photo("coffee.png"), "-o", out, "--lead-width", "0"}, 2, "--lead-width"},
      {{"segment", photo("coffee.png"), "-o", out, "--tiles", "-3"}, 2, "--tiles"},
      {{"segment", photo("coffee.png"), "-o", out, "--smooth", "9"}, 2, "--smooth"},
      {{"segment", photo("coffee.png"), "-o", out, "--palette", "nosuch"}, 2, "--palette"},
      {{"segment", photo("coffee.png"), "-o", out, "--palette", d.file("bad.pal")}, 1, "bad.pal:2"},
      {{"segment", d.file("tiny.png"), "-o", out}, 1, "too small"},
      {{"segment", photo("coffee.png"), "-o", out, "--max-pixels", "1000"}, 1, "--max-pixels"},
      {{"segment", d.file("missing.png"), "-o", out}, 1, "missing.png"},
      {{"segment", photo("coffee.png"), "-o", d.file("no/such/dir/m.exr")}, 1, "no/such/dir"},
      {{"render", photo("coffee.png"), "-o", d.file("w.png"), "--ior", "0.5"}, 2, "--ior"},
      // Options one of which would silently win (issue 13): a usage error naming both.
      {{"segment", photo("coffee.png"), "-o", out, "--tiles", "100", "--tile-size", "20"}, 2,
       "--tile-size: cannot be given with --tiles"},
      {{"render", photo("coffee.png"), "-o", d.file("a.png"), "--preview", d.file("a.png")}, 2,
       "--preview: names the same file as -o"},
      {{"render", photo("coffee.png"), "-o", d.file("a.png"), "--save-map", d.file("m.exr"), "--preview",
        d.file("./m.exr")},
       2, "--preview: names the same file as --save-map"},
      {{"segment", photo("coffee.png"), "-o", out, "--preview", out}, 2, "--preview: names the same file as -o"},
  };
  for (const auto& c : cases) {
    const auto before = d.entries();
    auto r = run_vitrail(c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.needle << ": " << r.err;
    ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_EQ(d.entries(), before) << "something was written for " << c.needle;
  }
}

// A phone photo stores its pixels as the sensor saw them and says in EXIF how to turn them
// (design.md section 4's input side, issue 13): the window comes out upright, as a viewer shows
// the photo, and the map, the lit window and --json say what was done.
TEST(SegmentCli, ExifOrientationIsHonoured) {
  TempDir d;
  // Stored 160 x 80: the left half red, the right half blue.
  const int W = 160, H = 80;
  std::vector<unsigned char> px(static_cast<std::size_t>(W) * H * 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      unsigned char* p = &px[(static_cast<std::size_t>(y) * W + x) * 3];
      p[0] = x < W / 2 ? 200 : 30;
      p[1] = 40;
      p[2] = x < W / 2 ? 30 : 200;
    }
  struct Case {
    int orientation;
    bool red_on_top; // 6 turns the stored left edge to the top, 8 to the bottom
  };
  for (const Case c : {Case{6, true}, Case{8, false}}) {
    SCOPED_TRACE(c.orientation);
    const std::string jpg = d.file("phone" + std::to_string(c.orientation) + ".jpg");
    OIIO::ImageSpec spec(W, H, 3, OIIO::TypeUInt8);
    spec.attribute("Orientation", c.orientation);
    auto out = OIIO::ImageOutput::create(jpg);
    ASSERT_TRUE(out && out->open(jpg, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeUInt8, px.data()));
    out->close();
    const std::string map = d.file("m.exr"), flat = d.file("flat.png"), lit = d.file("lit.png");
    auto r = run_vitrail({"segment", jpg, "-o", map, "--preview", flat, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("EXIF orientation " + std::to_string(c.orientation)), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("\"orientation\":\"EXIF orientation " + std::to_string(c.orientation) + ": turned 90 degrees"),
              std::string::npos)
        << r.out;
    const Image f = read_image(flat);
    ASSERT_EQ(f.width, H);
    ASSERT_EQ(f.height, W);
    const int top = W / 4, bottom = 3 * W / 4, mid = H / 2;
    const bool red_top = f.at(mid, top, 0) > f.at(mid, top, 2);
    const bool blue_bottom = f.at(mid, bottom, 2) > f.at(mid, bottom, 0);
    EXPECT_EQ(red_top, c.red_on_top);
    EXPECT_EQ(blue_bottom, c.red_on_top);
    EXPECT_NE(read_attribute(map, "vitrail:orientation").find("turned 90 degrees"), std::string::npos);
    r = run_vitrail({"render", jpg, "-o", lit, "--backend", "cpu", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_image(lit).width, H);
    EXPECT_NE(read_attribute(lit, "vitrail:orientation").find("turned 90 degrees"), std::string::npos);
  }
}

// Issue 13, item 9: messages a new user reads.  A mistyped option or command gets the close
// match and the command's own help; an option missing its value says so (not "--output is
// required"); an impossible date says why; numbers for people are short.
TEST(SegmentCli, UsageMessagesHelpTheUser) {
  TempDir d;
  const std::string p = photo("rocket.jpg"), out = d.file("m.exr");
  struct Case {
    std::vector<std::string> args;
    std::string line;
  };
  const std::vector<Case> cases = {
      {{"segment", p, "-o", out, "--tilez", "5"},
       "vitrail: error: --tilez: unknown option for segment (did you mean --tiles?) (see 'vitrail segment --help')"},
      {{"relight", rose, "-o", d.file("a.png"), "--light-dirr", "0,0,-1"},
       "vitrail: error: --light-dirr: unknown option for relight (did you mean --light-dir?) (see 'vitrail relight "
       "--help')"},
      {{"segmnt", p, "-o", out},
       "vitrail: error: 'segmnt' is not a command (did you mean segment?); the commands are segment, relight, render, "
       "sequence and sun (see 'vitrail --help')"},
      {{"segment", p, "--tiles", "-o", out}, "vitrail: error: --tiles: needs a value (see 'vitrail segment --help')"},
      {{"segment", p, "-o", out, "--tiles"}, "vitrail: error: --tiles: needs a value (see 'vitrail segment --help')"},
      {{"sequence", rose, "-o", d.file("f_%02d.png"), "--lat", "1", "--lon", "1", "--date", "2024-02-30", "--tz",
        "UTC"},
       "vitrail: error: --date: is not a day of the calendar: February 2024 has 29 days (got '2024-02-30')"},
  };
  for (const Case& c : cases) {
    const auto r = run_vitrail(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.line;
    EXPECT_EQ(r.err, c.line + "\n");
  }
  EXPECT_TRUE(d.entries().empty());
  // Negative numbers are still values.
  const auto neg = run_vitrail({"relight", rose, "-o", d.file("lit.png"), "--light-dir", "-0.3,0.5,-0.8",
                                "--exposure", "-1", "--backend", "cpu", "--quiet"});
  EXPECT_EQ(neg.exit_code, 0) << neg.err;
  // The lead width in the progress line has a digit after the point, not nine.
  const auto seg = run_vitrail({"segment", p, "-o", out});
  ASSERT_EQ(seg.exit_code, 0) << seg.err;
  const auto at = seg.err.find(", lead ");
  ASSERT_NE(at, std::string::npos) << seg.err;
  const std::string lead = seg.err.substr(at + 7, seg.err.find(" px", at) - at - 7);
  EXPECT_LE(lead.size(), 4u) << lead;
}

// The header's window width (a float attribute), as relight reads it.
double window_width_of(const std::string& map) {
  auto m = vitrail::read_map_source(map, vitrail::MapReadOptions{});
  return m.ok() && m->window_width_m ? *m->window_width_m : -1.0;
}

// Issue 12, item 2 (physical size): segment takes --window-width and writes it into the map's
// header, which relight then uses; the came can be given in millimetres of that window.
TEST(SegmentCli, WindowWidthAndLeadInMillimetres) {
  TempDir d;
  const std::string p = photo("coffee.png"); // 600 px wide
  auto r = run_vitrail({"segment", p, "-o", d.file("m.exr"), "--window-width", "0.6", "--lead-mm", "6", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(window_width_of(d.file("m.exr")), 0.6, 1e-6);
  EXPECT_EQ(read_attribute(d.file("m.exr"), "vitrail:lead_width_px"), "6") << "6 mm of 600 mm is 6 of 600 px";
  EXPECT_EQ(read_attribute(d.file("m.exr"), "vitrail:lead_width_mm"), "6");
  // Without them, a 1 m window, and the lead in mm follows from the pixels.
  r = run_vitrail({"segment", p, "-o", d.file("d.exr"), "--lead-width", "3", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(window_width_of(d.file("d.exr")), 1.0, 1e-6);
  EXPECT_EQ(read_attribute(d.file("d.exr"), "vitrail:lead_width_mm"), "5");
  // render's saved map carries it too.
  r = run_vitrail({"render", p, "-o", d.file("lit.png"), "--save-map", d.file("r.exr"), "--window-width", "0.45",
                   "--backend", "cpu", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(window_width_of(d.file("r.exr")), 0.45, 1e-6);
  // Both widths of the came at once, or a came under a pixel, are usage errors.
  r = run_vitrail({"segment", p, "-o", d.file("x.exr"), "--lead-mm", "6", "--lead-width", "3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--lead-mm: cannot be given with --lead-width"), std::string::npos) << r.err;
  r = run_vitrail({"segment", p, "-o", d.file("x.exr"), "--lead-mm", "0.5", "--window-width", "10"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("under the 1 px a came needs"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d.file("x.exr")));
}

// Issue 22, item 4: a palette that cannot show the photo says so, on stderr and in --json,
// and its black ground is its darkest glass, not clear.
TEST(SegmentCli, APaletteThatCannotShowThePhotoWarnsAndKeepsTheDarkDark) {
  TempDir d;
  write_file(d.file("light.txt"), "#ffffff clear\n#f0d040 yellow\n");
  // A black ground with a golden square.
  OIIO::ImageSpec spec(300, 200, 3, OIIO::TypeUInt8);
  std::vector<unsigned char> px(300 * 200 * 3, 0);
  for (int y = 60; y < 140; ++y)
    for (int x = 100; x < 200; ++x) px[(y * 300 + x) * 3] = 230, px[(y * 300 + x) * 3 + 1] = 200, px[(y * 300 + x) * 3 + 2] = 50;
  auto out = OIIO::ImageOutput::create(d.file("black.png"));
  ASSERT_TRUE(out && out->open(d.file("black.png"), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeUInt8, px.data()));
  out->close();
  const auto r = run_vitrail({"segment", d.file("black.png"), "-o", d.file("m.exr"), "--palette", d.file("light.txt"),
                              "--preview", d.file("flat.png"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse_json(r.out);
  ASSERT_TRUE(j) << r.out;
  EXPECT_GT(j->num("glass.far_from_palette_pieces"), 0);
  EXPECT_GT(j->num("glass.farthest_from_palette_delta_e"), 25);
  EXPECT_NE(r.err.find("vitrail: warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--palette " + d.file("light.txt")), std::string::npos) << r.err;
  // The ground's corner, in the flat window: the darkest glass there is, far below clear.
  const Image flat = read_image(d.file("flat.png"));
  ASSERT_EQ(flat.width, 300);
  double sum = 0;
  for (int y = 20; y < 40; ++y)
    for (int x = 20; x < 60; ++x) sum += (flat.at(x, y, 0) + flat.at(x, y, 1) + flat.at(x, y, 2)) / 3;
  EXPECT_LT(sum / (20 * 40), 0.75) << "the black ground is shown in clear glass";
  // The shipped palette can show a shipped photo: no such warning at the defaults.
  const auto ok = run_vitrail({"segment", photo("chelsea.png"), "-o", d.file("c.exr")});
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
}

// Issue 22, item 2: a window of a physical size is buildable at its defaults: a real came,
// the pieces its area and that came allow, the lead about 15% of it at most; what cannot be
// met is met as closely as it can be and said so.  Without a size, today's look.
TEST(SegmentCli, AWindowOfAPhysicalSizeIsBuildableAtItsDefaults) {
  TempDir d;
  const std::string p = photo("chelsea.png");
  auto segment = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"segment", p, "-o", d.file("m.exr"), "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_vitrail(args);
  };
  for (const char* width : {"0.4", "0.6", "1.0"}) {
    const auto r = segment({"--window-width", width});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = parse_json(r.out);
    ASSERT_TRUE(j) << r.out;
    EXPECT_NEAR(j->num("pattern.face_mm"), 4.8, 1e-6) << width << " m: a 3/16 inch came";
    EXPECT_LE(j->num("tiling.lead_fraction"), 0.155) << width << " m";
    EXPECT_TRUE(j->at("tiling.targets.physical")->boolean);
    EXPECT_LE(j->num("tiling.targets.border_share"), 0.075 + 1e-9) << width;
    const test::JsonValue* warnings = j->at("pattern.warnings");
    ASSERT_TRUE(warnings);
    EXPECT_TRUE(warnings->items.empty()) << width << " m: the cartoon warns";
    // What stderr announces is what is cut for.
    EXPECT_NE(r.err.find("into about " + std::to_string(static_cast<int>(j->num("tiling.targets.pieces"))) + " pieces"),
              std::string::npos)
        << r.err;
  }
  // A real came asked for: the design follows it instead of collapsing under it.
  const auto six = segment({"--window-width", "0.4", "--lead-mm", "6"});
  ASSERT_EQ(six.exit_code, 0) << six.err;
  const auto six_j = parse_json(six.out);
  EXPECT_LE(six_j->num("tiling.lead_fraction"), 0.155);
  // Too many pieces for the size: as many as it holds, said on stderr and in --json.
  const auto many = segment({"--window-width", "0.4", "--tiles", "150"});
  ASSERT_EQ(many.exit_code, 0) << many.err;
  const auto many_j = parse_json(many.out);
  const double most = many_j->num("tiling.targets.pieces_max");
  EXPECT_LT(most, 150);
  EXPECT_EQ(many_j->num("tiling.targets.pieces"), most);
  EXPECT_EQ(many_j->num("tiling.targets.pieces_asked"), 150);
  EXPECT_NE(many.err.find("vitrail: warning: --tiles 150: a 0.4 m window with 4.8 mm came holds about"),
            std::string::npos) << many.err;
  ASSERT_EQ(many_j->at("tiling.targets.notes")->items.size(), 1u);
  // A came too wide for the window: one piece, and why.
  const auto wide = segment({"--window-width", "0.3", "--lead-mm", "25"});
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  EXPECT_NE(wide.err.find("by itself, more than the 15%"), std::string::npos) << wide.err;
  // Without a size, the photo's look: the came in pixels of the photo, about 150 pieces.
  const auto plain = segment({});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto plain_j = parse_json(plain.out);
  EXPECT_FALSE(plain_j->at("tiling.targets.physical")->boolean);
  EXPECT_NEAR(plain_j->num("tiling.lead_width_px"), std::max(1.5, 0.004 * std::sqrt(451.0 * 300.0)), 1e-9);
  EXPECT_EQ(plain_j->num("tiling.targets.pieces"), 150);
  // A size that cannot be meant is refused, with what was meant.
  const auto cm = segment({"--window-width", "60"});
  EXPECT_EQ(cm.exit_code, 2);
  EXPECT_NE(cm.err.find("--window-width: must be in [0.05, 20]: it is in metres, and no window is 60 m wide: did you mean 0.60?"),
            std::string::npos) << cm.err;
  const auto mm = segment({"--window-width", "600"});
  EXPECT_NE(mm.err.find("did you mean 0.60?"), std::string::npos) << mm.err;
}
