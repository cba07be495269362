// The physically based model (--model physical), beyond the paper: the whole glass slab with
// both faces, Fresnel per polarisation and every internal reflection, absorption per
// wavelength along the refracted path, integrated against the CIE 1931 observer under the
// light's spectrum, and a diffusing surface as a normalised (energy-conserving) lobe.
//
// Like paper_model.glsl (whose helpers it uses: window_point, refracted_cos, highlight), this
// is the one source of these formulas, valid GLSL 4.50 and C++17 after glsl_compat.hpp; the
// same subset rules apply.  Per-frame spectral data (band weights, wavelengths) are computed
// on the CPU by lib/spectral/ and passed in PhysicalConstants; per-pixel spectra come from
// the three sigmoid-polynomial coefficients of the glass colour (Jakob & Hanika 2019).
#ifndef VITRAIL_PHYSICAL_MODEL_GLSL
#define VITRAIL_PHYSICAL_MODEL_GLSL

// Wavelength bands of the per-pixel spectral integration (12.5 nm each over 380-780 nm).
// Each band's weight is the exact 5 nm sum of the colour-matching functions times the light
// over the band; the glass's transmittance is evaluated at the band's centroid.  16 bands
// missed the 5 nm integration's hue by up to 0.6 degrees at four times the reference
// thickness; 32 keep it within 0.5 (tests/spectral).
const int VT_BANDS = 32;

struct PhysicalConstants {
  vec3 light_weight[VT_BANDS]; // linear RGB per unit transmittance in each band under the
                               // light, normalised so that clear glass (T = 1) gives the
                               // light's colour at luminance 1 (D65: exactly (1,1,1))
  vec3 sky_weight[VT_BANDS];   // the same for a white (D65) sky, so the sky keeps f.sky's tint
  float lambda[VT_BANDS];      // band centroids as normalised wavelengths (nm - 360) / 470
  float diffusion;             // fraction of the transmitted light spread as a Lambertian
  float lobe_n;                // exponent of the forward-scattering lobe around -L
};

// Transmittance of the glass at the reference thickness, from its sigmoid polynomial
// s(x) = 1/2 + x / (2 sqrt(1 + x^2)), x = c0 l^2 + c1 l + c2.  Written so that it never
// rounds to 0 for very dark glass (for x < 0, 1/2 + x/(2r) = 1 / (2 r (r - x))), keeping
// log2 T finite: T stays strictly inside (0, 1) as the fit promises.
VT_FN float sigmoid_transmittance(vec3 c, float l) {
  float x = (c.x * l + c.y) * l + c.z;
  float t = abs(x);
  float r = sqrt(1.0f + t * t);
  float bright = 0.5f + 0.5f * t / r;    // x >= 0
  float dark = 0.5f / (r * (r + t));     // x <  0, without cancellation
  return mix(dark, bright, step(0.0f, x));
}

// Fresnel reflectance of one face for the s and p polarisations (x = R_s, y = R_p), in the
// cosine form (exact at normal incidence, 1 at grazing incidence).
VT_FN vec2 fresnel_sp(float cos1, float eta) {
  float cos2 = refracted_cos(cos1, eta);
  float rs = (cos1 - eta * cos2) / max(cos1 + eta * cos2, 1e-30f);
  float rp = (eta * cos1 - cos2) / max(eta * cos1 + cos2, 1e-30f);
  vec2 R = vec2(rs * rs, rp * rp);
  return mix(vec2(1.0f), R, step(1e-7f, cos1));
}

// A parallel slab with reflectance R at each face and internal transmittance tau along the
// refracted path, summing every internal reflection: T = (1 - R)^2 tau / (1 - R^2 tau^2).
// Clear glass (tau = 1) at normal incidence: 2 eta / (eta^2 + 1) = .923077 for eta = 1.5.
VT_FN float slab_transmittance(float R, float tau) {
  float q = R * tau;
  return (1.0f - R) * (1.0f - R) * tau / max(1.0f - q * q, 1e-30f);
}

// One band: the glass's transmittance at the reference thickness raised to the path ratio
// k = (d / d_ref) / cos t2 (Bouguer-Lambert per wavelength), through the slab, averaged over
// the two polarisations of unpolarised light.
VT_FN float band_transmittance(vec3 coeffs, float lambda, float k, vec2 R) {
  float tau = exp2(k * log2(sigmoid_transmittance(coeffs, lambda)));
  return 0.5f * (slab_transmittance(R.x, tau) + slab_transmittance(R.y, tau));
}

// The diffusing surface: a fraction `diffusion` of the transmitted light leaves as a
// Lambertian, the rest in a lobe (n + 2) / 2 cos^n around the straight-through direction -L.
// Radiances are in the paper's unit, where E is what a white diffuser facing the light shows
// (pi times the normalised lobes 1/pi and (n + 2) / (2 pi) cos^n, whose cosine-weighted
// integrals over the room-side hemisphere are exactly 1 when the light arrives along the
// normal and less when it is tilted): the glass sends out what it lets through, never more
// (tests/spectral integrates it over the hemisphere).  Replaces the paper's unnormalised sum
// cos t1 + cos^n.
VT_FN float transmission_lobe(vec3 V, vec3 L, float diffusion, float n) {
  return diffusion + (1.0f - diffusion) * (0.5f * (n + 2.0f)) * highlight(V, L, n);
}

