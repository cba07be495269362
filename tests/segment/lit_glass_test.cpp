// Glass chosen by its lit appearance (issue 11, docs/map-source.md): relit at relight's
// defaults each piece shows the colour the preview shows; a dark coloured region gets deep
// glass of its hue and only a neutral one neutral glass; and the default render is as
// luminous as the photo, on shipped and on synthetic photos.
#include "backend/backend.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "segment/colour.hpp"
#include "segment/segment.hpp"
#include "support/default_window.hpp"
#include "support/json_reader.hpp"
#include "support/synthetic_photos.hpp"
#include "support/test_support.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace vitrail {
namespace {

// The window relit at relight's defaults with `model`, linear.
LinearRGB relit_at_defaults(const MapSource& map, const std::string& model) {
  Params p = default_params();
  p.model.model = model;
  auto pm = prepare_for_model(p, map, 3.0, 1.0, 2);
  EXPECT_TRUE(pm.ok());
  const FrameGeometry g{map.width(), map.height(), 1.0, static_cast<double>(map.height()) / map.width()};
  auto mf = make_model_frame(p, g);
  EXPECT_TRUE(mf.ok()) << (mf.ok() ? "" : mf.error().what());
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(cpu->load(*pm).ok());
  LinearRGB out;
  EXPECT_TRUE(render_model(*cpu, *mf, out).ok());
  return out;
}

// Each piece's glass (full coverage, its four neighbours the same piece), mean of `img` there.
// All of it, not a deeper interior: the solve matches the mean over the whole piece, and the
// physical model's light varies by a fifth along a long, thin piece, whose deeper interior is
// only its widest part.
std::map<int, std::array<double, 4>> piece_means(const MapSource& m, const LinearRGB& img) {
  std::map<int, std::array<double, 4>> out;
  const int W = m.width(), H = m.height();
  for (int y = 2; y < H - 2; ++y)
    for (int x = 2; x < W - 2; ++x) {
      const float t = m.planes.at(ch_tile, x, y);
      if (t == 0 || m.planes.at(ch_a, x, y) < 1) continue;
      bool inside = true;
      for (const auto& [dx, dy] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}})
        inside &= m.planes.at(ch_tile, x + dx, y + dy) == t && m.planes.at(ch_a, x + dx, y + dy) >= 1;
      if (!inside) continue;
      auto& s = out[static_cast<int>(t)];
      for (int c = 0; c < 3; ++c) s[c] += img.at(c, x, y);
      s[3] += 1;
    }
  return out;
}

class LitAppearance : public ::testing::TestWithParam<std::string> {};

