// A back end runs the model over a prepared map: once load() per map (an upload, for GL),
// then render() per frame (light and eye).  Both back ends evaluate the same shared source
// of the formulas (lib/model/*.glsl); the choice between them is made in one place,
// select_backend().
#pragma once

#include "core/log.hpp"
#include "core/planes.hpp"
#include "core/result.hpp"
#include "model/physical_model.hpp"
#include "relight/prepared_map.hpp"

#include <memory>
#include <string>

namespace vitrail {

class Backend {
public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;        // "cpu", "gl" or "egl": recorded in outputs
  virtual std::string description() const = 0; // for humans: "CPU, 2 threads"
  // Takes the map for every following render(); the map must outlive those calls.
  virtual Status load(const PreparedMap& map) = 0;
  // Renders linear radiance (3 planes, the map's size) for one frame of the paper model.
  virtual Status render(const FrameConstants& frame, LinearRGB& out) = 0;
  // The same for a map prepared for the physical model, with the frame's spectral constants.
  virtual Status render_physical(const FrameConstants& frame, const PhysicalConstants& constants,
                                 LinearRGB& out);
};

std::unique_ptr<Backend> make_cpu_backend(int threads);

struct BackendChoice {
  std::unique_ptr<Backend> backend;
  std::string note; // auto: which back end it took, and why ("" for an explicit choice)
};

// choice is the --backend value: "auto", "cpu", "gl" (OSMesa) or "egl".  "gl"/"egl" without a
// context is an error with the reason.  "auto" takes GL through EGL when a GPU is there, and
// the CPU otherwise (no GPU, or only a software rasteriser: slower than the CPU kernel); it
// says which and why on `log` once per process, and if the GL pass fails later it warns on
// `log` and finishes on the CPU.
Result<BackendChoice> select_backend(const std::string& choice, int threads,
                                     const Log& log = Log{});

} // namespace vitrail
