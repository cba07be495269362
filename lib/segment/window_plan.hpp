// The window as designed on the working copy, ready to be drawn at full size: the pieces
// (labels), the distance to their boundaries, and each piece's sheet of glass.
#pragma once

#include "mapsource/map_source.hpp"
#include "segment/grisaille.hpp"
#include "segment/palette.hpp"
#include "segment/planar_tiling.hpp"
#include "segment/tiling.hpp"

#include <cstdint>
#include <vector>

namespace vitrail::seg {

struct PieceGlass {
  float shown[3] = {1, 1, 1}; // the colour the piece shows in the default light, linear: the
                              // glass chosen for it at its thickness (lit_glass.hpp)
  float rgb[3] = {1, 1, 1}; // transmittance C_g at the reference thickness, linear, solved
                            // from `shown` (solve_lit_glass)
  float thickness_mm = 3;   // sheet thickness at the piece's centre
  float tilt_x = 0, tilt_y = 0; // slope of the piece's outer face (a wedge of blown glass)
  int glass = -1;           // palette index, -1 for 'photo'
  Lab mean;                 // CIELAB mean of the photo over the piece
  double palette_delta_e = 0; // CIE76 from `mean` to the sheet chosen for it (0 for 'photo')
};

struct WindowPlan {
  int width = 0, height = 0; // full size
  double scale = 1;          // full pixels per working pixel
  double lead_width = 2;     // full pixels
  double ref_thickness_mm = 3;
  cv::Mat1i labels;          // working size, 1..n
  cv::Mat1f boundary;        // working size: distance to the nearest label boundary
  PlanarTiling geometry;     // full size: the pieces' shared, faired curves (the lead is drawn
                             // from them, and the cartoon)
  cv::Mat1f ream_dx, ream_dy, ream; // working size: slopes and height of the ream texture
  std::vector<PieceGlass> pieces;   // indexed by label (0 unused)
  Grisaille paint;                  // the painted detail (off: no paint channel)
};

// Per-piece glass (the sheet from the palette and its thickness, hence `shown`; the tilt)
// and the ream texture, seeded.  `rgb` is left for solve_lit_glass().
void choose_glass(WindowPlan& plan, const WorkingCopy& wc, const Palette& palette,
                  std::uint64_t seed, double variation);

// Draws the map source at full size (coverage anti-aliased along every boundary and round
// the frame, and the grisaille when the plan has it), then fills with lead any bit of glass cut off from the rest of its piece, so
// that every pixel is lead or belongs to exactly one connected piece.
MapSource draw_map(const WindowPlan& plan, double variation, int threads);

// Rows [y0, ...) of every channel of a map being drawn, anywhere in memory: channel c's row
// y is at ch[c] + (y - y0) * width (a whole map's planes, or a strip of them).
struct MapRows {
  int width = 0, y0 = 0;
  float* ch[map_channel_count] = {};
  float* row(int c, int y) const { return ch[c] + static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(width); }
};

// draw_map in two passes, so that a large map need never be held whole.  The constructor
// draws every piece's coverage and id at full size and removes the glass cut off from its
// piece (8 bytes a pixel, kept, and 5 more while it runs); draw_rows then draws every channel
// of any rows, in any order, from them.  draw_map is this with one strip of all the rows.
class MapDrawing {
public:
  MapDrawing(const WindowPlan& plan, double variation, int threads);
  ~MapDrawing();
  MapDrawing(const MapDrawing&) = delete;
  MapDrawing& operator=(const MapDrawing&) = delete;

  void draw_rows(int y0, int y1, const MapRows& out, int threads) const;
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::int32_t>& tiles() const { return tiles_; }  // 0 on lead
  const std::vector<float>& coverage() const { return coverage_; } // the map's A
  struct Setup;

private:
  std::unique_ptr<Setup> setup_;
  int width_ = 0, height_ = 0;
  std::vector<std::int32_t> tiles_;
  std::vector<float> coverage_;
};

// splitmix64: the seeded, order-independent random numbers of the glass.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
inline double uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b) { // [-1, 1)
  const std::uint64_t h = mix64(seed ^ mix64(a * 0x100000001b3ull + mix64(b)));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

} // namespace vitrail::seg