TEST_P(LitAppearance, RelitAtTheDefaultsEachPieceShowsWhatThePreviewShows) {
  const std::string model = GetParam();
  Params p = default_params();
  p.segment.glass_variation = 0; // no texture: flat, even sheets
  p.segment.glass_for = model;
  for (const char* palette : {"cathedral", "heraldic", "photo"}) {
    p.segment.palette = palette;
    auto r = segment_photo(test::blob_photo(21, 360, 240), p, Log{}, false);
    ASSERT_TRUE(r.ok()) << r.error().what();
    EXPECT_EQ(r->glass.model, model);
    const LinearRGB lit = relit_at_defaults(r->map, model);
    // The preview, paint and all (the default --paint: the relit pieces carry it too).
    const auto previewed = piece_means(r->map, flat_window(r->map, r->shown));
    int compared = 0;
    double worst = 0;
    for (const auto& [t, s] : piece_means(r->map, lit)) {
      if (s[3] < 30) continue;
      const auto& w = previewed.at(t);
      const seg::Lab a = seg::linear_rgb_to_lab(w[0] / w[3], w[1] / w[3], w[2] / w[3]);
      const seg::Lab b = seg::linear_rgb_to_lab(s[0] / s[3], s[1] / s[3], s[2] / s[3]);
      worst = std::max(worst, seg::delta_e(a, b));
      ++compared;
    }
    EXPECT_GT(compared, 30) << palette;
    // Every piece shows what the preview shows to within a just-noticeable difference (the
    // solve averages over a sample of the piece's pixels; the physical model's pieces vary
    // more across the window, with its lobe).
    EXPECT_LT(worst, model == "paper" ? 1.5 : 2.5) << model << ", " << palette << ": " << r->glass.unreachable
                                                   << " of " << r->glass.pieces << " pieces darkened to be reachable";
    // The paper model at its defaults reaches nearly every colour of the palettes.
    if (model == "paper" && std::string(palette) != "photo") {
      EXPECT_LE(r->glass.unreachable, r->glass.pieces / 10) << palette;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, LitAppearance, ::testing::Values("paper", "physical"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

double hue_deg(double a, double b) {
  const double h = std::atan2(b, a) * 180 / 3.14159265358979323846;
  return h < 0 ? h + 360 : h;
}

TEST(GlassChoice, DarkColouredRegionsGetDeepGlassOfTheirHueNeutralOnesNeutral) {
  std::vector<test::DarkPatch> patches;
  const Photo photo = test::dark_photo(480, 320, &patches);
  auto r = segment_photo(photo, default_params(), Log{}, false);
  ASSERT_TRUE(r.ok()) << r.error().what();
  for (const auto& patch : patches) {
    // The piece that covers most of the patch (lead may cross a large patch).
    std::map<int, int> cover;
    for (int y = patch.y0; y < patch.y1; ++y)
      for (int x = patch.x0; x < patch.x1; ++x) ++cover[static_cast<int>(r->map.planes.at(ch_tile, x, y))];
    cover.erase(0);
    ASSERT_FALSE(cover.empty());
    const auto most = std::max_element(cover.begin(), cover.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const auto t = static_cast<std::size_t>(most->first);
    const auto& c = r->shown[t];
    const seg::Lab g = seg::linear_rgb_to_lab(c[0], c[1], c[2]);
    const double chroma = std::hypot(g.a, g.b), want_chroma = std::hypot(patch.a, patch.b);
    const std::string what = "patch L " + std::to_string(patch.L) + " a " + std::to_string(patch.a) + " b " +
                             std::to_string(patch.b) + ": glass L " + std::to_string(g.L) + " a " +
                             std::to_string(g.a) + " b " + std::to_string(g.b);
    EXPECT_NEAR(g.L, patch.L, 12) << what << " (density from the sheet's thickness)";
    if (want_chroma < 1) {
      EXPECT_LT(chroma, 6) << what << ": a neutral region is neutral glass";
      continue;
    }
    EXPECT_GE(chroma, 6) << what << ": never black or grey glass for a coloured region";
    double dh = std::fabs(hue_deg(g.a, g.b) - hue_deg(patch.a, patch.b));
    dh = std::min(dh, 360 - dh);
    EXPECT_LT(dh, 35) << what;
  }
}

// The default render against its photo (tests/support/default_window).
void expect_luminous(const std::string& photo_path, const std::string& what) {
  test::TempDir dir;
  const test::DefaultWindow w = test::render_at_defaults(photo_path, dir);
  ASSERT_TRUE(w.ok) << w.error;
  test::expect_true_and_luminous(w, what);
  EXPECT_EQ(w.json.str("glass.for"), "paper");
  EXPECT_GE(w.json.num("glass.unreachable_pieces"), 0);
}

class DefaultRender : public ::testing::TestWithParam<const char*> {};
TEST_P(DefaultRender, IsAsLuminousAsThePhoto) {
  expect_luminous(test::data_path(std::string("photos/") + GetParam()), GetParam());
}
INSTANTIATE_TEST_SUITE_P(Shipped, DefaultRender,
                         ::testing::Values("astronaut.png", "chelsea.png", "coffee.png", "rocket.jpg"));

TEST(DefaultRender, IsAsLuminousAsSyntheticPhotos) {
  test::TempDir dir;
  test::write_photo_png(test::blob_photo(31, 420, 300), dir.file("blobs.png"));
  expect_luminous(dir.file("blobs.png"), "synthetic blobs");
  test::write_photo_png(test::dark_photo(420, 300), dir.file("dark.png"));
  expect_luminous(dir.file("dark.png"), "synthetic dark scene");
}

TEST(GlassFor, SegmentChoosesForItsOptionRenderForItsModel) {
  test::TempDir dir;
  const std::string photo = test::data_path("photos/coffee.png");
  struct Case {
    std::vector<std::string> args;
    std::string want;
  } cases[] = {{{"segment", photo, "-o", dir.file("a.exr")}, "paper"},
               {{"segment", photo, "-o", dir.file("b.exr"), "--glass-for", "physical"}, "physical"},
               {{"render", photo, "-o", dir.file("c.png"), "--save-map", dir.file("c.exr"), "--model", "physical"},
                "physical"}};
  for (auto& c : cases) {
    c.args.insert(c.args.end(), {"--json", "--quiet"});
    const auto r = test::run_vitrail(c.args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = test::parse_json_lines(r.out);
    ASSERT_TRUE(j && j->size() == 1);
    EXPECT_EQ((*j)[0].str("glass.for"), c.want) << c.args[0];
    const std::string map = c.args[0] == "render" ? dir.file("c.exr") : c.args[3];
    EXPECT_EQ(test::read_attribute(map, "vitrail:glass_for"), c.want) << map;
  }
}

} // namespace
} // namespace vitrail
