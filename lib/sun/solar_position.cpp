#include "sun/solar_position.hpp"

#include "core/angles.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace vitrail {
namespace {

double deg(double r) { return r * 180.0 / pi; }
double wrap360(double d) {
  d = std::fmod(d, 360.0);
  return d < 0 ? d + 360.0 : d;
}

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
int days_in_month(int y, int m) {
  static const int d[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : d[m - 1];
}

// Days since 1970-01-01 of a civil date (proleptic Gregorian), and back (Hinnant's algorithms).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}
void civil_from_days(long z, int& y, int& m, int& d) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2));
}

bool parse_int(const std::string& s, std::size_t pos, std::size_t len, int& out) {
  if (pos + len > s.size()) return false;
  out = 0;
  for (std::size_t k = pos; k < pos + len; ++k) {
    if (s[k] < '0' || s[k] > '9') return false;
    // More digits than an int holds: not a valid field (and no signed overflow).
    if (out > (std::numeric_limits<int>::max() - (s[k] - '0')) / 10) return false;
    out = out * 10 + (s[k] - '0');
  }
  return true;
}

} // namespace

double julian_day(const LocalTime& t) {
  // Days since the Unix epoch of the UT instant, then the epoch's Julian day.
  const double local_minutes = t.hour * 60.0 + t.minute + t.second / 60.0;
  const double days = static_cast<double>(days_from_civil(t.year, t.month, t.day)) +
                      (local_minutes - t.utc_offset_minutes) / 1440.0;
  return 2440587.5 + days;
}

double refraction_deg(double e) {
  double arcsec;
  if (e > 85.0) {
    arcsec = 0;
  } else if (e > 5.0) {
    const double te = std::tan(radians(e));
    arcsec = 58.1 / te - 0.07 / (te * te * te) + 0.000086 / std::pow(te, 5);
  } else if (e > -0.575) {
    arcsec = 1735.0 + e * (-518.2 + e * (103.4 + e * (-12.79 + e * 0.711)));
  } else {
    arcsec = -20.772 / std::tan(radians(e));
  }
  return arcsec / 3600.0;
}

SunPosition solar_position(const LocalTime& t, double lat, double lon) {
  const double jd = julian_day(t);
  const double T = (jd - 2451545.0) / 36525.0; // Julian centuries since J2000.0

  const double L0 = wrap360(280.46646 + T * (36000.76983 + T * 0.0003032)); // mean longitude
  const double M = 357.52911 + T * (35999.05029 - 0.0001537 * T);           // mean anomaly
  const double e = 0.016708634 - T * (0.000042037 + 0.0000001267 * T);      // eccentricity
  const double C = std::sin(radians(M)) * (1.914602 - T * (0.004817 + 0.000014 * T)) +
                   std::sin(radians(2 * M)) * (0.019993 - 0.000101 * T) + std::sin(radians(3 * M)) * 0.000289;
  const double true_long = L0 + C;
  const double omega = 125.04 - 1934.136 * T;
  const double app_long = true_long - 0.00569 - 0.00478 * std::sin(radians(omega));
  const double eps0 = 23.0 + (26.0 + (21.448 - T * (46.815 + T * (0.00059 - T * 0.001813))) / 60.0) / 60.0;
  const double eps = eps0 + 0.00256 * std::cos(radians(omega));
  const double decl = deg(std::asin(std::sin(radians(eps)) * std::sin(radians(app_long))));

  const double y = std::pow(std::tan(radians(eps / 2)), 2);
  const double eot = 4.0 * deg(y * std::sin(2 * radians(L0)) - 2 * e * std::sin(radians(M)) +
                               4 * e * y * std::sin(radians(M)) * std::cos(2 * radians(L0)) -
                               0.5 * y * y * std::sin(4 * radians(L0)) - 1.25 * e * e * std::sin(2 * radians(M)));

  const double local_minutes = t.hour * 60.0 + t.minute + t.second / 60.0;
  double tst = std::fmod(local_minutes + eot + 4.0 * lon - t.utc_offset_minutes, 1440.0);
  if (tst < 0) tst += 1440.0;
  const double ha = tst / 4.0 < 0 ? tst / 4.0 + 180.0 : tst / 4.0 - 180.0;

  const double cos_zen = std::sin(radians(lat)) * std::sin(radians(decl)) +
                         std::cos(radians(lat)) * std::cos(radians(decl)) * std::cos(radians(ha));
  const double zen = deg(std::acos(std::fmax(-1.0, std::fmin(1.0, cos_zen))));

  // Azimuth from the zenith angle and the declination; at the poles and at the zenith the
  // formula is 0/0, where the hour angle alone decides.
  double az;
  const double denom = std::cos(radians(lat)) * std::sin(radians(zen));
  if (std::fabs(denom) < 1e-12) {
    az = wrap360(ha + 180.0);
  } else {
    const double c = (std::sin(radians(lat)) * std::cos(radians(zen)) - std::sin(radians(decl))) / denom;
    const double a = deg(std::acos(std::fmax(-1.0, std::fmin(1.0, c))));
    az = ha > 0 ? wrap360(a + 180.0) : wrap360(540.0 - a);
  }

  SunPosition s;
  s.azimuth_deg = az;
  s.zenith_deg = zen;
  s.elevation_deg = 90.0 - zen;
  s.apparent_elevation_deg = s.elevation_deg + refraction_deg(s.elevation_deg);
  s.declination_deg = decl;
  s.equation_of_time_min = eot;
  s.hour_angle_deg = ha;
  return s;
}

