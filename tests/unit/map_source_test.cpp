// Reading map sources exactly as docs/map-source.md says: the canonical EXR by channel
// name, painted maps (sRGB 8/16-bit, linear float, alpha as coverage, not premultiplied),
// header attributes, --lead-threshold, and every malformed input refused with its reason.
#include "core/srgb.hpp"
#include "mapsource/exr_header_guard.hpp"
#include "mapsource/map_source.hpp"
#include "support/test_support.hpp"

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>

namespace vitrail {
namespace {

namespace OIIO = OIIO_NAMESPACE;

// Writes an image with OIIO, raw values (alpha unassociated).
void write_raw(const std::string& path, int W, int H, const std::vector<std::string>& channels,
               OIIO::TypeDesc type, const std::vector<float>& px,
               const std::vector<std::pair<std::string, float>>& attrs = {}) {
  OIIO::ImageSpec spec(W, H, static_cast<int>(channels.size()), type);
  spec.channelnames.assign(channels.begin(), channels.end());
  for (int c = 0; c < spec.nchannels; ++c)
    if (channels[c] == "A") spec.alpha_channel = c;
  spec.attribute("oiio:UnassociatedAlpha", 1);
  for (const auto& [k, v] : attrs) spec.attribute(k, v);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data()));
  ASSERT_TRUE(out->close());
}

Result<MapSource> read(const std::string& path, std::optional<double> lead = std::nullopt) {
  MapReadOptions o;
  o.lead_threshold = lead;
  o.threads = 2;
  return read_map_source(path, o);
}

TEST(MapSource, CanonicalExrRoundTrips) {
  test::TempDir dir;
  MapSource m = test::random_map(37, 23, 11);
  const std::string path = dir.file("map.exr");
  ASSERT_TRUE(write_map_source(m, path, 4.5, 2.0, {{"vitrail:seed", "42"}}).ok());
  auto back = read(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_TRUE(back->has_thickness && back->has_normals && back->has_tiles && back->has_paint);
  EXPECT_DOUBLE_EQ(*back->ref_thickness_mm, 4.5);
  EXPECT_DOUBLE_EQ(*back->window_width_m, 2.0);
  bool seed_kept = false;
  for (const auto& [k, v] : back->attributes) seed_kept |= (k == "vitrail:seed" && v == "42");
  EXPECT_TRUE(seed_kept);
  for (int c = 0; c < map_channel_count; ++c)
    for (std::size_t i = 0; i < m.planes.pixels(); ++i) {
      const float want = m.planes.plane(c)[i], got = back->planes.plane(c)[i];
      // half for colour, coverage and normals (normals renormalised on reading)
      const float tol = (c == ch_thickness || c == ch_tile) ? 0.0f : 2e-3f;
      ASSERT_NEAR(got, want, tol) << map_channel_names[c] << " pixel " << i;
    }
}

// The paint channel (design.md section 1): written only when the map has paint, read by
// name, 0 where absent; a value outside [0, 1] is clamped with a warning, since paint stops
// a fraction of the light.
TEST(MapSource, PaintIsWrittenWhenPresentAndReadAsZeroWhenAbsent) {
  test::TempDir dir;
  MapSource m = test::random_map(19, 13, 5);
  m.has_paint = false;
  ASSERT_TRUE(write_map_source(m, dir.file("plain.exr"), 3, 1, {}).ok());
  auto plain = read(dir.file("plain.exr"));
  ASSERT_TRUE(plain.ok()) << plain.error().what();
  EXPECT_FALSE(plain->has_paint);
  for (std::size_t i = 0; i < plain->planes.pixels(); ++i) ASSERT_EQ(plain->planes.plane(ch_paint)[i], 0.0f);
  auto in = OIIO::ImageInput::open(dir.file("plain.exr"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 9) << "no paint channel in a map without paint";

  m.has_paint = true;
  m.planes.plane(ch_paint)[0] = 1.5f;  // written as it is, clamped when read
  m.planes.plane(ch_paint)[1] = -0.25f;
  ASSERT_TRUE(write_map_source(m, dir.file("painted.exr"), 3, 1, {}).ok());
  auto painted = read(dir.file("painted.exr"));
  ASSERT_TRUE(painted.ok()) << painted.error().what();
  EXPECT_TRUE(painted->has_paint);
  EXPECT_EQ(painted->planes.plane(ch_paint)[0], 1.0f);
  EXPECT_EQ(painted->planes.plane(ch_paint)[1], 0.0f);
  ASSERT_EQ(painted->warnings.size(), 1u);
  EXPECT_EQ(painted->warnings[0], "2 paint values outside [0,1] were clamped (paint stops a fraction of the light)");
}

// The half channels hold exactly what Imath's half(float) gives, round to nearest even,
// whichever conversion the writer used (F16C eight at a time, or one by one): zeros, the
// smallest subnormals, exact ties, values just either side of a tie, ones, normals' range,
// and every 1/4096 step in [0, 1] (a map's colours), over a row long enough for both paths.
TEST(MapSource, HalfChannelsAreRoundedToNearestEvenLikeImath) {
  std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 5.96046448e-8f, 2.98023224e-8f, 8.94069672e-8f,
                               6.10351562e-5f, 6.09755516e-5f, 1.00048828f, 1.00097656f, 1.00073242f,
                               0.999755859f, 65504.0f, 0.333333333f, 0.1f, 0.7071067f};
  const float tie = 1.0f + 1.0f / 2048; // halfway between two halves: even wins
  values.push_back(tie);
  values.push_back(std::nextafter(tie, 2.0f));
  values.push_back(std::nextafter(tie, 0.0f));
  for (int k = 0; k <= 4096; ++k) values.push_back(static_cast<float>(k) / 4096.0f);
  const int W = static_cast<int>(values.size());
  MapSource map = make_blank_map(W, 1);
  for (int x = 0; x < W; ++x) map.planes.at(ch_r, x, 0) = values[x];
  test::TempDir dir;
  const std::string path = dir.file("halves.exr");
  ASSERT_TRUE(write_map_source(map, path, 3.0, 1.0, {}).ok());
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  std::vector<half> stored(static_cast<std::size_t>(W));
  ASSERT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeHalf, stored.data()));
  for (int x = 0; x < W; ++x) {
    const half want(values[x]);
    EXPECT_EQ(stored[x].bits(), want.bits()) << "value " << values[x] << " at " << x;
  }
}

