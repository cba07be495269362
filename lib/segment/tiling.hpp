// The tiling kernels, run on the bounded-size working copy of the photo (internal to
// lib/segment; OpenCV types stay behind this header).  Labels are CV_32S, >= 0, one per
// piece; every kernel is deterministic and independent of the thread count.
#pragma once

#include "segment/photo.hpp"

#include <opencv2/core.hpp>

#include <cstdint>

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

// The edge-preserving simplification alone (the edge metric needs it for any window).
cv::Mat simplify_photo(const cv::Mat& rgb8);

// Over-segmentation: marker watershed on the simplified photo from a jittered grid of about
// `count` seeds placed at gradient minima.  Every pixel gets a label (no boundary pixels).
cv::Mat1i oversegment(const WorkingCopy& wc, int count);

// Region merging on the adjacency graph (Koepfler, Lopez & Morel's Mumford-Shah merging):
// the pair with the least (na nb / (na + nb)) dE^2 / shared boundary, raised where the
// shared boundary lies on a strong gradient, merges first, until `target` regions remain.
void merge_regions(cv::Mat1i& labels, const WorkingCopy& wc, int target);

// Merges every region whose `area_of` (glass area) is under `min_area` into the neighbour
// of nearest colour; repeats until none is left or one region remains.
void absorb_small(cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& glass_weight,
                  double min_area);

// Cuttable pieces: splits regions larger than `max_area`, and regions of solidity under
// `min_solidity` (deep concavities), in two along their principal axis (2-means on the
// pixel positions), while the halves stay above `min_area`.
void split_pieces(cv::Mat1i& labels, double max_area, double min_solidity, double min_area);

// Mould's smoothing: erodes each region with a disc of `radius`, drops the fragments that
// keep less than `min_keep` pixels (and regions that vanish), and regrows the survivors into
// the freed pixels (a geodesic flood slowed by `grad`, so boundaries return to contours).
// Necks thinner than 2*radius are cut.
void mould_smooth(cv::Mat1i& labels, const cv::Mat1f& grad, double radius, double min_keep);

// Distance in working pixels from each pixel centre to the nearest boundary between labels
// (the midline between two pixels of different labels), CV_32F; exact Euclidean.
cv::Mat1f boundary_distance(const cv::Mat1i& labels);

// Renumbers labels 1..n in raster order of each region's first pixel; returns n.
int relabel(cv::Mat1i& labels);

// Solidity (area / convex-hull area, hull of the pixel squares) of each label 1..n.
std::vector<double> solidities(const cv::Mat1i& labels, int n);

} // namespace vitrail::seg
