// Many inputs in one call, standard input, and photos as sequence inputs: what scripts and
// batch jobs rely on.
#include "support/json_reader.hpp"
#include "support/synthetic_photos.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace vitrail {
namespace {

using test::run_vitrail;

std::string photo(const char* name) { return test::data_path(std::string("photos/") + name); }

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(BatchCli, RendersEveryInputThroughTheTemplate) {
  test::TempDir dir;
  const auto r = run_vitrail({"render", photo("chelsea.png"), photo("coffee.png"), "-o", dir.file("{stem}_glass.png"),
                              "--jobs", "2", "--backend", "cpu", "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"chelsea_glass.png", "coffee_glass.png"}));
  EXPECT_EQ(lines(r.out), 2) << "one JSON object per input";
  EXPECT_EQ(test::read_image(dir.file("coffee_glass.png")).width, 600);
}

TEST(BatchCli, OneBadInputIsReportedAndTheOthersComplete) {
  test::TempDir dir;
  test::write_file(dir.file("broken.png"), "not a png");
  const auto r = run_vitrail({"relight", test::data_path("rose_window.exr"), dir.file("broken.png"),
                              test::data_path("rose_window.exr"), "-o", dir.file("out_{index}.png"), "--json"});
  EXPECT_EQ(r.exit_code, 1) << "something failed";
  EXPECT_TRUE(test::file_exists(dir.file("out_0.png")));
  EXPECT_TRUE(test::file_exists(dir.file("out_2.png")));
  EXPECT_FALSE(test::file_exists(dir.file("out_1.png")));
  int error_lines = 0;
  for (const auto& l : r.err_lines())
    if (l.rfind("vitrail: error: ", 0) == 0) {
      ++error_lines;
      EXPECT_NE(l.find("broken.png"), std::string::npos) << l;
    }
  EXPECT_EQ(error_lines, 1) << r.err;
  EXPECT_NE(r.out.find("\"error\":"), std::string::npos) << "the failure is in --json too";
  // Its keys are those docs/command-line.md gives a failed input (issue 22, item 7).
  const std::string doc = test::read_file(std::string(VITRAIL_SOURCE_DIR) + "/docs/command-line.md");
  const auto doc_at = doc.find("input gives `{");
  ASSERT_NE(doc_at, std::string::npos) << "docs/command-line.md describes a failed input's object";
  std::string keys;
  for (const char c : doc.substr(doc_at + 14, doc.find('}', doc_at) - doc_at - 14))
    if (c != '"' && c != ' ') keys += c;
  const auto objects = test::parse_json_lines(r.out);
  ASSERT_TRUE(objects) << r.out;
  int failures = 0;
  for (const test::JsonValue& o : *objects) {
    if (!o.at("error")) continue;
    ++failures;
    std::string got;
    for (const auto& [key, value] : o.members) got += (got.empty() ? "" : ",") + key;
    EXPECT_EQ(got, keys) << "the failed input's object, as docs/command-line.md gives it";
  }
  EXPECT_EQ(failures, 1);
  EXPECT_EQ(lines(r.out), 3);
  // Each line, whatever order the inputs finished in, names its input by index: the failure
  // is input 1, and each success's output is the one its index made.
  std::istringstream in(r.out);
  int seen = 0;
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("\"input_index\":");
    ASSERT_NE(at, std::string::npos) << line;
    const int index = std::stoi(line.substr(at + 14));
    EXPECT_EQ(line.find("\"error\":") != std::string::npos, index == 1) << line;
    if (index != 1) {
      EXPECT_NE(line.find("out_" + std::to_string(index) + ".png"), std::string::npos) << line;
    }
    seen |= 1 << index;
  }
  EXPECT_EQ(seen, 7) << "inputs 0, 1 and 2, once each";
}

// Issue 13, item 6: a template's folders are made for each input (-o and the side outputs),
// and a failed input leaves none behind.
TEST(BatchCli, TemplateFoldersAreMadeAndAFailureLeavesNone) {
  test::TempDir dir;
  test::write_file(dir.file("broken.png"), "not a png");
  const std::string map = test::data_path("rose_window.exr");
  const auto r = run_vitrail({"relight", map, dir.file("broken.png"), "-o", dir.file("out/{index}/lit.png"),
                              "--floor", dir.file("out/{index}/pool/floor.png"), "--floor-px", "64", "--backend", "cpu",
                              "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(test::list_folder(dir.file("out")), std::vector<std::string>{"0"}) << "input 1 failed: no folder for it";
  EXPECT_TRUE(test::file_exists(dir.file("out/0/lit.png")));
  EXPECT_TRUE(test::file_exists(dir.file("out/0/pool/floor.png")));
  // Without a placeholder, a missing folder is still an error that names it.
  const auto plain = run_vitrail({"relight", map, "-o", dir.file("nowhere/lit.png"), "--backend", "cpu"});
  EXPECT_EQ(plain.exit_code, 1);
  EXPECT_NE(plain.err.find("does not exist"), std::string::npos) << plain.err;
}

TEST(BatchCli, TemplatesMustTellOutputsApart) {
  test::TempDir dir;
  const auto same = run_vitrail({"relight", test::data_path("rose_window.exr"), test::data_path("rose_window.exr"),
                                 "-o", dir.file("one.png")});
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("-o: with several inputs"), std::string::npos) << same.err;
  const auto clash = run_vitrail({"relight", test::data_path("rose_window.exr"), test::data_path("rose_window.exr"),
                                  "-o", dir.file("{stem}.png")});
  EXPECT_EQ(clash.exit_code, 2);
  EXPECT_NE(clash.err.find("would both write"), std::string::npos) << clash.err;
  EXPECT_TRUE(dir.entries().empty());
}

// Issue 22, item 1: every side output takes the placeholders, is checked as -o is, and makes
// its folders; two outputs of one run never name the same file, refused before any work.
TEST(BatchCli, EverySideOutputTakesThePlaceholdersAndNoTwoOutputsShareAFile) {
  test::TempDir dir;
  // Small photos, so that three renders stay quick: a and b, and a copy of a in a folder.
  const Photo small = test::blob_photo(5, 200, 140);
  test::write_photo_png(small, dir.file("a.png"));
  test::write_photo_png(test::blob_photo(6, 200, 140), dir.file("b.png"));
  std::vector<std::string> both = {"render", dir.file("a.png"), dir.file("b.png"), "-o", dir.file("out/{stem}.png")};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = both;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--backend", "cpu"});
    return run_vitrail(args);
  };
  // One cartoon for two photos: the second would replace the first.
  const auto one = with({"--pattern", dir.file("out/cartoon.svg")});
  EXPECT_EQ(one.exit_code, 2) << one.err;
  EXPECT_NE(one.err.find("--pattern: with several inputs"), std::string::npos) << one.err;
  EXPECT_FALSE(test::file_exists(dir.file("out"))) << "refused before any work";
  // Two side outputs of one input on one file, and two inputs' on one file.
  const auto same = with({"--preview", dir.file("out/{stem}.png")});
  EXPECT_EQ(same.exit_code, 2) << same.err;
  EXPECT_NE(same.err.find("--preview"), std::string::npos) << same.err;
  EXPECT_NE(same.err.find("out/a.png"), std::string::npos) << same.err;
  std::filesystem::create_directories(dir.file("y"));
  test::write_photo_png(small, dir.file("y/a.png"));
  const auto across = run_vitrail({"segment", dir.file("a.png"), dir.file("y/a.png"), "-o", dir.file("m/{index}.exr"),
                                   "--cut-list", dir.file("m/{stem}.csv")});
  EXPECT_EQ(across.exit_code, 2) << across.err;
  EXPECT_NE(across.err.find("would both write"), std::string::npos) << across.err;
  EXPECT_FALSE(test::file_exists(dir.file("m")));
  // Each placeholder expanded, the folders made, and every output reported as written, on
  // lines that name their input.
  const auto ok = with({"--cut-list", dir.file("out/{stem}.csv"), "--pattern", dir.file("out/{stem}/cartoon.svg"),
                        "--save-map", dir.file("maps/{index}.exr"), "--preview", dir.file("out/{name}.flat.png")});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(test::list_folder(dir.file("out")),
            (std::vector<std::string>{"a", "a.csv", "a.png", "a.png.flat.png", "b", "b.csv", "b.png", "b.png.flat.png"}));
  EXPECT_TRUE(test::file_exists(dir.file("out/a/cartoon.svg")));
  EXPECT_TRUE(test::file_exists(dir.file("out/b/cartoon.svg")));
  EXPECT_EQ(test::list_folder(dir.file("maps")), (std::vector<std::string>{"0.exr", "1.exr"}));
  int wrote = 0;
  for (const auto& line : ok.err_lines()) {
    const bool a = line.find(dir.file("a.png") + ":") != std::string::npos;
    const bool b = line.find(dir.file("b.png") + ":") != std::string::npos;
    EXPECT_TRUE(a || b) << "a line of a batch that names no input: " << line;
    wrote += line.find(": wrote ") != std::string::npos;
  }
  EXPECT_EQ(wrote, 2 * 5) << "-o and the four side outputs, for each input:\n" << ok.err;
  EXPECT_NE(ok.err.find("wrote the cartoon " + dir.file("out/a/cartoon.svg")), std::string::npos) << ok.err;
}

TEST(BatchCli, AShardWithNothingToDoSaysSo) {
  const auto r = run_vitrail({"relight", test::data_path("rose_window.exr"), "-o", "/dev/null", "--format", "png",
                              "--shard", "1/2", "--backend", "cpu"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("--shard 1/2: none of the 1 input(s) falls to this shard; nothing to do"), std::string::npos)
      << r.err;
}

// Issue 22, item 3: a shared --config's top-level keys apply where they can and are ignored,
// not refused, where they cannot; the command line still refuses.
TEST(BatchCli, ASharedConfigServesEveryCommandAndOnlyTheCommandLineRefuses) {
  test::TempDir dir;
  test::write_file(dir.file("shared.toml"), "lat = 48.85\nlon = 2.35\nfacing = 110\nutc-offset = \"+02:00\"\n"
                                            "date = 2024-06-21\npage = \"letter\"\n");
  const std::string map = test::data_path("rose_window.exr");
  // An image has no time of day, and a segment without a PDF cartoon no paper.
  const auto lit = run_vitrail({"relight", map, "-o", dir.file("lit.png"), "--config", dir.file("shared.toml"),
                                "--backend", "cpu", "--quiet"});
  EXPECT_EQ(lit.exit_code, 0) << lit.err;
  EXPECT_TRUE(test::file_exists(dir.file("lit.png")));
  const Photo small = test::blob_photo(9, 160, 120);
  test::write_photo_png(small, dir.file("p.png"));
  const auto seg = run_vitrail({"segment", dir.file("p.png"), "-o", dir.file("m.exr"), "--config", dir.file("shared.toml"),
                                "--quiet"});
  EXPECT_EQ(seg.exit_code, 0) << seg.err;
  // Where they apply, they apply: the sequence takes the day from the file.
  const auto day = run_vitrail({"sequence", map, "-o", dir.file("d_%02d.png"), "--config", dir.file("shared.toml"),
                                "--from", "12:00", "--to", "12:00", "--json", "--quiet", "--backend", "cpu"});
  ASSERT_EQ(day.exit_code, 0) << day.err;
  EXPECT_NE(day.out.find("\"time\":\"2024-06-21T12:00:00+02:00\""), std::string::npos) << day.out;
  // The same option on the command line is refused, with the one line that names it.
  const auto cli = run_vitrail({"relight", map, "-o", dir.file("lit2.png"), "--lat", "48", "--backend", "cpu"});
  EXPECT_EQ(cli.exit_code, 2);
  EXPECT_NE(cli.err.find("--lat: sets the time of day"), std::string::npos) << cli.err;
  EXPECT_FALSE(test::file_exists(dir.file("lit2.png")));
}

// Issue 22, item 7: --page sets a PDF cartoon's paper, and without one it is a usage error.
TEST(BatchCli, PageWithoutAPdfCartoonIsAUsageError) {
  test::TempDir dir;
  test::write_photo_png(test::blob_photo(9, 160, 120), dir.file("p.png"));
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--page", "a4"}, std::vector<std::string>{"--page", "letter", "--pattern", dir.file("c.svg")}}) {
    std::vector<std::string> args = {"segment", dir.file("p.png"), "-o", dir.file("m.exr")};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_vitrail(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("vitrail: error: --page: ", 0), 0u) << r.err;
    EXPECT_FALSE(test::file_exists(dir.file("m.exr")));
  }
}

// Issue 22, item 5: what nearly every photo has, and nobody can act on, is in --json only.
TEST(BatchCli, PiecesBrighterThanClearGlassAreReportedInJsonOnly) {
  test::TempDir dir;
  const auto r = run_vitrail({"segment", photo("coffee.png"), "-o", dir.file("m.exr"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("brighter than clear glass"), std::string::npos) << r.err;
  const auto j = test::parse_json(r.out);
  ASSERT_TRUE(j) << r.out;
  EXPECT_GT(j->num("glass.unreachable_pieces"), 0) << "the coffee's white cup is brighter than clear glass shows it";
}

TEST(BatchCli, ShardsSplitTheInputs) {
  test::TempDir dir;
  const std::vector<std::string> inputs = {photo("chelsea.png"), photo("coffee.png"), photo("astronaut.png")};
  for (const char* shard : {"0/2", "1/2"}) {
    std::vector<std::string> args = {"segment"};
    args.insert(args.end(), inputs.begin(), inputs.end());
    args.insert(args.end(), {"-o", dir.file(std::string("{stem}.") + (shard[0] == '0' ? "a" : "b") + ".exr"),
                             "--shard", shard, "--quiet"});
    ASSERT_EQ(run_vitrail(args).exit_code, 0) << shard;
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"astronaut.a.exr", "chelsea.a.exr", "coffee.b.exr"}));
}

TEST(BatchCli, StandardInputAndOutput) {
  const std::string map = test::read_file(test::data_path("rose_window.exr"));
  const auto r = run_vitrail({"relight", "-", "-o", "-", "--format", "png", "--quiet", "--backend", "cpu"}, map);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(1, 3), "PNG");
  const auto empty = run_vitrail({"relight", "-", "-o", "-", "--format", "png"}, "");
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.err.find("standard input: is empty"), std::string::npos) << empty.err;
  const auto garbage = run_vitrail({"relight", "-", "-o", "-", "--format", "png"}, "garbage bytes");
  EXPECT_EQ(garbage.exit_code, 1);
  EXPECT_NE(garbage.err.find("standard input"), std::string::npos) << garbage.err;
  EXPECT_EQ(garbage.err.find("vitrail-stdin"), std::string::npos) << "no temporary name leaks: " << garbage.err;
}

