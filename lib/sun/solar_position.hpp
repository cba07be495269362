// The sun's position in the sky by NOAA's solar equations (after Meeus, "Astronomical
// Algorithms"), good to about 0.01 degree between 1800 and 2100.
#pragma once

#include "core/result.hpp"

#include <string>

namespace vitrail {

// A civil date and time at a UTC offset.
struct LocalTime {
  int year = 2000, month = 1, day = 1;
  int hour = 12, minute = 0;
  double second = 0;
  int utc_offset_minutes = 0; // east of Greenwich positive: UTC-7 is -420
};

struct SunPosition {
  double azimuth_deg = 0;             // from north, clockwise, [0, 360)
  double zenith_deg = 0;              // geometric (no atmospheric refraction)
  double elevation_deg = 0;           // geometric, 90 - zenith
  double apparent_elevation_deg = 0;  // with atmospheric refraction (NOAA's formula)
  double declination_deg = 0;
  double equation_of_time_min = 0;
  double hour_angle_deg = 0;
};

// Latitude in degrees north, longitude in degrees east.
SunPosition solar_position(const LocalTime& t, double latitude_deg, double longitude_deg);

// Atmospheric refraction (degrees) to add to a geometric elevation (NOAA's approximation).
double refraction_deg(double elevation_deg);

// Julian day of a time (UT), for tests.
double julian_day(const LocalTime& t);

// Parsing of the command line's forms; errors name `option`.
// 2003-10-17T12:30:30-07:00.  With `has_offset`, the offset may be left out (the caller then
// takes it from --tz or --utc-offset) and *has_offset says whether it was there.
Result<LocalTime> parse_iso_time(const std::string& text, const std::string& option, bool* has_offset = nullptr);
Result<int> parse_utc_offset(const std::string& text, const std::string& option);      // -07:00, +5:30, Z
Result<LocalTime> parse_date(const std::string& text, const std::string& option);      // 2003-10-17
Result<int> parse_clock_minutes(const std::string& text, const std::string& option);   // 06:30 -> 390
Result<double> parse_duration_minutes(const std::string& text, const std::string& option); // 10m 1h 90s (a unit is required)

// Adds minutes to a local time, with calendar carry (the offset stays).
LocalTime add_minutes(const LocalTime& t, double minutes);
std::string format_local_time(const LocalTime& t); // 2003-10-17T12:30:30-07:00

} // namespace vitrail