TEST(MapSource, AbsentChannelsTakeTheirDefaults) {
  test::TempDir dir;
  const std::string path = dir.file("rgb.exr");
  write_raw(path, 2, 1, {"R", "G", "B"}, OIIO::TypeFloat, {0.5f, 0.25f, 0.125f, 1, 1, 1},
            {{"vitrail:ref_thickness_mm", 2.0f}});
  auto m = read(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_FLOAT_EQ(m->planes.at(ch_r, 0, 0), 0.5f) << "float files are linear";
  EXPECT_FLOAT_EQ(m->planes.at(ch_a, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(m->planes.at(ch_thickness, 0, 0), 2.0f) << "thickness defaults to d_ref";
  EXPECT_FLOAT_EQ(m->planes.at(ch_nz, 1, 0), 1.0f);
  EXPECT_FALSE(m->has_tiles);
}

TEST(MapSource, PaintedPngIsSrgbDecodedWithUnassociatedAlpha) {
  test::TempDir dir;
  const std::string path = dir.file("painted.png");
  const float v = 200.0f / 255.0f, a = 128.0f / 255.0f;
  write_raw(path, 1, 1, {"R", "G", "B", "A"}, OIIO::TypeUInt8, {v, v, v, a});
  auto m = read(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_NEAR(m->planes.at(ch_r, 0, 0), srgb_to_linear(v), 1e-6) << "colour is not premultiplied";
  EXPECT_NEAR(m->planes.at(ch_a, 0, 0), a, 1e-6);
}

TEST(MapSource, SixteenBitAndGreyMaps) {
  test::TempDir dir;
  const std::string p16 = dir.file("sixteen.png");
  const float v = 40000.0f / 65535.0f;
  write_raw(p16, 1, 1, {"R", "G", "B"}, OIIO::TypeUInt16, {v, v, v});
  auto m16 = read(p16);
  ASSERT_TRUE(m16.ok());
  EXPECT_NEAR(m16->planes.at(ch_g, 0, 0), srgb_to_linear(v), 1e-6);

  const std::string grey = dir.file("grey.png");
  write_raw(grey, 2, 1, {"Y"}, OIIO::TypeUInt8, {0.0f, 1.0f});
  auto mg = read(grey);
  ASSERT_TRUE(mg.ok()) << mg.error().what();
  EXPECT_FLOAT_EQ(mg->planes.at(ch_b, 1, 0), 1.0f);
  EXPECT_FLOAT_EQ(mg->planes.at(ch_r, 1, 0), mg->planes.at(ch_g, 1, 0));

  const std::string grey_alpha = dir.file("grey_alpha.png");
  write_raw(grey_alpha, 1, 1, {"Y", "A"}, OIIO::TypeUInt8, {1.0f, 0.0f});
  auto mga = read(grey_alpha);
  ASSERT_TRUE(mga.ok()) << mga.error().what();
  EXPECT_FLOAT_EQ(mga->planes.at(ch_a, 0, 0), 0.0f) << "second channel of a grey map is coverage";
}

TEST(MapSource, LeadThresholdMakesDarkPixelsLead) {
  test::TempDir dir;
  const std::string path = dir.file("lines.png");
  write_raw(path, 3, 1, {"R", "G", "B"}, OIIO::TypeUInt8,
            {0.02f, 0.01f, 0.0f, 0.2f, 0.05f, 0.05f, 0.9f, 0.8f, 0.1f});
  auto m = read(path, 0.1);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->planes.at(ch_a, 0, 0), 0.0f);
  EXPECT_EQ(m->planes.at(ch_a, 1, 0), 1.0f) << "max(R,G,B) = 0.2 > 0.1";
  EXPECT_EQ(m->planes.at(ch_a, 2, 0), 1.0f);
}

TEST(MapSource, OutOfRangeFloatColoursAreClampedWithAWarning) {
  test::TempDir dir;
  const std::string path = dir.file("hot.exr");
  write_raw(path, 1, 1, {"R", "G", "B"}, OIIO::TypeFloat, {3.0f, -0.5f, 0.5f});
  auto m = read(path);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->planes.at(ch_r, 0, 0), 1.0f);
  EXPECT_EQ(m->planes.at(ch_g, 0, 0), 0.0f);
  ASSERT_EQ(m->warnings.size(), 1u);
}

TEST(MapSource, NonUnitNormalsAreNormalised) {
  test::TempDir dir;
  const std::string path = dir.file("n.exr");
  write_raw(path, 1, 1, {"R", "G", "B", "N.x", "N.y", "N.z"}, OIIO::TypeFloat, {1, 1, 1, 0.0f, 3.0f, 4.0f});
  auto m = read(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_FLOAT_EQ(m->planes.at(ch_ny, 0, 0), 0.6f);
  EXPECT_FLOAT_EQ(m->planes.at(ch_nz, 0, 0), 0.8f);
}

struct BadCase {
  const char* name;
  std::vector<std::string> channels;
  std::vector<float> px;
  const char* expect; // in the message
};

TEST(MapSource, MalformedContentIsRefusedWithChannelAndPixel) {
  const BadCase cases[] = {
      {"nan.exr", {"R", "G", "B"}, {1, 1, 1, 1, NAN, 1}, "NaN in channel 'G' at pixel (1, 0)"},
      {"inf.exr", {"R", "G", "B", "A"}, {1, 1, 1, INFINITY, 1, 1, 1, 1}, "Inf in channel 'A' at pixel (0, 0)"},
      {"thick.exr", {"R", "G", "B", "thickness"}, {1, 1, 1, 3, 1, 1, 1, -1}, "thickness"},
      {"absurd.exr", {"R", "G", "B", "thickness"}, {1, 1, 1, 1e6f, 1, 1, 1, 1}, "outside [0, 1000]"},
      {"zero_n.exr", {"R", "G", "B", "N.x", "N.y", "N.z"}, {1, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1}, "zero normal at pixel (0, 0)"},
      {"back_n.exr", {"R", "G", "B", "N.x", "N.y", "N.z"}, {1, 1, 1, 0, 0, -1, 1, 1, 1, 0, 0, 1}, "out of the room"},
      {"some_n.exr", {"R", "G", "B", "N.x"}, {1, 1, 1, 0, 1, 1, 1, 0}, "only some of the channels"},
  };
  test::TempDir dir;
  for (const auto& c : cases) {
    const std::string path = dir.file(c.name);
    const int W = static_cast<int>(c.px.size() / c.channels.size());
    write_raw(path, W, 1, c.channels, OIIO::TypeFloat, c.px);
    auto m = read(path);
    ASSERT_FALSE(m.ok()) << c.name;
    EXPECT_EQ(m.error().kind, ErrorKind::input);
    EXPECT_EQ(m.error().subject, path);
    EXPECT_NE(m.error().message.find(c.expect), std::string::npos) << m.error().what();
  }
}

TEST(MapSource, BrokenFilesAreRefused) {
  test::TempDir dir;
  test::write_file(dir.file("empty.png"), "");
  test::write_file(dir.file("garbage.png"), std::string(4000, 'x'));
  test::write_file(dir.file("garbage.exr"), "not an exr file at all, just text\n");
  // Truncated copies of real files of three formats.
  const std::string png = test::read_file(test::data_path("photos/astronaut.png"));
  test::write_file(dir.file("truncated.png"), png.substr(0, png.size() / 2));
  const std::string jpg = test::read_file(test::data_path("photos/rocket.jpg"));
  test::write_file(dir.file("truncated.jpg"), jpg.substr(0, jpg.size() / 2));
  const std::string exr = test::read_file(test::data_path("rose_window.exr"));
  test::write_file(dir.file("truncated.exr"), exr.substr(0, exr.size() / 2));
  for (const char* name : {"empty.png", "garbage.png", "garbage.exr", "truncated.png", "truncated.jpg",
                           "truncated.exr", "missing.png"}) {
    auto m = read(dir.file(name));
    ASSERT_FALSE(m.ok()) << name << " was accepted";
    EXPECT_EQ(m.error().subject, dir.file(name));
    EXPECT_EQ(m.error().what().find('\n'), std::string::npos) << "one line";
  }
}

TEST(MapSource, MaxPixelsIsCheckedBeforeDecoding) {
  MapReadOptions o;
  o.max_pixels = 512 * 512 - 1;
  auto m = read_map_source(test::data_path("rose_window.exr"), o);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("more than --max-pixels"), std::string::npos) << m.error().what();
}

} // namespace
} // namespace vitrail

