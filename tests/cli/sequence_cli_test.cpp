// `vitrail sequence` and `vitrail sun` as a user runs them: frames of a day, their times and
// sun angles, resume after an interrupt, shards, the contact sheet and the animation.
#include "support/json_reader.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace vitrail {
namespace {

using test::run_vitrail;

// A small copy of the rose window keeps a day of frames fast.
const std::string& small_map() {
  static const std::string path = [] {
    static test::TempDir dir;
    const std::string p = dir.file("rose96.exr");
    const std::string cmd = std::string(VITRAIL_MAKE_WINDOW_EXE) + " -o " + p + " --size 96 --seed 3";
    if (std::system(cmd.c_str()) != 0) std::abort();
    return p;
  }();
  return path;
}

std::vector<std::string> day_args(const std::string& pattern) {
  return {"sequence", small_map(), "-o", pattern, "--lat", "48.85", "--lon", "2.35", "--date", "2024-03-20",
          "--utc-offset", "+01:00", "--facing", "180", "--quiet"};
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SequenceCli, SixToNineHourlyIsSixteenFramesIndexedFromZero) {
  test::TempDir dir;
  auto args = day_args(dir.file("day_%04d.png"));
  args.insert(args.end(), {"--from", "06:00", "--to", "21:00", "--every", "60m", "--json"});
  const auto r = run_vitrail(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> expected;
  for (int k = 0; k < 16; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "day_%04d.png", k);
    expected.push_back(name);
  }
  EXPECT_EQ(dir.entries(), expected);
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 17u) << "one line per frame, then the summary";
  EXPECT_NE(lines[0].find("\"index\":0,\"time\":\"2024-03-20T06:00:00+01:00\""), std::string::npos) << lines[0];
  EXPECT_NE(lines[15].find("\"time\":\"2024-03-20T21:00:00+01:00\""), std::string::npos) << lines[15];
  for (const char* key : {"\"azimuth_deg\"", "\"elevation_deg\"", "\"apparent_elevation_deg\"", "\"light_dir\"",
                          "\"path\"", "\"ms\""})
    EXPECT_NE(lines[6].find(key), std::string::npos) << key;
  EXPECT_NE(lines[16].find("\"type\":\"sequence\""), std::string::npos);
  EXPECT_NE(lines[16].find("\"rendered\":16"), std::string::npos);
}

// Issue 13: --every without a unit, a bound on the frames, and each value quoted once.
TEST(SequenceCli, EveryNeedsAUnitAndMoreFramesThanTheBoundAreRefused) {
  test::TempDir dir;
  struct Case {
    std::vector<std::string> extra;
    std::string needle;
  };
  const std::vector<Case> cases = {
      {{"--every", "10"}, "--every: needs a unit: s, m or h, as in 10m, 1h or 90s (got '10')"},
      {{"--every", "0m"}, "--every: must be a positive duration (got '0m')"},
      {{"--every", "1s"}, "gives 54001 frames, more than --max-frames 2000"},
      {{"--from", "10:00", "--to", "10:05", "--every", "10s", "--max-frames", "30"}, "gives 31 frames"},
  };
  for (const auto& c : cases) {
    auto args = day_args(dir.file("f_%05d.png"));
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = run_vitrail(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("(got", r.err.find("(got") + 1), std::string::npos) << "the value quoted twice: " << r.err;
    EXPECT_TRUE(dir.entries().empty()) << c.needle;
  }
  // Raised, the same day renders.
  auto args = day_args(dir.file("f_%05d.png"));
  args.insert(args.end(), {"--from", "10:00", "--to", "10:05", "--every", "10s", "--max-frames", "31"});
  const auto r = run_vitrail(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries().size(), 31u);
}

