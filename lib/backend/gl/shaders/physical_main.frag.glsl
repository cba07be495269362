// main() of the GL pass for the physical model: physical_pixel() of
// lib/model/physical_model.glsl (pasted above, with paper_model.glsl's helpers and
// relight_inputs.glsl, at build time) on a map prepared for it, whose planes are the glass
// colour's sigmoid coefficients (c0, c1, c2) and (A, d / d_ref, 0).
uniform PhysicalConstants u_physical;

void main() {
  RelightInputs r = relight_inputs();
  float coverage = r.planes_3.x, thickness_ratio = r.planes_3.y;
  vec3 c = physical_pixel(r.centre, r.planes_0, coverage, thickness_ratio, r.N, u_frame, u_physical);
  // A uniform branch (the same for every fragment), as the CPU chooses per frame.
  if (u_frame.sky != vec3(0.0))
    c += physical_sky_pixel(r.centre, r.planes_0, coverage, thickness_ratio, r.N, u_frame, u_physical);
  o_radiance = vec4(c, 1.0);
}
