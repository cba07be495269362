// main() of the GL pass: fetch the prepared planes of one pixel and evaluate paper_pixel()
// or physical_pixel() (lib/model/paper_model.glsl and physical_model.glsl, pasted above this
// file at build time).
//
// Orientation: texture row k holds image row y0 + k (rows counted from the top), and the
// fragment of framebuffer row k evaluates that same image row.  glReadPixels returns
// framebuffer rows bottom-up, that is row 0 first, so the readback comes out in image order
// with no flip; the framebuffer is "upside down" but is never displayed.

layout(binding = 0) uniform sampler2D u_cov_nx;   // (A*C_g.r, A*C_g.g, A*C_g.b, N.x)
layout(binding = 1) uniform sampler2D u_depth_ny; // (depth.r, depth.g, depth.b, N.y)
layout(binding = 2) uniform sampler2D u_nz;       // N.z
// For the physical model the first six planes hold (c0, c1, c2) and (A, d/d_ref, 0) instead
// (PhysicalChannel in lib/relight/prepared_map.hpp).

uniform FrameConstants u_frame;
uniform PhysicalConstants u_physical;
uniform int u_model; // 0 paper, 1 physical: the same for every fragment
// Global pixel coordinates of the tile's first pixel: the pixel centres, hence the light
// and view vectors, are those of the whole image, so tiles meet without seams.
uniform vec2 u_tile_origin;

layout(location = 0) out vec4 o_radiance;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  vec4 a = texelFetch(u_cov_nx, t, 0);
  vec4 b = texelFetch(u_depth_ny, t, 0);
  float nz = texelFetch(u_nz, t, 0).r;
  // gl_FragCoord.xy = (k + 0.5): the centre (i + 0.5, j + 0.5) exactly, as on the CPU.
  vec2 centre = u_tile_origin + gl_FragCoord.xy;
  vec3 N = vec3(a.a, b.a, nz);
  // Uniform branches (the same for every fragment), as the CPU chooses per row.
  vec3 c;
  if (u_model == 1) {
    c = physical_pixel(centre, a.rgb, b.r, b.g, N, u_frame, u_physical);
    if (u_frame.sky != vec3(0.0))
      c += physical_sky_pixel(centre, a.rgb, b.r, b.g, N, u_frame, u_physical);
  } else {
    c = u_frame.sky == vec3(0.0) ? paper_pixel(centre, a.rgb, b.rgb, N, u_frame)
                                 : paper_pixel_with_sky(centre, a.rgb, b.rgb, N, u_frame);
  }
  o_radiance = vec4(c, 1.0);
}
