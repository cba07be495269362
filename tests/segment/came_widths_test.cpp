// Issue 11, item 4: came width varies as in real windows: wider on the subject's silhouette
// and round the frame, narrower inside.  Measured in the map itself: the half width of the
// lead is the largest distance from a lead pixel to the glass (a distance transform), read
// along rays across the subject's outline and over the lead inside the subject.
#include "params/param_table.hpp"
#include "segment/segment.hpp"
#include "support/json_reader.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace vitrail;

namespace {

constexpr int photo_w = 600, photo_h = 400;
constexpr double cx = 300, cy = 200, radius = 130;

// A deep blue disc (the subject) on a pale warm ground, the disc in four sectors of two near
// blues: the outline is a strong contour between very different colours; the sectors' lines
// are weak ones between near colours.
Photo subject_photo() {
  Photo p;
  p.width = photo_w, p.height = photo_h;
  p.rgb.resize(static_cast<std::size_t>(photo_w) * photo_h * 3);
  for (int y = 0; y < photo_h; ++y)
    for (int x = 0; x < photo_w; ++x) {
      std::uint8_t* px = &p.rgb[(static_cast<std::size_t>(y) * photo_w + x) * 3];
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      int c[3] = {228, 216, 188 + 10 * y / photo_h};
      if (std::hypot(dx, dy) < radius) {
        const bool odd = (dx > 0) != (dy > 0);
        c[0] = odd ? 40 : 52, c[1] = odd ? 60 : 76, c[2] = odd ? 170 : 188;
      }
      for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(c[k]);
    }
  return p;
}

struct LeadWidths {
  double outline = 0; // median over rays across the disc's edge of the lead's widest
  double inside = 0;  // 90th percentile of the lead's half width inside the disc
  double border = 0;  // median of the frame's lead width, from the image's edge
};

LeadWidths measure(const MapSource& m) {
  const int W = m.width(), H = m.height();
  const float* a = m.planes.plane(ch_a);
  cv::Mat1b lead(H, W);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) lead(y, x) = a[static_cast<std::size_t>(y) * W + x] < 0.5f ? 255 : 0;
  cv::Mat1f dt;
  cv::distanceTransform(lead, dt, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  LeadWidths w;
  std::vector<double> across;
  for (int k = 0; k < 120; ++k) {
    const double t = 2 * M_PI * k / 120;
    double best = 0;
    for (double r = radius - 12; r <= radius + 12; r += 0.25) {
      const int x = static_cast<int>(cx + r * std::cos(t)), y = static_cast<int>(cy + r * std::sin(t));
      best = std::max(best, static_cast<double>(dt(y, x)));
    }
    across.push_back(best);
  }
  std::nth_element(across.begin(), across.begin() + 60, across.end());
  w.outline = across[60];
  std::vector<double> inside;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (lead(y, x) && std::hypot(x + 0.5 - cx, y + 0.5 - cy) < radius - 15) inside.push_back(dt(y, x));
  if (!inside.empty()) {
    const auto p90 = inside.begin() + static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(inside.size()));
    std::nth_element(inside.begin(), p90, inside.end());
    w.inside = *p90;
  }
  std::vector<double> border;
  for (int y = 20; y < H - 20; y += 5) {
    int run = 0;
    while (run < W && lead(y, run)) ++run;
    border.push_back(run);
  }
  std::nth_element(border.begin(), border.begin() + static_cast<std::ptrdiff_t>(border.size() / 2), border.end());
  w.border = border[border.size() / 2];
  return w;
}

} // namespace

TEST(CameWidths, TheSubjectsOutlineAndTheBorderAreLeadedWiderThanTheInside) {
  Params p = default_params();
  p.segment.lead_width_px = 6; // wide enough that a distance transform tells 6 from 9 px
  auto r = segment_photo(subject_photo(), p, Log{}, true);
  ASSERT_TRUE(r.ok()) << r.error().what();
  const double lead = r->targets.lead_width;
  EXPECT_DOUBLE_EQ(r->targets.outline_width, 1.5 * lead) << "--outline-lead's default";
  EXPECT_DOUBLE_EQ(r->targets.frame_width, 1.6 * lead) << "--frame-lead's default";
  const LeadWidths w = measure(r->map);
  std::printf("lead %.2f px: outline half width %.2f, inside p90 %.2f, border %.0f px; %d outline curves, %.0f%% of the length\n",
              lead, w.outline, w.inside, w.border, r->outline_curves, 100 * r->outline_length_fraction);
  // The disc's edge is an outline, most of the way round; the sectors' lines are not.
  EXPECT_GT(r->outline_curves, 0);
  EXPECT_GT(r->outline_length_fraction, 0.0);
  EXPECT_LE(r->outline_length_fraction, 0.5);
  EXPECT_NEAR(w.outline, r->targets.outline_width / 2, 0.75);
  EXPECT_LE(w.inside, lead / 2 + 0.5);
  EXPECT_NEAR(w.border, r->targets.frame_width, 1.0);
  // --json says so.
  const Json* came = r->stats.find("came");
  ASSERT_NE(came, nullptr);
  const auto j = test::parse_json(came->dump());
  ASSERT_TRUE(j);
  EXPECT_DOUBLE_EQ(j->num("face_px"), lead);
  EXPECT_DOUBLE_EQ(j->num("outline_px"), r->targets.outline_width);
  EXPECT_DOUBLE_EQ(j->num("frame_px"), r->targets.frame_width);
  EXPECT_EQ(j->num("outline_curves"), r->outline_curves);

  // One came throughout.
  p.segment.outline_lead = 1, p.segment.frame_lead = 1;
  auto even = segment_photo(subject_photo(), p, Log{}, true);
  ASSERT_TRUE(even.ok());
  EXPECT_EQ(even->outline_curves, 0);
  const LeadWidths e = measure(even->map);
  EXPECT_NEAR(e.outline, lead / 2, 0.75);
  EXPECT_NEAR(e.border, lead, 1.0);
}
