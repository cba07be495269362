// The glass a piece shows, from the window's one geometry (issue 17, item 1): the piece's
// outline less the face of every came over it.  Where the two sides of a piece come closer
// than its cames are wide, the cames meet over the glass and the piece's glass falls into
// separate bodies: lit from behind, the smaller ones are points of light in the lead, and the
// pattern still draws them as one piece.  Such a pinch is found here, on the curves, and
// mended on the labels before the map is drawn (mend_stray_glass), so that the map drawn from
// the curves is one body of glass per piece with no fill after it.
#pragma once

#include "segment/planar_tiling.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace vitrail::seg {

struct StrayBody {
  int piece = 0;
  std::vector<Pt> outline; // its outer outline (full pixels)
  double area = 0;         // full pixels squared
  bool thread = false;     // a thread of glass thinner than a pixel, not a body apart
};

struct GlassBodies {
  // Per piece (index 0 unused): how many bodies its glass falls into (0 for a piece the lead
  // covers whole), and how many threads it has.
  std::vector<int> bodies, threads;
  std::vector<StrayBody> stray; // every body beyond each piece's largest, and every thread, by piece
  int pinched_pieces() const;   // pieces in more than one body
  int threaded_pieces() const;  // pieces with a thread
};

// The bodies of each piece's glass: the piece's outlines less every came's face (the curve
// widened by half its width each side, round at the ends, as draw_tiling covers it).  The map
// shades a pixel by its centre's distance to the came's edge, so any glass, however small,
// lights the pixels within half a pixel of it: bodies of `min_area` (full pixels squared, the
// Clipper integers' noise) or more count.  Glass narrower than a pixel is drawn as isolated dim
// pixels and breaks, so the glass is also looked at with each came's face wider by `thread`
// on each side (a body hanging by a thread narrower than 2 * thread is a body apart), and the
// parts of the glass that this look's opening loses, `min_thread_length` long or more, are
// threads: a tail where two cames run side by side at about their width, or a corner sharper
// than about 23 degrees.  Deterministic.
GlassBodies glass_bodies(const PlanarTiling& t, double thread = 0.5, double min_area = 1e-3,
                         double min_thread_length = 2.5);

// Mends the pinches and threads on the labels (working size; `scale` full pixels per working
// pixel): the part of each piece beyond a pinch, or along a thread (its pixels within reach of
// a stray body: the body widened by `reach` full pixels, enough to take it to the lead's
// centreline), goes to the neighbours it touches, or, when it has at least `min_area` working
// pixels, becomes a piece of its own.  Returns the pieces changed; the labels keep their numbers (new pieces get new
// ones above them): relabel after.
int mend_stray_glass(cv::Mat1i& labels, const GlassBodies& b, double scale, double reach, double min_area);

} // namespace vitrail::seg
