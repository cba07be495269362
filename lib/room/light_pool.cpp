#include "room/light_pool.hpp"

#include "core/angles.hpp"
#include "core/parallel.hpp"
#include "room/vec_math.hpp"

#include <algorithm>
#include <cmath>

namespace vitrail {
namespace rm = room_math;
namespace {

constexpr double golden_angle = 2.39996322972865332; // pi * (3 - sqrt(5))
// The R2 sequence (Roberts 2018): the plastic number's 2D low-discrepancy lattice.
constexpr double r2_a1 = 0.75487766624669276;
constexpr double r2_a2 = 0.56984029099805327;

double frac(double v) { return v - std::floor(v); }

} // namespace

Vec3 sample_window(const LinearRGB& image, double window_w_m, double window_h_m, double x,
                   double y) {
  if (image.empty() || image.channels() < 3) return {0, 0, 0};
  if (!(std::fabs(x) <= 0.5 * window_w_m) || !(std::fabs(y) <= 0.5 * window_h_m))
    return {0, 0, 0};
  const int W = image.width(), H = image.height();
  // Continuous pixel coordinates: pixel (i, j)'s centre is at u = i, v = j.
  const double u = std::clamp((x / window_w_m + 0.5) * W - 0.5, 0.0, double(W - 1));
  const double v = std::clamp((0.5 - y / window_h_m) * H - 0.5, 0.0, double(H - 1));
  const int i0 = std::min(static_cast<int>(u), W - 1), j0 = std::min(static_cast<int>(v), H - 1);
  const int i1 = std::min(i0 + 1, W - 1), j1 = std::min(j0 + 1, H - 1);
  const double fx = u - i0, fy = v - j0;
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  double c[3];
  for (int k = 0; k < 3; ++k) {
    const float* r0 = image.row(k, j0);
    const float* r1 = image.row(k, j1);
    c[k] = w00 * r0[i0] + w10 * r0[i1] + w01 * r1[i0] + w11 * r1[i1];
  }
  return {c[0], c[1], c[2]};
}

DirectBeam::DirectBeam(const LinearRGB& beam, const RoomGeometry& room, const PoolLight& light)
    : beam_(&beam), w_(room.window_w_m), h_(room.window_h_m), point_(light.is_point),
      pos_(light.pos) {
  const int n = std::max(1, light.disc_samples);
  const bool have_beam = !beam.empty() && beam.channels() >= 3;
  if (have_beam) margin_m_ = 2 * std::max(w_ / beam.width(), h_ / beam.height());
  jit_a_.resize(static_cast<std::size_t>(n));
  jit_b_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    jit_a_[static_cast<std::size_t>(k)] = frac(0.5 + k * r2_a1) - 0.5;
    jit_b_[static_cast<std::size_t>(k)] = frac(0.5 + k * r2_a2) - 0.5;
  }
  if (point_) {
    lit_ = have_beam && rm::finite(pos_) && pos_.z < 0;
    centre_ = rm::normalize(pos_); // towards the light from the window centre
    dirs_.push_back(centre_);
    return;
  }
  centre_ = rm::normalize(light.dir);
  lit_ = have_beam && centre_.z < 0;
  const double radius = std::max(0.0, light.sun_radius_deg) * pi / 180.0;
  spread_tan_ = std::tan(radius) * 1.5 + 1e-9;
  // Orthonormal basis (u, v) across the beam.
  const Vec3 a = std::fabs(centre_.y) < 0.9 ? rm::v3(0, 1, 0) : rm::v3(1, 0, 0);
  const Vec3 u = rm::normalize(rm::cross(a, centre_));
  const Vec3 v = rm::cross(centre_, u);
  dirs_.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    // Vogel spiral: equal-area rings, golden-angle turns; n = 1 is the centre itself.
    const double r = n == 1 ? 0.0 : radius * std::sqrt((k + 0.5) / n);
    const double t = k * golden_angle;
    const Vec3 off = rm::add(rm::scale(u, std::cos(t)), rm::scale(v, std::sin(t)));
    dirs_.push_back(rm::normalize(rm::add(rm::scale(centre_, std::cos(r)), rm::scale(off, std::sin(r)))));
  }
}

