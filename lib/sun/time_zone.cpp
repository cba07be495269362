#include "sun/time_zone.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <vector>

namespace vitrail {
namespace {

std::string zoneinfo_folder() {
  const char* dir = std::getenv("TZDIR");
  return dir && *dir ? dir : "/usr/share/zoneinfo";
}

bool is_tzif(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char magic[4] = {};
  return f.read(magic, 4) && std::string(magic, 4) == "TZif";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// glibc's zone rules are process-wide state (TZ, tzset): every use goes through this lock,
// with TZ set for the call and put back after.  The calls are made while planning a day,
// before any frame is rendered.
std::mutex tz_mutex;

struct ScopedTz {
  std::string old;
  bool had = false;
  explicit ScopedTz(const std::string& file) {
    if (const char* o = std::getenv("TZ")) old = o, had = true;
    ::setenv("TZ", (":" + file).c_str(), 1);
    ::tzset();
  }
  ~ScopedTz() {
    if (had) ::setenv("TZ", old.c_str(), 1);
    else ::unsetenv("TZ");
    ::tzset();
  }
};

long long floor_div(long long a, long long b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

// The civil fields of an instant plus an offset (proleptic Gregorian, as solar_position).
LocalTime civil_at(long long utc_milliseconds, int offset_minutes) {
  const long long local_ms = utc_milliseconds + static_cast<long long>(offset_minutes) * 60000LL;
  const long long day = floor_div(local_ms, 86400000LL);
  const long long rem = local_ms - day * 86400000LL;
  std::tm tm{};
  const std::time_t t = static_cast<std::time_t>(day * 86400LL);
  ::gmtime_r(&t, &tm);
  LocalTime out;
  out.year = tm.tm_year + 1900;
  out.month = tm.tm_mon + 1;
  out.day = tm.tm_mday;
  out.hour = static_cast<int>(rem / 3600000LL);
  out.minute = static_cast<int>((rem / 60000LL) % 60);
  out.second = static_cast<double>(rem % 60000LL) / 1000.0;
  out.utc_offset_minutes = offset_minutes;
  return out;
}

// The zone's offset at an instant (whole seconds), under tz_mutex.
int offset_at_locked(long long utc_seconds) {
  const std::time_t t = static_cast<std::time_t>(utc_seconds);
  std::tm tm{};
  ::localtime_r(&t, &tm);
  return static_cast<int>(tm.tm_gmtoff / 60);
}

std::string format_offset(int minutes) {
  char buf[16];
  const int a = std::abs(minutes);
  std::snprintf(buf, sizeof buf, "%c%02d:%02d", minutes < 0 ? '-' : '+', a / 60, a % 60);
  return buf;
}

} // namespace

std::string TimeZone::label() const { return named() ? name : "UTC" + format_offset(fixed_offset_minutes); }

Result<TimeZone> find_time_zone(const std::string& name) {
  const std::string folder = zoneinfo_folder();
  auto unknown = [&](const std::string& why) { return Error::usage("--tz", why); };
  const bool plain = !name.empty() && name[0] != '/' && name.find("..") == std::string::npos &&
                     std::all_of(name.begin(), name.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '/' || c == '_' || c == '-' || c == '+';
                     });
  if (!plain)
    return unknown("'" + name + "' is not a time zone name (names look like Europe/Paris, Asia/Tokyo or UTC)");
  const std::string file = folder + "/" + name;
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec) && is_tzif(file)) return TimeZone{name, file, 0};
  if (!std::filesystem::is_directory(folder, ec))
    return unknown("the tz database is not installed ('" + folder + "' is missing: install tzdata), so '" + name +
                   "' cannot be looked up (or give --utc-offset)");
  // The right name in another case ("europe/paris"), found by walking the database once.
  const std::string want = lower(name);
  for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string rel = std::filesystem::relative(it->path(), folder, ec).string();
    if (lower(rel) == want && is_tzif(it->path().string()))
      return unknown("unknown time zone '" + name + "' (did you mean " + rel + "?)");
  }
  return unknown("unknown time zone '" + name + "' (not in " + folder +
                 "; names look like Europe/Paris, America/New_York, Asia/Tokyo or UTC)");
}

Result<TimeZone> time_zone_from_options(const std::string& tz, const std::string& utc_offset,
                                        const std::string& needed_for) {
  if (!tz.empty() && !utc_offset.empty())
    return Error::usage("--tz", "cannot be given with --utc-offset: one names the zone, the other a fixed offset "
                                "(give one)");
  if (!tz.empty()) return find_time_zone(tz);
  if (!utc_offset.empty()) {
    auto off = parse_utc_offset(utc_offset, "--utc-offset");
    if (!off) return off.error();
    TimeZone z;
    z.fixed_offset_minutes = *off;
    return z;
  }
  return Error::usage("--tz or --utc-offset", "is required: " + needed_for +
                                                 " (e.g. --tz Europe/Paris, daylight saving "
                                                 "included, or --utc-offset +01:00); vitrail does not guess");
}

long long utc_ms(const LocalTime& t) {
  std::tm tm{};
  tm.tm_year = t.year - 1900;
  tm.tm_mon = t.month - 1;
  tm.tm_mday = t.day;
  const long long days = static_cast<long long>(::timegm(&tm)) / 86400LL; // midnight UTC of the date
  return days * 86400000LL +
         std::llround((t.hour * 60.0 + t.minute) * 60000.0 + t.second * 1000.0) -
         static_cast<long long>(t.utc_offset_minutes) * 60000LL;
}

LocalTime local_at(const TimeZone& zone, long long utc_milliseconds) {
  if (!zone.named()) return civil_at(utc_milliseconds, zone.fixed_offset_minutes);
  int offset = 0;
  {
    std::lock_guard<std::mutex> lock(tz_mutex);
    const ScopedTz scoped(zone.file);
    offset = offset_at_locked(floor_div(utc_milliseconds, 1000));
  }
  return civil_at(utc_milliseconds, offset);
}

LocalTime local_from_wall_clock(const TimeZone& zone, const LocalTime& wall) {
  LocalTime w = wall;
  if (!zone.named()) {
    w.utc_offset_minutes = zone.fixed_offset_minutes;
    return w;
  }
  // Offsets in force a day either side bracket every change: the wall time read at each,
  // kept where the zone agrees (one: an ordinary time; two: the repeated hour, earlier first;
  // none: a skipped time, read at the offset before the change).
  w.utc_offset_minutes = 0;
  const long long as_utc = utc_ms(w);
  int before = 0, after = 0;
  std::vector<long long> fits;
  {
    std::lock_guard<std::mutex> lock(tz_mutex);
    const ScopedTz scoped(zone.file);
    before = offset_at_locked(floor_div(as_utc, 1000) - 86400);
    after = offset_at_locked(floor_div(as_utc, 1000) + 86400);
    for (int off : {std::max(before, after), std::min(before, after)}) {
      const long long instant = as_utc - static_cast<long long>(off) * 60000LL;
      if (offset_at_locked(floor_div(instant, 1000)) == off) fits.push_back(instant);
    }
  }
  if (!fits.empty()) return local_at(zone, *std::min_element(fits.begin(), fits.end()));
  return local_at(zone, as_utc - static_cast<long long>(before) * 60000LL);
}

} // namespace vitrail
