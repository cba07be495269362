#include "segment/lit_glass.hpp"

#include "model/physical_model.hpp"
#include "params/param_table.hpp"
#include "relight/frame.hpp"
#include "relight/model_frame.hpp"
#include "segment/colour.hpp"
#include "spectral/colour_system.hpp"
#include "spectral/sigmoid_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace vitrail::seg {
namespace {

using Rgb = std::array<double, 3>;

// Where a piece is seen from the default eye: up to `max_samples` of its working pixels'
// centres, in full-size pixel coordinates, spread evenly over the piece.
std::vector<std::vector<glsl::vec2>> piece_samples(const WindowPlan& plan, int n, std::size_t max_samples) {
  std::vector<std::vector<glsl::vec2>> all(static_cast<std::size_t>(n) + 1);
  std::vector<std::size_t> count(static_cast<std::size_t>(n) + 1, 0);
  for (int y = 0; y < plan.labels.rows; ++y)
    for (int x = 0; x < plan.labels.cols; ++x) ++count[plan.labels(y, x)];
  std::vector<std::size_t> seen(static_cast<std::size_t>(n) + 1, 0);
  for (int y = 0; y < plan.labels.rows; ++y)
    for (int x = 0; x < plan.labels.cols; ++x) {
      const int l = plan.labels(y, x);
      // Every stride-th pixel of the piece in raster order (deterministic, evenly spread).
      const std::size_t stride = std::max<std::size_t>(1, count[l] / max_samples);
      if (seen[l]++ % stride != 0 || all[l].size() >= max_samples) continue;
      all[l].emplace_back(static_cast<float>((x + 0.5) * plan.scale), static_cast<float>((y + 0.5) * plan.scale));
    }
  return all;
}

glsl::vec3 piece_normal(const PieceGlass& g) {
  // As draw_map tilts it (without the ream's ripples, which average out over the piece).
  const float len = std::sqrt(g.tilt_x * g.tilt_x + g.tilt_y * g.tilt_y + 1.0f);
  return {-g.tilt_x / len, -g.tilt_y / len, 1.0f / len};
}

// The paper model's window over a piece for glass C (per channel): the mean of
// E (1 - F) (cos t1 + cos^n) C^(1 + k), k = (d / d_ref) / cos t2, over the samples.
Rgb paper_appearance(const Rgb& C, const std::vector<glsl::vec2>& at, const glsl::vec3& N, double thickness_ratio,
                     const FrameConstants& f) {
  using namespace glsl;
  Rgb sum{0, 0, 0};
  for (const vec2& centre : at) {
    vec3 depth;
    for (int c = 0; c < 3; ++c)
      (&depth.x)[c] = optical_depth(static_cast<float>(C[c]), static_cast<float>(thickness_ratio), 1.0f);
    const vec3 out = paper_pixel(centre, vec3(static_cast<float>(C[0]), static_cast<float>(C[1]),
                                              static_cast<float>(C[2])),
                                 depth, N, f);
    sum[0] += out.x, sum[1] += out.y, sum[2] += out.z;
  }
  for (double& v : sum) v /= static_cast<double>(std::max<std::size_t>(1, at.size()));
  return sum;
}

struct PhysicalContext {
  const spectral::ColourSystem* cs = nullptr;
  ModelFrame frame;
};

Rgb physical_appearance(const Rgb& C, const std::vector<glsl::vec2>& at, const glsl::vec3& N, double thickness_ratio,
                        const PhysicalContext& p, spectral::Vec3d& warm) {
  using namespace glsl;
  const spectral::SigmoidFit fit = spectral::fit_sigmoid(*p.cs, {C[0], C[1], C[2]}, &warm);
  warm = fit.c;
  const vec3 coeffs(static_cast<float>(fit.c[0]), static_cast<float>(fit.c[1]), static_cast<float>(fit.c[2]));
  Rgb sum{0, 0, 0};
  for (const vec2& centre : at) {
    const vec3 out =
        physical_pixel(centre, coeffs, 1.0f, static_cast<float>(thickness_ratio), N, p.frame.frame, p.frame.physical);
    sum[0] += out.x, sum[1] += out.y, sum[2] += out.z;
  }
  for (double& v : sum) v /= static_cast<double>(std::max<std::size_t>(1, at.size()));
  return sum;
}

} // namespace