// ---- the OpenEXR header guard (mapsource/exr_header_guard) -----------------------------------
namespace vitrail {
namespace {

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int k = 0; k < 4; ++k) s[static_cast<std::size_t>(k)] = static_cast<char>((v >> (8 * k)) & 0xff);
  return s;
}
std::string attribute(const std::string& name, const std::string& type, const std::string& value,
                      std::int64_t claimed = -1) {
  return name + '\0' + type + '\0' + le32(static_cast<std::uint32_t>(claimed < 0 ? value.size() : claimed)) + value;
}
std::string box2i(int x0, int y0, int x1, int y1) {
  return le32(static_cast<std::uint32_t>(x0)) + le32(static_cast<std::uint32_t>(y0)) +
         le32(static_cast<std::uint32_t>(x1)) + le32(static_cast<std::uint32_t>(y1));
}
const std::string exr_magic = le32(20000630u) + le32(2u);

TEST(ExrHeaderGuard, AttributesClaimingMoreThanTheFileAreRejectedBeforeOpenExrSeesThem) {
  const std::string ok = exr_magic + attribute("dataWindow", "box2i", box2i(0, 0, 63, 31)) + '\0';
  EXPECT_TRUE(check_exr_header(ok, ok.size() + 1000, "a.exr", 1 << 20).ok());
  const std::string lying = exr_magic + attribute("channels", "chlist", "R", 1644167187) + '\0';
  const Status s = check_exr_header(lying, lying.size(), "b.exr", 1 << 20);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().subject, "b.exr");
  EXPECT_NE(s.error().message.find("'channels' claims 1644167187 bytes"), std::string::npos) << s.error().message;
  const std::string huge = exr_magic + attribute("dataWindow", "box2i", box2i(0, 0, 99999, 99999)) + '\0';
  const Status h = check_exr_header(huge, huge.size(), "c.exr", 1 << 20);
  ASSERT_FALSE(h.ok());
  EXPECT_NE(h.error().message.find("100000x100000"), std::string::npos) << h.error().message;
  // Not OpenEXR, or a header longer than what was read: left to the decoders.
  EXPECT_TRUE(check_exr_header("\x89PNG\r\n\x1a\n", 100, "d.png", 1 << 20).ok());
  EXPECT_TRUE(check_exr_header(exr_magic + "dataWin", 1 << 20, "e.exr", 1 << 20).ok());
}

} // namespace
} // namespace vitrail
