// The output stage: exposure, tone maps and the sRGB transfer function (docs/command-line.md).
#include "core/srgb.hpp"
#include "output/encode.hpp"
#include "output/output_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace vitrail {
namespace {

TEST(Encode, SrgbMatchesTheExactCurve) {
  for (int k = 0; k <= 100000; ++k) {
    const double v = k / 100000.0;
    EXPECT_NEAR(encode_srgb(static_cast<float>(v)), linear_to_srgb(v), 2e-6) << v;
  }
}

TEST(Encode, EightBitLevelsRoundTripExactly) {
  // Every 8-bit level decoded to linear and encoded again gives the same level.
  LinearRGB img(256, 1, 3);
  for (int k = 0; k < 256; ++k)
    for (int c = 0; c < 3; ++c) img.at(c, k, 0) = static_cast<float>(srgb_to_linear(k / 255.0));
  EncodeOptions o;
  o.sample = SampleType::u8;
  const EncodedImage e = encode_image(img, o);
  for (int k = 0; k < 256; ++k)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(e.bytes[k * 3 + c], k) << "level " << k;
}

TEST(Encode, SixteenBitIsWithinHalfAStep) {
  LinearRGB img(1000, 1, 3);
  for (int k = 0; k < 1000; ++k)
    for (int c = 0; c < 3; ++c) img.at(c, k, 0) = static_cast<float>(k) / 999.0f;
  EncodeOptions o;
  o.sample = SampleType::u16;
  const EncodedImage e = encode_image(img, o);
  const auto* s = reinterpret_cast<const std::uint16_t*>(e.bytes.data());
  for (int k = 0; k < 1000; ++k) {
    const double want = linear_to_srgb(k / 999.0) * 65535.0;
    EXPECT_LE(std::fabs(s[k * 3] - want), 0.5 + 0.2) << k;
  }
}

// Every tone map keeps the top of the range white, up to the largest radiance that the
// largest exposure (+30 EV) can make: the soft shoulder once lost its 1 past 2^24 and gave 0.
TEST(Encode, ToneMapsStayWhiteAtAnyBrightness) {
  for (Tonemap t : {Tonemap::none, Tonemap::soft, Tonemap::reinhard, Tonemap::aces})
    for (float x : {8.0f, 1e3f, 16777216.0f, 33554432.0f, 1e9f, 3e38f}) {
      const float y = apply_tonemap(t, x);
      EXPECT_GE(y, t == Tonemap::reinhard && x < 1e3f ? 0.8f : 0.99f) << static_cast<int>(t) << " at " << x;
      EXPECT_LE(y, 1.0f);
    }
  // And the soft shoulder is continuous and rising through its clamp at 64.
  float last = 0;
  for (float x = 0.75f; x < 80.0f; x *= 1.01f) {
    const float y = apply_tonemap(Tonemap::soft, x);
    EXPECT_GE(y, last) << x;
    last = y;
  }
  EXPECT_EQ(apply_tonemap(Tonemap::soft, 0.5f), 0.5f);
}

TEST(Encode, NoneClampsAndExposureScales) {
  LinearRGB img(3, 1, 3);
  const float v[3] = {-1.0f, 0.25f, 7.0f};
  for (int x = 0; x < 3; ++x)
    for (int c = 0; c < 3; ++c) img.at(c, x, 0) = v[x];
  EncodeOptions o;
  o.sample = SampleType::u8;
  EncodedImage e = encode_image(img, o);
  EXPECT_EQ(e.bytes[0], 0);
  EXPECT_EQ(e.bytes[3], static_cast<int>(std::lround(linear_to_srgb(0.25) * 255)));
  EXPECT_EQ(e.bytes[6], 255);
  o.exposure_ev = 1; // 0.25 * 2 = 0.5
  e = encode_image(img, o);
  EXPECT_EQ(e.bytes[3], static_cast<int>(std::lround(linear_to_srgb(0.5) * 255)));
}

TEST(Encode, FloatOutputsAreLinearTimesExposureWithoutToneMap) {
  LinearRGB img(2, 1, 3);
  img.at(0, 0, 0) = 3.5f;
  img.at(1, 1, 0) = 0.125f;
  EncodeOptions o;
  o.sample = SampleType::f32;
  o.exposure_ev = -1;
  o.tonemap = Tonemap::aces; // ignored for float outputs
  const EncodedImage e = encode_image(img, o);
  float f[6];
  std::memcpy(f, e.bytes.data(), sizeof f);
  EXPECT_FLOAT_EQ(f[0], 1.75f);
  EXPECT_FLOAT_EQ(f[4], 0.0625f);
}

TEST(Encode, ToneMapsAreMonotoneAndBounded) {
  for (Tonemap t : {Tonemap::none, Tonemap::reinhard, Tonemap::aces}) {
    float prev = 0;
    for (float x = 0; x < 100; x += 0.01f) {
      const float y = apply_tonemap(t, x);
      EXPECT_GE(y, prev - 1e-6f);
      EXPECT_LE(y, 1.0f);
      EXPECT_GE(y, 0.0f);
      prev = y;
    }
    EXPECT_EQ(apply_tonemap(t, NAN), 0.0f) << "NaN never reaches an output";
  }
  EXPECT_NEAR(apply_tonemap(Tonemap::reinhard, 1.0f), 0.5f, 1e-7);
}

TEST(OutputFormat, ExtensionsAndDepths) {
  EXPECT_EQ(resolve_output_format("a/b.PNG", "", "auto")->sample, SampleType::u8);
  EXPECT_EQ(resolve_output_format("b.exr", "", "auto")->sample, SampleType::f32);
  EXPECT_EQ(resolve_output_format("b.tiff", "", "auto")->sample, SampleType::u16);
  EXPECT_EQ(resolve_output_format("b.jpeg", "", "auto")->oiio_name, "jpeg");
  EXPECT_EQ(resolve_output_format("-", "webp", "auto")->name, "webp");
  const auto bad_ext = resolve_output_format("x.bmpx", "", "auto");
  ASSERT_FALSE(bad_ext.ok());
  EXPECT_NE(bad_ext.error().what().find(".bmpx"), std::string::npos);
  const auto no_ext = resolve_output_format("dir.v2/name", "", "auto");
  ASSERT_FALSE(no_ext.ok());
  const auto jpg16 = resolve_output_format("x.jpg", "", "16");
  ASSERT_FALSE(jpg16.ok());
  EXPECT_EQ(jpg16.error().subject, "--bit-depth");
  const auto stdout_no_format = resolve_output_format("-", "", "auto");
  ASSERT_FALSE(stdout_no_format.ok());
  EXPECT_EQ(stdout_no_format.error().subject, "--format");
}

} // namespace
} // namespace vitrail