// What a pixel needs besides its spectrum, for light arriving along L and leaving along V:
// x = everything that multiplies the spectral sum (coverage, irradiance cos t1, lobe, the
// point light's falloff), y = the path ratio k, z/w = (R_s, R_p).  Shared by physical_pixel()
// and the CPU kernel, which loops over bands outside the pixels to stay vectorised.
struct SlabGeometry {
  float scale;
  float k;
  vec2 R;
};

VT_FN SlabGeometry physical_geometry(vec2 pixel_centre, float coverage, float thickness_ratio, vec3 N,
                                     FrameConstants f, float diffusion, float lobe_n) {
  vec3 p = window_point(pixel_centre, f);
  Incidence in_ = incidence(p, f);
  vec3 V = normalize(f.eye - p * f.eye_is_point);
  float cos1 = max(0.0f, -dot(in_.L, N));
  SlabGeometry g;
  g.scale = coverage * cos1 * transmission_lobe(V, in_.L, diffusion, lobe_n) * in_.falloff;
  g.k = thickness_ratio / max(refracted_cos(cos1, f.eta), 1e-6f);
  g.R = fresnel_sp(cos1, f.eta);
  return g;
}

// The sky behind the window seen along V through the slab (a uniform sky of radiance f.sky:
// radiance in, radiance out times the slab's transmittance at the viewing angle).
VT_FN SlabGeometry sky_geometry(vec2 pixel_centre, float coverage, float thickness_ratio, vec3 N,
                                FrameConstants f) {
  vec3 p = window_point(pixel_centre, f);
  vec3 V = normalize(f.eye - p * f.eye_is_point);
  float cosv = max(0.0f, dot(V, N));
  SlabGeometry g;
  g.scale = coverage;
  g.k = thickness_ratio / max(refracted_cos(cosv, f.eta), 1e-6f);
  g.R = fresnel_sp(cosv, f.eta);
  return g;
}

// The whole physical model at one pixel (the GL pass evaluates exactly this; the CPU kernel
// evaluates the same three functions band by band).  The band loops index the constants in
// place on purpose: a helper taking the weight array as a parameter copies it in GLSL, and
// llvmpipe then spends seconds more compiling the shader.  coeffs: the glass colour's sigmoid
// coefficients; coverage A; thickness_ratio d / d_ref.  A spectrum whose colour lies outside
// the sRGB gamut has a negative component: it is clipped to 0 (no negative radiance).
VT_FN vec3 physical_pixel(vec2 pixel_centre, vec3 coeffs, float coverage, float thickness_ratio, vec3 N,
                          FrameConstants f, PhysicalConstants pc) {
  SlabGeometry g = physical_geometry(pixel_centre, coverage, thickness_ratio, N, f, pc.diffusion, pc.lobe_n);
  vec3 sum = vec3(0.0f);
  for (int i = 0; i < VT_BANDS; ++i)
    sum = sum + pc.light_weight[i] * band_transmittance(coeffs, pc.lambda[i], g.k, g.R);
  return f.radiance * (g.scale * max(sum, 0.0f));
}

VT_FN vec3 physical_sky_pixel(vec2 pixel_centre, vec3 coeffs, float coverage, float thickness_ratio, vec3 N,
                              FrameConstants f, PhysicalConstants pc) {
  SlabGeometry g = sky_geometry(pixel_centre, coverage, thickness_ratio, N, f);
  vec3 sum = vec3(0.0f);
  for (int i = 0; i < VT_BANDS; ++i)
    sum = sum + pc.sky_weight[i] * band_transmittance(coeffs, pc.lambda[i], g.k, g.R);
  return f.sky * (g.scale * max(sum, 0.0f));
}

// The direct beam that passes straight through the glass (for the light pools on the floor,
// lib/room): irradiance normal to the beam behind the window, per pixel, without the lobe
// (a diffusing glass still sends its direct beam on; the pool shows where it lands).
VT_FN vec3 physical_beam(vec2 pixel_centre, vec3 coeffs, float coverage, float thickness_ratio, vec3 N,
                         FrameConstants f, PhysicalConstants pc) {
  Incidence in_ = incidence(window_point(pixel_centre, f), f);
  float cos1 = max(0.0f, -dot(in_.L, N));
  float k = thickness_ratio / max(refracted_cos(cos1, f.eta), 1e-6f);
  vec2 R = fresnel_sp(cos1, f.eta);
  vec3 sum = vec3(0.0f);
  for (int i = 0; i < VT_BANDS; ++i)
    sum = sum + pc.light_weight[i] * band_transmittance(coeffs, pc.lambda[i], k, R);
  return f.radiance * (coverage * in_.falloff * step(1e-7f, cos1) * max(sum, 0.0f));
}

#endif
