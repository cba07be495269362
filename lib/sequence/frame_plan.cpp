#include "sequence/frame_plan.hpp"

#include "sun/time_zone.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace vitrail {
namespace {

// Finds the one integer conversion: returns its [start, end) in the pattern, and its width
// and zero flag.
struct Conversion {
  std::size_t start = 0, end = 0;
  int width = 0;
  bool zero = false;
};

Result<Conversion> find_conversion(const std::string& p) {
  Conversion c;
  int found = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    if (i + 1 < p.size() && p[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    bool zero = false;
    if (j < p.size() && p[j] == '0') zero = true, ++j;
    int width = 0;
    while (j < p.size() && p[j] >= '0' && p[j] <= '9') width = width * 10 + (p[j++] - '0');
    if (j >= p.size() || p[j] != 'd' || width > 12)
      return Error::usage("-o", "'" + p + "' has a '%' that is not %d, %04d or %% (frame numbers are integers)");
    c = {i, j + 1, width, zero};
    ++found;
    i = j;
  }
  if (found != 1)
    return Error::usage("-o", "'" + p + "' needs exactly one frame number conversion such as %04d (found " +
                                  std::to_string(found) + ")");
  return c;
}

std::string unescape_percent(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out.push_back(s[i]);
    if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%') ++i;
  }
  return out;
}

} // namespace

Status check_frame_template(const std::string& pattern) {
  auto c = find_conversion(pattern);
  if (!c) return c.error();
  return {};
}

std::string expand_frame_template(const std::string& pattern, int index) {
  const auto c = find_conversion(pattern);
  if (!c) return pattern;
  std::string num = std::to_string(index);
  if (static_cast<int>(num.size()) < c->width) num.insert(0, c->width - num.size(), c->zero ? '0' : ' ');
  return unescape_percent(pattern.substr(0, c->start)) + num + unescape_percent(pattern.substr(c->end));
}

Result<Shard> parse_shard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  const auto slash = text.find('/');
  if (slash == std::string::npos) return Error::usage("--shard", "expects K/N (got '" + text + "')");
  s.k = std::atoi(text.substr(0, slash).c_str());
  s.n = std::atoi(text.substr(slash + 1).c_str());
  if (s.n < 1 || s.k < 0 || s.k >= s.n) return Error::usage("--shard", "needs 0 <= K < N (got '" + text + "')");
  return s;
}

Result<std::vector<PlannedFrame>> plan_frames(const Params& params, const std::string& out_pattern) {
  const SequenceParams& q = params.sequence;
  if (!q.lat) return Error::usage("--lat", "is required (latitude in degrees, north positive)");
  if (!q.lon) return Error::usage("--lon", "is required (longitude in degrees, east positive)");
  if (q.date.empty()) return Error::usage("--date", "is required (YYYY-MM-DD)");
  VT_TRY(check_frame_template(out_pattern));
  auto day = parse_date(q.date, "--date");
  if (!day) return day.error();
  auto zone = time_zone_from_options(q.tz, q.utc_offset, "the local times of --from and --to need a time zone");
  if (!zone) return zone.error();
  auto from = parse_clock_minutes(q.from, "--from");
  if (!from) return from.error();
  auto to = parse_clock_minutes(q.to, "--to");
  if (!to) return to.error();
  auto every = parse_duration_minutes(q.every, "--every");
  if (!every) return every.error();
  // A --to before --from is the next morning: a night, 20:00 to 06:00, runs across midnight
  // (issue 22, item 6).
  const double to_minutes = *to < *from ? *to + 24 * 60.0 : *to;
  // The frames are --every apart in real time, from the instant of --from to that of --to:
  // on the day the clocks change, 06:00 to 21:00 is 14 or 16 hours, and the sun does not
  // jump.
  LocalTime midnight = *day;
  midnight.hour = midnight.minute = 0;
  midnight.second = 0;
  const long long first_ms = utc_ms(local_from_wall_clock(*zone, add_minutes(midnight, *from)));
  const long long last_ms = utc_ms(local_from_wall_clock(*zone, add_minutes(midnight, to_minutes)));
  const long long step_ms = std::max(1LL, static_cast<long long>(std::llround(*every * 60000.0)));
  const double span = static_cast<double>(last_ms - first_ms) / 60000.0;
  const long count = static_cast<long>(std::floor(span / *every + 1e-9)) + 1;
  if (count > q.max_frames)
    return Error::usage("--every", q.every + " from " + q.from + " to " + q.to + " gives " + std::to_string(count) +
                                       " frames, more than --max-frames " + std::to_string(q.max_frames) +
                                       " (raise it if that many are meant)");

  const double facing = q.facing.value_or(180.0);
  const bool colour = q.sun_color != "off";
  std::vector<PlannedFrame> frames;
  frames.reserve(static_cast<std::size_t>(count));
  for (long k = 0; k < count; ++k) {
    PlannedFrame f;
    f.index = static_cast<int>(k);
    f.time = local_at(*zone, first_ms + k * step_ms);
    f.sun = solar_position(f.time, *q.lat, *q.lon);
    // The light comes from where the sun appears: its apparent (refracted) position.
    const Vec3 s = sun_vector_enu(f.sun.azimuth_deg, f.sun.apparent_elevation_deg);
    f.light_dir = window_light_dir(s, facing);
    const bool up = f.sun.apparent_elevation_deg > 0;
    f.lit = up && f.light_dir.z < 0;
    if (colour) {
      f.light = sun_light(f.sun.apparent_elevation_deg, q.turbidity);
    } else {
      f.light = SunLight{up ? Vec3{1, 1, 1} : Vec3{0, 0, 0}, up ? 1.0 : 0.0, 0.0, 0.0};
    }
    f.path = expand_frame_template(out_pattern, f.index);
    frames.push_back(f);
  }
  return frames;
}

Json planned_frame_json(const PlannedFrame& f) {
  Json j = Json::object();
  j.set("index", f.index);
  j.set("time", format_local_time(f.time));
  j.set("azimuth_deg", f.sun.azimuth_deg);
  j.set("elevation_deg", f.sun.elevation_deg);
  j.set("zenith_deg", f.sun.zenith_deg);
  j.set("apparent_elevation_deg", f.sun.apparent_elevation_deg);
  j.set("light_dir", Json::vec3(f.light_dir.x, f.light_dir.y, f.light_dir.z));
  j.set("lit", f.lit);
  j.set("sun_color", Json::vec3(f.light.color.x, f.light.color.y, f.light.color.z));
  if (f.light.cct_kelvin > 0) j.set("sun_cct_k", f.light.cct_kelvin);
  return j;
}

} // namespace vitrail
