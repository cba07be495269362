// Faces in the photo, for the painter: a face in a window is drawn in paint (its eyes, brows,
// nose and mouth traced finer than any other detail), and its pieces are kept few, so that
// lead does not cut across the features.  The detectors are OpenCV's Haar cascades for human
// and cat faces, read from Debian's opencv-data (/usr/share/opencv4/haarcascades, or
// VITRAIL_CASCADE_DIR).
#pragma once

#include "segment/tiling.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace vitrail::seg {

struct FaceSearch {
  std::vector<cv::Rect> faces; // in working pixels, sorted (deterministic at any thread count)
  std::string missing;         // why no search ran (no cascade files), else empty
};

// Searches the working copy's RGB photo (WorkingCopy::rgb8); it needs nothing else of the
// working copy, so segment runs it beside the simplification.
FaceSearch find_faces(const cv::Mat& rgb8);

// A face is one piece of glass, as glaziers cut it, with its features painted: for each face,
// the piece under its centre and every piece joined to it that lies mostly (over half its
// area) inside the face's core (the ellipse inscribed in the detector's box, reaching down to the
// chin) become one
// piece, so that no lead runs across the eyes or the mouth.  Returns the pieces merged away.
int merge_face_pieces(cv::Mat1i& labels, const std::vector<cv::Rect>& faces);

} // namespace vitrail::seg
