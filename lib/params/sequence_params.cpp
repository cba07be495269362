// The time-of-day section of the parameter table (sequence and sun).
#include "params/param_table.hpp"
#include "sun/solar_position.hpp"

#include <cstdlib>

namespace vitrail {
namespace {

template <class F> std::string message_of(F&& parse) {
  auto r = parse();
  return r.ok() ? std::string() : r.error().message;
}
std::string check_date(const std::string& s) { return message_of([&] { return parse_date(s, ""); }); }
std::string check_clock(const std::string& s) { return message_of([&] { return parse_clock_minutes(s, ""); }); }
std::string check_every(const std::string& s) { return message_of([&] { return parse_duration_minutes(s, ""); }); }
std::string check_offset(const std::string& s) { return message_of([&] { return parse_utc_offset(s, ""); }); }
std::string check_time(const std::string& s) {
  bool has_offset = false; // checked against --tz and --utc-offset when the command runs
  return message_of([&] { return parse_iso_time(s, "", &has_offset); });
}
// The name's form only: whether the zone exists is checked when the command runs, where the
// error can say which name was meant.
std::string check_tz(const std::string& s) {
  if (s.empty() || s[0] == '/' || s.find("..") != std::string::npos)
    return "expects a time zone name such as Europe/Paris or Asia/Tokyo (got '" + s + "')";
  return "";
}
std::string check_shard(const std::string& s) {
  const auto slash = s.find('/');
  char* e1 = nullptr;
  char* e2 = nullptr;
  if (slash == std::string::npos) return "expects K/N, e.g. 0/4";
  const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
  const long k = std::strtol(a.c_str(), &e1, 10), n = std::strtol(b.c_str(), &e2, 10);
  if (a.empty() || b.empty() || *e1 || *e2) return "expects K/N, e.g. 0/4";
  if (n < 1 || k < 0 || k >= n) return "needs 0 <= K < N";
  return "";
}

} // namespace

void add_sequence_params(std::vector<ParamDef>& t) {
  auto add = [&](ParamDef d) { t.push_back(d); };
  auto add_text = [&](ParamDef d, TextCheck check) {
    d.text_check = check;
    t.push_back(d);
  };
  constexpr unsigned seq = cmd_sequence, sun = cmd_sun, both = cmd_sequence | cmd_sun;
  // relight and render take the place, the day and the facing for an .html window's time of
  // day slider (lib/web/sun_table.cpp), and only for that.
  constexpr unsigned page = cmd_relight | cmd_render;
  constexpr unsigned batch = cmd_segment | cmd_relight | cmd_render; // commands with many inputs

  add({"lat", ParamType::real, both | page, "Sun", nullptr, "latitude in degrees, north positive (required by sequence and sun; relight and render take it only for an .html window's time of day)", -90, 90,
       nullptr, nullptr, +[](Params& p) -> std::optional<double>& { return p.sequence.lat; }});
  add({"lon", ParamType::real, both | page, "Sun", nullptr, "longitude in degrees, east positive (required by sequence and sun; relight and render take it only for an .html window's time of day)", -180, 180,
       nullptr, nullptr, +[](Params& p) -> std::optional<double>& { return p.sequence.lon; }});
  add_text({"date", ParamType::text, seq | page, "Sun", nullptr, "local date of the day, YYYY-MM-DD (required by sequence; relight and render take it only for an .html window's time of day)",
            unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.date; }},
           check_date);
  add_text({"from", ParamType::text, seq, "Sun", "06:00", "local time of the first frame, HH:MM", unbounded_lo,
            unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.from; }},
           check_clock);
  add_text({"to", ParamType::text, seq, "Sun", "21:00", "local time of the last frame, HH:MM (included)",
            unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.to; }},
           check_clock);
  add_text({"every", ParamType::text, seq, "Sun", "10m", "time between frames: 10m, 1h, 90s", unbounded_lo,
            unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.every; }},
           check_every);
  add({"max-frames", ParamType::integer, seq, "Sun", "2000",
       "the most frames a sequence may have; a day of --every 1s is 54,001 frames, far more than "
       "anyone means by accident, so more than this is refused unless this is raised",
       1, 10000000, nullptr, nullptr, +[](Params& p) -> std::int64_t& { return p.sequence.max_frames; }});
  add_text({"tz", ParamType::text, both | page, "Sun", nullptr,
            "time zone of the local times, an IANA name from the system's tz database (Europe/Paris, "
            "America/New_York, Asia/Tokyo), daylight saving included; this or --utc-offset is required",
            unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.tz; }},
           check_tz);
  add_text({"utc-offset", ParamType::text, both | page, "Sun", nullptr,
            "fixed offset of the local times from UTC, +HH:MM or -HH:MM (no daylight saving); this or --tz "
            "is required",
            unbounded_lo, unbounded_hi, nullptr, nullptr,
            +[](Params& p) -> std::string& { return p.sequence.utc_offset; }},
           check_offset);
  add_text({"time", ParamType::text, sun, "Sun", nullptr,
            "the instant, YYYY-MM-DDTHH:MM[:SS]+HH:MM, or without the offset with --tz or --utc-offset "
            "(required)",
            unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.time; }},
           check_time);
  add({"facing", ParamType::real, both | page, "Sun", nullptr,
       "azimuth (degrees from north, clockwise) that the window's outside face looks towards; "
       "sequence default 180 (a south window)",
       0, 360, nullptr, nullptr, +[](Params& p) -> std::optional<double>& { return p.sequence.facing; }});
  add({"sun-color", ParamType::choice, seq | page, "Sun", "on",
       "colour and strength of the direct sun from its elevation (air mass): on, or off for a "
       "constant white sun",
       unbounded_lo, unbounded_hi, "on|off", nullptr, +[](Params& p) -> std::string& { return p.sequence.sun_color; }});
  add({"turbidity", ParamType::real, cmd_lighting | cmd_sun, "Sun", "3",
       "atmospheric turbidity for the sun's colour and spectrum (2 very clear, 3 clear, 6 hazy)",
       1.7, 10, nullptr, nullptr, +[](Params& p) -> double& { return p.sequence.turbidity; }});
  add({"contact-sheet", ParamType::path, seq, "Sequence output", nullptr,
       "also write a grid of all frames with their times to FILE", unbounded_lo, unbounded_hi, nullptr, nullptr,
       +[](Params& p) -> std::string& { return p.sequence.contact_sheet; }});
  add({"video", ParamType::path, seq, "Sequence output", nullptr,
       "also write the day as an animation: FILE.mp4 (MPEG-4) or FILE.gif", unbounded_lo, unbounded_hi, nullptr,
       nullptr, +[](Params& p) -> std::string& { return p.sequence.video; }});
  add({"fps", ParamType::real, seq, "Sequence output", "12", "frames per second of --video", 1, 120, nullptr,
       nullptr, +[](Params& p) -> double& { return p.sequence.fps; }});
  add({"resume", ParamType::flag, seq, "Sequence output", "false",
       "skip frames already written with the same parameters (read from their metadata)", unbounded_lo,
       unbounded_hi, nullptr, nullptr, +[](Params& p) -> bool& { return p.sequence.resume; }});
  add_text({"shard", ParamType::text, seq | batch, "Run", nullptr,
            "process only every N-th frame or input starting at K (K/N, 0-based), to spread a day or a "
            "folder over machines",
            unbounded_lo, unbounded_hi, nullptr, nullptr, +[](Params& p) -> std::string& { return p.sequence.shard; }},
           check_shard);
  t.back().recorded = false;
  add({"jobs", ParamType::integer, seq | batch, "Run", "0",
       "frames (sequence) or inputs (several inputs) processed at once, sharing --threads; 0 = automatic",
       0, 256, nullptr, nullptr,
       +[](Params& p) -> std::int64_t& { return p.sequence.jobs; }});
  t.back().recorded = false;
}

} // namespace vitrail
