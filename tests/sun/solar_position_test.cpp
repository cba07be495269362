// The solar position against the NREL SPA check case (docs/geometry.md) and physical
// checks that any correct implementation passes.
#include "sun/solar_position.hpp"
#include "sun/sun_light.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vitrail {
namespace {

LocalTime at(int y, int mo, int d, int h, int mi, double s, int offset_min) {
  LocalTime t;
  t.year = y, t.month = mo, t.day = d, t.hour = h, t.minute = mi, t.second = s;
  t.utc_offset_minutes = offset_min;
  return t;
}

TEST(SolarPosition, NrelSpaCheckCase) {
  const auto s = solar_position(at(2003, 10, 17, 12, 30, 30, -7 * 60), 39.742476, -105.1786);
  EXPECT_NEAR(s.zenith_deg, 50.1280, 0.03);
  EXPECT_NEAR(s.azimuth_deg, 194.3402, 0.03);
  EXPECT_NEAR(90.0 - s.apparent_elevation_deg, 50.1116, 0.03) << "zenith with refraction";
  EXPECT_NEAR(s.elevation_deg, 90.0 - s.zenith_deg, 1e-12);
}

TEST(SolarPosition, JulianDayOfJ2000) {
  EXPECT_DOUBLE_EQ(julian_day(at(2000, 1, 1, 12, 0, 0, 0)), 2451545.0);
  EXPECT_DOUBLE_EQ(julian_day(at(2000, 1, 1, 13, 0, 0, 60)), 2451545.0) << "offset applied";
}

// Elevation sampled every minute over a local day.
template <class F> void over_day(int y, int mo, int d, int offset, double lat, double lon, F f) {
  for (int m = 0; m < 1440; ++m) {
    const LocalTime t = add_minutes(at(y, mo, d, 0, 0, 0, offset), m);
    f(m, solar_position(t, lat, lon));
  }
}

TEST(SolarPosition, SolarNoonIsDueSouthInNorthernMidLatitudes) {
  for (double lat : {35.0, 48.85, 60.0}) {
    double best = -90, az_at_best = 0;
    over_day(2024, 8, 10, 120, lat, 2.35, [&](int, const SunPosition& s) {
      if (s.elevation_deg > best) best = s.elevation_deg, az_at_best = s.azimuth_deg;
    });
    EXPECT_NEAR(az_at_best, 180.0, 1.0) << "latitude " << lat;
  }
}

TEST(SolarPosition, SouthernHemisphereNoonSunIsInTheNorth) {
  double best = -90, az_at_best = 0;
  over_day(2024, 8, 10, 120, -33.92, 18.42, [&](int, const SunPosition& s) {
    if (s.elevation_deg > best) best = s.elevation_deg, az_at_best = s.azimuth_deg;
  });
  EXPECT_LT(std::min(az_at_best, 360.0 - az_at_best), 1.0) << az_at_best;
}

TEST(SolarPosition, DayLengthNearTwelveHoursAtAnEquinox) {
  for (double lat : {-45.0, 0.0, 30.0, 52.0}) {
    int up = 0;
    over_day(2024, 3, 20, 0, lat, 0.0, [&](int, const SunPosition& s) { up += s.elevation_deg > 0; });
    EXPECT_NEAR(up, 12 * 60, 12) << "latitude " << lat;
  }
}

TEST(SolarPosition, PolarNightAndMidnightSun) {
  int up_winter = 0, up_summer = 0;
  over_day(2024, 12, 21, 60, 78.22, 15.65, [&](int, const SunPosition& s) { up_winter += s.apparent_elevation_deg > 0; });
  over_day(2024, 6, 21, 120, 78.22, 15.65, [&](int, const SunPosition& s) { up_summer += s.elevation_deg > 0; });
  EXPECT_EQ(up_winter, 0) << "polar night at Longyearbyen";
  EXPECT_EQ(up_summer, 1440) << "midnight sun at Longyearbyen";
}

TEST(SolarPosition, AcrossTheDateLine) {
  // The same instant a few km either side of the 180th meridian, on different local dates.
  const auto east = solar_position(at(2024, 5, 1, 23, 30, 0, 12 * 60), -16.5, 179.95);
  const auto west = solar_position(at(2024, 4, 30, 23, 30, 0, -12 * 60), -16.5, -179.95);
  EXPECT_NEAR(east.elevation_deg, west.elevation_deg, 0.2);
  EXPECT_NEAR(east.azimuth_deg, west.azimuth_deg, 0.5);
}

TEST(SolarPosition, RefractionLiftsTheSunNearTheHorizon) {
  EXPECT_NEAR(refraction_deg(0.0), 0.48, 0.02); // about half a degree at the horizon
  EXPECT_LT(refraction_deg(45.0), 0.02);
  EXPECT_EQ(refraction_deg(89.0), 0.0);
}

TEST(TimeParsing, FormsAndErrors) {
  auto t = parse_iso_time("2003-10-17T12:30:30-07:00", "--time");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->utc_offset_minutes, -420);
  EXPECT_EQ(t->second, 30);
  EXPECT_TRUE(parse_iso_time("2003-10-17T12:30Z", "--time").ok());
  for (const char* bad : {"2003-10-17", "2003-13-01T00:00Z", "2003-02-30T00:00Z", "2003-10-17T25:00Z",
                          "2003-10-17T12:30", "yesterday"}) {
    auto r = parse_iso_time(bad, "--time");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().subject, "--time");
  }
  EXPECT_EQ(*parse_utc_offset("+05:30", "--utc-offset"), 330);
  EXPECT_EQ(*parse_utc_offset("-7", "--utc-offset"), -420);
  EXPECT_FALSE(parse_utc_offset("05:30", "--utc-offset").ok());
  EXPECT_EQ(*parse_clock_minutes("06:00", "--from"), 360);
  EXPECT_FALSE(parse_clock_minutes("6", "--from").ok());
  EXPECT_DOUBLE_EQ(*parse_duration_minutes("10m", "--every"), 10);
  EXPECT_DOUBLE_EQ(*parse_duration_minutes("1h", "--every"), 60);
  EXPECT_DOUBLE_EQ(*parse_duration_minutes("90s", "--every"), 1.5);
  EXPECT_FALSE(parse_duration_minutes("0m", "--every").ok());
  EXPECT_FALSE(parse_duration_minutes("-5m", "--every").ok());
  EXPECT_FALSE(parse_duration_minutes("often", "--every").ok());
  EXPECT_FALSE(parse_duration_minutes("10", "--every").ok()) << "a unit is required (issue 13)";
}