// Issue 13 / design.md section 4: a template's folders are made, once the day is checked.
TEST(SequenceCli, ATemplatesFoldersAreMadeButNotForABadDay) {
  test::TempDir dir;
  auto bad = day_args(dir.file("frames/day_%04d.png"));
  bad.insert(bad.end(), {"--from", "10:00", "--to", "11:00", "--every", "1h", "--lat", "95"});
  const auto refused = run_vitrail(bad);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(dir.entries().empty()) << "no folder for a refused day";
  auto args = day_args(dir.file("frames/day_%04d/window.png"));
  args.insert(args.end(), {"--from", "10:00", "--to", "11:00", "--every", "1h"});
  const auto r = run_vitrail(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::file_exists(dir.file("frames/day_0000/window.png")));
  EXPECT_TRUE(test::file_exists(dir.file("frames/day_0001/window.png")));
  // A folder that cannot be made is named.
  test::write_file(dir.file("plain"), "not a folder");
  auto blocked = day_args(dir.file("plain/sub/day_%04d.png"));
  blocked.insert(blocked.end(), {"--from", "10:00", "--to", "11:00", "--every", "1h"});
  const auto no = run_vitrail(blocked);
  EXPECT_EQ(no.exit_code, 1) << no.err;
  EXPECT_NE(no.err.find("is not a folder"), std::string::npos) << no.err;
}

TEST(SequenceCli, NightAndBackLitFramesAreRenderedDark) {
  test::TempDir dir;
  auto args = day_args(dir.file("f_%02d.exr"));
  args.insert(args.end(), {"--from", "03:00", "--to", "12:00", "--every", "9h"});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  const auto night = test::read_image(dir.file("f_00.exr")), noon = test::read_image(dir.file("f_01.exr"));
  ASSERT_EQ(night.width, 96);
  double night_sum = 0, noon_sum = 0;
  for (float v : night.px) night_sum += v;
  for (float v : noon.px) noon_sum += v;
  EXPECT_EQ(night_sum, 0.0) << "03:00 in March: no direct sun";
  EXPECT_GT(noon_sum, 100.0) << "noon through a south window";
  // A north-facing window at noon in Paris: the sun is behind it.
  auto north = day_args(dir.file("n_%d.exr"));
  north.insert(north.end(), {"--from", "12:00", "--to", "12:00", "--facing", "0"});
  ASSERT_EQ(run_vitrail(north).exit_code, 0);
  double north_sum = 0;
  for (float v : test::read_image(dir.file("n_0.exr")).px) north_sum += v;
  EXPECT_EQ(north_sum, 0.0);
}

TEST(SequenceCli, TheSkyLightsAWindowTheSunCannotReach) {
  test::TempDir dir;
  auto args = day_args(dir.file("k_%d.exr"));
  args.insert(args.end(), {"--from", "03:00", "--to", "12:00", "--every", "9h", "--facing", "0", "--sky", "0.3,0.4,0.6"});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  double night = 0, noon = 0;
  for (float v : test::read_image(dir.file("k_0.exr")).px) night += v;
  for (float v : test::read_image(dir.file("k_1.exr")).px) noon += v;
  EXPECT_EQ(night, 0.0) << "no sky light at night";
  EXPECT_GT(noon, 10.0) << "a north window at noon: the sun is behind it, the sky is not";
}

TEST(SequenceCli, LowSunIsRedderThanHighSunUnlessSunColourIsOff) {
  test::TempDir dir;
  auto args = day_args(dir.file("c_%d.exr"));
  args.insert(args.end(), {"--from", "08:00", "--to", "12:00", "--every", "4h", "--json"});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  auto ratio = [&](const std::string& f) {
    const auto img = test::read_image(f);
    double r = 0, b = 0;
    for (std::size_t i = 0; i < img.px.size(); i += 3) r += img.px[i], b += img.px[i + 2];
    return r / b;
  };
  EXPECT_GT(ratio(dir.file("c_0.exr")), 1.15 * ratio(dir.file("c_1.exr")));
  args.insert(args.end(), {"--sun-color", "off", "-o", dir.file("w_%d.exr")});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  EXPECT_NEAR(ratio(dir.file("w_0.exr")) / ratio(dir.file("w_1.exr")), 1.0, 0.15);
}

TEST(SequenceCli, ShardsPartitionTheDay) {
  test::TempDir dir;
  const std::string pattern = dir.file("s_%03d.png");
  for (const char* shard : {"0/3", "1/3", "2/3"}) {
    auto args = day_args(pattern);
    args.insert(args.end(), {"--from", "08:00", "--to", "16:00", "--every", "1h", "--shard", shard});
    ASSERT_EQ(run_vitrail(args).exit_code, 0) << shard;
  }
  EXPECT_EQ(dir.entries().size(), 9u);
  test::TempDir one;
  auto args = day_args(one.file("s_%03d.png"));
  args.insert(args.end(), {"--from", "08:00", "--to", "16:00", "--every", "1h", "--shard", "1/3"});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  EXPECT_EQ(one.entries(), (std::vector<std::string>{"s_001.png", "s_004.png", "s_007.png"}));
  EXPECT_TRUE(test::read_file(one.file("s_004.png")) == test::read_file(dir.file("s_004.png")));
}

