// Where the window needs small pieces: a glazier spends pieces on the subject (its form, its
// detail, its faces) and cuts the plain background in large sheets.  The density is a field
// over the working copy, mean 1, that the tiling's seeds, merging and splitting follow: a
// region of density 2 ends in pieces of about half the mean area.
#pragma once

#include "segment/subject.hpp"
#include "segment/tiling.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace vitrail::seg {

// The detail of the photo at the scale of pieces (the gradient magnitude of its CIELAB
// lightness, smoothed by a Gaussian of sigma 1% of the longer side: form, not texture),
// raised round each face (hair, ears, collar: the head's silhouette), brought down to the
// plain ground's where the photo is plain on one side of a lone edge (plain_side_detail: no
// ring of small pieces beside a smooth outline), and held inside and round each small subject
// (subject.hpp) to pieces that survive the cutting.  Contrib's
// spectral-residual saliency was tried as a further term and lowered the correlation of
// pieces with detail on busy photos (a footballer before a crowd), so it is not used.
// `focus` (--focus) is the strength: 0 gives a flat field of 1s; the contrast grows with it.
// Deterministic, independent of the thread count.
cv::Mat1f piece_density(const WorkingCopy& wc, const std::vector<cv::Rect>& faces, const Subject& subject, double focus);

// How busy the photo is on its plainer side: the colour gradient of the simplified photo
// (Delta E per pixel) averaged over each of the four squares of 1.2% of the longer side that
// have the pixel at a corner, and the least of the four (Kuwahara's rule).  Beside a lone edge
// (a fish's silhouette on water, a horizon) one square lies wholly on the plain side, and the
// pixel reads plain; in a texture (a crowd, foliage, ripples) every square is busy.
cv::Mat1f plain_side_detail(const WorkingCopy& wc);

} // namespace vitrail::seg
