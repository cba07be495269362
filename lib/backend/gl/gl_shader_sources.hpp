// The GL back end's shader sources, generated at build time (see sources.cmake and
// embed_shaders.cmake): one fragment shader per model, each the model's lib/model/*.glsl
// followed by shaders/relight_inputs.glsl and the model's main.
#pragma once

namespace vitrail::gl {

// Source strings: 1 paper_model.glsl, 2 physical_model.glsl, 3 relight_inputs.glsl, 4 main().
const char* paper_fragment_shader_source();
const char* physical_fragment_shader_source();
const char* vertex_shader_source();

} // namespace vitrail::gl
