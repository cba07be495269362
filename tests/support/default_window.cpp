#include "support/default_window.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace vitrail::test {

DefaultWindow render_at_defaults(const std::string& photo_path, const TempDir& dir) {
  DefaultWindow w;
  const auto r = run_vitrail({"render", photo_path, "-o", dir.file("lit.png"), "--preview", dir.file("flat.png"),
                              "--save-map", dir.file("map.exr"), "--json", "--quiet"});
  if (r.exit_code != 0) {
    w.error = "render exited " + std::to_string(r.exit_code) + ": " + r.err;
    return w;
  }
  std::string why;
  const auto lines = parse_json_lines(r.out, &why);
  if (!lines || lines->size() != 1) {
    w.error = "--json did not give one object: " + why;
    return w;
  }
  w.json = (*lines)[0];
  auto map = read_map_source(dir.file("map.exr"), MapReadOptions{});
  if (!map) {
    w.error = map.error().what();
    return w;
  }
  w.map = std::move(*map);
  w.photo = resized(read_rgb(photo_path), w.map.width(), w.map.height());
  w.flat = read_rgb(dir.file("flat.png"));
  w.lit = read_rgb(dir.file("lit.png"));
  w.ok = w.flat.width == w.map.width() && w.flat.height == w.map.height() && w.lit.width == w.map.width() &&
         w.lit.height == w.map.height();
  if (!w.ok) w.error = "the preview or the lit window is not the map's size";
  return w;
}

void expect_true_and_luminous(const DefaultWindow& w, const std::string& what) {
  const GlassClipping g = glass_clipping(w.map, w.lit);
  const BlockDeltaE f = block_delta_e(w.photo, w.flat, g.glass), l = block_delta_e(w.photo, w.lit, g.glass);
  EXPECT_LE(f.median, 12) << what << ": the preview against the photo";
  EXPECT_LE(l.median, 12) << what << ": the lit window against the photo";
  EXPECT_LE(l.median, f.median + 2.5) << what << ": the lit window against its preview's";
  EXPECT_NEAR(l.mean_lightness_b, l.mean_lightness_a, 6) << what << ": mean L* of the lit glass and the photo";
  EXPECT_LE(g.clipped_fraction(), 0.01) << what << ": glass clipped (a channel at 250 or more)";
  // The whole window, lead and all, as the eye sees it from across a room (issue 17, item 5).
  // Lead is a sixth of it and black, and the glass is lightened to make up for it only up to
  // the tone map's knee: a photo lighter than L* 80 as a whole (a white ground) is shown up
  // to 10 darker, its blocks within 14; any other within 6, and 12.
  const SeenWindow seen = seen_as_a_whole(w.photo, w.lit);
  const bool white_ground = seen.lightness_photo > 80;
  EXPECT_NEAR(seen.lightness_window, seen.lightness_photo, white_ground ? 10 : 6)
      << what << ": L* of the whole lit window and the photo";
  EXPECT_LE(seen.block_median_delta_e, white_ground ? 14 : 12)
      << what << ": the whole lit window against the photo, in linear-light blocks";
  std::printf("%s: preview %.2f, lit %.2f dE (24-block medians); L* photo %.1f lit %.1f; clipped %.3f%%; "
              "seen whole: L* %.1f against %.1f, blocks %.2f dE\n",
              what.c_str(), f.median, l.median, l.mean_lightness_a, l.mean_lightness_b, 100.0 * g.clipped_fraction(),
              seen.lightness_window, seen.lightness_photo, seen.block_median_delta_e);
}

} // namespace vitrail::test
