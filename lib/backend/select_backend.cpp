#include "backend/backend.hpp"
#include "backend/gl/fallback_backend.hpp"
#include "backend/gl/gl_backend.hpp"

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

// What `auto` says about the GL pass it chose.  The contract (design.md section 5) has auto
// take GL whenever a context can be made.  On a software rasteriser that pass is much slower
// than the vectorised CPU back end (tests/bench/gl_bench on 2 cores, llvmpipe: 5-10x per
// frame, 7-13x for a single relight with the context and the shader compile), so auto says
// so on stderr every time rather than let the user pay silently.
std::string auto_gl_note(const gl::GlBackend& b) {
  std::string note = "backend auto: an OpenGL context could be made, so the GL pass runs (" +
                     b.driver().renderer + " via " +
                     (b.driver().provider == "egl" ? "EGL" : "OSMesa") + ")";
  if (b.driver().software)
    note += "; it is a software rasteriser, several times slower than --backend cpu "
            "(5-10x per frame on 2 cores, tests/bench/gl_bench): pass --backend cpu for speed";
  return note;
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

  // auto: OSMesa (the contract's GL pass), then EGL, then the CPU.
  auto b = make_gl(gl::make_osmesa_context, threads);
  if (!b) {
    auto e = make_gl(gl::make_egl_context, threads);
    if (!e) {
      c.backend = make_cpu_backend(threads);
      c.note = "backend auto: no OpenGL context (" + b.error().what() + "; " +
               e.error().what() + "), running on the CPU";
      return c;
    }
    b = std::move(e);
  }
  c.note = auto_gl_note(**b);
  c.backend = make_fallback_backend(std::move(*b), make_cpu_backend(threads), log.warning);
  return c;
}

} // namespace vitrail
