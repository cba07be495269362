#include "room/scene_view.hpp"

#include "core/angles.hpp"
#include "core/parallel.hpp"
#include "room/vec_math.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vitrail {
namespace rm = room_math;
namespace {

struct Basis {
  Vec3 f, r, u;
  double tan_h = 1, tan_v = 1;
};

Basis camera_basis(const SceneCamera& c) {
  Basis b;
  b.f = rm::normalize(rm::sub(c.target, c.eye));
  Vec3 r = rm::cross(b.f, rm::v3(0, 1, 0));
  if (rm::length(r) < 1e-9) r = rm::cross(b.f, rm::v3(0, 0, -1)); // straight up or down
  b.r = rm::normalize(r);
  b.u = rm::cross(b.r, b.f);
  b.tan_h = std::tan(0.5 * c.fov_deg * pi / 180.0);
  b.tan_v = b.tan_h * c.height / std::max(1, c.width);
  return b;
}

Vec3 ray_of(const Basis& b, const SceneCamera& c, double px, double py) {
  const double sx = (2 * px / c.width - 1) * b.tan_h;
  const double sy = (1 - 2 * py / c.height) * b.tan_v;
  return rm::normalize(rm::add(b.f, rm::add(rm::scale(b.r, sx), rm::scale(b.u, sy))));
}

struct Hit {
  int face = face_back_wall;
  Vec3 p, n;
};

// The first wall that a ray from o (inside the box, or on the window wall) meets.
Hit hit_box(const RoomGeometry& g, const Vec3& o, const Vec3& d) {
  const double fy = g.floor_y();
  double best = 1e300;
  Hit h;
  auto consider = [&](double t, int face) {
    if (t >= 0 && t < best) {
      best = t;
      h.face = face;
    }
  };
  if (d.x < 0) consider((-0.5 * g.width_m - o.x) / d.x, face_left_wall);
  if (d.x > 0) consider((0.5 * g.width_m - o.x) / d.x, face_right_wall);
  if (d.y < 0) consider((fy - o.y) / d.y, face_floor);
  if (d.y > 0) consider((fy + g.height_m - o.y) / d.y, face_ceiling);
  if (d.z < 0) consider(-o.z / d.z, face_window_wall);
  if (d.z > 0) consider((g.depth_m - o.z) / d.z, face_back_wall);
  if (!(best < 1e300)) best = 0;
  h.p = rm::madd(o, d, best);
  switch (h.face) {
  case face_floor: h.n = {0, 1, 0}; h.p.y = fy; break;
  case face_ceiling: h.n = {0, -1, 0}; h.p.y = fy + g.height_m; break;
  case face_left_wall: h.n = {1, 0, 0}; h.p.x = -0.5 * g.width_m; break;
  case face_right_wall: h.n = {-1, 0, 0}; h.p.x = 0.5 * g.width_m; break;
  case face_window_wall: h.n = {0, 0, 1}; h.p.z = 0; break;
  default: h.n = {0, 0, -1}; h.p.z = g.depth_m; break;
  }
  return h;
}

double face_area(const RoomGeometry& g, int face) {
  switch (face) {
  case face_floor:
  case face_ceiling: return g.width_m * g.depth_m;
  case face_left_wall:
  case face_right_wall: return g.depth_m * g.height_m;
  case face_window_wall: return g.width_m * g.height_m - g.window_area();
  default: return g.width_m * g.height_m;
  }
}

std::string vec_text(const Vec3& v) {
  std::ostringstream s;
  s.precision(4);
  s << v.x << "," << v.y << "," << v.z;
  return s.str();
}

} // namespace

