# What the build-time embedders of the model's GLSL share (lib/backend/gl/embed_shaders.cmake,
# the OSMesa pass; lib/web/embed_page.cmake, the browser window): a check that a text can sit
# inside a C++ raw string literal, and a write that leaves an unchanged file alone, so that an
# unrelated rebuild recompiles nothing.

# Fails when `text` contains the end of a raw string literal with delimiter `delim`.
function(vt_check_raw_string script delim what text)
  string(FIND "${text}" ")${delim}\"" found)
  if(NOT found EQUAL -1)
    message(FATAL_ERROR "${script}: ${what} contains the raw-string delimiter ')${delim}\"'; choose another delimiter")
  endif()
endfunction()

function(vt_write_if_changed out content)
  if(EXISTS ${out})
    file(READ ${out} old)
    if(old STREQUAL content)
      return()
    endif()
  endif()
  file(WRITE ${out} "${content}")
endfunction()
