// Every command over every case of the hostile-input corpus (scripts/make_corpus.sh).
//
// The table below is the contract for each case: what reading it as a map source (relight,
// and sequence for .exr inputs) and as a photo (segment, render, and sequence for the rest)
// must give.  Success means exit 0 and a readable output; failure means exit 1 or 2 within
// the time bound, never a signal, one 'vitrail: error: ' line that names the file and says
// what is wrong, no other foreign line on stderr, nothing in the output folder, and the input
// file byte for byte as it was.
#include "hardening/hardening_support.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sys/stat.h>

namespace vitrail::hardening {
namespace {

struct Case {
  const char* name;
  Expect as_map;   // relight (and sequence, for .exr)
  Expect as_photo; // segment, render (and sequence, for the rest)
};

const Expect too_small = fails(1, "too small: needs at least 16x16");
const Expect too_many = fails(1, "more than --max-pixels 100000000");
const Expect unreadable = fails(1, "cannot read: ");
const Expect undecodable = fails(1, "cannot decode: ");
const Expect empty = fails(1, "is empty (0 bytes)");

// clang-format off
const std::vector<Case> image_cases = {
    // Odd but valid: every reader must take them.  Float photos hold values above 1 (a
    // warning says they were clamped as glass colours); a 1-pixel map is a valid window.
    {"base.png", ok(), ok()}, {"base.jpg", ok(), ok()}, {"base.tif", ok(), ok()}, {"base.webp", ok(), ok()},
    {"rgb16.png", ok(), ok()}, {"rgb16.tif", ok(), ok()},
    {"float.tif", ok(), ok()}, {"float.exr", ok(), ok()}, {"half.exr", ok(), ok()},
    {"grey.png", ok(), ok()}, {"grey.jpg", ok(), ok()}, {"grey_alpha.png", ok(), ok()}, {"rgba.png", ok(), ok()},
    {"palette.png", ok(), ok()}, {"cmyk.tif", ok(), ok()}, {"cmyk.jpg", ok(), ok()},
    {"map_rose.exr", ok(), ok()},
    // Tiny: a map of any size lights; a photo must hold one piece of glass inside the lead.
    {"px1x1.png", ok(), too_small}, {"px1xN.png", ok(), too_small}, {"pxNx1.png", ok(), too_small},
    {"px3x3.png", ok(), too_small}, {"map_1x1.exr", ok(), too_small},
    // Headers that lie about the size: refused from the header, before any allocation.
    {"huge.png", too_many, too_many}, {"huge.tif", too_many, too_many}, {"huge.jpg", too_many, too_many},
    {"map_huge.exr", too_many, too_many},
    // 25 MP claimed, no pixels: fails in the decoder, quickly.
    {"big_nodata.png", undecodable, undecodable},
    // Damaged.
    {"trunc_header.png", unreadable, unreadable}, {"bad_zlib.png", undecodable, undecodable},
    {"bad_crc.png", unreadable, unreadable}, {"trunc_strip.tif", undecodable, undecodable},
    {"text.png", unreadable, unreadable},
    {"zero.png", empty, empty}, {"zero.jpg", empty, empty}, {"zero.tif", empty, empty}, {"zero.exr", empty, empty},
    {"zero.webp", empty, empty},
    {"garbage.png", unreadable, unreadable}, {"garbage.jpg", unreadable, unreadable},
    {"garbage.tif", unreadable, unreadable}, {"garbage.exr", unreadable, unreadable},
    {"garbage.webp", unreadable, unreadable},
    {"magic_garbage.png", unreadable, unreadable}, {"magic_garbage.jpg", unreadable, unreadable},
    {"magic_garbage.tif", unreadable, unreadable}, {"magic_garbage.exr", unreadable, unreadable},
    {"magic_garbage.webp", unreadable, unreadable},
    {"trunc.png", undecodable, undecodable}, {"trunc.jpg", undecodable, undecodable},
    {"trunc.tif", undecodable, undecodable}, {"trunc.exr", undecodable, undecodable},
    {"trunc.webp", unreadable, unreadable}, // libwebp decodes the whole file when it is opened
    {"map_trunc.exr", undecodable, undecodable}, {"map_rose_trunc.exr", undecodable, undecodable},
    {"map_no_lines.exr", undecodable, undecodable},
    // A float photo with NaN and Inf: both readers refuse them, naming the channel and the
    // first bad pixel (a photo reader only looks at the channels that make its colour).
    {"nan.tif", fails(1, "NaN in channel 'R' at pixel (10, 10)"), fails(1, "NaN in channel 'R' at pixel (10, 10)")},
    // Map sources: canonical, odd, and wrong.  As photos, only their colours matter.
    {"map_ok.exr", ok(), ok()}, {"map_offset_window.exr", ok(), ok()},
    {"map_nan.exr", fails(1, "NaN in channel 'R' at pixel (5, 6)"), fails(1, "NaN in channel 'R' at pixel (5, 6)")},
    {"map_inf_thickness.exr", fails(1, "Inf in channel 'thickness' at pixel (9, 3)"), ok()},
    {"map_nan_tile.exr", fails(1, "NaN in channel 'tile' at pixel (1, 1)"), ok()},
    {"map_only_r.exr", ok(), ok()},         // one channel: grey glass
    {"map_rgb_only.exr", ok(), ok()},       // the contract's defaults for the rest
    {"map_extra_channels.exr", ok(), ok()}, // other channels are ignored
    {"map_uint_channels.exr", ok(), ok()},  // integer samples are encoded values
    {"map_thickness_huge.exr", fails(1, "thickness 1000000.000000 mm is outside [0, 1000] at pixel (3, 3)"), ok()},
    {"map_thickness_negative.exr", fails(1, "mm is outside [0, 1000] at pixel (3, 4)"), ok()},
    {"map_thickness_zero.exr", ok(), ok()}, // no glass to absorb: clear
    {"map_normals_long.exr", ok(), ok()},   // normalised on reading
    {"map_normals_zero.exr", fails(1, "zero normal at pixel (4, 5)"), ok()},
    {"map_normals_backwards.exr", fails(1, "normal points out of the room (N.z <= 0) at pixel (6, 7)"), ok()},
    {"map_normals_partial.exr", fails(1, "has only some of the channels N.x, N.y, N.z"), ok()},
    {"map_colour_range.exr", ok(), ok()},   // clamped to [0, 1], with a warning
    {"map_all_lead.exr", ok(), ok()},       // a black window
    {"map_bad_width_attr.exr", fails(1, "vitrail:window_width_m must be > 0"), ok()},
    {"map_bad_ref_attr.exr", fails(1, "vitrail:ref_thickness_mm must be > 0"), ok()},
    {"map_nan_attr.exr", fails(1, "vitrail:window_width_m must be > 0"), ok()},
    {"map_many_channels.exr", fails(1, "has 70 channels"), fails(1, "has 70 channels")},
};

// --palette FILE, for the commands that make a map from a photo (on base.png).
struct TextCase {
  const char* name;
  Expect expect;
  const char* names = nullptr; // what the error line names, when not the file itself
};
const std::vector<TextCase> palette_cases = {
    {"palette_ok.txt", ok()}, {"palette_crlf.txt", ok()}, {"palette_bom.txt", ok()},
    {"palette_empty.txt", fails(1, "palette has no colours")},
    {"palette_comments_only.txt", fails(1, "palette has no colours")},
    {"palette_bad_hex.txt", fails(1, ":1: '#GG0000' is not a hex colour")},
    {"palette_short_hex.txt", fails(1, ":1: expected '#RRGGBB [name]', got '#FFF'")},
    {"palette_out_of_range.txt", fails(1, ":1: expected 'R G B [name]' with integers 0-255")},
    {"palette_negative.txt", fails(1, ":1: expected 'R G B [name]'")},
    {"palette_two_numbers.txt", fails(1, ":1: expected 'R G B [name]'")},
    {"palette_words.txt", fails(1, ":1: expected 'R G B [name]'")},
    {"palette_float.txt", fails(1, ":1: expected 'R G B [name]'")},
    {"palette_binary.txt", fails(1, ":1: expected 'R G B [name]'")},
    {"palette_nul.txt", fails(1, ":2: expected 'R G B [name]' with integers 0-255 or '#RRGGBB [name]', got '\\x00\\x00\\x00 12 12'")},
    {"palette_long_line.txt", fails(1, ":2: expected 'R G B [name]'")},
    {"palette_folder.txt", fails(1, "is a folder, not a palette file")},
    {"palette_missing.txt", fails(2, "is neither cathedral, heraldic, photo nor a palette file that exists"), "--palette"},
};

// --config FILE, for every command.
const std::vector<TextCase> config_cases = {
    {"config_ok.toml", ok()}, {"config_empty.toml", ok()}, {"config_bom_crlf.toml", ok()},
    {"config_unknown_key.toml", fails(2, ":1: unknown option 'iorr'")},
    {"config_out_of_range.toml", fails(2, ": must be in [")},
    {"config_bad_syntax.toml", fails(2, ":1: ")},
    {"config_no_value.toml", fails(2, ":1: expected a value")},
    {"config_unterminated_string.toml", fails(2, ":1: unterminated string")},
    {"config_unterminated_table.toml", fails(2, ":1: expected ']'")},
    {"config_unknown_table.toml", fails(2, ":1: unknown table [paint]")},
    {"config_array_table.toml", fails(2, ":1: arrays of tables")},
    {"config_duplicate_key.toml", fails(2, ":2: 'quiet' given twice")},
    {"config_duplicate_table.toml", fails(2, ":2: table [sun] given twice")},
    {"config_nan.toml", fails(2, "must be a finite number")},
    {"config_inf.toml", fails(2, "must be a finite number")},
    {"config_short_vector.toml", fails(2, "array")},
    {"config_nested_array.toml", fails(2, ":1: nested arrays are not supported")},
    {"config_bad_escape.toml", fails(2, ":1: \\uD800 is not a Unicode scalar value")},
    {"config_huge_number.toml", fails(2, "expects")},
    {"config_multiline_string.toml", fails(2, ":1: multi-line strings are not supported")},
    {"config_binary.toml", fails(2, ":1: ")},
    {"config_nul.toml", fails(2, ":1: ")},
    {"config_long_line.toml", fails(2, ":1: unterminated string")},
    {"config_too_big.toml", fails(1, "is over 1 MiB")},
    {"config_folder.toml", fails(1, "is a folder")},
    {"config_missing.toml", fails(1, "no such file")},
};
// clang-format on

// One run: the input untouched, the outcome as expected.
void check_one(Command c, const std::string& input, const std::vector<std::string>& extra, const Expect& e,
               const std::string& names, const std::string& label, int& counter, const test::TempDir& work,
               const std::vector<std::string>& watched, const std::string& stdin_data = "",
               const std::string& tmpdir = "") {
  const std::string out = work.file("out" + std::to_string(counter++));
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  std::vector<std::string> outputs;
  std::vector<std::string> args = command_line(c, input, out, outputs);
  args.insert(args.end(), extra.begin(), extra.end());
  std::map<std::string, std::string> before;
  for (const auto& w : watched) before[w] = fingerprint(w);
  RunLimits limits;
  limits.timeout_s = corpus_timeout_s;
  limits.stdin_data = stdin_data;
  if (!tmpdir.empty()) limits.env = {"TMPDIR=" + tmpdir};
  const BoundedRun r = run_bounded(args, limits);
  if (!tmpdir.empty()) {
    EXPECT_TRUE(list_folder(tmpdir).empty()) << command_name(c) << " " << label << ": standard input's buffer was left";
  }
  const std::string problem = check_run(r, e, names, out, outputs);
  EXPECT_EQ(problem, "") << command_name(c) << " " << label;
  for (const auto& w : watched) EXPECT_EQ(fingerprint(w), before[w]) << command_name(c) << " " << label << ": " << w << " was changed";
}

// `only`: the cases to run (all when empty).
void drive_images(Command c, const std::set<std::string>& only = {}) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty()) << "scripts/make_corpus.sh failed";
  test::TempDir work;
  int counter = 0;
  for (const Case& k : image_cases) {
    if (!only.empty() && !only.count(k.name)) continue;
    const std::string input = corpus.path(k.name);
    const bool as_map = c == Command::relight || (c == Command::sequence && is_exr(k.name));
    check_one(c, input, {}, as_map ? k.as_map : k.as_photo, input, k.name, counter, work, {input});
  }
}

