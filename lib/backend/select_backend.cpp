#include "backend/backend.hpp"
#include "backend/gl/fallback_backend.hpp"
#include "backend/gl/gl_backend.hpp"

#include <atomic>

namespace vitrail {

Status Backend::render_physical(const FrameConstants&, const PhysicalConstants&, LinearRGB&) {
  return Error::runtime(name() + " back end", "does not run the physical model");
}
namespace {

using GlContextFactory = Result<std::unique_ptr<gl::GlContext>> (*)();

Result<std::unique_ptr<gl::GlBackend>> make_gl(GlContextFactory factory, int threads) {
  auto context = factory();
  if (!context) return context.error();
  return gl::make_gl_backend(std::move(*context), gl::GlOptions{}, threads);
}

// The note of `auto` reaches stderr once per process: a batch of a hundred inputs chooses
// a hundred times, for the same reason.  Each output still records it (metadata, --json).
void say_once(const Log& log, const std::string& note) {
  static std::atomic<bool> said{false};
  if (!said.exchange(true)) log.note(note);
}

} // namespace

// The one place where the back end is chosen.
Result<BackendChoice> select_backend(const std::string& choice, int threads, const Log& log) {
  BackendChoice c;
  if (choice == "cpu") {
    c.backend = make_cpu_backend(threads);
    return c;
  }
  if (choice == "gl" || choice == "egl") {
    auto b = make_gl(choice == "gl" ? gl::make_osmesa_context : gl::make_egl_context, threads);
    if (!b)
      return Error::runtime("--backend " + choice,
                            "cannot run the OpenGL pass: " + b.error().what());
    c.backend = std::move(*b);
    return c;
  }
  if (choice != "auto") return Error::usage("--backend", "unknown back end '" + choice + "'");

  // auto (docs/command-line.md): the GL pass on a GPU, the CPU kernel everywhere else.  A
  // software rasteriser (OSMesa is always one; so is EGL without a GPU) runs the same shader
  // several times slower than the vectorised CPU kernel (tests/bench/gl_bench: 6-17x here),
  // so without a GPU there is no context to make at all.
  const std::string gpu = gl::egl_hardware_device();
  if (gpu.empty()) {
    c.backend = make_cpu_backend(threads);
    c.note = "backend auto: CPU, because there is no GPU (OpenGL here would be a software rasteriser, "
             "slower than the CPU kernel; --backend gl runs it anyway)";
  } else {
    auto b = make_gl(gl::make_egl_context, threads);
    if (b && !(*b)->driver().software) {
      c.note = "backend auto: GL on " + (*b)->driver().renderer + " via EGL, because a GPU (" + gpu + ") is there";
      c.backend = make_fallback_backend(std::move(*b), make_cpu_backend(threads), log.warning);
    } else {
      c.backend = make_cpu_backend(threads);
      c.note = "backend auto: CPU, because the GPU (" + gpu + ") gave no hardware OpenGL 4.5 context (" +
               (b ? "its renderer is " + (*b)->driver().renderer : b.error().what()) + ")";
    }
  }
  say_once(log, c.note);
  return c;
}

} // namespace vitrail
