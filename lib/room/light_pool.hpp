// The light pool (issue 7, the paper's Fig. 9 future work): the coloured light that the lit
// window throws on the floor and walls of the room behind it.
//
// Input is the beam: per window-map pixel, the light that passes straight through the glass
// along the light's direction, as irradiance measured normal to the beam (the caller computes
// it from the model: E * light colour * transmittance * coverage, lead = 0; for a point light
// it already includes the 1/r^2 from the light to that window pixel).  The beam is sampled
// bilinearly over the window rectangle (pixel centres as in docs/geometry.md, clamped to
// the edge pixels inside the rectangle, 0 outside it: the wall is opaque), so its integral
// over the window equals the pixel sum exactly.
//
// A room point q with normal n receives beam(p) * max(0, n.L) from the window point p where
// the ray from q towards the light crosses z = 0 (and, for a point light, times
// (r_window / r_q)^2, the distances from the light).  A directional light (the sun) is not a
// point: its disc of sun_radius_deg (0.53 deg across) is sampled by `disc_samples`
// directions on a Vogel (golden-angle) spiral, so the shadows of the lead and the pool's
// edges get the sun's penumbra, d * 0.53 deg wide at a distance d from the window.  Inside
// the room box nothing else occludes (the box is convex).  All of it is deterministic.
#pragma once

#include "core/planes.hpp"
#include "params/vec3.hpp"
#include "room/room_geometry.hpp"

#include <vector>

namespace vitrail {

struct PoolLight {
  bool is_point = false;
  Vec3 dir;                      // unit, from the window towards the light; lit when dir.z < 0
  Vec3 pos;                      // point light, metres (lit when pos.z < 0)
  double sun_radius_deg = 0.2665; // the sun's disc: 0.53 deg across
  int disc_samples = 32;         // directions over the disc (a point light: positions over a
                                 // floor pixel's footprint)
};

// Bilinear sample of a window-resolution image (any channel count >= 3; the first three are
// read) at window-plane point (x, y) in metres, for a window of w x h metres: 0 outside the
// rectangle |x| <= w/2, |y| <= h/2.  An empty image samples as 0.
Vec3 sample_window(const LinearRGB& image, double window_w_m, double window_h_m, double x,
                   double y);

// The beam's light in the room, the one function that both the floor pool and the scene's
// walls use.  Keeps a reference to `beam`: the beam must outlive it.
class DirectBeam {
public:
  DirectBeam(const LinearRGB& beam, const RoomGeometry& room, const PoolLight& light);

  // False when no light can come through the window (light behind the wall, empty beam).
  bool lit() const { return lit_; }
  // Irradiance (linear RGB, relative to the light's) on a surface at q with unit normal n,
  // averaged over the sun's disc.
  Vec3 irradiance(const Vec3& q, const Vec3& n) const;
  // The same averaged over a pixel footprint as well: sample k sits at q + a_k*du + b_k*dv
  // with (a_k, b_k) a fixed low-discrepancy pattern in [-0.5, 0.5)^2 (box-filters a pixel
  // with the same samples that spread over the disc).
  Vec3 irradiance_over(const Vec3& q, const Vec3& n, const Vec3& du, const Vec3& dv) const;

  // The disc directions (unit vectors towards the light); one (dir) for a point light.
  const std::vector<Vec3>& directions() const { return dirs_; }

private:
  Vec3 one_sample(const Vec3& q, const Vec3& n, int k) const;
  bool may_reach(const Vec3& q, const Vec3& n) const;

  const LinearRGB* beam_;
  double w_, h_;
  bool point_;
  Vec3 pos_, centre_;
  std::vector<Vec3> dirs_;
  std::vector<double> jit_a_, jit_b_;
  double spread_tan_ = 0; // tan of the disc's radius, plus a little
  double margin_m_ = 0;   // two beam pixels, in metres
  bool lit_ = false;
};

// Flux through the window (W-equivalent per channel, relative to the light's): the sum of
// beam * pixel area * |L.z| (L per pixel for a point light).  0 when the window is not lit.
Vec3 window_power(const LinearRGB& beam, const RoomGeometry& room, const PoolLight& light);

// The floor image's grid: the whole floor x in [-W/2, W/2], z in [0, D]; column 0 at
// x = -W/2, row 0 at z = 0 (the window wall at the top), the longer side `floor_px` pixels.
// Pixels are square to within half a pixel over the shorter side (the grid spans the floor
// exactly): pixel (i, j) is centred at x = -W/2 + (i + 0.5) px_x_m, z = (j + 0.5) px_z_m.
struct FloorFrame {
  int width = 0, height = 0;
  double px_x_m = 0, px_z_m = 0; // pixel size in metres
  double x0_m = 0;               // x of column 0's left edge: -W/2
  // Metres at a continuous column / row (a pixel's centre is at i + 0.5).
  double x_of(double col) const { return x0_m + col * px_x_m; }
  double z_of(double row) const { return row * px_z_m; }
};
FloorFrame floor_frame(const RoomGeometry& room, int floor_px);

// The light pool: plan view of the floor (normal (0,1,0)), value = irradiance on the floor
// (3 planes, linear, relative to the light's).  No ambient: it is the pool alone.  Each
// pixel averages disc_samples samples spread over both the sun's disc and the pixel.
LinearRGB render_floor_pool(const LinearRGB& beam, const RoomGeometry& room,
                            const PoolLight& light, int floor_px, int threads);

// Statistics of a floor pool image for --json.  Power in W-equivalent relative to the
// light's (irradiance * area); the centroid and peak weigh by luminance (Rec. 709).
struct PoolStats {
  bool lit = false;        // any light on the floor
  Vec3 floor_power;        // sum of irradiance * pixel area, per channel
  Vec3 window_power;       // as passed in (window_power() of the same beam)
  double floor_fraction = 0; // luminance of floor_power / luminance of window_power (0..1)
  double centroid_x_m = 0, centroid_z_m = 0;
  double peak_irradiance = 0; // luminance
  // Bounding box of the pixels at >= 1% of the peak luminance, in metres (pixel edges).
  double min_x_m = 0, max_x_m = 0, min_z_m = 0, max_z_m = 0;
};
PoolStats floor_pool_stats(const LinearRGB& floor, const RoomGeometry& room,
                           const Vec3& window_power);

} // namespace vitrail
