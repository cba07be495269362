// The browser window in a real browser: Debian's Chromium, headless, with WebGL2 on SwiftShader
// (ANGLE's CPU Vulkan; no GPU here).  The page is opened at fixed settings given as URL
// parameters; in test mode it reads its canvas back and writes it, its command line and
// any error into #vt-result, which --dump-dom prints.
//
// What is compared: the canvas against `vitrail relight --backend cpu` run with the command
// line that the page itself shows, on the map decoded from the page's own 8-bit textures
// (decode_page_map).  The quantisation of the textures is then the same on both sides, and
// what remains is float arithmetic: SwiftShader's exp2/log2/pow against the CPU's polynomials
// (their differences, around 1e-5 relative, move a value across a rounding boundary of the
// 8-bit code now and then), so at most 3% of the samples may differ by 1 (0.6-1.8% do), at
// most 0.01% by 2 (one sample in 115,200 does, under a sharp physical lobe), none by more.  Against the unquantised map, the textures' own error is measured too,
// and bounded loosely (docs in README, "The window in a browser").
#include "mapsource/map_source.hpp"
#include "support/json_reader.hpp"
#include "support/test_support.hpp"
#include "web/page_textures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace vitrail {
namespace {

using test::run_vitrail;

struct PageRun {
  std::string error;        // why the browser gave no result ("" when it did)
  test::JsonValue result;   // #vt-result
  std::string dom, stderr_text, netlog;
};

std::string unescape_html(std::string s) {
  const std::pair<const char*, const char*> entities[] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""},
                                                          {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + 1)) s.replace(p, std::string(from).size(), to);
  return s;
}

// Opens `page` in headless Chromium with a profile of its own in `dir` (nothing under $HOME)
// and the network log on, and waits for the page's test report.
PageRun open_page(const test::TempDir& dir, const std::string& page, const std::string& query) {
  PageRun run;
  const std::string chromium = VITRAIL_CHROMIUM;
  if (chromium.empty()) {
    run.error = "no chromium was found when the tests were configured (scripts/setup.sh installs it)";
    return run;
  }
  const std::string dom = dir.file("dom.html"), err = dir.file("chromium.log"), net = dir.file("netlog.json");
  // --dump-dom prints the page after its load event, whose handler draws the first frame and
  // writes the report before it returns.
  const std::string command = "timeout 180 '" + chromium +
                              "' --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
                              "--disable-background-networking --disable-component-update --no-first-run "
                              "--disable-sync --disable-default-apps --user-data-dir='" + dir.file("profile") +
                              "' --enable-logging=stderr --v=0 --log-net-log='" + net +
                              "' --dump-dom 'file://" + page + "?" + query + "' >'" + dom + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  run.dom = test::read_file(dom);
  run.stderr_text = test::read_file(err);
  run.netlog = test::read_file(net);
  if (status != 0) {
    run.error = "chromium failed (status " + std::to_string(status) + "): " + run.stderr_text.substr(0, 2000);
    return run;
  }
  const std::string open = "<pre id=\"vt-result\" hidden=\"\" data-done=\"1\">";
  const auto a = run.dom.find(open);
  if (a == std::string::npos) {
    run.error = "the page wrote no report; its message: " +
                run.dom.substr(run.dom.find("id=\"vt-message\""), 300);
    return run;
  }
  const auto b = run.dom.find("</pre>", a);
  std::string why;
  auto j = test::parse_json(unescape_html(run.dom.substr(a + open.size(), b - a - open.size())), &why);
  if (!j) {
    run.error = "the page's report is not JSON: " + why;
    return run;
  }
  run.result = std::move(*j);
  return run;
}

