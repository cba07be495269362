#include "segment/palette.hpp"

#include <gtest/gtest.h>

using namespace vitrail;
using namespace vitrail::seg;

TEST(Palette, BuiltinsAreNamedAndDistinct) {
  for (const char* name : {"cathedral", "heraldic"}) {
    auto p = load_palette(name);
    ASSERT_TRUE(p.ok()) << name;
    EXPECT_GE(p->glasses.size(), 7u);
    for (const auto& g : p->glasses)
      for (float c : g.linear) EXPECT_TRUE(c > 0.0f && c <= 1.0f) << g.name; // glass never opaque
  }
  EXPECT_TRUE(load_palette("photo")->from_photo);
}

TEST(Palette, FileFormatBothSyntaxesAndComments) {
  auto p = parse_palette("# my glass\n255 0 0 ruby red\n\n#00ff00 ; green\n  10 20 30\n", "p.txt");
  ASSERT_TRUE(p.ok()) << p.error().what();
  ASSERT_EQ(p->glasses.size(), 3u);
  EXPECT_EQ(p->glasses[0].name, "ruby red");
  EXPECT_FLOAT_EQ(p->glasses[0].linear[0], 1.0f);
  EXPECT_FLOAT_EQ(p->glasses[1].linear[1], 1.0f);
  EXPECT_EQ(p->glasses[2].name, "glass 3");
}

TEST(Palette, ErrorsNameTheLine) {
  auto bad = parse_palette("255 0 0\n256 1 2 too bright\n", "p.txt");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().subject, "p.txt:2");
  auto hex = parse_palette("\n\n#12345g\n", "q.txt");
  ASSERT_FALSE(hex.ok());
  EXPECT_EQ(hex.error().subject, "q.txt:3");
  auto empty = parse_palette("# nothing\n", "e.txt");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("no colours"), std::string::npos);
  auto missing = load_palette("/no/such/palette.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().subject, "--palette");
}

TEST(Palette, NearestGlassMatchesHue) {
  auto p = load_palette("heraldic");
  const Lab red = linear_rgb_to_lab(0.6, 0.02, 0.02), blue = linear_rgb_to_lab(0.02, 0.05, 0.5);
  EXPECT_EQ(p->glasses[nearest_glass(*p, red)].name, "gules");
  EXPECT_EQ(p->glasses[nearest_glass(*p, blue)].name, "azure");
}

// Issue 22, item 4: a palette without dark glass shows a black ground in its darkest sheet,
// not in clear glass (whose lack of colour once made it the nearest to black).
TEST(Palette, WithoutDarkGlassBlackGetsTheDarkestSheetNotClear) {
  auto p = parse_palette("#ffffff clear\n#f0d040 yellow\n", "light.txt");
  ASSERT_TRUE(p.ok()) << p.error().what();
  const GlassChoice black = choose_sheet(*p, linear_rgb_to_lab(0.0, 0.0, 0.0), 3.0);
  EXPECT_EQ(p->glasses[black.glass].name, "yellow");
  EXPECT_NEAR(black.thickness_mm, max_sheet_mm, 1e-9) << "its thickest, darkest sheet";
  const GlassChoice white = choose_sheet(*p, linear_rgb_to_lab(1.0, 1.0, 1.0), 3.0);
  EXPECT_EQ(p->glasses[white.glass].name, "clear");
  // A palette that has glass near the region's lightness matches as before, by hue too.
  auto dark = parse_palette("#ffffff clear\n#f0d040 yellow\n#202020 black\n", "dark.txt");
  ASSERT_TRUE(dark.ok());
  EXPECT_EQ(dark->glasses[choose_sheet(*dark, linear_rgb_to_lab(0.0, 0.0, 0.0), 3.0).glass].name, "black");
}
