// What both of the page's fragment mains (window_main.frag.glsl, floor_main.frag.glsl) read:
// the map's three 8-bit textures (lib/web/page_textures.hpp), decoded exactly as
// decode_page_map() decodes them on the CPU, and prepared with the shared model's
// glass_coverage() and optical_depth(), as lib/relight/prepare.cpp prepares a map.  Under
// VT_PHYSICAL (the physical model's passes) also the glass colour's spectrum: its palette
// entry (lib/web/page_spectra.hpp) and the coverage and thickness ratio, as
// prepare_physical_map() prepares them.
//
// Orientation: texture row k holds map row k (rows from the top, as the PNG stores them);
// the mains turn gl_FragCoord (rows from the bottom) into map rows.
uniform highp sampler2D u_glass;  // sRGB-encoded C_g
uniform highp sampler2D u_cover;  // A, paint, thickness code
uniform highp sampler2D u_normal; // (N + 1) / 2

uniform FrameConstants u_frame;
uniform float u_paint_on;         // 1 shows the paint, 0 relights the glass as if unpainted
uniform float u_thickness_lo_mm;  // thickness code 0
uniform float u_thickness_span_mm; // thickness code 255 minus code 0
uniform float u_ref_thickness_mm; // d_ref

struct PageTexel {
  vec3 coverage_colour; // A (1 - P) C_g
  vec3 depth;           // optical_depth per channel
  vec3 N;
};

PageTexel page_texel(ivec2 px) {
  vec3 g = texelFetch(u_glass, px, 0).rgb;
  vec3 c = texelFetch(u_cover, px, 0).rgb;
  vec3 n = texelFetch(u_normal, px, 0).rgb * 2.0 - 1.0;
  vec3 C_g = vec3(srgb_decode(g.r), srgb_decode(g.g), srgb_decode(g.b));
  float d = u_thickness_lo_mm + u_thickness_span_mm * c.b;
  PageTexel t;
  t.coverage_colour = C_g * glass_coverage(c.r, c.g * u_paint_on);
  t.depth = vec3(optical_depth(C_g.r, d, u_ref_thickness_mm), optical_depth(C_g.g, d, u_ref_thickness_mm),
                 optical_depth(C_g.b, d, u_ref_thickness_mm));
  t.N = n * inversesqrt(dot(n, n));
  return t;
}

#ifdef VT_PHYSICAL
uniform highp sampler2D u_palette_index; // RGB: the entry's low, middle and high byte
uniform highp sampler2D u_palette;       // RGB32F: sigmoid coefficients (c0, c1, c2)

struct PagePhysicalTexel {
  vec3 coeffs;
  float coverage;        // A (1 - P)
  float thickness_ratio; // d / d_ref
  vec3 N;
};

PagePhysicalTexel page_physical_texel(ivec2 px) {
  ivec3 b = ivec3(texelFetch(u_palette_index, px, 0).rgb * 255.0 + 0.5);
  int entry = b.r + 256 * b.g + 65536 * b.b;
  int row = textureSize(u_palette, 0).x;
  vec3 c = texelFetch(u_cover, px, 0).rgb;
  vec3 n = texelFetch(u_normal, px, 0).rgb * 2.0 - 1.0;
  PagePhysicalTexel t;
  t.coeffs = texelFetch(u_palette, ivec2(entry % row, entry / row), 0).rgb;
  t.coverage = glass_coverage(c.r, c.g * u_paint_on);
  t.thickness_ratio = (u_thickness_lo_mm + u_thickness_span_mm * c.b) / u_ref_thickness_mm;
  t.N = n * inversesqrt(dot(n, n));
  return t;
}
#endif

// Linear radiance times 2^exposure to the stored code's value in [0, 1], as lib/output/encode
// does it for an 8-bit file: clamp below at 0, tone map, clamp at 1, sRGB.
uniform float u_gain;  // 2^exposure
uniform int u_tonemap; // 0 none, 1 soft, 2 reinhard, 3 aces

float encode_channel(float x) {
  x = x > 0.0 ? x : 0.0;
  if (u_tonemap == 1) x = tonemap_soft(x);
  else if (u_tonemap == 2) x = tonemap_reinhard(x);
  else if (u_tonemap == 3) x = tonemap_aces(x);
  return srgb_encode(min(x, 1.0));
}

vec4 encoded(vec3 radiance) {
  vec3 v = radiance * u_gain;
  return vec4(encode_channel(v.r), encode_channel(v.g), encode_channel(v.b), 1.0);
}
