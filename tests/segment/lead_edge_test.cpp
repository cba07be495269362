// Issue 11, item 6 (in part): the full-size lead is smooth.  The pieces are designed on a
// working copy of about half a megapixel and drawn at the photo's size; drawn from the
// bilinear interpolation of the working copy's distance field, every came showed that grid's
// staircase as beads.  Measured with the tests' own outline_roughness (support/window_measures).
#include "params/param_table.hpp"
#include "segment/segment.hpp"
#include "support/test_support.hpp"
#include "support/window_measures.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cstdio>

using namespace vitrail;

TEST(FullSizeLead, HasNoBeadsAtThreeFullPixelsPerWorkingPixel) {
  // The astronaut at 2048 x 2048: 4 MP, three full pixels to a working pixel.
  const test::RgbImage small = test::read_rgb(test::data_path("photos/astronaut.png"));
  ASSERT_GT(small.width, 0);
  const cv::Mat src(small.height, small.width, CV_8UC3, const_cast<std::uint8_t*>(small.rgb.data()));
  cv::Mat big;
  cv::resize(src, big, cv::Size(2048, 2048), 0, 0, cv::INTER_CUBIC);
  Photo photo;
  photo.width = big.cols, photo.height = big.rows;
  photo.rgb.assign(big.data, big.data + big.total() * 3);
  auto r = segment_photo(photo, default_params(), Log{}, false);
  ASSERT_TRUE(r.ok()) << r.error().what();
  const double rough = test::outline_roughness(r->map, 4.0);
  std::printf("outline roughness %.3f px\n", rough);
  // Drawn bilinearly (the build before this test) it was 0.40 px; smooth, 0.28.
  EXPECT_LE(rough, 0.33);
  // And at full size, no speck of glass on the far side of a came (issue 13, item 8).
  EXPECT_EQ(test::glass_specks(r->map), 0);
}