// Every generated file has an expectation, and every expectation a file: a case added to the
// script cannot go untested, nor a case in the table silently lose its file.
TEST(Corpus, EveryCaseHasAnExpectation) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty()) << "scripts/make_corpus.sh failed";
  EXPECT_LT(corpus.seconds_to_make, 20.0) << "the corpus must be quick to make";
  std::set<std::string> expected;
  for (const auto& k : image_cases) expected.insert(k.name);
  for (const auto& k : palette_cases) expected.insert(k.name);
  for (const auto& k : config_cases) expected.insert(k.name);
  expected.erase("palette_missing.txt");
  expected.erase("config_missing.toml");
  const std::set<std::string> made(corpus.names().begin(), corpus.names().end());
  for (const auto& n : made) EXPECT_TRUE(expected.count(n)) << n << " has no expected outcome in the test";
  for (const auto& n : expected) EXPECT_TRUE(made.count(n)) << n << " is not made by scripts/make_corpus.sh";
}

TEST(Corpus, ScriptIsIdempotent) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty());
  std::map<std::string, std::string> first;
  for (const auto& n : corpus.names()) first[n] = fingerprint(corpus.path(n));
  std::string folder = corpus.path("");
  folder.pop_back(); // no trailing slash
  const std::string cmd = std::string("VITRAIL_MAKE_WINDOW='") + VITRAIL_MAKE_WINDOW_EXE + "' '" +
                          VITRAIL_SOURCE_DIR + "/scripts/make_corpus.sh' '" + folder + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const auto& n : corpus.names()) EXPECT_EQ(fingerprint(corpus.path(n)), first[n]) << n << " differs on a second run";
  // It refuses a folder that holds anything but a corpus.
  test::TempDir other;
  test::write_file(other.file("precious.png"), "mine");
  const std::string refuse = std::string("'") + VITRAIL_SOURCE_DIR + "/scripts/make_corpus.sh' '" + other.path() +
                             "' 2>/dev/null";
  EXPECT_NE(std::system(refuse.c_str()), 0);
  EXPECT_EQ(test::read_file(other.file("precious.png")), "mine");
}

