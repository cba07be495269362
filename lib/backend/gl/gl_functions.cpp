#include "backend/gl/gl_functions.hpp"

#include <cstdio>

namespace vitrail::gl {

Result<GlFunctions> load_gl_functions(const GlContext& context) {
  GlFunctions gl;
#define VT_GL_LOAD(type, name)                                                                 \
  gl.name = reinterpret_cast<type>(context.proc("gl" #name));                                  \
  if (!gl.name)                                                                                \
    return Error::runtime("OpenGL", "the driver (" + context.provider() +                      \
                                        ") has no entry point gl" #name);
  VT_GL_FUNCTIONS(VT_GL_LOAD)
#undef VT_GL_LOAD
  return gl;
}

std::string gl_error_name(GLenum code) {
  switch (code) {
  case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
  case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
  case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
  case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
  case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
  case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
  case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
  case GL_CONTEXT_LOST: return "GL_CONTEXT_LOST";
  default: {
    char buf[32];
    std::snprintf(buf, sizeof buf, "GL error 0x%04X", static_cast<unsigned>(code));
    return buf;
  }
  }
}

Status check_gl(const GlFunctions& gl, const std::string& what) {
  std::string codes;
  // glGetError keeps one flag per kind of error; a bounded loop also ends on a lost context,
  // which may keep returning GL_CONTEXT_LOST.
  for (int i = 0; i < 16; ++i) {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) break;
    codes += (codes.empty() ? "" : ", ") + gl_error_name(e);
    if (e == GL_CONTEXT_LOST) break;
  }
  if (codes.empty()) return {};
  return Error::runtime("OpenGL", what + " raised " + codes);
}

} // namespace vitrail::gl
