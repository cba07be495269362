#include "web/sun_table.hpp"

#include <cstdio>

namespace vitrail {

bool wants_sun_table(const Params& params) {
  const SequenceParams& q = params.sequence;
  return q.lat || q.lon || !q.date.empty() || !q.tz.empty() || !q.utc_offset.empty() || q.facing;
}

Result<Json> sun_table(const Params& params, const SunRowDecorator& decorate, int every_minutes) {
  Params day = params;
  day.sequence.from = "00:00";
  day.sequence.to = "23:59";
  day.sequence.every = std::to_string(every_minutes) + "m";
  day.sequence.max_frames = 24 * 60 + 1;
  auto frames = plan_frames(day, "sun_%04d");
  if (!frames) return frames.error();
  Json rows = Json::array();
  int count = 0;
  for (const PlannedFrame& f : *frames) {
    const double daylight = daylight_fraction(f.sun.apparent_elevation_deg);
    if (!(f.sun.apparent_elevation_deg > -6.0)) continue;
    char clock[8];
    std::snprintf(clock, sizeof clock, "%02d:%02d", f.time.hour, f.time.minute);
    const double k = f.lit ? 1.0 : 0.0;
    Json row = Json::object();
    row.set("local_time", clock);
    row.set("elevation_deg", f.sun.apparent_elevation_deg);
    row.set("azimuth_deg", f.sun.azimuth_deg);
    row.set("light_dir", Json::vec3(f.light_dir.x, f.light_dir.y, f.light_dir.z));
    row.set("color", Json::vec3(f.light.color.x * k, f.light.color.y * k, f.light.color.z * k));
    row.set("daylight", daylight);
    row.set("lit", f.lit);
    if (decorate) VT_TRY(decorate(f, row));
    rows.push(std::move(row));
    ++count;
  }
  if (count == 0)
    return Error::usage("--date", "the sun stays below civil twilight all day at this place on " +
                                      params.sequence.date + ": there is no daylight to show");
  Json j = Json::object();
  j.set("lat", *params.sequence.lat);
  j.set("lon", *params.sequence.lon);
  j.set("date", params.sequence.date);
  if (!params.sequence.tz.empty()) j.set("tz", params.sequence.tz);
  if (!params.sequence.utc_offset.empty()) j.set("utc_offset", params.sequence.utc_offset);
  j.set("facing_deg", params.sequence.facing.value_or(180.0));
  j.set("every_minutes", every_minutes);
  j.set("frames", std::move(rows));
  return j;
}

} // namespace vitrail
