// The GL back end's shader sources, generated at build time (see sources.cmake): the
// fragment shader is lib/model/paper_model.glsl followed by shaders/paper_main.frag.glsl.
#pragma once

namespace vitrail::gl {

const char* fragment_shader_source(); // source string 1: paper_model.glsl, 2: main()
const char* vertex_shader_source();

} // namespace vitrail::gl
