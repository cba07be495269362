// Issue 12: the cartoon (design.md §9).  The pattern, the cut list and the map come from one
// geometry, so they must agree: the SVG's pieces are the map's tiles, each cut piece lies
// between the glass the map shows and that glass plus its share of the map's lead, and the
// SVG's lead, rasterised by librsvg, lies on the map's lead.  The PDF prints at 1:1 on the
// pages it says.  And a hostile photo or option leaves none of the files.
#include "mapsource/map_source.hpp"
#include "support/json_reader.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <set>
#include <sstream>

using namespace vitrail;
using namespace vitrail::test;

namespace {

std::string shipped(const char* name) { return data_path(std::string("photos/") + name); }

MapSource read_map(const std::string& path) {
  auto m = read_map_source(path, MapReadOptions{});
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().what());
  return m.ok() ? std::move(*m) : MapSource{};
}

// The output of a shell command, and its exit status.
std::string shell(const std::string& cmd, int* status = nullptr) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = ::pclose(p);
  if (status) *status = st;
  return out;
}

struct CutRow {
  double area = 0, perimeter = 0, min_width = 0;
};

std::map<int, CutRow> read_cut_list(const std::string& path, std::string* header) {
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, *header);
  std::map<int, CutRow> rows;
  while (std::getline(in, line)) {
    // piece,glass,colour,area_mm2,perimeter_mm,width_mm,height_mm,min_width_mm (no quoted
    // names in the cathedral palette)
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (f.size() != 8) {
      ADD_FAILURE() << "row with " << f.size() << " fields: " << line;
      continue;
    }
    rows[std::stoi(f[0])] = {std::stod(f[3]), std::stod(f[4]), std::stod(f[7])};
  }
  return rows;
}

} // namespace

// One segment run that the three agreement tests read (a named class: GoogleTest derives
// each test from it, and a unity build warns of bases in an anonymous namespace).
class Cartoon : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir = new TempDir;
    result = new RunResult(run_vitrail({"segment", shipped("chelsea.png"), "-o", dir->file("m.exr"), "--window-width",
                                        "0.6", "--pattern", dir->file("c.svg"), "--cut-list", dir->file("c.csv"),
                                        "--json", "--quiet"}));
  }
  static void TearDownTestSuite() {
    delete result;
    delete dir;
  }
  static TempDir* dir;
  static RunResult* result;
};
TempDir* Cartoon::dir = nullptr;
RunResult* Cartoon::result = nullptr;


TEST_F(Cartoon, SvgPiecesAndCutListRowsAreTheMapsTiles) {
  ASSERT_EQ(result->exit_code, 0) << result->err;
  const MapSource m = read_map(dir->file("m.exr"));
  ASSERT_GT(m.width(), 0);
  std::set<int> tiles;
  const float* tile = m.planes.plane(ch_tile);
  for (std::size_t i = 0; i < m.planes.pixels(); ++i)
    if (tile[i] > 0) tiles.insert(static_cast<int>(tile[i]));

  const std::string svg = read_file(dir->file("c.svg"));
  // The root: the window's width in millimetres, a viewBox in millimetres from the top left.
  EXPECT_NE(svg.find("width=\"600mm\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 600 "), std::string::npos);
  for (const char* group : {"<g id=\"pieces\"", "<g id=\"lead\"", "<g id=\"numbers\"", "<g id=\"key\""})
    EXPECT_NE(svg.find(group), std::string::npos) << group;
  std::set<int> pieces;
  const std::regex id("id=\"piece-([0-9]+)\"");
  int paths = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id); it != std::sregex_iterator(); ++it, ++paths)
    pieces.insert(std::stoi((*it)[1]));
  EXPECT_EQ(paths, static_cast<int>(pieces.size())) << "a piece id is repeated";
  EXPECT_EQ(pieces, tiles);

  std::string header;
  const auto rows = read_cut_list(dir->file("c.csv"), &header);
  EXPECT_EQ(header, "piece,glass,colour,area_mm2,perimeter_mm,width_mm,height_mm,min_width_mm");
  std::set<int> listed;
  for (const auto& [k, row] : rows) listed.insert(k);
  EXPECT_EQ(listed, tiles);

  const auto j = parse_json(result->out);
  ASSERT_TRUE(j) << result->out;
  EXPECT_EQ(j->num("pattern.pieces"), static_cast<double>(tiles.size()));
  // At least the frame, and more than the frame.
  EXPECT_GT(j->num("pattern.lead_length_m"), 2 * (0.6 + 0.6 * m.height() / m.width()));
  EXPECT_GT(j->num("pattern.solder_joints"), static_cast<double>(tiles.size()));
  const JsonValue* warnings = j->at("pattern.warnings");
  ASSERT_TRUE(warnings && warnings->kind == JsonValue::Kind::array);
  const JsonValue* glass = j->at("pattern.glass");
  ASSERT_TRUE(glass && glass->kind == JsonValue::Kind::array);
  double glass_pieces = 0;
  for (const JsonValue& g : glass->items) glass_pieces += g.num("pieces");
  EXPECT_EQ(glass_pieces, static_cast<double>(tiles.size()));
  EXPECT_GT(j->num("pattern.smallest_piece.area_mm2"), 0);
  EXPECT_GT(j->num("pattern.narrowest_piece.min_width_mm"), 0);
}