TEST(SequenceCli, FramesAreByteIdenticalAcrossThreadCounts) {
  test::TempDir a, b;
  auto args_a = day_args(a.file("t_%d.png")), args_b = day_args(b.file("t_%d.png"));
  for (auto* args : {&args_a, &args_b}) args->insert(args->end(), {"--from", "09:00", "--to", "15:00", "--every", "2h"});
  args_a.insert(args_a.end(), {"--threads", "1", "--jobs", "1"});
  args_b.insert(args_b.end(), {"--threads", "2", "--jobs", "3"});
  ASSERT_EQ(run_vitrail(args_a).exit_code, 0);
  ASSERT_EQ(run_vitrail(args_b).exit_code, 0);
  ASSERT_EQ(a.entries(), b.entries());
  for (const auto& f : a.entries()) EXPECT_TRUE(test::read_file(a.file(f)) == test::read_file(b.file(f))) << f;
}

// Runs vitrail and interrupts it with SIGINT once `min_files` frames exist (or after 6 s).
test::RunResult run_and_interrupt(const std::vector<std::string>& args, const test::TempDir& dir, std::size_t min_files) {
  test::RunOptions o;
  const auto t0 = std::chrono::steady_clock::now();
  o.send_signal_when = [&] {
    const bool late = std::chrono::steady_clock::now() - t0 > std::chrono::seconds(6);
    return late || dir.entries().size() >= min_files ? SIGINT : 0;
  };
  return test::run_vitrail(args, o);
}

TEST(SequenceCli, InterruptedThenResumedEqualsUninterrupted) {
  test::TempDir full, cut;
  auto args_full = day_args(full.file("r_%04d.png")), args_cut = day_args(cut.file("r_%04d.png"));
  for (auto* args : {&args_full, &args_cut})
    args->insert(args->end(), {"--from", "06:00", "--to", "18:00", "--every", "5m", "--jobs", "1"});
  ASSERT_EQ(run_vitrail(args_full).exit_code, 0);
  const auto all = full.entries();
  ASSERT_EQ(all.size(), 145u);

  auto args_loud = args_cut; // not --quiet: the interrupted run says how to go on
  args_loud.erase(std::find(args_loud.begin(), args_loud.end(), "--quiet"));
  const test::RunResult stopped = run_and_interrupt(args_loud, cut, 5);
  const auto partial = cut.entries();
  ASSERT_TRUE(stopped.signal != 0 || stopped.exit_code != 0) << "the run was interrupted";
  EXPECT_EQ(stopped.signal, SIGINT);
  EXPECT_NE(stopped.err.find("run the same command with --resume to render only the rest"), std::string::npos)
        << stopped.err;
  ASSERT_LT(partial.size(), all.size()) << "interrupted before the end";
  for (const auto& f : partial) EXPECT_EQ(f.find(".tmp"), std::string::npos) << "temporary file left: " << f;
  for (const auto& f : partial) EXPECT_TRUE(test::read_file(cut.file(f)) == test::read_file(full.file(f))) << f;

  auto resume = args_cut;
  resume.insert(resume.end(), {"--resume", "--json"});
  const auto r = run_vitrail(resume);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"skipped\":" + std::to_string(partial.size())), std::string::npos) << r.out.substr(r.out.rfind('\n', r.out.size() - 2));
  ASSERT_EQ(cut.entries(), all);
  for (const auto& f : all) EXPECT_TRUE(test::read_file(cut.file(f)) == test::read_file(full.file(f))) << f;

  // Changed parameters: the frames on disk are not the ones asked for, so all are redone.
  auto changed = args_cut;
  changed.insert(changed.end(), {"--resume", "--exposure", "1", "--json"});
  const auto c = run_vitrail(changed);
  ASSERT_EQ(c.exit_code, 0);
  EXPECT_NE(c.out.find("\"skipped\":0,"), std::string::npos);
}

