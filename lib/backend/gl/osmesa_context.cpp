// The OSMesa provider.  Only this file includes OSMesa's header (it drags in the legacy
// <GL/gl.h>, which the rest of the back end avoids in favour of <GL/glcorearb.h>).
#include "backend/gl/gl_context.hpp"

#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <cstring>

namespace vitrail::gl {
namespace {

class OsMesaContext final : public GlContext {
public:
  explicit OsMesaContext(OSMesaContext ctx) : ctx_(ctx) {}
  // Unbinding first lets Mesa free the context's window-system framebuffer; destroying a
  // current context loses 160 bytes per context (valgrind, Mesa 22.3.6).
  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  std::string provider() const override { return "osmesa"; }

  Status make_current() override {
    if (OSMesaGetCurrentContext() == ctx_) return {};
    if (!OSMesaMakeCurrent(ctx_, placeholder_.data(), GL_UNSIGNED_BYTE, 1, 1))
      return Error::runtime("OSMesa", "OSMesaMakeCurrent failed");
    return {};
  }

  ProcAddress proc(const char* name) const override {
    return reinterpret_cast<ProcAddress>(OSMesaGetProcAddress(name));
  }

private:
  OSMesaContext ctx_;
  std::array<unsigned char, 4> placeholder_{}; // the 1x1 RGBA8 window-system buffer
};

// OSMesa 22.3.6 dereferences a null screen, and so crashes the process, when GALLIUM_DRIVER
// names a driver its software loader does not have (e.g. GALLIUM_DRIVER=bogus).  A crash
// would defeat `auto`'s fallback, so such a value is refused before OSMesa sees it.
bool gallium_driver_known(const char* name) {
  for (const char* known : {"llvmpipe", "softpipe", "swr", "zink", "virpipe", "d3d12"})
    if (std::strcmp(name, known) == 0) return true;
  return false;
}

} // namespace

Result<std::unique_ptr<GlContext>> make_osmesa_context() {
  if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver && *driver &&
                                                          !gallium_driver_known(driver))
    return Error::runtime("OSMesa", std::string("GALLIUM_DRIVER=") + driver +
                                        " is not a software driver OSMesa can load "
                                        "(llvmpipe, softpipe, ...)");
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 0,
                         OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4,
                         OSMESA_CONTEXT_MINOR_VERSION, 5,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx)
    return Error::runtime("OSMesa", "cannot create an OpenGL 4.5 core-profile context "
                                    "(OSMesaCreateContextAttribs returned NULL)");
  auto c = std::make_unique<OsMesaContext>(ctx);
  VT_TRY(c->make_current());
  return std::unique_ptr<GlContext>(std::move(c));
}

} // namespace vitrail::gl
