# The browser window (relight/render -o FILE.html): the page, its textures and the sun table.
#
# The page's fragment shaders are assembled at build time from lib/model/*.glsl, the files the
# CPU back end compiles as C++ and the OSMesa pass embeds, behind a GLSL ES 3.00 prelude
# (embed_page.cmake): editing a model changes the page with no other edit.
set(_vt_web_dir ${CMAKE_CURRENT_LIST_DIR})
get_property(_vt_model_dir TARGET vitrail_lib PROPERTY VITRAIL_MODEL_DIR)
set(_vt_web_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/web/page_template.cpp)
set(_vt_web_inputs
  ${_vt_model_dir}/paper_model.glsl
  ${_vt_model_dir}/physical_model.glsl
  ${_vt_model_dir}/output_encoding.glsl
  ${_vt_web_dir}/page/page_inputs.glsl
  ${_vt_web_dir}/page/window_main.frag.glsl
  ${_vt_web_dir}/page/floor_main.frag.glsl
  ${_vt_web_dir}/page/fullscreen.vert.glsl
  ${_vt_web_dir}/page/window.html
  ${_vt_web_dir}/page/window.js)
add_custom_command(
  OUTPUT ${_vt_web_generated}
  COMMAND ${CMAKE_COMMAND}
    -DMODEL=${_vt_model_dir}/paper_model.glsl
    -DPHYSICAL=${_vt_model_dir}/physical_model.glsl
    -DENCODING=${_vt_model_dir}/output_encoding.glsl
    -DINPUTS=${_vt_web_dir}/page/page_inputs.glsl
    -DWINDOW_MAIN=${_vt_web_dir}/page/window_main.frag.glsl
    -DFLOOR_MAIN=${_vt_web_dir}/page/floor_main.frag.glsl
    -DVERT=${_vt_web_dir}/page/fullscreen.vert.glsl
    -DHTML=${_vt_web_dir}/page/window.html
    -DSCRIPT=${_vt_web_dir}/page/window.js
    -DOUT=${_vt_web_generated}
    -P ${_vt_web_dir}/embed_page.cmake
  DEPENDS ${_vt_web_inputs} ${_vt_web_dir}/embed_page.cmake ${_vt_model_dir}/embed_text.cmake
  COMMENT "Assembling the browser window's page from lib/web/page and lib/model/*.glsl"
  VERBATIM)

target_sources(vitrail_lib PRIVATE
  ${_vt_web_generated}
  ${_vt_web_dir}/page_textures.cpp
  ${_vt_web_dir}/page_spectra.cpp
  ${_vt_web_dir}/sun_table.cpp
  ${_vt_web_dir}/window_page.cpp)