Result<LitGlassReport> solve_lit_glass(WindowPlan& plan, ModelKind model) {
  LitGlassReport report;
  report.model = model;
  const int n = static_cast<int>(plan.pieces.size()) - 1;
  report.pieces = std::max(0, n);
  if (n <= 0) return report;

  // relight's defaults for this map: the default light and eye, E = 1, a window 1 m wide.
  Params defaults = default_params();
  defaults.model.model = model == ModelKind::physical ? "physical" : "paper";
  const FrameGeometry g{plan.width, plan.height, 1.0, static_cast<double>(plan.height) / plan.width};
  PhysicalContext physical;
  FrameConstants frame;
  if (model == ModelKind::physical) {
    auto cs = spectral::colour_system();
    if (!cs) return cs.error();
    physical.cs = *cs;
    auto mf = make_model_frame(defaults, g);
    if (!mf) return mf.error();
    physical.frame = *mf;
    frame = mf->frame;
  } else {
    auto f = make_frame(defaults, g);
    if (!f) return f.error();
    frame = *f;
  }

  const auto samples = piece_samples(plan, n, model == ModelKind::physical ? 12 : 48);
  spectral::Vec3d warm{0, 0, 0};
  for (int l = 1; l <= n; ++l) {
    PieceGlass& piece = plan.pieces[l];
    const Rgb want{piece.shown[0], piece.shown[1], piece.shown[2]};
    const glsl::vec3 N = piece_normal(piece);
    const double ratio = piece.thickness_mm / plan.ref_thickness_mm;
    auto appearance = [&](const Rgb& C) {
      return model == ModelKind::physical ? physical_appearance(C, samples[l], N, ratio, physical, warm)
                                          : paper_appearance(C, samples[l], N, ratio, frame);
    };
    // Fixed-point iteration in log space: the appearance grows about as C^(1 + k), so each
    // step corrects C by the remaining ratio to that power.  The paper model's channels are
    // independent; the physical model's are coupled through the spectrum, and converge alike.
    const double exponent = 1.0 / (1.0 + ratio);
    auto solve = [&](const Rgb& target, Rgb& C) {
      Rgb shown = appearance(C);
      for (int iteration = 0; iteration < 16; ++iteration) {
        double worst = 0;
        for (int c = 0; c < 3; ++c) {
          const double t = std::max(target[c], 1e-6), now = std::max(shown[c], 1e-9);
          const double next = std::clamp(C[c] * std::pow(t / now, exponent), 1e-4, 1.0);
          worst = std::max(worst, std::fabs(std::log(next / C[c])));
          C[c] = next;
        }
        shown = appearance(C);
        if (worst < 1e-5) break;
      }
      return shown;
    };
    Rgb C = want, target = want;
    for (double& v : C) v = std::clamp(v, 1e-4, 1.0);
    Rgb shown = solve(target, C);
    // A colour brighter than clear glass of this thickness shows here cannot be reached.
    // Then the piece keeps its hue and saturation and is as bright as the glass allows: the
    // whole colour is scaled down to what the limiting channel reaches, and solved again.
    bool short_of_it = false;
    for (int pass = 0; pass < 4; ++pass) {
      double scale = 1;
      for (int c = 0; c < 3; ++c)
        if (C[c] >= 1.0 && shown[c] < target[c] * 0.995) scale = std::min(scale, shown[c] / target[c]);
      if (scale >= 1) break;
      short_of_it = true;
      for (double& v : target) v *= scale;
      shown = solve(target, C);
    }
    for (int c = 0; c < 3; ++c) {
      piece.rgb[c] = static_cast<float>(C[c]);
      piece.shown[c] = static_cast<float>(shown[c]); // what the preview shows: what is lit
    }
    report.unreachable += short_of_it;
    const Lab a = linear_rgb_to_lab(want[0], want[1], want[2]), b = linear_rgb_to_lab(shown[0], shown[1], shown[2]);
    report.worst_delta_e = std::max(report.worst_delta_e, delta_e(a, b));
  }
  return report;
}

} // namespace vitrail::seg