bool DirectBeam::may_reach(const Vec3& q, const Vec3& n) const {
  if (!lit_) return false;
  if (point_) return q.z >= -1e-12;
  if (q.z < -1e-12) return false;
  const Vec3& L = centre_;
  if (rm::dot(n, L) < -spread_tan_) return false; // facing away from the whole disc
  if (L.z > -1e-3) return true;                   // grazing: no cheap bound, sample it
  const double s0 = -q.z / L.z;
  const Vec3 p0 = rm::madd(q, L, s0);
  const double m = s0 * spread_tan_ / -L.z + margin_m_;
  return std::fabs(p0.x) <= 0.5 * w_ + m && std::fabs(p0.y) <= 0.5 * h_ + m;
}

Vec3 DirectBeam::one_sample(const Vec3& q, const Vec3& n, int k) const {
  if (point_) {
    const Vec3 to_light = rm::sub(pos_, q);
    const double rq = rm::length(to_light);
    if (!(rq > 0)) return {0, 0, 0};
    const Vec3 L = rm::scale(to_light, 1.0 / rq);
    const double c = rm::dot(n, L);
    if (!(c > 0) || q.z < 0) return {0, 0, 0};
    const double t = q.z / (q.z - pos_.z); // where q -> light crosses z = 0
    const Vec3 p = rm::madd(q, to_light, t);
    const double rw = (1 - t) * rq; // |light - p|
    const Vec3 b = sample_window(*beam_, w_, h_, p.x, p.y);
    return rm::scale(b, c * (rw / rq) * (rw / rq));
  }
  const Vec3& L = dirs_[static_cast<std::size_t>(k)];
  if (!(L.z < 0)) return {0, 0, 0};
  const double c = rm::dot(n, L);
  if (!(c > 0)) return {0, 0, 0};
  const double s = -q.z / L.z;
  if (s < 0) return {0, 0, 0};
  const Vec3 p = rm::madd(q, L, s);
  return rm::scale(sample_window(*beam_, w_, h_, p.x, p.y), c);
}

Vec3 DirectBeam::irradiance(const Vec3& q, const Vec3& n) const {
  if (!may_reach(q, n)) return {0, 0, 0};
  if (point_) return one_sample(q, n, 0);
  Vec3 sum{0, 0, 0};
  for (std::size_t k = 0; k < dirs_.size(); ++k) sum = rm::add(sum, one_sample(q, n, static_cast<int>(k)));
  return rm::scale(sum, 1.0 / static_cast<double>(dirs_.size()));
}

Vec3 DirectBeam::irradiance_over(const Vec3& q, const Vec3& n, const Vec3& du,
                                 const Vec3& dv) const {
  if (!lit_) return {0, 0, 0};
  if (!point_) {
    // Cheap rejection with the footprint's reach added to the bound.
    const double reach = rm::length(du) + rm::length(dv);
    const Vec3& L = centre_;
    if (L.z < -1e-3 && q.z >= 0) {
      const double s0 = -q.z / L.z;
      const Vec3 p0 = rm::madd(q, L, s0);
      const double m = (s0 + reach) * spread_tan_ / -L.z + margin_m_ + reach / -L.z;
      if (std::fabs(p0.x) > 0.5 * w_ + m || std::fabs(p0.y) > 0.5 * h_ + m) return {0, 0, 0};
    }
    if (rm::dot(n, L) < -spread_tan_) return {0, 0, 0};
  }
  const std::size_t count = jit_a_.size();
  Vec3 sum{0, 0, 0};
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 qk = rm::madd(rm::madd(q, du, jit_a_[k]), dv, jit_b_[k]);
    sum = rm::add(sum, one_sample(qk, n, point_ ? 0 : static_cast<int>(k)));
  }
  return rm::scale(sum, 1.0 / static_cast<double>(count));
}

Vec3 window_power(const LinearRGB& beam, const RoomGeometry& room, const PoolLight& light) {
  if (beam.empty() || beam.channels() < 3) return {0, 0, 0};
  const Vec3 L = rm::normalize(light.dir);
  if (light.is_point ? !(light.pos.z < 0) : !(L.z < 0)) return {0, 0, 0};
  const int W = beam.width(), H = beam.height();
  const double pw = room.window_w_m / W, ph = room.window_h_m / H;
  double sum[3] = {0, 0, 0};
  for (int j = 0; j < H; ++j) {
    const double y = (0.5 - (j + 0.5) / H) * room.window_h_m;
    for (int i = 0; i < W; ++i) {
      double cz = -L.z;
      if (light.is_point) {
        const double x = ((i + 0.5) / W - 0.5) * room.window_w_m;
        const Vec3 d = rm::sub(light.pos, rm::v3(x, y, 0));
        cz = -d.z / rm::length(d);
      }
      for (int c = 0; c < 3; ++c) sum[c] += static_cast<double>(beam.at(c, i, j)) * cz;
    }
  }
  return {sum[0] * pw * ph, sum[1] * pw * ph, sum[2] * pw * ph};
}

