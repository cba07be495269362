# The OpenGL back end (OSMesa, optionally EGL) and the build-time embedding of the model.
#
# The fragment shaders are not a second copy of the formulas: each is assembled at build time
# from lib/model/paper_model.glsl and (for the physical model) lib/model/physical_model.glsl,
# the files the CPU back end compiles as C++, and a small main() per model in shaders/.  The generator
# runs again whenever one of them changes, so editing a model changes both back ends with no
# other edit.
set(_vt_gl_dir ${CMAKE_CURRENT_LIST_DIR})
get_property(_vt_model_dir TARGET vitrail_lib PROPERTY VITRAIL_MODEL_DIR)
set(_vt_gl_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/backend/gl/gl_shader_sources.cpp)
set(_vt_gl_shader_inputs
  ${_vt_model_dir}/paper_model.glsl
  ${_vt_model_dir}/physical_model.glsl
  ${_vt_gl_dir}/shaders/relight_inputs.glsl
  ${_vt_gl_dir}/shaders/paper_main.frag.glsl
  ${_vt_gl_dir}/shaders/physical_main.frag.glsl
  ${_vt_gl_dir}/shaders/fullscreen.vert.glsl)
add_custom_command(
  OUTPUT ${_vt_gl_generated}
  COMMAND ${CMAKE_COMMAND}
    -DMODEL=${_vt_model_dir}/paper_model.glsl
    -DPHYSICAL=${_vt_model_dir}/physical_model.glsl
    -DINPUTS=${_vt_gl_dir}/shaders/relight_inputs.glsl
    -DPAPER_MAIN=${_vt_gl_dir}/shaders/paper_main.frag.glsl
    -DPHYSICAL_MAIN=${_vt_gl_dir}/shaders/physical_main.frag.glsl
    -DVERT=${_vt_gl_dir}/shaders/fullscreen.vert.glsl
    -DOUT=${_vt_gl_generated}
    -P ${_vt_gl_dir}/embed_shaders.cmake
  DEPENDS ${_vt_gl_shader_inputs} ${_vt_gl_dir}/embed_shaders.cmake ${_vt_model_dir}/embed_text.cmake
  COMMENT "Embedding lib/model/*.glsl into the GL fragment shaders"
  VERBATIM)

target_sources(vitrail_lib PRIVATE
  ${_vt_gl_generated}
  ${_vt_gl_dir}/gl_functions.cpp
  ${_vt_gl_dir}/gl_program.cpp
  ${_vt_gl_dir}/gl_tiling.cpp
  ${_vt_gl_dir}/gl_backend.cpp
  ${_vt_gl_dir}/osmesa_context.cpp
  ${_vt_gl_dir}/egl_context.cpp
  ${_vt_gl_dir}/fallback_backend.cpp)
target_link_libraries(vitrail_lib PRIVATE PkgConfig::OSMesa)

# EGL is the second context provider (surfaceless Mesa here; a GPU device where one exists).
# Optional: without it, --backend egl reports that this build has no EGL.
pkg_check_modules(EGL QUIET IMPORTED_TARGET egl)
if(EGL_FOUND)
  target_link_libraries(vitrail_lib PRIVATE PkgConfig::EGL)
  set_property(SOURCE ${_vt_gl_dir}/egl_context.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    VITRAIL_HAVE_EGL=1)
endif()
