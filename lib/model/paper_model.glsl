// The paper's illumination model: Kim, Ming & Kim, "An Illumination Model for Stained Glass
// Rendering", eq. 1-9, exactly as docs/README.md section 3 defines it.
//
// This file is the one source of the formulas.  It is valid GLSL 4.50 and valid C++17 (after
// lib/model/glsl_compat.hpp): the CPU back end includes it, the GL back end pastes it into its
// fragment shader at build time.  Keep to the shared subset (see glsl_compat.hpp): no
// references, float literals with an 'f' suffix (valid GLSL since 1.30, and it keeps C++
// from computing in double), no branches on data (step/mix/max instead), VT_FN on functions.
#ifndef VITRAIL_PAPER_MODEL_GLSL
#define VITRAIL_PAPER_MODEL_GLSL

// Everything a frame needs that does not vary per pixel.  Filled by lib/relight/frame.cpp.
struct FrameConstants {
  vec3 light;            // directional: unit vector from the window towards the light
                         // point: the light's position in metres
  float light_is_point;  // 0 directional, 1 point light (selects without branching)
  vec3 eye;              // perspective: the eye's position in metres
                         // distant viewer: unit vector from the window towards the viewer
  float eye_is_point;    // 0 distant viewer, 1 perspective eye
  vec3 radiance;         // E * light colour (linear)
  float eta;             // index of refraction of the glass, >= 1
  float highlight_n;     // highlight exponent n, >= 0
  vec2 window_size_m;    // (w, h) in metres
  vec2 image_size_px;    // (W, H) in pixels
  vec3 sky;              // radiance of the sky seen through the window (linear; 0: none)
};

// Centre of the pixel at column i, row j (counted from the top) on the window plane z = 0,
// given pixel_centre = (i + 0.5, j + 0.5).  x right, y up, origin at the window's centre.
// (Per-pixel divisions by frame constants are written as products with their reciprocals,
// which the CPU loops hoist out: a division costs the vectorised kernel several times a
// multiplication, and the paper model's pixel is bound by its divisions.)
VT_FN vec3 window_point(vec2 pixel_centre, FrameConstants f) {
  return vec3((pixel_centre.x * (1.0f / f.image_size_px.x) - 0.5f) * f.window_size_m.x,
              (0.5f - pixel_centre.y * (1.0f / f.image_size_px.y)) * f.window_size_m.y, 0.0f);
}

// The light at a window point p: the unit vector towards it, and the point light's
// inverse-square falloff (1 for a directional light), chosen without branching.
struct Incidence {
  vec3 L;
  float falloff;
};

VT_FN Incidence incidence(vec3 p, FrameConstants f) {
  vec3 to_light = f.light - p * f.light_is_point;
  float inv_r = inversesqrt(dot(to_light, to_light));
  Incidence i;
  i.L = to_light * inv_r;
  i.falloff = mix(1.0f, inv_r * inv_r, f.light_is_point); // 1 / r^2 for a point light
  return i;
}

// Cosine of the refraction angle inside the glass (Snell: sin t2 = sin t1 / eta).
VT_FN float refracted_cos(float cos1, float eta) {
  float sin2sq = (1.0f - cos1 * cos1) * (1.0f / (eta * eta));
  return sqrt(max(0.0f, 1.0f - sin2sq));
}

// Unpolarised Fresnel reflectance F = (F_p + F_s) / 2 (eq. 3-5), in the cosine form, which
// is exact at normal incidence (((eta-1)/(eta+1))^2) where the tangent form is 0/0.  F = 1
// at grazing incidence (cos1 = 0) for every eta, as the contract states.
VT_FN float fresnel_reflectance(float cos1, float eta) {
  float cos2 = refracted_cos(cos1, eta);
  float rs = (cos1 - eta * cos2) / max(cos1 + eta * cos2, 1e-30f);
  float rp = (eta * cos1 - cos2) / max(eta * cos1 + cos2, 1e-30f);
  float F = 0.5f * (rs * rs + rp * rp);
  return mix(1.0f, F, step(1e-7f, cos1));
}

// The share of a pixel's light that glass passes before the model's optics: its coverage A
// (lead is opaque) times what the vitreous paint lets through, 1 - P (design.md section 3: a
// pixel gives A (1 - P) C_final in every model).  Paint is fired into the glass's surface and
// stops light alike at every wavelength and angle, so both models fold it into coverage once
// per map (lib/relight/prepare) and every term (sun, sky, beam) is scaled by it.
VT_FN float glass_coverage(float coverage, float paint) {
  return coverage * (1.0f - paint);
}

