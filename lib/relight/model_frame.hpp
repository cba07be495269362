// One frame of the chosen model (--model): the frame constants, and for the physical model
// the spectral constants of the light; how a map is prepared for that model; the render call
// that runs it on a back end; and the direct beam behind the window for the light pools.
// relight, render and sequence all go through here, so the choice is made in one place.
#pragma once

#include "backend/backend.hpp"
#include "core/json.hpp"
#include "core/result.hpp"
#include "mapsource/map_source.hpp"
#include "model/physical_model.hpp"
#include "params/params.hpp"
#include "relight/frame.hpp"
#include "relight/prepared_map.hpp"
#include "spectral/light_spectrum.hpp"

#include <optional>

namespace vitrail {

ModelKind model_kind(const Params& params);

struct ModelFrame {
  ModelKind model = ModelKind::paper;
  FrameConstants frame{};
  PhysicalConstants physical{}; // physical model only
};

// The light's spectrum from --light-spectrum, --light-cct and --turbidity; for "sun", the
// elevation of the frame's light direction (window y is up).  Usage errors name the option.
Result<spectral::LightSpectrum> light_spectrum_of(const Params& params, const FrameConstants& frame);

// `spectrum`: replaces the options' spectrum (sequences: the sun at the frame's elevation).
Result<ModelFrame> make_model_frame(const Params& params, const FrameGeometry& geometry,
                                    const std::optional<spectral::LightSpectrum>& spectrum = std::nullopt);

// prepare_map or prepare_physical_map; `stats` gets the spectral fit's figures (physical).
Result<PreparedMap> prepare_for_model(const Params& params, const MapSource& map, double ref_thickness_mm,
                                      double window_width_m, int threads, Json* stats = nullptr);

Status render_model(Backend& backend, const ModelFrame& frame, LinearRGB& out);

// The light that passes straight through each window pixel, as irradiance normal to the beam
// (paper_beam / physical_beam of the shared model), on the CPU: what lib/room projects.
LinearRGB direct_beam(const PreparedMap& map, const ModelFrame& frame, int threads);

// For --json and metadata: the model and, for the physical one, the light's spectrum.
Json model_json(const ModelFrame& frame, const Params& params);

} // namespace vitrail