// Issue 11, item 4: the glazier orders came by width: the JSON lists each width's length
// (they add up to the lead), the border came and the outlines are wider than the inside's,
// and the SVG strokes each of those paths at its own width.
TEST_F(Cartoon, EachWidthOfCameIsListedAndDrawnAtItsWidth) {
  ASSERT_EQ(result->exit_code, 0) << result->err;
  const auto j = parse_json(result->out);
  ASSERT_TRUE(j) << result->out;
  const JsonValue* cames = j->at("pattern.cames");
  ASSERT_TRUE(cames && cames->kind == JsonValue::Kind::array);
  std::map<std::string, double> face, length;
  double total = 0;
  for (const JsonValue& c : cames->items) {
    face[c.str("use")] = c.num("face_mm"), length[c.str("use")] = c.num("length_m");
    total += c.num("length_m");
  }
  EXPECT_NEAR(total, j->num("pattern.lead_length_m"), 1e-6 * total);
  ASSERT_TRUE(face.count("inside") && face.count("border") && face.count("outline")) << result->out;
  EXPECT_NEAR(face["inside"], j->num("pattern.face_mm"), 1e-9);
  EXPECT_NEAR(face["outline"], 1.5 * face["inside"], 1e-6) << "--outline-lead's default";
  EXPECT_NEAR(face["border"], 1.6 * face["inside"], 1e-6) << "--frame-lead's default";
  // The border is the frame's four sides, half a border came in (0.6 m wide).
  const double w = 0.6, h = j->num("pattern.height_mm") / 1000;
  const double in = face["border"] / 1000;
  EXPECT_NEAR(length["border"], 2 * (w - in) + 2 * (h - in), 1e-6);
  EXPECT_GT(length["outline"], 0.02 * length["inside"]);
  EXPECT_LT(length["outline"], 0.5 * length["inside"]);
  EXPECT_NEAR(j->num("tiling.came.outline_length_fraction"), length["outline"] / (length["outline"] + length["inside"]), 1e-6);

  const std::string svg = read_file(dir->file("c.svg"));
  const auto lead = svg.find("<g id=\"lead\""), end = svg.find("</g>", lead);
  ASSERT_NE(lead, std::string::npos);
  std::map<double, int> strokes;
  const std::regex width("stroke-width=\"([0-9.]+)\"");
  const std::string group = svg.substr(lead, end - lead);
  for (auto it = std::sregex_iterator(group.begin(), group.end(), width); it != std::sregex_iterator(); ++it)
    ++strokes[std::round(std::stod((*it)[1]) * 100) / 100];
  for (const auto& [use, mm] : face)
    EXPECT_TRUE(strokes.count(std::round(mm * 100) / 100)) << use << " came of " << mm << " mm is not drawn";
  EXPECT_GE(strokes[std::round(face["border"] * 100) / 100], 4) << "the frame's sides, a curve between each two joints on them";
}

