// The EGL provider: the second way to a context, and the one that reaches a real GPU
// headless (Mesa 25.1 removed OSMesa).  A hardware device through EGL_EXT_platform_device
// comes first; otherwise Mesa's surfaceless platform, which gives llvmpipe here.
#include "backend/gl/gl_context.hpp"

#if VITRAIL_HAVE_EGL

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace vitrail::gl {
namespace {

std::string egl_error_text(const char* call) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", call,
                static_cast<unsigned>(eglGetError()));
  return buf;
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The first hardware EGL device's display, or EGL_NO_DISPLAY (no device extension, or only
// Mesa's software device, which the surfaceless platform reaches as well).
EGLDisplay hardware_device_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration") ||
      !has_extension(client, "EGL_EXT_platform_device"))
    return EGL_NO_DISPLAY;
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!query_devices || !query_string) return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (!query_devices(count, devices.data(), &count)) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = query_string(devices[i], EGL_EXTENSIONS);
    if (has_extension(ext, "EGL_MESA_device_software")) continue;
    EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return EGL_NO_DISPLAY;
}

class EglContext final : public GlContext {
public:
  EglContext(EGLDisplay display, EGLContext ctx) : display_(display), ctx_(ctx) {}
  // The display is left initialised: EGL displays are per process, not per context, and
  // terminating it would pull the rug from under any other context on it.
  ~EglContext() override {
    if (eglGetCurrentContext() == ctx_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, ctx_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  std::string provider() const override { return "egl"; }

  Status make_current() override {
    if (eglGetCurrentContext() == ctx_) return {};
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      return Error::runtime("EGL", egl_error_text("eglMakeCurrent"));
    return {};
  }

  ProcAddress proc(const char* name) const override {
    return reinterpret_cast<ProcAddress>(eglGetProcAddress(name));
  }

private:
  EGLDisplay display_;
  EGLContext ctx_;
};

} // namespace

std::string egl_hardware_device() {
  EGLDisplay d = hardware_device_display();
  if (d == EGL_NO_DISPLAY) return "";
  const char* vendor = nullptr;
  EGLint major = 0, minor = 0;
  if (eglInitialize(d, &major, &minor)) vendor = eglQueryString(d, EGL_VENDOR);
  return vendor && *vendor ? vendor : "an EGL device";
}

Result<std::unique_ptr<GlContext>> make_egl_context() {
  EGLDisplay display = hardware_device_display();
  if (display == EGL_NO_DISPLAY)
    display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY)
    return Error::runtime("EGL", "no EGL display: neither a GPU device nor Mesa's surfaceless "
                                 "platform is available");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return Error::runtime("EGL", egl_error_text("eglInitialize"));
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context"))
    return Error::runtime("EGL", "the display lacks EGL_KHR_surfaceless_context");
  if (!eglBindAPI(EGL_OPENGL_API)) return Error::runtime("EGL", egl_error_text("eglBindAPI"));

  // No surface is ever made (the pass renders into framebuffer objects), so no config is
  // needed where the display allows that; otherwise any OpenGL-capable config will do.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(ext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(display, want, &config, 1, &n) || n < 1)
      return Error::runtime("EGL", "no EGL config supports desktop OpenGL");
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                            EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT)
    return Error::runtime("EGL", egl_error_text("eglCreateContext (OpenGL 4.5 core)"));
  auto c = std::make_unique<EglContext>(display, ctx);
  VT_TRY(c->make_current());
  return std::unique_ptr<GlContext>(std::move(c));
}

} // namespace vitrail::gl

#else // !VITRAIL_HAVE_EGL

namespace vitrail::gl {

Result<std::unique_ptr<GlContext>> make_egl_context() {
  return Error::runtime("EGL", "this build of vitrail has no EGL support (libEGL was not "
                               "found when it was configured)");
}

std::string egl_hardware_device() { return ""; }

} // namespace vitrail::gl

#endif