TEST(Corpus, Segment) { drive_images(Command::segment); }
TEST(Corpus, Relight) { drive_images(Command::relight); }
// render, over the whole corpus in one call (a batch, two at a time): each bad input gets its
// own line and no output, each good one its output, the batch's status is 1, and a crash on
// any input would end them all.  Its per-case exit status is that of segment (it shares
// segment's photo reader); a few cases also run alone, for their status.
TEST(Corpus, Render) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty()) << "scripts/make_corpus.sh failed";
  test::TempDir work;
  const std::string out = work.file("out");
  ASSERT_EQ(::mkdir(out.c_str(), 0755), 0);
  std::vector<std::string> args = {"render"};
  std::map<std::string, std::string> before;
  for (const Case& k : image_cases) {
    args.push_back(corpus.path(k.name));
    before[k.name] = fingerprint(corpus.path(k.name));
  }
  for (const char* a : {"-o", "", "--backend", "cpu", "--jobs", "2"}) args.push_back(a);
  args[args.size() - 5] = out + "/{index}.png";
  RunLimits limits;
  limits.timeout_s = 10 * corpus_timeout_s;
  const BoundedRun r = run_bounded(args, limits);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1) << "some inputs fail";
  std::vector<std::string> errors;
  for (const auto& l : r.err_lines()) {
    if (l.rfind("vitrail: error: ", 0) == 0) errors.push_back(l);
    else EXPECT_EQ(l.rfind("vitrail: ", 0), 0u) << "a line that is not vitrail's: " << l;
  }
  std::set<std::string> wanted;
  for (std::size_t i = 0; i < image_cases.size(); ++i) {
    const Case& k = image_cases[i];
    const std::string input = corpus.path(k.name), output = out + "/" + std::to_string(i) + ".png";
    EXPECT_EQ(fingerprint(input), before[k.name]) << k.name << " was changed";
    int lines = 0;
    for (const auto& l : errors)
      if (l.rfind("vitrail: error: " + input + ": ", 0) == 0) {
        ++lines;
        EXPECT_NE(l.find(k.as_photo.text), std::string::npos) << k.name << ": " << l;
      }
    if (k.as_photo.code == 0) {
      EXPECT_EQ(lines, 0) << k.name << " failed";
      EXPECT_TRUE(image_is_readable(output)) << k.name << ": " << output;
      wanted.insert(std::to_string(i) + ".png");
    } else {
      EXPECT_EQ(lines, 1) << k.name << ": one error line";
    }
  }
  const auto entries = list_folder(out);
  EXPECT_EQ(std::set<std::string>(entries.begin(), entries.end()), wanted) << "outputs of the good inputs, nothing else";
  drive_images(Command::render, {"base.png", "rgb16.png", "px1x1.png", "huge.png", "trunc.jpg", "map_nan.exr"});
}