TEST(SequenceCli, ContactSheetAndAnimations) {
  test::TempDir dir;
  auto args = day_args(dir.file("d_%02d.png"));
  args.insert(args.end(), {"--from", "07:00", "--to", "17:00", "--every", "2h", "--contact-sheet",
                           dir.file("sheet.png"), "--video", dir.file("day.gif")});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  const auto sheet = test::read_image(dir.file("sheet.png"));
  EXPECT_GT(sheet.width, 2 * 96);
  EXPECT_GT(sheet.height, 96);
  EXPECT_EQ(test::read_file(dir.file("day.gif")).substr(0, 3), "GIF");
  auto mp4 = day_args(dir.file("d_%02d.png"));
  mp4.insert(mp4.end(), {"--from", "07:00", "--to", "17:00", "--every", "2h", "--resume", "--video", dir.file("day.mp4")});
  const auto r = run_vitrail(mp4);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_file(dir.file("day.mp4")).substr(4, 4), "ftyp");
  for (const auto& f : dir.entries()) EXPECT_EQ(f.find(".tmp"), std::string::npos) << f;
}

// Issue 22, item 6: the day's summaries are timed, --resume keeps frames whose format ignores
// what changed, a shard with nothing to do says so, and a night runs across midnight.
TEST(SequenceCli, SummariesAreTimedAndResumeKeepsFramesTheirFormatCannotShow) {
  test::TempDir dir;
  auto args = day_args(dir.file("d_%02d.png"));
  args.insert(args.end(), {"--from", "07:00", "--to", "17:00", "--every", "2h", "--contact-sheet", dir.file("sheet.png"),
                           "--video", dir.file("day.gif"), "--json"});
  const auto first = run_vitrail(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto summary = test::parse_json(lines_of(first.out).back());
  ASSERT_TRUE(summary) << first.out;
  const double frames = summary->num("timings.frames_ms"), sheet = summary->num("timings.contact_sheet_ms");
  const double video = summary->num("timings.video_ms"), total = summary->num("timings.total_ms");
  EXPECT_GT(sheet, 0);
  EXPECT_GT(video, 0);
  EXPECT_GE(total, frames + sheet + video) << "the total counts the summaries";
  // --quality is JPEG's and WebP's: PNG frames are complete as they are.
  auto again = day_args(dir.file("d_%02d.png"));
  again.insert(again.end(), {"--from", "07:00", "--to", "17:00", "--every", "2h", "--resume", "--quality", "40", "--json"});
  const auto png = test::parse_json(lines_of(run_vitrail(again).out).back());
  ASSERT_TRUE(png);
  EXPECT_EQ(png->num("rendered"), 0);
  EXPECT_EQ(png->num("skipped"), 6);
  // For JPEG frames it is part of what they hold.
  auto jpg = day_args(dir.file("j_%02d.jpg"));
  jpg.insert(jpg.end(), {"--from", "07:00", "--to", "17:00", "--every", "2h", "--resume", "--json"});
  ASSERT_EQ(run_vitrail(jpg).exit_code, 0);
  jpg.insert(jpg.end(), {"--quality", "40"});
  const auto redone = test::parse_json(lines_of(run_vitrail(jpg).out).back());
  ASSERT_TRUE(redone);
  EXPECT_EQ(redone->num("rendered"), 6);
}

TEST(SequenceCli, AShardWithNothingToDoSaysSo) {
  test::TempDir dir;
  auto args = day_args(dir.file("d_%02d.png"));
  args.pop_back(); // --quiet
  args.insert(args.end(), {"--from", "12:00", "--to", "13:00", "--every", "30m", "--shard", "5/8"});
  const auto r = run_vitrail(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("--shard 5/8: none of the 3 frames falls to this shard; nothing to do"), std::string::npos) << r.err;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(SequenceCli, ANightRunsAcrossMidnight) {
  test::TempDir dir;
  auto args = day_args(dir.file("n_%02d.png"));
  args.insert(args.end(), {"--from", "20:00", "--to", "06:00", "--every", "2h", "--json"});
  const auto r = run_vitrail(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 7u) << "20, 22, 0, 2, 4 and 6 o'clock, and the summary:\n" << r.out;
  const auto last = test::parse_json(lines[5]);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->str("time").substr(0, 16), "2024-03-21T06:00") << "the next morning";
  EXPECT_EQ(test::parse_json(lines[0])->str("time").substr(0, 16), "2024-03-20T20:00");
}

TEST(SequenceCli, BadOptionsNameThemselvesAndWriteNothing) {
  test::TempDir dir;
  const std::string ok_pattern = dir.file("x_%04d.png");
  const struct {
    std::vector<std::string> change;
    int code;
    std::string expect;
  } cases[] = {
      {{"-o", dir.file("no_number.png")}, 2, "-o: "},
      {{"-o", dir.file("two_%d_%d.png")}, 2, "exactly one"},
      {{"-o", dir.file("str_%s.png")}, 2, "-o: "},
      {{"--date", "2024-02-30"}, 2, "--date"},
      {{"--from", "7am"}, 2, "--from"},
      {{"--every", "0m"}, 2, "--every"},
      {{"--utc-offset", "CET"}, 2, "--utc-offset"},
      {{"--lat", "91"}, 2, "--lat"},
      {{"--facing", "400"}, 2, "--facing"},
      {{"--shard", "3/3"}, 2, "--shard"},
      {{"--video", dir.file("day.avi")}, 2, "--video"},
      {{"--contact-sheet", dir.file("sheet.xyz")}, 2, "--contact-sheet"},
      // (a template's missing folder is made: ATemplatesFoldersAreMadeButNotForABadDay)
  };
  for (const auto& c : cases) {
    auto args = day_args(ok_pattern);
    args.insert(args.end(), c.change.begin(), c.change.end());
    const auto r = run_vitrail(args);
    EXPECT_EQ(r.exit_code, c.code) << c.expect << ": " << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find(c.expect), std::string::npos) << lines[0];
    EXPECT_TRUE(dir.entries().empty()) << c.expect;
  }
  const auto no_lat = run_vitrail({"sequence", small_map(), "-o", ok_pattern, "--lon", "2", "--date", "2024-01-01"});
  EXPECT_EQ(no_lat.exit_code, 2);
  EXPECT_NE(no_lat.err.find("--lat: is required"), std::string::npos) << no_lat.err;
}

