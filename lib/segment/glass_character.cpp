#include "segment/glass_character.hpp"

#include "core/angles.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <vector>

namespace vitrail::seg {
// A named namespace, not an anonymous one: CharacterDrawing::Impl, declared in the header,
// holds these types (an anonymous namespace's types in such a class draw -Wsubobject-linkage
// in a unity build).
namespace glass_detail {

constexpr double deg = pi / 180.0;

// Stream ids of this file's random numbers: uniform(seed, stream(id, n), k).  choose_glass
// draws from a = 1..pieces and a = 1000003 + row; these are all at or above 2^40, and each
// effect has its own, so that one effect never moves another's random numbers.
enum StreamId : std::uint64_t {
  st_streaks = 1,
  st_streak_noise = 2,
  st_blown = 3,
  st_ripples = 4,
  st_ripple_noise = 5,
  st_ripple_swell = 6,
  st_hammer_offset = 7,
  st_hammer_cells = 8,
  st_bubbles = 9,
};
constexpr std::uint64_t stream(std::uint64_t id, std::uint64_t n) { return (id << 40) | n; }

// Consecutive numbers of one stream.
struct Draws {
  std::uint64_t seed, a, n = 0;
  double sym() { return uniform(seed, a, n++); }                  // [-1, 1)
  double unit() { return 0.5 * (uniform(seed, a, n++) + 1.0); }   // [0, 1)
};

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// A piece's place and shape at full size, from its working-size pixels: centroid, principal
// axes and the spread along them.  Coordinates are continuous full-size pixels (pixel x
// covers [x, x+1)), image y down.
struct PieceFrame {
  double cx = 0, cy = 0;
  double ux = 1, uy = 0;   // unit long axis
  double s1 = 1, s2 = 1;   // standard deviation along the long axis and across it
  double reach = 1;        // bound on the distance from the centroid to any pixel of the piece
  double area = 0;         // full pixels
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0; // bounding box
};

std::vector<PieceFrame> piece_frames(const WindowPlan& plan) {
  const std::size_t n = plan.pieces.size();
  struct Sums {
    double n = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  };
  std::vector<Sums> sum(n);
  for (int y = 0; y < plan.labels.rows; ++y)
    for (int x = 0; x < plan.labels.cols; ++x) {
      const int l = plan.labels(y, x);
      if (l <= 0 || static_cast<std::size_t>(l) >= n) continue;
      Sums& q = sum[static_cast<std::size_t>(l)];
      const double u = x + 0.5, v = y + 0.5;
      q.n += 1, q.x += u, q.y += v, q.xx += u * u, q.xy += u * v, q.yy += v * v;
      q.x0 = std::min(q.x0, x), q.y0 = std::min(q.y0, y), q.x1 = std::max(q.x1, x), q.y1 = std::max(q.y1, y);
    }
  const double s = plan.scale;
  std::vector<PieceFrame> out(n);
  for (std::size_t l = 1; l < n; ++l) {
    const Sums& q = sum[l];
    PieceFrame& f = out[l];
    if (q.n <= 0) continue;
    const double mx = q.x / q.n, my = q.y / q.n;
    const double cxx = q.xx / q.n - mx * mx + 1.0 / 12, cyy = q.yy / q.n - my * my + 1.0 / 12;
    const double cxy = q.xy / q.n - mx * my;
    const double theta = 0.5 * std::atan2(2 * cxy, cxx - cyy);
    const double mid = 0.5 * (cxx + cyy), dev = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    f.cx = mx * s, f.cy = my * s;
    f.ux = std::cos(theta), f.uy = std::sin(theta);
    f.s1 = std::sqrt(std::max(mid + dev, 1e-3)) * s;
    f.s2 = std::sqrt(std::max(mid - dev, 1e-3)) * s;
    f.area = q.n * s * s;
    f.x0 = q.x0 * s, f.y0 = q.y0 * s, f.x1 = (q.x1 + 1) * s, f.y1 = (q.y1 + 1) * s;
    double r = 0;
    for (double X : {f.x0, f.x1})
      for (double Y : {f.y0, f.y1}) r = std::max(r, std::hypot(X - f.cx, Y - f.cy));
    f.reach = r + 2 * s + 2;
  }
  return out;
}

// A smooth function of one coordinate, tabulated every pixel over [-half, half].
struct Profile {
  std::vector<float> v;
  double half = 0;
  double at(double t) const {
    const double i = std::clamp(t + half, 0.0, static_cast<double>(v.size() - 1));
    const std::size_t k = std::min(static_cast<std::size_t>(i), v.size() - 2);
    const double f = i - static_cast<double>(k);
    return v[k] + f * (v[k + 1] - v[k]);
  }
  double slope(double t) const { return at(t + 0.5) - at(t - 0.5); } // per pixel
};

// 1-D value noise: seeded lattice values in [-1, 1] every `spacing` pixels, Catmull-Rom
// between them, summed over octaves (spacing, weight); tabulated over [-half, half].
struct Octave {
  double spacing, weight;
};
Profile noise_profile(std::uint64_t seed, std::uint64_t a, double half, std::initializer_list<Octave> octaves) {
  Profile p;
  p.half = std::ceil(half) + 1;
  p.v.assign(static_cast<std::size_t>(2 * p.half) + 2, 0.0f);
  std::uint64_t o = 0;
  for (const Octave& oct : octaves) {
    ++o;
    const double sp = std::max(1.0, oct.spacing);
    auto lattice = [&](long long k) {
      return uniform(seed, a, (o << 36) + static_cast<std::uint64_t>(k + (1ll << 34)));
    };
    long long cached_k = std::numeric_limits<long long>::min();
    double p0 = 0, p1 = 0, p2 = 0, p3 = 0;
    for (std::size_t i = 0; i < p.v.size(); ++i) {
      const double t = (static_cast<double>(i) - p.half) / sp;
      const long long k = static_cast<long long>(std::floor(t));
      if (k != cached_k) {
        p0 = lattice(k - 1), p1 = lattice(k), p2 = lattice(k + 1), p3 = lattice(k + 2);
        cached_k = k;
      }
      const double x = t - static_cast<double>(k);
      const double c = 0.5 * (2 * p1 + (p2 - p0) * x + (2 * p0 - 5 * p1 + 4 * p2 - p3) * x * x +
                              (3 * p1 - p0 - 3 * p2 + p3) * x * x * x);
      p.v[i] += static_cast<float>(oct.weight * c);
    }
  }
  return p;
}

// Streaky glass, per piece: the streaks run along (dx, dy); across them a 1-D noise mixes
// the sheet's colour towards a lighter and a darker tone of slightly drifting hue, in
// absorbance (a colour c becomes c^e, which stays in [0, 1]), and the thickness with it.
struct Streaks {
  double dx = 1, dy = 0;      // along the streaks
  double swing[3] = {0, 0, 0}; // log of the absorbance factor per channel at full strength
  double thickness = 0;       // relative thickness swing at full strength
  double warp = 0, warp_k = 0, warp_phase = 0; // streaks meander a little
  Profile mix;                // -1..1 across the streaks
};

Streaks make_streaks(std::uint64_t seed, std::size_t l, const PieceFrame& f, double piece_side) {
  Streaks s;
  Draws d{seed, stream(st_streaks, l)};
  // Glaziers cut streaky glass so the streaks run along the piece: its long axis, +-30 deg.
  const double angle = std::atan2(f.uy, f.ux) + (pi / 6) * d.sym();
  s.dx = std::cos(angle), s.dy = std::sin(angle);
  // Some sheets are streakier than others; the swing is in log absorbance.
  const double sigma = (0.2 + 0.25 * d.unit()) * (0.4 + 0.6 * d.unit());
  for (double& c : s.swing) c = sigma * (1 + 0.3 * d.sym());
  s.thickness = 0.12 * d.sym();
  s.warp = 0.08 * piece_side * d.unit();
  s.warp_k = 2 * pi / (piece_side * (1.2 + d.unit()));
  s.warp_phase = 2 * pi * d.unit();
  s.mix = noise_profile(seed, stream(st_streak_noise, l), f.reach + s.warp + 2,
                        {{piece_side / 3, 0.55}, {piece_side / 7, 0.3}, {piece_side / 16, 0.15}});
  // Distinct bands rather than a soft blur: the noise through a smooth step.
  for (float& v : s.mix.v) v = static_cast<float>(2 * smoothstep(-0.4, 0.4, v) - 1);
  return s;
}

// Hand-blown sheet: a wedge and a swell or hollow over the piece, in units of its spread.
struct Blown {
  double wx = 0, wy = 0;       // wedge, per unit of the normalised coordinates
  double radial = 0, r0x = 0, r0y = 0;
};

Blown make_blown(std::uint64_t seed, std::size_t l) {
  Blown b;
  Draws d{seed, stream(st_blown, l)};
  const double dir = pi * d.sym(), amp = 0.6 * (0.5 + 0.5 * d.unit());
  b.wx = amp * std::cos(dir), b.wy = amp * std::sin(dir);
  b.radial = 0.4 * d.sym();
  b.r0x = 0.5 * d.sym(), b.r0y = 0.5 * d.sym();
  return b;
}

// -1..1 over the piece.  Across a long thin piece the unit is half the one along it at least:
// a sheet's thickness does not change faster across a strip because the strip was cut thin.
double blown_profile(const Blown& b, const PieceFrame& f, double X, double Y) {
  const double across = std::max(f.s2, 0.5 * f.s1);
  const double xi = (X * f.ux + Y * f.uy) / (2 * f.s1), eta = (Y * f.ux - X * f.uy) / (2 * across);
  const double rx = xi - b.r0x, ry = eta - b.r0y;
  return std::clamp(b.wx * xi + b.wy * eta + b.radial * (1 - rx * rx - ry * ry), -1.0, 1.0);
}

// Rippled glass, per piece: parallel ripples of wavelength `wavelength` whose phase
// meanders slowly along them.
struct Ripples {
  double tx = 1, ty = 0; // across the ripples
  double phase2 = 0;     // of the second harmonic (asymmetric ripples)
  Profile meander;       // radians, along the ripples
  Profile swell;         // relative amplitude, across the ripples: some ripples stand higher
};

// Hammered glass: a field of shallow round dimples (a jittered grid of centres, a smoothed
// Voronoi of paraboloid caps), the same pattern for the whole sheet but each piece cut from
// a different place of it.
struct Hammer {
  double cell = 8; // px
  int gw = 0, gh = 0;
  std::vector<float> fx, fy, curv; // per cell: centre (cell units) and curvature
  std::vector<double> ox, oy;      // per piece: where it was cut from the sheet (cell units)
  static constexpr double offset_cells = 48;
};

Hammer make_hammer(std::uint64_t seed, int W, int H, double cell, std::size_t pieces) {
  Hammer h;
  h.cell = cell;
  h.gw = static_cast<int>(std::ceil(W / cell + Hammer::offset_cells)) + 4;
  h.gh = static_cast<int>(std::ceil(H / cell + Hammer::offset_cells)) + 4;
  const std::size_t N = static_cast<std::size_t>(h.gw) * static_cast<std::size_t>(h.gh);
  h.fx.resize(N), h.fy.resize(N), h.curv.resize(N);
  for (int j = 0; j < h.gh; ++j) {
    Draws d{seed, stream(st_hammer_cells, static_cast<std::uint64_t>(j))};
    for (int i = 0; i < h.gw; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(h.gw) + static_cast<std::size_t>(i);
      h.fx[k] = static_cast<float>(i + 0.5 + 0.38 * d.sym());
      h.fy[k] = static_cast<float>(j + 0.5 + 0.38 * d.sym());
      h.curv[k] = static_cast<float>(1.0 + 0.3 * d.sym());
    }
  }
  h.ox.assign(pieces, 0), h.oy.assign(pieces, 0);
  for (std::size_t l = 1; l < pieces; ++l) {
    Draws d{seed, stream(st_hammer_offset, l)};
    h.ox[l] = 1 + (Hammer::offset_cells - 1) * d.unit();
    h.oy[l] = 1 + (Hammer::offset_cells - 1) * d.unit();
  }
  return h;
}

// Height (0 at a dimple's centre, about 0.25..0.4 on the ridges between dimples) and its
// gradient per cell, at (u, v) in cell units.
double hammer_height(const Hammer& h, double u, double v, double& gu, double& gv) {
  const int i = std::clamp(static_cast<int>(std::floor(u)), 1, h.gw - 2);
  const int j = std::clamp(static_cast<int>(std::floor(v)), 1, h.gh - 2);
  double hk[9], du[9], dv[9], kk[9], hmin = 1e300;
  int n = 0;
  for (int b = j - 1; b <= j + 1; ++b)
    for (int a = i - 1; a <= i + 1; ++a, ++n) {
      const std::size_t k = static_cast<std::size_t>(b) * static_cast<std::size_t>(h.gw) + static_cast<std::size_t>(a);
      du[n] = u - h.fx[k], dv[n] = v - h.fy[k], kk[n] = h.curv[k];
      hk[n] = kk[n] * (du[n] * du[n] + dv[n] * dv[n]);
      hmin = std::min(hmin, hk[n]);
    }
  // Smooth minimum (log-sum-exp): the ridges between dimples are rounded, not creased.
  constexpr double beta = 0.09;
  double sw = 0, su = 0, sv = 0;
  for (int k = 0; k < 9; ++k) {
    const double w = std::exp(-(hk[k] - hmin) / beta);
    sw += w, su += w * 2 * kk[k] * du[k], sv += w * 2 * kk[k] * dv[k];
  }
  gu = su / sw, gv = sv / sw;
  return hmin - beta * std::log(sw);
}

struct Bubble {
  double x, y;     // centre, full pixels
  double ax, ay;   // unit long axis
  double ra, rc;   // semi-axes, px
  double void_frac;
};

// Slopes of the face from a unit normal and back (draw_map's convention: N = (-sx, -sy, 1)
// normalised, window y up).
void add_slope(float* nx, float* ny, float* nz, std::size_t i, double gx_image, double gy_image) {
  const double z = nz[i];
  const double sx = -nx[i] / z + gx_image, sy = -ny[i] / z - gy_image;
  const double len = std::sqrt(sx * sx + sy * sy + 1.0);
  nx[i] = static_cast<float>(-sx / len);
  ny[i] = static_cast<float>(-sy / len);
  nz[i] = static_cast<float>(1.0 / len);
}

// The channels the character draws into, in one row of a map being drawn.
struct GlassRow {
  float* rgb[3];
  float *thick, *nx, *ny, *nz;
  const float* tile;
  GlassRow(const MapRows& rows, int y)
      : rgb{rows.row(ch_r, y), rows.row(ch_g, y), rows.row(ch_b, y)}, thick(rows.row(ch_thickness, y)),
        nx(rows.row(ch_nx, y)), ny(rows.row(ch_ny, y)), nz(rows.row(ch_nz, y)), tile(rows.row(ch_tile, y)) {}
};

} // namespace glass_detail
using namespace glass_detail;

Surface surface_from_name(const std::string& name) {
  if (name == "hammered") return Surface::hammered;
  if (name == "rippled") return Surface::rippled;
  return Surface::ream;
}

GlassCharacter glass_character(const SegmentParams& p) {
  GlassCharacter c;
  c.bubbles = p.bubbles;
  c.streaks = p.streaks;
  c.surface = surface_from_name(p.surface);
  c.surface_depth = p.surface_depth;
  c.blown = p.blown;
  return c;
}

void prepare_surface(WindowPlan& plan, const GlassCharacter& c) {
  if (c.surface != Surface::ream) {
    // Rolled glass has no ream: the drawn surface replaces it.
    plan.ream.setTo(0), plan.ream_dx.setTo(0), plan.ream_dy.setTo(0);
  } else if (c.surface_depth != 1.0) {
    plan.ream *= c.surface_depth, plan.ream_dx *= c.surface_depth, plan.ream_dy *= c.surface_depth;
  }
}

// Everything the character needs besides the pixels, planned once from the window plan: the
// per-piece streaks, blown wedges, hammer offsets and ripples, and every seed's place.
struct CharacterDrawing::Impl {
  GlassCharacter c;
  int W = 0, H = 0;
  std::size_t n = 0;
  std::vector<PieceFrame> frames;
  std::vector<Streaks> streaks;
  std::vector<Blown> blown;
  Hammer hammer;
  std::vector<Ripples> ripples;
  double hammer_tilt = 0, ripple_k = 0, ripple_amp = 0;
  struct Seed {
    std::size_t l;
    Bubble b;
  };
  std::vector<Seed> seeds; // in order of piece, then of placement
};

CharacterDrawing::CharacterDrawing(const WindowPlan& plan, const GlassCharacter& c, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.c = c;
  if (!c.draws()) return;
  const int W = plan.width, H = plan.height;
  m.W = W, m.H = H;
  const std::size_t n = plan.pieces.size();
  m.n = n;
  m.frames = piece_frames(plan);
  const std::vector<PieceFrame>& frames = m.frames;
  const double lead = plan.lead_width;
  const double piece_side = std::sqrt(static_cast<double>(W) * H / static_cast<double>(std::max<std::size_t>(1, n - 1)));

  if (c.streaks > 0)
    for (std::size_t l = 0; l < n; ++l)
      m.streaks.push_back(l == 0 ? Streaks{} : make_streaks(seed, l, frames[l], piece_side));
  if (c.blown > 0)
    for (std::size_t l = 0; l < n; ++l) m.blown.push_back(make_blown(seed, l));

  // Rolled surfaces: the pattern's size follows the lead (a came is about as wide as a
  // hammer's dimple or a ripple) and stays well under the size of a piece.
  const double pattern = std::max(4.0, std::min(2.2 * lead, piece_side / 4));
  if (c.surface == Surface::hammered) m.hammer = make_hammer(seed, W, H, pattern, n);
  if (c.surface == Surface::rippled)
    for (std::size_t l = 0; l < n; ++l) {
      Ripples r;
      if (l > 0) {
        Draws d{seed, stream(st_ripples, l)};
        const double angle = pi * d.sym();
        r.tx = std::cos(angle), r.ty = std::sin(angle);
        r.phase2 = 2 * pi * d.unit();
        r.meander = noise_profile(seed, stream(st_ripple_noise, l), frames[l].reach,
                                  {{3 * pattern, 1.2}, {8 * pattern, 1.6}});
        r.swell = noise_profile(seed, stream(st_ripple_swell, l), frames[l].reach,
                                {{2.5 * pattern, 0.3}, {7 * pattern, 0.3}});
        for (float& v : r.swell.v) v += 1.0f;
      }
      m.ripples.push_back(std::move(r));
    }
  // Tilt of the face on a dimple's rim or a ripple's flank (gentler than a seed's lens).
  m.hammer_tilt = std::tan(11 * deg) * c.surface_depth;
  const double ripple_tilt = std::tan(11 * deg) * c.surface_depth;
  m.ripple_k = 2 * pi / pattern;
  m.ripple_amp = ripple_tilt / (m.ripple_k * 1.5); // px of height per unit of H

  if (c.bubbles <= 0) return;
  // Seeds: small bubbles of air caught in the sheet, as many per piece as its share of the
  // window's area (some sheets seedier than others), sized from a fraction of the came's
  // width to about one and a half, a few larger; drawn out along the streaks.  Each is a
  // void (thinner glass), a tiny concave lens (the face tilts towards its centre, up to
  // ~40 deg at the rim: a bright and a dark crescent once lit) and a rim that scatters light
  // out of the beam (darker, greyer).  All of each seed lies in its piece, clear of the lead.
  const double mean_area = std::max(1.0, static_cast<double>(W) * H / static_cast<double>(n - 1));
  const double s = plan.scale;
  const int w = plan.labels.cols, h = plan.labels.rows;
  // The border came's width when the plan has its geometry (a plan made in a test may not).
  const double frame_came = plan.geometry.frame_width > 0 ? plan.geometry.frame_width : lead;
  std::vector<Bubble> placed;
  for (std::size_t l = 1; l < n; ++l) {
    const PieceFrame& f = frames[l];
    if (f.area <= 0) continue;
    // Clear of the widest came round the piece (an outline's is wider than the others).
    double half = lead / 2;
    if (l < plan.geometry.outlines.size())
      for (const auto& outline : plan.geometry.outlines[l])
        for (const CurveUse& u : outline) half = std::max(half, plan.geometry.curves[static_cast<std::size_t>(u.curve)].width / 2);
    Draws d{seed, stream(st_bubbles, l)};
    // Some sheets are seedier than others; the count is rounded at random (not Poisson), so
    // that the window holds close to the mean asked for.
    const double expected = c.bubbles * f.area / mean_area * (0.4 + 1.2 * d.unit());
    const int count = static_cast<int>(std::floor(expected + d.unit()));
    placed.clear();
    for (int b = 0; b < count; ++b)
      for (int attempt = 0; attempt < 24; ++attempt) {
        // The same number of draws every attempt, whether it is kept or not.
        const double big = d.unit(), size = d.unit(), stretch = d.unit(), px = d.unit(), py = d.unit();
        const double D = big < 0.92 ? lead * (0.3 + 1.2 * size * size) : lead * (1.5 + size);
        Bubble bu;
        bu.rc = std::max(0.6, D / 2);
        bu.ra = bu.rc * (c.streaks > 0 ? 1 + c.streaks * (0.4 + 0.8 * stretch) : 1.0);
        if (c.streaks > 0) bu.ax = m.streaks[l].dx, bu.ay = m.streaks[l].dy;
        else bu.ax = 1, bu.ay = 0;
        bu.void_frac = std::clamp(0.25 + 0.2 * D / lead, 0.25, 0.7);
        bu.x = f.x0 + px * (f.x1 - f.x0), bu.y = f.y0 + py * (f.y1 - f.y0);
        const int wx = std::min(w - 1, static_cast<int>(bu.x / s)), wy = std::min(h - 1, static_cast<int>(bu.y / s));
        if (plan.labels(wy, wx) != static_cast<int>(l)) continue;
        const double margin = bu.ra + 1.5;
        const double inside = plan.boundary(wy, wx) * s - half - 0.75 * s;
        const double frame = std::min({bu.x, W - bu.x, bu.y, H - bu.y}) - frame_came;
        if (inside < margin || frame < margin) continue;
        bool clear = true;
        for (const Bubble& o : placed) clear = clear && std::hypot(o.x - bu.x, o.y - bu.y) >= o.ra + bu.ra + 3;
        if (!clear) continue;
        placed.push_back(bu);
        break;
      }
    for (const Bubble& bu : placed) m.seeds.push_back({l, bu});
  }
}

CharacterDrawing::~CharacterDrawing() = default;

CharacterReport CharacterDrawing::report() const { return {static_cast<int>(impl_->seeds.size())}; }

void CharacterDrawing::apply(const MapRows& rows, int y0, int y1, int threads) const {
  const Impl& m = *impl_;
  const GlassCharacter& c = m.c;
  if (!c.draws()) return;
  const int W = m.W;
  const std::size_t n = m.n;
  const bool per_pixel = c.streaks > 0 || c.blown > 0 || c.surface != Surface::ream;
  if (per_pixel) parallel_rows(y1 - y0, threads, [&](int r0, int r1) {
    for (int y = y0 + r0; y < y0 + r1; ++y) {
      const GlassRow g(rows, y);
      float* const* rgb = g.rgb;
      float *thick = g.thick, *nx = g.nx, *ny = g.ny, *nz = g.nz;
      const float* tile = g.tile;
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(x);
        const std::size_t l = static_cast<std::size_t>(tile[i]);
        if (l == 0 || l >= n) continue;
        const PieceFrame& f = m.frames[l];
        const double X = x + 0.5 - f.cx, Y = y + 0.5 - f.cy;
        double factor = 1; // of the thickness
        if (c.blown > 0) factor *= 1 + 0.4 * c.blown * blown_profile(m.blown[l], f, X, Y);
        if (c.streaks > 0) {
          const Streaks& s = m.streaks[l];
          const double along = X * s.dx + Y * s.dy;
          const double across = Y * s.dx - X * s.dy + s.warp * std::sin(s.warp_k * along + s.warp_phase);
          const double mix = c.streaks * s.mix.at(across);
          for (int ch = 0; ch < 3; ++ch) {
            const double v = rgb[ch][i];
            if (v > 0 && v < 1) rgb[ch][i] = static_cast<float>(std::pow(v, std::exp(mix * s.swing[ch])));
          }
          factor *= 1 + s.thickness * mix;
        }
        if (c.surface == Surface::hammered) {
          double gu = 0, gv = 0;
          const double u = (x + 0.5) / m.hammer.cell + m.hammer.ox[l], v = (y + 0.5) / m.hammer.cell + m.hammer.oy[l];
          const double h = hammer_height(m.hammer, u, v, gu, gv);
          add_slope(nx, ny, nz, i, m.hammer_tilt * gu, m.hammer_tilt * gv);
          factor *= 1 + 0.05 * c.surface_depth * (std::clamp(h / 0.3, 0.0, 1.0) * 2 - 1); // thin in the dimples
        } else if (c.surface == Surface::rippled) {
          const Ripples& r = m.ripples[l];
          const double t = X * r.tx + Y * r.ty, a = Y * r.tx - X * r.ty;
          const double p1 = m.ripple_k * t + r.meander.at(a), p2 = 2 * p1 + r.phase2;
          const double h = std::sin(p1) + 0.25 * std::sin(p2);
          const double dh = std::cos(p1) + 0.5 * std::cos(p2);
          const double A = r.swell.at(t);
          const double dt = m.ripple_amp * (A * dh * m.ripple_k + r.swell.slope(t) * h);
          const double da = m.ripple_amp * A * dh * r.meander.slope(a);
          add_slope(nx, ny, nz, i, dt * r.tx - da * r.ty, dt * r.ty + da * r.tx);
          factor *= 1 + 0.04 * c.surface_depth * A * h / 1.25;
        }
        thick[i] = static_cast<float>(std::max(0.05, thick[i] * factor));
      }
    }
  });

