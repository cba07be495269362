// How good a window is, measured by the tests against the photo it was made from, with code
// of their own: nothing here calls the segmenter or its metrics (lib/segment/tiling_metrics),
// so that a test of the tiling does not grade the segmenter with its own yardstick.
//
//   solidity        each piece's area over the area of the convex hull of its pixel squares
//                   (Andrew's monotone chain on the squares' corners);
//   strong edges    Canny edges of the photo's CIELAB lightness, smoothed by a Gaussian of
//                   0.25% of the photo's diagonal, hysteresis at 2 and 5 L* units per pixel
//                   (a step of about 22 L* or more once smoothed: contours, not texture);
//                   the share of them within reach of lead;
//   block ΔE        CIE76 ΔE between the means of 24 x 24 blocks of two images (e.g. the
//                   photo and its window), lead left out, median and mean over the blocks;
//   piece ΔE        the mean ΔE between the photo and each piece's mean photo colour;
//   paint           issue 11's grisaille targets: the mean paint over the glass; of the
//                   photo's Canny edges (lightness smoothed at sigma = 2 px, hysteresis at 2
//                   and 5 L* per pixel) lying more than two lead widths from lead, the share
//                   within 2 px of paint >= 0.25 (recall; and the same of the luma's long,
//                   strong Marr-Hildreth lines, another rule than the painter's); of the pixels
//                   painted >= 0.25
//                   there, the share within 3 px of such an edge (precision);
//   detail rho      issue 11's piece-size target: over 6 x 6 blocks of the window, Spearman's
//                   rank correlation (ties ranked by their mean) between the number of pieces
//                   whose centroid lies in a block and the block's mean gradient magnitude
//                   of the photo's CIELAB lightness, smoothed by a Gaussian of sigma 1% of
//                   the photo's longer side (the rule segment places pieces by); and, by
//                   another rule, against the block's density of the strong edges above
//                   (contour rho);
//   turns           issue 11's notches: the largest angle by which a lead curve or a cut
//                   line turns between its chords to the points `arm` before and after a
//                   point along it.
#pragma once

#include "mapsource/map_source.hpp"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vitrail::test {

// An 8-bit sRGB photo, interleaved RGB.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

RgbImage read_rgb(const std::string& path); // empty on failure
// The photo resampled (area average) to the window's size.
RgbImage resized(const RgbImage& photo, int width, int height);

struct WindowMeasures {
  int pieces = 0;
  std::vector<double> solidity;   // per piece, sorted ascending
  double solidity_p05 = 0;
  double lead_fraction = 0;       // mean of 1 - coverage
  long long strong_edge_px = 0;   // 0: the photo has no strong edges (then edge_on_lead is NaN)
  double edge_on_lead = 0;        // share of the strong edges within `reach` px of lead
  double piece_delta_e = 0;       // mean ΔE of the photo against its pieces' mean colours
};

// `photo` at the map's size (see resized); `reach` in pixels.
WindowMeasures measure_window(const RgbImage& photo, const MapSource& map, double reach);

// The pixels that are wholly glass (coverage >= 0.999), and how many of them an 8-bit lit
// window clips (any channel at `clip_level` or above: 250, where the soft tone map has already
// flattened the highlights, not only 255).
struct GlassClipping {
  std::vector<bool> glass;
  std::size_t glass_px = 0, clipped = 0;
  double clipped_fraction() const { return glass_px ? static_cast<double>(clipped) / static_cast<double>(glass_px) : 0.0; }
};
GlassClipping glass_clipping(const MapSource& map, const RgbImage& lit, int clip_level = 250);

// A window against its photo as the eye sees both from across a room (issue 17, item 5): lead
// and all, each of `blocks` x `blocks` blocks and the whole averaged in linear light, then in
// CIELAB.  The median block Delta E (CIE76), and the lightness L* of each whole.
struct SeenWindow {
  double block_median_delta_e = 0;
  double lightness_photo = 0, lightness_window = 0;
};
SeenWindow seen_as_a_whole(const RgbImage& photo, const RgbImage& window, int blocks = 24);

