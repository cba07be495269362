#include "relight/model_frame.hpp"

#include "core/parallel.hpp"
#include "core/timing.hpp"
#include "spectral/colour_system.hpp"

#include <cmath>

namespace vitrail {

ModelKind model_kind(const Params& params) {
  return params.model.model == "physical" ? ModelKind::physical : ModelKind::paper;
}

Result<spectral::LightSpectrum> light_spectrum_of(const Params& params, const FrameConstants& f) {
  spectral::LightSpectrum s = spectral::light_spectrum_named(params.light.spectrum.empty() ? "d65" : params.light.spectrum);
  s.cct_kelvin = params.light.cct_kelvin;
  s.turbidity = params.sequence.turbidity;
  if (s.kind == spectral::LightSpectrum::sun) {
    // The direction towards the light (from the window's centre for a point light).
    const glsl::vec3 L = glsl::normalize(f.light);
    s.elevation_deg = std::asin(std::fmax(-1.0f, std::fmin(1.0f, L.y))) * 180.0 / 3.14159265358979323846;
    if (!(s.elevation_deg > 0))
      return Error::usage("--light-spectrum", "sun needs the light above the horizon (a light direction with y > 0)");
  }
  return s;
}

Result<ModelFrame> make_model_frame(const Params& params, const FrameGeometry& g,
                                    const std::optional<spectral::LightSpectrum>& spectrum) {
  auto frame = make_frame(params, g);
  if (!frame) return frame.error();
  ModelFrame mf;
  mf.model = model_kind(params);
  mf.frame = *frame;
  if (mf.model == ModelKind::paper) return mf;
  auto cs = spectral::colour_system();
  if (!cs) return cs.error();
  spectral::LightSpectrum light;
  if (spectrum) {
    light = *spectrum;
  } else {
    auto s = light_spectrum_of(params, mf.frame);
    if (!s) return s.error();
    light = *s;
  }
  auto pc = spectral::physical_constants(**cs, light, params.model.diffusion, params.model.highlight_exponent);
  if (!pc) return pc.error();
  mf.physical = *pc;
  return mf;
}

Result<PreparedMap> prepare_for_model(const Params& params, const MapSource& map, double ref_thickness_mm,
                                      double window_width_m, int threads, Json* stats) {
  const bool with_paint = params.map.grisaille != "off";
  if (model_kind(params) == ModelKind::paper)
    return prepare_map(map, ref_thickness_mm, window_width_m, threads, with_paint);
  const auto t0 = Clock::now();
  SpectralPrepStats s;
  auto pm = prepare_physical_map(map, ref_thickness_mm, window_width_m, threads, &s, with_paint);
  if (!pm) return pm.error();
  if (stats) {
    Json j = Json::object();
    j.set("glass_colours", static_cast<long long>(s.distinct_colours));
    j.set("worst_fit_delta_e", s.worst_delta_e);
    j.set("fit_ms", ms_since(t0));
    *stats = std::move(j);
  }
  return pm;
}

Status render_model(Backend& backend, const ModelFrame& mf, LinearRGB& out) {
  if (mf.model == ModelKind::physical) return backend.render_physical(mf.frame, mf.physical, out);
  return backend.render(mf.frame, out);
}

LinearRGB direct_beam(const PreparedMap& map, const ModelFrame& mf, int threads) {
  using namespace glsl;
  const int W = map.width(), H = map.height();
  LinearRGB beam(W, H, 3);
  const Planes& in = map.planes;
  const FrameConstants f = mf.frame;
  const PhysicalConstants pc = mf.physical;
  const bool physical = mf.model == ModelKind::physical;
  parallel_rows(H, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float py = static_cast<float>(y) + 0.5f;
      float* o[3] = {beam.row(0, y), beam.row(1, y), beam.row(2, y)};
      const float* p[prepared_channel_count];
      for (int c = 0; c < prepared_channel_count; ++c) p[c] = in.row(c, y);
      for (int x = 0; x < W; ++x) {
        const vec2 centre(static_cast<float>(x) + 0.5f, py);
        const vec3 N(p[pc_nx][x], p[pc_ny][x], p[pc_nz][x]);
        const vec3 c = physical ? physical_beam(centre, vec3(p[pc_coeff0][x], p[pc_coeff1][x], p[pc_coeff2][x]),
                                                p[pc_coverage][x], p[pc_thickness_ratio][x], N, f, pc)
                                : paper_beam(centre, vec3(p[pc_cov_r][x], p[pc_cov_g][x], p[pc_cov_b][x]),
                                             vec3(p[pc_depth_r][x], p[pc_depth_g][x], p[pc_depth_b][x]), N, f);
        o[0][x] = c.x, o[1][x] = c.y, o[2][x] = c.z;
      }
    }
  });
  return beam;
}

Json model_json(const ModelFrame& mf, const Params& params) {
  Json j = Json::object();
  j.set("model", mf.model == ModelKind::physical ? "physical" : "paper");
  if (mf.model == ModelKind::physical) {
    j.set("light_spectrum", params.light.spectrum.empty() ? "d65" : params.light.spectrum);
    // Clear glass under this light: the light's colour as the model sees it.
    glsl::vec3 white(0.0f);
    for (int i = 0; i < glsl::VT_BANDS; ++i) white = white + mf.physical.light_weight[i];
    j.set("light_rgb", Json::vec3(white.x, white.y, white.z));
  }
  return j;
}

} // namespace vitrail
