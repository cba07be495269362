// vitrail-judge-window: how a window made from a photo looks against that photo, by the
// measures of issue 11 (tests/support/window_measures.hpp): the flat preview's and the lit
// window's 24-block CIELAB ΔE (median and mean, over the glass), the mean lightness of the
// photo and of the lit window over the glass, and the share of glass pixels the lit window
// clips; and the grisaille's coverage, recall and precision (measure_paint).  Prints one
// JSON object.
//   vitrail-judge-window PHOTO MAP.exr PREVIEW.png LIT.png
#include "mapsource/map_source.hpp"
#include "support/window_measures.hpp"

#include <cstdio>

using namespace vitrail;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: vitrail-judge-window PHOTO MAP.exr PREVIEW.png LIT.png\n");
    return 2;
  }
  auto map = read_map_source(argv[2], MapReadOptions{});
  if (!map) {
    std::fprintf(stderr, "vitrail-judge-window: %s\n", map.error().what().c_str());
    return 1;
  }
  const int W = map->width(), H = map->height();
  const test::RgbImage photo = test::resized(test::read_rgb(argv[1]), W, H);
  const test::RgbImage preview = test::read_rgb(argv[3]), lit = test::read_rgb(argv[4]);
  if (photo.width != W || preview.width != W || lit.width != W || lit.height != H) {
    std::fprintf(stderr, "vitrail-judge-window: the images are not all %dx%d\n", W, H);
    return 1;
  }
  const test::GlassClipping g = test::glass_clipping(*map, lit);
  const test::BlockDeltaE flat = test::block_delta_e(photo, preview, g.glass);
  const test::BlockDeltaE lit_de = test::block_delta_e(photo, lit, g.glass);
  double lead_width = 2;
  for (const auto& [k, v] : map->attributes)
    if (k == "vitrail:lead_width_px") lead_width = std::stod(v);
  const test::PaintMeasures paint = test::measure_paint(photo, *map, lead_width);
  const test::WindowMeasures w = test::measure_window(photo, *map, 1.5 * lead_width);
  std::printf("{\"roughness_px\":%.3f,", test::outline_roughness(*map, 4.0));
  std::printf("\"pieces\":%d,\"solidity_p05\":%.3f,\"lead_fraction\":%.3f,\"edge_on_lead\":%.3f,"
              "\"detail_rho\":%.3f,",
              w.pieces, w.solidity_p05, w.lead_fraction, w.edge_on_lead, test::detail_correlation(photo, *map));
  std::printf("\"mean_paint\":%.4f,\"edge_recall\":%.3f,\"paint_precision\":%.3f,", paint.mean_paint,
              paint.edge_recall, paint.paint_precision);
  std::printf("\"preview_block_de_median\":%.2f,\"preview_block_de_mean\":%.2f,\"lit_block_de_median\":%.2f,"
              "\"lit_block_de_mean\":%.2f,\"photo_mean_L\":%.2f,\"lit_mean_L\":%.2f,\"preview_mean_L\":%.2f,"
              "\"clipped_fraction\":%.4f}\n",
              flat.median, flat.mean, lit_de.median, lit_de.mean, lit_de.mean_lightness_a, lit_de.mean_lightness_b,
              flat.mean_lightness_b, g.clipped_fraction());
  return 0;
}
