// Glass chosen by how it looks in the light (docs/map-source.md, issue 11).  A glazier picks
// a sheet by holding it to the sky; the map stores the sheet's transmittance C_g, but what a
// person sees is the lit window, and in the paper's model C_g counts twice (in the diffuse
// term and in the absorption).  So each piece's C_g is solved for: the window relit at
// relight's defaults (default light and eye, E = 1, the model named in vitrail:glass_for)
// shows, averaged over the piece, the colour chosen for it (`shown`, linear RGB).
#pragma once

#include "core/result.hpp"
#include "relight/prepared_map.hpp"
#include "segment/window_plan.hpp"

namespace vitrail::seg {

struct LitGlassReport {
  ModelKind model = ModelKind::paper;
  int pieces = 0;
  int unreachable = 0;  // pieces whose colour is brighter than clear glass of their
                        // thickness shows at the defaults: they keep their hue and
                        // saturation at the brightness the glass reaches (their `shown`
                        // becomes that, and the preview shows it)
  double worst_delta_e = 0; // CIELAB distance between a piece's chosen colour and what it shows
};

// Solves every piece's rgb (C_g) from its `shown` colour, thickness and tilt, and leaves in
// `shown` what the piece then shows (the chosen colour, or its reachable darker version).  The window is
// plan.width x plan.height pixels and 1 m wide (the map's default width).  Fails only when
// the physical model's CIE tables cannot be read.
Result<LitGlassReport> solve_lit_glass(WindowPlan& plan, ModelKind model);

} // namespace vitrail::seg
