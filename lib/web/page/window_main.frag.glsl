// main() of the page's window pass: the paper's model, paper_pixel() of
// lib/model/paper_model.glsl (pasted above at build time), at every map pixel, encoded for
// the canvas as an 8-bit PNG of the same frame is.
out vec4 o_colour;

void main() {
  int H = int(u_frame.image_size_px.y);
  ivec2 px = ivec2(int(gl_FragCoord.x), H - 1 - int(gl_FragCoord.y));
  PageTexel t = page_texel(px);
  vec2 centre = vec2(px) + 0.5;
  // A uniform branch (the same for every fragment), as the CPU chooses per row.
  vec3 c = u_frame.sky == vec3(0.0) ? paper_pixel(centre, t.coverage_colour, t.depth, t.N, u_frame)
                                    : paper_pixel_with_sky(centre, t.coverage_colour, t.depth, t.N, u_frame);
  o_colour = encoded(c);
}
