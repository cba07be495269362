// The sun's colour and strength through the atmosphere (docs/reference-values.md).
#include "sun/sun_light.hpp"

#include <gtest/gtest.h>

namespace vitrail {
namespace {

TEST(SunLight, ColourTemperatureFallsTowardsTheHorizon) {
  EXPECT_NEAR(sun_light(90.0).cct_kelvin, 5400, 300);
  EXPECT_NEAR(sun_light(10.0).cct_kelvin, 3500, 350);
  EXPECT_NEAR(sun_light(5.0).cct_kelvin, 2600, 350);
}

TEST(SunLight, ZenithSunIsWhiteAndLowSunRedAndWeak) {
  const SunLight z = sun_light(90.0);
  EXPECT_NEAR(z.color.x, 1.0, 1e-9);
  EXPECT_NEAR(z.color.y, 1.0, 1e-9);
  EXPECT_NEAR(z.color.z, 1.0, 1e-9);
  EXPECT_NEAR(z.relative_luminance, 1.0, 1e-9);
  double prev_lum = 2, prev_ratio = 0;
  for (double e = 90; e > 0.5; e -= 2.5) {
    const SunLight s = sun_light(e);
    EXPECT_LE(s.relative_luminance, prev_lum + 1e-12) << e;
    const double ratio = s.color.x / std::max(1e-12, s.color.z);
    EXPECT_GE(ratio, prev_ratio - 1e-12) << "reddens as it sinks, " << e;
    EXPECT_LE(s.color.x, 1.0 + 1e-9) << "the atmosphere only takes light away";
    prev_lum = s.relative_luminance;
    prev_ratio = ratio;
  }
  EXPECT_GT(sun_light(30.0).relative_luminance, 0.6);
  EXPECT_LT(sun_light(2.0).relative_luminance, 0.25);
}

TEST(SunLight, NoDirectSunBelowTheHorizon) {
  for (double e : {0.0, -0.5, -10.0}) {
    const SunLight s = sun_light(e);
    EXPECT_EQ(s.color.x + s.color.y + s.color.z, 0.0) << e;
    EXPECT_EQ(s.relative_luminance, 0.0);
  }
}

TEST(SunLight, DaylightFractionRisesThroughTwilight) {
  EXPECT_EQ(daylight_fraction(-10.0), 0.0);
  EXPECT_EQ(daylight_fraction(-6.0), 0.0);
  EXPECT_EQ(daylight_fraction(20.0), 1.0);
  EXPECT_EQ(daylight_fraction(60.0), 1.0);
  double prev = 0;
  for (double e = -6; e <= 20; e += 0.5) {
    EXPECT_GE(daylight_fraction(e), prev);
    prev = daylight_fraction(e);
  }
  EXPECT_NEAR(daylight_fraction(7.0), 0.5, 1e-12);
}

} // namespace
} // namespace vitrail
