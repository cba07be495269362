// The tiling kernels, run on the bounded-size working copy of the photo (internal to
// lib/segment; OpenCV types stay behind this header).  Labels are CV_32S, >= 0, one per
// piece; every kernel is deterministic and independent of the thread count.
#pragma once

#include <algorithm>

#include "segment/photo.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace vitrail::seg {

struct WorkingCopy {
  cv::Mat rgb8;       // the photo resized (INTER_AREA), RGB 8-bit
  cv::Mat simplified; // edge-preserving simplification of rgb8 (domain transform), RGB 8-bit
  cv::Mat lab;        // CIELAB of `simplified`, CV_32FC3
  cv::Mat photo_lab;  // CIELAB of `rgb8`, CV_32FC3
  cv::Mat grad;       // colour gradient magnitude of `lab` (Delta E per pixel), CV_32F
  double scale = 1;   // photo pixels per working pixel
};

// Resizes the photo to at most `work_pixels` (never up) and simplifies it.
WorkingCopy make_working_copy(const Photo& photo, std::int64_t work_pixels);
// The two halves of that: the resized photo (RGB 8-bit), and the working copy made from it for
// a photo `full_width` pixels wide.
cv::Mat working_rgb(const Photo& photo, std::int64_t work_pixels);
WorkingCopy make_working_copy(const cv::Mat& rgb8, int full_width);

// The edge-preserving simplification alone (the edge metric needs it for any window).
cv::Mat simplify_photo(const cv::Mat& rgb8);

// Over-segmentation: marker watershed on the simplified photo from about `count` seeds,
// spread in proportion to `density` (piece_density.hpp; empty: even) and placed at gradient
// minima.  Every pixel gets a label (no boundary pixels).
cv::Mat1i oversegment(const WorkingCopy& wc, int count, const cv::Mat1f& density = {});

// Region merging on the adjacency graph (Koepfler, Lopez & Morel's Mumford-Shah merging):
// the pair with the least (na nb / (na + nb)) dE^2 / shared boundary, raised where the
// shared boundary lies on a strong gradient, merges first, until `target` regions remain.
// Areas are weighted by `density` (empty: 1), so that pieces end smaller where it is high.
void merge_regions(cv::Mat1i& labels, const WorkingCopy& wc, int target, const cv::Mat1f& density = {});

// Merges every region whose `area_of` (glass area) is under `min_area` into the neighbour
// of nearest colour; repeats until none is left or one region remains.
void absorb_small(cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& glass_weight,
                  double min_area);

// Joins neighbouring pieces that a glazier would cut as one sheet, the cheapest pair first
// (small pieces, by `density`-weighted area, of near colour across a weak boundary; pieces of
// the same glass before any other): pairs join while more than `target` pieces remain, and
// pairs of the same glass (`glass`, per label; -1 none) join at any count; never across a
// boundary of which more than `max_on_contour` lies on `contour` (a contour of the photo
// stays lead), nor into a piece heavier than `max_weight`, larger than `max_area` or of
// solidity under `min_solidity`.  Returns the number of joins; labels end renumbered 1..n.
struct JoinRule {
  int target = 0;               // 0: no joins by count, only by glass
  const std::vector<int>* glass = nullptr;
  cv::Mat1f contour;            // 1 on (or within reach of) a strong edge, else 0
  double max_on_contour = 0.3;
  double slack = 1.15;          // more than slack * target left: cross weaker contours too
  double max_weight = 1e300;    // density-weighted working pixels
  double max_area = 1e300;      // working pixels
  double min_solidity = 0.7;
};
// The photo's strong edges (the tiling metric's Canny on the simplified photo), widened by
// `reach` working pixels: 1 there, 0 elsewhere.
cv::Mat1f contour_field(const WorkingCopy& wc, double reach);
int join_pieces(cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& density, const JoinRule& rule);

// Cuttable pieces: splits regions larger than `max_area` (divided by their mean `density`,
// when one is given) or than `max_area_any` whatever their density, and regions of solidity
// under `min_solidity` (deep concavities), in two along their principal axis (2-means on the
// pixel positions), while the halves stay above `min_area`.
void split_pieces(cv::Mat1i& labels, double max_area, double min_solidity, double min_area,
                  const cv::Mat1f& density = {}, double max_area_any = 1e300);

// Mould's smoothing: erodes each region with a disc of `radius`, drops the fragments that
// keep less than `min_keep` pixels (and regions that vanish), and regrows the survivors into
// the freed pixels (a geodesic flood slowed by `grad`, so boundaries return to contours).
// Necks thinner than 2*radius are cut.
void mould_smooth(cv::Mat1i& labels, const cv::Mat1f& grad, double radius, double min_keep);

