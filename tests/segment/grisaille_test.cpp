// Grisaille, the painted detail (issue 11 item 5, docs/segmentation.md): a pixel gives
// A (1 - P) C_final in every model and every term; the default paint meets its targets
// (coverage, and the photo's fine edges traced, and the paint on them), measured with the
// tests' own code; --paint 0 paints nothing; a face is one piece with its features painted.
#include "backend/backend.hpp"
#include "segment/grisaille.hpp"
#include "segment/window_plan.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "support/json_reader.hpp"
#include "support/synthetic_photos.hpp"
#include "support/test_support.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

namespace vitrail {
namespace {

// The window under the sun and the sky, with `model`, linear, on the CPU.
LinearRGB relit(const MapSource& map, const std::string& model) {
  Params p = default_params();
  p.model.model = model;
  p.light.sky = {0.3, 0.4, 0.6};
  auto pm = prepare_for_model(p, map, 3.0, 1.0, 2);
  EXPECT_TRUE(pm.ok());
  const FrameGeometry g{map.width(), map.height(), 1.0, static_cast<double>(map.height()) / map.width()};
  auto mf = make_model_frame(p, g);
  EXPECT_TRUE(mf.ok());
  auto cpu = make_cpu_backend(2);
  EXPECT_TRUE(cpu->load(*pm).ok());
  LinearRGB out;
  EXPECT_TRUE(render_model(*cpu, *mf, out).ok());
  return out;
}

class PaintInTheModel : public ::testing::TestWithParam<std::string> {};

TEST_P(PaintInTheModel, StopsItsShareOfTheLightAtEveryPixel) {
  MapSource painted = test::random_map(41, 29, 3);
  MapSource bare = painted;
  bare.has_paint = false;
  std::fill_n(bare.planes.plane(ch_paint), bare.planes.pixels(), 0.0f);
  const LinearRGB with = relit(painted, GetParam()), without = relit(bare, GetParam());
  int lit = 0;
  for (std::size_t i = 0; i < with.pixels(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double want = (1.0 - painted.planes.plane(ch_paint)[i]) * without.plane(c)[i];
      ASSERT_NEAR(with.plane(c)[i], want, 1e-5 * std::max(1e-3, want)) << "pixel " << i;
      lit += without.plane(c)[i] > 0;
    }
  EXPECT_GT(lit, static_cast<int>(with.pixels())) << "the scene lights the glass";
}
INSTANTIATE_TEST_SUITE_P(Models, PaintInTheModel, ::testing::Values("paper", "physical"),
                         [](const auto& param_info) { return param_info.param; });

struct Painted {
  MapSource map;
  test::JsonValue json;
};

Painted segment(const std::string& photo, std::vector<std::string> extra = {}) {
  test::TempDir dir;
  std::vector<std::string> args = {"segment", photo, "-o", dir.file("map.exr"), "--json", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = test::run_vitrail(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto map = read_map_source(dir.file("map.exr"), MapReadOptions{});
  EXPECT_TRUE(map.ok());
  const auto j = test::parse_json_lines(r.out);
  EXPECT_TRUE(j && j->size() == 1);
  return {map.ok() ? std::move(*map) : MapSource{}, j && !j->empty() ? (*j)[0] : test::JsonValue{}};
}

double lead_width_of(const Painted& p) { return p.json.num("tiling.lead_width_px"); }

void expect_targets(const std::string& photo_path, const std::string& what, double min_mean_paint = 0.01) {
  const Painted p = segment(photo_path);
  ASSERT_TRUE(p.map.has_paint) << what;
  const test::RgbImage photo = test::resized(test::read_rgb(photo_path), p.map.width(), p.map.height());
  const test::PaintMeasures m = test::measure_paint(photo, p.map, lead_width_of(p));
  EXPECT_GE(m.mean_paint, min_mean_paint) << what;
  EXPECT_LE(m.mean_paint, 0.25) << what;
  ASSERT_GT(m.far_edges, 0) << what << ": the photo has fine edges inside its pieces";
  EXPECT_GE(m.edge_recall, 0.35) << what << ": fine edges traced";
  // And the strong lines found by another rule than the painter's Canny of L* (issue 17, item
  // 5), where there are enough far from the lead to judge.
  if (m.far_other_edges >= 200) {
    EXPECT_GE(m.other_edge_recall, 0.35) << what << ": strong lines traced (" << m.far_other_edges << " px)";
  }
  ASSERT_GT(m.far_painted, 0) << what;
  EXPECT_GE(m.paint_precision, 0.5) << what << ": paint on the photo's edges, not at random";
  // --json reports the same quantities (its own code and CIELAB conversion, the same
  // definitions: Canny's hysteresis makes small differences in lightness move a few edges).
  EXPECT_NEAR(p.json.num("paint.mean_paint"), m.mean_paint, 0.01) << what;
  EXPECT_NEAR(p.json.num("paint.edge_recall"), m.edge_recall, 0.08) << what;
  EXPECT_NEAR(p.json.num("paint.paint_precision"), m.paint_precision, 0.08) << what;
  std::printf("%s: mean paint %.3f, recall %.3f (strong lines %.3f of %lld px), precision %.3f\n", what.c_str(),
              m.mean_paint, m.edge_recall, m.other_edge_recall, m.far_other_edges, m.paint_precision);
}

class DefaultPaint : public ::testing::TestWithParam<const char*> {};
TEST_P(DefaultPaint, MeetsItsTargets) { expect_targets(test::data_path(std::string("photos/") + GetParam()), GetParam()); }
INSTANTIATE_TEST_SUITE_P(Shipped, DefaultPaint,
                         ::testing::Values("astronaut.png", "chelsea.png", "coffee.png", "rocket.jpg"));

// A drawing no test has seen: large soft fields of colour with thin dark strokes inside them
// (curves, eyes, a mouth), detail too fine to be cut in lead, which the paint must trace.
TEST(DefaultPaint, MeetsItsTargetsOnASyntheticSketch) {
  test::TempDir dir;
  Photo photo = test::blob_photo(47, 480, 320);
  cv::Mat img(photo.height, photo.width, CV_8UC3, photo.rgb.data());
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> x(40, 440), y(40, 280), r(8, 30);
  for (int k = 0; k < 14; ++k) {
    const cv::Point c(x(rng), y(rng));
    cv::ellipse(img, c, cv::Size(r(rng), r(rng) / 2 + 3), 15.0 * k, 0, 300, cv::Scalar(40, 30, 30), 2, cv::LINE_AA);
    cv::circle(img, c, 3, cv::Scalar(25, 20, 20), cv::FILLED, cv::LINE_AA);
  }
  test::write_photo_png(photo, dir.file("sketch.png"));
  expect_targets(dir.file("sketch.png"), "synthetic sketch");
}

// A star field: small bright forms, each alone on a dark, even ground, too small to be
// pieces and shorter than the trace's texture limit (2% of the side).  A painter outlines
// each; the same forms packed close together are a texture, and stay untraced.
Photo star_field(int spacing, unsigned seed) {
  Photo photo;
  photo.width = 480, photo.height = 360;
  photo.rgb.assign(static_cast<std::size_t>(photo.width) * photo.height * 3, 0);
  cv::Mat img(photo.height, photo.width, CV_8UC3, photo.rgb.data());
  img.setTo(cv::Scalar(12, 10, 24));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> jitter(-spacing / 4, spacing / 4), radius(2, 3), tint(150, 255);
  for (int y = spacing; y < photo.height - spacing; y += spacing)
    for (int x = spacing; x < photo.width - spacing; x += spacing)
      cv::circle(img, cv::Point(x + jitter(rng), y + jitter(rng)), radius(rng), cv::Scalar(tint(rng), tint(rng), 230),
                 cv::FILLED, cv::LINE_AA);
  return photo;
}

TEST(DefaultPaint, OutlinesSmallFormsThatStandAloneButNotATexture) {
  test::TempDir dir;
  const Photo sparse = star_field(40, 3);
  test::write_photo_png(sparse, dir.file("stars.png"));
  // The stars' outlines are under 1% of so sparse a field: they are all traced (recall and
  // precision 1), and until the dark ground was cut in even sheets (issue 28, item 4) the
  // rest of the 1% was a matting wash over the small pieces round each star, whose lit part
  // was the star.
  expect_targets(dir.file("stars.png"), "a star field", 0.005);

  const Photo dense = star_field(16, 3);
  test::write_photo_png(dense, dir.file("grain.png"));
  const Painted p = segment(dir.file("grain.png"));
  const test::PaintMeasures m = test::measure_paint(test::resized(test::read_rgb(dir.file("grain.png")), p.map.width(),
                                                                  p.map.height()),
                                                    p.map, lead_width_of(p));
  ASSERT_GT(m.far_edges, 0);
  EXPECT_LT(m.edge_recall, 0.2) << "a grain of small forms, each with many neighbours, is not traced";
  std::printf("grain: mean paint %.3f, recall %.3f\n", m.mean_paint, m.edge_recall);
}

TEST(Paint, ZeroPaintsNothingAndTwoPaintsDarker) {
  const std::string photo = test::data_path("photos/coffee.png");
  const Painted none = segment(photo, {"--paint", "0"});
  EXPECT_FALSE(none.map.has_paint) << "no paint channel";
  EXPECT_EQ(none.json.num("paint.mean_paint"), 0.0);
  const Painted normal = segment(photo), strong = segment(photo, {"--paint", "2"});
  EXPECT_GT(strong.json.num("paint.mean_paint"), 1.3 * normal.json.num("paint.mean_paint"));
  // The tiling does not depend on the paint when there is no face to keep whole.
  EXPECT_EQ(none.json.num("tiling.tile_count"), normal.json.num("tiling.tile_count"));
}

// The astronaut's face (data/photos/astronaut.png): one piece from eye to eye, and the eyes
// and mouth painted, as a glass painter draws a face.
TEST(Paint, AFaceIsOnePieceWithItsFeaturesPainted) {
  const Painted p = segment(test::data_path("photos/astronaut.png"));
  ASSERT_GE(p.json.num("paint.faces"), 1) << "opencv-data's cascades find the face (scripts/setup.sh)";
  const MapSource& m = p.map;
  const float left = m.planes.at(ch_tile, 203, 103), right = m.planes.at(ch_tile, 248, 103);
  EXPECT_NE(left, 0.0f);
  EXPECT_EQ(left, right) << "no lead between the eyes";
  EXPECT_EQ(m.planes.at(ch_tile, 225, 150), left) << "the mouth is on the face's piece";
  auto most_paint = [&](int cx, int cy, int r) {
    float best = 0;
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x) best = std::max(best, m.planes.at(ch_paint, x, y));
    return best;
  };
  EXPECT_GE(most_paint(203, 103, 5), 0.6f) << "the left eye is drawn";
  EXPECT_GE(most_paint(248, 103, 5), 0.6f) << "the right eye is drawn";
  EXPECT_GE(most_paint(225, 145, 8), 0.6f) << "the mouth is drawn";
}

// A plan of one piece over a W x H working copy at full size (scale 1), far from any lead,
// for designing the paint alone.
seg::WindowPlan one_plain_piece(int W, int H) {
  seg::WindowPlan plan;
  plan.width = W, plan.height = H, plan.scale = 1, plan.lead_width = 6;
  plan.labels = cv::Mat1i(H, W, 1);
  plan.boundary = cv::Mat1f(H, W, 1000.0f);
  plan.pieces.resize(2);
  return plan;
}

// Issue 28, item 5: a trace line has a brush's weight.  A dark bar on a plain ground whose
// darkness swells from nothing at its ends to a strong contrast at its middle: its long
// edges are traced as open strokes.  Measured on the paint itself, not on the weights: the
// stroke's width across its upper edge (the rows of a column painted at least half as dark as
// the column's darkest, over the wash), averaged over a few columns by where the stroke ends
// and round its middle.  By its ends the stroke is under 60% as wide as at its middle; a
// stroke of one width is as wide at both (the opacity falls with the edge, not the width).
TEST(Paint, ATraceLineSwellsWithItsEdgeAndComesToAPointAtItsEnds) {
  const int W = 600, H = 240;
  cv::Mat3b img(H, W, cv::Vec3b(200, 200, 200));
  for (int x = 100; x < 500; ++x) {
    const double dark = 140.0 * std::sin(M_PI * (x - 100) / 400.0);
    for (int y = 110; y < 130; ++y) img(y, x) = cv::Vec3b::all(static_cast<unsigned char>(200 - dark));
  }
  const seg::WorkingCopy wc = seg::make_working_copy(cv::Mat(img), W);
  const seg::WindowPlan plan = one_plain_piece(W, H);
  const seg::Grisaille g = seg::design_grisaille(plan, wc, {}, 1.0);
  ASSERT_TRUE(g.on);
  auto paint = [&](int x, int y) {
    return seg::paint_at(g, [] { return 1000.0; }, plan.lead_width, 1.0, [&](const cv::Mat1f& f) { return f(y, x); });
  };
  // Above the wash's own level, which lies beside the bar too.
  auto line = [&](int x, int y) { return std::max(0.0f, paint(x, y) - paint(50, y)); };
  auto peak = [&](int x) {
    float p = 0;
    for (int y = 95; y < 120; ++y) p = std::max(p, line(x, y));
    return p;
  };
  auto width = [&](int x) {
    const float half = 0.5f * peak(x);
    int rows = 0;
    for (int y = 95; y < 120; ++y) rows += line(x, y) >= half;
    return rows;
  };
  int first = -1, last = -1;
  for (int x = 0; x < W; ++x)
    if (peak(x) > 0.2f) last = x, first = first < 0 ? x : first;
  ASSERT_GT(last - first, 150) << "the upper edge is traced along most of the bar";
  auto mean_width = [&](int x0, int x1) {
    double sum = 0;
    for (int x = x0; x < x1; ++x) sum += width(x);
    return sum / (x1 - x0);
  };
  const double ends = 0.5 * (mean_width(first + 1, first + 6) + mean_width(last - 5, last));
  const double middle = mean_width(W / 2 - 10, W / 2 + 10);
  EXPECT_LT(ends, 0.6 * middle) << "the stroke's width: " << ends << " px by its ends, " << middle << " px at its middle";
}

// Issue 28, item 5 (and the blind glazier: "wobbly" trace lines): a trace line is as smooth
// as the form it follows.  A soft-edged darker disc inside one plain piece is traced as a
// circle; along 720 rays from its centre, the trace's paint-weighted radius (the wash taken
// off, so that only the line is measured) is compared with a smooth curve through it (its
// mean over 15 rays, a twelfth of a radian).  The rms of the difference is the wobble a
// cutter's brush would not follow.
TEST(Paint, ATraceLineIsAsSmoothAsTheFormItFollows) {
  const int W = 640, H = 480;
  const double cx = 321.3, cy = 238.6, radius = 150.0;
  cv::Mat3b img(H, W);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double r = std::hypot(x - cx, y - cy);
      const double inside = std::clamp(radius - r + 0.5, 0.0, 1.0);
      img(y, x) = cv::Vec3b::all(static_cast<unsigned char>(std::lround(215.0 - 130.0 * inside)));
    }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  const seg::WorkingCopy wc = seg::make_working_copy(cv::Mat(img), W);
  const seg::WindowPlan plan = one_plain_piece(W, H);
  seg::Grisaille g = seg::design_grisaille(plan, wc, {}, 1.0);
  ASSERT_TRUE(g.on);
  g.matting.setTo(0.0f);
  auto paint = [&](double x, double y) {
    auto bilinear = [&](const cv::Mat1f& f) {
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      const double fx = x - x0, fy = y - y0;
      return static_cast<float>((1 - fy) * ((1 - fx) * f(y0, x0) + fx * f(y0, x0 + 1)) +
                                fy * ((1 - fx) * f(y0 + 1, x0) + fx * f(y0 + 1, x0 + 1)));
    };
    return seg::paint_at(g, [] { return 1000.0; }, plan.lead_width, 1.0, bilinear);
  };
  constexpr int rays = 720;
  std::vector<double> at(rays);
  for (int k = 0; k < rays; ++k) {
    const double a = 2 * M_PI * k / rays, dx = std::cos(a), dy = std::sin(a);
    double sum = 0, weight = 0;
    for (double r = radius - 10; r <= radius + 10; r += 0.1) {
      const double p = paint(cx + r * dx, cy + r * dy);
      sum += p * r, weight += p;
    }
    ASSERT_GT(weight, 0) << "the circle is traced all round (ray " << k << ")";
    at[k] = sum / weight;
  }
  double squares = 0;
  for (int k = 0; k < rays; ++k) {
    double smooth = 0;
    for (int j = -7; j <= 7; ++j) smooth += at[(k + j + rays) % rays];
    smooth /= 15;
    squares += (at[k] - smooth) * (at[k] - smooth);
  }
  const double wobble = std::sqrt(squares / rays);
  std::printf("trace wobble %.3f px rms\n", wobble);
  EXPECT_LT(wobble, 0.1) << "the trace line's rms wobble about a smooth curve, px";
}

// Issue 28, item 5: a small dark form inside a piece (a pupil, a spot) is filled with paint,
// as a painter fills it, not only outlined; a large dark patch is not (it is the piece's
// shading, or glass of its own).  A light photo cut in a grid of 48 pieces, with small dark
// dots (radius 5, a fifth of a piece's side) and one dark patch of a third of a piece: the
// paint at each dot's centre, the wash taken off the measure's reference, is at least 0.8;
// at the patch's centre it stays a wash (under 0.3).
TEST(Paint, FillsASmallDarkFormButNotALargeOne) {
  const int W = 600, H = 400, cols = 8, rows = 6;
  cv::Mat3b img(H, W, cv::Vec3b(210, 205, 200));
  std::vector<cv::Point> dots;
  for (int j = 0; j < rows; j += 2)
    for (int i = 0; i < cols; i += 2) dots.emplace_back(i * W / cols + W / cols / 2, j * H / rows + H / rows / 2);
  for (const cv::Point& c : dots) cv::circle(img, c, 5, cv::Scalar(20, 18, 18), cv::FILLED, cv::LINE_AA);
  // The patch: in the piece of the second column and row, a third of its area.
  const cv::Rect patch(W / cols + 18, H / rows + 16, 40, 36);
  img(patch).setTo(cv::Vec3b(20, 18, 18));
  const seg::WorkingCopy wc = seg::make_working_copy(cv::Mat(img), W);
  seg::WindowPlan plan;
  plan.width = W, plan.height = H, plan.scale = 1, plan.lead_width = 6;
  plan.labels = cv::Mat1i(H, W);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) plan.labels(y, x) = 1 + (y * rows / H) * cols + x * cols / W;
  plan.boundary = seg::boundary_distance(plan.labels);
  plan.pieces.resize(cols * rows + 1);
  const seg::Grisaille g = seg::design_grisaille(plan, wc, {}, 1.0);
  ASSERT_TRUE(g.on);
  auto paint = [&](cv::Point c) {
    return seg::paint_at(g, [] { return 1000.0; }, plan.lead_width, 1.0, [&](const cv::Mat1f& f) { return f(c.y, c.x); });
  };
  for (const cv::Point& c : dots) EXPECT_GE(paint(c), 0.8f) << "the dot at " << c.x << "," << c.y << " is filled";
  const cv::Point middle(patch.x + patch.width / 2, patch.y + patch.height / 2);
  EXPECT_LT(paint(middle), 0.3f) << "the large patch is shaded, not filled";
}

} // namespace
} // namespace vitrail