TEST(TimeParsing, AddMinutesCarriesAcrossDaysMonthsAndYears) {
  const LocalTime t = add_minutes(at(2023, 12, 31, 23, 50, 0, 60), 20);
  EXPECT_EQ(format_local_time(t), "2024-01-01T00:10:00+01:00");
  const LocalTime leap = add_minutes(at(2024, 2, 28, 12, 0, 0, 0), 24 * 60);
  EXPECT_EQ(leap.day, 29);
  LocalTime step = at(2024, 6, 1, 6, 0, 0, 0);
  for (int k = 0; k < 90; ++k) step = add_minutes(step, 10);
  EXPECT_EQ(format_local_time(step), "2024-06-01T21:00:00+00:00") << "no drift over many steps";
}

TEST(WindowFrame, SunDueSouthThroughASouthWindow) {
  const Vec3 s = sun_vector_enu(180.0, 30.0);
  const Vec3 L = window_light_dir(s, 180.0);
  EXPECT_NEAR(L.x, 0.0, 1e-12);
  EXPECT_NEAR(L.y, 0.5, 1e-12);
  EXPECT_NEAR(L.z, -std::sqrt(3.0) / 2, 1e-12) << "lit from outside: z < 0";
}

TEST(WindowFrame, MorningSunIsOnTheLeftOfASouthWindowSeenFromTheRoom) {
  const Vec3 L = window_light_dir(sun_vector_enu(120.0, 20.0), 180.0);
  EXPECT_LT(L.x, 0.0);
  EXPECT_LT(L.z, 0.0);
}

TEST(WindowFrame, SunBehindTheWindowLightsItFromTheRoomSide) {
  const Vec3 L = window_light_dir(sun_vector_enu(0.0, 30.0), 180.0); // sun in the north
  EXPECT_GT(L.z, 0.0);
  const Vec3 e = window_light_dir(sun_vector_enu(90.0, 10.0), 90.0); // east window, morning
  EXPECT_LT(e.z, 0.0);
  EXPECT_NEAR(std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z), 1.0, 1e-12);
}

} // namespace
} // namespace vitrail