Result<int> parse_utc_offset(const std::string& s, const std::string& option) {
  if (s == "Z" || s == "z") return 0;
  auto bad = [&] {
    return Error::usage(option, "expects a UTC offset like +01:00, -07:00 or Z (got '" + s + "')");
  };
  if (s.size() < 2 || (s[0] != '+' && s[0] != '-')) return bad();
  const int sign = s[0] == '-' ? -1 : 1;
  int h = 0, m = 0;
  const std::size_t colon = s.find(':');
  if (colon == std::string::npos) {
    if (!parse_int(s, 1, s.size() - 1, h) || s.size() > 3) return bad();
  } else {
    if (!parse_int(s, 1, colon - 1, h) || colon - 1 > 2 || !parse_int(s, colon + 1, 2, m) ||
        s.size() != colon + 3)
      return bad();
  }
  if (h > 14 || m > 59) return bad();
  return sign * (h * 60 + m);
}

Result<LocalTime> parse_date(const std::string& s, const std::string& option) {
  LocalTime t;
  if (s.size() != 10 || s[4] != '-' || s[7] != '-' || !parse_int(s, 0, 4, t.year) ||
      !parse_int(s, 5, 2, t.month) || !parse_int(s, 8, 2, t.day))
    return Error::usage(option, "expects a date YYYY-MM-DD (got '" + s + "')");
  // The form is right: say what is wrong with the date itself.
  static const char* const months[] = {"January", "February", "March",     "April",   "May",      "June",
                                       "July",    "August",   "September", "October", "November", "December"};
  if (t.month < 1 || t.month > 12)
    return Error::usage(option, "has no month " + std::to_string(t.month) + ", months are 01 to 12 (got '" + s + "')");
  if (t.day < 1 || t.day > days_in_month(t.year, t.month))
    return Error::usage(option, "is not a day of the calendar: " + std::string(months[t.month - 1]) + " " +
                                    std::to_string(t.year) + " has " + std::to_string(days_in_month(t.year, t.month)) +
                                    " days (got '" + s + "')");
  t.hour = t.minute = 0;
  return t;
}

Result<int> parse_clock_minutes(const std::string& s, const std::string& option) {
  int h = 0, m = 0;
  const std::size_t colon = s.find(':');
  if (colon == std::string::npos || colon == 0 || colon > 2 || !parse_int(s, 0, colon, h) ||
      s.size() != colon + 3 || !parse_int(s, colon + 1, 2, m) || h > 24 || m > 59 || (h == 24 && m > 0))
    return Error::usage(option, "expects a local time HH:MM (got '" + s + "')");
  return h * 60 + m;
}

