// The GL entry points the pass uses, looked up through the context (never linked: see
// gl_context.hpp), and the error checks around them.
#pragma once

#include "backend/gl/gl_context.hpp"
#include "core/result.hpp"

#include <GL/glcorearb.h>

#include <string>

namespace vitrail::gl {

// X(TYPE, Name): the entry point glName of type TYPE.  Direct state access (glCreate*,
// glTexture*, glNamed*) keeps the pass free of bind-to-edit state; it is core in GL 4.5.
#define VT_GL_FUNCTIONS(X)                                                                     \
  X(PFNGLGETSTRINGPROC, GetString)                                                             \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                         \
  X(PFNGLGETERRORPROC, GetError)                                                               \
  X(PFNGLCREATESHADERPROC, CreateShader)                                                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                                       \
  X(PFNGLDETACHSHADERPROC, DetachShader)                                                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                           \
  X(PFNGLPROGRAMUNIFORM1FPROC, ProgramUniform1f)                                               \
  X(PFNGLPROGRAMUNIFORM1IPROC, ProgramUniform1i)                                               \
  X(PFNGLPROGRAMUNIFORM2FPROC, ProgramUniform2f)                                               \
  X(PFNGLPROGRAMUNIFORM3FPROC, ProgramUniform3f)                                               \
  X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                                           \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                           \
  X(PFNGLCREATETEXTURESPROC, CreateTextures)                                                   \
  X(PFNGLTEXTURESTORAGE2DPROC, TextureStorage2D)                                               \
  X(PFNGLTEXTURESUBIMAGE2DPROC, TextureSubImage2D)                                             \
  X(PFNGLTEXTUREPARAMETERIPROC, TextureParameteri)                                             \
  X(PFNGLBINDTEXTUREUNITPROC, BindTextureUnit)                                                 \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                   \
  X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers)                                           \
  X(PFNGLNAMEDFRAMEBUFFERTEXTUREPROC, NamedFramebufferTexture)                                 \
  X(PFNGLNAMEDFRAMEBUFFERDRAWBUFFERPROC, NamedFramebufferDrawBuffer)                           \
  X(PFNGLNAMEDFRAMEBUFFERREADBUFFERPROC, NamedFramebufferReadBuffer)                           \
  X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, CheckNamedFramebufferStatus)                         \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                           \
  X(PFNGLVIEWPORTPROC, Viewport)                                                               \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                         \
  X(PFNGLREADPIXELSPROC, ReadPixels)

struct GlFunctions {
#define VT_GL_MEMBER(type, name) type name = nullptr;
  VT_GL_FUNCTIONS(VT_GL_MEMBER)
#undef VT_GL_MEMBER
};

// Looks every entry point up; an error names the first one the driver lacks.
Result<GlFunctions> load_gl_functions(const GlContext& context);

// "GL_INVALID_VALUE", ... for a glGetError() code.
std::string gl_error_name(GLenum code);

// Drains glGetError(); an error naming `what` (the step that ran) and every code raised.
Status check_gl(const GlFunctions& gl, const std::string& what);

} // namespace vitrail::gl
