// `relight/render -o FILE.html` as a user runs it: one self-contained file, the sun's day in
// it when a place and date are given, and the usage errors of what a page cannot show (or
// what only a page takes), each naming its option and writing nothing.
#include "support/json_reader.hpp"
#include "support/test_support.hpp"

#include "mapsource/map_source.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace vitrail {
namespace {

using test::rose;
using test::run_vitrail;

TEST(WindowPageCli, RelightWritesOneSelfContainedPage) {
  test::TempDir dir;
  const std::string out = dir.file("rose.html");
  const auto r = run_vitrail({"relight", rose, "-o", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = test::parse_json(r.out);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->str("format"), "html");
  EXPECT_EQ(j->str("backend"), "webgl2");
  EXPECT_EQ(j->num("width"), 512);
  const std::string page = test::read_file(out);
  EXPECT_EQ(static_cast<double>(page.size()), j->num("page.page_bytes"));
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  // Nothing to fetch, and a policy that forbids fetching anything.
  EXPECT_NE(page.find("content=\"default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                      "img-src data: blob:\""),
            std::string::npos);
  for (const char* s : {"http://", "https://", "<link", "@import", "url("})
    EXPECT_EQ(page.find(s), std::string::npos) << s;
  // The textures are the only sources, and they are in the page: glass, cover, normal, and
  // the physical model's palette index.
  int sources = 0;
  for (auto p = page.find("src=\""); p != std::string::npos; p = page.find("src=\"", p + 1), ++sources)
    EXPECT_EQ(page.compare(p, 27, "src=\"data:image/png;base64,"), 0) << page.substr(p, 40);
  EXPECT_EQ(sources, 4);
  // Every placeholder was filled.
  for (const char* p : {"@DATA@", "@GLASS@", "@COVER@", "@NORMAL@", "@SPECTRA@", "@TITLE@", "@GENERATOR@"})
    EXPECT_EQ(page.find(p), std::string::npos) << p;
  EXPECT_NE(page.find("<title>rose_window (vitrail)</title>"), std::string::npos);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"rose.html"}); // no temporary left
}

