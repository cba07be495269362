// The region adjacency graph of a label image: per region its size and colour sums, per
// pair of neighbours the shared boundary length and the gradient summed along it.  Merging
// two regions is O(degree); stale heap entries are recognised by a per-region stamp.
#pragma once

#include "segment/tiling.hpp"

#include <map>
#include <vector>

namespace vitrail::seg {

struct Boundary {
  double length = 0;   // 4-adjacent pixel pairs across it
  double grad_sum = 0; // gradient summed over those pairs
};

class RegionGraph {
public:
  // `weight` (optional, CV_32F) counts each pixel's contribution to the region's area.
  RegionGraph(const cv::Mat1i& labels, const WorkingCopy& wc, const cv::Mat1f& weight = {});

  int size() const { return static_cast<int>(n_.size()); }
  bool alive(int r) const { return alive_[r]; }
  double area(int r) const { return n_[r]; }
  double weight(int r) const { return w_[r]; }
  int stamp(int r) const { return stamp_[r]; }
  const std::map<int, Boundary>& neighbours(int r) const { return adj_[r]; }
  double colour_distance2(int a, int b) const;

  // Merges b into a.
  void merge(int a, int b);
  // Writes the merged labels back (each pixel gets its surviving region).
  void apply(cv::Mat1i& labels) const;

private:
  int find(int r) const;
  std::vector<double> n_, w_;
  std::vector<cv::Vec3d> sum_;
  std::vector<std::map<int, Boundary>> adj_;
  std::vector<int> stamp_;
  std::vector<char> alive_;
  mutable std::vector<int> parent_;
};

} // namespace vitrail::seg