FloorFrame floor_frame(const RoomGeometry& room, int floor_px) {
  FloorFrame f;
  const int n = std::max(1, floor_px);
  const double s = std::max(room.width_m, room.depth_m) / n;
  f.width = std::max(1, static_cast<int>(std::lround(room.width_m / s)));
  f.height = std::max(1, static_cast<int>(std::lround(room.depth_m / s)));
  f.px_x_m = room.width_m / f.width;
  f.px_z_m = room.depth_m / f.height;
  f.x0_m = -0.5 * room.width_m;
  return f;
}

LinearRGB render_floor_pool(const LinearRGB& beam, const RoomGeometry& room,
                            const PoolLight& light, int floor_px, int threads) {
  const FloorFrame f = floor_frame(room, floor_px);
  LinearRGB out(f.width, f.height, 3, 0.0f);
  const DirectBeam direct(beam, room, light);
  if (!direct.lit()) return out;
  const Vec3 up{0, 1, 0}, du{f.px_x_m, 0, 0}, dv{0, 0, f.px_z_m};
  const double fy = room.floor_y();
  parallel_rows(f.height, threads, [&](int y0, int y1) {
    for (int j = y0; j < y1; ++j) {
      float* r = out.row(0, j);
      float* g = out.row(1, j);
      float* b = out.row(2, j);
      const double z = f.z_of(j + 0.5);
      for (int i = 0; i < f.width; ++i) {
        const Vec3 e = direct.irradiance_over(rm::v3(f.x_of(i + 0.5), fy, z), up, du, dv);
        r[i] = static_cast<float>(e.x);
        g[i] = static_cast<float>(e.y);
        b[i] = static_cast<float>(e.z);
      }
    }
  });
  return out;
}

PoolStats floor_pool_stats(const LinearRGB& floor, const RoomGeometry& room,
                           const Vec3& window_power_rgb) {
  PoolStats s;
  s.window_power = window_power_rgb;
  if (floor.empty() || floor.channels() < 3) return s;
  const int W = floor.width(), H = floor.height();
  const double px = room.width_m / W, pz = room.depth_m / H, area = px * pz;
  const double x0 = -0.5 * room.width_m;
  double sum[3] = {0, 0, 0}, sy = 0, sx = 0, sz = 0, peak = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Vec3 e{floor.at(0, i, j), floor.at(1, i, j), floor.at(2, i, j)};
      sum[0] += e.x;
      sum[1] += e.y;
      sum[2] += e.z;
      const double y = rm::luminance(e);
      sy += y;
      sx += y * (x0 + (i + 0.5) * px);
      sz += y * (j + 0.5) * pz;
      peak = std::max(peak, y);
    }
  s.floor_power = {sum[0] * area, sum[1] * area, sum[2] * area};
  s.peak_irradiance = peak;
  const double yw = rm::luminance(window_power_rgb);
  if (yw > 0) s.floor_fraction = rm::luminance(s.floor_power) / yw;
  if (!(peak > 0) || !(sy > 0)) return s;
  s.lit = true;
  s.centroid_x_m = sx / sy;
  s.centroid_z_m = sz / sy;
  int i0 = W, i1 = -1, j0 = H, j1 = -1;
  const double t = 0.01 * peak;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Vec3 e{floor.at(0, i, j), floor.at(1, i, j), floor.at(2, i, j)};
      if (rm::luminance(e) >= t) {
        i0 = std::min(i0, i);
        i1 = std::max(i1, i);
        j0 = std::min(j0, j);
        j1 = std::max(j1, j);
      }
    }
  s.min_x_m = x0 + i0 * px;
  s.max_x_m = x0 + (i1 + 1) * px;
  s.min_z_m = j0 * pz;
  s.max_z_m = (j1 + 1) * pz;
  return s;
}

} // namespace vitrail