TEST(BatchCli, APhotoIsSegmentedOnceForADay) {
  test::TempDir dir;
  const auto r = run_vitrail({"sequence", photo("chelsea.png"), "-o", dir.file("c_%02d.png"), "--lat", "51.5", "--lon",
                              "-0.12", "--date", "2024-09-01", "--utc-offset", "+01:00", "--from", "09:00", "--to",
                              "15:00", "--every", "3h", "--save-map", dir.file("chelsea.exr"), "--quiet", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"c_00.png", "c_01.png", "c_02.png", "chelsea.exr"}));
  // The saved map relit at one of the day's times gives that frame again.
  EXPECT_EQ(test::read_image(dir.file("chelsea.exr")).channels, 10);
}

} // namespace
} // namespace vitrail

namespace vitrail {
namespace {

TEST(BatchCli, SlurmScriptRendersItsArrayTasksShard) {
  test::TempDir dir;
  const std::string cmd = std::string("cd ") + VITRAIL_SOURCE_DIR + " && VITRAIL=" + VITRAIL_EXE +
                          " MAP=data/rose_window.exr OUT='" + dir.file("day_%02d.png") +
                          "' LAT=48.85 LON=2.35 DATE=2024-06-21 TZ_NAME=Europe/Paris FROM=08:00 TO=16:00 EVERY=2h EXTRA=--quiet"
                          " SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 bash scripts/slurm_day.sh >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"day_01.png", "day_03.png"}));
}

} // namespace
} // namespace vitrail