TEST_F(Cartoon, EachCutPieceLiesBetweenItsVisibleGlassAndThatPlusItsShareOfTheLead) {
  ASSERT_EQ(result->exit_code, 0) << result->err;
  const MapSource m = read_map(dir->file("m.exr"));
  const int W = m.width(), H = m.height();
  const double mm = 600.0 / W, mm2 = mm * mm;
  const float* tile = m.planes.plane(ch_tile);
  const float* a = m.planes.plane(ch_a);
  // Visible glass: the coverage of each piece's pixels.  Its share of the lead: what is not
  // glass of the pixels nearest to it (a Voronoi split of the lead among the pieces).
  cv::Mat1b glass(H, W);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) glass(y, x) = tile[static_cast<std::size_t>(y) * W + x] > 0 ? 0 : 255;
  cv::Mat1f dist;
  cv::Mat1i nearest;
  cv::distanceTransform(glass, dist, nearest, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::map<int, int> tile_of_label; // distanceTransform numbers the zero (glass) pixels
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (glass(y, x) == 0) tile_of_label[nearest(y, x)] = static_cast<int>(tile[static_cast<std::size_t>(y) * W + x]);
  std::map<int, double> visible, share;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + x;
      const int t = glass(y, x) == 0 ? static_cast<int>(tile[i]) : tile_of_label[nearest(y, x)];
      visible[t] += a[i] * mm2;
      share[t] += (1.0 - a[i]) * mm2;
    }
  std::string header;
  const auto rows = read_cut_list(dir->file("c.csv"), &header);
  ASSERT_FALSE(rows.empty());
  int outside = 0;
  for (const auto& [k, row] : rows) {
    // A third of a pixel along the outline: the map's anti-aliased edge against exact area.
    const double tol = row.perimeter * mm / 3 + 2 * mm2;
    const bool ok = row.area >= visible[k] - tol && row.area <= visible[k] + share[k] + tol;
    if (!ok) {
      ++outside;
      ADD_FAILURE() << "piece " << k << ": cut " << row.area << " mm2, visible " << visible[k] << ", lead share "
                    << share[k];
    }
  }
  EXPECT_EQ(outside, 0);
}

TEST_F(Cartoon, SvgLeadRasterisedByLibrsvgLiesOnTheMapsLead) {
  ASSERT_EQ(result->exit_code, 0) << result->err;
  const MapSource m = read_map(dir->file("m.exr"));
  const int W = m.width(), H = m.height();
  // The lead group alone, opaque, over the window only (the key is cut off).
  std::string svg = read_file(dir->file("c.svg"));
  auto drop_group = [&](const std::string& id) {
    const auto a = svg.find("<g id=\"" + id + "\"");
    ASSERT_NE(a, std::string::npos) << id;
    const auto b = svg.find("</g>", a);
    svg.erase(a, b + 4 - a);
  };
  drop_group("pieces");
  drop_group("numbers");
  drop_group("key");
  svg = std::regex_replace(svg, std::regex("stroke-opacity=\"[0-9.]+\""), "stroke-opacity=\"1\"");
  const double height_mm = 600.0 * H / W;
  svg = std::regex_replace(svg, std::regex("height=\"[0-9.]+mm\" viewBox=\"0 0 600 [0-9.]+\""),
                           "height=\"" + std::to_string(height_mm) + "mm\" viewBox=\"0 0 600 " + std::to_string(height_mm) + "\"");
  write_file(dir->file("lead.svg"), svg);
  int status = 0;
  shell("rsvg-convert -w " + std::to_string(W) + " -h " + std::to_string(H) + " " + dir->file("lead.svg") + " -o " +
            dir->file("lead.png") + " 2>&1",
        &status);
  ASSERT_EQ(status, 0) << "rsvg-convert (librsvg2-bin) failed";
  const Image lead = read_image(dir->file("lead.png"));
  ASSERT_EQ(lead.width, W);
  ASSERT_EQ(lead.height, H);
  ASSERT_EQ(lead.channels, 4);
  const float* a = m.planes.plane(ch_a);
  long map_lead = 0, covered = 0, svg_lead = 0, on_map_lead = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float cov = a[static_cast<std::size_t>(y) * W + x];
      const float alpha = lead.at(x, y, 3);
      if (cov == 0.0f) map_lead += 1, covered += alpha > 0.25f;
      if (alpha > 0.75f) svg_lead += 1, on_map_lead += cov < 1.0f;
    }
  ASSERT_GT(map_lead, 0);
  EXPECT_GT(static_cast<double>(covered) / static_cast<double>(map_lead), 0.98) << covered << " of " << map_lead;
  EXPECT_GT(static_cast<double>(on_map_lead) / static_cast<double>(svg_lead), 0.98) << on_map_lead << " of " << svg_lead;
}

