// Every numeric option of the parameter table at and just beyond its range, on the commands
// that take it; the values come from param_table() itself, so a new option or a changed range
// is covered without touching this file.  Beyond the range: exit 2, one line naming the
// option and its range, nothing written.  At the range: success, except where the table
// below says why a bound cannot succeed on these small inputs (and then the failure is a
// clean one that names the option).  Non-numbers, vectors and choices are refused the same
// way.
#include "hardening/hardening_support.hpp"
#include "params/param_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sys/stat.h>

namespace vitrail::hardening {
namespace {

std::vector<Command> commands_of(const ParamDef& def) {
  std::vector<Command> out;
  if (def.commands & cmd_segment) out.push_back(Command::segment);
  if (def.commands & cmd_relight) out.push_back(Command::relight);
  if (def.commands & cmd_render) out.push_back(Command::render);
  if (def.commands & cmd_sequence) out.push_back(Command::sequence);
  if (def.commands & cmd_sun) out.push_back(Command::sun);
  return out;
}

// The cheapest command that takes the option (a process start costs ~0.3 s; work on top).
Command cheapest(const ParamDef& def) {
  for (unsigned bit : {unsigned(cmd_sun), unsigned(cmd_relight), unsigned(cmd_segment), unsigned(cmd_sequence),
                       unsigned(cmd_render)})
    if (def.commands & bit) {
      if (bit == cmd_sun) return Command::sun;
      if (bit == cmd_relight) return Command::relight;
      if (bit == cmd_segment) return Command::segment;
      if (bit == cmd_sequence) return Command::sequence;
    }
  return Command::render;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Just beyond a bound: one for integers, a relative millionth for reals.
std::string beyond(const ParamDef& def, double bound, int direction) {
  if (def.type == ParamType::integer) return number(bound + direction);
  return number(bound + direction * std::max(1e-6, std::fabs(bound) * 1e-6));
}

// Bounds that cannot succeed on the corpus's small inputs, and what they must say instead.
const std::map<std::string, Expect> at_bound_fails = {
    {"max-pixels=1", fails(1, "more than --max-pixels 1")},
    {"lead-width=1000", fails(1, "too small")},
    {"min-tile-area=1000000000", fails(1, "too small")},
    {"max-frames=1", fails(2, "more than --max-frames 1")}, // the sweep's day has two frames
    {"lead-mm=0.5", fails(2, "under the 1 px a came needs")}, // of a 1 m window 96 px wide
};

struct OptionRun {
  Command command;
  std::vector<std::string> extra;
  Expect expect;
  std::string names;
  std::string label;
};

std::string input_for(Command c) {
  const Corpus& corpus = Corpus::get();
  return corpus.path(c == Command::segment || c == Command::render ? "base.png" : "map_ok.exr");
}

void run_all(const std::vector<OptionRun>& runs) {
  ASSERT_FALSE(Corpus::get().names().empty()) << "scripts/make_corpus.sh failed";
  test::TempDir work;
  int counter = 0;
  for (const auto& run : runs) {
    const std::string out = work.file("out" + std::to_string(counter++));
    ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
    std::vector<std::string> outputs;
    const std::string input = input_for(run.command);
    std::vector<std::string> args = command_line(run.command, input, out, outputs);
    args.insert(args.end(), run.extra.begin(), run.extra.end());
    const std::string before = fingerprint(input);
    RunLimits limits;
    limits.timeout_s = corpus_timeout_s;
    const BoundedRun r = run_bounded(args, limits);
    EXPECT_EQ(check_run(r, run.expect, run.names, out, outputs), "") << command_name(run.command) << " " << run.label;
    EXPECT_EQ(fingerprint(input), before);
    if (run.command == Command::sun && run.expect.code == 0) {
      EXPECT_NE(r.out.find("azimuth"), std::string::npos) << run.label << ": " << r.out;
    }
  }
}

// The runs for the command `which`.  A process start costs ~0.25 s, and the parsing and range
// checks are one code path for every command, so: both bounds, and just beyond both, on the
// option's cheapest command; just beyond one bound (alternating) on each other command that
// takes it; and one malformed value per option, the kinds taken in turn.
std::vector<OptionRun> numeric_runs(Command which) {
  std::vector<OptionRun> runs;
  const char* junk[] = {"abc", "nan", "inf", "-inf", "1e999", "", "1,5", "--", "1e", "+-1"};
  int k = 0;
  for (const ParamDef& def : param_table()) {
    if ((def.type != ParamType::real && def.type != ParamType::integer) || !def.bounded()) continue;
    const int index = k++;
    const std::string flag = std::string("--") + def.name;
    const bool home = cheapest(def) == which;
    int other = 0;
    for (Command c : commands_of(def)) {
      if (c != which) {
        if (c != cheapest(def)) ++other;
        continue;
      }
      for (const auto& [bound, dir] : {std::pair{def.lo, -1}, std::pair{def.hi, +1}}) {
        if (!home && (dir > 0) != ((index + other) % 2 == 0)) continue;
        const std::string v = beyond(def, bound, dir);
        runs.push_back({c, {flag + "=" + v}, fails(2, flag + ": must be in ["), flag, flag + " " + v});
      }
    }
    if (!home) continue;
    for (double bound : {def.lo, def.hi}) {
      const std::string v = number(bound);
      const auto special = at_bound_fails.find(std::string(def.name) + "=" + v);
      const Expect e = special == at_bound_fails.end() ? ok() : special->second;
      runs.push_back({which, {flag + "=" + v}, e, flag, flag + " " + v});
    }
    const char* kind = def.type == ParamType::integer ? ": expects an integer" : ": expects a number";
    const std::string bad = def.type == ParamType::integer && index % 3 == 0 ? "1.5" : junk[index % std::size(junk)];
    // An empty value is CLI11's to refuse (it names the option); the others reach the table.
    runs.push_back({which, {flag + "=" + bad}, fails(2, bad.empty() ? flag : flag + kind), flag, flag + " '" + bad + "'"});
  }
  return runs;
}

// Vectors and choices, on the cheapest command that takes each.
std::vector<OptionRun> other_runs(Command which) {
  std::vector<OptionRun> runs;
  int vec = 0;
  for (const ParamDef& def : param_table()) {
    if (cheapest(def) != which) continue;
    const std::string flag = std::string("--") + def.name;
    if (def.type == ParamType::vec3) {
      const char* junk[] = {"1,2", "1,2,3,4", "a,b,c", "nan,0,1", "1e999,0,-1", ",,", "1,,2"};
      for (int j = 0; j < 2; ++j) {
        const char* bad = junk[(vec++ * 2 + j) % std::size(junk)];
        runs.push_back({which, {flag + "=" + bad}, fails(2, flag + ": expects three numbers"), flag, flag + " '" + bad + "'"});
      }
    }
    if (def.type == ParamType::choice)
      runs.push_back({which, {flag, "bogus"}, fails(2, flag + ": must be one of"), flag, flag + " bogus"});
  }
  return runs;
}

TEST(Options, Segment) {
  auto runs = numeric_runs(Command::segment);
  ASSERT_FALSE(runs.empty());
  auto more = other_runs(Command::segment);
  runs.insert(runs.end(), more.begin(), more.end());
  run_all(runs);
}

TEST(Options, Relight) {
  auto runs = numeric_runs(Command::relight);
  ASSERT_FALSE(runs.empty());
  auto more = other_runs(Command::relight);
  runs.insert(runs.end(), more.begin(), more.end());
  // Values that pass the range check but make extreme scenes: still a finite, readable image.
  for (std::vector<std::string> extra :
       {std::vector<std::string>{"--light-pos", "0,0,-1e-9"}, {"--light-pos", "1e300,1e300,-1e300"},
        {"--light-dir", "1e-300,0,-1e-300"}, {"--eye", "0,0,1e-300"}, {"--view-dir", "1e300,0,1e-300"},
        {"--light-color", "1e300,0,0"}, {"--exposure", "30", "--light-intensity", "1000000"}})
    runs.push_back({Command::relight, extra, ok(), extra[0], extra[0] + " " + extra[1]});
  run_all(runs);
}

TEST(Options, Render) { run_all(numeric_runs(Command::render)); }

TEST(Options, Sequence) {
  auto runs = numeric_runs(Command::sequence);
  auto more = other_runs(Command::sequence);
  runs.insert(runs.end(), more.begin(), more.end());
  // The time-of-day texts: each refused with a line naming it.
  for (const auto& [flag, bad] : std::vector<std::pair<std::string, std::string>>{
           {"--date", "2024-02-30"}, {"--date", "24-06-21"}, {"--date", "99999-01-01"}, {"--from", "25:00"},
           {"--to", "12:60"}, {"--every", "0m"}, {"--every", "-5m"}, {"--every", "1y"}, {"--utc-offset", "+15:00"},
           {"--utc-offset", "0200"}, {"--shard", "3/2"}, {"--shard", "0/0"}, {"--shard", "x"}})
    runs.push_back({Command::sequence, {flag + "=" + bad}, fails(2, flag + ": "), flag, flag + " " + bad});
  run_all(runs);
}

TEST(Options, Sun) {
  auto runs = numeric_runs(Command::sun);
  ASSERT_FALSE(runs.empty());
  for (const char* bad : {"2024-06-21", "2024-06-21T25:00:00+00:00", "2024-06-21T12:00:00+99:00", "garbage", ""})
    runs.push_back({Command::sun, {std::string("--time=") + bad}, fails(2, "--time: "), "--time", std::string("--time ") + bad});
  run_all(runs);
}

} // namespace
} // namespace vitrail::hardening
