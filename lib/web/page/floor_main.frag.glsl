// main() of the page's floor pass: the light pool, the direct beam of the shared model
// (paper_beam() of lib/model/paper_model.glsl, or physical_beam() under VT_PHYSICAL) carried along the light's direction onto the
// floor, as lib/room/light_pool.cpp carries it: a floor point q receives the beam of the
// window point where the ray from q towards the light crosses z = 0, bilinearly sampled
// between pixel centres, times the cosine on the floor.  The page's pool is a preview: one
// direction (no penumbra from the sun's disc; the --floor file has it).
uniform vec2 u_floor_size_px; // the floor image, row 0 at the window wall
uniform vec2 u_floor_px_m;    // a floor pixel's size in metres (x, z)
uniform float u_floor_x0_m;   // x of column 0's left edge
uniform float u_floor_y_m;    // the floor plane's y

out vec4 o_colour;

#ifdef VT_PHYSICAL
uniform PhysicalConstants u_physical;

vec3 beam_at(ivec2 px) {
  PagePhysicalTexel t = page_physical_texel(px);
  return physical_beam(vec2(px) + 0.5, t.coeffs, t.coverage, t.thickness_ratio, t.N, u_frame, u_physical);
}
#else
vec3 beam_at(ivec2 px) {
  PageTexel t = page_texel(px);
  return paper_beam(vec2(px) + 0.5, t.coverage_colour, t.depth, t.N, u_frame);
}
#endif

void main() {
  vec3 L = u_frame.light;
  float row = u_floor_size_px.y - gl_FragCoord.y;
  vec3 q = vec3(u_floor_x0_m + gl_FragCoord.x * u_floor_px_m.x, u_floor_y_m, row * u_floor_px_m.y);
  vec3 e = vec3(0.0);
  if (L.z < 0.0 && L.y > 0.0) {
    vec3 p = q + L * (-q.z / L.z);
    vec2 size = u_frame.window_size_m;
    if (abs(p.x) <= 0.5 * size.x && abs(p.y) <= 0.5 * size.y) {
      vec2 W = u_frame.image_size_px;
      vec2 uv = clamp(vec2((p.x / size.x + 0.5) * W.x - 0.5, (0.5 - p.y / size.y) * W.y - 0.5), vec2(0.0), W - 1.0);
      ivec2 i0 = ivec2(uv);
      ivec2 i1 = min(i0 + 1, ivec2(W) - 1);
      vec2 f = uv - vec2(i0);
      vec3 b = mix(mix(beam_at(i0), beam_at(ivec2(i1.x, i0.y)), f.x),
                   mix(beam_at(ivec2(i0.x, i1.y)), beam_at(i1), f.x), f.y);
      e = b * L.y;
    }
  }
  o_colour = encoded(e);
}
