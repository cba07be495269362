// Compiling and linking the pass's program, with the driver's log in every error.
#pragma once

#include "backend/gl/gl_functions.hpp"

namespace vitrail::gl {

// A linked program from a vertex and a fragment shader source.  Errors carry the driver's
// info log.  In the fragment shader of the pass, the log's "1:N" is line N of
// lib/model/paper_model.glsl and "2:N" line N of shaders/paper_main.frag.glsl.
Result<GLuint> build_program(const GlFunctions& gl, const char* vertex_source,
                             const char* fragment_source);

} // namespace vitrail::gl