Result<SceneCamera> resolve_scene_camera(const RoomParams& params, const RoomGeometry& room) {
  SceneCamera c;
  c.fov_deg = params.scene_fov_deg;
  c.width = static_cast<int>(std::clamp<std::int64_t>(params.scene_width_px, 1, 1 << 20));
  c.height = static_cast<int>(std::clamp<std::int64_t>(params.scene_height_px, 1, 1 << 20));
  if (!(c.fov_deg > 0 && c.fov_deg < 180))
    return Error::usage("--scene-fov", "must be between 0 and 180 degrees");
  const double fy = room.floor_y();
  if (params.scene_eye) {
    c.eye = *params.scene_eye;
    if (!rm::finite(c.eye) || !room.contains(c.eye, 1e-6)) {
      std::ostringstream s;
      s.precision(4);
      s << "the camera " << vec_text(c.eye) << " must lie inside the room: x in ("
        << -0.5 * room.width_m << ", " << 0.5 * room.width_m << "), y in (" << fy << ", "
        << fy + room.height_m << "), z in (0, " << room.depth_m << ")";
      return Error::usage("--scene-eye", s.str());
    }
  } else {
    c.eye = {0.1 * room.width_m, fy + std::min(1.6, 0.8 * room.height_m),
             0.8 * room.depth_m};
  }
  if (params.scene_target) {
    c.target = *params.scene_target;
    if (!rm::finite(c.target))
      return Error::usage("--scene-target", "must be a finite point");
    if (rm::length(rm::sub(c.target, c.eye)) < 1e-6)
      return Error::usage("--scene-target", "must differ from the camera position (--scene-eye)");
  } else {
    // Look towards the window's centre line, pitched down as far as the window's top edge
    // (and its frame) allows: the top at 85% of the upper half of the picture, the floor in
    // front of the window below.  The target is where that central ray meets the window wall
    // or the floor.  Room and camera only: no light.
    const double frame = std::clamp(0.03 * std::max(room.window_w_m, room.window_h_m), 0.02, 0.08);
    const double hx = -c.eye.x, hz = -c.eye.z, dh = std::hypot(hx, hz);
    const double tan_v = std::tan(0.5 * c.fov_deg * pi / 180.0) * c.height / c.width;
    const double half_v = std::atan(tan_v);
    const double pitch_top = std::atan2(0.5 * room.window_h_m + frame - c.eye.y, dh);
    const double pitch = std::clamp(pitch_top - 0.85 * half_v, -0.45 * pi, 0.45 * pi);
    const Vec3 d{hx / dh * std::cos(pitch), std::sin(pitch), hz / dh * std::cos(pitch)};
    double t = -c.eye.z / d.z; // to the window wall
    if (d.y < 0) t = std::min(t, (fy - c.eye.y) / d.y);
    c.target = rm::madd(c.eye, d, t);
  }
  return c;
}

Vec3 camera_ray(const SceneCamera& camera, double px, double py) {
  return ray_of(camera_basis(camera), camera, px, py);
}

RoomFlux direct_flux(const LinearRGB& beam, const RoomGeometry& room, const PoolLight& light) {
  RoomFlux f;
  if (beam.empty() || beam.channels() < 3) return f;
  const Vec3 L = rm::normalize(light.dir);
  if (light.is_point ? !(light.pos.z < 0) : !(L.z < 0)) return f;
  const int W = beam.width(), H = beam.height();
  const double area = room.window_w_m / W * (room.window_h_m / H);
  double acc[room_face_count][3] = {};
  for (int j = 0; j < H; ++j) {
    const double y = (0.5 - (j + 0.5) / H) * room.window_h_m;
    for (int i = 0; i < W; ++i) {
      const double x = ((i + 0.5) / W - 0.5) * room.window_w_m;
      const Vec3 p{x, y, 0};
      Vec3 to_light = L;
      if (light.is_point) to_light = rm::normalize(rm::sub(light.pos, p));
      const double cz = -to_light.z;
      if (!(cz > 0)) continue;
      const Hit h = hit_box(room, p, rm::scale(to_light, -1));
      for (int c = 0; c < 3; ++c)
        acc[h.face][c] += static_cast<double>(beam.at(c, i, j)) * cz * area;
    }
  }
  for (int k = 0; k < room_face_count; ++k) {
    f.on_face[k] = {acc[k][0], acc[k][1], acc[k][2]};
    f.window = rm::add(f.window, f.on_face[k]);
  }
  return f;
}

AmbientEstimate estimate_ambient(const RoomFlux& flux, const RoomGeometry& room,
                                 const SceneMaterials& m) {
  AmbientEstimate a;
  const double A = room.total_area(), A_win = room.window_area(), A_int = A - A_win;
  a.area_m2 = A;
  auto albedo = [&](int face) { return face == face_floor ? m.floor_albedo : m.wall_albedo; };
  const Vec3 sky = m.sky_flux;
  a.incoming = rm::add(flux.window, sky);
  Vec3 rho_area{0, 0, 0}; // sum of rho * area over the inner faces
  for (int k = 0; k < room_face_count; ++k) rho_area = rm::madd(rho_area, albedo(k), face_area(room, k));
  a.mean_reflectance = rm::scale(rho_area, 1.0 / A);
  const Vec3 rho_int = rm::scale(rho_area, 1.0 / A_int); // over the faces alone
  Vec3 f1 = rm::mul(sky, rho_int);
  for (int k = 0; k < room_face_count; ++k) f1 = rm::add(f1, rm::mul(albedo(k), flux.on_face[k]));
  a.first_bounce = f1;
  a.interreflected = {f1.x / (A * (1 - a.mean_reflectance.x)), f1.y / (A * (1 - a.mean_reflectance.y)),
                      f1.z / (A * (1 - a.mean_reflectance.z))};
  a.sky_irradiance = rm::scale(sky, 1.0 / A_int);
  a.irradiance = rm::add(a.interreflected, a.sky_irradiance);
  Vec3 absorbed{0, 0, 0};
  for (int k = 0; k < room_face_count; ++k) {
    const double ak = face_area(room, k);
    const Vec3 incident = rm::add(flux.on_face[k], rm::scale(a.irradiance, ak));
    const Vec3 rho = albedo(k);
    absorbed = rm::add(absorbed, rm::mul(rm::v3(1 - rho.x, 1 - rho.y, 1 - rho.z), incident));
  }
  a.absorbed = absorbed;
  a.escaped = rm::scale(a.interreflected, A_win);
  return a;
}