// sequence reads .exr inputs as map sources (all of them run) and segments the rest once (a
// sample runs: segment's reader is driven over every case above).
TEST(Corpus, Sequence) {
  std::set<std::string> only = {"base.png", "rgb16.png", "grey_alpha.png", "cmyk.jpg", "px1x1.png",
                                "huge.png", "trunc.png", "zero.webp", "garbage.tif", "nan.tif"};
  for (const Case& k : image_cases)
    if (is_exr(k.name)) only.insert(k.name);
  drive_images(Command::sequence, only);
}

TEST(Corpus, Palettes) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty());
  test::TempDir work;
  int counter = 0;
  const std::string photo = corpus.path("base.png");
  // Every case on segment; render and sequence load palettes the same way: a sample.
  const std::set<std::string> sample = {"palette_ok.txt", "palette_bom.txt", "palette_empty.txt",
                                        "palette_binary.txt", "palette_missing.txt"};
  for (Command c : {Command::segment, Command::render, Command::sequence})
    for (const auto& k : palette_cases) {
      if (c != Command::segment && !sample.count(k.name)) continue;
      const std::string file = corpus.path(k.name);
      check_one(c, photo, {"--palette", file}, k.expect, k.names ? k.names : file, k.name, counter, work,
                {photo, file});
    }
}

