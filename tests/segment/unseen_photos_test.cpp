// Issue 11's targets on photos vitrail does not ship and was not tuned on: OpenCV's and
// scikit-image's sample photos, fetched from Debian's archive by scripts/fetch_unseen_photos.sh
// (this binary's ctest fixture) into VITRAIL_UNSEEN_DIR.  A face, a fish on a plain ground,
// fur, a building, a painting, fruit, a butterfly, a squirrel, a room, a star field, a machine,
// a retina and a stained tissue section, from 259x194 to 1411x1411.  Each is rendered at the
// defaults, and the window is judged against its photo by the tests' own measures
// (support/window_measures): the same bounds as the shipped photos' tests.  A missing photo
// fails: these are the project's judges, not optional extras.
#include "support/default_window.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#ifndef VITRAIL_UNSEEN_DIR
#error "VITRAIL_UNSEEN_DIR: where scripts/fetch_unseen_photos.sh puts the photos"
#endif

namespace vitrail {
namespace {

class UnseenPhoto : public ::testing::TestWithParam<const char*> {};

TEST_P(UnseenPhoto, MeetsTheWindowsTargetsAtTheDefaults) {
  const std::string name = GetParam();
  const std::string photo_path = std::string(VITRAIL_UNSEEN_DIR) + "/" + name;
  ASSERT_TRUE(std::filesystem::exists(photo_path))
      << photo_path << " is missing: run scripts/fetch_unseen_photos.sh " << VITRAIL_UNSEEN_DIR;
  test::TempDir dir;
  const test::DefaultWindow win = test::render_at_defaults(photo_path, dir);
  ASSERT_TRUE(win.ok) << win.error;
  const test::JsonValue& j = win.json;
  const MapSource& map = win.map;
  const test::RgbImage& photo = win.photo;
  const double lead_width = j.num("tiling.lead_width_px");
  ASSERT_GT(lead_width, 0);

  // Item 4: pieces follow the subject, and stay cuttable.
  const test::WindowMeasures w = test::measure_window(photo, map, 1.5 * lead_width);
  const double rho = test::detail_correlation(photo, map);
  EXPECT_GE(rho, 0.5) << name << ": pieces per block against the photo's detail";
  EXPECT_GE(w.solidity_p05, 0.6) << name;
  EXPECT_LE(w.lead_fraction, 0.15) << name;
  EXPECT_EQ(j.num("tiling.disconnected_tiles"), 0) << name << ": a piece in several parts";
  EXPECT_EQ(j.num("tiling.glass_specks"), 0) << name;
  const test::JsonValue* warnings = j.at("pattern.warnings");
  ASSERT_TRUE(warnings && warnings->kind == test::JsonValue::Kind::array);
  for (const test::JsonValue& warning : warnings->items) {
    const test::JsonValue* message = warning.at("message");
    ADD_FAILURE() << name << ": the cartoon warns: " << (message ? message->string : "?");
  }

  // Items 2 and 3: the preview true to the photo, the lit window as light and as true.
  test::expect_true_and_luminous(win, name);

  // Item 5: the grisaille.  A photo whose fine edges all lie on lead (the retina's vessels are
  // drawn in lead) has none left for the paint to trace: recall is not defined there, nor
  // precision where nothing is traced.
  const test::PaintMeasures p = test::measure_paint(photo, map, lead_width);
  EXPECT_GE(p.mean_paint, 0.01) << name;
  EXPECT_LE(p.mean_paint, 0.25) << name;
  if (p.far_edges > 0) {
    EXPECT_GE(p.edge_recall, 0.35) << name << ": fine edges traced (" << p.far_edges << " px)";
  }
  if (p.far_painted > 0) {
    EXPECT_GE(p.paint_precision, 0.5) << name << ": paint on the photo's edges";
  }

  std::printf("%s: %d pieces, rho %.2f, solidity p05 %.2f, lead %.3f; paint %.3f, recall %.2f, precision %.2f\n",
              name.c_str(), w.pieces, rho, w.solidity_p05, w.lead_fraction, p.mean_paint, p.edge_recall,
              p.paint_precision);
}

// Keep in step with scripts/fetch_unseen_photos.sh.
INSTANTIATE_TEST_SUITE_P(Debian, UnseenPhoto,
                         ::testing::Values("messi5.jpg", "HappyFish.jpg", "baboon.jpg", "squirrel_cls.jpg",
                                           "starry_night.jpg", "fruits.jpg", "butterfly.jpg", "building.jpg",
                                           "home.jpg", "hubble_deep_field.jpg", "motorcycle_left.png", "retina.jpg",
                                           "ihc.png"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           std::string s = i.param;
                           s = s.substr(0, s.find('.'));
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

} // namespace
} // namespace vitrail