TEST(SunCli, ReportsTheNrelCaseAndTheWindowFrame) {
  const auto r = run_vitrail({"sun", "--lat", "39.742476", "--lon", "-105.1786", "--time",
                              "2003-10-17T12:30:30-07:00", "--facing", "180", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"azimuth_deg\":194.34", "\"zenith_deg\":50.12", "\"elevation_deg\":39.87",
                          "\"apparent_elevation_deg\":39.8", "\"light_dir\":[", "\"lit\":true"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  const auto human = run_vitrail({"sun", "--lat", "0", "--lon", "0", "--time", "2024-03-20T12:00:00Z"});
  EXPECT_EQ(human.exit_code, 0);
  EXPECT_NE(human.out.find("azimuth"), std::string::npos);
  const auto bad = run_vitrail({"sun", "--lat", "0", "--lon", "0", "--time", "2024-03-20 noon"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--time"), std::string::npos);
  const auto missing = run_vitrail({"sun", "--lat", "0", "--time", "2024-03-20T12:00:00Z"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--lon: is required"), std::string::npos);
}

// Issue 13, item 9: a day lit from a map source records the options that made its light, not
// segmentation defaults that were never used; a day from a photo records both.
TEST(SequenceCli, AMapInputRecordsNoSegmentationOptions) {
  test::TempDir dir;
  auto args = day_args(dir.file("m_%02d.png"));
  args.insert(args.end(), {"--from", "12:00", "--to", "12:00"});
  ASSERT_EQ(run_vitrail(args).exit_code, 0);
  const std::string from_map = test::read_attribute(dir.file("m_00.png"), "vitrail:params");
  EXPECT_NE(from_map.find("\"ior\""), std::string::npos) << from_map;
  EXPECT_EQ(from_map.find("\"palette\""), std::string::npos) << from_map;
  EXPECT_EQ(from_map.find("\"tiles\""), std::string::npos) << from_map;
  auto photo_args = args;
  photo_args[1] = test::data_path("photos/coffee.png");
  photo_args[3] = dir.file("p_%02d.png");
  ASSERT_EQ(run_vitrail(photo_args).exit_code, 0);
  EXPECT_NE(test::read_attribute(dir.file("p_00.png"), "vitrail:params").find("\"palette\""), std::string::npos);
}

// Issue 13, item 4: a named zone with its daylight saving; no zone is a usage error, never a
// silent UTC (a Tokyo day rendered 06:00-21:00 UTC was half night).
TEST(SequenceCli, LocalTimeComesFromTheZoneAndIsNeverGuessed) {
  test::TempDir dir;
  auto base = [&](const std::string& pattern) {
    return std::vector<std::string>{"sequence", small_map(), "-o", dir.file(pattern), "--lat", "35.68", "--lon",
                                    "139.69", "--date", "2024-06-21", "--facing", "180", "--quiet", "--json",
                                    "--from", "06:00", "--to", "18:00", "--every", "6h"};
  };
  auto tokyo = base("tokyo_%02d.png");
  tokyo.insert(tokyo.end(), {"--tz", "Asia/Tokyo"});
  const auto t = run_vitrail(tokyo);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto lines = lines_of(t.out);
  ASSERT_EQ(lines.size(), 4u) << t.out;
  EXPECT_NE(lines[0].find("\"time\":\"2024-06-21T06:00:00+09:00\""), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("\"lit\":true"), std::string::npos) << "Tokyo's noon sun is up: " << lines[1];

  // Neither --tz nor --utc-offset: exit 2, both named, nothing written.
  const auto none = run_vitrail(base("none_%02d.png"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--tz or --utc-offset"), std::string::npos) << none.err;
  auto both = base("both_%02d.png");
  both.insert(both.end(), {"--tz", "Asia/Tokyo", "--utc-offset", "+09:00"});
  const auto b = run_vitrail(both);
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("--utc-offset"), std::string::npos) << b.err;
  auto unknown = base("unknown_%02d.png");
  unknown.insert(unknown.end(), {"--tz", "Asia/Tokio"});
  const auto u = run_vitrail(unknown);
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("--tz: unknown time zone 'Asia/Tokio'"), std::string::npos) << u.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"tokyo_00.png", "tokyo_01.png", "tokyo_02.png"}));

  // The spring change in Paris: 01:00 to 05:00 every hour of real time is four frames, and
  // the clock reads 03:00+02:00 one hour after 01:00+01:00.
  const auto spring = run_vitrail({"sequence", small_map(), "-o", dir.file("spring_%02d.png"), "--lat", "48.85",
                                   "--lon", "2.35", "--date", "2024-03-31", "--tz", "Europe/Paris", "--from", "01:00",
                                   "--to", "05:00", "--every", "1h", "--quiet", "--json"});
  ASSERT_EQ(spring.exit_code, 0) << spring.err;
  const auto sl = lines_of(spring.out);
  ASSERT_EQ(sl.size(), 5u) << spring.out;
  EXPECT_NE(sl[0].find("2024-03-31T01:00:00+01:00"), std::string::npos) << sl[0];
  EXPECT_NE(sl[1].find("2024-03-31T03:00:00+02:00"), std::string::npos) << sl[1];
  EXPECT_NE(sl[3].find("2024-03-31T05:00:00+02:00"), std::string::npos) << sl[3];
}

TEST(SunCli, ATimeWithoutItsOffsetTakesTheZone) {
  const auto r = run_vitrail({"sun", "--lat", "48.85", "--lon", "2.35", "--time", "2024-06-21T14:00", "--tz",
                              "Europe/Paris", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"time\":\"2024-06-21T14:00:00+02:00\",\"tz\":\"Europe/Paris\""), std::string::npos) << r.out;
  const auto same = run_vitrail({"sun", "--lat", "48.85", "--lon", "2.35", "--time", "2024-06-21T14:00+02:00", "--json"});
  ASSERT_EQ(same.exit_code, 0);
  EXPECT_NE(same.out.find(r.out.substr(r.out.find("\"azimuth_deg\""), 30)), std::string::npos) << "the same sun";
  const auto bare = run_vitrail({"sun", "--lat", "48.85", "--lon", "2.35", "--time", "2024-06-21T14:00"});
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("--tz or --utc-offset"), std::string::npos) << bare.err;
  const auto clash = run_vitrail({"sun", "--lat", "48.85", "--lon", "2.35", "--time", "2024-06-21T14:00+09:00",
                                  "--tz", "Europe/Paris"});
  EXPECT_EQ(clash.exit_code, 2);
  EXPECT_NE(clash.err.find("--tz"), std::string::npos) << clash.err;
}

} // namespace
} // namespace vitrail
