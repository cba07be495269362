// main() of the GL pass for the paper's model: paper_pixel() of lib/model/paper_model.glsl
// (pasted above, with relight_inputs.glsl, at build time) on a map prepared for it, whose
// planes are A * C_g and the optical depth per channel.
void main() {
  RelightInputs r = relight_inputs();
  // A uniform branch (the same for every fragment), as the CPU chooses per row.
  vec3 c = u_frame.sky == vec3(0.0) ? paper_pixel(r.centre, r.planes_0, r.planes_3, r.N, u_frame)
                                    : paper_pixel_with_sky(r.centre, r.planes_0, r.planes_3, r.N, u_frame);
  o_radiance = vec4(c, 1.0);
}
