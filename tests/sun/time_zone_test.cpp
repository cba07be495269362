// --tz: zones from the system's tz database, daylight saving included, and the wall-clock
// times that do not exist or exist twice on the days the clocks change (docs/geometry.md).
#include "sun/time_zone.hpp"

#include <gtest/gtest.h>

namespace vitrail {
namespace {

LocalTime wall(int y, int mo, int d, int h, int mi) {
  LocalTime t;
  t.year = y, t.month = mo, t.day = d, t.hour = h, t.minute = mi, t.second = 0;
  return t;
}

TimeZone zone(const std::string& name) {
  auto z = find_time_zone(name);
  EXPECT_TRUE(z.ok()) << (z.ok() ? "" : z.error().what());
  return z.ok() ? *z : TimeZone{};
}

TEST(TimeZone, NamedZonesFollowTheirDaylightSaving) {
  const TimeZone paris = zone("Europe/Paris"), tokyo = zone("Asia/Tokyo"), ny = zone("America/New_York");
  EXPECT_EQ(local_from_wall_clock(paris, wall(2024, 6, 21, 12, 0)).utc_offset_minutes, 120);
  EXPECT_EQ(local_from_wall_clock(paris, wall(2024, 1, 15, 12, 0)).utc_offset_minutes, 60);
  EXPECT_EQ(local_from_wall_clock(tokyo, wall(2024, 6, 21, 6, 0)).utc_offset_minutes, 9 * 60);
  EXPECT_EQ(local_from_wall_clock(ny, wall(2024, 7, 4, 12, 0)).utc_offset_minutes, -4 * 60);
  EXPECT_EQ(local_from_wall_clock(ny, wall(2024, 12, 25, 12, 0)).utc_offset_minutes, -5 * 60);
  EXPECT_EQ(format_local_time(local_from_wall_clock(paris, wall(2024, 6, 21, 12, 0))), "2024-06-21T12:00:00+02:00");
}

TEST(TimeZone, SkippedAndRepeatedTimes) {
  const TimeZone paris = zone("Europe/Paris");
  // 2024-03-31: 02:00 CET becomes 03:00 CEST; 02:30 does not exist and is read before the change.
  EXPECT_EQ(format_local_time(local_from_wall_clock(paris, wall(2024, 3, 31, 2, 30))), "2024-03-31T03:30:00+02:00");
  EXPECT_EQ(format_local_time(local_from_wall_clock(paris, wall(2024, 3, 31, 1, 59))), "2024-03-31T01:59:00+01:00");
  // 2024-10-27: 03:00 CEST becomes 02:00 CET; 02:30 happens twice, the earlier is taken.
  EXPECT_EQ(format_local_time(local_from_wall_clock(paris, wall(2024, 10, 27, 2, 30))), "2024-10-27T02:30:00+02:00");
  EXPECT_EQ(format_local_time(local_from_wall_clock(paris, wall(2024, 10, 27, 3, 30))), "2024-10-27T03:30:00+01:00");
}

TEST(TimeZone, InstantsAndLocalTimesRoundTrip) {
  const TimeZone paris = zone("Europe/Paris");
  // An hour across the spring change is 01:30+01:00 to 03:30+02:00.
  const long long t0 = utc_ms(local_from_wall_clock(paris, wall(2024, 3, 31, 1, 30)));
  EXPECT_EQ(format_local_time(local_at(paris, t0 + 3600000LL)), "2024-03-31T03:30:00+02:00");
  TimeZone fixed;
  fixed.fixed_offset_minutes = -420;
  EXPECT_EQ(format_local_time(local_at(fixed, utc_ms(wall(2003, 10, 17, 19, 30)))), "2003-10-17T12:30:00-07:00");
  EXPECT_EQ(fixed.label(), "UTC-07:00");
  EXPECT_EQ(paris.label(), "Europe/Paris");
}

TEST(TimeZone, BadNamesAreUsageErrorsNamingTz) {
  auto wrong_case = find_time_zone("europe/paris");
  ASSERT_FALSE(wrong_case.ok());
  EXPECT_EQ(wrong_case.error().subject, "--tz");
  EXPECT_NE(wrong_case.error().message.find("did you mean Europe/Paris?"), std::string::npos)
      << wrong_case.error().message;
  for (const char* bad : {"Mars/Olympus_Mons", "../../etc/passwd", "/etc/localtime", "", "Europe/Paris "}) {
    auto z = find_time_zone(bad);
    ASSERT_FALSE(z.ok()) << bad;
    EXPECT_EQ(z.error().kind, ErrorKind::usage) << bad;
    EXPECT_EQ(z.error().subject, "--tz") << bad;
  }
}

TEST(TimeZone, OneOfTzAndUtcOffsetIsRequired) {
  auto none = time_zone_from_options("", "", "the local times need a time zone");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().subject, "--tz or --utc-offset");
  auto both = time_zone_from_options("Europe/Paris", "+01:00", "");
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().what().find("--utc-offset"), std::string::npos);
  auto offset = time_zone_from_options("", "+05:30", "");
  ASSERT_TRUE(offset.ok());
  EXPECT_EQ(offset->fixed_offset_minutes, 330);
}

} // namespace
} // namespace vitrail
