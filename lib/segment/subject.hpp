// What the photo is about: the parts of it that differ from their surroundings, as a studio
// designer picks the subject out of a photo before drawing a line (glazier-notes: the subject
// first).  A kite in a sky, a ladybird on a leaf, a small figure in a field, a fish in its
// water: each is a region whose colours are rare near it and gathered in one place.
#pragma once

#include "segment/tiling.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace vitrail::seg {

struct Subject {
  cv::Mat1i parts;             // over the working copy: k inside subject k (1..boxes.size()), else 0
  std::vector<cv::Rect> boxes; // each subject's bounding box, working pixels
  std::vector<double> areas;   // each subject's area, working pixels
  double area_fraction = 0;    // the subjects' share of the working copy
};

// The subjects of a photo, by region contrast (Perazzi, Krähenbühl, Pritch & Hornung,
// "Saliency Filters", 2012) on a grid of 48 cells along the longer side of the photo's CIELAB:
// a cell is salient when its colour is far from the colours near it (uniqueness) and its colour
// is not spread over the whole frame (distribution).  Cells that are also at least
// `min_contrast` Delta E (rms) from those round them, and well above the frame's mean saliency,
// make the mask (interpolated to the working copy's pixels); a part of it smaller than
// `min_fraction` of the frame, or a mask over `max_fraction` of it (then nothing stands out), is
// no subject.  About 10-20 ms on a working copy.  Deterministic.
// It is used to keep a small subject's pieces (piece_density.hpp) and is reported in --json
// (tiling.subjects).
Subject find_subject(const WorkingCopy& wc, double min_fraction = 0.002, double max_fraction = 0.35,
                     double min_contrast = 18.0);

} // namespace vitrail::seg