struct PaintMeasures {
  double mean_paint = 0;     // over the glass (coverage >= 0.5)
  long long far_edges = 0;   // Canny edges more than two lead widths from lead
  double edge_recall = 0;    // NaN without far edges
  long long far_painted = 0; // pixels painted >= 0.25 more than two lead widths from lead
  double paint_precision = 0; // NaN without far painted pixels
  // The same recall of the photo's strong lines by another rule than the painter's Canny of
  // L* (long_lines of marr_hildreth_edges(photo, 2, 8), 2% of the diagonal).
  long long far_other_edges = 0;
  double other_edge_recall = 0; // NaN without such edges
};
PaintMeasures measure_paint(const RgbImage& photo, const MapSource& map, double lead_width);

// Spearman's rho of pieces per block against the photo's detail per block (NaN where either
// is constant over the blocks).
double detail_correlation(const RgbImage& photo, const MapSource& map, int blocks = 6);
// The same against another rule than the one that placed the pieces (issue 17, item 5):
// segment's piece density is the smoothed L* gradient at 1% of the photo's side; this is the
// block's density of the photo's strong contours (measure_window's strong edges: Canny at
// 0.25% of the diagonal, contours, not texture).
double contour_correlation(const RgbImage& photo, const MapSource& map, int blocks = 6);
// Edges by Marr and Hildreth's rule: zero crossings of the Laplacian of the luma Y' smoothed by
// a Gaussian of `sigma` px, where its gradient is at least `min_slope` levels a pixel (255 on
// an edge).
cv::Mat marr_hildreth_edges(const RgbImage& photo, double sigma, double min_slope);
// The 8-connected chains of `edges` whose box is at least `min_extent` px long one way.
cv::Mat long_lines(const cv::Mat& edges, double min_extent);

// How far the came's edge wanders at the scale of a few pixels (beads, steps, notches): each
// piece's outer outline (its glass, coverage >= 0.5) is smoothed along its length by a
// Gaussian of `sigma` pixels, and the median distance of its points from the smoothed
// outline is taken; the result is the median over the pieces, in pixels.  A smooth came gives
// the pixel grid's own quarter pixel or so.
double outline_roughness(const MapSource& map, double sigma);

// Pinholes (issue 13, item 8): per piece, the 8-connected parts of its glass (coverage > 0)
// beyond the first, summed: glass with lead (coverage 0) all round it.  Each shows as a point
// of light in the lead.  (Not solid glass alone: where a thin tip's edge runs along a row of
// pixel centres, its last pixel reaches 0.5 beside pixels of 0.4, and is not cut off.)
int glass_specks(const MapSource& map);

// The most pieces that meet round one point of the lead (issue 28, item 3): for every lead
// pixel, the distinct pieces under 48 points on the circle of `radius` pixels round it.  A
// joint where k cames meet has k pieces round it; two joints closer than about `radius` count
// as one.  A glazier solders four cames at a joint at most.
int most_pieces_round_a_point(const MapSource& map, double radius);

// CIELAB of an sRGB-encoded colour (D65 white), and of a linear sRGB one.
std::array<double, 3> srgb8_to_lab(std::uint8_t r, std::uint8_t g, std::uint8_t b);
std::array<double, 3> linear_rgb_to_lab(double r, double g, double b);

struct BlockDeltaE {
  double median = 0, mean = 0;
  double mean_lightness_a = 0, mean_lightness_b = 0; // mean L* of the two images over the blocks
};
// Both images the same size; `glass`: per pixel, whether it counts (empty: all).
BlockDeltaE block_delta_e(const RgbImage& a, const RgbImage& b, const std::vector<bool>& glass, int blocks = 24);

// A point of a curve or an outline, in any unit; path_points() takes any type with .x, .y.
struct PathPoint {
  double x = 0, y = 0;
};
template <class P> std::vector<PathPoint> path_points(const std::vector<P>& points) {
  std::vector<PathPoint> out;
  out.reserve(points.size());
  for (const P& p : points) out.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
  return out;
}

// The largest angle (degrees) by which open curve `curve` turns, either way, at a point that
// has `arm` of it on both sides, between the chords to the points `arm` before and after it
// along it (resampled at arm / 10 first).  0 for a curve shorter than two arms.
double sharpest_turn(const std::vector<PathPoint>& curve, double arm);

// The same all round closed outline `outline`, counting only turns against its own sense:
// inward, a notch in the piece it bounds (the corners at junctions turn outward).
double sharpest_inside_turn(const std::vector<PathPoint>& outline, double arm);

} // namespace vitrail::test
