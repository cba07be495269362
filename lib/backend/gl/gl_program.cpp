#include "backend/gl/gl_program.hpp"

#include <string>
#include <vector>

namespace vitrail::gl {
namespace {

std::string shader_log(const GlFunctions& gl, GLuint shader) {
  GLint n = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &n);
  if (n <= 1) return "(the driver gave no log)";
  std::vector<char> buf(static_cast<std::size_t>(n));
  gl.GetShaderInfoLog(shader, n, nullptr, buf.data());
  return buf.data();
}

std::string program_log(const GlFunctions& gl, GLuint program) {
  GLint n = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &n);
  if (n <= 1) return "(the driver gave no log)";
  std::vector<char> buf(static_cast<std::size_t>(n));
  gl.GetProgramInfoLog(program, n, nullptr, buf.data());
  return buf.data();
}

Result<GLuint> compile(const GlFunctions& gl, GLenum stage, const char* source,
                       const char* stage_name) {
  const GLuint s = gl.CreateShader(stage);
  if (s == 0) return Error::runtime(stage_name, "glCreateShader failed");
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = shader_log(gl, s);
    gl.DeleteShader(s);
    return Error::runtime(stage_name, "does not compile: " + one_line(log));
  }
  return s;
}

} // namespace

Result<GLuint> build_program(const GlFunctions& gl, const char* vertex_source,
                             const char* fragment_source) {
  auto vs = compile(gl, GL_VERTEX_SHADER, vertex_source, "GL vertex shader");
  if (!vs) return vs.error();
  auto fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source,
                    "GL fragment shader (1: lib/model/paper_model.glsl, 2: lib/model/physical_model.glsl, 3: paper_main.frag.glsl)");
  if (!fs) {
    gl.DeleteShader(*vs);
    return fs.error();
  }
  const GLuint p = gl.CreateProgram();
  gl.AttachShader(p, *vs);
  gl.AttachShader(p, *fs);
  gl.LinkProgram(p);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
  // The shaders are no longer needed once the program is linked (or has failed to).
  gl.DetachShader(p, *vs);
  gl.DetachShader(p, *fs);
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  if (ok != GL_TRUE) {
    std::string log = program_log(gl, p);
    gl.DeleteProgram(p);
    return Error::runtime("GL program", "does not link: " + one_line(log));
  }
  VT_TRY(check_gl(gl, "building the GL program"));
  return p;
}

} // namespace vitrail::gl
