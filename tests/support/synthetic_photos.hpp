// Photos no test has seen before, made from a seed: the tiling and the glass are held to
// their contracts on these as well as on the shipped photos, so that the defaults are not
// tuned to data/ alone.
#pragma once

#include "segment/photo.hpp"
#include "support/window_measures.hpp"

#include <string>
#include <vector>

namespace vitrail::test {

// Overlapping shapes of random colours on a gradient sky, with noise and a texture.
Photo blob_photo(unsigned seed, int width, int height);

// A dark scene: deep coloured shapes (purple, green, red, blue, brown, L* 15-35) and a truly
// neutral dark grey one, on near black.  The shapes' colours, in that order, for the tests:
struct DarkPatch {
  int x0, y0, x1, y1; // the patch, pixels
  double L, a, b;     // its CIELAB colour
};
Photo dark_photo(int width, int height, std::vector<DarkPatch>* patches = nullptr);

// A small subject on a plain ground (issue 28): a kite of four saturated hues (red, orange,
// green, purple) on a blue sky gradient, on `subject_fraction` of the frame; or a magenta
// fish (body, fin and tail) on purple water.  `box` gets the subject's bounding box.  Both
// have a little noise, as a photo does.
struct SubjectBox {
  int x0, y0, x1, y1; // pixels, x1 and y1 exclusive
};
Photo kite_photo(int width, int height, double subject_fraction, SubjectBox* box = nullptr);
Photo fish_photo(int width, int height, SubjectBox* box = nullptr);
// A sky gradient with noise and nothing in it.
Photo plain_sky_photo(int width, int height);

// A photo as the window measures take it.
RgbImage as_rgb(const Photo& photo);

// Writes a photo as a PNG (for the command line).
void write_photo_png(const Photo& photo, const std::string& path);

} // namespace vitrail::test