// Gives every 4-connected part of a label its own label (the first keeps the old one).
// Returns one more than the largest label.
int split_disconnected(cv::Mat1i& labels);

// Relief cuts (relief_cuts.cpp): a piece with a bay deeper than `mouth_ratio` of its mouth and
// than `min_depth`, or round a hole, is cut in two along the shortest straight chord from the bay's
// deepest point (or through the hole), where both parts keep `min_glass` glass pixels (more
// than half the `lead` width inside).  A part that no cut leaves that large, or that is
// narrower than `narrow_radius` throughout (what trim_narrow_parts would give back; its bodies
// are `min_area`), is a horn: it goes to the piece it touches most.  Pieces are measured
// without the pixels within `frame_inset` of the image's edge (outside the frame's came), as
// trim_narrow_parts does.  All in working pixels.  Returns the cuts made; labels end
// renumbered 1..n.
struct ReliefRule {
  double min_depth = 0, min_glass = 0, min_area = 0, narrow_radius = 0, lead = 0, frame_inset = 0;
  // The cartoon's half, the bay measured as the cartoon measures it (bay.hpp).  (0.45 while
  // the mouth was the hull's chord, which made most bays look shallower than they are.)
  double mouth_ratio = 0.5;
  double corner = 3.0; // trim_narrow_parts' corner, for the narrow parts the cuts leave
  bool nested = false; // also bays within bays, from min_depth deep (relief_cuts.cpp, bays())
};
int relief_cuts(cv::Mat1i& labels, const ReliefRule& rule, const std::vector<char>* only = nullptr);

// For each label of `after` (indexed by label), whether its pixels are not exactly those of
// one label of `before`: the pieces a step changed, which are all that the next step need look
// at again (`only` in relief_cuts and trim_narrow_parts; labels 1..n, as they leave them).
std::vector<char> changed_pieces(const cv::Mat1i& before, const cv::Mat1i& after);

// `flags` (indexed by the labels of `before`) carried over to the labels of `after`: a label
// of `after` is flagged when any of its pixels had a flagged label, or when it changed
// (changed_pieces).  For a list of pieces to look at, kept across a step that renumbers.
std::vector<char> carried_over(const std::vector<char>& flags, const cv::Mat1i& before, const cv::Mat1i& after);

// Narrow parts, as the disc of `radius` rolled inside each piece finds them: a piece whose
// opening falls in two or more parts (of `min_area` / 2 at least) is split at its necks;
// otherwise the narrow tails the opening leaves (each larger than a corner's loss) go to the
// neighbour they touch most, and a piece that is narrow throughout goes whole.  A tail counts
// when it is larger than `corner` r^2, what the disc loses in a corner (2.4 r^2 at 30 degrees,
// the default 3 spares the corners; the cartoon's check, which allows the piece's corners
// together, is stricter about many small tails).  Returns the pieces changed; labels end
// renumbered 1..n.  Pixels within `frame_inset` of the image's edge lie outside the frame's
// came: a piece is measured without them, and they follow the glass inside them.
int trim_narrow_parts(cv::Mat1i& labels, double radius, double min_area, double frame_inset = 0,
                      const std::vector<char>* only = nullptr, double corner = 3.0);

// Distance in working pixels from each pixel centre to the nearest boundary between labels
// (the midline between two pixels of different labels), CV_32F; exact Euclidean.
cv::Mat1f boundary_distance(const cv::Mat1i& labels);

// Distance in pixels from the centre of pixel (x, y) to the nearest edge of a w x h image
// (0.5 on its outermost pixels): the frame's came runs along that edge.
inline double frame_distance(int x, int y, int w, int h) {
  return std::min(std::min(x + 0.5, w - x - 0.5), std::min(y + 0.5, h - y - 0.5));
}

// Renumbers labels 1..n in raster order of each region's first pixel; returns n.
int relabel(cv::Mat1i& labels);

// Solidity (area / convex-hull area, hull of the pixel squares) of each label 1..n.
std::vector<double> solidities(const cv::Mat1i& labels, int n);
// The convex hull of each label 1..n's pixel squares (the corners of its border pixels);
// empty for a label with no pixel (and for 0, lead).  solidities() divides each area by its hull's.
std::vector<std::vector<cv::Point>> piece_hulls(const cv::Mat1i& labels, int n);

} // namespace vitrail::seg