TEST(CartoonPdf, PopplerReadsThePagesAtTheirSize) {
  TempDir d;
  for (const auto& [page, size] : {std::pair<const char*, const char*>{"a4", "595.276 x 841.89 pts (A4)"},
                                   std::pair<const char*, const char*>{"letter", "612 x 792 pts (letter)"}}) {
    const std::string pdf = d.file(std::string("c-") + page + ".pdf");
    auto r = run_vitrail({"segment", shipped("chelsea.png"), "-o", d.file("m.exr"), "--window-width", "0.6", "--pattern",
                          pdf, "--page", page, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    int status = 0;
    const std::string info = shell("pdfinfo " + pdf + " 2>&1", &status);
    ASSERT_EQ(status, 0) << info;
    std::smatch got;
    ASSERT_TRUE(std::regex_search(info, got, std::regex("Page size: +([^\n]+)"))) << info;
    EXPECT_EQ(got[1].str(), size);
    // 600 x 399 mm over the printable area (page less 12 mm margins), stepping by it less
    // the 10 mm overlap, and one page for the key.
    const double pw = (std::string(page) == "a4" ? 210.0 : 215.9) - 24, ph = (std::string(page) == "a4" ? 297.0 : 279.4) - 24;
    const double height_mm = 600.0 * 300 / 451;
    const int cols = 1 + static_cast<int>(std::ceil((600 - pw) / (pw - 10)));
    const int rows = 1 + static_cast<int>(std::ceil((height_mm - ph) / (ph - 10)));
    ASSERT_TRUE(std::regex_search(info, got, std::regex("Pages: +([0-9]+)"))) << info;
    EXPECT_EQ(std::stoi(got[1].str()), cols * rows + 1) << info;
    const std::string text = shell("pdftotext -f 1 -l 1 " + pdf + " - 2>&1");
    EXPECT_NE(text.find("25 mm"), std::string::npos) << "the check square's label";
    EXPECT_NE(text.find("Print at 100%"), std::string::npos);
  }
}

// Issue 17, item 4: printed, the page is true to size.  Poppler rasterises the first page at
// 300 dpi: the 25 mm check square measures 295 px (25 / 25.4 * 300) between its strokes' centres,
// and a piece's cut line on the page lies where the SVG's path for it says, within 0.5 mm.
TEST(CartoonPdf, TheCheckSquareAndAPiecesCutLineAreTrueToSizeOnThePrintedPage) {
  TempDir d;
  // 150 mm wide: the whole window on the first A4 page, its top left at the 12 mm margins; a
  // fine came (1.2 mm) keeps pieces enough for a long cut line.
  for (const char* file : {"c.pdf", "c.svg"}) {
    auto r = run_vitrail({"segment", shipped("chelsea.png"), "-o", d.file("m.exr"), "--window-width", "0.15", "--lead-mm",
                          "1.2", "--pattern", d.file(file), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  int status = 0;
  const std::string out = shell("pdftoppm -r 300 -f 1 -l 1 -gray -png " + d.file("c.pdf") + " " + d.file("page") + " 2>&1", &status);
  ASSERT_EQ(status, 0) << "pdftoppm (poppler-utils): " << out;
  const Image page = read_image(d.file("page-1.png"));
  ASSERT_NEAR(page.width, 2480, 1) << "A4 at 300 dpi";
  ASSERT_NEAR(page.height, 3508, 1);
  const double px_per_mm = 300 / 25.4;
  auto grey = [&](int x, int y) { return page.at(std::clamp(x, 0, page.width - 1), std::clamp(y, 0, page.height - 1), 0); };

  // The check square, somewhere in the printable area's lower left 60 x 48 mm (above the
  // footer's line of text): the columns and rows that are dark for more than 20 mm are its sides.
  const int x0 = 0, x1 = static_cast<int>(60 * px_per_mm), y0 = page.height - static_cast<int>(60 * px_per_mm);
  const int y1 = page.height - static_cast<int>(12 * px_per_mm);
  auto side_centres = [&](bool columns) {
    std::vector<double> runs; // centres of runs of long dark lines
    const int n = columns ? x1 - x0 : y1 - y0;
    double sum = 0;
    int len = 0;
    for (int i = 0; i <= n; ++i) {
      int dark = 0;
      if (i < n)
        for (int j = 0; j < (columns ? y1 - y0 : x1 - x0); ++j)
          dark += (columns ? grey(x0 + i, y0 + j) : grey(x0 + j, y0 + i)) < 0.5f;
      if (i < n && dark > 20 * px_per_mm) {
        sum += i, ++len;
      } else if (len > 0) {
        runs.push_back(sum / len);
        sum = 0, len = 0;
      }
    }
    return runs;
  };
  const std::vector<double> cols = side_centres(true), rows = side_centres(false);
  ASSERT_EQ(cols.size(), 2u) << "the square's left and right sides";
  ASSERT_EQ(rows.size(), 2u) << "the square's top and bottom";
  EXPECT_NEAR(cols[1] - cols[0], 295, 3);
  EXPECT_NEAR(rows[1] - rows[0], 295, 3);

  // The largest piece's cut line: each point of the SVG's path (mm in the window, 12 mm from
  // the page's corner) against the darkest pixel along its normal, within 1 mm either side
  // (the neighbour's cut line is the heart away, 1.6 mm).
  const std::string svg = read_file(d.file("c.svg"));
  const std::regex path_re("<path id=\"piece-([0-9]+)\"[^>]* d=\"M([^Z\"]*) Z");
  std::vector<std::pair<double, double>> best;
  double best_area = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path_re); it != std::sregex_iterator(); ++it) {
    std::vector<std::pair<double, double>> pts;
    std::string text = (*it)[2].str();
    std::replace(text.begin(), text.end(), 'L', ' ');
    std::istringstream in(text);
    std::string xy;
    while (in >> xy) pts.push_back({std::stod(xy.substr(0, xy.find(','))), std::stod(xy.substr(xy.find(',') + 1))});
    double a = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto& p = pts[k];
      const auto& q = pts[(k + 1) % pts.size()];
      a += p.first * q.second - q.first * p.second;
    }
    if (std::abs(a) > best_area) best_area = std::abs(a), best = pts;
  }
  ASSERT_GT(best.size(), 8u);
  std::vector<double> off;
  for (std::size_t k = 0; k < best.size(); ++k) {
    const auto& a = best[k];
    const auto& b = best[(k + 1) % best.size()];
    const double len = std::hypot(b.first - a.first, b.second - a.second);
    if (len < 1.0) continue; // the points of long segments, whose normal is well defined
    const double nx = -(b.second - a.second) / len, ny = (b.first - a.first) / len;
    const double mx = (a.first + b.first) / 2, my = (a.second + b.second) / 2;
    double darkest = 2, at = 0;
    for (double t = -1.0; t <= 1.0; t += 0.02) {
      const double g = grey(static_cast<int>((12 + mx + t * nx) * px_per_mm), static_cast<int>((12 + my + t * ny) * px_per_mm));
      if (g < darkest) darkest = g, at = t;
    }
    off.push_back(std::abs(at));
  }
  ASSERT_GT(off.size(), 5u);
  std::sort(off.begin(), off.end());
  EXPECT_LE(off[off.size() / 2], 0.25) << "the median distance of the printed cut line from the SVG's (mm)";
  EXPECT_LE(off.back(), 0.5) << "the farthest (mm)";
}

TEST(CartoonCli, HostilePhotoOrOptionLeavesNoneOfTheFiles) {
  TempDir d;
  write_file(d.file("bad.png"), std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, '\x01'));
  auto r = run_vitrail({"segment", d.file("bad.png"), "-o", d.file("m.exr"), "--pattern", d.file("c.svg"), "--cut-list",
                        d.file("c.csv")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.png"), std::string::npos) << r.err;
  for (const char* f : {"m.exr", "c.svg", "c.csv"}) EXPECT_FALSE(file_exists(d.file(f))) << f;
  EXPECT_EQ(d.entries().size(), 1u); // no temporary file left either

  // --pattern must name a format; the pattern and the cut list cannot be one file.
  r = run_vitrail({"segment", shipped("chelsea.png"), "-o", d.file("m.exr"), "--pattern", d.file("c.png")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pattern"), std::string::npos) << r.err;
  r = run_vitrail({"segment", shipped("chelsea.png"), "-o", d.file("m.exr"), "--pattern", d.file("c.svg"), "--cut-list",
                   d.file("c.svg")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--cut-list"), std::string::npos) << r.err;
  r = run_vitrail({"render", shipped("chelsea.png"), "-o", d.file("w.png"), "--cut-list", "-"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--cut-list"), std::string::npos) << r.err;
  EXPECT_EQ(d.entries().size(), 1u);
}

TEST(CartoonCli, RenderWritesTheCartoonWithTheLitWindow) {
  TempDir d;
  auto r = run_vitrail({"render", shipped("coffee.png"), "-o", d.file("w.png"), "--pattern", d.file("c.svg"), "--cut-list",
                        d.file("c.csv"), "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(d.file("w.png")));
  EXPECT_NE(read_file(d.file("c.svg")).find("id=\"piece-1\""), std::string::npos);
  const auto j = parse_json(r.out);
  ASSERT_TRUE(j) << r.out;
  EXPECT_GT(j->num("pattern.pieces"), 50);
}