std::string decode_base64(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  unsigned acc = 0;
  int bits = 0;
  for (char c : in) {
    const int v = value(c);
    if (v < 0) continue;
    acc = (acc << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

// The arguments of the page's command line (it quotes with '...' only where it must).
std::vector<std::string> split_command(const std::string& line) {
  std::vector<std::string> args;
  std::istringstream in(line);
  std::string word;
  while (in >> word) {
    if (word.size() >= 2 && word.front() == '\'' && word.back() == '\'') word = word.substr(1, word.size() - 2);
    args.push_back(word);
  }
  return args;
}

// The network requests the page made: requests in the net log whose initiator is the page (a
// file:// page's origin is "null"), not the browser itself ("not an origin"), for anything
// but the page's own file, data: and blob: URLs.
std::vector<std::string> page_requests(const std::string& netlog) {
  std::vector<std::string> urls;
  auto log = test::parse_json(netlog);
  if (!log) return {"the net log cannot be read"};
  const test::JsonValue* events = log->at("events");
  if (!events) return {"the net log has no events"};
  for (const auto& e : events->items) {
    const std::string url = e.str("params.url");
    if (url.empty() || url.rfind("file:", 0) == 0 || url.rfind("data:", 0) == 0 || url.rfind("blob:", 0) == 0)
      continue;
    const test::JsonValue* initiator = e.at("params.initiator");
    if (initiator && initiator->string == "not an origin") continue;
    if (!initiator) continue; // bookkeeping events of a request, which its START_JOB event names
    urls.push_back(url);
  }
  return urls;
}

struct CodeDiff {
  int max = 0;
  double off_by_one = 0; // fraction of samples that differ at all
  double off_by_two = 0; // fraction of samples that differ by 2 or more
  double mean = 0;
};

CodeDiff compare_codes(const std::string& rgb, const test::Image& ref) {
  CodeDiff d;
  const std::size_t n = rgb.size();
  std::size_t differ = 0, differ2 = 0;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int a = static_cast<unsigned char>(rgb[i]);
    const int b = static_cast<int>(std::lround(ref.px[i] * 255.0f));
    const int k = std::abs(a - b);
    d.max = std::max(d.max, k);
    differ += k > 0;
    differ2 += k > 1;
    sum += k;
  }
  d.off_by_one = n ? static_cast<double>(differ) / static_cast<double>(n) : 0;
  d.off_by_two = n ? static_cast<double>(differ2) / static_cast<double>(n) : 0;
  d.mean = n ? sum / static_cast<double>(n) : 0;
  return d;
}

// Writes the map the page's textures hold, decoded as its shader decodes them.
void write_page_map(const std::string& map_path, const std::string& out) {
  auto map = read_map_source(map_path, {});
  ASSERT_TRUE(map.ok()) << map.error().message;
  const MapSource seen = decode_page_map(quantise_for_page(*map, 2), *map);
  ASSERT_TRUE(write_map_source(seen, out, map->ref_thickness_mm.value_or(3.0), map->window_width_m.value_or(1.0), {}).ok());
}

void expect_clean(const PageRun& run) {
  const test::JsonValue* errors = run.result.at("errors");
  ASSERT_NE(errors, nullptr);
  for (const auto& e : errors->items) ADD_FAILURE() << "the page reported: " << e.string;
  // The page logs nothing when all is well: any console line is an error or a warning.
  std::istringstream lines(run.stderr_text);
  for (std::string line; std::getline(lines, line);)
    if (line.find(":CONSOLE") != std::string::npos) ADD_FAILURE() << "console: " << line;
  for (const auto& url : page_requests(run.netlog)) ADD_FAILURE() << "the page requested " << url;
}

// The tolerance between the canvas and the CPU on the same 8-bit map (see the top of the file).
void expect_float_close(const CodeDiff& d) {
  EXPECT_LE(d.max, 2);
  EXPECT_LE(d.off_by_two, 1e-4);
  EXPECT_LE(d.off_by_one, 0.03);
}

// Runs the page's own command line with --backend cpu on `input` and compares.
CodeDiff against_cpu(const test::TempDir& dir, const PageRun& run, const std::string& input, const std::string& name) {
  auto args = split_command(run.result.str("command"));
  EXPECT_GE(args.size(), 5u);
  EXPECT_EQ(args[0], "vitrail");
  args.erase(args.begin());
  args[1] = input;
  args[3] = dir.file(name);
  args.push_back("--backend");
  args.push_back("cpu");
  const auto r = run_vitrail(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const test::Image ref = test::read_image(dir.file(name));
  const std::string rgb = decode_base64(run.result.str("rgb"));
  EXPECT_EQ(rgb.size(), static_cast<std::size_t>(ref.width) * ref.height * 3);
  if (rgb.size() != ref.px.size()) return CodeDiff{255, 1, 255};
  return compare_codes(rgb, ref);
}

struct ParityCase {
  std::string map;   // the map source
  std::string query; // the page's settings
  std::string shown; // what its command line must say of them
  std::vector<std::string> options = {}; // given when the page is made, which its command line repeats
};

TEST(Browser, TheWindowInChromiumIsTheCpuBackEndsFrame) {
  test::TempDir dir;
  // Besides the shipped window, a map with every channel at work: paint, partial coverage,
  // tilted normals, thickness from 1 to 6 mm.
  ASSERT_TRUE(write_map_source(test::random_map(240, 160, 11), dir.file("random.exr"), 3.0, 0.6, {}).ok());
  const ParityCase cases[] = {
      {test::rose, "light=-0.35,0.5,-1&intensity=1.4&exposure=0.5&tonemap=reinhard&eye=0.12,-0.2,1.1",
       "--light-intensity 1.4 --eye 0.12,-0.2,1.1 --exposure 0.5 --tonemap reinhard"},
      {dir.file("random.exr"), "light=0.6,-0.2,-1&exposure=-0.5&tonemap=aces&paint=1",
       "--light-dir 0.507093,-0.169031,-0.845154 --light-color 1,1,1 --light-intensity 1 --eye 0,0,0.9 "
       "--exposure -0.5 --tonemap aces"},
      {dir.file("random.exr"), "light=0.1,0.1,-1&intensity=2&tonemap=none&paint=0", "--tonemap none --grisaille off"},
      // The physical model: the spectra of the page's palette, the slab, the lobe.
      {test::rose, "model=physical&light=0.3,0.2,-1&exposure=0.3&eye=-0.3,0.1,1.4",
       "relight " + test::rose + " -o frame.png --model physical --light-dir"},
      {dir.file("random.exr"), "model=physical&light=-0.2,0.6,-1&tonemap=aces&paint=0",
       "--exposure 0 --tonemap aces --grisaille off"},
      // Options the page has no control for travel in its command line.
      {test::rose, "light=0.1,0.3,-1", "--ior 1.6 --highlight-exponent 40 --ref-thickness 4 --window-width 0.8",
       {"--ior", "1.6", "--highlight-exponent", "40", "--ref-thickness", "4", "--window-width", "0.8"}},
      {dir.file("random.exr"), "model=physical&light=0.1,0.3,-1", "--diffusion 0.2",
       {"--diffusion", "0.2", "--light-spectrum", "blackbody", "--light-cct", "3200"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.map + "?" + c.query);
    const std::string page = dir.file("page.html");
    std::vector<std::string> args = {"relight", c.map, "-o", page};
    args.insert(args.end(), c.options.begin(), c.options.end());
    auto made = run_vitrail(args);
    ASSERT_EQ(made.exit_code, 0) << made.err;
    write_page_map(c.map, dir.file("seen.exr"));
    const PageRun run = open_page(dir, page, "test=1&" + c.query);
    ASSERT_EQ(run.error, "") << run.error;
    ASSERT_TRUE(run.result.at("ok") && run.result.at("ok")->boolean) << run.result.str("message");
    expect_clean(run);
    EXPECT_NE(run.result.str("command").find(c.shown), std::string::npos) << run.result.str("command");

    const CodeDiff same_map = against_cpu(dir, run, dir.file("seen.exr"), "cpu_seen.png");
    std::printf("page vs CPU on the page's map: max %d codes, %.3f%% of samples differ, %.4f%% by 2 or more, mean %.5f\n",
                same_map.max, 100 * same_map.off_by_one, 100 * same_map.off_by_two, same_map.mean);
    expect_float_close(same_map);

    // The textures' own error, for the README: what the page shows of the original map.
    const CodeDiff original = against_cpu(dir, run, c.map, "cpu_original.png");
    std::printf("page vs CPU on the original map: max %d codes, %.3f%% of samples differ, mean %.4f\n", original.max,
                100 * original.off_by_one, original.mean);
    EXPECT_LE(original.mean, 1.0);
  }
}

// Dragging on the window moves the light to where the pointer is: a drag to a quarter of the
// way across and down puts the light up and to the left, behind the glass, and the frame is
// the CPU's at that light.
TEST(Browser, DraggingTheWindowMovesTheLight) {
  test::TempDir dir;
  const std::string page = dir.file("rose.html");
  auto made = run_vitrail({"relight", test::rose, "-o", page});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  write_page_map(test::rose, dir.file("seen.exr"));
  const PageRun run = open_page(dir, page, "test=1&drag=0.25,0.25");
  ASSERT_EQ(run.error, "") << run.error;
  ASSERT_TRUE(run.result.at("ok") && run.result.at("ok")->boolean) << run.result.str("message");
  expect_clean(run);
  // u = -0.5, v = +0.5 on a square canvas: the light towards normalize(2u, 2v, -1).
  const double k = 1 / std::sqrt(3.0);
  char expected[96];
  std::snprintf(expected, sizeof expected, "--light-dir %.6g,%.6g,%.6g ", -k, k, -k);
  EXPECT_NE(run.result.str("command").find(expected), std::string::npos) << run.result.str("command");
  const CodeDiff d = against_cpu(dir, run, dir.file("seen.exr"), "cpu_seen.png");
  expect_float_close(d);

  // The arrow keys move it on from there: right by a tangent of 0.05, up by another.
  const PageRun keys = open_page(dir, page, "test=1&drag=0.25,0.25&keys=ArrowRight,ArrowUp");
  ASSERT_EQ(keys.error, "") << keys.error;
  ASSERT_TRUE(keys.result.at("ok") && keys.result.at("ok")->boolean) << keys.result.str("message");
  expect_clean(keys);
  const double n = std::sqrt(0.95 * 0.95 + 1.05 * 1.05 + 1);
  std::snprintf(expected, sizeof expected, "--light-dir %.6g,%.6g,%.6g ", -0.95 / n, 1.05 / n, -1 / n);
  EXPECT_NE(keys.result.str("command").find(expected), std::string::npos) << keys.result.str("command");
}

// The page's pool on the floor against the --floor file of the same frame: the page's is a
// preview (one direction, no penumbra from the sun's disc), so it must put the same light in
// the same place, not the same pixels.
TEST(Browser, TheFloorShowsThePoolTheFloorFileShows) {
  test::TempDir dir;
  const std::string page = dir.file("floor.html");
  auto made = run_vitrail({"relight", test::rose, "-o", page, "--floor", dir.file("unused.png"), "--floor-px", "400"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const PageRun run = open_page(dir, page, "test=1&light=0.2,0.7,-1&tonemap=none&exposure=1");
  ASSERT_EQ(run.error, "") << run.error;
  ASSERT_TRUE(run.result.at("ok") && run.result.at("ok")->boolean) << run.result.str("message");
  expect_clean(run);
  auto args = split_command(run.result.str("command"));
  args.erase(args.begin());
  args[3] = dir.file("window.png");
  for (const char* a : {"--floor", "", "--floor-px", "400", "--backend", "cpu"}) args.emplace_back(a);
  args[args.size() - 5] = dir.file("floor.png");
  const auto r = run_vitrail(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::Image ref = test::read_image(dir.file("floor.png"));
  const test::JsonValue* floor = run.result.at("floor");
  ASSERT_NE(floor, nullptr);
  ASSERT_EQ(floor->num("width"), ref.width);
  ASSERT_EQ(floor->num("height"), ref.height);
  const std::string rgb = decode_base64(floor->str("rgb"));
  ASSERT_EQ(rgb.size(), ref.px.size());
  // Linear light per pixel (the codes are sRGB, no tone map): its total and its centroid.
  auto linear = [](double code01) { return code01 <= 0.04045 ? code01 / 12.92 : std::pow((code01 + 0.055) / 1.055, 2.4); };
  double sum[2] = {0, 0}, cx[2] = {0, 0}, cy[2] = {0, 0};
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * ref.width + x) * 3 + c;
        const double v[2] = {linear(static_cast<unsigned char>(rgb[i]) / 255.0), linear(ref.px[i])};
        for (int k = 0; k < 2; ++k) {
          sum[k] += v[k];
          cx[k] += v[k] * x;
          cy[k] += v[k] * y;
        }
      }
  ASSERT_GT(sum[1], 0.0) << "the frame lights no floor";
  std::printf("floor: page/file light %.4f, centroid (%.2f, %.2f) against (%.2f, %.2f) px\n", sum[0] / sum[1],
              cx[0] / sum[0], cy[0] / sum[0], cx[1] / sum[1], cy[1] / sum[1]);
  EXPECT_NEAR(sum[0] / sum[1], 1.0, 0.03);
  EXPECT_NEAR(cx[0] / sum[0], cx[1] / sum[1], 1.0);
  EXPECT_NEAR(cy[0] / sum[0], cy[1] / sum[1], 1.0);
}

TEST(Browser, TheTimeOfDaySliderShowsTheSunsFrame) {
  test::TempDir dir;
  const std::string page = dir.file("day.html");
  auto made = run_vitrail({"relight", test::rose, "-o", page, "--lat", "48.85", "--lon", "2.35", "--date",
                           "2026-06-21", "--tz", "Europe/Paris", "--facing", "120", "--json"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  auto j = test::parse_json(made.out);
  ASSERT_TRUE(j);
  const test::JsonValue* frames = j->at("page.sun.frames");
  ASSERT_NE(frames, nullptr);
  std::size_t k = 0; // the morning frame at 09:30, when the sun is on this window's face
  while (k < frames->items.size() && frames->items[k].str("local_time") != "09:30") ++k;
  ASSERT_LT(k, frames->items.size());
  ASSERT_TRUE(frames->items[k].at("lit")->boolean);
  write_page_map(test::rose, dir.file("seen.exr"));

  // Each model lights the frame as `vitrail sequence` does: the paper's with the sun's colour,
  // the physical one with the sun's spectrum at that elevation (--light-spectrum sun).
  for (const std::string model : {"paper", "physical"}) {
    SCOPED_TRACE(model);
    const PageRun run = open_page(dir, page, "test=1&model=" + model + "&time=" + std::to_string(k));
    ASSERT_EQ(run.error, "") << run.error;
    ASSERT_TRUE(run.result.at("ok") && run.result.at("ok")->boolean) << run.result.str("message");
    expect_clean(run);
    if (model == "physical") {
      EXPECT_NE(run.result.str("command").find("--model physical --light-spectrum sun --light-dir"), std::string::npos)
          << run.result.str("command");
    }
    // The frame is the table's: its light direction, and (paper) the sun's colour.
    const auto printed = split_command(run.result.str("command"));
    auto value_of = [&](const std::string& option) {
      std::vector<double> v;
      for (std::size_t i = 0; i + 1 < printed.size(); ++i)
        if (printed[i] == option) {
          std::stringstream in(printed[i + 1]);
          for (std::string x; std::getline(in, x, ',');) v.push_back(std::stod(x));
        }
      return v;
    };
    const test::JsonValue& f = frames->items[k];
    const auto dir_printed = value_of("--light-dir"), colour = value_of("--light-color");
    const auto dir_table = f.nums("light_dir"), colour_table = f.nums("color");
    ASSERT_EQ(dir_printed.size(), 3u);
    ASSERT_EQ(colour.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(dir_printed[static_cast<std::size_t>(c)], dir_table[static_cast<std::size_t>(c)], 1e-5);
      EXPECT_NEAR(colour[static_cast<std::size_t>(c)], model == "paper" ? colour_table[static_cast<std::size_t>(c)] : 1.0,
                  1e-5);
    }
    const CodeDiff d = against_cpu(dir, run, dir.file("seen.exr"), "cpu_seen.png");
    std::printf("09:30 frame (%s), page vs CPU: max %d codes, %.4f%% differ\n", model.c_str(), d.max,
                100 * d.off_by_one);
    expect_float_close(d);
  }
}

// A map larger than any browser's WebGL2 can hold: the page says so, visibly, and reports it.
TEST(Browser, AMapTheBrowserCannotHoldFailsWithAClearMessage) {
  test::TempDir dir;
  const MapSource wide = make_blank_map(65536, 2);
  ASSERT_TRUE(write_map_source(wide, dir.file("wide.exr"), 3.0, 1.0, {}).ok());
  auto made = run_vitrail({"relight", dir.file("wide.exr"), "-o", dir.file("wide.html")});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const PageRun run = open_page(dir, dir.file("wide.html"), "test=1");
  ASSERT_EQ(run.error, "") << run.error;
  ASSERT_NE(run.result.at("ok"), nullptr);
  EXPECT_FALSE(run.result.at("ok")->boolean);
  const std::string message = run.result.str("message");
  EXPECT_NE(message.find("This window is 65536 x 2 pixels, but this browser's WebGL2 holds at most"), std::string::npos)
      << message;
  // Shown on the page, as an error, not left blank.
  EXPECT_NE(run.dom.find("<p id=\"vt-message\" role=\"status\" class=\"vt-error\">This window is 65536 x 2"),
            std::string::npos);
}

} // namespace
} // namespace vitrail
