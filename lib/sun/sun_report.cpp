#include "sun/sun_report.hpp"

#include "sun/solar_position.hpp"
#include "sun/sun_light.hpp"

namespace vitrail {

Result<Json> sun_report(const Params& params) {
  const SequenceParams& q = params.sequence;
  if (!q.lat) return Error::usage("--lat", "is required (latitude in degrees, north positive)");
  if (!q.lon) return Error::usage("--lon", "is required (longitude in degrees, east positive)");
  if (q.time.empty()) return Error::usage("--time", "is required (YYYY-MM-DDTHH:MM:SS+HH:MM)");
  auto t = parse_iso_time(q.time, "--time");
  if (!t) return t.error();
  const SunPosition s = solar_position(*t, *q.lat, *q.lon);
  const SunLight light = sun_light(s.apparent_elevation_deg, q.turbidity);
  Json j = Json::object();
  j.set("time", format_local_time(*t));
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
