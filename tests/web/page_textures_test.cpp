// The browser window's textures (lib/web/page_textures) and its assembly from the shared
// model source (lib/web/embed_page.cmake).
#include "model/output_encoding.hpp"
#include "support/test_support.hpp"
#include "web/page_template.hpp"
#include "web/page_textures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vitrail {
namespace {

std::string source_file(const std::string& relative) { return test::read_file(std::string(VITRAIL_SOURCE_DIR) + "/" + relative); }

TEST(PageTextures, Base64MatchesTheStandardsVectors) {
  // RFC 4648, section 10.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(PageTextures, SrgbDecodeInvertsTheEncoder) {
  for (int c = 0; c <= 255; ++c) {
    const float e = static_cast<float>(c) / 255.0f;
    EXPECT_NEAR(glsl::srgb_encode(glsl::srgb_decode(e)), e, 2e-6f) << c;
  }
  EXPECT_EQ(glsl::srgb_decode(0.0f), 0.0f);
  EXPECT_NEAR(glsl::srgb_decode(1.0f), 1.0f, 1e-6f);
}

// What the page sees of a map differs from the map only by its 8-bit codes: half a code of
// sRGB for the glass, half a code of the thickness range, about 1/255 for the normal.
TEST(PageTextures, TheDecodedMapIsTheMapWithinHalfACode) {
  MapSource map = test::random_map(61, 37, 7);
  const PageTextures t = quantise_for_page(map, 2);
  ASSERT_EQ(t.glass.size(), 61u * 37u * 3u);
  const MapSource seen = decode_page_map(t, map);
  const float span = t.thickness_hi_mm - t.thickness_lo_mm;
  ASSERT_GT(span, 0.0f);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        const float g = map.planes.row(ch_r + c, y)[x];
        const float e = glsl::srgb_encode(g), es = glsl::srgb_encode(seen.planes.row(ch_r + c, y)[x]);
        ASSERT_LE(std::fabs(e - es), 0.5f / 255.0f + 1e-6f) << x << "," << y;
        ASSERT_NEAR(seen.planes.row(ch_nx + c, y)[x], map.planes.row(ch_nx + c, y)[x], 1.5f / 255.0f);
      }
      ASSERT_NEAR(seen.planes.row(ch_a, y)[x], map.planes.row(ch_a, y)[x], 0.5f / 255.0f + 1e-6f);
      ASSERT_NEAR(seen.planes.row(ch_paint, y)[x], map.planes.row(ch_paint, y)[x], 0.5f / 255.0f + 1e-6f);
      ASSERT_NEAR(seen.planes.row(ch_thickness, y)[x], map.planes.row(ch_thickness, y)[x],
                  0.5f * span / 255.0f + 1e-5f);
      const float nx = seen.planes.row(ch_nx, y)[x], ny = seen.planes.row(ch_ny, y)[x], nz = seen.planes.row(ch_nz, y)[x];
      ASSERT_NEAR(nx * nx + ny * ny + nz * nz, 1.0f, 1e-5f);
    }
}

TEST(PageTextures, ATextureIsAPngOfItsCodes) {
  std::vector<std::uint8_t> rgb(5 * 3 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 17);
  auto png = encode_png_rgb(rgb, 5, 3, "test");
  ASSERT_TRUE(png.ok()) << png.error().message;
  test::TempDir dir;
  test::write_file(dir.file("t.png"), *png);
  const test::Image img = test::read_image(dir.file("t.png"));
  ASSERT_EQ(img.width, 5);
  ASSERT_EQ(img.height, 3);
  ASSERT_EQ(img.channels, 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(img.px[i] * 255.0f, rgb[i], 1e-3f) << i;
}

// One source of the formulas: the page's fragment shader holds lib/model/paper_model.glsl and
// lib/model/output_encoding.glsl verbatim, behind a GLSL ES 3.00 prelude.
TEST(PageAssembly, TheFragmentShaderIsTheSharedModelSource) {
  const std::string shader = web::window_fragment_shader();
  ASSERT_EQ(shader.rfind("#version 300 es\n", 0), 0u) << shader.substr(0, 40);
  EXPECT_NE(shader.find("precision highp float;"), std::string::npos);
  for (const char* file : {"lib/model/paper_model.glsl", "lib/model/output_encoding.glsl"}) {
    const std::string text = source_file(file);
    ASSERT_FALSE(text.empty()) << file;
    EXPECT_NE(shader.find(text), std::string::npos) << file << " is not in the page's shader as it is";
  }
  // The physical variant adds lib/model/physical_model.glsl, as the CPU compiles it.
  const std::string physical = web::window_physical_fragment_shader();
  ASSERT_EQ(physical.rfind("#version 300 es\n", 0), 0u);
  EXPECT_NE(physical.find("#define VT_PHYSICAL"), std::string::npos);
  for (const char* file : {"lib/model/paper_model.glsl", "lib/model/physical_model.glsl", "lib/model/output_encoding.glsl"})
    EXPECT_NE(physical.find(source_file(file)), std::string::npos) << file;
  const std::string page = web::window_page_template();
  EXPECT_NE(page.find(shader), std::string::npos);
  EXPECT_NE(page.find(physical), std::string::npos);
  // Only the map's placeholders are left for run time.
  for (const char* p : {"@DATA@", "@GLASS@", "@COVER@", "@NORMAL@", "@SPECTRA@", "@TITLE@", "@GENERATOR@"})
    EXPECT_NE(page.find(p), std::string::npos) << p;
  for (const char* p : {"@VERT@", "@WINDOW_FRAG@", "@FLOOR_FRAG@", "@WINDOW_PHYSICAL_FRAG@", "@FLOOR_PHYSICAL_FRAG@", "@SCRIPT@"})
    EXPECT_EQ(page.find(p), std::string::npos) << p;
}

} // namespace
} // namespace vitrail
