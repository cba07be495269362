// main() of the page's window pass: the paper's model, paper_pixel() of
// lib/model/paper_model.glsl, or under VT_PHYSICAL the physical model, physical_pixel() of
// lib/model/physical_model.glsl (pasted above at build time), at every map pixel, encoded for
// the canvas as an 8-bit PNG of the same frame is.
out vec4 o_colour;
#ifdef VT_PHYSICAL
uniform PhysicalConstants u_physical;
#endif

void main() {
  int H = int(u_frame.image_size_px.y);
  ivec2 px = ivec2(int(gl_FragCoord.x), H - 1 - int(gl_FragCoord.y));
  vec2 centre = vec2(px) + 0.5;
#ifdef VT_PHYSICAL
  PagePhysicalTexel t = page_physical_texel(px);
  vec3 c = physical_pixel(centre, t.coeffs, t.coverage, t.thickness_ratio, t.N, u_frame, u_physical);
  // A uniform branch (the same for every fragment), as the CPU chooses per frame.
  if (u_frame.sky != vec3(0.0))
    c += physical_sky_pixel(centre, t.coeffs, t.coverage, t.thickness_ratio, t.N, u_frame, u_physical);
#else
  PageTexel t = page_texel(px);
  // A uniform branch (the same for every fragment), as the CPU chooses per row.
  vec3 c = u_frame.sky == vec3(0.0) ? paper_pixel(centre, t.coverage_colour, t.depth, t.N, u_frame)
                                    : paper_pixel_with_sky(centre, t.coverage_colour, t.depth, t.N, u_frame);
#endif
  o_colour = encoded(c);
}