LinearRGB render_scene(const LinearRGB& window_radiance, const LinearRGB& beam,
                       const RoomGeometry& room, const PoolLight& light,
                       const SceneCamera& camera, const SceneMaterials& m, int threads,
                       AmbientEstimate* ambient_out) {
  const int W = std::max(1, camera.width), H = std::max(1, camera.height);
  LinearRGB out(W, H, 3, 0.0f);
  const AmbientEstimate amb = estimate_ambient(direct_flux(beam, room, light), room, m);
  if (ambient_out) *ambient_out = amb;
  const DirectBeam direct(beam, room, light);
  const Basis b = camera_basis(camera);
  const double w = room.window_w_m, h = room.window_h_m;
  const double frame = m.frame_m >= 0 ? m.frame_m : std::clamp(0.03 * std::max(w, h), 0.02, 0.08);
  // Window-map pixels per metre: how finely the window's detail needs sampling.
  double win_density = 0;
  if (!window_radiance.empty())
    win_density = std::max(window_radiance.width() / w, window_radiance.height() / h);
  // Radiances in the model's unit, where a white diffuser facing the light shows E (the
  // window is rendered in it): a Lambertian of albedo a under irradiance e shows a * e.
  const Vec3 frame_rad = rm::mul(m.frame_albedo, amb.irradiance);

  auto radiance = [&](const Vec3& d) -> Vec3 {
    const Hit hit = hit_box(room, camera.eye, d);
    if (hit.face == face_window_wall) {
      if (std::fabs(hit.p.x) <= 0.5 * w && std::fabs(hit.p.y) <= 0.5 * h)
        return sample_window(window_radiance, w, h, hit.p.x, hit.p.y);
      if (std::fabs(hit.p.x) <= 0.5 * w + frame && std::fabs(hit.p.y) <= 0.5 * h + frame)
        return frame_rad;
    }
    const Vec3 albedo = hit.face == face_floor ? m.floor_albedo : m.wall_albedo;
    const Vec3 e = rm::add(direct.irradiance(hit.p, hit.n), amb.irradiance);
    return rm::mul(albedo, e);
  };
  // Where the centre ray meets the plane z = 0 (for the footprint on the window).
  auto on_window_plane = [&](double px, double py, Vec3* p) {
    const Vec3 d = ray_of(b, camera, px, py);
    if (!(d.z < 0)) return false;
    *p = rm::madd(camera.eye, d, -camera.eye.z / d.z);
    return true;
  };

  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int j = y0; j < y1; ++j) {
      for (int i = 0; i < W; ++i) {
        const double cx = i + 0.5, cy = j + 0.5;
        int n = 2;
        const Hit centre = hit_box(room, camera.eye, ray_of(b, camera, cx, cy));
        if (centre.face == face_window_wall && win_density > 0) {
          Vec3 p0, p1, p2;
          if (on_window_plane(cx, cy, &p0) && on_window_plane(cx + 1, cy, &p1) &&
              on_window_plane(cx, cy + 1, &p2)) {
            const double fp = std::max(rm::length(rm::sub(p1, p0)), rm::length(rm::sub(p2, p0))) *
                              win_density;
            n = std::clamp(static_cast<int>(std::ceil(fp)), 2, 8);
          }
        }
        Vec3 sum{0, 0, 0};
        for (int sb = 0; sb < n; ++sb)
          for (int sa = 0; sa < n; ++sa)
            sum = rm::add(sum, radiance(ray_of(b, camera, i + (sa + 0.5) / n, j + (sb + 0.5) / n)));
        sum = rm::scale(sum, 1.0 / (n * n));
        out.at(0, i, j) = static_cast<float>(sum.x);
        out.at(1, i, j) = static_cast<float>(sum.y);
        out.at(2, i, j) = static_cast<float>(sum.z);
      }
    }
  });
  return out;
}

} // namespace vitrail
