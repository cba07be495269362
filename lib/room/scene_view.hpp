// The scene view (--scene, issue 7): one picture of the room behind the window at that hour,
// from a pinhole camera inside the room box.  A ray through the window rectangle sees the
// lit window (the caller's window radiance, rendered by the model with the camera as the
// eye); a thin dark frame surrounds it; every other surface is Lambertian and shows
// albedo * (the beam's direct irradiance, the very function the floor pool uses, so
// light that lands on a side or the far wall shows there too, + the ambient estimate).
#pragma once

#include "core/planes.hpp"
#include "core/result.hpp"
#include "params/room_params.hpp"
#include "params/vec3.hpp"
#include "room/light_pool.hpp"
#include "room/room_geometry.hpp"

namespace vitrail {

struct SceneCamera {
  Vec3 eye;                 // metres, inside the room
  Vec3 target;              // the point it looks at (world up is +y; looking straight up
                            // or down, the image's up is -z, towards the window wall)
  double fov_deg = 90;      // horizontal field of view (--scene-fov)
  int width = 1200, height = 800;
};

// The camera of --scene.  Defaults: eye 1.6 m above the floor (at most 0.8 of the room's
// height), 0.8 of the room's depth back, 0.1 of the room's width to the side (+x).  Target:
// the camera looks towards the window's centre line, pitched down as far as it can while the
// window's top edge (and frame) stays inside the top 85% of the picture's upper half, so
// that the window and as much floor in front of it as possible are in view; the target is
// where that central ray meets the window wall or the floor.  It depends on the room and the
// camera only, never on the light: in a sequence the camera stays put while the pool moves.
// Usage errors: --scene-eye outside the room (or on a wall), --scene-target equal to the eye.
Result<SceneCamera> resolve_scene_camera(const RoomParams& params, const RoomGeometry& room);

// The unit ray direction through continuous pixel coordinates (px, py) in [0, width] x
// [0, height] (a pixel's centre is at i + 0.5, j + 0.5; row 0 at the top).
Vec3 camera_ray(const SceneCamera& camera, double px, double py);

enum RoomFace : int {
  face_floor,
  face_ceiling,
  face_left_wall,   // x = -W/2
  face_right_wall,  // x = +W/2
  face_window_wall, // z = 0
  face_back_wall,   // z = D, opposite the window
  room_face_count
};

struct RoomFlux {
  Vec3 window;                   // the beam's flux through the window (= window_power)
  Vec3 on_face[room_face_count]; // where it lands first (sums to `window`)
};
// Traces the beam from every window pixel (the disc's centre) to the face it lands on.
RoomFlux direct_flux(const LinearRGB& beam, const RoomGeometry& room, const PoolLight& light);

struct SceneMaterials {
  Vec3 floor_albedo{0.55, 0.5, 0.42}; // --floor-albedo
  Vec3 wall_albedo{0.7, 0.68, 0.62};  // --wall-albedo: walls and ceiling
  Vec3 frame_albedo{0.05, 0.04, 0.03}; // the window's thin dark frame
  double frame_m = -1;                 // its width in metres; < 0: clamp(0.03 max(w,h), 2..8 cm)
  Vec3 sky_flux{0, 0, 0};              // extra diffuse flux through the window (the sky), same
                                       // units as window_power
};

// The interreflected light of the box room, by the split-flux (integrating-sphere) estimate:
// the direct flux reflected once, F1 = sum over faces of rho_face * flux_face (+ the sky's
// flux, spread over the room's surfaces by area, times their mean reflectance), is spread
// evenly over the whole inner surface A (the window opening included, reflectance 0: light
// that reaches it leaves), and keeps bouncing with the area-weighted mean reflectance rho:
// E_interreflected = F1 / (A (1 - rho)).  In that steady state what the surfaces absorb plus
// what leaves through the window equals exactly what came in.
struct AmbientEstimate {
  Vec3 incoming;         // beam + sky flux through the window
  Vec3 first_bounce;     // F1
  Vec3 interreflected;   // E_interreflected (irradiance on every surface point)
  Vec3 sky_irradiance;   // the sky's flux / the room's inner area without the window
  Vec3 irradiance;       // interreflected + sky_irradiance: all but the direct beam
  Vec3 absorbed;         // by the room's surfaces
  Vec3 escaped;          // back out through the window
  Vec3 mean_reflectance; // rho, per channel (the window opening counts as 0)
  double area_m2 = 0;    // A
};
AmbientEstimate estimate_ambient(const RoomFlux& flux, const RoomGeometry& room,
                                 const SceneMaterials& materials);

// The scene: width x height, linear RGB radiance (relative to the light's).  2 x 2
// supersampled, more (up to 8 x 8) where the window's detail is finer than a pixel;
// deterministic and independent of `threads`.  `window_radiance` and `beam` are window-map
// images (either may be empty: black window / no direct light).  `ambient_out`, when given,
// receives the estimate that lit the walls.
LinearRGB render_scene(const LinearRGB& window_radiance, const LinearRGB& beam,
                       const RoomGeometry& room, const PoolLight& light,
                       const SceneCamera& camera, const SceneMaterials& materials, int threads,
                       AmbientEstimate* ambient_out = nullptr);

} // namespace vitrail