  // The seeds that reach these rows, each stamped on its own piece's pixels.
  const double lens = 40 * deg;
  for (const Impl::Seed& sd : m.seeds) {
    const Bubble& bu = sd.b;
    const int bx0 = std::max(0, static_cast<int>(bu.x - bu.ra - 2)), bx1 = std::min(W - 1, static_cast<int>(bu.x + bu.ra + 2));
    const int by0 = std::max(y0, static_cast<int>(bu.y - bu.ra - 2)), by1 = std::min(std::min(m.H - 1, y1 - 1), static_cast<int>(bu.y + bu.ra + 2));
    for (int y = by0; y <= by1; ++y) {
      const GlassRow g(rows, y);
      float* const* rgb = g.rgb;
      float *thick = g.thick, *nx = g.nx, *ny = g.ny, *nz = g.nz;
      const float* tile = g.tile;
      for (int x = bx0; x <= bx1; ++x) {
        const std::size_t i = static_cast<std::size_t>(x);
        if (static_cast<std::size_t>(tile[i]) != sd.l) continue;
        const double qx = x + 0.5 - bu.x, qy = y + 0.5 - bu.y;
        const double qa = (qx * bu.ax + qy * bu.ay) / bu.ra, qc = (qy * bu.ax - qx * bu.ay) / bu.rc;
        const double rho = std::sqrt(qa * qa + qc * qc);
        const double cover = std::clamp((1 - rho) * bu.rc + 0.5, 0.0, 1.0); // anti-aliased rim
        if (cover <= 0) continue;
        const double ri = std::min(rho, 1.0);
        thick[i] = static_cast<float>(thick[i] * (1 - cover * bu.void_frac * std::sqrt(1 - ri * ri)));
        if (rho > 1e-9) {
          // Gradient of rho, image coordinates: the radial direction of the ellipse.
          const double ga = qa / bu.ra, gc = qc / bu.rc;
          double gx = ga * bu.ax - gc * bu.ay, gy = ga * bu.ay + gc * bu.ax;
          const double gl = std::hypot(gx, gy);
          const double tilt = cover * std::tan(lens * std::pow(ri, 1.5));
          gx *= tilt / gl, gy *= tilt / gl;
          add_slope(nx, ny, nz, i, gx, gy);
        }
        const double ring = cover * std::exp(-((rho - 0.8) / 0.22) * ((rho - 0.8) / 0.22));
        const double lum = 0.2126 * rgb[0][i] + 0.7152 * rgb[1][i] + 0.0722 * rgb[2][i];
        for (int ch = 0; ch < 3; ++ch) {
          const double v = rgb[ch][i];
          rgb[ch][i] = static_cast<float>(std::clamp((v + (lum - v) * 0.5 * ring) * (1 - 0.45 * ring), 0.0, 1.0));
        }
      }
    }
  }
}

CharacterReport add_glass_character(MapSource& map, const WindowPlan& plan, const GlassCharacter& c,
                                    std::uint64_t seed, int threads) {
  if (!c.draws()) return {};
  const CharacterDrawing drawing(plan, c, seed);
  MapRows rows;
  rows.width = map.width();
  for (int ch = 0; ch < map_channel_count; ++ch) rows.ch[ch] = map.planes.plane(ch);
  drawing.apply(rows, 0, map.height(), threads);
  return drawing.report();
}

} // namespace vitrail::seg