// Optical depth of the glass at normal incidence, in base 2: T = 2^(-depth / cos t2) equals
// the contract's 10^(-a_c l) with a_c = -log10(max(C_g, 1e-4)) / d_ref and l = d / cos t2.
// Depends on the map only, so both back ends compute it once per map (lib/relight/prepare).
VT_FN float optical_depth(float glass_colour, float thickness_mm, float ref_thickness_mm) {
  return -log2(max(glass_colour, 1e-4f)) * (thickness_mm / ref_thickness_mm);
}

// The highlight term max(0, -V.L)^n of eq. 2, with 0^n = 0 for every n (GLSL leaves pow(0, n)
// undefined, so the zero case is selected explicitly).
VT_FN float highlight(vec3 V, vec3 L, float n) {
  float c = -dot(V, L);
  return step(1e-30f, c) * pow(max(c, 1e-30f), n);
}

// Eq. 1-9 for one glass pixel, per unit light radiance: A * (1 - F) * (C_d + C_h) * T.
//   coverage_colour = A * C_g (coverage times glass colour), depth = optical_depth(...) per
//   channel, N the unit normal, L and V unit vectors pointing away from the surface point.
VT_FN vec3 paper_transmitted(vec3 coverage_colour, vec3 depth, vec3 N, vec3 L, vec3 V,
                             float eta, float n) {
  float cos1 = max(0.0f, -dot(L, N));          // incidence on the outer face
  float F = fresnel_reflectance(cos1, eta);   // eq. 3-5
  float cos2 = refracted_cos(cos1, eta);
  vec3 T = exp2(depth * (-1.0f / max(cos2, 1e-6f)));            // eq. 7, Bouguer-Lambert
  return coverage_colour * ((1.0f - F) * (cos1 + highlight(V, L, n))) * T;  // eq. 1, 2, 6, 8
}

// The whole model at one pixel: light and view vectors from the frame, the point light's
// inverse-square falloff, the light's radiance (eq. 9).
VT_FN vec3 paper_pixel(vec2 pixel_centre, vec3 coverage_colour, vec3 depth, vec3 N,
                       FrameConstants f) {
  vec3 p = window_point(pixel_centre, f);
  Incidence in_ = incidence(p, f);
  vec3 V = normalize(f.eye - p * f.eye_is_point);
  return f.radiance * in_.falloff *
         paper_transmitted(coverage_colour, depth, N, in_.L, V, f.eta, f.highlight_n);
}

// Skylight, an extension outside the paper (off unless --sky is given): the diffuse sky
// behind the window seen through the glass along the view ray, with the same Fresnel and
// Bouguer-Lambert terms at the viewing angle, per unit sky radiance: A (1 - F) C_g T.
VT_FN vec3 sky_transmitted(vec3 coverage_colour, vec3 depth, vec3 N, vec3 V, float eta) {
  float cosv = max(0.0f, dot(V, N));
  float F = fresnel_reflectance(cosv, eta);
  float cos2 = refracted_cos(cosv, eta);
  vec3 T = exp2(depth * (-1.0f / max(cos2, 1e-6f)));
  return coverage_colour * (1.0f - F) * T;
}

// The skylight at one pixel.  Back ends evaluate paper_pixel_with_sky() instead of
// paper_pixel() only when f.sky is not zero (a choice per frame, not per pixel), so the
// paper model alone costs nothing extra.
VT_FN vec3 sky_pixel(vec2 pixel_centre, vec3 coverage_colour, vec3 depth, vec3 N, FrameConstants f) {
  vec3 p = window_point(pixel_centre, f);
  vec3 V = normalize(f.eye - p * f.eye_is_point);
  return f.sky * sky_transmitted(coverage_colour, depth, N, V, f.eta);
}

// paper_pixel() plus the skylight: what back ends evaluate when f.sky is not zero.
VT_FN vec3 paper_pixel_with_sky(vec2 pixel_centre, vec3 coverage_colour, vec3 depth, vec3 N,
                                FrameConstants f) {
  return paper_pixel(pixel_centre, coverage_colour, depth, N, f) +
         sky_pixel(pixel_centre, coverage_colour, depth, N, f);
}

// The direct beam behind the window under the paper's model, for the light pools (lib/room):
// the paper's transmitted colour without its viewing terms, A C_g (1 - F) T (eq. 6-7 with
// the lobe C_d + C_h, which says how the lit glass looks from the eye, left out), so that a
// pool has the colour the paper gives the glass.
VT_FN vec3 paper_beam(vec2 pixel_centre, vec3 coverage_colour, vec3 depth, vec3 N, FrameConstants f) {
  Incidence in_ = incidence(window_point(pixel_centre, f), f);
  float cos1 = max(0.0f, -dot(in_.L, N));
  float F = fresnel_reflectance(cos1, f.eta);
  float cos2 = refracted_cos(cos1, f.eta);
  vec3 T = exp2(depth * (-1.0f / max(cos2, 1e-6f)));
  return f.radiance * coverage_colour * (in_.falloff * (1.0f - F) * step(1e-7f, cos1)) * T;
}

#endif