Result<double> parse_duration_minutes(const std::string& s, const std::string& option) {
  auto bad = [&] {
    return Error::usage(option, "expects a duration like 10m, 1h, 90s or 2.5m (got '" + s + "')");
  };
  if (s.empty()) return bad();
  // A unit is required: "10" was once taken as minutes without a word, and a user who meant
  // seconds got a day of 91 frames instead of 5,401.
  const char unit = s.back();
  if (unit != 's' && unit != 'm' && unit != 'h') {
    char* end = nullptr;
    (void)std::strtod(s.c_str(), &end);
    if (end == s.c_str() + s.size())
      return Error::usage(option, "needs a unit: s, m or h, as in 10m, 1h or 90s (got '" + s + "')");
    return bad();
  }
  const double scale = unit == 's' ? 1.0 / 60.0 : (unit == 'h' ? 60.0 : 1.0);
  const std::string num = s.substr(0, s.size() - 1);
  if (num.empty()) return bad();
  char* end = nullptr;
  const double v = std::strtod(num.c_str(), &end);
  if (end != num.c_str() + num.size() || !std::isfinite(v)) return bad();
  if (!(v > 0)) return Error::usage(option, "must be a positive duration (got '" + s + "')");
  return v * scale;
}

Result<LocalTime> parse_iso_time(const std::string& s, const std::string& option, bool* has_offset) {
  auto bad = [&] {
    return Error::usage(option, "expects a time YYYY-MM-DDTHH:MM[:SS]±HH:MM (got '" + s + "')");
  };
  if (s.size() < 16 || (s[10] != 'T' && s[10] != ' ')) return bad();
  auto date = parse_date(s.substr(0, 10), option);
  if (!date) return bad();
  LocalTime t = *date;
  if (!parse_int(s, 11, 2, t.hour) || s[13] != ':' || !parse_int(s, 14, 2, t.minute)) return bad();
  std::size_t pos = 16;
  if (pos < s.size() && s[pos] == ':') {
    int sec = 0;
    if (!parse_int(s, pos + 1, 2, sec)) return bad();
    t.second = sec;
    pos += 3;
  }
  if (t.hour > 23 || t.minute > 59 || t.second > 60) return bad();
  if (has_offset) *has_offset = pos < s.size();
  if (pos >= s.size()) {
    if (has_offset) return t;
    return Error::usage(option, "needs a UTC offset, e.g. " + s + "+00:00 (got '" + s + "')");
  }
  auto off = parse_utc_offset(s.substr(pos), option);
  if (!off) return bad();
  t.utc_offset_minutes = *off;
  return t;
}

LocalTime add_minutes(const LocalTime& t, double minutes) {
  // In whole milliseconds, so that steps like 10m stay exact over a day of frames.
  constexpr long long day_ms = 86400000LL;
  const long long ms = std::llround((t.hour * 60.0 + t.minute) * 60000.0 + t.second * 1000.0 + minutes * 60000.0);
  long long shift = ms / day_ms;
  long long rem = ms % day_ms;
  if (rem < 0) {
    rem += day_ms;
    --shift;
  }
  LocalTime out = t;
  civil_from_days(days_from_civil(t.year, t.month, t.day) + static_cast<long>(shift), out.year, out.month, out.day);
  out.hour = static_cast<int>(rem / 3600000LL);
  out.minute = static_cast<int>((rem / 60000LL) % 60);
  out.second = static_cast<double>(rem % 60000LL) / 1000.0;
  return out;
}

std::string format_local_time(const LocalTime& t) {
  char buf[64];
  const int off = t.utc_offset_minutes;
  const char sign = off < 0 ? '-' : '+';
  const int a = std::abs(off);
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d%c%02d:%02d", t.year, t.month, t.day, t.hour,
                t.minute, static_cast<int>(std::lround(t.second)) % 61, sign, a / 60, a % 60);
  return buf;
}

} // namespace vitrail