TEST(WindowPageCli, RenderWritesAPageWhoseCommandRelightsTheSavedMap) {
  test::TempDir dir;
  const auto r = run_vitrail({"render", test::data_path("photos/coffee.png"), "-o", dir.file("coffee.html"),
                              "--save-map", dir.file("coffee.exr"), "--floor", dir.file("floor.png"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(test::file_exists(dir.file("coffee.exr")));
  ASSERT_TRUE(test::file_exists(dir.file("floor.png")));
  const std::string page = test::read_file(dir.file("coffee.html"));
  EXPECT_NE(page.find("\"verb\":\"relight\",\"input\":\"" + dir.file("coffee.exr") + "\""), std::string::npos);
  EXPECT_NE(page.find("\"floor\":{\"size_px\":["), std::string::npos);
}

TEST(WindowPageCli, APlaceAndDayGiveTheSunsTable) {
  test::TempDir dir;
  const auto r = run_vitrail({"relight", rose, "-o", dir.file("day.html"), "--lat", "48.85", "--lon", "2.35",
                              "--date", "2026-06-21", "--tz", "Europe/Paris", "--facing", "135", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = test::parse_json(r.out);
  ASSERT_TRUE(j);
  const test::JsonValue* frames = j->at("page.sun.frames");
  ASSERT_NE(frames, nullptr);
  // Paris at midsummer: civil twilight from about 05:05 to 22:40 local, every 5 minutes.
  ASSERT_GT(frames->items.size(), 200u);
  ASSERT_LT(frames->items.size(), 230u);
  // Noon's light is what `vitrail sun` says for the same instant and facing.
  const test::JsonValue* noon = nullptr;
  for (const auto& f : frames->items)
    if (f.str("local_time") == "12:00") noon = &f;
  ASSERT_NE(noon, nullptr);
  const auto s = run_vitrail({"sun", "--lat", "48.85", "--lon", "2.35", "--time", "2026-06-21T12:00:00", "--tz",
                              "Europe/Paris", "--facing", "135", "--json"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  auto sun = test::parse_json(s.out);
  ASSERT_TRUE(sun);
  const auto a = noon->nums("light_dir"), b = sun->nums("light_dir");
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-6) << k;
  EXPECT_NEAR(noon->num("elevation_deg"), sun->num("apparent_elevation_deg"), 1e-6);
}

// Only relight's and render's -o write a page: elsewhere an .html output is a usage error
// that says so.
TEST(WindowPageCli, OnlyRelightAndRenderWriteAPage) {
  test::TempDir dir;
  const std::vector<std::vector<std::string>> runs = {
      {"sequence", rose, "-o", dir.file("f_%04d.html"), "--lat", "48", "--lon", "2", "--date", "2026-06-21", "--tz",
       "Europe/Paris"},
      {"segment", test::data_path("photos/coffee.png"), "-o", dir.file("m.exr"), "--preview", dir.file("p.html")},
  };
  for (const auto& args : runs) {
    const auto r = run_vitrail(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find("an .html file is an interactive window, which only relight's and render's -o write"),
              std::string::npos)
        << lines[0];
    EXPECT_TRUE(dir.entries().empty());
  }
}

struct BadPage {
  std::vector<std::string> args; // after relight ROSE -o OUT
  std::string out;               // the output's name
  std::string option;            // what the one line must name
};

TEST(WindowPageCli, WhatAPageCannotShowIsAUsageErrorThatWritesNothing) {
  const BadPage cases[] = {
      {{"--lat", "48"}, "a.png", "--lat"},
      {{"--facing", "90"}, "a.exr", "--facing"},
      {{"--date", "2026-06-21"}, "a.png", "--date"},
      {{"--sun-color", "off"}, "a.png", "--sun-color"},
      {{"--model", "physical", "--light-spectrum", "sun"}, "a.html", "--light-spectrum"},
      {{"--light-pos", "0,0,-2"}, "a.html", "--light-pos"},
      {{"--view-dir", "0,0,1"}, "a.html", "--view-dir"},
      {{"--format", "png"}, "a.html", "--format"},
      {{"--bit-depth", "16"}, "a.html", "--bit-depth"},
      {{"--lon", "2", "--date", "2026-06-21", "--tz", "Europe/Paris"}, "a.html", "--lat"},
      {{"--lat", "48", "--lon", "2", "--date", "2026-06-21"}, "a.html", "--tz"},
      {{"--scene", "scene.png"}, "a.html", "--scene"},
      {{"--floor", "floor.html"}, "a.html", "--floor"},
      // Polar night: no daylight at all to put on the slider.
      {{"--lat", "80", "--lon", "15", "--date", "2026-12-21", "--utc-offset", "+01:00"}, "a.html", "--date"},
  };
  for (const auto& c : cases) {
    test::TempDir dir;
    std::vector<std::string> args = {"relight", rose, "-o", dir.file(c.out)};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_vitrail(args);
    EXPECT_EQ(r.exit_code, 2) << c.option << ": " << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find(c.option), std::string::npos) << lines[0];
    EXPECT_TRUE(dir.entries().empty()) << c.option;
  }
}

} // namespace
} // namespace vitrail

namespace vitrail {
namespace {

// --grisaille off, which the page's paint switch prints: the painted map relit as if its paint
// were 0, in both models, and nothing else changed.
TEST(Grisaille, OffRelightsTheMapAsIfUnpainted) {
  test::TempDir dir;
  MapSource painted = test::random_map(64, 48, 5);
  ASSERT_TRUE(painted.has_paint);
  MapSource bare = painted;
  std::fill(bare.planes.plane(ch_paint), bare.planes.plane(ch_paint) + bare.planes.pixels(), 0.0f);
  ASSERT_TRUE(write_map_source(painted, dir.file("painted.exr"), 3.0, 1.0, {}).ok());
  ASSERT_TRUE(write_map_source(bare, dir.file("bare.exr"), 3.0, 1.0, {}).ok());
  for (const char* model : {"paper", "physical"}) {
    SCOPED_TRACE(model);
    const auto off = run_vitrail({"relight", dir.file("painted.exr"), "-o", dir.file("off.exr"), "--grisaille", "off",
                                  "--model", model, "--backend", "cpu"});
    const auto on = run_vitrail({"relight", dir.file("painted.exr"), "-o", dir.file("on.exr"), "--model", model,
                                 "--backend", "cpu"});
    const auto none = run_vitrail({"relight", dir.file("bare.exr"), "-o", dir.file("bare_lit.exr"), "--model", model,
                                   "--backend", "cpu"});
    ASSERT_EQ(off.exit_code, 0) << off.err;
    ASSERT_EQ(on.exit_code, 0) << on.err;
    ASSERT_EQ(none.exit_code, 0) << none.err;
    const test::Image a = test::read_image(dir.file("off.exr")), b = test::read_image(dir.file("bare_lit.exr")),
                      c = test::read_image(dir.file("on.exr"));
    EXPECT_EQ(a.px, b.px);
    // The paint stops light: with it on, the window is darker (never brighter) somewhere.
    double lost = 0;
    for (std::size_t i = 0; i < a.px.size(); ++i) {
      EXPECT_LE(c.px[i], a.px[i] + 1e-6f);
      lost += a.px[i] - c.px[i];
    }
    EXPECT_GT(lost, 1.0);
  }
}

} // namespace
} // namespace vitrail
