#include "sun/sun_report.hpp"

#include "sun/solar_position.hpp"
#include "sun/sun_light.hpp"
#include "sun/time_zone.hpp"

namespace vitrail {

Result<Json> sun_report(const Params& params) {
  const SequenceParams& q = params.sequence;
  std::string tz_name;
  if (!q.lat) return Error::usage("--lat", "is required (latitude in degrees, north positive)");
  if (!q.lon) return Error::usage("--lon", "is required (longitude in degrees, east positive)");
  if (q.time.empty()) return Error::usage("--time", "is required (YYYY-MM-DDTHH:MM:SS+HH:MM)");
  bool has_offset = false;
  auto t = parse_iso_time(q.time, "--time", &has_offset);
  if (!t) return t.error();
  if (has_offset) {
    // A time written with its offset needs no zone; one given as well must agree with it.
    if (!q.tz.empty() || !q.utc_offset.empty()) {
      auto zone = time_zone_from_options(q.tz, q.utc_offset, "");
      if (!zone) return zone.error();
      const LocalTime there = local_at(*zone, utc_ms(*t));
      if (there.utc_offset_minutes != t->utc_offset_minutes)
        return Error::usage(zone->named() ? "--tz" : "--utc-offset",
                            "says " + format_local_time(there) + " for --time " + q.time +
                                ", another offset (drop one of them)");
    }
  } else {
    auto zone = time_zone_from_options(q.tz, q.utc_offset, "--time, written without its offset, needs a time zone");
    if (!zone) return zone.error();
    t = local_from_wall_clock(*zone, *t);
    if (zone->named()) tz_name = zone->name;
  }
  const SunPosition s = solar_position(*t, *q.lat, *q.lon);
  const SunLight light = sun_light(s.apparent_elevation_deg, q.turbidity);
  Json j = Json::object();
  j.set("time", format_local_time(*t));
  if (!tz_name.empty()) j.set("tz", tz_name);
  j.set("latitude_deg", *q.lat);
  j.set("longitude_deg", *q.lon);
  j.set("azimuth_deg", s.azimuth_deg);
  j.set("elevation_deg", s.elevation_deg);
  j.set("zenith_deg", s.zenith_deg);
  j.set("apparent_elevation_deg", s.apparent_elevation_deg);
  j.set("declination_deg", s.declination_deg);
  j.set("equation_of_time_min", s.equation_of_time_min);
  j.set("sun_relative_luminance", light.relative_luminance);
  if (light.cct_kelvin > 0) j.set("sun_cct_k", light.cct_kelvin);
  if (q.facing) {
    const Vec3 L = window_light_dir(sun_vector_enu(s.azimuth_deg, s.apparent_elevation_deg), *q.facing);
    j.set("facing_deg", *q.facing);
    j.set("light_dir", Json::vec3(L.x, L.y, L.z));
    j.set("lit", s.apparent_elevation_deg > 0 && L.z < 0);
  }
  return j;
}

} // namespace vitrail
