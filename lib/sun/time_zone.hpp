// Local time for the sun (design.md section 6): a named IANA zone from the system's tz
// database (--tz Europe/Paris, daylight saving included) or a fixed offset (--utc-offset).
// vitrail never guesses one: without either, the commands that need local time refuse.
#pragma once

#include "core/result.hpp"
#include "sun/solar_position.hpp"

#include <string>

namespace vitrail {

struct TimeZone {
  std::string name;             // the IANA name, or "" for a fixed offset
  std::string file;             // its TZif file in the tz database
  int fixed_offset_minutes = 0; // when `name` is empty
  bool named() const { return !name.empty(); }
  std::string label() const;    // "Europe/Paris" or "UTC+01:00"
};

// Looks `name` up in the tz database ($TZDIR, else /usr/share/zoneinfo).  A usage error names
// --tz, and suggests the name of the right case when only the case was wrong.
Result<TimeZone> find_time_zone(const std::string& name);

// --tz or --utc-offset, exactly one of them (usage errors name both, or the one that is wrong).
// `needed_for` says why when neither is given ("the local times of --from and --to need a time
// zone").
Result<TimeZone> time_zone_from_options(const std::string& tz, const std::string& utc_offset,
                                        const std::string& needed_for);

// Milliseconds since 1970-01-01T00:00:00Z of a local time at its own offset.
long long utc_ms(const LocalTime& t);

// The local time at an instant, with the zone's offset then.
LocalTime local_at(const TimeZone& zone, long long utc_milliseconds);

// A wall-clock time in the zone (its utc_offset_minutes is ignored), with the offset in force
// then.  A time that the clocks skip when they go forward is read with the offset before the
// change (02:30 on a spring morning in Paris is 03:30+02:00); in the hour that repeats when
// they go back, the earlier of the two instants is taken.
LocalTime local_from_wall_clock(const TimeZone& zone, const LocalTime& wall);

} // namespace vitrail
