// What both fragment mains (paper_main.frag.glsl, physical_main.frag.glsl) read: the prepared
// planes of the tile as three textures, the frame's constants, and where the tile lies.
//
// Orientation: texture row k holds image row y0 + k (rows counted from the top), and the
// fragment of framebuffer row k evaluates that same image row.  glReadPixels returns
// framebuffer rows bottom-up, that is row 0 first, so the readback comes out in image order
// with no flip; the framebuffer is "upside down" but is never displayed.
//
// The three textures pack the nine planes of lib/relight/prepared_map.hpp: (plane 0, 1, 2,
// N.x), (plane 3, 4, 5, N.y) and N.z.  What planes 0-5 hold depends on the model the map was
// prepared for (PaperPlane or PhysicalPlane there); each main reads them as its model's.
layout(binding = 0) uniform sampler2D u_planes_0_nx;
layout(binding = 1) uniform sampler2D u_planes_3_ny;
layout(binding = 2) uniform sampler2D u_nz;

uniform FrameConstants u_frame;
// Global pixel coordinates of the tile's first pixel: the pixel centres, hence the light
// and view vectors, are those of the whole image, so tiles meet without seams.
uniform vec2 u_tile_origin;

layout(location = 0) out vec4 o_radiance;

struct RelightInputs {
  vec2 centre; // (i + 0.5, j + 0.5) of the whole image, exactly as on the CPU
  vec3 planes_0; // planes 0, 1, 2
  vec3 planes_3; // planes 3, 4, 5
  vec3 N;
};

RelightInputs relight_inputs() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  vec4 a = texelFetch(u_planes_0_nx, t, 0);
  vec4 b = texelFetch(u_planes_3_ny, t, 0);
  RelightInputs r;
  r.centre = u_tile_origin + gl_FragCoord.xy; // gl_FragCoord.xy = (k + 0.5)
  r.planes_0 = a.rgb;
  r.planes_3 = b.rgb;
  r.N = vec3(a.a, b.a, texelFetch(u_nz, t, 0).r);
  return r;
}
