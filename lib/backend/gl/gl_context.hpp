// Where an OpenGL 4.5 core-profile context comes from.  The GL back end knows nothing of
// OSMesa or EGL: it asks its context to be current and looks every entry point up through
// it (never by linking to libGL: with -lGL before -lOSMesa every GL call silently does
// nothing, see docs/platform-notes.md).
#pragma once

#include "core/result.hpp"

#include <memory>
#include <string>

namespace vitrail::gl {

using ProcAddress = void (*)();

class GlContext {
public:
  virtual ~GlContext() = default;
  // "osmesa" or "egl": which provider made the context.
  virtual std::string provider() const = 0;
  // Makes the context current on the calling thread (cheap when it already is).
  virtual Status make_current() = 0;
  // The address of a GL entry point, or nullptr when the driver does not have it.
  virtual ProcAddress proc(const char* name) const = 0;
};

// An OSMesa context (Mesa's off-screen driver, llvmpipe here).  It renders into framebuffer
// objects only: its own window-system buffer is a 1x1 placeholder.
Result<std::unique_ptr<GlContext>> make_osmesa_context();

// An EGL context: a GPU through EGL_EXT_platform_device when one is there, else Mesa's
// surfaceless platform (llvmpipe).  An error when this build has no EGL.
Result<std::unique_ptr<GlContext>> make_egl_context();

// The vendor of the first EGL device that is not Mesa's software rasteriser, "" when there is
// none (or no EGL): a cheap probe, no context is made.
std::string egl_hardware_device();

} // namespace vitrail::gl