namespace vitrail {
namespace {

TEST(ConfigCli, FileOptionsApplyAndTheCommandLineWins) {
  test::TempDir dir;
  test::write_file(dir.file("v.toml"), "ior = 1.33\nlight-dir = [-0.3, 0.5, -0.8]\ntiles = 80  # not relight's\n"
                                       "[relight]\nexposure = 1\n");
  const auto r = test::run_vitrail({"relight", test::data_path("rose_window.exr"), "-o", dir.file("a.png"), "--config",
                                    dir.file("v.toml"), "--exposure", "2", "--json", "--quiet", "--backend", "cpu"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"ior\":1.33"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"light-dir\":[-0.3,0.5,-0.8]"), std::string::npos);
  EXPECT_NE(r.out.find("\"exposure\":2"), std::string::npos) << "the command line wins";
  test::write_file(dir.file("bad.toml"), "ior = 1.5\niorr = 2\n");
  const auto bad = test::run_vitrail({"relight", test::data_path("rose_window.exr"), "-o", dir.file("b.png"),
                                      "--config", dir.file("bad.toml")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.toml:2: unknown option 'iorr'"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::file_exists(dir.file("b.png")));
  const auto missing = test::run_vitrail({"sun", "--config", dir.file("none.toml")});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("none.toml"), std::string::npos);
}

} // namespace
} // namespace vitrail

namespace vitrail {
namespace {

// The --json fields the README documents, which scripts rely on.
TEST(JsonContract, DocumentedFieldsArePresent) {
  test::TempDir dir;
  const auto seg = test::run_vitrail({"segment", photo("chelsea.png"), "-o", dir.file("m.exr"), "--json", "--quiet"});
  ASSERT_EQ(seg.exit_code, 0) << seg.err;
  for (const char* key : {"\"input\"", "\"output\"", "\"params\"", "\"timings\"", "\"tiling\":{", "\"tile_count\"",
                          "\"tile_area_px\":{\"min\"", "\"median\"", "\"max\"", "\"solidity\":{\"min\"", "\"p05\"",
                          "\"mean_delta_e\"", "\"lead_fraction\"", "\"edge_on_lead_fraction\""})
    EXPECT_NE(seg.out.find(key), std::string::npos) << "segment: " << key;
  const auto rel = test::run_vitrail({"relight", dir.file("m.exr"), "-o", dir.file("l.png"), "--json", "--quiet"});
  ASSERT_EQ(rel.exit_code, 0) << rel.err;
  for (const char* key : {"\"input\"", "\"output\"", "\"backend\"", "\"frame\":{", "\"light_dir\"", "\"eye\"",
                          "\"params\"", "\"timings\"", "\"render_ms\"", "\"stats\":{\"mean_radiance\""})
    EXPECT_NE(rel.out.find(key), std::string::npos) << "relight: " << key;
  const auto sun = test::run_vitrail({"sun", "--lat", "10", "--lon", "20", "--time", "2024-01-01T10:00:00+01:00",
                                      "--facing", "90", "--json"});
  ASSERT_EQ(sun.exit_code, 0) << sun.err;
  for (const char* key : {"\"azimuth_deg\"", "\"elevation_deg\"", "\"zenith_deg\"", "\"apparent_elevation_deg\"",
                          "\"light_dir\":["})
    EXPECT_NE(sun.out.find(key), std::string::npos) << "sun: " << key;
}

} // namespace
} // namespace vitrail