TEST(Corpus, Configs) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty());
  test::TempDir work;
  int counter = 0;
  // Every case on relight; on the others, the cases whose outcome depends on the command's
  // table and options, and a few others (the parser is one for all).
  const std::set<std::string> per_command = {"config_ok.toml", "config_bom_crlf.toml", "config_out_of_range.toml",
                                             "config_nan.toml", "config_short_vector.toml",
                                             "config_huge_number.toml"};
  for (Command c : {Command::segment, Command::relight, Command::render, Command::sequence, Command::sun}) {
    const std::string input = corpus.path(c == Command::segment || c == Command::render ? "base.png" : "map_ok.exr");
    for (const auto& k : config_cases) {
      if (c != Command::relight && !per_command.count(k.name)) continue;
      const std::string file = corpus.path(k.name);
      check_one(c, input, {"--config", file}, k.expect, file, k.name, counter, work, {input, file});
    }
  }
}

// '-' reads standard input; its errors name "standard input", and its buffer is removed.
TEST(Corpus, StandardInput) {
  const Corpus& corpus = Corpus::get();
  ASSERT_FALSE(corpus.names().empty());
  test::TempDir work;
  const std::string tmp = work.file("tmp");
  ASSERT_EQ(::mkdir(tmp.c_str(), 0755), 0);
  int counter = 0;
  const struct {
    const char* name;
    Expect as_map, as_photo;
  } cases[] = {{"base.png", ok(), ok()},
               {"map_ok.exr", ok(), ok()},
               {"zero.png", fails(1, "is empty (0 bytes)"), fails(1, "is empty (0 bytes)")},
               {"garbage.png", unreadable, unreadable},
               {"trunc.png", undecodable, undecodable},
               {"px1x1.png", ok(), too_small},
               {"map_nan.exr", fails(1, "NaN in channel 'R'"), fails(1, "NaN in channel 'R'")}};
  for (Command c : {Command::segment, Command::relight, Command::render})
    for (const auto& k : cases) {
      const std::string bytes = test::read_file(corpus.path(k.name));
      check_one(c, "-", {}, c == Command::relight ? k.as_map : k.as_photo, "standard input", k.name, counter, work,
                {}, bytes, tmp);
    }
}

} // namespace
} // namespace vitrail::hardening
